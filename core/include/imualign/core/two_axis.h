#pragma once
// Completing M from rotations about only two axes (article eq. 32-38), under
// the assumption that the gyro triad is orthogonal.
//
// Rotations about y and z give columns 2 and 3 of M (M12, M22, M32 and
// M13, M23, M33). The x column is inferred:
//   M11 = sqrt(1 - M12^2 - M13^2)               (eq. 37: x gyro has unit scale)
// and, with the x gyro's sensing axis orthogonal to the y and z gyros' axes,
//   M21 = -(M12 M22 + M13 M23) / M11,  M31 = -(M12 M32 + M13 M33) / M11.
// To first order these are M21 = -M12 and M31 = -M13: a triad turned rigidly
// by a small angle about z tilts x toward +y and y toward -x. The article's
// eq. 35-36 print M21 = M12 and M31 = M13, which holds for a symmetric
// (shear) M but doubles the error for a rotated triad; it is kept as
// TwoAxisCompletion::ArticleEq35to37 for comparison.

#include <Eigen/Core>

namespace imualign {

enum class TwoAxisCompletion {
    Orthogonal,       // the x axis orthogonal to the measured y, z gyro axes (default)
    ArticleEq35to37,  // M21 = M12, M31 = M13 as printed in the article
};

struct TwoAxisEstimate {
    Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
    // Largest error the orthogonality assumption can put into the inferred
    // elements for an axis-to-axis misalignment phi_e: |dM21| <= s_y k (1 + k),
    // |dM31| <= s_z k (1 + k) with k = sin(phi_e) / M11 and s_i the norm of
    // row i of M, i.e. a misalignment-angle error of
    // about phi_e. M11 carries the unmeasured x scale error in addition.
    // (These bounds hold for the Orthogonal completion only.)
    double max_error_M21 = 0;
    double max_error_M31 = 0;
    double max_angle_error_deg = 0;  // about phi_e, as a misalignment angle of gyro y/z toward x
    bool x_scale_measured = false;   // always false: the x scale factor is assumed 1
};

// col_y, col_z: measured columns 2 and 3 of M. axis_to_axis_deg: the IMU's
// axis-to-axis misalignment figure (data sheet; >= 0).
// Preconditions: M12^2 + M13^2 < 1, axis_to_axis_deg in [0, 90).
TwoAxisEstimate responseFromTwoAxes(const Eigen::Vector3d &col_y, const Eigen::Vector3d &col_z,
                                    double axis_to_axis_deg,
                                    TwoAxisCompletion completion = TwoAxisCompletion::Orthogonal);

}  // namespace imualign
