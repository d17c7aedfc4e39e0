#include "imualign/core/run_analysis.h"

#include "imualign/core/allan.h"
#include "imualign/core/errors.h"
#include "imualign/core/planner.h"
#include "imualign/core/units.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace imualign {
namespace {

const char *kGyro[3] = {"x", "y", "z"};

}  // namespace

// ---- windows -------------------------------------------------------------

void SampleClock::correct(std::span<ImuSample> samples)
{
    for (ImuSample &s : samples) {
        const double arrival_offset = double(s.host_time_ns) - s.device_time_s * 1e9;
        const bool restarted = have_ && s.device_time_s < last_device_s_;
        last_device_s_ = s.device_time_s;
        if (!have_ || restarted || arrival_offset < offset_ns_) {
            offset_ns_ = arrival_offset;
            have_ = true;
        }
        s.host_time_ns = std::int64_t(std::llround(s.device_time_s * 1e9 + offset_ns_));
    }
}

bool WindowAccumulator::add(std::span<const ImuSample> samples)
{
    for (const ImuSample &s : samples) {
        if (s.host_time_ns >= t1_)
            complete_ = true;
        else if (s.host_time_ns >= t0_)
            kept_.push_back(s);
    }
    return complete_;
}

void WindowAccumulator::finish(WindowStats &w) const
{
    w.t_start_ns = t0_;
    w.t_end_ns = t1_;
    w.samples = std::int64_t(kept_.size());
    w.mean_dps.setZero();
    w.std_dps.setZero();
    w.temperature_c = 0;
    w.saturated = 0;
    w.sequence_span = 0;
    if (kept_.empty())
        return;
    for (const ImuSample &s : kept_) {
        w.mean_dps += s.gyro_dps;
        w.temperature_c += s.temperature_c;
        if (s.status & kStatusSaturatedMask)
            ++w.saturated;
    }
    const double n = double(kept_.size());
    w.mean_dps /= n;
    w.temperature_c /= n;
    if (kept_.size() > 1) {
        Eigen::Vector3d ss = Eigen::Vector3d::Zero();
        for (const ImuSample &s : kept_)
            ss += (s.gyro_dps - w.mean_dps).cwiseAbs2();
        w.std_dps = (ss / (n - 1)).cwiseSqrt();
    }
    w.sequence_span = std::int64_t(kept_.back().device_sequence - kept_.front().device_sequence) + 1;
}

// ---- static capture --------------------------------------------------------

double StaticNoise::colouredVariance(int gyro, double tau_s) const
{
    const auto &fit = terms[std::size_t(gyro)].fit;
    if (!fit)
        return 0;
    const double b2 = 2 * std::numbers::ln2 / std::numbers::pi * fit->b_dps * fit->b_dps;
    const double k2 = fit->k_dps_per_rt_s * fit->k_dps_per_rt_s * tau_s / 3;
    const double r2 = fit->r_dps_per_s * fit->r_dps_per_s * tau_s * tau_s / 2;
    return b2 + k2 + r2;
}

StaticNoise characteriseStatic(std::span<const ImuSample> samples)
{
    require(samples.size() >= 64, "static capture samples", double(samples.size()), "must be at least 64");
    StaticNoise out;
    out.samples = std::int64_t(samples.size());
    const double span_s = samples.back().device_time_s - samples.front().device_time_s;
    require(span_s > 0, "static capture device time span", span_s, "must be > 0 s");
    out.sample_rate_hz = double(samples.size() - 1) / span_s;
    CurveOptions opt;
    for (int g = 0; g < 3; ++g) {
        std::vector<double> rate(samples.size());
        for (std::size_t k = 0; k < samples.size(); ++k)
            rate[k] = samples[k].gyro_dps[g];
        const PhaseSeries phase = phaseFromRate(std::move(rate), out.sample_rate_hz);
        const auto ms = tauGridFactors(TauGrid{}, DevKind::OverlappingAllan, std::int64_t(phase.x.size()), out.sample_rate_hz);
        out.curves[std::size_t(g)] = computeCurve(phase, ms, opt);
        out.terms[std::size_t(g)] = readNoiseTerms(out.curves[std::size_t(g)]);
    }
    return out;
}

// ---- averaging time --------------------------------------------------------

