// The thermal model plot shared by the certificate and the GUI (thermal_plot.h).
#include "imualign/report/thermal_plot.h"

#include "report_layout.h"

#include "imualign/core/alignment.h"
#include "imualign/report/report_data.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <limits>

namespace imualign::report {
namespace {

const char *kAxes = "xyz";

const QColor kColors[6] = {QColor(0x1f, 0x77, 0xb4), QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c),
                           QColor(0x94, 0x67, 0xbd), QColor(0xff, 0x7f, 0x0e), QColor(0x17, 0xbe, 0xcf)};
using palette::kInk;
using palette::kMuted;
const QColor kGrid(0xe6, 0xe9, 0xee);

double niceStep(double range, int ticks)
{
    const double raw = std::max(range, 1e-300) / ticks;
    const double e = std::pow(10.0, std::floor(std::log10(raw)));
    const double f = raw / e;
    return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * e;
}

// Component `k` of a quantity: bias axis k, scale error of gyro k, angle k of the six (xy xz yx yz zx zy).
std::pair<int, int> angleIndex(int k)
{
    static const int ij[6][2] = {{0, 1}, {0, 2}, {1, 0}, {1, 2}, {2, 0}, {2, 1}};
    return {ij[k][0], ij[k][1]};
}

double valueOf(ThermalQuantity q, int k, const Eigen::Vector3d &bias, const MisalignmentDecomposition &d)
{
    if (q == ThermalQuantity::Bias)
        return bias(k);
    if (q == ThermalQuantity::Scale)
        return d.scale_error_ppm(k);
    const auto [i, j] = angleIndex(k);
    return d.phi_deg(i, j);
}

double sigmaOf(ThermalQuantity q, int k, const Eigen::Vector3d &bias_sigma, const MisalignmentDecomposition &d)
{
    if (q == ThermalQuantity::Bias)
        return bias_sigma(k);
    if (q == ThermalQuantity::Scale)
        return d.scale_error_u_ppm(k);
    const auto [i, j] = angleIndex(k);
    return d.phi_u_deg(i, j);
}

QString seriesName(ThermalQuantity q, int k)
{
    if (q == ThermalQuantity::Angle) {
        const auto [i, j] = angleIndex(k);
        return QStringLiteral("phi_%1%2").arg(QChar(kAxes[i])).arg(QChar(kAxes[j]));
    }
    return QStringLiteral("%1 %2").arg(q == ThermalQuantity::Bias ? QStringLiteral("bias") : QStringLiteral("gyro")).arg(QChar(kAxes[k]));
}

ThermalAxes axesFor(const std::vector<ThermalSeries> &series, const QRectF &plot)
{
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
    for (const ThermalSeries &s : series) {
        for (const QPointF &q : s.curve)
            x0 = std::min(x0, q.x()), x1 = std::max(x1, q.x()), y0 = std::min(y0, q.y()), y1 = std::max(y1, q.y());
        for (const ThermalMarker &m : s.points)
            x0 = std::min(x0, m.t_c), x1 = std::max(x1, m.t_c), y0 = std::min(y0, m.value - kCoverageFactor * m.u),
            y1 = std::max(y1, m.value + kCoverageFactor * m.u);
    }
    if (!(x1 > x0))
        x0 = (std::isfinite(x0) ? x0 : 0) - 1, x1 = x0 + 2;
    if (!(y1 > y0)) {
        if (!std::isfinite(y0))
            y0 = y1 = 0;
        const double pad = std::max(std::abs(y0) * 1e-3, 1e-12);
        y0 -= pad, y1 += pad;
    }
    ThermalAxes a;
    a.plot = plot;
    a.xs = niceStep(x1 - x0, 6);
    a.ys = niceStep(y1 - y0, 5);
    a.x0 = std::floor(x0 / a.xs) * a.xs, a.x1 = std::ceil(x1 / a.xs) * a.xs;
    a.y0 = std::floor(y0 / a.ys) * a.ys, a.y1 = std::ceil(y1 / a.ys) * a.ys;
    return a;
}

void drawGrid(PlotCanvas &c, const ThermalAxes &a, const QString &x_label, double s)
{
    const QFont f = c.font(6.5 * s);
    for (int k = 0; a.x0 + k * a.xs <= a.x1 + a.xs * 1e-9; ++k) {
        const double t = a.x0 + k * a.xs;
        c.line(QPointF(a.X(t), a.plot.top()), QPointF(a.X(t), a.plot.bottom()), 0.3 * s, kGrid);
        c.text(QRectF(a.X(t) - 20 * s, a.plot.bottom() + 3 * s, 40 * s, 9 * s), Qt::AlignHCenter | Qt::AlignTop, QString::number(t, 'g', 4), f, kInk);
    }
    for (int k = 0; a.y0 + k * a.ys <= a.y1 + a.ys * 1e-9; ++k) {
        const double v = a.y0 + k * a.ys;
        c.line(QPointF(a.plot.left(), a.Y(v)), QPointF(a.plot.right(), a.Y(v)), 0.3 * s, kGrid);
        c.text(QRectF(a.plot.left() - 54 * s, a.Y(v) - 5 * s, 50 * s, 10 * s), Qt::AlignRight | Qt::AlignVCenter,
               QString::number(std::abs(v) < a.ys * 1e-9 ? 0.0 : v, 'g', 4), f, kInk);
    }
    c.frame(a.plot, 0.6 * s, kInk);
    c.text(QRectF(a.plot.left(), a.plot.bottom() + 12 * s, a.plot.width(), 9 * s), Qt::AlignHCenter | Qt::AlignTop, x_label, f, kMuted);
}

void drawSeries(PlotCanvas &c, const ThermalAxes &a, const ThermalSeries &series, double s)
{
    std::vector<QPointF> curve;
    for (const QPointF &q : series.curve)
        curve.emplace_back(a.X(q.x()), a.Y(q.y()));
    c.polyline(curve, 0.8 * s, series.color);
    for (const ThermalMarker &m : series.points) {
        const double x = a.X(m.t_c), y = a.Y(m.value);
        const double ylo = a.Y(m.value - kCoverageFactor * m.u), yhi = a.Y(m.value + kCoverageFactor * m.u);
        c.line(QPointF(x, ylo), QPointF(x, yhi), 0.5 * s, series.color);
        c.line(QPointF(x - 2 * s, ylo), QPointF(x + 2 * s, ylo), 0.5 * s, series.color);
        c.line(QPointF(x - 2 * s, yhi), QPointF(x + 2 * s, yhi), 0.5 * s, series.color);
        if (m.held_out)
            c.frame(QRectF(x - 3 * s, y - 3 * s, 6 * s, 6 * s), 0.9 * s, series.color);
        else
            c.fill(QRectF(x - 2 * s, y - 2 * s, 4 * s, 4 * s), series.color);
    }
}

}  // namespace

