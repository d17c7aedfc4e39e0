#pragma once
// Allan-family estimators over one phase (angle) array, NIST SP 1065 / Stable32
// conventions. Every estimator is one pass over the phase array with no
// per-tau temporaries; memory stays at the one array of N phase points.

#include "imualign/core/allan_types.h"

#include <cstdint>
#include <vector>

namespace imualign {

// Turns rate samples y_0..y_{N-1} (rate units, e.g. deg/s) held in `buf` into
// the phase series x_0 = 0, x_k = sum_{i<k} (y_i - mean) / rate_hz (e.g. deg),
// N + 1 points, in place. Mean and running sum use compensated (Neumaier)
// summation, so 1e8 samples lose no precision; when every sample is a whole
// number (raw counts) the sum is exact in 128-bit integers and each x_k is
// rounded once. Reserve one element of spare capacity to avoid a
// reallocation. Preconditions: rate_hz > 0, N >= 1.
PhaseSeries phaseFromRate(std::vector<double> &&buf, double rate_hz);

// Same for integer counts (e.g. raw LSBs) scaled by lsb: the running sum is
// exact in 64-bit integers and each x_k is rounded once. The counts are consumed.
// Preconditions: rate_hz > 0, lsb > 0, counts non-empty, |sum| < 2^62.
PhaseSeries phaseFromCounts(const std::vector<std::int64_t> &counts, double lsb, double rate_hz);

// Wraps angle samples (e.g. deg) at rate_hz. Preconditions: rate_hz > 0, N >= 2.
PhaseSeries phaseFromAngle(std::vector<double> &&x, double rate_hz);

// Largest averaging factor the estimator supports for N phase points
// (at least one term): adev/oadev/totdev (N-1)/2, mdev/tdev N/3, hdev/ohdev (N-1)/3.
std::int64_t maxAveragingFactor(DevKind kind, std::int64_t n_phase);

// Stable32's term count n for kind at m (oadev N-2m, adev floor((N-1)/m)-1,
// mdev/tdev N-3m+1, hdev floor((N-1)/m)-2, ohdev N-3m, totdev N-2).
std::int64_t termCount(DevKind kind, std::int64_t m, std::int64_t n_phase);

// The deviation at averaging factor m over phase x (units of x per second; tdev
// in units of x). Preconditions: 1 <= m <= maxAveragingFactor(kind, x.size()).
double deviation(DevKind kind, const std::vector<double> &x, double rate_hz, std::int64_t m);

// Overlapping Allan deviation at every m of `ms` (each 1 <= m <= (N-1)/2) in
// one cache-blocked sweep over x: faster than calling deviation() per m
// because the phase array is streamed from memory once per group of taus.
// threads > 1: the short taus and the long ones on two threads (same sums).
std::vector<double> overlappingAllanMany(const std::vector<double> &x, double rate_hz,
                                         const std::vector<std::int64_t> &ms, int threads = 1);

}  // namespace imualign
