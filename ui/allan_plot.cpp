#include "imualign/ui/allan_plot.h"

#include "imualign/core/run_analysis.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

namespace imualign::ui {
namespace {

constexpr double kLeft = 78, kRight = 230, kTop = 40, kBottom = 56;
const QColor kInk(0x24, 0x3b, 0x53), kMuted(0x62, 0x7d, 0x98), kRule(0xc5, 0xcf, 0xdb), kLight(0xec, 0xef, 0xf3);

bool usable(const DevPoint &p) { return p.dev > 0 && std::isfinite(p.dev) && p.tau_s > 0 && p.n >= 2; }

QString decadeLabel(double e)
{
    const int k = int(std::lround(e));
    if (k >= -3 && k <= 3)
        return QString::number(std::pow(10.0, k), 'g', 6);
    return QStringLiteral("1e%1").arg(k);
}

}  // namespace

AllanPlot::AllanPlot(QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("allanPlot"));
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    empty_message_ = tr("No static capture yet");
}

QColor AllanPlot::gyroColor(int gyro)
{
    // The report's (report_layout.cpp allanPlot) and adev --plot's colours.
    static const QColor c[3] = {QColor(0x1f, 0x77, 0xb4), QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c)};
    return c[std::clamp(gyro, 0, 2)];
}

QColor AllanPlot::markerColor() { return QColor(0x6b, 0x3f, 0xa0); }

void AllanPlot::setStaticNoise(const StaticNoise &noise)
{
    std::vector<AllanSeries> s;
    for (int g = 0; g < 3; ++g) {
        AllanSeries a;
        a.label = tr("gyro %1").arg(QChar("xyz"[g]));
        const NoiseTerms &t = noise.terms[std::size_t(g)];
        a.detail = tr("ARW %1 deg/\u221ah\nBI %2 deg/h")
                       .arg(t.arw_deg_per_rt_h.value, 0, 'f', 3)
                       .arg(t.bias_instability_dph.value, 0, 'f', 2);
        a.color = gyroColor(g);
        a.points = noise.curves[std::size_t(g)].points;
        a.terms = t;
        s.push_back(std::move(a));
    }
    setSeries(std::move(s));
}

void AllanPlot::setSeries(std::vector<AllanSeries> series)
{
    series_ = std::move(series);
    update();
}

void AllanPlot::setMarkers(std::vector<AllanMarker> markers)
{
    markers_.clear();
    for (AllanMarker &m : markers)
        if (m.tau_s > 0 && std::isfinite(m.tau_s))
            markers_.push_back(std::move(m));
    update();
}

void AllanPlot::setLevels(std::vector<AllanLevel> levels)
{
    levels_.clear();
    for (AllanLevel &l : levels)
        if (l.dev_dps > 0 && std::isfinite(l.dev_dps))
            levels_.push_back(std::move(l));
    update();
}

void AllanPlot::setTitle(const QString &title)
{
    title_ = title;
    update();
}

void AllanPlot::clear(const QString &message)
{
    series_.clear();
    markers_.clear();
    levels_.clear();
    empty_message_ = message.isEmpty() ? tr("No static capture yet") : message;
    update();
}

bool AllanPlot::hasData() const { return axes().valid; }

AllanPlot::Axes AllanPlot::axes() const
{
    double tmin = std::numeric_limits<double>::infinity(), tmax = 0, dmin = tmin, dmax = 0;
    for (const AllanSeries &s : series_)
        for (const DevPoint &p : s.points) {
            if (!usable(p))
                continue;
            tmin = std::min(tmin, p.tau_s);
            tmax = std::max(tmax, p.tau_s);
            const bool bars = !s.line_only && p.ci_lo > 0 && p.ci_hi > p.ci_lo;
            dmin = std::min(dmin, bars ? p.ci_lo : p.dev);
            dmax = std::max(dmax, bars ? p.ci_hi : p.dev);
        }
    Axes a;
    if (!(tmax > 0) || !(dmax > 0))
        return a;
    for (const AllanMarker &m : markers_) {
        tmin = std::min(tmin, m.tau_s);
        tmax = std::max(tmax, m.tau_s);
    }
    for (const AllanLevel &l : levels_) {
        dmin = std::min(dmin, l.dev_dps);
        dmax = std::max(dmax, l.dev_dps);
    }
    a.lx0 = std::floor(std::log10(tmin) + 1e-9);
    a.lx1 = std::ceil(std::log10(tmax) - 1e-9);
    a.ly0 = std::floor(std::log10(dmin) + 1e-9);
    a.ly1 = std::ceil(std::log10(dmax) - 1e-9);
    if (a.lx1 <= a.lx0)
        a.lx1 = a.lx0 + 1;
    if (a.ly1 <= a.ly0)
        a.ly1 = a.ly0 + 1;
    a.valid = true;
    return a;
}

