#pragma once
// Value types of the Allan deviation engine (NIST SP 1065 / Stable32
// conventions). Rate data is "frequency-type" (y, e.g. deg/s); angle data is
// "phase-type" (x, e.g. deg). tau = m / rate_hz.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace imualign {

// Which statistic. The deviation is in the units of the rate data (deg/s for a
// gyro), except TimeDev which is in the units of the angle data (deg).
enum class DevKind {
    OverlappingAllan,     // oadev (the default)
    Allan,                // adev, non-overlapping
    ModifiedAllan,        // mdev
    Hadamard,             // hdev, non-overlapping
    OverlappingHadamard,  // ohdev
    TimeDev,              // tdev = tau / sqrt(3) * mdev
    TotalDev,             // totdev, doubly reflected, no bias correction
};

// "oadev", "adev", ... (the CLI's names); parseDevKind returns empty for an unknown name.
std::string devKindName(DevKind kind);
std::optional<DevKind> parseDevKind(const std::string &name);

// Power-law noise type as the exponent alpha of the rate PSD S_y(f) ~ f^alpha:
// +2 white PM (quantization), +1 flicker PM, 0 white FM (angle random walk),
// -1 flicker FM (bias instability), -2 random walk FM (rate random walk).
std::string noiseTypeName(int alpha);

// The phase (angle) series every estimator works on, plus how it was made.
struct PhaseSeries {
    std::vector<double> x;      // angle samples x_0 .. x_{N-1} (N phase points)
    double rate_hz = 1;         // sample rate; tau0 = 1 / rate_hz
    bool from_rate = true;      // built from rate data (cumulative sum) or given as angle
    double removed_mean = 0;    // mean of the rate data removed before summing (rate units)
};

// One tau of a deviation curve.
struct DevPoint {
    std::int64_t m = 0;       // averaging factor
    double tau_s = 0;         // m / rate_hz
    std::int64_t n = 0;       // number of terms in the sum (Stable32's count)
    double dev = 0;           // the deviation
    double ci_lo = 0;         // confidence bounds on dev (same units)
    double ci_hi = 0;
    double edf = 0;           // equivalent degrees of freedom behind the bounds
    int alpha = 0;            // noise type used for the bounds (identified or forced)
    bool alpha_identified = true;  // false when forced by the caller or carried over
};

struct DevCurve {
    DevKind kind = DevKind::OverlappingAllan;
    double rate_hz = 1;
    std::int64_t n_phase = 0;  // N, number of phase points
    double ci = 0.682689492137086;  // confidence level of ci_lo/ci_hi
    std::vector<DevPoint> points;
};

}  // namespace imualign
