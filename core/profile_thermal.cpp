// The profile's optional "thermal" section (issue 21): the chamber set points
// of a thermal run, their soak rules and the model (thermal_profile.h; format
// and rules in docs/chamber.md, "Thermal profiles").
#include "profile_reader.h"

#include "imualign/core/thermal_soak.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace imualign::profile_detail {
namespace {

// Set points the parser accepts at all: the station's chamber narrows them.
constexpr double kLowestSetPointC = -100;
constexpr double kHighestSetPointC = 200;
constexpr int kMaxSetPoints = 16;
// Two set points closer than this are one temperature (a controller with one
// decimal cannot tell them apart, and the fit would be singular).
constexpr double kMinSetPointSpacingC = 1.0;

std::string celsius(double c) { return formatNumber(c) + " C"; }

// A soak rule: every field optional over `base`; the rule as a whole must
// pass validateSoakRule (timeout_s beyond stable_for_s).
SoakRule readSoak(const QJsonObject &o, const std::string &where, const SoakRule &base)
{
    Reader r(o, where);
    SoakRule s = base;
    s.chamber_tolerance_c = r.number("chamber_tolerance_c", false, base.chamber_tolerance_c, 0.01, 50);
    s.unit_rate_limit_c_per_min = r.number("unit_rate_limit_c_per_min", false, base.unit_rate_limit_c_per_min, 1e-4, 100);
    s.stable_for_s = r.number("stable_for_s", false, base.stable_for_s, 0, 24 * 3600);
    s.rate_window_s = r.number("rate_window_s", false, base.rate_window_s, 1, 24 * 3600);
    s.timeout_s = r.number("timeout_s", false, base.timeout_s, 1, 7 * 24 * 3600);
    s.unit_chamber_limit_c = r.number("unit_chamber_limit_c", false, base.unit_chamber_limit_c, 0, 100);
    r.finish();
    if (!(s.timeout_s > s.stable_for_s))
        fail(r.key("timeout_s"), formatNumber(s.timeout_s) + " s must exceed stable_for_s (" + formatNumber(s.stable_for_s) + " s)");
    try {
        validateSoakRule(s);
    } catch (const PreconditionError &e) {
        fail(where, e.what());
    }
    return s;
}

ThermalSetPoint readSetPoint(const QJsonValue &v, const std::string &where, const SoakRule &plan_soak)
{
    if (!v.isObject())
        fail(where, "must be an object ({\"set_point_c\": 25})");
    Reader r(v.toObject(), where);
    ThermalSetPoint sp;
    sp.set_point_c = r.number("set_point_c", true, 0, kLowestSetPointC, kHighestSetPointC);
    sp.held_out = r.boolean("held_out", false);
    if (r.has("soak"))
        sp.soak = readSoak(r.object("soak", true), r.key("soak"), plan_soak);
    r.finish();
    return sp;
}

// The rules between set points: distinct, enough fitted ones for the order,
// at most one held out and inside the fitted range (a verification, not an
// extrapolation).
void checkSetPoints(const ThermalPlan &plan, const std::string &where)
{
    const auto &sps = plan.set_points;
    const std::string list = where + ".set_points";
    double lo = INFINITY, hi = -INFINITY;
    int fitted = 0, held = -1;
    for (std::size_t i = 0; i < sps.size(); ++i) {
        const std::string key = list + "[" + std::to_string(i) + "]";
        for (std::size_t j = 0; j < i; ++j)
            if (std::abs(sps[i].set_point_c - sps[j].set_point_c) < kMinSetPointSpacingC)
                fail(key + ".set_point_c", celsius(sps[i].set_point_c) + " is within " + celsius(kMinSetPointSpacingC) + " of set_points[" +
                                               std::to_string(j) + "] (" + celsius(sps[j].set_point_c) + "): set points must differ");
        if (sps[i].held_out) {
            if (held >= 0)
                fail(key + ".held_out", "only one set point may be held out (set_points[" + std::to_string(held) + "] is)");
            held = int(i);
            continue;
        }
        ++fitted;
        lo = std::min(lo, sps[i].set_point_c);
        hi = std::max(hi, sps[i].set_point_c);
    }
    if (fitted < plan.model_order + 1)
        fail(list, std::to_string(fitted) + " fitted set points cannot determine a model of order " + std::to_string(plan.model_order) +
                       " (needs at least " + std::to_string(plan.model_order + 1) + ")");
    if (held >= 0) {
        const double t = sps[std::size_t(held)].set_point_c;
        if (!(t > lo && t < hi))
            fail(list + "[" + std::to_string(held) + "].set_point_c",
                 "the held-out " + celsius(t) + " must lie inside the fitted range " + celsius(lo) + " .. " + celsius(hi) +
                     " (a check outside it tests an extrapolation)");
    }
}

// "reference_set_point_c": the fitted set point whose M is the unit's
// headline answer; absent: the fitted set point nearest 25 C (index -1).
int readReference(Reader &r, const ThermalPlan &plan)
{
    if (!r.has("reference_set_point_c"))
        return -1;
    const double t = r.number("reference_set_point_c", true, 0, kLowestSetPointC, kHighestSetPointC);
    for (std::size_t i = 0; i < plan.set_points.size(); ++i)
        if (std::abs(plan.set_points[i].set_point_c - t) < kMinSetPointSpacingC / 2) {
            if (plan.set_points[i].held_out)
                fail(r.key("reference_set_point_c"), celsius(t) + " is the held-out set point: the reference must be a fitted one");
            return int(i);
        }
    fail(r.key("reference_set_point_c"), celsius(t) + " is not one of the set points");
}

}  // namespace

