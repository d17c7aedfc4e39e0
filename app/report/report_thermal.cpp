// A thermal unit's certificate section: plots of bias, scale error and
// misalignment against temperature (model curves, per-set-point estimates
// with U = k u error bars, the held-out point open), the table of estimates,
// the held-out check, and the record's canonical lines.
#include "report_thermal.h"

#include "report_pages.h"

#include "imualign/core/alignment.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace imualign::report::thermal {
namespace {

using namespace palette;
using namespace pages;

const char *kAxes = "xyz";
const double kRadToDeg = 180.0 / M_PI;

QString num(double v) { return QString::number(v, 'g', 17); }

struct Marker {
    double t = 0, v = 0, u = 0;  // temperature, value, standard uncertainty
    bool held_out = false;
};

struct Series {
    QString name;
    QColor color;
    std::vector<QPointF> curve;  // (temperature, value) on the model
    std::vector<Marker> points;
};

enum class Kind { Bias, Scale, Angle };

const QColor kColors[6] = {QColor(0x1f, 0x77, 0xb4), QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c),
                           QColor(0x94, 0x67, 0xbd), QColor(0xff, 0x7f, 0x0e), QColor(0x17, 0xbe, 0xcf)};

double niceStep(double range, int ticks)
{
    const double raw = std::max(range, 1e-300) / ticks;
    const double e = std::pow(10.0, std::floor(std::log10(raw)));
    const double f = raw / e;
    return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * e;
}

// Component `k` of a quantity kind: bias axis k, scale error of gyro k, angle k of the six (xy xz yx yz zx zy).
std::pair<int, int> angleIndex(int k)
{
    static const int ij[6][2] = {{0, 1}, {0, 2}, {1, 0}, {1, 2}, {2, 0}, {2, 1}};
    return {ij[k][0], ij[k][1]};
}

double valueOf(Kind kind, int k, const Eigen::Vector3d &bias, const MisalignmentDecomposition &d)
{
    if (kind == Kind::Bias)
        return bias(k);
    if (kind == Kind::Scale)
        return d.scale_error_ppm(k);
    const auto [i, j] = angleIndex(k);
    return d.phi_deg(i, j);
}

double sigmaOf(Kind kind, int k, const Eigen::Vector3d &bias_sigma, const MisalignmentDecomposition &d)
{
    if (kind == Kind::Bias)
        return bias_sigma(k);
    if (kind == Kind::Scale)
        return d.scale_error_u_ppm(k);
    const auto [i, j] = angleIndex(k);
    return d.phi_u_deg(i, j);
}

QString seriesName(Kind kind, int k)
{
    if (kind == Kind::Angle) {
        const auto [i, j] = angleIndex(k);
        return QStringLiteral("phi_%1%2").arg(QChar(kAxes[i])).arg(QChar(kAxes[j]));
    }
    return QStringLiteral("%1 %2").arg(kind == Kind::Bias ? QStringLiteral("bias") : QStringLiteral("gyro")).arg(QChar(kAxes[k]));
}

// The model's curves and the estimates of one kind of quantity.
std::vector<Series> seriesOf(const UnitThermal &t, Kind kind)
{
    const int n = kind == Kind::Angle ? 6 : 3;
    std::vector<Series> out(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k)
        out[std::size_t(k)] = Series{seriesName(kind, k), kColors[k], {}, {}};
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const UnitThermalPoint &p : t.points) {
        if (!p.has_estimate)
            continue;
        lo = std::min(lo, p.point.temperature_c), hi = std::max(hi, p.point.temperature_c);
        const MisalignmentDecomposition d = decomposeResponse(p.point.M, p.point.M_sigma);
        for (int k = 0; k < n; ++k)
            out[std::size_t(k)].points.push_back({p.point.temperature_c, valueOf(kind, k, p.point.bias_dps, d),
                                                  sigmaOf(kind, k, p.point.bias_sigma_dps, d), p.held_out});
    }
    if (t.model && hi >= lo) {
        lo = std::min(lo, t.model->t_min_c), hi = std::max(hi, t.model->t_max_c);
        const int steps = 48;
        for (int s = 0; s <= steps; ++s) {
            const double temp = lo + (hi - lo) * s / steps;
            const ThermalEvaluation e = t.model->evaluate(temp);
            const MisalignmentDecomposition d = decomposeResponse(e.M, Eigen::Matrix3d::Zero());
            for (int k = 0; k < n; ++k)
                out[std::size_t(k)].curve.emplace_back(temp, valueOf(kind, k, e.bias_dps, d));
        }
    }
    return out;
}

