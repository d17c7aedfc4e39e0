// imualign budget: the misalignment budget of article Example 1.
#include "cli_common.h"
#include "commands.h"

#include "imualign/core/budget.h"

#include <QJsonObject>

namespace imualign::cli {

int budgetCommand(const QStringList &args)
{
    VerbParser p(QStringLiteral("budget"),
                 QStringLiteral("Misalignment budget of an IMU on mounting ledges with screws through holes\n"
                                "(article eq. 1-4, Example 1). Lengths in mm, angles in degrees."));
    p.addValueOption(QStringLiteral("imu-misalignment-deg"), QStringLiteral("IMU axis-to-frame misalignment (data sheet)."), QStringLiteral("deg"));
    p.addValueOption(QStringLiteral("ledge-height-tol-mm"), QStringLiteral("Height variation between mounting ledges, H2 - H1."), QStringLiteral("mm"));
    p.addValueOption(QStringLiteral("package-width-mm"), QStringLiteral("Package width W."), QStringLiteral("mm"));
    p.addValueOption(QStringLiteral("package-length-mm"), QStringLiteral("Package length L (default: W)."), QStringLiteral("mm"));
    p.addValueOption(QStringLiteral("ledge-width-mm"), QStringLiteral("Ledge width W1."), QStringLiteral("mm"));
    p.addValueOption(QStringLiteral("hole-diameter-mm"), QStringLiteral("Pass-through hole diameter D_H."), QStringLiteral("mm"));
    p.addValueOption(QStringLiteral("screw-diameter-mm"), QStringLiteral("Screw diameter D_M."), QStringLiteral("mm"));
    p.addValueOption(QStringLiteral("hole-spacing-mm"), QStringLiteral("Hole pattern sides a,b (R_S = sqrt(a^2+b^2)/2)."), QStringLiteral("a,b"));
    if (!p.parse(args))
        return kExitOk;

    using D = VerbParser::Domain;
    MountingGeometry g;
    g.imu_misalignment_deg = p.number(QStringLiteral("imu-misalignment-deg"), D::NonNegative);
    g.ledge_height_tol_mm = p.number(QStringLiteral("ledge-height-tol-mm"), D::NonNegative);
    g.package_width_mm = p.number(QStringLiteral("package-width-mm"), D::Positive);
    g.package_length_mm = p.optionalNumber(QStringLiteral("package-length-mm"), D::Positive);
    g.ledge_width_mm = p.number(QStringLiteral("ledge-width-mm"), D::NonNegative);
    g.hole_diameter_mm = p.number(QStringLiteral("hole-diameter-mm"), D::Positive);
    g.screw_diameter_mm = p.number(QStringLiteral("screw-diameter-mm"), D::Positive);
    const auto spacing = p.numberList(QStringLiteral("hole-spacing-mm"), {2}, D::Positive);
    g.hole_spacing_a_mm = spacing[0];
    g.hole_spacing_b_mm = spacing[1];

    // Cross-option rules, reported with the options' names.
    if (g.hole_diameter_mm <= g.screw_diameter_mm)
        throw UsageError(QStringLiteral("--hole-diameter-mm: '%1' must exceed --screw-diameter-mm '%2' "
                                        "(the clearance must be > 0)")
                             .arg(p.parser().value(QStringLiteral("hole-diameter-mm")),
                                  p.parser().value(QStringLiteral("screw-diameter-mm"))));
    if (g.package_width_mm <= g.ledge_width_mm)
        throw UsageError(QStringLiteral("--package-width-mm: '%1' must exceed --ledge-width-mm '%2'")
                             .arg(p.parser().value(QStringLiteral("package-width-mm")),
                                  p.parser().value(QStringLiteral("ledge-width-mm"))));
    if (g.package_length_mm && *g.package_length_mm <= g.ledge_width_mm)
        throw UsageError(QStringLiteral("--package-length-mm: '%1' must exceed --ledge-width-mm '%2'")
                             .arg(p.parser().value(QStringLiteral("package-length-mm")),
                                  p.parser().value(QStringLiteral("ledge-width-mm"))));

    const MisalignmentBudget b = misalignmentBudget(g);
    const QString governing = QString(QChar(axisName(b.governing_axis)));

    if (p.json()) {
        QJsonObject o;
        o[QStringLiteral("psi_x_deg")] = b.psi_x_deg;
        o[QStringLiteral("psi_y_deg")] = b.psi_y_deg;
        o[QStringLiteral("psi_z_deg")] = b.psi_z_deg;
        o[QStringLiteral("screw_radius_mm")] = b.screw_radius_mm;
        o[QStringLiteral("psi_sys_deg")] = b.psi_sys_deg;
        o[QStringLiteral("governing_axis")] = governing;
        o[QStringLiteral("psi_imu_deg")] = b.psi_imu_deg;
        o[QStringLiteral("psi_total_deg")] = b.psi_total_deg;
        o[QStringLiteral("package_length_used_mm")] = b.length_used_mm;
        printJson(o);
        return kExitOk;
    }

    const QString w = QString::number(g.package_width_mm), w1 = QString::number(g.ledge_width_mm);
    const QString l = QString::number(b.length_used_mm), h = QString::number(g.ledge_height_tol_mm);
    auto row = [](const QString &label, const QString &formula, const QString &value) {
        return QStringLiteral("  %1 %2 %3\n").arg(label, -14).arg(formula, -44).arg(value, 10);
    };
    QString out = QStringLiteral("Misalignment budget (article eq. 1-4)\n");
    out += row(QStringLiteral("x-axis skew"), QStringLiteral("psi_x = atan(%1 / (%2 - %3))").arg(h, w, w1),
               fixed(b.psi_x_deg, 4) + QStringLiteral(" deg"));
    out += row(QStringLiteral("y-axis skew"),
               QStringLiteral("psi_y = atan(%1 / (%2 - %3))%4").arg(h, l, w1,
                   g.package_length_mm ? QString() : QStringLiteral("  [L = W]")),
               fixed(b.psi_y_deg, 4) + QStringLiteral(" deg"));
    out += row(QStringLiteral("screw radius"),
               QStringLiteral("R_S = sqrt(%1^2 + %2^2) / 2").arg(spacing[0]).arg(spacing[1]),
               fixed(b.screw_radius_mm, 2) + QStringLiteral(" mm"));
    out += row(QStringLiteral("z-axis skew"),
               QStringLiteral("psi_z = 2 atan(((%1 - %2)/2) / (2 R_S))").arg(g.hole_diameter_mm).arg(g.screw_diameter_mm),
               fixed(b.psi_z_deg, 4) + QStringLiteral(" deg"));
    out += row(QStringLiteral("system"), QStringLiteral("psi_sys = largest of the three (%1)").arg(governing),
               fixed(b.psi_sys_deg, 4) + QStringLiteral(" deg"));
    out += row(QStringLiteral("IMU"), QStringLiteral("psi_imu (data sheet)"), fixed(b.psi_imu_deg, 4) + QStringLiteral(" deg"));
    out += row(QStringLiteral("total"), QStringLiteral("psi_T = sqrt(psi_imu^2 + psi_sys^2)"),
               fixed(b.psi_total_deg, 4) + QStringLiteral(" deg"));
    printText(out);
    return kExitOk;
}

}  // namespace imualign::cli
