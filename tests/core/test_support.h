#pragma once
// Shared builders for the core tests: random response matrices in the
// station's range and synthetic rate-table steps through them.

#include "imualign/core/response_fit.h"

#include <Eigen/Core>

#include <cmath>
#include <random>
#include <vector>

namespace imualign::test {

inline constexpr double kDegToRad = M_PI / 180.0;
inline const Eigen::Vector3d kZero = Eigen::Vector3d::Zero();

// Off-diagonal elements sin(U(-2, 2) deg), diagonal 1 + U(-1 %, +1 %).
inline Eigen::Matrix3d randomResponse(std::mt19937_64 &rng, double max_angle_deg = 2.0, double max_scale = 0.01)
{
    std::uniform_real_distribution<double> angle(-max_angle_deg, max_angle_deg), scale(-max_scale, max_scale);
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            m(i, j) = i == j ? 1.0 + scale(rng) : std::sin(angle(rng) * kDegToRad);
    return m;
}

// A step about reference axis `axis` at rate_dps, output through M plus bias,
// plus a drift d * t and optional Gaussian noise of standard deviation u.
inline RateStep makeStep(const Eigen::Matrix3d &M, const Eigen::Vector3d &bias, int axis, double rate_dps,
                         double time_s = 0, const Eigen::Vector3d &drift = Eigen::Vector3d::Zero(), double u = 0,
                         std::mt19937_64 *rng = nullptr)
{
    RateStep s;
    s.table_rate_dps = Eigen::Vector3d::Zero();
    s.table_rate_dps[axis] = rate_dps;
    s.time_s = time_s;
    s.gyro_mean_dps = M * s.table_rate_dps + bias + drift * time_s;
    s.gyro_mean_u_dps = Eigen::Vector3d::Constant(u);
    if (rng && u > 0) {
        std::normal_distribution<double> n(0.0, u);
        for (int i = 0; i < 3; ++i)
            s.gyro_mean_dps[i] += n(*rng);
    }
    return s;
}

// +w, -w about each axis in turn.
inline std::vector<RateStep> plusMinusSteps(const Eigen::Matrix3d &M, const Eigen::Vector3d &bias, double rate_dps,
                                            double u = 0, std::mt19937_64 *rng = nullptr)
{
    std::vector<RateStep> steps;
    for (int j = 0; j < 3; ++j) {
        steps.push_back(makeStep(M, bias, j, rate_dps, 0, Eigen::Vector3d::Zero(), u, rng));
        steps.push_back(makeStep(M, bias, j, -rate_dps, 0, Eigen::Vector3d::Zero(), u, rng));
    }
    return steps;
}

}  // namespace imualign::test
