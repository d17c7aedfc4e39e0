#include "report_layout.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <limits>

namespace imualign::report {

PageLayout::PageLayout(QPdfWriter &writer, QPainter *painter, int total_pages, Decorate header, Decorate footer)
    : writer_(writer), p_(painter), total_(total_pages), header_(std::move(header)), footer_(std::move(footer))
{
    u_ = writer_.resolution() / 72.0;
    const QSizeF size = writer_.pageLayout().fullRectPoints().size();
    page_w_ = size.width();
    page_h_ = size.height();
    y = margin_t_;
    if (header_)
        header_(*this, page_, total_);
    content_top_ = y;
}

QRectF PageLayout::dev(const QRectF &r) const { return QRectF(r.x() * u_, r.y() * u_, r.width() * u_, r.height() * u_); }
QPointF PageLayout::dev(const QPointF &q) const { return QPointF(q.x() * u_, q.y() * u_); }

void PageLayout::ensure(double h)
{
    if (y + h > bottom())
        newPage();
}

void PageLayout::newPage()
{
    if (footer_)
        footer_(*this, page_, total_);
    if (p_)
        writer_.newPage();
    ++page_;
    y = margin_t_;
    if (header_)
        header_(*this, page_, total_);
    content_top_ = y;
}

void PageLayout::finish()
{
    if (footer_)
        footer_(*this, page_, total_);
}

QFont PageLayout::font(double size_pt, bool bold, bool mono) const
{
    QFont f(mono ? QStringLiteral("DejaVu Sans Mono") : QStringLiteral("DejaVu Sans"));
    f.setStyleHint(mono ? QFont::Monospace : QFont::SansSerif);
    f.setPointSizeF(size_pt);
    f.setBold(bold);
    // Any letter spacing makes Qt's shaper drop ligatures: "fi" stays two
    // letters, so the PDF's text is searchable and extracts as written
    // (0.05 device units at 1200 dpi, 0.003 pt, is invisible).
    f.setLetterSpacing(QFont::AbsoluteSpacing, 0.05);
    return f;
}

double PageLayout::textWidth(const QString &s, const QFont &f) const
{
    return QFontMetricsF(f, &writer_).horizontalAdvance(s) / u_;
}

double PageLayout::lineHeight(const QFont &f) const { return QFontMetricsF(f, &writer_).lineSpacing() / u_; }

double PageLayout::textHeight(const QString &s, const QFont &f, double width_pt, int wrap) const
{
    if (s.isEmpty())
        return lineHeight(f);
    const QRectF r = QFontMetricsF(f, &writer_).boundingRect(QRectF(0, 0, width_pt * u_, 1e9), wrap | Qt::AlignLeft, s);
    return r.height() / u_;
}

int PageLayout::wrapFlags(const QString &s, const QFont &f, double width_pt) const
{
    // A hash or a path has no spaces to break at: break it anywhere rather than clip it.
    return !s.contains(QLatin1Char(' ')) && textWidth(s, f) > width_pt ? Qt::TextWrapAnywhere : Qt::TextWordWrap;
}

void PageLayout::text(const QRectF &r, int flags, const QString &s, const QFont &f, const QColor &c)
{
    if (!p_)
        return;
    p_->setFont(f);
    p_->setPen(c);
    p_->drawText(dev(r), flags, s);
}

void PageLayout::line(const QPointF &a, const QPointF &b, double width_pt, const QColor &c, Qt::PenStyle style)
{
    if (!p_)
        return;
    QPen pen(c, width_pt * u_, style);
    pen.setCapStyle(Qt::FlatCap);
    p_->setPen(pen);
    p_->drawLine(dev(a), dev(b));
}

void PageLayout::polyline(const std::vector<QPointF> &points, double width_pt, const QColor &c, Qt::PenStyle style)
{
    if (!p_ || points.size() < 2)
        return;
    QPainterPath path(dev(points.front()));
    for (std::size_t k = 1; k < points.size(); ++k)
        path.lineTo(dev(points[k]));
    p_->setPen(QPen(c, width_pt * u_, style, Qt::FlatCap, Qt::RoundJoin));
    p_->setBrush(Qt::NoBrush);
    p_->drawPath(path);
}

void PageLayout::fill(const QRectF &r, const QColor &c)
{
    if (p_)
        p_->fillRect(dev(r), c);
}

void PageLayout::frame(const QRectF &r, double width_pt, const QColor &c)
{
    if (!p_)
        return;
    p_->setPen(QPen(c, width_pt * u_));
    p_->setBrush(Qt::NoBrush);
    p_->drawRect(dev(r));
}

void PageLayout::heading(const QString &title)
{
    const QFont f = font(10.5, true);
    const double h = lineHeight(f);
    ensure(h + 64);  // never a heading alone at the bottom of a page: keep it with a table's first rows
    y += 8;
    text(QRectF(left(), y, width(), h), Qt::AlignLeft | Qt::AlignVCenter, title, f, palette::kBrand);
    y += h + 1.5;
    line(QPointF(left(), y), QPointF(right(), y), 0.8, palette::kBrand);
    y += 5;
}

void PageLayout::paragraph(const QString &s, const QFont &f, const QColor &c, double indent_pt)
{
    const double w = width() - indent_pt;
    const double h = textHeight(s, f, w);
    ensure(h);
    text(QRectF(left() + indent_pt, y, w, h + 1), Qt::TextWordWrap | Qt::AlignLeft | Qt::AlignTop, s, f, c);
    y += h + 2;
}

void PageLayout::keyValues(const std::vector<std::pair<QString, QString>> &pairs, int columns, double key_width_pt)
{
    const QFont kf = font(7.5, false);
    const QFont vf = font(8.5, false);
    const double gap = 14;
    const double col_w = (width() - gap * (columns - 1)) / columns;
    const std::size_t rows = (pairs.size() + std::size_t(columns) - 1) / std::size_t(columns);
    // Column-major: the first half of the pairs in the left column.
    for (std::size_t r = 0; r < rows; ++r) {
        double h = lineHeight(vf);
        for (int c = 0; c < columns; ++c) {
            const std::size_t k = std::size_t(c) * rows + r;
            if (k < pairs.size())
                h = std::max(h, textHeight(pairs[k].second, vf, col_w - key_width_pt, wrapFlags(pairs[k].second, vf, col_w - key_width_pt)));
        }
        ensure(h + 3);
        for (int c = 0; c < columns; ++c) {
            const std::size_t k = std::size_t(c) * rows + r;
            if (k >= pairs.size())
                continue;
            const double x = left() + c * (col_w + gap);
            text(QRectF(x, y + 0.8, key_width_pt - 4, h), Qt::AlignLeft | Qt::AlignTop, pairs[k].first, kf, palette::kMuted);
            text(QRectF(x + key_width_pt, y, col_w - key_width_pt, h + 1), wrapFlags(pairs[k].second, vf, col_w - key_width_pt) | Qt::AlignLeft | Qt::AlignTop,
                 pairs[k].second, vf);
        }
        y += h + 3;
        for (int c = 0; c < columns; ++c) {
            const double x = left() + c * (col_w + gap);
            line(QPointF(x, y - 1.5), QPointF(x + col_w, y - 1.5), 0.3, palette::kRule);
        }
    }
}

void PageLayout::table(const std::vector<TableColumn> &columns, const std::vector<TableRow> &rows, double font_pt, double x_pt,
                       double width_pt)
{
    const double x0 = x_pt >= 0 ? x_pt : left();
    const double tw = width_pt > 0 ? width_pt : width();
    const QFont hf = font(font_pt - 0.5, true);
    const QFont bf = font(font_pt, false);
    const QFont bb = font(font_pt, true);
    double fixed_w = 0;
    int flexible = 0;
    for (const TableColumn &c : columns) {
        fixed_w += c.width_pt;
        flexible += c.width_pt > 0 ? 0 : 1;
    }
    const double flex_w = flexible ? std::max(20.0, (tw - fixed_w) / flexible) : 0;
    std::vector<double> w;
    for (const TableColumn &c : columns)
        w.push_back(c.width_pt > 0 ? c.width_pt : flex_w);
    const double pad = 3;

    auto drawHeader = [&] {
        double h = 0;
        for (std::size_t k = 0; k < columns.size(); ++k)
            h = std::max(h, textHeight(columns[k].title, hf, w[k] - 2 * pad));
        h += 2 * pad;
        fill(QRectF(x0, y, tw, h), palette::kShade);
        double x = x0;
        for (std::size_t k = 0; k < columns.size(); ++k) {
            text(QRectF(x + pad, y + pad, w[k] - 2 * pad, h - 2 * pad), Qt::TextWordWrap | columns[k].align | Qt::AlignVCenter,
                 columns[k].title, hf, palette::kBrand);
            x += w[k];
        }
        y += h;
        line(QPointF(x0, y), QPointF(x0 + tw, y), 0.6, palette::kBrand);
    };
    ensure(40);
    drawHeader();
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const TableRow &row = rows[r];
        double h = 0;
        for (std::size_t k = 0; k < columns.size() && k < row.size(); ++k)
            h = std::max(h, textHeight(row[k].text, row[k].bold ? bb : bf, w[k] - 2 * pad));
        h += 2 * 2.2;
        if (y + h > bottom()) {
            newPage();
            drawHeader();
        }
        if (r % 2 == 1)
            fill(QRectF(x0, y, tw, h), QColor(0xf8, 0xf9, 0xfb));
        double x = x0;
        for (std::size_t k = 0; k < columns.size() && k < row.size(); ++k) {
            text(QRectF(x + pad, y + 2.2, w[k] - 2 * pad, h - 4.4 + 1), Qt::TextWordWrap | columns[k].align | Qt::AlignTop,
                 row[k].text, row[k].bold ? bb : bf, row[k].color);
            x += w[k];
        }
        y += h;
        line(QPointF(x0, y), QPointF(x0 + tw, y), 0.25, palette::kRule);
    }
    y += 4;
}

