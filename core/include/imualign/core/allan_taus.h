#pragma once
// Tau grids for deviation curves: which averaging factors m to evaluate.

#include "imualign/core/allan_types.h"

#include <cstdint>
#include <string>
#include <vector>

namespace imualign {

struct TauGrid {
    enum class Kind { Octave, Decade, PerDecade, List, All };
    Kind kind = Kind::Octave;
    int per_decade = 0;          // PerDecade: points per decade (>= 1)
    std::vector<double> taus_s;  // List: requested averaging times (s)
};

// Parses "octave", "decade", "all", "per-decade:N", "list:T1,T2,...".
// Throws PreconditionError naming the text when it is none of these.
TauGrid parseTauGrid(const std::string &text);

// "all" is refused when it would take longer than this on one core.
constexpr double kAllTauMaxSeconds = 60;

// Estimated seconds for every m of kind over n_phase points on one core of the
// project's machine type (per-term costs measured with bench_allan).
double allTauSecondsEstimate(DevKind kind, std::int64_t n_phase);

// The averaging factors of the grid for kind over n_phase points at rate_hz,
// ascending and unique, each within 1 .. maxAveragingFactor(kind, n_phase):
// octave 2^k; decade 1, 2, 4 x 10^k; per-decade round(10^(j/N)); list
// round(tau * rate_hz); all every m. Throws PreconditionError when a listed tau
// is below 1/rate_hz or above the largest tau the data supports, when no tau
// fits at all (too few samples), or when "all" would exceed
// kAllTauMaxSeconds (the message gives the estimate and suggests per-decade).
std::vector<std::int64_t> tauGridFactors(const TauGrid &grid, DevKind kind, std::int64_t n_phase, double rate_hz);

}  // namespace imualign
