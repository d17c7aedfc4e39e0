#pragma once
// Averaging-time planner (article Example 3): how long to average each
// rate-table step so that gyro noise stays a factor k below the alignment goal.
// Rates in deg/s, angles in degrees, times in seconds.

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace imualign {

// Noise limit w_TR * sin(Psi_T) / k (deg/s). Example 3: 100 deg/s, 0.1 deg,
// k = 10 -> 0.01745 deg/s = 62.8 deg/h.
// Preconditions: rate_dps > 0, 0 < accuracy_deg < 90, noise_ratio > 0.
double noiseLimitDps(double rate_dps, double accuracy_deg, double noise_ratio);

// Averaging time at which white noise of angle random walk N (deg/sqrt(h))
// averages down to the limit: sigma(tau) = (N/60) / sqrt(tau) deg/s, so
// tau = ((N/60) / limit)^2. Example 3 with 0.3 deg/sqrt(h): 0.082 s.
// Preconditions: arw > 0, limit > 0.
double averagingTimeFromArwS(double arw_deg_per_rt_h, double noise_limit_dps);

// One point of an Allan deviation curve of rate data.
struct AdevPoint {
    double tau_s = 0;
    double adev_dps = 0;
};

// Reads "tau_s,dev" rows (dev in deg/s). Blank lines and '#' comments are
// skipped; a first non-numeric row is taken as a header, and when it names
// columns "tau_s" and "dev" those are read (so `imualign adev --csv` output
// feeds the planner); otherwise the first two columns, more are ignored. Throws PreconditionError naming source:line for
// a malformed row, a non-positive or non-finite value, taus that do not
// increase, or an empty curve.
std::vector<AdevPoint> readAdevCsv(std::istream &in, const std::string &source_name);

struct AveragingPlan {
    double noise_limit_dps = 0;
    // The shortest averaging time whose deviation is at or below the limit
    // (log-log interpolation between curve points); empty when none is.
    std::optional<double> averaging_time_s;
    bool limit_met_at_first_point = false;  // the curve is already below the limit at its shortest tau
    double floor_dps = 0;                   // the curve's minimum
    double floor_tau_s = 0;                 // where it occurs
    // When the floor is above the limit: the rate at which the floor meets it,
    // k * floor / sin(Psi_T).
    std::optional<double> rate_needed_dps;
};

// Preconditions as noiseLimitDps; curve non-empty with increasing tau.
AveragingPlan planFromAdevCurve(const std::vector<AdevPoint> &curve, double rate_dps, double accuracy_deg,
                                double noise_ratio);

// Rounds an averaging time up to whole table revolutions at rate_dps, which
// averages out Earth rate and other once-per-revolution errors.
// Preconditions: time_s >= 0, rate_dps != 0.
double roundUpToWholeRevolutionsS(double time_s, double rate_dps);

}  // namespace imualign
