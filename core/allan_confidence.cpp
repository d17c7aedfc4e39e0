#include "imualign/core/allan_confidence.h"

#include "imualign/core/allan_estimators.h"
#include "imualign/core/errors.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace imualign {

namespace {

// log(x^a e^-x / Gamma(a)); for large a through Stirling's series in
// t = x/a - 1, so that the O(a log x) terms cancel analytically, not in rounding.
double logGammaPrefix(double a, double x)
{
    if (a < 50)
        return -x + a * std::log(x) - std::lgamma(a);
    const double t = (x - a) / a;
    const double ia = 1.0 / a;
    const double stirling = ia * (1.0 / 12 - ia * ia * (1.0 / 360 - ia * ia / 1260));
    return a * (std::log1p(t) - t) + 0.5 * std::log(a / (2 * M_PI)) - stirling;
}

// Series for P(a,x), x < a + 1.
double gammaPSeries(double a, double x)
{
    double sum = 1.0 / a;
    double term = sum;
    for (int n = 1; n < 100000000; ++n) {
        term *= x / (a + n);
        sum += term;
        if (std::fabs(term) < std::fabs(sum) * 1e-17)
            break;
    }
    return sum * std::exp(logGammaPrefix(a, x));
}

// Continued fraction (modified Lentz) for Q(a,x), x >= a + 1.
double gammaQContinuedFraction(double a, double x)
{
    const double tiny = 1e-300;
    double b = x + 1.0 - a;
    double c = 1.0 / tiny;
    double d = 1.0 / b;
    double h = d;
    for (int i = 1; i < 100000000; ++i) {
        const double an = -i * (i - a);
        b += 2.0;
        d = an * d + b;
        if (std::fabs(d) < tiny)
            d = tiny;
        c = b + an / c;
        if (std::fabs(c) < tiny)
            c = tiny;
        d = 1.0 / d;
        const double del = d * c;
        h *= del;
        if (std::fabs(del - 1.0) < 1e-16)
            break;
    }
    return std::exp(logGammaPrefix(a, x)) * h;
}

double gammaQ(double a, double x)
{
    return x < a + 1.0 ? 1.0 - gammaPSeries(a, x) : gammaQContinuedFraction(a, x);
}

double normalQuantile(double p)
{
    // Acklam's rational approximation, then one Halley step on erfc.
    static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                               1.383577518672690e+02, -3.066479806614716e+01, 2.506628277459239e+00};
    static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                               6.680131188771972e+01, -1.328068155288572e+01};
    static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                               -2.549732539343734e+00, 4.374664141464968e+00, 2.938163982698783e+00};
    static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                               3.754408661907416e+00};
    double q, r, x;
    if (p < 0.02425) {
        q = std::sqrt(-2 * std::log(p));
        x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
            ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    } else if (p <= 1 - 0.02425) {
        q = p - 0.5;
        r = q * q;
        x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
            (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
    } else {
        q = std::sqrt(-2 * std::log(1 - p));
        x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
            ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    }
    const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
    const double u = e * std::sqrt(2 * M_PI) * std::exp(x * x / 2);
    return x - u / (1 + x * u / 2);
}

}  // namespace

double regularizedGammaP(double a, double x)
{
    require(a > 0, "a", a, "must be > 0");
    require(x >= 0, "x", x, "must be >= 0");
    if (x == 0)
        return 0;
    return x < a + 1.0 ? gammaPSeries(a, x) : 1.0 - gammaQContinuedFraction(a, x);
}