std::vector<ThermalSeries> thermalSeries(const UnitThermal &t, ThermalQuantity quantity)
{
    const int n = quantity == ThermalQuantity::Angle ? 6 : 3;
    std::vector<ThermalSeries> out(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k)
        out[std::size_t(k)] = ThermalSeries{seriesName(quantity, k), kColors[k], {}, {}};
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const UnitThermalPoint &p : t.points) {
        if (!p.has_estimate)
            continue;
        lo = std::min(lo, p.point.temperature_c), hi = std::max(hi, p.point.temperature_c);
        const MisalignmentDecomposition d = decomposeResponse(p.point.M, p.point.M_sigma);
        for (int k = 0; k < n; ++k)
            out[std::size_t(k)].points.push_back({p.point.temperature_c, valueOf(quantity, k, p.point.bias_dps, d),
                                                  sigmaOf(quantity, k, p.point.bias_sigma_dps, d), p.held_out});
    }
    if (t.model && hi >= lo) {
        lo = std::min(lo, t.model->t_min_c), hi = std::max(hi, t.model->t_max_c);
        const int steps = 48;
        for (int s = 0; s <= steps; ++s) {
            const double temp = lo + (hi - lo) * s / steps;
            const ThermalEvaluation e = t.model->evaluate(temp);
            const MisalignmentDecomposition d = decomposeResponse(e.M, Eigen::Matrix3d::Zero());
            for (int k = 0; k < n; ++k)
                out[std::size_t(k)].curve.emplace_back(temp, valueOf(quantity, k, e.bias_dps, d));
        }
    }
    return out;
}

ThermalAxes drawThermalPlot(PlotCanvas &c, const QRectF &box, const std::vector<ThermalSeries> &series, const ThermalPlotText &text, double s)
{
    const double legend_w = 100 * s, left = 58 * s;
    const ThermalAxes a = axesFor(series, QRectF(box.left() + left, box.top() + 2 * s, box.width() - left - legend_w, box.height() - 24 * s));
    drawGrid(c, a, text.x_label, s);
    for (const ThermalSeries &one : series)
        drawSeries(c, a, one, s);
    const QFont f = c.font(6.5 * s);
    double y = a.plot.top() + 2 * s;
    for (const ThermalSeries &one : series) {
        const double x = a.plot.right() + 10 * s;
        c.line(QPointF(x, y + 4 * s), QPointF(x + 14 * s, y + 4 * s), 1.2 * s, one.color);
        c.text(QRectF(x + 18 * s, y, legend_w - 30 * s, 9 * s), Qt::AlignLeft | Qt::AlignVCenter, one.name, f, kInk);
        y += 10 * s;
    }
    c.text(QRectF(a.plot.right() + 10 * s, y + 2 * s, legend_w - 12 * s, 30 * s), Qt::TextWordWrap | Qt::AlignLeft | Qt::AlignTop, text.note,
           c.font(6 * s), kMuted);
    return a;
}

QFont PainterCanvas::font(double size) const
{
    QFont f = base_;
    f.setPointSizeF(size);
    return f;
}

void PainterCanvas::text(const QRectF &r, int flags, const QString &s, const QFont &f, const QColor &c)
{
    p_.setFont(f);
    p_.setPen(c);
    p_.drawText(r, flags, s);
}

void PainterCanvas::line(const QPointF &a, const QPointF &b, double width, const QColor &c)
{
    QPen pen(c, width);
    pen.setCapStyle(Qt::FlatCap);
    p_.setPen(pen);
    p_.drawLine(a, b);
}

void PainterCanvas::polyline(const std::vector<QPointF> &points, double width, const QColor &c)
{
    if (points.size() < 2)
        return;
    QPainterPath path(points.front());
    for (std::size_t k = 1; k < points.size(); ++k)
        path.lineTo(points[k]);
    p_.setPen(QPen(c, width, Qt::SolidLine, Qt::FlatCap, Qt::RoundJoin));
    p_.setBrush(Qt::NoBrush);
    p_.drawPath(path);
}

void PainterCanvas::fill(const QRectF &r, const QColor &c) { p_.fillRect(r, c); }

void PainterCanvas::frame(const QRectF &r, double width, const QColor &c)
{
    p_.setPen(QPen(c, width));
    p_.setBrush(Qt::NoBrush);
    p_.drawRect(r);
}

}  // namespace imualign::report
