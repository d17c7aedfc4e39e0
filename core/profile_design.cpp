#include "imualign/core/profile_design.h"

#include "imualign/core/errors.h"
#include "imualign/core/planner.h"
#include "imualign/core/run_analysis.h"
#include "imualign/core/run_engine.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace imualign {

namespace {

// The shortest window at rate w whose modelled noise plus the horizontal Earth
// rate it leaves (not-whole revolutions) is within the limit; empty when none
// up to 1000 s is.
std::optional<double> windowNeedS(const SizingModel &m, double w, const DesignGoal &goal, double earth_dps)
{
    const double limit = noiseLimitDps(w, goal.accuracy_deg, goal.noise_ratio);
    const SizingResult r = sizeFromModel(m, limit);
    if (!r.time_s)
        return std::nullopt;
    if (goal.whole_revolutions)
        return r.time_s;
    for (double t = *r.time_s; t < 1000; t *= 1.001) {
        const double e = earth_dps * earthResidualFraction(w, t);
        if (sizingVariance(m, t) + e * e / 2 <= limit * limit)
            return t;
    }
    return std::nullopt;
}

Profile candidate(const StationCapabilities &st, const DesignGoal &goal, double w, double window_s)
{
    Profile p;
    p.name = "designed";
    p.version = "1";
    p.static_capture_s = goal.static_capture_s;
    p.accel_dps2 = st.max_accel_dps2;
    p.settle = SettleCriteria{};
    p.settle.timeout_s = std::ceil(2 * w / st.max_accel_dps2 + p.settle.time_s + 3);
    p.averaging.mode = AveragingSpec::Mode::Auto;
    p.averaging.accuracy_deg = goal.accuracy_deg;
    p.averaging.noise_ratio = goal.noise_ratio;
    p.averaging.min_s = window_s;  // the run sizes again from its own capture, never shorter
    p.averaging.max_s = std::max(10.0, 4 * window_s);
    p.averaging.whole_revolutions = goal.whole_revolutions;
    for (const char *axis : {"+z", "+x", "+y"}) {
        ProfileStep cal;
        cal.axis = axis;
        cal.rates_dps = {w};
        ProfileStep ver = cal;
        ver.phase = StepPhase::Verification;
        ver.order = RateOrder::PlusMinus;
        p.steps.push_back(cal);
        p.steps.push_back(ver);
    }
    p.limits.version = "designed-1";
    p.limits.max_residual_misalignment_deg = goal.accuracy_deg;
    p.limits.max_uncertainty_deg = goal.accuracy_deg / 4;
    return p;
}

// The same count as RunEngine::physicalMinimumS, by part.
DesignBreakdown breakdown(const Profile &p, double window_s, double prompt_s)
{
    DesignBreakdown b;
    b.static_s = p.static_capture_s;
    double rate = 0;
    std::string mounted;
    for (const PlannedWindow &w : expandProfile(p)) {
        if (w.axis != mounted) {
            b.ramps_s += std::abs(rate) / w.accel_dps2;
            rate = 0;
            mounted = w.axis;
            ++b.prompts;
        }
        if (w.rate_dps != rate) {
            b.ramps_s += std::abs(w.rate_dps - rate) / w.accel_dps2;
            b.settles_s += w.settle.time_s;
            rate = w.rate_dps;
        }
        b.averaging_s += window_s;
        ++b.windows;
    }
    b.ramps_s += std::abs(rate) / p.accel_dps2;
    b.prompts_s = b.prompts * prompt_s;
    return b;
}

std::string numberText(double v) { return formatSignificant(v, 4); }

}  // namespace