double chiSquaredQuantile(double p, double dof)
{
    require(p > 0 && p < 1, "p", p, "must be in (0, 1)");
    require(dof > 0 && std::isfinite(dof), "dof", dof, "must be > 0");
    const double a = dof / 2.0;
    // Wilson-Hilferty start.
    const double z = normalQuantile(p);
    const double h = 2.0 / (9.0 * dof);
    double x = dof * std::pow(std::max(1.0 - h + z * std::sqrt(h), 1e-3), 3);
    if (!(x > 0))
        x = 1e-3;
    // Work with the smaller tail for accuracy; bracket and refine (Newton with bisection fallback).
    const bool upper = p > 0.5;
    const double target = upper ? 1.0 - p : p;
    auto f = [&](double xx) {  // monotone increasing in xx
        const double half = xx / 2.0;
        return upper ? target - gammaQ(a, half) : regularizedGammaP(a, half) - target;
    };
    double lo = 0, hi = x;
    while (f(hi) < 0)
        hi *= 2;
    for (int it = 0; it < 200; ++it) {
        const double fx = f(x);
        if (fx < 0)
            lo = std::max(lo, x);
        else
            hi = std::min(hi, x);
        // density of chi2 at x (in terms of the gamma variable x/2)
        const double logpdf = (a - 1) * std::log(x / 2) - x / 2 - std::lgamma(a) - std::log(2.0);
        const double pdf = std::exp(logpdf);
        double next = pdf > 0 ? x - fx / pdf : 0.5 * (lo + hi);
        if (!(next > lo && next < hi))
            next = 0.5 * (lo + hi);
        if (std::fabs(next - x) <= 1e-14 * x)
            return next;
        x = next;
    }
    return x;
}

namespace {

double sw(double t, int alpha)
{
    const double at = std::fabs(t);
    switch (alpha) {
    case 2: return -at;
    case 1: return t == 0 ? 0 : t * t * std::log(at);
    case 0: return at * at * at;
    case -1: return t == 0 ? 0 : std::pow(t, 4) * std::log(at);
    case -2: return std::pow(at, 5);
    case -3: return t == 0 ? 0 : std::pow(t, 6) * std::log(at);
    case -4: return std::pow(at, 7);
    }
    return 0;
}

// F = +inf is the limit form s_w(t, alpha + 2).
double sx(double t, double F, int alpha)
{
    if (std::isinf(F))
        return sw(t, alpha + 2);
    return F * F * (2 * sw(t, alpha) - sw(t - 1.0 / F, alpha) - sw(t + 1.0 / F, alpha));
}

double sz(double t, double F, int alpha, int d)
{
    switch (d) {
    case 1: return 2 * sx(t, F, alpha) - sx(t - 1, F, alpha) - sx(t + 1, F, alpha);
    case 2:
        return 6 * sx(t, F, alpha) - 4 * sx(t - 1, F, alpha) - 4 * sx(t + 1, F, alpha) + sx(t - 2, F, alpha) +
               sx(t + 2, F, alpha);
    default:
        return 20 * sx(t, F, alpha) - 15 * sx(t - 1, F, alpha) - 15 * sx(t + 1, F, alpha) +
               6 * sx(t - 2, F, alpha) + 6 * sx(t + 2, F, alpha) - sx(t - 3, F, alpha) - sx(t + 3, F, alpha);
    }
}

double basicSum(double J, double M, double S, double F, int alpha, int d)
{
    const double s0 = sz(0, F, alpha, d);
    double sum = s0 * s0;
    const double sj = sz(J / S, F, alpha, d);
    sum += (1 - J / M) * sj * sj;
    for (int j = 1; j < static_cast<int>(J); ++j) {
        const double v = sz(j / S, F, alpha, d);
        sum += 2 * (1 - j / M) * v * v;
    }
    return sum;
}

struct A01 {
    double a0, a1;
};

// Greenhall 2004 Tables 1 (modified) and 2 (unmodified); rows alpha = 2 .. -4, columns d = 1..3.
const A01 kTable1[7][3] = {{{2.0 / 3, 1.0 / 3}, {7.0 / 9, 0.5}, {22.0 / 25, 2.0 / 3}},
                           {{0.840, 0.345}, {0.997, 0.616}, {1.141, 0.843}},
                           {{1.079, 0.368}, {1.033, 0.607}, {1.184, 0.848}},
                           {{-1, -1}, {1.048, 0.534}, {1.180, 0.816}},
                           {{-1, -1}, {1.302, 0.535}, {1.175, 0.777}},
                           {{-1, -1}, {-1, -1}, {1.194, 0.703}},
                           {{-1, -1}, {-1, -1}, {1.489, 0.702}}};
const A01 kTable2[7][3] = {{{1.5, 0.5}, {35.0 / 18, 1.0}, {231.0 / 100, 1.5}},
                           {{78.6, 25.2}, {790.0, 410.0}, {9950.0, 6520.0}},
                           {{2.0 / 3, 1.0 / 6}, {2.0 / 3, 1.0 / 3}, {7.0 / 9, 0.5}},
                           {{-1, -1}, {0.852, 0.375}, {0.997, 0.617}},
                           {{-1, -1}, {1.079, 0.368}, {1.033, 0.607}},
                           {{-1, -1}, {-1, -1}, {1.053, 0.553}},
                           {{-1, -1}, {-1, -1}, {1.302, 0.535}}};
const A01 kTable3[3] = {{6.0, 4.0}, {15.23, 12.0}, {47.8, 40.0}};  // alpha = 1: b0, b1

double binom(int n, int k)
{
    double r = 1;
    for (int i = 1; i <= k; ++i)
        r = r * (n - k + i) / i;
    return r;
}

}  // namespace