AveragingDecision decideAveraging(const Profile &profile, const std::vector<PlannedWindow> &plan,
                                  const std::vector<const StaticNoise *> &units)
{
    AveragingDecision d;
    d.unit_failure.assign(units.size(), {});
    for (const PlannedWindow &w : plan) {
        const double r = std::abs(w.rate_dps);
        if (std::find(d.rates_dps.begin(), d.rates_dps.end(), r) == d.rates_dps.end())
            d.rates_dps.push_back(r);
    }
    const AveragingSpec &a = profile.averaging;
    for (double rate : d.rates_dps) {
        double t = a.time_s;
        std::string basis;
        if (a.mode == AveragingSpec::Mode::Fixed) {
            basis = "fixed " + formatFixed(t, 3) + " s";
        } else {
            double need = 0;
            std::string governing;
            for (std::size_t u = 0; u < units.size(); ++u) {
                if (!units[u])
                    continue;
                for (int g = 0; g < 3; ++g) {
                    const DevCurve &c = units[u]->curves[std::size_t(g)];
                    const std::vector<AdevPoint> pts = toAdevPoints(c);
                    if (pts.empty())
                        continue;
                    const AveragingPlan plan = planFromAdevCurve(pts, rate, a.accuracy_deg, a.noise_ratio);
                    double tg = 0;
                    if (plan.averaging_time_s) {
                        tg = *plan.averaging_time_s;
                    } else if (plan.floor_tau_s == pts.back().tau_s) {
                        // Still falling at the capture's longest tau: extend it at the white-noise slope.
                        tg = pts.back().tau_s * std::pow(pts.back().adev_dps / plan.noise_limit_dps, 2);
                    } else {
                        if (d.unit_failure[u].empty())
                            d.unit_failure[u] = "gyro " + std::string(kGyro[g]) + " noise floor " +
                                                formatNumber(plan.floor_dps) + " deg/s at " + formatFixed(plan.floor_tau_s, 2) +
                                                " s is above the limit " + formatNumber(plan.noise_limit_dps) +
                                                " deg/s at " + formatNumber(rate) + " deg/s";
                        continue;
                    }
                    if (tg > need) {
                        need = tg;
                        governing = "slot " + std::to_string(u) + " gyro " + kGyro[g];
                    }
                }
            }
            t = std::clamp(need, a.min_s, a.max_s);
            basis = "auto: " + formatFixed(need, 3) + " s needed (" + (governing.empty() ? std::string("no unit") : governing) +
                    ", Psi_T " + formatNumber(a.accuracy_deg) + " deg, k " + formatNumber(a.noise_ratio) +
                    "), clamped to [" + formatNumber(a.min_s) + ", " + formatNumber(a.max_s) + "]";
        }
        if (a.whole_revolutions) {
            const double rounded = roundUpToWholeRevolutionsS(t, rate);
            const double rev = 360.0 / rate;
            // Above the maximum: the largest whole number of revolutions that fits, if any.
            if (a.mode == AveragingSpec::Mode::Auto && rounded > a.max_s + 1e-9 && a.max_s >= rev)
                t = std::floor(a.max_s / rev) * rev;
            else
                t = rounded;
            basis += ", whole revolutions";
        }
        d.time_s.push_back(t);
        d.basis.push_back(basis + " -> " + formatFixed(t, 3) + " s");
    }
    return d;
}

double windowAveragingS(const PlannedWindow &window, const AveragingDecision &decision)
{
    const double rate = std::abs(window.rate_dps);
    for (std::size_t k = 0; k < decision.rates_dps.size(); ++k) {
        if (decision.rates_dps[k] == rate) {
            if (!window.fixed_averaging_s)
                return decision.time_s[k];
            // A step's own fixed time, rounded the same way as its rate's.
            const bool rounded = decision.basis[k].find("whole revolutions") != std::string::npos;
            return rounded ? roundUpToWholeRevolutionsS(*window.fixed_averaging_s, rate) : *window.fixed_averaging_s;
        }
    }
    throw PreconditionError("windowAveragingS: rate " + formatNumber(rate) + " deg/s is not in the decision");
}

// ---- per unit ----------------------------------------------------------------

double earthResidualFraction(double rate_dps, double window_s)
{
    const double half_turn_rad = units::degToRad(std::abs(rate_dps) * window_s) / 2;
    return half_turn_rad < 1e-12 ? 1.0 : std::abs(std::sin(half_turn_rad) / half_turn_rad);
}

