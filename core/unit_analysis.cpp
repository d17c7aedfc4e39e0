// One unit's answer from its run data: the response fit, the verification
// with A applied, the limit checks and the verdict derived from them
// (run_analysis.cpp holds the windows, the static capture and the averaging).
#include "imualign/core/run_analysis.h"

#include "imualign/core/errors.h"

#include <algorithm>
#include <cmath>

namespace imualign {
namespace {

const char *kAxis[3] = {"x", "y", "z"};

// The rotation windows of the calibration phase as the fit's rate steps, in the unit frame.
std::vector<RateStep> calibrationSteps(const UnitRunData &unit, const StaticNoise *noise, const Eigen::Matrix3d &unit_R_fixture)
{
    std::vector<RateStep> cal;
    for (const WindowStats &w : unit.windows) {
        if (w.phase != StepPhase::Calibration || w.samples == 0)
            continue;
        RateStep s;
        s.table_rate_dps = unit_R_fixture * w.axis_fixture * w.table_rate_dps;
        s.gyro_mean_dps = w.mean_dps;
        s.gyro_mean_u_dps = windowMeanUncertainty(w, noise, unit_R_fixture * w.axis_fixture, unit.latitude_deg);
        s.time_s = double(w.t_start_ns + w.t_end_ns) * 0.5e-9;
        cal.push_back(s);
    }
    return cal;
}

// The + and - windows of one verification step at one rate magnitude.
struct VerificationGroup {
    int step;
    double rate;
    std::string axis;
    Eigen::Vector3d axis_unit;
    Eigen::Vector3d pos = Eigen::Vector3d::Zero(), neg = Eigen::Vector3d::Zero();
    Eigen::Vector3d pos_var = Eigen::Vector3d::Zero(), neg_var = Eigen::Vector3d::Zero();
    double pos_rate = 0, neg_rate = 0;
    int np = 0, nn = 0;
    bool paired() const { return np > 0 && nn > 0; }
};

std::vector<VerificationGroup> verificationGroups(const UnitRunData &unit, const StaticNoise *noise,
                                                  const Eigen::Matrix3d &unit_R_fixture)
{
    std::vector<VerificationGroup> groups;
    for (const WindowStats &w : unit.windows) {
        if (w.phase != StepPhase::Verification || w.samples == 0)
            continue;
        const double mag = std::abs(w.commanded_rate_dps);
        auto it = std::find_if(groups.begin(), groups.end(), [&](const VerificationGroup &g) { return g.step == w.step && g.rate == mag; });
        if (it == groups.end()) {
            groups.push_back(VerificationGroup{w.step, mag, w.axis, unit_R_fixture * w.axis_fixture});
            it = groups.end() - 1;
        }
        const Eigen::Vector3d u = windowMeanUncertainty(w, noise, unit_R_fixture * w.axis_fixture, unit.latitude_deg);
        const bool pos = w.commanded_rate_dps > 0;
        (pos ? it->pos : it->neg) += w.mean_dps;
        (pos ? it->pos_var : it->neg_var) += u.cwiseAbs2();
        (pos ? it->pos_rate : it->neg_rate) += w.table_rate_dps;
        ++(pos ? it->np : it->nn);
    }
    return groups;
}

VerificationPair pairOf(const VerificationGroup &g)
{
    VerificationPair p;
    p.axis = g.axis_unit;
    // The measured table rates of the two signs: (w+ - w-) / 2.
    p.rate_dps = (g.pos_rate / g.np - g.neg_rate / g.nn) / 2;
    p.gyro_pos_dps = g.pos / g.np;
    p.gyro_neg_dps = g.neg / g.nn;
    p.gyro_pos_u_dps = (g.pos_var / (g.np * g.np)).cwiseSqrt();
    p.gyro_neg_u_dps = (g.neg_var / (g.nn * g.nn)).cwiseSqrt();
    return p;
}

// The verification residuals with A applied, and the worst of them.
void verifyUnit(const UnitRunData &unit, const StaticNoise *noise, const Eigen::Matrix3d &unit_R_fixture, UnitAnalysis &a)
{
    const std::vector<VerificationGroup> groups = verificationGroups(unit, noise, unit_R_fixture);
    std::vector<VerificationPair> pairs;
    for (const VerificationGroup &g : groups)
        if (g.paired())
            pairs.push_back(pairOf(g));
    if (pairs.empty())
        return;
    // The bias cancels in G+ - G-; the (+ - symmetric) Earth rate along the axis too.
    const std::vector<VerificationResidual> res = verifyAlignment(a.alignment.A, pairs);
    std::size_t k = 0;
    for (const VerificationGroup &g : groups) {
        if (!g.paired())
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
}

// The raw matrix against the limits: each misalignment angle and scale error
// (gyro by gyro), then the largest angle uncertainty.
void matrixChecks(const ProfileLimits &limits, UnitAnalysis &a)
{
    const MisalignmentDecomposition &d = a.decomposition;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            if (i == j)
                continue;
            a.max_angle_u_deg = std::max(a.max_angle_u_deg, d.phi_u_deg(i, j));
            a.checks.push_back(limitCheck(std::string("misalignment_") + kAxis[i] + kAxis[j] + "_deg", d.phi_deg(i, j),
                                          d.phi_u_deg(i, j), limits.max_misalignment_deg, "deg", true));
        }
        a.checks.push_back(limitCheck(std::string("scale_error_") + kAxis[i] + "_ppm", d.scale_error_ppm[i], d.scale_error_u_ppm[i],
                                      limits.max_scale_error_ppm, "ppm", true));
    }
    a.checks.push_back(limitCheck("misalignment_uncertainty_deg", a.max_angle_u_deg, 0, limits.max_uncertainty_deg, "deg", false));
}

void verificationChecks(const ProfileLimits &limits, UnitAnalysis &a)
{
    if (a.residual_misalignment_deg)
        a.checks.push_back(limitCheck("residual_misalignment_deg", *a.residual_misalignment_deg, a.residual_misalignment_u_deg.value_or(0),
                                      limits.max_residual_misalignment_deg, "deg", false));
    if (a.residual_scale_error_ppm)
        a.checks.push_back(limitCheck("residual_scale_error_ppm", *a.residual_scale_error_ppm, a.residual_scale_error_u_ppm.value_or(0),
                                      limits.max_residual_scale_error_ppm, "ppm", true));
}

// What the run says of the unit's stream: its own failure, its averaging goal,
// the frames it dropped and the samples it saturated.
void streamChecks(const UnitRunData &unit, const ProfileLimits &limits, UnitAnalysis &a)
{
    const std::uint64_t expected = unit.frames_ok + unit.dropped_frames + unit.corrupt_frames;
    a.dropped_fraction = expected ? double(unit.dropped_frames + unit.corrupt_frames) / double(expected) : 0.0;
    if (!unit.failure.empty())
        a.run_problems.push_back(unit.failure);
    if (!unit.averaging_failure.empty())
        a.run_problems.push_back("averaging: " + unit.averaging_failure);
    a.checks.push_back(limitCheck("dropped_fraction", a.dropped_fraction, 0, limits.max_dropped_fraction, "fraction", false));
    for (const WindowStats &w : unit.windows)
        a.saturated_samples += w.saturated;
    a.checks.push_back(limitCheck("saturated_samples", double(a.saturated_samples), 0, 0, "samples", false));
}

}  // namespace

