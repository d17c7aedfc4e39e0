#include "imualign/core/two_axis.h"

#include "imualign/core/errors.h"
#include "imualign/core/units.h"

#include <cmath>

namespace imualign {

TwoAxisEstimate responseFromTwoAxes(const Eigen::Vector3d &col_y, const Eigen::Vector3d &col_z,
                                    double axis_to_axis_deg, TwoAxisCompletion completion)
{
    require(col_y.allFinite() && col_z.allFinite(), "measured columns (norm)", col_y.norm() + col_z.norm(),
            "must be finite");
    require(std::isfinite(axis_to_axis_deg) && axis_to_axis_deg >= 0 && axis_to_axis_deg < 90,
            "axis-to-axis misalignment (deg)", axis_to_axis_deg, "must be in [0, 90)");
    const double m12 = col_y[0], m13 = col_z[0];
    const double rest = 1.0 - m12 * m12 - m13 * m13;
    require(rest > 0, "M12^2 + M13^2", 1.0 - rest, "must be < 1 for a unit-scale x gyro (eq. 37)");

    TwoAxisEstimate e;
    e.M.col(1) = col_y;
    e.M.col(2) = col_z;
    const double m11 = std::sqrt(rest);
    e.M(0, 0) = m11;
    if (completion == TwoAxisCompletion::ArticleEq35to37) {
        e.M(1, 0) = m12;
        e.M(2, 0) = m13;
    } else {
        e.M(1, 0) = -(m12 * col_y[1] + m13 * col_z[1]) / m11;
        e.M(2, 0) = -(m12 * col_y[2] + m13 * col_z[2]) / m11;
    }
    const double s = std::sin(units::degToRad(axis_to_axis_deg));
    // A tilt phi_e of gyro i's axis toward x changes a_1 . u_i by sin(phi_e),
    // so M_i1 moves by s_i sin(phi_e) / M11 with s_i the row norm. The true row
    // norm exceeds the completed one by at most that much again.
    const double k = s / m11;
    e.max_error_M21 = e.M.row(1).norm() * (1 + k) * k;
    e.max_error_M31 = e.M.row(2).norm() * (1 + k) * k;
    e.max_angle_error_deg = axis_to_axis_deg;
    return e;
}

}  // namespace imualign