void PageLayout::allanPlot(const StaticNoise &noise, std::optional<double> tau_mark_s, double height_pt)
{
    ensure(height_pt);
    const QFont f = font(7, false);
    const QFont fb = font(7.5, true);
    const double axis_l = 52, axis_b = 30, pad_t = 8, pad_r = 120;
    const QRectF box(left(), y, width(), height_pt);
    const QRectF plot(box.left() + axis_l, box.top() + pad_t, box.width() - axis_l - pad_r, box.height() - pad_t - axis_b);
    y += height_pt + 4;

    double tmin = std::numeric_limits<double>::infinity(), tmax = 0, dmin = tmin, dmax = 0;
    for (const DevCurve &c : noise.curves)
        for (const DevPoint &pt : c.points) {
            if (!(pt.dev > 0) || pt.n < 2)
                continue;
            tmin = std::min(tmin, pt.tau_s);
            tmax = std::max(tmax, pt.tau_s);
            dmin = std::min(dmin, pt.ci_lo > 0 ? pt.ci_lo : pt.dev);
            dmax = std::max(dmax, std::max(pt.ci_hi, pt.dev));
        }
    if (tau_mark_s && *tau_mark_s > 0) {
        tmin = std::min(tmin, *tau_mark_s);
        tmax = std::max(tmax, *tau_mark_s);
    }
    if (!(tmax > 0) || !(dmax > 0))
        return;
    const double lx0 = std::floor(std::log10(tmin)), lx1 = std::ceil(std::log10(tmax) + 1e-9);
    const double ly0 = std::floor(std::log10(dmin)), ly1 = std::ceil(std::log10(dmax) + 1e-9);
    auto X = [&](double tau) { return plot.left() + (std::log10(tau) - lx0) / std::max(lx1 - lx0, 1.0) * plot.width(); };
    auto Y = [&](double d) { return plot.bottom() - (std::log10(d) - ly0) / std::max(ly1 - ly0, 1.0) * plot.height(); };

    // Grid: decades solid, 2..9 light.
    for (double e = lx0; e <= lx1; ++e)
        for (int k = 1; k < 10; ++k) {
            const double v = std::pow(10.0, e) * k;
            if (std::log10(v) > lx1 + 1e-9)
                break;
            line(QPointF(X(v), plot.top()), QPointF(X(v), plot.bottom()), k == 1 ? 0.4 : 0.2, k == 1 ? palette::kRule : QColor(0xe6, 0xe9, 0xee));
        }
    for (double e = ly0; e <= ly1; ++e)
        for (int k = 1; k < 10; ++k) {
            const double v = std::pow(10.0, e) * k;
            if (std::log10(v) > ly1 + 1e-9)
                break;
            line(QPointF(plot.left(), Y(v)), QPointF(plot.right(), Y(v)), k == 1 ? 0.4 : 0.2, k == 1 ? palette::kRule : QColor(0xe6, 0xe9, 0xee));
        }
    frame(plot, 0.6, palette::kInk);
    auto decade = [](double e) {
        const int k = int(e);
        if (k >= -3 && k <= 3)
            return QString::number(std::pow(10.0, k), 'g', 6);
        return QStringLiteral("1e%1").arg(k);
    };
    for (double e = lx0; e <= lx1; ++e)
        text(QRectF(X(std::pow(10.0, e)) - 20, plot.bottom() + 5, 40, 10), Qt::AlignHCenter | Qt::AlignTop, decade(e), f);
    for (double e = ly0; e <= ly1; ++e)
        text(QRectF(plot.left() - 44, Y(std::pow(10.0, e)) - 5, 40, 10), Qt::AlignRight | Qt::AlignVCenter, decade(e), f);
    text(QRectF(plot.left(), plot.bottom() + 16, plot.width(), 11), Qt::AlignHCenter | Qt::AlignTop,
         QStringLiteral("averaging time tau (s)"), f, palette::kMuted);
    if (p_) {
        p_->save();
        p_->translate(dev(QPointF(box.left() + 6, plot.center().y())));
        p_->rotate(-90);
        p_->setFont(f);
        p_->setPen(palette::kMuted);
        p_->drawText(dev(QRectF(-plot.height() / 2, -5, plot.height(), 10)), Qt::AlignCenter,
                     QStringLiteral("Allan deviation (deg/s)"));
        p_->restore();
    }

    const QColor colors[3] = {QColor(0x1f, 0x77, 0xb4), QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c)};
    const char *names[3] = {"gyro x", "gyro y", "gyro z"};
    if (p_) {
        p_->save();
        p_->setClipRect(dev(plot));
    }
    for (int g = 0; g < 3; ++g) {
        QPainterPath path;
        for (const DevPoint &pt : noise.curves[std::size_t(g)].points) {
            if (!(pt.dev > 0) || pt.n < 2)
                continue;
            const QPointF q = dev(QPointF(X(pt.tau_s), Y(pt.dev)));
            if (path.elementCount() == 0)
                path.moveTo(q);
            else
                path.lineTo(q);
            if (pt.ci_lo > 0 && pt.ci_hi > pt.ci_lo)
                line(QPointF(X(pt.tau_s), Y(pt.ci_lo)), QPointF(X(pt.tau_s), Y(pt.ci_hi)), 0.4, colors[g].lighter(130));
        }
        if (p_) {
            p_->setPen(QPen(colors[g], 1.0 * u_));
            p_->setBrush(Qt::NoBrush);
            p_->drawPath(path);
            p_->setBrush(colors[g]);
            p_->setPen(Qt::NoPen);
            for (int i = 0; i < path.elementCount(); ++i)
                p_->drawEllipse(QPointF(path.elementAt(i).x, path.elementAt(i).y), 1.4 * u_, 1.4 * u_);
        }
    }
    if (tau_mark_s && *tau_mark_s > 0)
        line(QPointF(X(*tau_mark_s), plot.top()), QPointF(X(*tau_mark_s), plot.bottom()), 0.9, palette::kBrand, Qt::DashLine);
    if (p_)
        p_->restore();

    // Legend and the marker's label, right of the plot.
    double ly = plot.top() + 2;
    const double lx = plot.right() + 10;
    for (int g = 0; g < 3; ++g) {
        line(QPointF(lx, ly + 4), QPointF(lx + 14, ly + 4), 1.2, colors[g]);
        const NoiseTerms &t = noise.terms[std::size_t(g)];
        text(QRectF(lx + 18, ly - 1, pad_r - 28, 10), Qt::AlignLeft | Qt::AlignVCenter, QString::fromLatin1(names[g]), fb);
        text(QRectF(lx + 18, ly + 8, pad_r - 28, 20), Qt::AlignLeft | Qt::AlignTop,
             QStringLiteral("ARW %1 deg/sqrt(h)\nBI %2 deg/h")
                 .arg(t.arw_deg_per_rt_h.value, 0, 'f', 3)
                 .arg(t.bias_instability_dph.value, 0, 'f', 2),
             f, palette::kMuted);
        ly += 32;
    }
    line(QPointF(lx, ly + 4), QPointF(lx + 14, ly + 4), 0.9, palette::kBrand, Qt::DashLine);
    text(QRectF(lx + 18, ly - 1, pad_r - 22, 30), Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap,
         tau_mark_s ? QStringLiteral("averaging time\n%1 s (chosen)").arg(*tau_mark_s, 0, 'g', 6) : QStringLiteral("no averaging time"),
         f, palette::kBrand);
    ly += 30;
    text(QRectF(lx, ly, pad_r - 10, 30), Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap,
         QStringLiteral("bars: 68.3 % confidence"), f, palette::kMuted);
}

}  // namespace imualign::report