struct Axes {
    QRectF plot;
    double x0 = 0, x1 = 1, y0 = 0, y1 = 1, xs = 1, ys = 1;  // ranges and tick steps
    double X(double t) const { return plot.left() + (t - x0) / (x1 - x0) * plot.width(); }
    double Y(double v) const { return plot.bottom() - (v - y0) / (y1 - y0) * plot.height(); }
};

Axes axesFor(const std::vector<Series> &series, const QRectF &plot)
{
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
    for (const Series &s : series) {
        for (const QPointF &q : s.curve)
            x0 = std::min(x0, q.x()), x1 = std::max(x1, q.x()), y0 = std::min(y0, q.y()), y1 = std::max(y1, q.y());
        for (const Marker &m : s.points)
            x0 = std::min(x0, m.t), x1 = std::max(x1, m.t), y0 = std::min(y0, m.v - kCoverageFactor * m.u),
            y1 = std::max(y1, m.v + kCoverageFactor * m.u);
    }
    if (!(x1 > x0))
        x0 -= 1, x1 += 1;
    if (!(y1 > y0)) {
        const double pad = std::max(std::abs(y0) * 1e-3, 1e-12);
        y0 -= pad, y1 += pad;
    }
    Axes a;
    a.plot = plot;
    a.xs = niceStep(x1 - x0, 6);
    a.ys = niceStep(y1 - y0, 5);
    a.x0 = std::floor(x0 / a.xs) * a.xs, a.x1 = std::ceil(x1 / a.xs) * a.xs;
    a.y0 = std::floor(y0 / a.ys) * a.ys, a.y1 = std::ceil(y1 / a.ys) * a.ys;
    return a;
}

void drawGrid(PageLayout &l, const Axes &a, const QString &x_label)
{
    const QFont f = l.font(6.5);
    const QColor grid(0xe6, 0xe9, 0xee);
    for (int k = 0; a.x0 + k * a.xs <= a.x1 + a.xs * 1e-9; ++k) {
        const double t = a.x0 + k * a.xs;
        l.line(QPointF(a.X(t), a.plot.top()), QPointF(a.X(t), a.plot.bottom()), 0.3, grid);
        l.text(QRectF(a.X(t) - 20, a.plot.bottom() + 3, 40, 9), Qt::AlignHCenter | Qt::AlignTop, QString::number(t, 'g', 4), f);
    }
    for (int k = 0; a.y0 + k * a.ys <= a.y1 + a.ys * 1e-9; ++k) {
        const double v = a.y0 + k * a.ys;
        l.line(QPointF(a.plot.left(), a.Y(v)), QPointF(a.plot.right(), a.Y(v)), 0.3, grid);
        l.text(QRectF(a.plot.left() - 54, a.Y(v) - 5, 50, 10), Qt::AlignRight | Qt::AlignVCenter,
               QString::number(std::abs(v) < a.ys * 1e-9 ? 0.0 : v, 'g', 4), f);
    }
    l.frame(a.plot, 0.6, kInk);
    l.text(QRectF(a.plot.left(), a.plot.bottom() + 12, a.plot.width(), 9), Qt::AlignHCenter | Qt::AlignTop, x_label, f, kMuted);
}

void drawSeries(PageLayout &l, const Axes &a, const Series &s)
{
    std::vector<QPointF> curve;
    for (const QPointF &q : s.curve)
        curve.emplace_back(a.X(q.x()), a.Y(q.y()));
    l.polyline(curve, 0.8, s.color);
    for (const Marker &m : s.points) {
        const double x = a.X(m.t), y = a.Y(m.v);
        const double ylo = a.Y(m.v - kCoverageFactor * m.u), yhi = a.Y(m.v + kCoverageFactor * m.u);
        l.line(QPointF(x, ylo), QPointF(x, yhi), 0.5, s.color);
        l.line(QPointF(x - 2, ylo), QPointF(x + 2, ylo), 0.5, s.color);
        l.line(QPointF(x - 2, yhi), QPointF(x + 2, yhi), 0.5, s.color);
        if (m.held_out)
            l.frame(QRectF(x - 3, y - 3, 6, 6), 0.9, s.color);
        else
            l.fill(QRectF(x - 2, y - 2, 4, 4), s.color);
    }
}