Eigen::Vector3d windowMeanUncertainty(const WindowStats &w, const StaticNoise *noise, const Eigen::Vector3d &axis_unit)
{
    Eigen::Vector3d u = Eigen::Vector3d::Zero();
    const double n = double(std::max<std::int64_t>(w.samples, 1));
    // The horizontal Earth rate turns with the table top; over a window of
    // whole revolutions it averages to zero, otherwise a fraction of it stays,
    // in an unknown direction across the axis (bounded by the full Earth rate:
    // the station's latitude is not configured).
    const double earth = units::dphToDps(units::kEarthRateDph) * earthResidualFraction(w.commanded_rate_dps, w.windowS());
    const Eigen::Vector3d a = axis_unit.normalized();
    for (int g = 0; g < 3; ++g) {
        double var = w.std_dps[g] * w.std_dps[g] / n;
        if (noise)
            var += noise->colouredVariance(g, w.windowS());
        var += earth * earth / 2 * (1 - a[g] * a[g]);
        u[g] = std::sqrt(var);
    }
    return u;
}

std::string UnitAnalysis::reasonText() const
{
    std::string s;
    for (const std::string &r : reasons)
        s += (s.empty() ? "" : "; ") + r;
    return s;
}

UnitAnalysis analyzeUnit(const UnitRunData &unit, const ProfileLimits &limits)
{
    UnitAnalysis a;
    a.slot = unit.slot;
    a.serial = unit.serial;
    const std::uint64_t expected = unit.frames_ok + unit.dropped_frames + unit.corrupt_frames;
    a.dropped_fraction = expected ? double(unit.dropped_frames + unit.corrupt_frames) / double(expected) : 0.0;
    if (!unit.failure.empty())
        a.reasons.push_back(unit.failure);
    if (!unit.averaging_failure.empty())
        a.reasons.push_back("averaging: " + unit.averaging_failure);
    if (a.dropped_fraction > limits.max_dropped_fraction)
        a.reasons.push_back("dropped frames " + formatNumber(a.dropped_fraction) + " of the stream is above the limit " +
                            formatNumber(limits.max_dropped_fraction));
    const StaticNoise *noise = unit.noise ? &*unit.noise : nullptr;
    const Eigen::Matrix3d unit_R_fixture = unit.fixture_R_unit.transpose();

    std::vector<RateStep> cal;
    for (const WindowStats &w : unit.windows) {
        a.saturated_samples += w.saturated;
        if (w.phase != StepPhase::Calibration || w.samples == 0)
            continue;
        RateStep s;
        s.table_rate_dps = unit_R_fixture * w.axis_fixture * w.table_rate_dps;
        s.gyro_mean_dps = w.mean_dps;
        s.gyro_mean_u_dps = windowMeanUncertainty(w, noise, unit_R_fixture * w.axis_fixture);
        s.time_s = double(w.t_start_ns + w.t_end_ns) * 0.5e-9;
        cal.push_back(s);
    }
    if (a.saturated_samples > 0)
        a.reasons.push_back(std::to_string(a.saturated_samples) + " saturated samples in the averaging windows");
    if (!unit.failure.empty()) {
        a.pass = false;
        return a;  // the data stops where the unit failed: no matrix from a partial run
    }
    try {
        a.fit = fitResponse(cal);
        a.alignment = alignmentFromResponse(a.fit.M, a.fit.M_u);
        a.decomposition = decomposeResponse(a.fit.M, a.fit.M_u);
        a.has_matrix = true;
    } catch (const std::exception &e) {
        a.reasons.push_back(std::string("no alignment matrix: ") + e.what());
        return a;
    }
    const MisalignmentDecomposition &d = a.decomposition;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            if (i == j)
                continue;
            a.max_angle_u_deg = std::max(a.max_angle_u_deg, d.phi_u_deg(i, j));
            if (std::abs(d.phi_deg(i, j)) > limits.max_misalignment_deg)
                a.reasons.push_back("out of spec: misalignment phi_" + std::string(kGyro[i]) + kGyro[j] + " " +
                                    formatFixed(d.phi_deg(i, j), 4) + " deg is beyond " + formatNumber(limits.max_misalignment_deg) + " deg");
        }
        if (std::abs(d.scale_error_ppm[i]) > limits.max_scale_error_ppm)
            a.reasons.push_back("out of spec: scale error of gyro " + std::string(kGyro[i]) + " " + formatFixed(d.scale_error_ppm[i], 0) +
                                " ppm is beyond " + formatNumber(limits.max_scale_error_ppm) + " ppm");
    }
    if (a.max_angle_u_deg > limits.max_uncertainty_deg)
        a.reasons.push_back("uncertainty " + formatNumber(a.max_angle_u_deg) + " deg of a misalignment angle is above " +
                            formatNumber(limits.max_uncertainty_deg) + " deg");

    // Verification: + and - windows of each verification step and rate, A applied.
    struct Acc {
        int step;
        double rate;
        std::string axis;
        Eigen::Vector3d axis_unit;
        Eigen::Vector3d pos = Eigen::Vector3d::Zero(), neg = Eigen::Vector3d::Zero();
        Eigen::Vector3d pos_var = Eigen::Vector3d::Zero(), neg_var = Eigen::Vector3d::Zero();
        double pos_rate = 0, neg_rate = 0;
        int np = 0, nn = 0;
    };
    std::vector<Acc> groups;
    for (const WindowStats &w : unit.windows) {
        if (w.phase != StepPhase::Verification || w.samples == 0)
            continue;
        const double mag = std::abs(w.commanded_rate_dps);
        auto it = std::find_if(groups.begin(), groups.end(), [&](const Acc &g) { return g.step == w.step && g.rate == mag; });
        if (it == groups.end()) {
            groups.push_back(Acc{w.step, mag, w.axis, unit_R_fixture * w.axis_fixture});
            it = groups.end() - 1;
        }
        const Eigen::Vector3d u = windowMeanUncertainty(w, noise, unit_R_fixture * w.axis_fixture);
        if (w.commanded_rate_dps > 0) {
            it->pos += w.mean_dps;
            it->pos_var += u.cwiseAbs2();
            it->pos_rate += w.table_rate_dps;
            ++it->np;
        } else {
            it->neg += w.mean_dps;
            it->neg_var += u.cwiseAbs2();
            it->neg_rate += w.table_rate_dps;
            ++it->nn;
        }
    }
    std::vector<VerificationPair> pairs;
    for (const Acc &g : groups) {
        if (g.np == 0 || g.nn == 0)
            continue;
        VerificationPair p;
        p.axis = g.axis_unit;
        // The measured table rates of the two signs: (w+ - w-) / 2.
        p.rate_dps = (g.pos_rate / g.np - g.neg_rate / g.nn) / 2;
        p.gyro_pos_dps = g.pos / g.np;
        p.gyro_neg_dps = g.neg / g.nn;
        p.gyro_pos_u_dps = (g.pos_var / (g.np * g.np)).cwiseSqrt();
        p.gyro_neg_u_dps = (g.neg_var / (g.nn * g.nn)).cwiseSqrt();
        pairs.push_back(p);
    }
    if (!pairs.empty()) {
        // The bias cancels in G+ - G-; the (+ - symmetric) Earth rate along the axis too.
        const std::vector<VerificationResidual> res = verifyAlignment(a.alignment.A, pairs);
        std::size_t k = 0;
        for (const Acc &g : groups) {
            if (g.np == 0 || g.nn == 0)
                continue;
            a.verification.push_back(VerificationAxis{g.axis, g.rate, res[k]});
            const VerificationResidual &r = res[k++];
            if (!a.residual_misalignment_deg || r.misalignment_deg > *a.residual_misalignment_deg) {
                a.residual_misalignment_deg = r.misalignment_deg;
                a.residual_misalignment_u_deg = r.misalignment_u_deg;
            }
            if (!a.residual_scale_error_ppm || std::abs(r.scale_error_ppm) > std::abs(*a.residual_scale_error_ppm)) {
                a.residual_scale_error_ppm = r.scale_error_ppm;
                a.residual_scale_error_u_ppm = r.scale_error_u_ppm;
            }
        }
        if (*a.residual_misalignment_deg > limits.max_residual_misalignment_deg)
            a.reasons.push_back("verification: residual misalignment " + formatFixed(*a.residual_misalignment_deg, 4) +
                                " deg is above " + formatNumber(limits.max_residual_misalignment_deg) + " deg");
        if (std::abs(*a.residual_scale_error_ppm) > limits.max_residual_scale_error_ppm)
            a.reasons.push_back("verification: residual scale error " + formatFixed(*a.residual_scale_error_ppm, 0) +
                                " ppm is above " + formatNumber(limits.max_residual_scale_error_ppm) + " ppm");
    }
    a.pass = a.reasons.empty();
    return a;
}

}  // namespace imualign
