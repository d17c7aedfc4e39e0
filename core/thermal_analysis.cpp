// The analysis of a thermal run (thermal_analysis.h): each set point's answer
// per unit, and the model, held-out check and thermal limit checks at the
// end; shared by the run engine and `imualign analyze`.
#include "imualign/core/thermal_analysis.h"

#include "imualign/core/errors.h"
#include "imualign/core/limit_check.h"
#include "imualign/core/run_completeness.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>

namespace imualign {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string celsius(double c) { return formatFixed(c, 1) + " C"; }

// The model across the fitted set points, the held-out point against it and
// the held-out verification after compensation with the model's M(T)^-1.
UnitThermal assembleUnitThermal(const ThermalPlan &plan, const std::vector<UnitThermalPoint> &points, const UnitRunData &held_out_data)
{
    UnitThermal t;
    t.points = points;
    std::vector<ThermalPoint> fitted;
    for (const UnitThermalPoint &p : points)
        if (p.has_estimate && !p.held_out)
            fitted.push_back(p.point);
    try {
        t.model = fitThermalModel(fitted, plan.model_order);
    } catch (const std::exception &e) {
        t.model_problem = e.what();
        return t;
    }
    const auto held = std::find_if(points.begin(), points.end(), [](const UnitThermalPoint &p) { return p.held_out; });
    if (held == points.end() || !held->has_estimate)
        return t;
    try {
        t.held_out = checkHeldOut(*t.model, held->point);
    } catch (const std::exception &e) {
        t.model_problem = std::string("held-out check: ") + e.what();
        return t;
    }
    const Eigen::Matrix3d A = t.model->evaluate(held->point.temperature_c).M.inverse();
    if (const auto v = verifyWithAlignment(held_out_data, A)) {
        t.held_out_residual_deg = v->misalignment_deg;
        t.held_out_residual_u_deg = v->misalignment_u_deg;
    }
    return t;
}

// The thermal run's own checks and problems on the unit's headline answer
// (the reference set point's): every set point measured, a model, the
// held-out residual and bias, the sensor against the chamber.
void addThermalChecks(const ThermalPlan &plan, std::size_t reference, UnitAnalysis &a)
{
    const UnitThermal &t = *a.thermal;
    for (const UnitThermalPoint &p : t.points)
        if (!p.has_estimate && std::size_t(p.step) != reference)  // the reference's own problems are there already
            a.run_problems.push_back("set point " + celsius(plan.set_points[std::size_t(p.step)].set_point_c) + ": " +
                                     (p.problem.empty() ? std::string("no estimate") : p.problem));
    if (!t.model_problem.empty())
        a.run_problems.push_back("thermal model: " + t.model_problem);
    if (t.held_out_residual_deg)
        a.checks.push_back(limitCheck("thermal_held_out_residual_deg", *t.held_out_residual_deg, t.held_out_residual_u_deg.value_or(0),
                                      plan.max_held_out_residual_deg, "deg", false));
    if (t.held_out) {
        double worst = 0;
        for (int q = 9; q < kThermalQuantities; ++q)
            worst = std::max(worst, std::abs(t.held_out->difference[std::size_t(q)] / t.held_out->sigma[std::size_t(q)]));
        a.checks.push_back(limitCheck("thermal_held_out_bias_sigma", worst, 0, plan.max_held_out_bias_sigma, "sigma", false));
    }
    double limit = 0, worst = 0;
    bool flagged = false;
    for (const UnitThermalPoint &p : t.points) {
        const ThermalSetPoint &sp = plan.set_points[std::size_t(p.step)];
        limit = std::max(limit, sp.soak.value_or(plan.soak).unit_chamber_limit_c);
        if (std::isfinite(p.point.temperature_c - p.chamber_c))
            worst = std::max(worst, std::abs(p.point.temperature_c - p.chamber_c));
        flagged = flagged || p.sensor_flagged;
    }
    if (limit > 0)
        a.checks.push_back(LimitCheck{"thermal_sensor_chamber_c", worst, 0, limit, "C", !flagged});
}

}  // namespace

// The fitted set point nearest 25 C (the first of equals), or the plan's choice.
std::size_t thermalReferenceIndex(const ThermalPlan &plan)
{
    if (plan.reference_index >= 0)
        return std::size_t(plan.reference_index);
    std::size_t best = 0;
    double best_d = INFINITY;
    for (std::size_t k = 0; k < plan.set_points.size(); ++k) {
        const double d = std::abs(plan.set_points[k].set_point_c - 25.0);
        if (!plan.set_points[k].held_out && d < best_d) {
            best = k;
            best_d = d;
        }
    }
    return best;
}

// The mean of the unit's own temperature over the set point's windows (by samples).
double windowsTemperatureC(const std::vector<WindowStats> &windows)
{
    double sum = 0, n = 0;
    for (const WindowStats &w : windows) {
        sum += w.temperature_c * double(w.samples);
        n += double(w.samples);
    }
    return n > 0 ? sum / n : kNaN;
}

int heldOutIndex(const ThermalPlan &plan)
{
    const auto held = std::find_if(plan.set_points.begin(), plan.set_points.end(), [](const ThermalSetPoint &p) { return p.held_out; });
    return held == plan.set_points.end() ? -1 : int(held - plan.set_points.begin());
}

SetPointAnswer analyzeThermalSetPoint(const Profile &profile, const std::vector<PlannedWindow> &plan, std::size_t k,
                                      const UnitRunData &d, double chamber_c, bool soak_flagged)
{
    const ThermalPlan &thermal = *profile.thermal;
    const double limit = thermal.set_points[k].soak.value_or(thermal.soak).unit_chamber_limit_c;
    SetPointAnswer r;
    UnitAnalysis &a = r.analysis;
    a = analyzeUnit(d, profile.limits);
    if (d.failure.empty())
        requireComplete(a, checkCompleteness(plan, d.windows, d.noise.has_value()));
    UnitThermalPoint &p = r.point;
    p.step = int(k);
    p.held_out = thermal.set_points[k].held_out;
    p.has_estimate = a.has_matrix && a.run_problems.empty() && a.incomplete.empty();
    p.problem = !a.run_problems.empty() ? a.run_problems.front() : !a.fit_problem.empty() ? a.fit_problem : a.incomplete;
    p.point.temperature_c = windowsTemperatureC(d.windows);
    p.point.M = a.fit.M;
    p.point.M_sigma = a.fit.M_u;
    p.point.bias_dps = a.fit.bias_dps;
    p.point.bias_sigma_dps = a.fit.bias_u_dps;
    p.chamber_c = chamber_c;
    p.sensor_flagged = soak_flagged || (limit > 0 && std::abs(p.point.temperature_c - chamber_c) > limit);
    return r;
}

UnitAnalysis judgeThermalUnit(const ThermalPlan &plan, std::size_t reference, const UnitAnalysis &reference_analysis,
                              const std::vector<UnitThermalPoint> &points, const UnitRunData &held_out_data)
{
    UnitAnalysis a = reference_analysis;
    a.thermal = assembleUnitThermal(plan, points, held_out_data);
    addThermalChecks(plan, reference, a);
    judgeUnit(a);
    return a;
}

}  // namespace imualign
