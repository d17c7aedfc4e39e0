#pragma once
// The geometry of a two-axis table (station file "table.geometry",
// docs/run.md "Table geometry"): which fixture direction each window turns
// about, which axis turns, and where the other one is held.
//
// Frames (all right-handed, positions in deg, a positive rate a positive
// rotation about the axis' direction):
//   base B      the room; the outer axis turns about outer_axis (in B).
//   outer O     carried by the outer axis: B_R_O = Rot(outer_axis, theta_o).
//   inner I     carried by the inner axis, which lies along a_i = innerAxis()
//               in O: O_R_I = Rot(a_i, theta_i) T, with T = tilt() the
//               non-orthogonality's rotation (identity when orthogonal), so
//               that the inner axis is inner_axis_nominal in I coordinates.
//   fixture F   on the inner axis: inner_R_fixture takes fixture coordinates
//               to inner coordinates (its columns are the fixture axes in I).
// The fixture's angular rate relative to the base, in fixture coordinates:
//   w_F = (T inner_R_fixture)^T (Rot(a_i, theta_i)^T a_o rate_o + a_i rate_i).
// When the inner axis turns, w_F does not depend on either position (a_i is
// fixed in the fixture); when the outer axis turns, w_F depends on the inner
// position only: that position picks the direction on the circle of fixture
// directions about the inner axis.
//
// Non-orthogonality (from the table's calibration certificate): the inner
// axis is tilted from its nominal direction toward the outer axis by
// non_orthogonality_arcsec (the angle between the axes is 90 deg minus it).
// The fixture sits square on the inner axis' platen, so the directions the
// inner axis turns it about stay exact and those of the outer axis lie that
// angle off the plane across the inner axis.

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace imualign {

struct Profile;

struct TableGeometry {
    Eigen::Vector3d outer_axis = Eigen::Vector3d::UnitZ();          // in the base frame, unit
    Eigen::Vector3d inner_axis_nominal = Eigen::Vector3d::UnitX();  // in the outer frame, unit, orthogonal to outer_axis
    double non_orthogonality_arcsec = 0;
    Eigen::Matrix3d inner_R_fixture = Eigen::Matrix3d::Identity();  // a rotation

    // The inner axis' direction in the outer frame, non-orthogonality applied.
    Eigen::Vector3d innerAxis() const;
    // The rotation about inner_axis_nominal x outer_axis by the non-orthogonality.
    Eigen::Matrix3d tilt() const;
    // B_R_F at the given positions (deg).
    Eigen::Matrix3d baseRFixture(double outer_deg, double inner_deg) const;
    // w_F (deg/s) for the axes' rates (deg/s) at their positions (deg), relative to the base.
    Eigen::Vector3d fixtureRateDps(double outer_rate_dps, double outer_deg, double inner_rate_dps, double inner_deg) const;
};

// Positioning moves of a two-axis table (station file
// "table.geometry.positioning"): each held axis is moved at rate_dps and
// accel_dps2, and must report in position within tolerance_deg of the target
// continuously for settle_s, within timeout_s of the move command.
struct PositioningSpec {
    double rate_dps = 30;
    double accel_dps2 = 100;
    double tolerance_deg = 0.001;
    double settle_s = 0.3;
    double timeout_s = 30;
};

// The simulator's table and the nominal geometry of resources/stations/sim-2axis.json:
// outer axis vertical (+z), inner axis along +x of the outer frame, fixture +z
// along the inner axis; with the inner at 0 deg the outer axis turns the
// fixture about +x, at 270 deg about +y, at 315 deg about [1,1,0]/sqrt(2).
TableGeometry nominalTwoAxisGeometry(double non_orthogonality_arcsec = 0);

// The problem with a geometry (axes not unit, not orthogonal, inner_R_fixture
// not a rotation, non-orthogonality beyond 1 deg), empty when it is good.
std::string geometryProblem(const TableGeometry &g);

// How the table stands for a window: axis `turning` (0 outer, 1 inner) turns at
// rate_sign times the window's rate, the other is held at hold_deg[its index].
struct TablePose {
    int turning = 0;
    double rate_sign = 1;
    double hold_deg[2] = {0, 0};
    Eigen::Vector3d axis_fixture = Eigen::Vector3d::UnitZ();  // unit rotation vector in F for a positive window rate
    double off_target_deg = 0;                                // angle between axis_fixture and the asked direction
    bool operator==(const TablePose &o) const
    {
        return turning == o.turning && rate_sign == o.rate_sign && hold_deg[0] == o.hold_deg[0] && hold_deg[1] == o.hold_deg[1];
    }
};

// The unit rotation vector in F when axis `turning` turns positively with the
// other axis at positions_deg (entries: outer, inner).
Eigen::Vector3d rotationAxisFixture(const TableGeometry &g, int turning, double outer_deg, double inner_deg);

// The pose that turns the fixture about `axis_fixture` (unit): the inner axis
// when the direction lies within tolerance_deg of +/- the inner axis,
// else the outer axis with the inner held where the outer axis reaches it;
// empty when neither reaches it within tolerance_deg.
inline constexpr double kPoseToleranceDeg = 0.5;
std::optional<TablePose> poseFor(const TableGeometry &g, const Eigen::Vector3d &axis_fixture,
                                 double tolerance_deg = kPoseToleranceDeg);

// Every step's axis checked against the table: the problems, each naming the
// step ("steps[4].axis: [1,1,1] is out of this table's reach: ..."); empty
// when the profile can run on this table.
std::vector<std::string> validateProfileOnTable(const Profile &profile, const TableGeometry &g);

// A window's pose as a picture shows it (the operator view, ui/pose_picture):
// the pose, and the fixture's attitude and both axes in the base frame with
// the held axis at its position and the turning axis at 0 deg (where the
// turning axis stands does not change the direction turned about, so the
// picture does not move with it).
struct PoseView {
    TablePose pose;
    Eigen::Matrix3d base_R_fixture = Eigen::Matrix3d::Identity();
    Eigen::Vector3d outer_axis_base = Eigen::Vector3d::UnitZ();  // unit
    Eigen::Vector3d inner_axis_base = Eigen::Vector3d::UnitX();  // unit, non-orthogonality applied
};
PoseView poseView(const TableGeometry &g, const TablePose &p);

// The positioning moves' part of a two-axis run's physical minimum table time
// (s): for each pose that differs from the one before it (`before`, then
// poses[k-1]), the held axis' move over the shortest angle as a trapezoid at
// ps.rate_dps and ps.accel_dps2 (a triangle when too short to reach the rate),
// plus ps.settle_s in position. A minimum counts no distance it cannot know:
// where the plan does not know that axis' position before the move (the first
// move, or the axis turned in the pose before) the move counts its settle only.
double positioningMinimumS(const std::vector<TablePose> &poses, const PositioningSpec &ps,
                           const std::optional<TablePose> &before = std::nullopt);

// "[0.7071, 0.7071, 0.0000]" (4 decimals): a direction for the record and messages.
std::string vectorText(const Eigen::Vector3d &v);

}  // namespace imualign