double greenhallEdf(int alpha, int d, std::int64_t m_int, std::int64_t n_phase, bool overlapping, bool modified)
{
    require(d >= 1 && d <= 3, "d", d, "must be 1, 2 or 3");
    require(alpha >= -4 && alpha <= 2 && alpha + 2 * d > 1, "alpha", alpha, "must satisfy -4 <= alpha <= 2, alpha + 2d > 1");
    require(m_int >= 1, "m", static_cast<double>(m_int), "must be >= 1");
    const double m = static_cast<double>(m_int);
    const double N = static_cast<double>(n_phase);
    const double F = modified ? 1.0 : m;
    const double S = overlapping ? m : 1.0;
    const double L = m / F + m * d;
    require(N >= L, "phase points", N, "too few for this averaging factor");
    const double M = 1 + std::floor(S * (N - L) / m);
    const double J = std::min(M, (d + 1) * S);
    const double Jmax = 100;
    const double r = M / S;
    const int row = 2 - alpha;
    if (modified) {
        if (J <= Jmax)
            return 1.0 / (basicSum(J, M, S, 1, alpha, d) / (std::pow(sz(0, 1, alpha, d), 2) * M));
        if (r > d + 1) {
            const A01 t = kTable1[row][d - 1];
            return 1.0 / ((1.0 / r) * (t.a0 - t.a1 / r));
        }
        const double mp = Jmax / r;
        return 1.0 / (basicSum(Jmax, Jmax, mp, 1, alpha, d) / (std::pow(sz(0, 1, alpha, d), 2) * Jmax));
    }
    const double inf = std::numeric_limits<double>::infinity();
    if (alpha <= 0) {
        if (J <= Jmax) {
            const double mp = m * (d + 1) <= Jmax ? m : inf;
            return 1.0 / (basicSum(J, M, S, mp, alpha, d) / (std::pow(sz(0, mp, alpha, d), 2) * M));
        }
        if (r > d + 1) {
            const A01 t = kTable2[row][d - 1];
            return 1.0 / ((1.0 / r) * (t.a0 - t.a1 / r));
        }
        const double mp = Jmax / r;
        return 1.0 / (basicSum(Jmax, Jmax, mp, inf, alpha, d) / (std::pow(sz(0, inf, alpha, d), 2) * Jmax));
    }
    if (alpha == 1) {
        const A01 b = kTable3[d - 1];
        if (J <= Jmax)
            return 1.0 / (basicSum(J, M, S, m, 1, d) / (std::pow(sz(0, m, 1, d), 2) * M));
        if (r > d + 1) {
            const A01 t = kTable2[row][d - 1];
            return 1.0 / ((t.a0 - t.a1 / r) / (std::pow(b.a0 + b.a1 * std::log(m), 2) * r));
        }
        const double mp = Jmax / r;
        return 1.0 / (basicSum(Jmax, Jmax, mp, mp, 1, d) / (std::pow(b.a0 + b.a1 * std::log(m), 2) * Jmax));
    }
    // alpha == 2 (white PM): the correlation of terms k strides apart is
    // rho_k = C(2d, d-k) / C(2d, d), so 1/edf = (1/M) [1 + 2 sum_{k<K} (1 - k/r) rho_k^2]
    // for K = ceil(r) <= d, and (1/M)(a0 - a1/r) with a0 = sum rho_k^2 = C(4d,2d)/C(2d,d)^2,
    // a1 = 2 sum k rho_k^2 = d/2 beyond. (The short branch as printed in some
    // implementations lacks the 1/M and squares only one binomial, giving edf < 1
    // for a few terms; this form joins the long branch continuously at K = d + 1.)
    const double K = std::ceil(r);
    if (K <= d) {
        double s = 0;
        for (int k = 1; k < static_cast<int>(K); ++k)
            s += (1.0 - k / r) * std::pow(binom(2 * d, d - k) / binom(2 * d, d), 2);
        return M / (1.0 + 2.0 * s);
    }
    const double a0 = binom(4 * d, 2 * d) / std::pow(binom(2 * d, d), 2);
    const double a1 = d / 2.0;
    return 1.0 / ((1.0 / M) * (a0 - a1 / r));
}

