#include "imualign/core/table_geometry.h"

#include "imualign/core/errors.h"
#include "imualign/core/profile.h"
#include "imualign/core/units.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cmath>

namespace imualign {
namespace {

Eigen::Matrix3d rot(const Eigen::Vector3d &axis, double deg)
{
    return Eigen::AngleAxisd(units::degToRad(deg), axis).toRotationMatrix();
}

double angleDeg(const Eigen::Vector3d &a, const Eigen::Vector3d &b)
{
    return units::radToDeg(std::atan2(a.cross(b).norm(), a.dot(b)));
}

double wrap360(double deg)
{
    double w = std::fmod(deg, 360.0);
    if (w < 0)
        w += 360.0;
    // Positions are commanded at 1e-4 deg (the register maps' scale): keep them exact.
    w = std::round(w * 1e4) / 1e4;
    return w >= 360.0 ? 0.0 : w;
}

}  // namespace

Eigen::Matrix3d TableGeometry::tilt() const
{
    const Eigen::Vector3d n = inner_axis_nominal.cross(outer_axis);
    if (non_orthogonality_arcsec == 0 || n.norm() < 1e-12)
        return Eigen::Matrix3d::Identity();
    // A positive rotation about a_i x a_o tilts a_i toward a_o.
    return rot(n.normalized(), non_orthogonality_arcsec / 3600.0);
}

Eigen::Vector3d TableGeometry::innerAxis() const { return (tilt() * inner_axis_nominal).normalized(); }

Eigen::Matrix3d TableGeometry::baseRFixture(double outer_deg, double inner_deg) const
{
    return rot(outer_axis, outer_deg) * rot(innerAxis(), inner_deg) * tilt() * inner_R_fixture;
}

Eigen::Vector3d TableGeometry::fixtureRateDps(double outer_rate_dps, double outer_deg, double inner_rate_dps, double inner_deg) const
{
    (void)outer_deg;  // the outer position turns the whole inner assembly: it does not change w_F
    const Eigen::Vector3d a_i = innerAxis();
    const Eigen::Vector3d w_outer_frame = rot(a_i, inner_deg).transpose() * outer_axis * outer_rate_dps + a_i * inner_rate_dps;
    return (tilt() * inner_R_fixture).transpose() * w_outer_frame;
}

TableGeometry nominalTwoAxisGeometry(double non_orthogonality_arcsec)
{
    TableGeometry g;
    g.outer_axis = Eigen::Vector3d::UnitZ();
    g.inner_axis_nominal = Eigen::Vector3d::UnitX();
    g.non_orthogonality_arcsec = non_orthogonality_arcsec;
    // Columns: fixture x, y, z in inner coordinates (fixture z along the inner axis).
    g.inner_R_fixture << 0, 0, 1,
                         0, -1, 0,
                         1, 0, 0;
    return g;
}

std::string geometryProblem(const TableGeometry &g)
{
    const auto unit = [](const Eigen::Vector3d &v) { return v.allFinite() && std::abs(v.norm() - 1) <= 1e-6; };
    if (!unit(g.outer_axis))
        return "outer_axis is not a unit vector";
    if (!unit(g.inner_axis_nominal))
        return "inner_axis is not a unit vector";
    if (std::abs(g.outer_axis.dot(g.inner_axis_nominal)) > 1e-6)
        return "inner_axis is not orthogonal to outer_axis (give the table's non-orthogonality in non_orthogonality_arcsec)";
    if (!std::isfinite(g.non_orthogonality_arcsec) || std::abs(g.non_orthogonality_arcsec) > 3600)
        return "non_orthogonality_arcsec must be within [-3600, 3600]";
    const Eigen::Matrix3d &r = g.inner_R_fixture;
    if (!r.allFinite() || (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 ||
        std::abs(r.determinant() - 1) > 1e-6)
        return "inner_R_fixture is not a rotation (orthonormal, determinant +1)";
    return {};
}

Eigen::Vector3d rotationAxisFixture(const TableGeometry &g, int turning, double outer_deg, double inner_deg)
{
    return turning == 0 ? g.fixtureRateDps(1, outer_deg, 0, inner_deg) : g.fixtureRateDps(0, outer_deg, 1, inner_deg);
}

std::optional<TablePose> poseFor(const TableGeometry &g, const Eigen::Vector3d &v_fixture, double tolerance_deg)
{
    const Eigen::Vector3d v = v_fixture.normalized();
    // The inner axis turns the fixture about one fixed direction, either way.
    const Eigen::Vector3d u_inner = rotationAxisFixture(g, 1, 0, 0);
    for (double sign : {1.0, -1.0}) {
        if (angleDeg(sign * u_inner, v) <= tolerance_deg) {
            TablePose p;
            p.turning = 1;
            p.rate_sign = sign;
            p.axis_fixture = sign * u_inner;
            p.off_target_deg = angleDeg(p.axis_fixture, v);
            return p;
        }
    }
    // The outer axis, seen from the inner frame, turns about a_i by -theta_i:
    // choose theta_i so that its component across a_i points along v's.
    const Eigen::Vector3d a_i = g.innerAxis();
    const Eigen::Vector3d w = g.tilt() * g.inner_R_fixture * v;
    const Eigen::Vector3d q = g.outer_axis - g.outer_axis.dot(a_i) * a_i;
    const Eigen::Vector3d w_perp = w - w.dot(a_i) * a_i;
    if (w_perp.norm() < 1e-9)
        return std::nullopt;
    const double phi = std::atan2(w_perp.dot(a_i.cross(q)), w_perp.dot(q));  // Rot(a_i, phi) q is along w_perp
    TablePose p;
    p.turning = 0;
    p.hold_deg[1] = wrap360(-units::radToDeg(phi));
    p.axis_fixture = rotationAxisFixture(g, 0, 0, p.hold_deg[1]);
    p.off_target_deg = angleDeg(p.axis_fixture, v);
    if (p.off_target_deg > tolerance_deg)
        return std::nullopt;
    return p;
}

PoseView poseView(const TableGeometry &g, const TablePose &p)
{
    PoseView v;
    v.pose = p;
    const double outer_deg = p.turning == 0 ? 0.0 : p.hold_deg[0];
    const double inner_deg = p.turning == 1 ? 0.0 : p.hold_deg[1];
    v.base_R_fixture = g.baseRFixture(outer_deg, inner_deg);
    v.outer_axis_base = g.outer_axis.normalized();
    v.inner_axis_base = rot(g.outer_axis, outer_deg) * g.innerAxis();
    return v;
}

double positioningMinimumS(const std::vector<TablePose> &poses, const PositioningSpec &ps, const std::optional<TablePose> &before)
{
    const auto moveS = [&](double distance_deg) {
        // Accelerating to the rate and braking from it take rate / accel each and cover rate^2 / accel together.
        const double v = ps.rate_dps, a = ps.accel_dps2;
        return distance_deg * a >= v * v ? distance_deg / v + v / a : 2 * std::sqrt(distance_deg / a);
    };
    double t = 0;
    std::optional<TablePose> last = before;
    for (const TablePose &p : poses) {
        if (last && *last == p)
            continue;
        const int held = 1 - p.turning;
        const bool known = last && last->turning != held;  // that axis was held before: at its position
        if (known) {
            const double d = std::abs(std::fmod(p.hold_deg[held] - last->hold_deg[held] + 540.0, 360.0) - 180.0);
            t += moveS(d);
        }
        t += ps.settle_s;
        last = p;
    }
    return t;
}

std::string vectorText(const Eigen::Vector3d &v)
{
    const auto c = [](double x) { return formatFixed(std::abs(x) < 5e-5 ? 0.0 : x, 4); };  // no "-0.0000"
    return "[" + c(v.x()) + ", " + c(v.y()) + ", " + c(v.z()) + "]";
}

std::vector<std::string> validateProfileOnTable(const Profile &profile, const TableGeometry &g)
{
    std::vector<std::string> problems;
    if (const std::string why = geometryProblem(g); !why.empty())
        return {"table geometry: " + why};
    const Eigen::Vector3d u_inner = rotationAxisFixture(g, 1, 0, 0);
    for (std::size_t i = 0; i < profile.steps.size(); ++i) {
        const ProfileStep &s = profile.steps[i];
        if (poseFor(g, s.axis_fixture))
            continue;
        problems.push_back("steps[" + std::to_string(i) + "].axis: " + s.axis + " is out of this table's reach: it turns the fixture about " +
                           vectorText(u_inner) + " either way (the inner axis), or about a direction at " +
                           formatFixed(90 - g.non_orthogonality_arcsec / 3600, 2) +
                           " deg to it (the outer axis, the inner held), within " + formatNumber(kPoseToleranceDeg) + " deg");
    }
    return problems;
}

}  // namespace imualign
