#include "unit_table.h"
#include "imualign/core/numbering.h"

#include "cli_common.h"

namespace imualign::cli {
namespace {

const char *kAxes[3] = {"x", "y", "z"};

QString row(const Eigen::Matrix3d &m, int i, int decimals)
{
    return QStringLiteral("[ %1 %2 %3 ]").arg(fixed(m(i, 0), decimals), 10).arg(fixed(m(i, 1), decimals), 10).arg(fixed(m(i, 2), decimals), 10);
}

QString pm(double v, double u, int decimals)
{
    return fixed(v, decimals) + QStringLiteral(" +/- ") + fixed(u, decimals);
}

}  // namespace

QJsonArray matrixToJson(const Eigen::Matrix3d &m)
{
    QJsonArray rows;
    for (int i = 0; i < 3; ++i)
        rows.append(QJsonArray{m(i, 0), m(i, 1), m(i, 2)});
    return rows;
}

QJsonObject unitToJson(const UnitAnalysis &a, const ProfileLimits &limits)
{
    QJsonObject o{{"slot", a.slot},
                  {"serial", QString::fromStdString(a.serial)},
                  {"verdict", a.pass ? "pass" : "fail"},
                  {"reasons", [&] {
                       QJsonArray r;
                       for (const std::string &s : a.reasons)
                           r.append(QString::fromStdString(s));
                       return r;
                   }()},
                  {"has_matrix", a.has_matrix},
                  {"dropped_fraction", a.dropped_fraction}};
    if (!a.has_matrix)
        return o;
    const MisalignmentDecomposition &d = a.decomposition;
    QJsonObject angles, angles_u, scale, scale_u;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            if (i == j)
                continue;
            const QString key = QStringLiteral("phi_%1%2").arg(QLatin1String(kAxes[i]), QLatin1String(kAxes[j]));
            angles[key] = d.phi_deg(i, j);
            angles_u[key] = d.phi_u_deg(i, j);
        }
        scale[QLatin1String(kAxes[i])] = d.scale_error_ppm[i];
        scale_u[QLatin1String(kAxes[i])] = d.scale_error_u_ppm[i];
    }
    o["M"] = matrixToJson(a.fit.M);
    o["M_u"] = matrixToJson(a.fit.M_u);
    o["Minv"] = matrixToJson(a.alignment.A);
    o["Minv_u"] = matrixToJson(a.alignment.A_u);
    o["bias_dps"] = QJsonArray{a.fit.bias_dps[0], a.fit.bias_dps[1], a.fit.bias_dps[2]};
    o["condition"] = a.alignment.condition;
    o["misalignment_deg"] = angles;
    o["misalignment_u_deg"] = angles_u;
    o["scale_error_ppm"] = scale;
    o["scale_error_u_ppm"] = scale_u;
    o["uncertainty"] = QStringLiteral("standard (k = 1); 95 % interval = 1.96 u");
    QJsonArray ver;
    for (const VerificationAxis &v : a.verification) {
        ver.append(QJsonObject{{"axis", QString::fromStdString(v.axis)},
                               {"rate_dps", v.rate_dps},
                               {"misalignment_deg", v.residual.misalignment_deg},
                               {"misalignment_u_deg", v.residual.misalignment_u_deg},
                               {"scale_error_ppm", v.residual.scale_error_ppm},
                               {"scale_error_u_ppm", v.residual.scale_error_u_ppm},
                               {"corrected_direction", QJsonArray{v.residual.corrected_direction[0], v.residual.corrected_direction[1],
                                                                  v.residual.corrected_direction[2]}}});
    }
    o["verification"] = ver;
    if (a.residual_misalignment_deg) {
        o["residual_misalignment_deg"] = *a.residual_misalignment_deg;
        o["residual_misalignment_limit_deg"] = limits.max_residual_misalignment_deg;
    }
    if (a.residual_scale_error_ppm) {
        o["residual_scale_error_ppm"] = *a.residual_scale_error_ppm;
        o["residual_scale_error_limit_ppm"] = limits.max_residual_scale_error_ppm;
    }
    return o;
}

QString unitTable(const UnitAnalysis &a, const ProfileLimits &limits)
{
    QString t = QStringLiteral("slot %1  %2  %3\n").arg(slotNumber(a.slot)).arg(QString::fromStdString(a.serial), -16).arg(a.pass ? "PASS" : "FAIL");
    for (const std::string &r : a.reasons)
        t += QStringLiteral("  reason: %1\n").arg(QString::fromStdString(r));
    if (!a.has_matrix)
        return t;
    const MisalignmentDecomposition &d = a.decomposition;
    for (int i = 0; i < 3; ++i)
        t += QStringLiteral("  %1 %2   u %3\n").arg(i == 0 ? "M   " : "    ").arg(row(a.fit.M, i, 6)).arg(row(a.fit.M_u, i, 6));
    for (int i = 0; i < 3; ++i)
        t += QStringLiteral("  %1 %2   u %3\n").arg(i == 0 ? "M^-1" : "    ").arg(row(a.alignment.A, i, 6)).arg(row(a.alignment.A_u, i, 6));
    t += QStringLiteral("  misalignment (deg, +/- standard u):");
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (i != j)
                t += QStringLiteral("  %1%2 %3").arg(QLatin1String(kAxes[i]), QLatin1String(kAxes[j]), pm(d.phi_deg(i, j), d.phi_u_deg(i, j), 4));
    t += QStringLiteral("\n  scale error (ppm):");
    for (int i = 0; i < 3; ++i)
        t += QStringLiteral("  %1 %2").arg(QLatin1String(kAxes[i]), pm(d.scale_error_ppm[i], d.scale_error_u_ppm[i], 0));
    t += QLatin1Char('\n');
    if (a.residual_misalignment_deg) {
        t += QStringLiteral("  after correction: residual misalignment %1 deg (limit %2), residual scale error %3 ppm (limit %4)\n")
                 .arg(pm(*a.residual_misalignment_deg, *a.residual_misalignment_u_deg, 4))
                 .arg(limits.max_residual_misalignment_deg)
                 .arg(pm(*a.residual_scale_error_ppm, *a.residual_scale_error_u_ppm, 0))
                 .arg(limits.max_residual_scale_error_ppm);
        for (const VerificationAxis &v : a.verification)
            t += QStringLiteral("    about %1 at %2 deg/s: %3 deg, %4 ppm\n")
                     .arg(QString::fromStdString(v.axis))
                     .arg(v.rate_dps)
                     .arg(pm(v.residual.misalignment_deg, v.residual.misalignment_u_deg, 4))
                     .arg(pm(v.residual.scale_error_ppm, v.residual.scale_error_u_ppm, 0));
    }
    return t;
}

}  // namespace imualign::cli