// One plot at the cursor: title, grid, curves, points, legend on the right.
void plot(PageLayout &l, const QString &title, const std::vector<Series> &series, double height)
{
    l.ensure(height + 14);
    l.text(QRectF(l.left(), l.y, l.width(), 11), Qt::AlignLeft | Qt::AlignVCenter, title, l.font(8, true), kBrand);
    l.y += 13;
    const double legend_w = 100;
    const QRectF box(l.left(), l.y, l.width(), height);
    const Axes a = axesFor(series, QRectF(box.left() + 58, box.top() + 2, box.width() - 58 - legend_w, box.height() - 24));
    l.y += height + 4;
    drawGrid(l, a, QStringLiteral("temperature (deg C)"));
    for (const Series &s : series)
        drawSeries(l, a, s);
    const QFont f = l.font(6.5);
    double y = a.plot.top() + 2;
    for (const Series &s : series) {
        const double x = a.plot.right() + 10;
        l.line(QPointF(x, y + 4), QPointF(x + 14, y + 4), 1.2, s.color);
        l.text(QRectF(x + 18, y, legend_w - 30, 9), Qt::AlignLeft | Qt::AlignVCenter, s.name, f);
        y += 10;
    }
    l.text(QRectF(a.plot.right() + 10, y + 2, legend_w - 12, 30), Qt::TextWordWrap | Qt::AlignLeft | Qt::AlignTop,
           QStringLiteral("line: model; filled: fitted; open: held out; bars: U (k = 2)"), l.font(6), kMuted);
}

const ThermalStepRecord *stepOf(const CertificateData &c, int index)
{
    const auto it = std::find_if(c.run.thermal_steps.begin(), c.run.thermal_steps.end(),
                                 [&](const ThermalStepRecord &s) { return s.index == index; });
    return it == c.run.thermal_steps.end() ? nullptr : &*it;
}

void estimatesTable(PageLayout &l, const CertificateData &c, const UnitThermal &t)
{
    std::vector<TableRow> rows;
    QStringList problems;
    for (const UnitThermalPoint &p : t.points) {
        const ThermalStepRecord *s = stepOf(c, p.step);
        QString role = !p.has_estimate ? QStringLiteral("no estimate") : p.held_out ? QStringLiteral("held out") : QStringLiteral("fitted");
        if (p.sensor_flagged)
            role += QStringLiteral(", sensor flagged");
        TableRow r{{s ? fx(s->set_point_c, 1) : QStringLiteral("-")}, {fx(p.point.temperature_c, 2)}, {fx(p.chamber_c, 2)},
                   {role, p.has_estimate ? (p.held_out ? kBrand : kInk) : kFail, p.held_out}};
        if (p.has_estimate) {
            const MisalignmentDecomposition d = decomposeResponse(p.point.M, p.point.M_sigma);
            for (int i = 0; i < 3; ++i)
                r.push_back({f6(p.point.bias_dps(i))});
            for (int i = 0; i < 3; ++i)
                r.push_back({fx(d.scale_error_ppm(i), 1)});
            r.push_back({fx(d.phi_deg.cwiseAbs().maxCoeff(), 4)});
        } else {
            r.insert(r.end(), 7, TableCell{QStringLiteral("-"), kMuted});
            problems << QStringLiteral("set point %1: %2").arg(s ? fx(s->set_point_c, 1) : QString::number(p.step), QString::fromStdString(p.problem));
        }
        rows.push_back(r);
    }
    std::vector<TableColumn> cols = {{QStringLiteral("Set point (\u00b0C)"), 44, Qt::AlignRight}, {QStringLiteral("Unit (\u00b0C)"), 40, Qt::AlignRight},
                                     {QStringLiteral("Chamber (\u00b0C)"), 44, Qt::AlignRight}, {QStringLiteral("Role"), 0, Qt::AlignLeft}};
    for (int i = 0; i < 3; ++i)
        cols.push_back({QStringLiteral("Bias %1 (deg/s)").arg(QChar(kAxes[i])), 46, Qt::AlignRight});
    for (int i = 0; i < 3; ++i)
        cols.push_back({QStringLiteral("Scale %1 (ppm)").arg(QChar(kAxes[i])), 40, Qt::AlignRight});
    cols.push_back({QStringLiteral("Max |phi| (deg)"), 44, Qt::AlignRight});
    l.table(cols, rows, 7);
    for (const QString &p : problems)
        l.paragraph(QStringLiteral("No estimate at ") + p, l.font(7.5), kFail);
}

