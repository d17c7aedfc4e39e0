#pragma once
// How much misalignment a maneuver tolerates, and what error a given
// misalignment causes in it (article eq. 5-13, Example 2).
//
// Frames: the maneuver is a set of rotation angles about the global axes
// X, Y, Z (theta_Xw, theta_Yw, theta_Zw). Gyro i is the IMU's gyro meant to
// sense global axis i. Its integrated angle is (eq. 11-13)
//   theta_iG = theta_i * cos(Psi_i) + sum_{j != i} theta_j * sin(phi_ij).
// All angles in degrees.

#include <Eigen/Core>

#include <array>
#include <optional>
#include <vector>

namespace imualign {

// A 3x3 table indexed [gyro i][global axis j]: the diagonal holds the on-axis
// misalignment Psi_i, the off-diagonal the cross-axis component phi_ij.
using AngleTable = std::array<std::array<std::optional<double>, 3>, 3>;

struct GoverningTerm {
    int gyro = 0;  // i
    int axis = 0;  // j (== gyro for an on-axis Psi term)
};

struct AllowableMisalignment {
    // Largest value of each term alone that keeps gyro i's angle error within
    // its limit; empty when the maneuver cannot push that term's error past
    // the limit for any angle in [0, 90] deg (no rotation about axis j, or a
    // limit larger than the rotation), or when gyro i is not constrained.
    AngleTable term_limit_deg;
    // Per gyro: the largest angle a that every term of that gyro may have at
    // once with worst-case signs: |theta_i|(1 - cos a) + sum_j |theta_j| sin a <= e_i.
    std::array<std::optional<double>, 3> joint_limit_deg;
    // The smallest single-term limit over all constrained gyros (the
    // requirement the maneuver drives), and every term that attains it.
    std::optional<double> governing_deg;
    std::vector<GoverningTerm> governing_terms;
};

// maneuver_deg: rotation about global X, Y, Z (sign irrelevant).
// max_error_deg: allowed angle error of gyro X, Y, Z (> 0).
// gyro_constrained: which gyros carry a requirement (Example 2: y and z).
// Throws PreconditionError for non-finite values or a limit <= 0.
AllowableMisalignment allowableMisalignment(const Eigen::Vector3d &maneuver_deg,
                                            const Eigen::Vector3d &max_error_deg,
                                            const std::array<bool, 3> &gyro_constrained = {true, true, true});

// Response matrix of eq. 16 from its angles: M_ii = cos(Psi_i), M_ij = sin(phi_ij).
// angles_deg(i, i) is Psi_i, angles_deg(i, j) is phi_ij.
Eigen::Matrix3d responseFromAngles(const Eigen::Matrix3d &angles_deg);

// Forward direction: the angle error theta_G - theta_w of each gyro for a
// maneuver when the gyros respond through M (eq. 31).
Eigen::Vector3d predictedAngleErrorDeg(const Eigen::Matrix3d &response, const Eigen::Vector3d &maneuver_deg);

}  // namespace imualign