double totdevEdf(int alpha, std::int64_t m, std::int64_t n_phase)
{
    static const double b[] = {1.50, 1.17, 0.93};
    static const double c[] = {0.0, 0.22, 0.36};
    if (alpha <= 0 && alpha >= -2)
        return b[-alpha] * static_cast<double>(n_phase) / static_cast<double>(m) - c[-alpha];
    return greenhallEdf(alpha, 2, m, n_phase, true, false);
}

double equivalentDof(DevKind kind, int alpha, std::int64_t m, std::int64_t n_phase)
{
    switch (kind) {
    case DevKind::OverlappingAllan: return greenhallEdf(alpha, 2, m, n_phase, true, false);
    case DevKind::Allan: return greenhallEdf(alpha, 2, m, n_phase, false, false);
    case DevKind::ModifiedAllan:
    case DevKind::TimeDev: return greenhallEdf(std::max(alpha, -2), 2, m, n_phase, true, true);
    case DevKind::Hadamard: return greenhallEdf(alpha, 3, m, n_phase, false, false);
    case DevKind::OverlappingHadamard: return greenhallEdf(alpha, 3, m, n_phase, true, false);
    case DevKind::TotalDev: return totdevEdf(alpha, m, n_phase);
    }
    return 1;
}

namespace {

// Stable32's large-edf quantile: A&S 26.4.17 (Wilson-Hilferty) with the normal
// deviate of A&S 26.2.22 (|error| < 3e-3 in x_p as printed), coefficient c1 as
// in Stable32 (0.27601; A&S: 0.27061).
double stable32LargeEdfQuantile(double p, double dof)
{
    constexpr double c0 = 2.30753, c1 = 0.27601, d1 = 0.99229, d2 = 0.04481;
    const double upper = 1.0 - p;  // P(X > chi2) for the wanted quantile
    const double q = std::min(upper, 1.0 - upper);
    const double t = std::sqrt(-2.0 * std::log(q));
    const double x = t - (c0 + c1 * t) / (1.0 + d1 * t + d2 * t * t);
    const double xp = upper <= 0.5 ? x : -x;  // the normal deviate exceeded with probability `upper`
    const double h = 2.0 / (9.0 * dof);
    const double c = 1.0 - h + xp * std::sqrt(h);
    return dof * c * c * c;
}

constexpr double kStable32IterativeEdfMax = 100;

}  // namespace

double chiSquaredQuantile(double p, double dof, ChiSquaredConvention convention)
{
    require(p > 0 && p < 1, "p", p, "must be in (0, 1)");
    require(dof > 0 && std::isfinite(dof), "dof", dof, "must be > 0");
    if (convention == ChiSquaredConvention::Stable32 && dof > kStable32IterativeEdfMax)
        return stable32LargeEdfQuantile(p, dof);
    return chiSquaredQuantile(p, dof);
}

Interval chiSquaredInterval(double dev, double edf, double ci, ChiSquaredConvention convention)
{
    require(ci > 0 && ci < 1, "confidence level", ci, "must be in (0, 1)");
    require(edf > 0, "edf", edf, "must be > 0");
    const double pl = (1.0 - ci) / 2.0;
    const double chi_lo = chiSquaredQuantile(pl, edf, convention);
    const double chi_hi = chiSquaredQuantile(1.0 - pl, edf, convention);
    return {dev * std::sqrt(edf / chi_hi), dev * std::sqrt(edf / chi_lo)};
}

