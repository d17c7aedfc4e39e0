#pragma once
// From a run's raw material to each unit's answer: window statistics, the
// static capture's noise, the averaging time, M and M^-1 with uncertainty, the
// verification residuals and the verdict against the profile's limits.
// Pure functions: the live engine and `imualign analyze` (which recomputes a
// run from its recordings) call exactly these, so both print the same table.
//
// Frames: windows carry the table axis in the fixture frame; each unit's
// fixture_R_unit (its slot's nominal rotation) brings it to the unit's frame,
// in which M is expressed (G = M w_unit + b). Rates deg/s, times s, angles deg.

#include "imualign/core/alignment.h"
#include "imualign/core/allan_noise.h"
#include "imualign/core/allan_types.h"
#include "imualign/core/imu_frame.h"
#include "imualign/core/limit_check.h"
#include "imualign/core/profile.h"
#include "imualign/core/response_fit.h"
#include "imualign/core/thermal_result.h"

#include <Eigen/Core>

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace imualign {

// Puts each sample at the moment it was measured, on the host clock. The
// reader stamps a sample when its bytes arrive; a reader starved by a loaded
// machine, or a device's output buffer, delays arrival by up to hundreds of ms,
// which would put samples taken during a ramp inside the next window. The
// device's own clock does not lag: host = device_time + offset, with offset the
// smallest (arrival - device time) seen so far (the least-delayed sample). A
// device restart (its time going backwards) starts the estimate again. Apply it to every sample, in arrival order; the
// live run and `imualign analyze` then agree exactly.
class SampleClock {
public:
    void correct(std::span<ImuSample> samples);
    bool valid() const { return have_; }
    double offsetNs() const { return offset_ns_; }

private:
    bool have_ = false;
    double offset_ns_ = 0;
    double last_device_s_ = 0;
};

// Statistics of one unit's samples inside one averaging window.
struct WindowStats {
    int window = 0;                      // index into the expanded plan (-1: static capture)
    int step = 0;                        // index into Profile::steps
    int thermal_step = -1;               // a thermal run: the set point (ThermalStepRecord::index); else -1
    StepPhase phase = StepPhase::Calibration;
    std::string axis;                    // fixture axis "+x" ...
    Eigen::Vector3d axis_fixture = Eigen::Vector3d::UnitZ();
    double commanded_rate_dps = 0;
    double table_rate_dps = 0;           // mean of the table's measured rate over the window
    int table_reads = 0;
    std::int64_t t_start_ns = 0;         // window [start, end) on the host clock
    std::int64_t t_end_ns = 0;
    std::int64_t samples = 0;
    Eigen::Vector3d mean_dps = Eigen::Vector3d::Zero();
    Eigen::Vector3d std_dps = Eigen::Vector3d::Zero();   // sample standard deviation
    double temperature_c = 0;
    std::int64_t saturated = 0;
    std::int64_t sequence_span = 0;      // last - first device sequence + 1 (frames the window should hold)
    double windowS() const { return double(t_end_ns - t_start_ns) * 1e-9; }
};

// Accumulates samples with host_time_ns in [t_start_ns, t_end_ns) into a window
// (two-pass mean and deviation: exact for the short windows of a run).
class WindowAccumulator {
public:
    WindowAccumulator(std::int64_t t_start_ns, std::int64_t t_end_ns) : t0_(t_start_ns), t1_(t_end_ns) {}
    // Keeps the samples inside the window; returns true once a sample at or after its end was seen.
    bool add(std::span<const ImuSample> samples);
    bool complete() const { return complete_; }
    // Fills the sample fields of `w` (mean, std, counts, temperature, times).
    void finish(WindowStats &w) const;

private:
    std::int64_t t0_, t1_;
    std::vector<ImuSample> kept_;
    bool complete_ = false;
};

// The static capture of one unit: a deviation curve and noise terms per gyro.
struct StaticNoise {
    double sample_rate_hz = 0;                // from the device timestamps
    std::int64_t samples = 0;
    std::array<DevCurve, 3> curves;           // overlapping Allan, octave grid, deg/s
    std::array<NoiseTerms, 3> terms;
    // Standard uncertainty of a mean over tau seconds for gyro i: the white part
    // from the window's own sample deviation (std^2 / n) plus the coloured part
    // of the fitted noise model at tau.
    double colouredVariance(int gyro, double tau_s) const;
};

// Precondition: at least 64 samples with increasing device time.
StaticNoise characteriseStatic(std::span<const ImuSample> samples);

// Why a unit failed during the run (or cannot meet its averaging goal), as a
// code with its numbers beside the engine's sentence: the GUI words the code
// in the operator's language, the CLI and the database keep the sentence.
struct UnitProblem {
    enum class Kind {
        None,
        Vanished,              // the unit's port vanished (detail: the driver's error)
        PortClosed,            // the unit's port is not open (detail: the driver's error)
        SamplesLost,           // value: samples lost because the station read too slowly
        Silent,                // value: seconds without a sample
        NoSamplesAfterWindow,  // window: 0-based plan window after whose end no sample came
        StaticTooShort,        // value: samples of the static capture (fewer than 64)
        NoiseAboveLimit,       // gyro's noise floor `value` deg/s at tau_s is above `limit` deg/s at rate_dps
    };
    Kind kind = Kind::None;
    double value = 0;
    int window = -1;
    int gyro = -1;             // 0 x, 1 y, 2 z
    double limit = 0;
    double tau_s = 0;
    double rate_dps = 0;
    std::string detail;        // the driver's own words, for the engineer
};

// Averaging time per rotation rate, from the static captures (Auto) or the
// profile (Fixed), clamped and rounded as the profile says.
struct AveragingDecision {
    std::vector<double> rates_dps;            // distinct rate magnitudes of the plan
    std::vector<double> time_s;               // one per rate
    std::vector<double> need_s;               // Auto: per rate, the sized time before clamping and rounding
    std::vector<bool> whole_revolutions;      // one per rate: time_s was rounded to whole revolutions
    std::vector<std::string> basis;           // how each time was chosen, in words
    std::vector<std::string> unit_failure;    // per unit: why it cannot meet the goal (empty: it can)
    std::vector<UnitProblem> unit_problem;    // the same as codes (Kind::None: it can)
};
AveragingDecision decideAveraging(const Profile &profile, const std::vector<PlannedWindow> &plan,
                                  const std::vector<const StaticNoise *> &units);
// The averaging time of one window of the plan under the decision.
double windowAveragingS(const PlannedWindow &window, const AveragingDecision &decision);

// Everything known of one unit at the end of a run.
struct UnitRunData {
    int slot = 0;
    std::string serial;
    Eigen::Matrix3d fixture_R_unit = Eigen::Matrix3d::Identity();
    std::vector<WindowStats> windows;         // rotation windows, plan order
    std::optional<StaticNoise> noise;
    std::uint64_t frames_ok = 0;              // over the run
    std::uint64_t dropped_frames = 0;
    std::uint64_t corrupt_frames = 0;
    std::string failure;                      // set when the unit failed during the run
    UnitProblem problem;                      // the same as a code
    std::string averaging_failure;            // from decideAveraging
    UnitProblem averaging_problem;            // the same as a code
    std::optional<double> latitude_deg;       // the station's, when configured (Earth-rate term)
};

struct VerificationAxis {
    std::string axis;                         // fixture axis
    double rate_dps = 0;
    VerificationResidual residual;            // in the unit frame
};

struct UnitAnalysis {
    int slot = 0;
    std::string serial;
    // The verdict, derived from the four below (judgeUnit): pass when there is
    // no run problem, no fit problem, the run is complete and every check
    // passed; the reasons are the run problems, the failed checks' texts (in
    // check order), the fit problem and the incompleteness.
    bool pass = false;
    std::vector<std::string> reasons;         // why it failed; empty when it passed
    std::vector<std::string> run_problems;    // the unit failed during the run; its averaging goal cannot be met
    std::vector<LimitCheck> checks;           // the typed measurements against the limits (limit_check.h)
    std::string fit_problem;                  // "no alignment matrix: ..." (no matrix checks follow)
    double fit_condition = 0;                 // cond(M) when M was refused as ill-conditioned (IllConditionedError), else 0
    std::string incomplete;                   // "incomplete run: ..." (run_completeness.h): the last reason
    bool incomplete_static = false;           // the same as numbers: no static capture,
    int incomplete_missing = 0;               // windows missing of
    int incomplete_planned = 0;               // the windows planned
    bool has_matrix = false;
    ResponseFit fit;                          // M, M_u, bias, ...
    AlignmentMatrix alignment;                // A = M^-1
    MisalignmentDecomposition decomposition;
    std::vector<VerificationAxis> verification;
    std::optional<double> residual_misalignment_deg;   // largest over the verification axes
    std::optional<double> residual_misalignment_u_deg;
    std::optional<double> residual_scale_error_ppm;    // largest |.|
    std::optional<double> residual_scale_error_u_ppm;
    double dropped_fraction = 0;
    double max_angle_u_deg = 0;               // largest standard uncertainty of a misalignment angle
    std::int64_t saturated_samples = 0;
    std::optional<UnitThermal> thermal;       // a thermal run only (thermal_result.h); M above is the reference set point's
    std::string reasonText() const;           // "; "-joined
};

// M from the calibration windows (least squares with bias), A = M^-1, the
// verification residuals with A applied, the limit checks and the verdict.
UnitAnalysis analyzeUnit(const UnitRunData &unit, const ProfileLimits &limits);
// Derives pass and reasons from run_problems, checks and fit_problem.
void judgeUnit(UnitAnalysis &analysis);

// The unit's verification windows with a given A applied instead of its own
// calibration's (a thermal run's held-out set point with the model's
// M(T)^-1): the worst axis' residual misalignment and its standard
// uncertainty, deg (as UnitAnalysis::residual_misalignment_deg and _u_deg);
// empty without a paired verification step.
struct VerificationWorst {
    double misalignment_deg = 0;
    double misalignment_u_deg = 0;
};
std::optional<VerificationWorst> verifyWithAlignment(const UnitRunData &unit, const Eigen::Matrix3d &A);

// The standard uncertainty of each gyro's window mean: the white part from the
// window's own sample deviation (std^2 / n), the coloured part of the static
// capture's noise model at the window length, and the horizontal Earth rate a
// window of not-whole revolutions leaves (a fraction |sinc(wT/2)| of up to
// Earth rate, across axis_unit, the table axis in the unit frame).
Eigen::Vector3d windowMeanUncertainty(const WindowStats &w, const StaticNoise *noise, const Eigen::Vector3d &axis_unit,
                                      std::optional<double> latitude_deg = std::nullopt);
// The horizontal component of the Earth rate, Omega_E |cos(latitude)| (deg/s),
// the part that turns with a vertical table axis; Omega_E when the latitude is
// not known (a bound). The vertical part Omega_E sin(latitude) lies along the
// table axis: a constant offset that the +/- windows cancel.
double horizontalEarthRateDps(std::optional<double> latitude_deg);
// The fraction of a rotating vector a window of |rate| * window_s degrees leaves:
// |sin(x) / x| with x half the angle turned (0 for whole revolutions).
double earthResidualFraction(double rate_dps, double window_s);

}  // namespace imualign
