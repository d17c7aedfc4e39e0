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

// Largest number of term evaluations (sum of n over the taus) that "all" may
// take: about a minute of one core. Above it tauGridFactors refuses.
constexpr double kAllTauMaxTermEvaluations = 3e10;

// The averaging factors of the grid for kind over n_phase points at rate_hz,
// ascending and unique, each within 1 .. maxAveragingFactor(kind, n_phase):
// octave 2^k; decade 1, 2, 4 x 10^k; per-decade round(10^(j/N)); list
// round(tau * rate_hz); all every m. Throws PreconditionError when a listed tau
// is below 1/rate_hz or above the largest tau the data supports, when no tau
// fits at all (too few samples), or when "all" would exceed
// kAllTauMaxTermEvaluations (the message says so and suggests per-decade).
std::vector<std::int64_t> tauGridFactors(const TauGrid &grid, DevKind kind, std::int64_t n_phase, double rate_hz);

}  // namespace imualign