LimitCheck limitCheck(std::string id, double value, double u, double limit, std::string unit, bool magnitude)
{
    const bool beyond = (magnitude ? std::abs(value) : value) > limit;
    return LimitCheck{std::move(id), value, u, limit, std::move(unit), !beyond};
}

std::string failureText(const LimitCheck &c)
{
    const std::string &id = c.id;
    const std::string limit = formatNumber(c.limit);
    if (id == "dropped_fraction")
        return "dropped frames " + formatNumber(c.value) + " of the stream is above the limit " + limit;
    if (id == "saturated_samples")
        return std::to_string(std::int64_t(c.value)) + " saturated samples in the averaging windows";
    if (id == "misalignment_uncertainty_deg")
        return "uncertainty " + formatNumber(c.value) + " deg of a misalignment angle is above " + limit + " deg";
    if (id == "residual_misalignment_deg")
        return "verification: residual misalignment " + formatFixed(c.value, 4) + " deg is above " + limit + " deg";
    if (id == "residual_scale_error_ppm")
        return "verification: residual scale error " + formatFixed(c.value, 0) + " ppm is above " + limit + " ppm";
    if (id == "thermal_held_out_residual_deg")
        return "held-out temperature: residual misalignment after compensation " + formatFixed(c.value, 4) + " deg is above " + limit + " deg";
    if (id == "thermal_held_out_bias_sigma")
        return "held-out temperature: bias differs from the model by " + formatFixed(c.value, 2) + " sigma, above " + limit;
    if (id == "thermal_sensor_chamber_c")
        return "temperature sensor differs from the chamber by " + formatFixed(c.value, 2) + " C, beyond " + limit + " C";
    if (id.starts_with("misalignment_") && id.size() == 19)  // misalignment_<ij>_deg
        return "out of spec: misalignment phi_" + id.substr(13, 2) + " " + formatFixed(c.value, 4) + " deg is beyond " + limit + " deg";
    if (id.starts_with("scale_error_") && id.size() == 17)  // scale_error_<i>_ppm
        return "out of spec: scale error of gyro " + id.substr(12, 1) + " " + formatFixed(c.value, 0) + " ppm is beyond " + limit + " ppm";
    return id + " " + formatNumber(c.value) + " " + c.unit + " is beyond " + limit + " " + c.unit;
}

