#pragma once
// Confidence intervals of Allan-family deviations: chi-squared quantiles,
// equivalent degrees of freedom (Greenhall & Riley 2003/2004 algorithm; SP 1065
// Table 7 for totdev) and power-law noise identification from the lag-1
// autocorrelation (Riley & Greenhall 2004).

#include "imualign/core/allan_types.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace imualign {

// Regularized lower incomplete gamma P(a, x). Preconditions: a > 0, x >= 0.
double regularizedGammaP(double a, double x);

// The p-quantile of the chi-squared distribution with dof degrees of freedom
// (dof may be fractional): Wilson-Hilferty start, Newton/bisection refinement
// to ~1e-12 relative. Preconditions: 0 < p < 1, dof > 0.
double chiSquaredQuantile(double p, double dof);

// Greenhall's EDF for a variance with d differences (2 Allan, 3 Hadamard) at
// averaging factor m over n_phase phase points, noise alpha (-4..2, alpha + 2d > 1).
// overlapping: stride tau0 (oadev, ohdev, mdev); modified: mdev/tdev.
// Preconditions: 1 <= d <= 3, m >= 1, n_phase > m*d (+m for unmodified).
double greenhallEdf(int alpha, int d, std::int64_t m, std::int64_t n_phase, bool overlapping, bool modified);

// Totdev EDF, SP 1065 Table 7: b N/m - c for alpha 0, -1, -2 (N phase points,
// as Stable32); other alphas fall back to Greenhall's overlapping Allan EDF.
double totdevEdf(int alpha, std::int64_t m, std::int64_t n_phase);

// The EDF this engine uses for kind at m (tdev shares mdev's).
double equivalentDof(DevKind kind, int alpha, std::int64_t m, std::int64_t n_phase);

// How the chi-squared quantiles behind a confidence interval are computed.
//  - Exact: the quantile of the chi-squared distribution (to ~1e-12 relative).
//  - Stable32: the convention of W. Riley's Stable32 (the program behind the
//    published reference bounds, e.g. for the NBS 1000-point set): for
//    edf <= 100 the quantile is solved iteratively (here: exactly; Stable32's
//    own iteration agrees to about 4 digits), for edf > 100 the Wilson-Hilferty
//    cube of Abramowitz & Stegun 26.4.17,
//        chi2(p, edf) = edf (1 - h + x_p sqrt(h))^3,  h = 2 / (9 edf),
//    with the normal deviate x_p from the rational approximation A&S 26.2.22
//    (t = sqrt(-2 ln q), x = t - (c0 + c1 t) / (1 + d1 t + d2 t^2) for the upper
//    tail q <= 1/2) using Stable32's coefficient c1 = 0.27601 (A&S prints
//    0.27061). Its bounds are narrower than the exact ones by 4.4e-4 relative
//    just above edf = 100, 1.3e-4 at edf = 1000, 4e-5 at 1e4 (~1/sqrt(edf)),
//    and jump at edf = 100.
enum class ChiSquaredConvention {
    Exact,
    Stable32,
};

// chiSquaredQuantile under a convention (Exact: the function above).
// Preconditions: 0 < p < 1, dof > 0.
double chiSquaredQuantile(double p, double dof, ChiSquaredConvention convention);

struct Interval {
    double lo = 0;
    double hi = 0;
};
// Two-sided interval of level ci (e.g. 0.683) on a deviation with edf degrees
// of freedom: dev * sqrt(edf / chi2(1 - (1-ci)/2)) .. dev * sqrt(edf / chi2((1-ci)/2)),
// the quantiles computed under convention (the engine's curves use Exact;
// Stable32 reproduces Stable32's printed bounds, see above).
// Preconditions: 0 < ci < 1, edf > 0, dev >= 0.
Interval chiSquaredInterval(double dev, double edf, double ci,
                            ChiSquaredConvention convention = ChiSquaredConvention::Exact);

// Dominant power-law noise at averaging factor m from the lag-1
// autocorrelation of the phase (decimated by m, quadratic trend removed; or the
// m-averaged rate, linear trend removed, when the series came from rate data),
// differenced until rho < 0.25 (d <= dmax). Returns alpha in -2..2 or empty when
// fewer than 32 decimated points are left. Uses at most 2^16 points
// (a bounded temporary), taken from the start of the series.
std::optional<int> identifyNoiseAlpha(const PhaseSeries &phase, std::int64_t m, int dmax = 2);

}  // namespace imualign