QRectF AllanPlot::plotRectFor(const QSizeF &size) const
{
    return QRectF(kLeft, kTop, std::max(10.0, size.width() - kLeft - kRight), std::max(10.0, size.height() - kTop - kBottom));
}

QRectF AllanPlot::plotRect() const { return plotRectFor(QSizeF(size())); }

double AllanPlot::xForTau(double tau_s) const
{
    const Axes a = axes();
    const QRectF r = plotRect();
    return r.left() + (std::log10(tau_s) - a.lx0) / (a.lx1 - a.lx0) * r.width();
}

double AllanPlot::yForDev(double dev_dps) const
{
    const Axes a = axes();
    const QRectF r = plotRect();
    return r.bottom() - (std::log10(dev_dps) - a.ly0) / (a.ly1 - a.ly0) * r.height();
}

std::vector<double> AllanPlot::markerXs() const
{
    std::vector<double> xs;
    for (const AllanMarker &m : markers_)
        xs.push_back(xForTau(m.tau_s));
    return xs;
}

void AllanPlot::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF box = QRectF(rect()).adjusted(0.5, 0.5, -0.5, -0.5);
    p.setPen(QPen(QColor(0xd9, 0xe2, 0xec), 1));
    p.setBrush(Qt::white);
    p.drawRoundedRect(box, 10, 10);

    QFont base = font();
    base.setPixelSize(13);
    p.setFont(base);
    const Frame f{axes(), plotRect()};
    if (!f.a.valid) {
        QFont big = base;
        big.setPixelSize(20);
        big.setBold(true);
        p.setFont(big);
        p.setPen(QColor(0x9f, 0xb3, 0xc8));
        p.drawText(box, Qt::AlignCenter | Qt::TextWordWrap, empty_message_);
        return;
    }
    if (!title_.isEmpty()) {
        QFont tf = base;
        tf.setPixelSize(15);
        tf.setBold(true);
        p.setFont(tf);
        p.setPen(kInk);
        p.drawText(QRectF(f.plot.left(), 8, f.plot.width(), 24), Qt::AlignLeft | Qt::AlignVCenter, title_);
        p.setFont(base);
    }
    paintGrid(p, f);
    p.save();
    p.setClipRect(f.plot.adjusted(-1, -1, 1, 1));
    paintModels(p, f);
    paintSeries(p, f);
    paintMarkers(p, f);
    p.restore();
    paintLegend(p, f.plot, base);
}

double AllanPlot::Frame::x(double tau) const { return plot.left() + (std::log10(tau) - a.lx0) / (a.lx1 - a.lx0) * plot.width(); }
double AllanPlot::Frame::y(double d) const { return plot.bottom() - (std::log10(d) - a.ly0) / (a.ly1 - a.ly0) * plot.height(); }

// Decades solid, 2..9 light; the frame, the decade labels and the axis titles.
void AllanPlot::paintGrid(QPainter &p, const Frame &f) const
{
    // Grid: decades solid, 2..9 light.
    for (double e = f.a.lx0; e <= f.a.lx1 + 1e-9; ++e)
        for (int k = 1; k < 10; ++k) {
            const double v = std::pow(10.0, e) * k;
            if (std::log10(v) > f.a.lx1 + 1e-9)
                break;
            p.setPen(QPen(k == 1 ? kRule : kLight, 1));
            p.drawLine(QPointF(f.x(v), f.plot.top()), QPointF(f.x(v), f.plot.bottom()));
        }
    for (double e = f.a.ly0; e <= f.a.ly1 + 1e-9; ++e)
        for (int k = 1; k < 10; ++k) {
            const double v = std::pow(10.0, e) * k;
            if (std::log10(v) > f.a.ly1 + 1e-9)
                break;
            p.setPen(QPen(k == 1 ? kRule : kLight, 1));
            p.drawLine(QPointF(f.plot.left(), f.y(v)), QPointF(f.plot.right(), f.y(v)));
        }
    p.setPen(QPen(kInk, 1));
    p.setBrush(Qt::NoBrush);
    p.drawRect(f.plot);
    p.setPen(kInk);
    for (double e = f.a.lx0; e <= f.a.lx1 + 1e-9; ++e)
        p.drawText(QRectF(f.x(std::pow(10.0, e)) - 40, f.plot.bottom() + 4, 80, 18), Qt::AlignHCenter | Qt::AlignTop, decadeLabel(e));
    for (double e = f.a.ly0; e <= f.a.ly1 + 1e-9; ++e)
        p.drawText(QRectF(4, f.y(std::pow(10.0, e)) - 9, kLeft - 10, 18), Qt::AlignRight | Qt::AlignVCenter, decadeLabel(e));
    p.setPen(kMuted);
    p.drawText(QRectF(f.plot.left(), f.plot.bottom() + 24, f.plot.width(), 20), Qt::AlignHCenter | Qt::AlignTop,
               tr("averaging time \u03c4 (s)"));
    p.save();
    p.translate(16, f.plot.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-f.plot.height() / 2, -10, f.plot.height(), 20), Qt::AlignCenter, tr("Allan deviation (deg/s)"));
    p.restore();
}

