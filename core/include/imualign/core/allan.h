#pragma once
// Allan deviation engine, the entry point: a deviation curve with term counts
// and confidence intervals over a tau grid. Conventions: NIST SP 1065 /
// Stable32 (see docs/allan.md). Include this header for the whole engine.

#include "imualign/core/allan_confidence.h"
#include "imualign/core/allan_estimators.h"
#include "imualign/core/allan_taus.h"
#include "imualign/core/allan_types.h"
#include "imualign/core/planner.h"

#include <optional>
#include <vector>

namespace imualign {

struct CurveOptions {
    DevKind kind = DevKind::OverlappingAllan;
    double ci = 0.682689492137086;  // confidence level of the bounds, 0 < ci < 1
    // Noise type for the bounds: empty = identify at each tau from the lag-1
    // autocorrelation (carrying the last identified type where too few points remain).
    std::optional<int> alpha;
    bool confidence = true;  // false: skip noise identification and bounds (ci_lo = ci_hi = dev)
};

// The deviation curve of phase at the averaging factors ms (each within
// 1 .. maxAveragingFactor). For each m: tau_s, n, dev, ci bounds, edf, alpha.
// Preconditions: ms non-empty, ascending; 0 < options.ci < 1. threads: for
// the overlapping Allan sweep (overlappingAllanMany).
DevCurve computeCurve(const PhaseSeries &phase, const std::vector<std::int64_t> &ms, const CurveOptions &options,
                      int threads = 1);

// The curve as the planner's AdevPoint list (tau_s, dev), for planFromAdevCurve.
std::vector<AdevPoint> toAdevPoints(const DevCurve &curve);

// The curves of several channels (e.g. three gyro axes) with the same grid,
// on up to `threads` threads (one channel per thread at a time).
// Preconditions as computeCurve for each channel; threads >= 1.
std::vector<DevCurve> computeCurves(const std::vector<const PhaseSeries *> &channels,
                                    const std::vector<std::int64_t> &ms, const CurveOptions &options, int threads);

}  // namespace imualign