std::optional<VerificationWorst> verifyWithAlignment(const UnitRunData &unit, const Eigen::Matrix3d &A)
{
    UnitAnalysis a;
    a.alignment.A = A;
    verifyUnit(unit, unit.noise ? &*unit.noise : nullptr, unit.fixture_R_unit.transpose(), a);
    if (!a.residual_misalignment_deg)
        return std::nullopt;
    return VerificationWorst{*a.residual_misalignment_deg, a.residual_misalignment_u_deg.value_or(0)};
}

std::string UnitAnalysis::reasonText() const
{
    std::string s;
    for (const std::string &r : reasons)
        s += (s.empty() ? "" : "; ") + r;
    return s;
}

void judgeUnit(UnitAnalysis &a)
{
    a.reasons = a.run_problems;
    for (const LimitCheck &c : a.checks)
        if (!c.passed)
            a.reasons.push_back(failureText(c));
    if (!a.fit_problem.empty())
        a.reasons.push_back(a.fit_problem);
    if (!a.incomplete.empty())
        a.reasons.push_back(a.incomplete);
    a.pass = a.reasons.empty();
}

UnitAnalysis analyzeUnit(const UnitRunData &unit, const ProfileLimits &limits)
{
    UnitAnalysis a;
    a.slot = unit.slot;
    a.serial = unit.serial;
    streamChecks(unit, limits, a);
    if (!unit.failure.empty()) {
        judgeUnit(a);
        return a;  // the data stops where the unit failed: no matrix from a partial run
    }
    const StaticNoise *noise = unit.noise ? &*unit.noise : nullptr;
    const Eigen::Matrix3d unit_R_fixture = unit.fixture_R_unit.transpose();
    try {
        a.fit = fitResponse(calibrationSteps(unit, noise, unit_R_fixture));
        a.alignment = alignmentFromResponse(a.fit.M, a.fit.M_u);
        a.decomposition = decomposeResponse(a.fit.M, a.fit.M_u);
        a.has_matrix = true;
    } catch (const IllConditionedError &e) {
        a.fit_condition = e.condition();  // the operator view says to check the remount
        a.fit_problem = std::string("no alignment matrix: ") + e.what();
        judgeUnit(a);
        return a;
    } catch (const std::exception &e) {
        a.fit_problem = std::string("no alignment matrix: ") + e.what();
        judgeUnit(a);
        return a;
    }
    matrixChecks(limits, a);
    verifyUnit(unit, noise, unit_R_fixture, a);
    verificationChecks(limits, a);
    judgeUnit(a);
    return a;
}

}  // namespace imualign
