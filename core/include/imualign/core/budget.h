#pragma once
// Misalignment budget of an IMU mounted on ledges with screws through holes
// (article "The Basics of MEMS IMU/Gyroscope Alignment", eq. 1-4, Example 1).
//
// Frames: the package frame of the IMU (x along the width W, y along the
// length L, z normal to the mounting face). All angles in degrees, lengths in
// millimetres.

#include <optional>

namespace imualign {

// x-axis skew from a ledge height difference over the span between the two
// contact points (eq. 2): atan(dh / (W - W1)).
// Preconditions: height_difference_mm >= 0, span_mm > 0.
double ledgeSkewDeg(double height_difference_mm, double span_mm);

// Radius of rotation about z: half the distance between screws in opposite
// corners of a rectangular hole pattern with sides a and b.
// Preconditions: a > 0, b > 0.
double screwRadiusMm(double hole_spacing_a_mm, double hole_spacing_b_mm);

// z-axis skew from screw/hole clearance (eq. 4 in its physically correct form):
// 2 * atan(c / (2 R_S)) with the radial clearance c = (D_H - D_M) / 2.
// The article typesets the numerator as D_H - D_M/2, which its own worked
// example contradicts (see docs/math.md, "Article corrections").
// Preconditions: hole_diameter_mm > screw_diameter_mm > 0, radius_mm > 0.
double screwClearanceSkewDeg(double hole_diameter_mm, double screw_diameter_mm, double radius_mm);

// Root-sum-square of the IMU's own misalignment and the system's (eq. 1).
double totalMisalignmentDeg(double imu_deg, double system_deg);

struct MountingGeometry {
    double imu_misalignment_deg = 0;  // data sheet axis-to-frame figure
    double ledge_height_tol_mm = 0;   // H2 - H1
    double package_width_mm = 0;      // W
    std::optional<double> package_length_mm;  // L; defaults to W when absent
    double ledge_width_mm = 0;        // W1
    double hole_diameter_mm = 0;      // D_H
    double screw_diameter_mm = 0;     // D_M
    double hole_spacing_a_mm = 0;     // sides of the hole pattern
    double hole_spacing_b_mm = 0;
};

enum class Axis { X = 0, Y = 1, Z = 2 };
char axisName(Axis a);

struct MisalignmentBudget {
    double psi_x_deg = 0;      // eq. 2
    double psi_y_deg = 0;      // eq. 3
    double psi_z_deg = 0;      // eq. 4 (radial clearance)
    double screw_radius_mm = 0;  // R_S
    double psi_sys_deg = 0;    // the largest of the three
    Axis governing_axis = Axis::X;
    double psi_imu_deg = 0;
    double psi_total_deg = 0;  // eq. 1
    double length_used_mm = 0;  // L actually used (W when not given)
};

// Whole budget of Example 1. Throws PreconditionError naming the first field
// that is out of its domain (non-positive length, negative tolerance,
// clearance <= 0, span W - W1 or L - W1 <= 0).
MisalignmentBudget misalignmentBudget(const MountingGeometry &g);

}  // namespace imualign