// The fitted noise terms (dashed) and their sum (dotted), under the measured curves.
void AllanPlot::paintModels(QPainter &p, const Frame &f) const
{
    const double c2 = 2 * std::log(2.0) / std::numbers::pi;
    auto modelPath = [&](const std::function<double(double)> &fn) {
        QPainterPath path;
        for (int i = 0; i <= 240; ++i) {
            const double tau = std::pow(10.0, f.a.lx0 + (f.a.lx1 - f.a.lx0) * i / 240.0);
            const double d = fn(tau);
            if (!(d > 0) || !std::isfinite(d))
                continue;
            const QPointF q(f.x(tau), f.y(d));
            if (path.elementCount() == 0)
                path.moveTo(q);
            else
                path.lineTo(q);
        }
        return path;
    };
    // Fitted noise terms first, under the measured curves.
    for (const AllanSeries &s : series_) {
        if (!s.terms || !s.terms->fit)
            continue;
        const NoiseModelFit &fit = *s.terms->fit;
        QColor lc = s.color;
        lc.setAlpha(150);
        p.setPen(QPen(lc, 1.3, Qt::DashLine));
        if (fit.n_dps_per_rt_hz > 0)
            p.drawPath(modelPath([&](double t) { return fit.n_dps_per_rt_hz / std::sqrt(t); }));
        if (fit.b_dps > 0)
            p.drawPath(modelPath([&](double) { return std::sqrt(c2) * fit.b_dps; }));
        if (fit.k_dps_per_rt_s > 0)
            p.drawPath(modelPath([&](double t) { return fit.k_dps_per_rt_s * std::sqrt(t / 3); }));
        p.setPen(QPen(lc, 1.6, Qt::DotLine));
        p.drawPath(modelPath([&](double t) {
            return std::sqrt(3 * fit.q_deg * fit.q_deg / (t * t) + fit.n_dps_per_rt_hz * fit.n_dps_per_rt_hz / t +
                             c2 * fit.b_dps * fit.b_dps + fit.k_dps_per_rt_s * fit.k_dps_per_rt_s * t / 3 +
                             fit.r_dps_per_s * fit.r_dps_per_s * t * t / 2);
        }));
    }
}

// The noise limits, then each series' curve with its confidence bars and dots.
void AllanPlot::paintSeries(QPainter &p, const Frame &f) const
{
    for (const AllanLevel &l : levels_) {
        p.setPen(QPen(QColor(0xc6, 0x28, 0x28), 1.6, Qt::DashDotLine));
        p.drawLine(QPointF(f.plot.left(), f.y(l.dev_dps)), QPointF(f.plot.right(), f.y(l.dev_dps)));
        p.setPen(QColor(0xc6, 0x28, 0x28));
        p.drawText(QRectF(f.plot.left() + 8, f.y(l.dev_dps) - 20, f.plot.width() - 16, 18), Qt::AlignLeft | Qt::AlignBottom, l.label);
    }
    for (const AllanSeries &s : series_) {
        QPainterPath path;
        std::vector<QPointF> dots;
        for (const DevPoint &pt : s.points) {
            if (!usable(pt))
                continue;
            const QPointF q(f.x(pt.tau_s), f.y(pt.dev));
            path.elementCount() == 0 ? path.moveTo(q) : path.lineTo(q);
            dots.push_back(q);
            if (!s.line_only && pt.ci_lo > 0 && pt.ci_hi > pt.ci_lo) {
                QColor bc = s.color;
                bc.setAlpha(170);
                p.setPen(QPen(bc, 1.2));
                const double x = q.x(), y0 = f.y(pt.ci_lo), y1 = f.y(pt.ci_hi);
                p.drawLine(QPointF(x, y0), QPointF(x, y1));
                p.drawLine(QPointF(x - 3.5, y0), QPointF(x + 3.5, y0));
                p.drawLine(QPointF(x - 3.5, y1), QPointF(x + 3.5, y1));
            }
        }
        p.setPen(QPen(s.color, s.line_only ? 2.2 : 1.8));
        p.setBrush(Qt::NoBrush);
        p.drawPath(path);
        if (!s.line_only) {
            p.setPen(Qt::NoPen);
            p.setBrush(s.color);
            for (const QPointF &q : dots)
                p.drawEllipse(q, 3.2, 3.2);
        }
    }
}

