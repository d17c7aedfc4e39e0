#include "imualign/ui/soak_view.h"

#include "imualign/ui/operator_text.h"

#include "plot_ticks.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPainter>
#include <QPainterPath>
#include <QStyle>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace imualign::ui {
namespace {

const QColor kUnitColor[8] = {QColor(0x26, 0x80, 0xc2), QColor(0xd6, 0x45, 0x45), QColor(0x1b, 0x87, 0x3f), QColor(0x94, 0x67, 0xbd),
                              QColor(0xc7, 0x77, 0x00), QColor(0x17, 0xa2, 0xb8), QColor(0x8c, 0x56, 0x4b), QColor(0xe3, 0x77, 0xc2)};
const QColor kChamberColor(0x24, 0x3b, 0x53);
const QColor kBandColor(0x1b, 0x87, 0x3f, 40);
const QColor kGridColor(0xe4, 0xe9, 0xf0);
const QColor kTextColor(0x52, 0x60, 0x6d);

QString celsius(double v, int decimals) { return QLocale().toString(v, 'f', decimals).replace(QLatin1Char('-'), QChar(0x2212)); }

// Keeps a trace under SoakPlot::kMaxPoints: every other point of it dropped (the
// shape of a soak changes over minutes; the newest point always stays).
void append(QVector<QPointF> &trace, QPointF p)
{
    if (trace.size() >= SoakPlot::kMaxPoints) {
        QVector<QPointF> thin;
        thin.reserve(trace.size() / 2 + 1);
        for (qsizetype i = 0; i < trace.size(); i += 2)
            thin.push_back(trace[i]);
        trace.swap(thin);
    }
    trace.push_back(p);
}

}  // namespace

SoakPlot::SoakPlot(QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("soakPlot"));
    setMinimumHeight(60);  // the rest of the operator's screen; the live plots have none
    setAttribute(Qt::WA_OpaquePaintEvent);
}

void SoakPlot::setFailed(const QVector<int> &failed)
{
    failed_ = failed;
    update();
}

void SoakPlot::reset(const QStringList &unit_names)
{
    names_ = unit_names;
    chamber_.clear();
    units_.assign(std::size_t(unit_names.size()), {});
    holding_.clear();
    update();
}

void SoakPlot::add(const EngineEvent &e)
{
    set_point_c_ = e.set_point_c;
    tolerance_c_ = e.chamber_tolerance_c;
    stable_for_s_ = e.stable_for_s;
    const double t = std::max(0.0, e.soak_timeout_s - e.time_left_s);
    append(chamber_, QPointF(t, e.chamber_c));
    if (units_.size() < e.unit_c.size())
        units_.resize(e.unit_c.size());
    holding_.clear();
    for (std::size_t k = 0; k < e.unit_c.size(); ++k) {
        append(units_[k], QPointF(t, e.unit_c[k]));  // NaN: a gap
        // A unit without a reading this time cannot count as stable (the rule's own view); a failed one has left the rule.
        if (!failed_.contains(int(k)) && k < e.unit_stable.size() && !e.unit_stable[k])
            holding_.push_back(int(k));
    }
    update();
}

QRectF SoakPlot::plotRect() const { return QRectF(58, 10, std::max(10, width() - 58 - 230), std::max(10, height() - 10 - 30)); }

SoakPlot::Range SoakPlot::range() const
{
    double y0 = bandLowC(), y1 = bandHighC(), x1 = std::max(stable_for_s_, 10.0);
    auto take = [&](const QVector<QPointF> &trace) {
        for (const QPointF &p : trace) {
            x1 = std::max(x1, p.x());
            if (std::isfinite(p.y()))
                y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
        }
    };
    take(chamber_);
    for (const auto &u : units_)
        take(u);
    const double pad = std::max(0.5, (y1 - y0) * 0.08);
    return {0, x1 * 1.05, y0 - pad, y1 + pad};
}

QPointF SoakPlot::toPixel(double t_s, double c) const
{
    const QRectF pr = plotRect();
    const Range r = range();
    return {pr.left() + (t_s - r.x0) / (r.x1 - r.x0) * pr.width(), pr.bottom() - (c - r.y0) / (r.y1 - r.y0) * pr.height()};
}

