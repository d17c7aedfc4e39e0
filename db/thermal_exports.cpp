// The export forms of a unit's thermal record (docs/records.md, "Thermal
// records"): JSON in full, CSV columns, and the C header's constants with its
// evaluation functions. Numbers with 17 significant digits (exact round trip).
#include "thermal_records.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>

namespace imualign::db::detail {
namespace {

QString num(double v) { return QString::number(v, 'g', 17); }

QJsonArray vectorJson(const Eigen::VectorXd &v)
{
    QJsonArray a;
    for (Eigen::Index i = 0; i < v.size(); ++i)
        a.append(v(i));
    return a;
}

QJsonValue optionalJson(const std::optional<double> &v) { return v ? QJsonValue(*v) : QJsonValue(QJsonValue::Null); }

QJsonObject pointJson(const UnitThermalPoint &p)
{
    QJsonObject o{{"step", p.step},
                  {"held_out", p.held_out},
                  {"has_estimate", p.has_estimate},
                  {"problem", QString::fromStdString(p.problem)},
                  {"temperature_c", p.point.temperature_c},
                  {"chamber_c", p.chamber_c},
                  {"sensor_flagged", p.sensor_flagged}};
    if (p.has_estimate) {
        const Eigen::Vector3d &b = p.point.bias_dps, &bs = p.point.bias_sigma_dps;
        o[QStringLiteral("M")] = matrixJson(p.point.M);
        o[QStringLiteral("M_sigma")] = matrixJson(p.point.M_sigma);
        o[QStringLiteral("bias_dps")] = QJsonArray{b(0), b(1), b(2)};
        o[QStringLiteral("bias_sigma_dps")] = QJsonArray{bs(0), bs(1), bs(2)};
    }
    return o;
}

QJsonObject modelJson(const ThermalModel &m)
{
    QJsonArray quantities;
    for (int q = 0; q < kThermalQuantities; ++q) {
        const QuantityFit &f = m.fits[std::size_t(q)];
        QJsonArray cov;
        for (Eigen::Index i = 0; i < f.cov.rows(); ++i)
            cov.append(vectorJson(f.cov.row(i).transpose()));
        quantities.append(QJsonObject{{"name", thermalQuantityName(q)}, {"coefficients", vectorJson(f.coef)},
                                      {"covariance", cov}, {"chi2", f.chi2}, {"dof", f.dof}});
    }
    return QJsonObject{{"order", m.order},         {"t_ref_c", m.t_ref_c}, {"t_scale_c", m.t_scale_c},
                       {"t_min_c", m.t_min_c},     {"t_max_c", m.t_max_c}, {"quantities", quantities}};
}

QJsonValue heldOutJson(const std::optional<HeldOutCheck> &h)
{
    if (!h)
        return QJsonValue(QJsonValue::Null);
    QJsonArray diff, sigma;
    for (int q = 0; q < kThermalQuantities; ++q) {
        diff.append(h->difference[std::size_t(q)]);
        sigma.append(h->sigma[std::size_t(q)]);
    }
    return QJsonObject{{"temperature_c", h->temperature_c}, {"extrapolated", h->extrapolated},
                       {"max_abs_normalized", h->max_abs_normalized}, {"difference", diff}, {"sigma", sigma}};
}

// The evaluation functions of the C header; `P` is the identifiers' prefix
// IMUALIGN_<ID>_THERMAL, `f` the functions' imualign_<ID>_thermal.
QString cFunctions(const QString &P, const QString &f)
{
    QString c;
    c += QStringLiteral("/* M(T) and bias(T) at t_c deg C, exactly as imualign's ThermalModel::evaluate: x = (t_c - %1_T_REF_C) /\n"
                        " * %1_T_SCALE_C, each quantity q = sum_j %1_COEF[q][j] x^j (powers by repeated multiplication).\n"
                        " * Writes m[3][3] (row-major, g = M w + b) and bias_dps[3]; no allocation. Returns 0 inside the fitted\n"
                        " * range %1_T_MIN_C..%1_T_MAX_C, 1 outside it (extrapolated: the values are written all the same). */\n")
             .arg(P);
    c += QStringLiteral("static inline int %1_response(double t_c, double m[3][3], double bias_dps[3])\n{\n"
                        "    const double x = (t_c - %2_T_REF_C) / %2_T_SCALE_C;\n"
                        "    int q, j;\n"
                        "    for (q = 0; q < 12; ++q) {\n"
                        "        double v = 0.0, p = 1.0;\n"
                        "        for (j = 0; j <= %2_ORDER; ++j) {\n"
                        "            v += %2_COEF[q][j] * p;\n"
                        "            p *= x;\n"
                        "        }\n"
                        "        if (q < 9)\n            m[q / 3][q % 3] = v;\n        else\n            bias_dps[q - 9] = v;\n"
                        "    }\n"
                        "    return (t_c < %2_T_MIN_C || t_c > %2_T_MAX_C) ? 1 : 0;\n}\n\n")
             .arg(f, P);
    c += QStringLiteral("/* M(T)^-1 and bias(T), to correct a reading at t_c: w_dps = minv * (g_dps - bias_dps). Returns as\n"
                        " * %1_response, or -1 when M(T) is singular (minv not written). */\n")
             .arg(f);
    c += QStringLiteral("static inline int %1_alignment(double t_c, double minv[3][3], double bias_dps[3])\n{\n"
                        "    double m[3][3], cof[3][3], det;\n"
                        "    int i, j;\n"
                        "    const int range = %1_response(t_c, m, bias_dps);\n"
                        "    for (i = 0; i < 3; ++i)\n"
                        "        for (j = 0; j < 3; ++j)\n"
                        "            cof[i][j] = m[(i + 1) % 3][(j + 1) % 3] * m[(i + 2) % 3][(j + 2) % 3] -\n"
                        "                        m[(i + 1) % 3][(j + 2) % 3] * m[(i + 2) % 3][(j + 1) % 3];\n"
                        "    det = m[0][0] * cof[0][0] + m[0][1] * cof[0][1] + m[0][2] * cof[0][2];\n"
                        "    if (!(det < 0.0 || det > 0.0))\n        return -1;\n"
                        "    for (i = 0; i < 3; ++i)\n"
                        "        for (j = 0; j < 3; ++j)\n"
                        "            minv[i][j] = cof[j][i] / det;\n"
                        "    return range;\n}\n\n")
             .arg(f);
    return c;
}

}  // namespace

QJsonArray matrixJson(const Eigen::Matrix3d &m)
{
    QJsonArray rows;
    for (int i = 0; i < 3; ++i)
        rows.append(QJsonArray{m(i, 0), m(i, 1), m(i, 2)});
    return rows;
}

QJsonObject thermalJson(const UnitThermal &t)
{
    QJsonArray points;
    for (const UnitThermalPoint &p : t.points)
        points.append(pointJson(p));
    return QJsonObject{
        {"convention", QStringLiteral("x = (T_c - t_ref_c) / t_scale_c; quantity(T) = sum_j coefficients[j] x^j; quantities m11..m33 "
                                      "(M row-major, g_dps = M w_dps + bias_dps) and bias_x_dps..bias_z_dps; covariance of the "
                                      "coefficients; per-set-point sigmas are 1 sigma")},
        {"model", t.model ? QJsonValue(modelJson(*t.model)) : QJsonValue(QJsonValue::Null)},
        {"model_problem", QString::fromStdString(t.model_problem)},
        {"points", points},
        {"held_out", heldOutJson(t.held_out)},
        {"held_out_residual_deg", optionalJson(t.held_out_residual_deg)},
        {"held_out_residual_u_deg", optionalJson(t.held_out_residual_u_deg)}};
}

void appendThermalCsv(const UnitThermal &t, QStringList &header, QStringList &row)
{
    const ThermalModel *m = t.model ? &*t.model : nullptr;
    header << QStringLiteral("thermal_order") << QStringLiteral("thermal_t_ref_c") << QStringLiteral("thermal_t_scale_c")
           << QStringLiteral("thermal_t_min_c") << QStringLiteral("thermal_t_max_c");
    if (m)
        row << QString::number(m->order) << num(m->t_ref_c) << num(m->t_scale_c) << num(m->t_min_c) << num(m->t_max_c);
    else
        row << QString() << QString() << QString() << QString() << QString();
    for (int q = 0; m && q < kThermalQuantities; ++q) {
        const QuantityFit &f = m->fits[std::size_t(q)];
        for (int j = 0; j <= m->order; ++j) {
            const QString name = QStringLiteral("%1_c%2").arg(thermalQuantityName(q)).arg(j);
            header << name << name + QStringLiteral("_u");
            row << num(f.coef(j)) << num(std::sqrt(std::max(0.0, f.cov(j, j))));
        }
    }
    header << QStringLiteral("thermal_held_out_c") << QStringLiteral("thermal_held_out_residual_deg");
    row << (t.held_out ? num(t.held_out->temperature_c) : QString())
        << (t.held_out_residual_deg ? num(*t.held_out_residual_deg) : QString());
}

QString thermalCHeader(const UnitThermal &t, const QString &id)
{
    if (!t.model)
        return {};
    const ThermalModel &m = *t.model;
    const QString P = QStringLiteral("IMUALIGN_%1_THERMAL").arg(id);
    QString h = QStringLiteral("/* Temperature model: each quantity q(T) = sum_{j=0..%1_ORDER} %1_COEF[q][j] x^j, with\n"
                               " * x = (T_c - %1_T_REF_C) / %1_T_SCALE_C; q = 0..8 the response matrix M row-major (g = M w + b),\n"
                               " * q = 9..11 the bias x, y, z in deg/s. Fitted over %1_T_MIN_C..%1_T_MAX_C deg C. */\n")
                    .arg(P);
    h += QStringLiteral("#define %1_ORDER %2\n").arg(P).arg(m.order);
    for (const auto &[name, v] : {std::pair{"T_REF_C", m.t_ref_c}, std::pair{"T_SCALE_C", m.t_scale_c},
                                  std::pair{"T_MIN_C", m.t_min_c}, std::pair{"T_MAX_C", m.t_max_c}})
        h += QStringLiteral("static const double %1_%2 = %3;\n").arg(P, QLatin1String(name), num(v));
    QStringList rows;
    for (int q = 0; q < kThermalQuantities; ++q) {
        QStringList c;
        for (int j = 0; j <= m.order; ++j)
            c << num(m.fits[std::size_t(q)].coef(j));
        rows << QStringLiteral("    {%1}  /* %2 */").arg(c.join(QStringLiteral(", ")), thermalQuantityName(q));
    }
    h += QStringLiteral("static const double %1_COEF[12][%1_ORDER + 1] = {\n%2\n};\n\n").arg(P, rows.join(QStringLiteral(",\n")));
    return h + cFunctions(P, QStringLiteral("imualign_%1_thermal").arg(id));
}

}  // namespace imualign::db::detail