// The held-out check: per quantity estimate - model with its U, in the
// certificate's units (scale ppm, angles deg, bias deg/s).
void heldOutTable(PageLayout &l, const UnitThermal &t)
{
    const HeldOutCheck &h = *t.held_out;
    l.paragraph(QStringLiteral("Held-out check at %1 \u00b0C (measured, not used in the fit%2): largest |estimate \u2212 model| / u = %3 "
                               "over the 12 quantities (u combines the estimate's and the model's uncertainty).%4")
                    .arg(fx(h.temperature_c, 2), h.extrapolated ? QStringLiteral(", outside the fitted range") : QString(),
                         fx(h.max_abs_normalized, 2),
                         t.held_out_residual_deg
                             ? QStringLiteral(" Residual misalignment after compensation with M(T)\u207b\u00b9: %1 deg (U = %2 deg, k = 2).")
                                   .arg(fx(*t.held_out_residual_deg, 5),
                                        t.held_out_residual_u_deg ? fx(kCoverageFactor * *t.held_out_residual_u_deg, 5) : QStringLiteral("-"))
                             : QString()),
                l.font(8));
    std::vector<TableRow> rows;
    for (int q = 0; q < kThermalQuantities; ++q) {
        const int i = q / 3, j = q % 3;
        const bool bias = q >= 9, diag = !bias && i == j;
        const double f = bias ? 1.0 : diag ? 1e6 : kRadToDeg;
        const QString what = bias ? QStringLiteral("bias %1 (deg/s)").arg(QChar(kAxes[q - 9]))
                             : diag ? QStringLiteral("scale %1 (ppm)").arg(QChar(kAxes[i]))
                                    : QStringLiteral("phi_%1%2 (deg)").arg(QChar(kAxes[i])).arg(QChar(kAxes[j]));
        const double d = h.difference[std::size_t(q)], s = h.sigma[std::size_t(q)];
        const int dec = bias ? 6 : diag ? 1 : 5;
        rows.push_back({{what}, {fx(f * d, dec)}, {fx(f * kCoverageFactor * s, dec), kMuted}, {fx(std::abs(d / s), 2), std::abs(d / s) > 3 ? kWarn : kInk}});
    }
    l.table({{QStringLiteral("Quantity"), 0, Qt::AlignLeft}, {QStringLiteral("Estimate \u2212 model"), 90, Qt::AlignRight},
             {QStringLiteral("U (k = 2)"), 80, Qt::AlignRight}, {QStringLiteral("|difference| / u"), 80, Qt::AlignRight}},
            rows, 7);
}

void modelSummary(PageLayout &l, const UnitThermal &t)
{
    const ThermalModel &m = *t.model;
    double worst = 0;
    for (const QuantityFit &f : m.fits)
        if (f.dof > 0)
            worst = std::max(worst, f.chi2 / f.dof);
    int fitted = 0;
    for (const UnitThermalPoint &p : t.points)
        fitted += p.has_estimate && !p.held_out ? 1 : 0;
    l.keyValues({{QStringLiteral("Model"), QStringLiteral("polynomial of order %1 in x = (T \u2212 %2 \u00b0C) / %3 \u00b0C, for each "
                                                         "element of M and each bias")
                                               .arg(m.order).arg(fx(m.t_ref_c, 3), fx(m.t_scale_c, 3))},
                 {QStringLiteral("Fitted"), QStringLiteral("%1 set points, %2 to %3 \u00b0C").arg(fitted).arg(fx(m.t_min_c, 2), fx(m.t_max_c, 2))},
                 {QStringLiteral("Fit quality"), m.fits[0].dof > 0 ? QStringLiteral("largest chi\u00b2/dof %1").arg(fx(worst, 2))
                                                                    : QStringLiteral("no degrees of freedom (as many set points as coefficients)")}},
                1, 62);
}

}  // namespace

bool hasThermal(const CertificateData &c) { return c.result.thermal.has_value(); }

void thermalSection(PageLayout &l, const CertificateData &c, int number)
{
    const UnitThermal &t = *c.result.thermal;
    l.heading(QStringLiteral("%1  Calibration over temperature").arg(number));
    l.paragraph(QStringLiteral("At each set point the chamber soaked until the unit's temperature was stable, then the rate profile "
                               "gave M and b at that temperature. Each element of M and each bias is fitted across the set points by "
                               "weighted least squares (weights 1/u\u00b2); one set point is held out and checked against the model. "
                               "Scale errors and angles below are those of M (before correction)."),
                l.font(7.5), kMuted);
    if (t.model)
        modelSummary(l, t);
    else
        l.paragraph(QStringLiteral("No temperature model: %1").arg(orDash(QString::fromStdString(t.model_problem))), l.font(8.5, true), kFail);
    plot(l, QStringLiteral("Bias against temperature (deg/s)"), seriesOf(t, Kind::Bias), 150);
    plot(l, QStringLiteral("Scale error against temperature (ppm)"), seriesOf(t, Kind::Scale), 150);
    plot(l, QStringLiteral("Misalignment against temperature (deg)"), seriesOf(t, Kind::Angle), 150);
    l.ensure(120);
    l.paragraph(QStringLiteral("Estimates per set point"), l.font(8, true), kBrand);
    estimatesTable(l, c, t);
    if (t.held_out) {
        l.ensure(210);
        heldOutTable(l, t);
    }
}