void SoakPlot::drawTrace(QPainter &p, const QVector<QPointF> &trace, const Range &r, const QColor &c, double width) const
{
    const QRectF pr = plotRect();
    QPainterPath path;
    bool pen_down = false;
    for (const QPointF &q : trace) {
        if (!std::isfinite(q.y())) {
            pen_down = false;
            continue;
        }
        const QPointF d(pr.left() + (q.x() - r.x0) / (r.x1 - r.x0) * pr.width(), pr.bottom() - (q.y() - r.y0) / (r.y1 - r.y0) * pr.height());
        if (pen_down)
            path.lineTo(d);
        else
            path.moveTo(d);
        pen_down = true;
    }
    p.setPen(QPen(c, width));
    p.setBrush(Qt::NoBrush);
    p.drawPath(path);
}

void SoakPlot::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), Qt::white);
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF pr = plotRect();
    const Range r = range();
    auto X = [&](double t) { return pr.left() + (t - r.x0) / (r.x1 - r.x0) * pr.width(); };
    auto Y = [&](double c) { return pr.bottom() - (c - r.y0) / (r.y1 - r.y0) * pr.height(); };
    QFont f = font();
    f.setPointSizeF(9);
    p.setFont(f);
    const double ys = detail::niceCeil((r.y1 - r.y0) / 5), xs = detail::niceCeil((r.x1 - r.x0) / 6);
    for (double v = std::ceil(r.y0 / ys) * ys; v <= r.y1; v += ys) {
        p.setPen(kGridColor);
        p.drawLine(QPointF(pr.left(), Y(v)), QPointF(pr.right(), Y(v)));
        p.setPen(kTextColor);
        p.drawText(QRectF(0, Y(v) - 8, pr.left() - 6, 16), Qt::AlignRight | Qt::AlignVCenter, celsius(v, ys < 1 ? 1 : 0));
    }
    for (double t = 0; t <= r.x1; t += xs) {
        p.setPen(kGridColor);
        p.drawLine(QPointF(X(t), pr.top()), QPointF(X(t), pr.bottom()));
        p.setPen(kTextColor);
        p.drawText(QRectF(X(t) - 30, pr.bottom() + 2, 60, 14), Qt::AlignHCenter | Qt::AlignTop, OperatorText::minutesSeconds(t));
    }
    p.drawText(QRectF(pr.left(), pr.bottom() + 15, pr.width(), 14), Qt::AlignHCenter | Qt::AlignTop, tr("time in the soak (min:s)  ·  °C"));
    // The band: where the air must be; the set point dashed in it.
    p.fillRect(QRectF(QPointF(pr.left(), Y(bandHighC())), QPointF(pr.right(), Y(bandLowC()))), kBandColor);
    p.setPen(QPen(QColor(0x1b, 0x87, 0x3f), 1.2, Qt::DashLine));
    p.drawLine(QPointF(pr.left(), Y(set_point_c_)), QPointF(pr.right(), Y(set_point_c_)));
    for (std::size_t k = 0; k < units_.size(); ++k)
        drawTrace(p, units_[k], r, kUnitColor[k % 8], holding_.contains(int(k)) ? 2.6 : 1.6);
    drawTrace(p, chamber_, r, kChamberColor, 2.2);
    p.setPen(QColor(0xbc, 0xcc, 0xdc));
    p.drawRect(pr);
    // Legend on the right: the chamber, each unit (a unit holding the step says so).
    double ly = pr.top();
    auto legend = [&](const QColor &c, const QString &text, bool bold) {
        p.setPen(QPen(c, 2.4));
        p.drawLine(QPointF(pr.right() + 10, ly + 7), QPointF(pr.right() + 28, ly + 7));
        QFont lf = f;
        lf.setBold(bold);
        p.setFont(lf);
        p.setPen(bold ? QColor(0xc6, 0x28, 0x28) : kTextColor);
        p.drawText(QRectF(pr.right() + 32, ly, width() - pr.right() - 34, 14), Qt::AlignLeft | Qt::AlignVCenter, text);
        ly += 16;
    };
    legend(kChamberColor, tr("chamber air"), false);
    legend(QColor(0x1b, 0x87, 0x3f), tr("set point ± %1 °C").arg(celsius(tolerance_c_, 1)), false);
    for (std::size_t k = 0; k < units_.size(); ++k)
        legend(kUnitColor[k % 8], k < std::size_t(names_.size()) ? names_[qsizetype(k)] : tr("Slot %1").arg(k + 1), holding_.contains(int(k)));
}

