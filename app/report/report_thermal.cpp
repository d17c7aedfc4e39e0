// A thermal unit's certificate section: plots of bias, scale error and
// misalignment against temperature (model curves, per-set-point estimates
// with U = k u error bars, the held-out point open: thermal_plot.h, shared
// with the GUI's engineering view), the table of estimates,
// the held-out check, and the record's canonical lines.
#include "report_thermal.h"

#include "report_pages.h"

#include "imualign/report/thermal_plot.h"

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

// The certificate's page as the shared plot's canvas (points, no-ops in the dry pass).
class PageCanvas final : public PlotCanvas {
public:
    explicit PageCanvas(PageLayout &l) : l_(l) {}
    QFont font(double size) const override { return l_.font(size); }
    void text(const QRectF &r, int flags, const QString &s, const QFont &f, const QColor &c) override { l_.text(r, flags, s, f, c); }
    void line(const QPointF &a, const QPointF &b, double width, const QColor &c) override { l_.line(a, b, width, c); }
    void polyline(const std::vector<QPointF> &points, double width, const QColor &c) override { l_.polyline(points, width, c); }
    void fill(const QRectF &r, const QColor &c) override { l_.fill(r, c); }
    void frame(const QRectF &r, double width, const QColor &c) override { l_.frame(r, width, c); }

private:
    PageLayout &l_;
};

// One plot at the cursor: title, then the shared plot (grid, curves, points, legend on the right).
void plot(PageLayout &l, const QString &title, const std::vector<ThermalSeries> &series, double height)
{
    l.ensure(height + 14);
    l.text(QRectF(l.left(), l.y, l.width(), 11), Qt::AlignLeft | Qt::AlignVCenter, title, l.font(8, true), kBrand);
    l.y += 13;
    const QRectF box(l.left(), l.y, l.width(), height);
    l.y += height + 4;
    PageCanvas canvas(l);
    drawThermalPlot(canvas, box, series,
                    {QStringLiteral("temperature (deg C)"), QStringLiteral("line: model; filled: fitted; open: held out; bars: U (k = 2)")});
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
    plot(l, QStringLiteral("Bias against temperature (deg/s)"), thermalSeries(t, ThermalQuantity::Bias), 150);
    plot(l, QStringLiteral("Scale error against temperature (ppm)"), thermalSeries(t, ThermalQuantity::Scale), 150);
    plot(l, QStringLiteral("Misalignment against temperature (deg)"), thermalSeries(t, ThermalQuantity::Angle), 150);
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