DesignOutcome designProfile(const StationCapabilities &station, const SizingModel &noise, const DesignGoal &goal)
{
    require(station.max_rate_dps > 0 && station.max_accel_dps2 > 0 && station.imu_range_dps > 0, "station limits",
            station.max_rate_dps, "max rate, max acceleration and IMU range must be > 0");
    noiseLimitDps(1, goal.accuracy_deg, goal.noise_ratio);  // checks the goal
    // 95 % of the IMU's range: headroom for the Earth rate and the unit's misalignment and scale.
    const double w_max = std::floor(std::min(station.max_rate_dps, 0.95 * station.imu_range_dps));
    const double earth = horizontalEarthRateDps(station.latitude_deg);
    DesignOutcome out;
    for (double w = 1; w <= w_max; w += 1) {
        const auto need = windowNeedS(noise, w, goal, earth);
        if (!need)
            continue;
        double t = std::ceil(goal.margin * *need * 1000) / 1000;
        if (goal.whole_revolutions)
            t = roundUpToWholeRevolutionsS(t, w);
        const Profile p = candidate(station, goal, w, t);
        const DesignBreakdown b = breakdown(p, t, goal.prompt_s);
        if (!out.design || b.total_s() < out.design->predicted.total_s())
            out.design = ProfileDesign{p, w, t, *need, b};
    }
    if (!out.design) {
        const SizingResult r = sizeFromModel(noise, noiseLimitDps(w_max, goal.accuracy_deg, goal.noise_ratio));
        out.refusal = "no rate up to " + numberText(w_max) + " deg/s (the table's " + numberText(station.max_rate_dps) +
                      ", 95 % of the IMU's " + numberText(station.imu_range_dps) + ") meets the noise limit: the modelled floor " +
                      numberText(r.floor_dps) + " deg/s (at " + (r.floor_tau_s >= 9e4 ? std::string("windows beyond 1e5 s") : numberText(r.floor_tau_s) + " s") + ") is above w sin(Psi_T) / k = " +
                      numberText(noiseLimitDps(w_max, goal.accuracy_deg, goal.noise_ratio)) + " deg/s";
        return out;
    }
    ProfileDesign &d = *out.design;
    d.profile.description = "Designed by imualign plan --design-profile for " + numberText(goal.accuracy_deg) +
                            " deg with k = " + numberText(goal.noise_ratio) + ": " + numberText(d.rate_dps) +
                            " deg/s on every axis, " + numberText(d.window_s) + " s windows, predicted table time " +
                            formatFixed(d.predicted.total_s(), 1) + " s.";
    require(validateProfile(d.profile, station).empty(), "designed profile problems",
            double(validateProfile(d.profile, station).size()), "must be none");
    return out;
}

std::string profileToJson(const Profile &p)
{
    auto settle = [](const SettleCriteria &s) {
        return QJsonObject{{"tolerance_dps", s.tolerance_dps}, {"time_s", s.time_s}, {"timeout_s", s.timeout_s}, {"retries", s.retries}};
    };
    QJsonObject avg{{"mode", p.averaging.mode == AveragingSpec::Mode::Auto ? "auto" : "fixed"},
                    {"whole_revolutions", p.averaging.whole_revolutions}};
    if (p.averaging.mode == AveragingSpec::Mode::Auto) {
        avg["accuracy_deg"] = p.averaging.accuracy_deg;
        avg["noise_ratio"] = p.averaging.noise_ratio;
        avg["min_s"] = p.averaging.min_s;
        avg["max_s"] = p.averaging.max_s;
    } else {
        avg["time_s"] = p.averaging.time_s;
    }
    QJsonArray steps;
    for (const ProfileStep &s : p.steps) {
        QJsonArray rates;
        for (double r : s.rates_dps)
            rates.append(r);
        steps.append(QJsonObject{{"phase", QString::fromStdString(toString(s.phase))},
                                 {"axis", QString::fromStdString(s.axis)},
                                 {"rates_dps", rates},
                                 {"order", QString::fromStdString(toString(s.order))}});
    }
    const ProfileLimits &l = p.limits;
    QJsonObject top{{"format", "imualign profile"}, {"version", 1}, {"name", QString::fromStdString(p.name)},
                    {"profile_version", QString::fromStdString(p.version)},
                    {"description", QString::fromStdString(p.description)},
                    {"static_capture", QJsonObject{{"duration_s", p.static_capture_s}}},
                    {"motion", QJsonObject{{"accel_dps2", p.accel_dps2}, {"settle", settle(p.settle)}}},
                    {"averaging", avg},
                    {"steps", steps},
                    {"limits", QJsonObject{{"version", QString::fromStdString(l.version)},
                                           {"max_residual_misalignment_deg", l.max_residual_misalignment_deg},
                                           {"max_residual_scale_error_ppm", l.max_residual_scale_error_ppm},
                                           {"max_uncertainty_deg", l.max_uncertainty_deg},
                                           {"max_dropped_fraction", l.max_dropped_fraction},
                                           {"max_misalignment_deg", l.max_misalignment_deg},
                                           {"max_scale_error_ppm", l.max_scale_error_ppm}}}};
    return QJsonDocument(top).toJson(QJsonDocument::Indented).toStdString();
}

}  // namespace imualign
