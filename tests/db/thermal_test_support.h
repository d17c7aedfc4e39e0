#pragma once
// Deterministic thermal-run records for the store, export, certificate and
// central tests: each unit has a seeded truth M(T), bias(T) (a quadratic in
// T - 25 C with the spreads of a MEMS gyro: 5e-5 /C, 2e-7 /C^2, 1e-3 and
// 1e-5 deg/s per C and C^2), seeded estimates at five set points with their
// sigmas, and the model and held-out check made by the real core functions
// (fitThermalModel, checkHeldOut, verifyAlignment), filled in as
// core/thermal_result.h says the engine fills them.

#include "imualign/core/alignment.h"
#include "imualign/core/thermal_model.h"
#include "imualign/core/thermal_result.h"
#include "imualign/db/records.h"

#include <Eigen/LU>

#include <random>
#include <vector>

namespace imualign::db::test {

inline const std::vector<double> kThermalSetPoints = {-40, -10, 25, 55, 85};
inline constexpr int kHeldOutStep = 3;  // 55 C: measured, not fitted
inline constexpr int kThermalOrder = 2;

struct ThermalTruth {
    Eigen::Matrix3d M0, M1, M2;  // M(T) = M0 + M1 d + M2 d^2, d = T - 25 C
    Eigen::Vector3d b0, b1, b2;
    Eigen::Matrix3d M(double t) const { const double d = t - 25; return M0 + M1 * d + M2 * d * d; }
    Eigen::Vector3d bias(double t) const { const double d = t - 25; return b0 + b1 * d + b2 * d * d; }
};

inline ThermalTruth thermalTruth(unsigned seed)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    ThermalTruth t;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            t.M0(i, j) = (i == j ? 1.0 : 0.0) + 2e-3 * u(rng);
            t.M1(i, j) = 5e-5 * u(rng);
            t.M2(i, j) = 2e-7 * u(rng);
        }
        t.b0(i) = 0.05 * u(rng);
        t.b1(i) = 1e-3 * u(rng);
        t.b2(i) = 1e-5 * u(rng);
    }
    return t;
}

inline std::vector<ThermalStepRecord> thermalSteps()
{
    std::vector<ThermalStepRecord> steps;
    for (int k = 0; k < int(kThermalSetPoints.size()); ++k) {
        ThermalStepRecord r;
        r.index = k;
        r.set_point_c = kThermalSetPoints[std::size_t(k)];
        r.held_out = k == kHeldOutStep;
        r.soak_s = 1800.0 + 60 * k;
        r.chamber_c = kThermalSetPoints[std::size_t(k)] + 0.04;
        r.measure_s = 420.5 + k;
        steps.push_back(r);
    }
    return steps;
}

// The residual misalignment at temperature t after compensation with the
// model's M(t)^-1, from +/-100 deg/s about the three axes of a unit whose truth is `truth`.
inline double compensatedResidualDeg(const ThermalModel &model, const ThermalTruth &truth, double t)
{
    const Eigen::Matrix3d A = model.evaluate(t).M.inverse();
    std::vector<VerificationPair> pairs;
    for (int a = 0; a < 3; ++a) {
        VerificationPair p;
        p.axis = Eigen::Vector3d::Unit(a);
        p.rate_dps = 100;
        p.gyro_pos_dps = truth.M(t) * p.axis * 100 + truth.bias(t);
        p.gyro_neg_dps = -truth.M(t) * p.axis * 100 + truth.bias(t);
        pairs.push_back(p);
    }
    double worst = 0;
    for (const VerificationResidual &r : verifyAlignment(A, pairs))
        worst = std::max(worst, r.misalignment_deg);
    return worst;
}

// The unit in `slot` of thermal run `seed`: estimates at every set point (the
// held-out one not fitted), the order-2 model and the held-out check.
inline UnitThermal unitThermal(unsigned seed, int slot)
{
    const ThermalTruth truth = thermalTruth(seed * 31 + unsigned(slot));
    std::mt19937_64 rng(seed * 977 + unsigned(slot));
    std::normal_distribution<double> n(0, 1);
    UnitThermal t;
    std::vector<ThermalPoint> fitted;
    ThermalPoint held;
    for (const ThermalStepRecord &s : thermalSteps()) {
        UnitThermalPoint up;
        up.step = s.index;
        up.held_out = s.held_out;
        up.has_estimate = true;
        up.chamber_c = s.chamber_c;
        ThermalPoint &p = up.point;
        p.temperature_c = s.set_point_c + 0.3 * n(rng);
        up.sensor_flagged = slot == 1 && s.index == 0;  // one unit's sensor disagrees at the cold end
        p.M_sigma = Eigen::Matrix3d::Constant(2e-5);
        p.bias_sigma_dps = Eigen::Vector3d::Constant(2e-4);
        p.M = truth.M(p.temperature_c);
        p.bias_dps = truth.bias(p.temperature_c);
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j)
                p.M(i, j) += p.M_sigma(i, j) * n(rng);
            p.bias_dps(i) += p.bias_sigma_dps(i) * n(rng);
        }
        (s.held_out ? held : fitted.emplace_back()) = p;
        t.points.push_back(up);
    }
    t.model = fitThermalModel(fitted, kThermalOrder);
    t.held_out = checkHeldOut(*t.model, held);
    t.held_out_residual_deg = compensatedResidualDeg(*t.model, truth, held.temperature_c);
    t.held_out_residual_u_deg = 0.0012;
    return t;
}

// A thermal outcome: outcomeFor(index) with the set points and every unit's
// record; the unit in `no_model_slot` (if any) has no model and no estimate
// at the cold end.
inline RunOutcome thermalOutcome(const RunOutcome &base, unsigned seed, int no_model_slot = -1)
{
    RunOutcome o = base;
    o.thermal_steps = thermalSteps();
    for (UnitResult &u : o.units) {
        u.thermal = unitThermal(seed, u.slot);
        if (u.slot == no_model_slot) {
            u.thermal->points[0].has_estimate = false;
            u.thermal->points[0].problem = "unit failed at -40 C: samples lost";
            u.thermal->model.reset();
            u.thermal->held_out.reset();
            u.thermal->held_out_residual_deg.reset();
            u.thermal->held_out_residual_u_deg.reset();
            u.thermal->model_problem = "too few set points with an estimate";
        }
    }
    return o;
}

}  // namespace imualign::db::test
