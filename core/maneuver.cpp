#include "imualign/core/maneuver.h"

#include "imualign/core/errors.h"
#include "imualign/core/units.h"

#include <cmath>

namespace imualign {
namespace {

constexpr const char *kAxis = "XYZ";

// Largest a in [0, 90] deg with f(a) <= limit for f increasing on that range;
// empty when f(90 deg) <= limit (the term cannot break the limit).
template <typename F>
std::optional<double> largestAngleWithin(F f, double limit)
{
    const double hi_rad = units::kPi / 2;
    if (f(hi_rad) <= limit)
        return std::nullopt;
    double lo = 0.0, hi = hi_rad;
    for (int k = 0; k < 200 && hi - lo > 1e-15; ++k) {
        const double mid = 0.5 * (lo + hi);
        (f(mid) <= limit ? lo : hi) = mid;
    }
    return units::radToDeg(lo);
}

}  // namespace

AllowableMisalignment allowableMisalignment(const Eigen::Vector3d &maneuver_deg, const Eigen::Vector3d &max_error_deg,
                                            const std::array<bool, 3> &gyro_constrained)
{
    for (int i = 0; i < 3; ++i) {
        require(std::isfinite(maneuver_deg[i]), std::string("maneuver angle about ") + kAxis[i] + " (deg)",
                maneuver_deg[i], "must be finite");
        if (gyro_constrained[i])
            require(std::isfinite(max_error_deg[i]) && max_error_deg[i] > 0,
                    std::string("allowed error of gyro ") + kAxis[i] + " (deg)", max_error_deg[i], "must be > 0");
    }

    const Eigen::Vector3d theta = maneuver_deg.cwiseAbs();
    AllowableMisalignment out;
    for (int i = 0; i < 3; ++i) {
        if (!gyro_constrained[i])
            continue;
        const double e = max_error_deg[i];
        for (int j = 0; j < 3; ++j) {
            if (i == j) {
                // theta_i - theta_i cos(Psi) <= e  ->  Psi <= acos(1 - e/theta_i)  (Example 2, z-axis)
                if (theta[i] > e)
                    out.term_limit_deg[i][j] = units::radToDeg(std::acos(1.0 - e / theta[i]));
            } else {
                // theta_j sin(phi_ij) <= e  ->  phi_ij <= asin(e/theta_j)  (Example 2, y-axis)
                if (theta[j] > e)
                    out.term_limit_deg[i][j] = units::radToDeg(std::asin(e / theta[j]));
            }
        }
        double cross = 0;
        for (int j = 0; j < 3; ++j)
            if (j != i)
                cross += theta[j];
        const double on = theta[i];
        out.joint_limit_deg[i] =
            largestAngleWithin([&](double a) { return on * (1.0 - std::cos(a)) + cross * std::sin(a); }, e);
    }

    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (const auto &v = out.term_limit_deg[i][j]; v && (!out.governing_deg || *v < *out.governing_deg))
                out.governing_deg = *v;
    if (out.governing_deg) {
        // Ties (e.g. phi_XZ and phi_YZ for a pure heading change) are all named.
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                if (const auto &v = out.term_limit_deg[i][j];
                    v && std::abs(*v - *out.governing_deg) <= 1e-12 * std::max(1.0, *out.governing_deg))
                    out.governing_terms.push_back({i, j});
    }
    return out;
}

Eigen::Matrix3d responseFromAngles(const Eigen::Matrix3d &angles_deg)
{
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const double a = units::degToRad(angles_deg(i, j));
            m(i, j) = i == j ? std::cos(a) : std::sin(a);
        }
    return m;
}

Eigen::Vector3d predictedAngleErrorDeg(const Eigen::Matrix3d &response, const Eigen::Vector3d &maneuver_deg)
{
    return response * maneuver_deg - maneuver_deg;
}

}  // namespace imualign