// A dashed vertical line per marker, its label in a box near the top,
// stepped down when two would overlap.
void AllanPlot::paintMarkers(QPainter &p, const Frame &f) const
{
    const std::vector<double> xs = markerXs();
    double last_right = -1e9;
    int level = 0;
    for (std::size_t i = 0; i < markers_.size(); ++i) {
        const double x = xs[i];
        p.setPen(QPen(markerColor(), 2, Qt::DashLine));
        p.drawLine(QPointF(x, f.plot.top()), QPointF(x, f.plot.bottom()));
        const QString text = markers_[i].label;
        const double w = p.fontMetrics().horizontalAdvance(text) + 12;
        level = (x + 4 < last_right) ? level + 1 : 0;
        double bx = x + 4;
        if (bx + w > f.plot.right())
            bx = x - 4 - w;
        const QRectF lb(bx, f.plot.top() + 6 + level * 24, w, 20);
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(255, 255, 255, 230));
        p.drawRoundedRect(lb, 4, 4);
        p.setPen(markerColor());
        p.drawText(lb, Qt::AlignCenter, text);
        last_right = std::max(last_right, lb.right());
    }
}

// The legend, right of the plot.
void AllanPlot::paintLegend(QPainter &p, const QRectF &plot, const QFont &base) const
{
    const double lx = plot.right() + 16;
    double ly = plot.top();
    QFont bold = base;
    bold.setBold(true);
    QFont small = base;
    small.setPixelSize(12);
    for (const AllanSeries &s : series_) {
        p.setPen(QPen(s.color, 3));
        p.drawLine(QPointF(lx, ly + 9), QPointF(lx + 18, ly + 9));
        if (!s.line_only) {
            p.setPen(Qt::NoPen);
            p.setBrush(s.color);
            p.drawEllipse(QPointF(lx + 9, ly + 9), 3.2, 3.2);
            p.setBrush(Qt::NoBrush);
        }
        p.setFont(bold);
        p.setPen(kInk);
        p.drawText(QRectF(lx + 26, ly, kRight - 44, 18), Qt::AlignLeft | Qt::AlignVCenter, s.label);
        ly += 19;
        if (!s.detail.isEmpty()) {
            p.setFont(small);
            p.setPen(kMuted);
            const QRectF dr(lx + 26, ly, kRight - 44, 34);
            p.drawText(dr, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, s.detail);
            ly += p.fontMetrics().boundingRect(dr.toRect(), Qt::AlignLeft | Qt::TextWordWrap, s.detail).height();
        }
        ly += 10;
    }
    p.setFont(small);
    auto legendLine = [&](const QPen &pen, const QString &text) {
        p.setPen(pen);
        p.drawLine(QPointF(lx, ly + 8), QPointF(lx + 18, ly + 8));
        p.setPen(kMuted);
        const QRectF r(lx + 26, ly, kRight - 44, 34);
        p.drawText(r, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, text);
        ly += std::max(18, p.fontMetrics().boundingRect(r.toRect(), Qt::AlignLeft | Qt::TextWordWrap, text).height()) + 6;
    };
    bool any_fit = false, any_bars = false;
    for (const AllanSeries &s : series_) {
        any_fit = any_fit || (s.terms && s.terms->fit);
        any_bars = any_bars || !s.line_only;
    }
    if (any_fit) {
        legendLine(QPen(kMuted, 1.3, Qt::DashLine), tr("fitted terms: ARW, bias instability, RRW"));
        legendLine(QPen(kMuted, 1.6, Qt::DotLine), tr("fitted model (sum)"));
    }
    if (!markers_.empty())
        legendLine(QPen(markerColor(), 2, Qt::DashLine), tr("averaging time"));
    if (!levels_.empty())
        legendLine(QPen(QColor(0xc6, 0x28, 0x28), 1.6, Qt::DashDotLine), tr("noise limit"));
    if (any_bars) {
        p.setPen(kMuted);
        p.drawText(QRectF(lx, ly, kRight - 28, 34), Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap,
                   tr("bars: 68.3 % confidence interval"));
    }
}

}  // namespace imualign::ui
