#include "imualign/core/budget.h"

#include "imualign/core/errors.h"
#include "imualign/core/units.h"

#include <algorithm>
#include <cmath>

namespace imualign {
char axisName(Axis a) { return "xyz"[static_cast<int>(a)]; }

double ledgeSkewDeg(double height_difference_mm, double span_mm)
{
    require(std::isfinite(height_difference_mm) && height_difference_mm >= 0, "ledge height difference (mm)",
            height_difference_mm, "must be >= 0");
    require(std::isfinite(span_mm) && span_mm > 0, "contact span (mm)", span_mm, "must be > 0");
    return units::radToDeg(std::atan(height_difference_mm / span_mm));
}

double screwRadiusMm(double a_mm, double b_mm)
{
    require(std::isfinite(a_mm) && a_mm > 0, "hole spacing a (mm)", a_mm, "must be > 0");
    require(std::isfinite(b_mm) && b_mm > 0, "hole spacing b (mm)", b_mm, "must be > 0");
    return 0.5 * std::hypot(a_mm, b_mm);
}

double screwClearanceSkewDeg(double hole_diameter_mm, double screw_diameter_mm, double radius_mm)
{
    require(std::isfinite(screw_diameter_mm) && screw_diameter_mm > 0, "screw diameter (mm)", screw_diameter_mm,
            "must be > 0");
    require(std::isfinite(hole_diameter_mm) && hole_diameter_mm > screw_diameter_mm, "hole diameter (mm)",
            hole_diameter_mm, "must exceed the screw diameter (clearance must be > 0)");
    require(std::isfinite(radius_mm) && radius_mm > 0, "screw radius R_S (mm)", radius_mm, "must be > 0");
    const double radial_clearance_mm = 0.5 * (hole_diameter_mm - screw_diameter_mm);
    return units::radToDeg(2.0 * std::atan(radial_clearance_mm / (2.0 * radius_mm)));
}

double totalMisalignmentDeg(double imu_deg, double system_deg) { return std::hypot(imu_deg, system_deg); }

MisalignmentBudget misalignmentBudget(const MountingGeometry &g)
{
    require(std::isfinite(g.imu_misalignment_deg) && g.imu_misalignment_deg >= 0, "IMU misalignment (deg)",
            g.imu_misalignment_deg, "must be >= 0");
    require(std::isfinite(g.package_width_mm) && g.package_width_mm > 0, "package width W (mm)", g.package_width_mm,
            "must be > 0");
    require(std::isfinite(g.ledge_width_mm) && g.ledge_width_mm >= 0, "ledge width W1 (mm)", g.ledge_width_mm,
            "must be >= 0");
    const double length_mm = g.package_length_mm.value_or(g.package_width_mm);
    require(std::isfinite(length_mm) && length_mm > 0, "package length L (mm)", length_mm, "must be > 0");
    require(g.package_width_mm > g.ledge_width_mm, "package width W (mm)", g.package_width_mm,
            "must exceed the ledge width W1");
    require(length_mm > g.ledge_width_mm, "package length L (mm)", length_mm, "must exceed the ledge width W1");

    MisalignmentBudget b;
    b.length_used_mm = length_mm;
    b.psi_imu_deg = g.imu_misalignment_deg;
    b.psi_x_deg = ledgeSkewDeg(g.ledge_height_tol_mm, g.package_width_mm - g.ledge_width_mm);
    b.psi_y_deg = ledgeSkewDeg(g.ledge_height_tol_mm, length_mm - g.ledge_width_mm);
    b.screw_radius_mm = screwRadiusMm(g.hole_spacing_a_mm, g.hole_spacing_b_mm);
    b.psi_z_deg = screwClearanceSkewDeg(g.hole_diameter_mm, g.screw_diameter_mm, b.screw_radius_mm);

    const double psi[3] = {b.psi_x_deg, b.psi_y_deg, b.psi_z_deg};
    const auto it = std::max_element(std::begin(psi), std::end(psi));
    b.psi_sys_deg = *it;
    b.governing_axis = static_cast<Axis>(it - std::begin(psi));
    b.psi_total_deg = totalMisalignmentDeg(b.psi_imu_deg, b.psi_sys_deg);
    return b;
}

}  // namespace imualign