ThermalPlan readThermal(const QJsonObject &o, const std::string &where)
{
    Reader r(o, where);
    ThermalPlan plan;
    if (r.has("soak"))
        plan.soak = readSoak(r.object("soak", true), r.key("soak"), plan.soak);
    plan.ramp_c_per_min = r.number("ramp_c_per_min", false, plan.ramp_c_per_min, 0, 100);
    plan.model_order = r.integer("model_order", false, plan.model_order, 0, 3);
    const QJsonArray sps = r.array("set_points", true);
    if (sps.isEmpty() || sps.size() > kMaxSetPoints)
        fail(r.key("set_points"), "must list 1 to " + std::to_string(kMaxSetPoints) + " set points");
    for (qsizetype i = 0; i < sps.size(); ++i)
        plan.set_points.push_back(readSetPoint(sps[i], r.key("set_points") + "[" + std::to_string(i) + "]", plan.soak));
    checkSetPoints(plan, where);
    plan.reference_index = readReference(r, plan);
    if (r.has("held_out_limits")) {
        Reader l(r.object("held_out_limits", true), r.key("held_out_limits"));
        plan.max_held_out_residual_deg = l.number("max_residual_misalignment_deg", false, plan.max_held_out_residual_deg, 1e-6, 90);
        plan.max_held_out_bias_sigma = l.number("max_bias_sigma", false, plan.max_held_out_bias_sigma, 0.1, 1000);
        l.finish();
    }
    r.finish();
    return plan;
}

void validateThermal(const ThermalPlan &plan, const StationCapabilities &st, std::vector<std::string> &problems)
{
    auto add = [&](const std::string &key, const std::string &why) { problems.push_back(key + ": " + why); };
    if (!st.chamber) {
        add("thermal", "a thermal profile needs a temperature chamber, and this station has none (its station file has no \"chamber\" section)");
        return;
    }
    const StationCapabilities::Chamber &c = *st.chamber;
    if (plan.ramp_c_per_min > 0 && c.max_ramp_c_per_min <= 0)
        add("thermal.ramp_c_per_min", formatNumber(plan.ramp_c_per_min) + " C/min: this station's chamber takes no ramp rate (0: step)");
    else if (plan.ramp_c_per_min > c.max_ramp_c_per_min)
        add("thermal.ramp_c_per_min", formatNumber(plan.ramp_c_per_min) + " C/min is beyond the chamber's " +
                                          formatNumber(c.max_ramp_c_per_min) + " C/min");
    std::optional<double> previous;
    for (std::size_t i = 0; i < plan.set_points.size(); ++i) {
        const ThermalSetPoint &sp = plan.set_points[i];
        const std::string key = "thermal.set_points[" + std::to_string(i) + "]";
        if (sp.set_point_c < c.min_set_point_c || sp.set_point_c > c.max_set_point_c)
            add(key + ".set_point_c", celsius(sp.set_point_c) + " is outside the chamber's set-point range " + celsius(c.min_set_point_c) +
                                          " .. " + celsius(c.max_set_point_c));
        // A ramped step cannot settle before the ramp has arrived.
        const SoakRule &soak = sp.soak.value_or(plan.soak);
        if (previous && plan.ramp_c_per_min > 0) {
            const double ramp_s = std::abs(sp.set_point_c - *previous) / plan.ramp_c_per_min * 60 / c.time_scale;
            if (soak.timeout_s < ramp_s + soak.stable_for_s)
                add((sp.soak ? key + ".soak" : std::string("thermal.soak")) + ".timeout_s",
                    formatNumber(soak.timeout_s) + " s is shorter than the ramp from " + celsius(*previous) + " (" + formatNumber(ramp_s) +
                        " s at " + formatNumber(plan.ramp_c_per_min) + " C/min) plus stable_for_s (" + formatNumber(soak.stable_for_s) +
                        " s) of " + key);
        }
        previous = sp.set_point_c;
    }
}

}  // namespace imualign::profile_detail