namespace {

// Removes a least-squares polynomial of degree deg (1 or 2) in place.
void detrend(std::vector<double> &v, int deg)
{
    const auto n = static_cast<double>(v.size());
    const double c = (n - 1) / 2.0, s = n / 2.0;
    // Normal equations in the scaled abscissa t in [-1, 1].
    double S[5] = {0, 0, 0, 0, 0}, R[3] = {0, 0, 0};
    for (std::size_t i = 0; i < v.size(); ++i) {
        const double t = (static_cast<double>(i) - c) / s;
        double tp = 1;
        for (int k = 0; k < 5; ++k) {
            S[k] += tp;
            if (k < 3)
                R[k] += tp * v[i];
            tp *= t;
        }
    }
    const int p = deg + 1;
    double A[3][4];
    for (int r = 0; r < p; ++r) {
        for (int q = 0; q < p; ++q)
            A[r][q] = S[r + q];
        A[r][p] = R[r];
    }
    for (int col = 0; col < p; ++col) {  // Gauss-Jordan, well conditioned on [-1, 1]
        for (int r = 0; r < p; ++r) {
            if (r == col)
                continue;
            const double f = A[r][col] / A[col][col];
            for (int q = col; q <= p; ++q)
                A[r][q] -= f * A[col][q];
        }
    }
    double coef[3] = {0, 0, 0};
    for (int r = 0; r < p; ++r)
        coef[r] = A[r][p] / A[r][r];
    for (std::size_t i = 0; i < v.size(); ++i) {
        const double t = (static_cast<double>(i) - c) / s;
        v[i] -= coef[0] + coef[1] * t + coef[2] * t * t;
    }
}

double lag1Acf(const std::vector<double> &v)
{
    double mean = 0;
    for (double e : v)
        mean += e;
    mean /= static_cast<double>(v.size());
    double num = 0, den = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const double a = v[i] - mean;
        den += a * a;
        if (i + 1 < v.size())
            num += a * (v[i + 1] - mean);
    }
    return den > 0 ? num / den : 0;
}

}  // namespace

std::optional<int> identifyNoiseAlpha(const PhaseSeries &phase, std::int64_t m, int dmax)
{
    require(m >= 1, "m", static_cast<double>(m), "must be >= 1");
    constexpr std::size_t kMaxPoints = std::size_t{1} << 16;
    constexpr std::size_t kMinPoints = 32;
    const auto &x = phase.x;
    std::vector<double> v;
    if (phase.from_rate) {
        // m-averages of the rate, from phase differences.
        const std::size_t count = std::min<std::size_t>((x.size() - 1) / static_cast<std::size_t>(m), kMaxPoints);
        if (count < kMinPoints)
            return std::nullopt;
        v.resize(count);
        for (std::size_t j = 0; j < count; ++j)
            v[j] = x[(j + 1) * m] - x[j * m];
        detrend(v, 1);
    } else {
        const std::size_t count = std::min<std::size_t>((x.size() - 1) / static_cast<std::size_t>(m) + 1, kMaxPoints);
        if (count < kMinPoints)
            return std::nullopt;
        v.resize(count);
        for (std::size_t j = 0; j < count; ++j)
            v[j] = x[j * m];
        detrend(v, 2);
    }
    const int phase_add = phase.from_rate ? 0 : 2;
    for (int d = 0;; ++d) {
        const double r1 = lag1Acf(v);
        const double rho = r1 / (1.0 + r1);
        if (rho < 0.25 || d >= dmax) {
            const int alpha = static_cast<int>(-std::lround(2 * rho)) - 2 * d + phase_add;
            return std::clamp(alpha, -2, 2);
        }
        for (std::size_t i = 0; i + 1 < v.size(); ++i)
            v[i] = v[i + 1] - v[i];
        v.pop_back();
        if (v.size() < 4)
            return std::nullopt;
    }
}

}  // namespace imualign