SoakPanel::SoakPanel(QWidget *parent) : QFrame(parent)
{
    setObjectName(QStringLiteral("panel"));
    auto *body = new QVBoxLayout(this);
    body->setContentsMargins(16, 10, 16, 12);
    body->setSpacing(6);
    // One line above the plot (where it stands, the time left), what holds the step under it.
    auto *above = new QHBoxLayout;
    headline_ = new QLabel(this);
    headline_->setObjectName(QStringLiteral("soakHeadline"));
    time_ = new QLabel(this);
    time_->setObjectName(QStringLiteral("soakTime"));
    above->addWidget(headline_, 1);
    above->addWidget(time_, 0);
    body->addLayout(above);
    plot_ = new SoakPlot(this);
    body->addWidget(plot_, 1);
    holding_ = new QLabel(this);
    holding_->setObjectName(QStringLiteral("soakHolding"));
    holding_->setWordWrap(false);  // one line (the operator's screen is full); whole in the tooltip
    holding_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    body->addWidget(holding_);
}

void SoakPanel::startRun(const QStringList &unit_names)
{
    names_ = unit_names;
    step_ = -1;
    failed_.clear();
    plot_->setFailed(failed_);
    plot_->reset(names_);
    headline_->clear();
    time_->clear();
    holding_->clear();
}

QString SoakPanel::headline() const { return headline_->text(); }
QString SoakPanel::timeText() const { return time_->text(); }
QString SoakPanel::holdingText() const { return holding_->text(); }

void SoakPanel::unitFailed(int slot)
{
    failed_.push_back(slot);
    plot_->setFailed(failed_);
}

void SoakPanel::showSoak(const EngineEvent &e)
{
    if (e.thermal_step != step_) {
        step_ = e.thermal_step;
        plot_->reset(names_);
    }
    plot_->add(e);
    headline_->setText(tr("Set point %1 of %2: %3 °C  ·  chamber %4 °C  ·  stable %5 of %6")
                           .arg(e.thermal_step + 1)
                           .arg(e.thermal_steps)
                           .arg(celsius(e.set_point_c, 1), celsius(e.chamber_c, 1), OperatorText::minutesSeconds(e.stable_s),
                                OperatorText::minutesSeconds(e.stable_for_s)));
    time_->setText(tr("%1 left of %2 (the soak's timeout)").arg(OperatorText::minutesSeconds(e.time_left_s), OperatorText::minutesSeconds(e.soak_timeout_s)));
    QStringList why;
    if (!e.chamber_in_band)
        why << tr("the chamber air, %1 °C from the set point (band ± %2 °C)").arg(celsius(e.chamber_c - e.set_point_c, 1), celsius(e.chamber_tolerance_c, 1));
    // The unit changing fastest in words (it lags the chamber most), the others by name.
    QVector<int> units = plot_->holding();
    auto rate = [&](int k) { return std::size_t(k) < e.unit_rate_c_per_min.size() ? e.unit_rate_c_per_min[std::size_t(k)] : NAN; };
    std::stable_sort(units.begin(), units.end(), [&](int a, int b) { return std::abs(rate(a)) > std::abs(rate(b)); });  // NaN last
    auto name = [&](int k) { return k < names_.size() ? names_[k] : tr("Slot %1").arg(k + 1); };
    if (!units.isEmpty()) {
        const int k = units.front();
        const double c = e.unit_c[std::size_t(k)];
        if (!std::isfinite(c))
            why << tr("%1 gave no temperature this time").arg(name(k));
        else if (!std::isfinite(rate(k)))
            why << tr("%1 at %2 °C: too few readings for a rate yet").arg(name(k), celsius(c, 1));
        else
            why << tr("%1 at %2 °C changes %3 °C/min (limit %4)").arg(name(k), celsius(c, 1), celsius(rate(k), 2), celsius(e.unit_rate_limit_c_per_min, 2));
        QStringList others;
        for (qsizetype i = 1; i < units.size(); ++i)
            others << name(units[i]);
        if (!others.isEmpty())
            why << tr("also %1").arg(others.join(QStringLiteral(", ")));
    }
    if (holding_->property("holding").toBool() != !why.isEmpty()) {
        holding_->setProperty("holding", !why.isEmpty());  // red while something holds the step (the style sheet)
        holding_->style()->unpolish(holding_);
        holding_->style()->polish(holding_);
    }
    holding_->setToolTip(why.join(QStringLiteral("; ")));
    holding_->setText(why.isEmpty() ? tr("Everything within the rule: holding for %1 of %2").arg(OperatorText::minutesSeconds(e.stable_s), OperatorText::minutesSeconds(e.stable_for_s))
                                    : tr("Holding the step: %1").arg(why.join(QStringLiteral("; "))));
}

}  // namespace imualign::ui