void thermalCanonical(const CertificateData &c, const std::function<void(const QString &, const QString &)> &line)
{
    if (!c.result.thermal)
        return;
    const UnitThermal &t = *c.result.thermal;
    auto name = [](int q) {
        return q >= 9 ? QStringLiteral("bias_%1_dps").arg(QChar(kAxes[q - 9])) : QStringLiteral("m%1%2").arg(q / 3 + 1).arg(q % 3 + 1);
    };
    auto flag = [](bool b) { return b ? QStringLiteral("1") : QStringLiteral("0"); };
    for (const ThermalStepRecord &s : c.run.thermal_steps) {
        const QString k = QStringLiteral("thermal_step%1_").arg(s.index);
        line(k + "set_point_c", num(s.set_point_c));
        line(k + "held_out", flag(s.held_out));
        line(k + "soak_s", num(s.soak_s));
        line(k + "chamber_c", num(s.chamber_c));
        line(k + "measure_s", num(s.measure_s));
    }
    for (const UnitThermalPoint &p : t.points) {
        const QString k = QStringLiteral("thermal_point%1_").arg(p.step);
        line(k + "held_out", flag(p.held_out));
        line(k + "has_estimate", flag(p.has_estimate));
        line(k + "problem", QString::fromStdString(p.problem));
        line(k + "temperature_c", num(p.point.temperature_c));
        line(k + "chamber_c", num(p.chamber_c));
        line(k + "sensor_flagged", flag(p.sensor_flagged));
        for (int q = 0; p.has_estimate && q < kThermalQuantities; ++q) {
            line(k + name(q), num(thermalValue(p.point, q)));
            line(k + name(q) + "_sigma", num(thermalSigma(p.point, q)));
        }
    }
    line(QStringLiteral("thermal_model_problem"), QString::fromStdString(t.model_problem));
    if (t.model) {
        const ThermalModel &m = *t.model;
        line(QStringLiteral("thermal_order"), QString::number(m.order));
        for (const auto &[key, v] : {std::pair{"t_ref_c", m.t_ref_c}, std::pair{"t_scale_c", m.t_scale_c},
                                     std::pair{"t_min_c", m.t_min_c}, std::pair{"t_max_c", m.t_max_c}})
            line(QStringLiteral("thermal_") + QLatin1String(key), num(v));
        for (int q = 0; q < kThermalQuantities; ++q) {
            const QuantityFit &f = m.fits[std::size_t(q)];
            const QString k = QStringLiteral("thermal_") + name(q);
            for (int i = 0; i <= m.order; ++i) {
                line(k + QStringLiteral("_c%1").arg(i), num(f.coef(i)));
                for (int j = 0; j <= m.order; ++j)
                    line(k + QStringLiteral("_cov%1%2").arg(i).arg(j), num(f.cov(i, j)));
            }
            line(k + "_chi2", num(f.chi2));
            line(k + "_dof", QString::number(f.dof));
        }
    }
    if (t.held_out) {
        line(QStringLiteral("thermal_held_out_temperature_c"), num(t.held_out->temperature_c));
        line(QStringLiteral("thermal_held_out_extrapolated"), flag(t.held_out->extrapolated));
        line(QStringLiteral("thermal_held_out_max_abs_normalized"), num(t.held_out->max_abs_normalized));
        for (int q = 0; q < kThermalQuantities; ++q) {
            line(QStringLiteral("thermal_held_out_") + name(q) + "_difference", num(t.held_out->difference[std::size_t(q)]));
            line(QStringLiteral("thermal_held_out_") + name(q) + "_sigma", num(t.held_out->sigma[std::size_t(q)]));
        }
    }
    line(QStringLiteral("thermal_held_out_residual_deg"), t.held_out_residual_deg ? num(*t.held_out_residual_deg) : QString());
    line(QStringLiteral("thermal_held_out_residual_u_deg"), t.held_out_residual_u_deg ? num(*t.held_out_residual_u_deg) : QString());
}

}  // namespace imualign::report::thermal
