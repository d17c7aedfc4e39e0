#include "imualign/core/allan_noise.h"

#include "imualign/core/errors.h"

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

namespace imualign {

namespace {

struct Pt {
    double tau, dev, edf;
};

double localSlope(const std::vector<Pt> &p, std::size_t i)
{
    const std::size_t a = i > 0 ? i - 1 : i;
    const std::size_t b = i + 1 < p.size() ? i + 1 : i;
    if (a == b)
        return 0;
    return std::log(p[b].dev / p[a].dev) / std::log(p[b].tau / p[a].tau);
}

std::string fmt(double v)
{
    std::ostringstream s;
    s.precision(4);
    s << v;
    return s.str();
}

// The line dev = c * tau^slope. Where the curve has that slope (within 0.25)
// at points with edf >= 10, c is their edf-weighted mean in log (the term
// dominates there); otherwise the line touching the curve from below, an upper
// bound on the term.
TermReadOff readLine(const std::vector<Pt> &p, double slope, double scale, const std::string &what)
{
    TermReadOff r;
    double wsum = 0, lsum = 0;
    std::size_t first = p.size(), last = 0, count = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p[i].edf < 10 || std::fabs(localSlope(p, i) - slope) > 0.25)
            continue;
        wsum += p[i].edf;
        lsum += p[i].edf * std::log(p[i].dev / std::pow(p[i].tau, slope));
        first = std::min(first, i);
        last = i;
        ++count;
    }
    if (count > 0) {
        const double c = std::exp(lsum / wsum);
        r.value = c * scale;
        // Report the point of the region nearest the line.
        std::size_t at = first;
        for (std::size_t i = first; i <= last; ++i)
            if (std::fabs(std::log(p[i].dev / std::pow(p[i].tau, slope) / c)) <
                std::fabs(std::log(p[at].dev / std::pow(p[at].tau, slope) / c)))
                at = i;
        r.tau_s = p[at].tau;
        r.local_slope = localSlope(p, at);
        r.on_slope = true;
        r.part = what + " fitted to " + std::to_string(count) + " points with that slope, tau " + fmt(p[first].tau) +
                 " .. " + fmt(p[last].tau) + " s";
        return r;
    }
    double best = std::numeric_limits<double>::infinity();
    std::size_t at = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double c = p[i].dev / std::pow(p[i].tau, slope);
        if (c < best) {
            best = c;
            at = i;
        }
    }
    r.value = best * scale;
    r.tau_s = p[at].tau;
    r.local_slope = localSlope(p, at);
    r.on_slope = false;
    r.part = what + " touching the curve at tau " + fmt(r.tau_s) + " s (local slope " + fmt(r.local_slope) +
             "; the curve never has this slope: an upper bound)";
    return r;
}

// B: the curve's minimum / 0.664 (= sqrt(2 ln2 / pi)), among the points with
// edf >= 10 when there are any (noisy tail points excluded).
TermReadOff readBiasInstability(const std::vector<Pt> &p)
{
    bool any_good = false;
    for (const Pt &q : p)
        any_good = any_good || q.edf >= 10;
    std::size_t at = p.size();
    for (std::size_t i = 0; i < p.size(); ++i)
        if ((!any_good || p[i].edf >= 10) && (at == p.size() || p[i].dev < p[at].dev))
            at = i;
    TermReadOff b;
    b.value = p[at].dev / 0.664 * 3600.0;
    b.tau_s = p[at].tau;
    b.local_slope = localSlope(p, at);
    const bool interior = at > 0 && at + 1 < p.size();
    b.on_slope = interior && std::fabs(b.local_slope) <= 0.25;
    b.part = "curve minimum " + fmt(p[at].dev) + " deg/s at tau " + fmt(b.tau_s) + " s / 0.664";
    if (!interior)
        b.part += " (at the end of the curve: the true minimum lies beyond; an upper bound)";
    else if (b.on_slope)
        b.part += " (flat part)";
    else
        b.part += " (local slope " + fmt(b.local_slope) + ": no flat part, an upper bound)";
    return b;
}

// The best non-negative least-squares coefficients of the five-term variance
// model over every subset of the columns of A (exact NNLS for so few
// unknowns); empty when no subset gives a non-negative solution.
Eigen::VectorXd nonNegativeFit(const Eigen::MatrixXd &A, const Eigen::VectorXd &y)
{
    const int nt = int(A.cols());
    const Eigen::Index np = A.rows();
    double best = std::numeric_limits<double>::infinity();
    Eigen::VectorXd best_c;
    for (int mask = 1; mask < (1 << nt); ++mask) {
        std::vector<int> cols;
        for (int j = 0; j < nt; ++j)
            if (mask & (1 << j))
                cols.push_back(j);
        if (static_cast<Eigen::Index>(cols.size()) > np)
            continue;
        Eigen::MatrixXd As(np, static_cast<Eigen::Index>(cols.size()));
        for (std::size_t j = 0; j < cols.size(); ++j)
            As.col(static_cast<Eigen::Index>(j)) = A.col(cols[j]);
        const Eigen::VectorXd cs = As.colPivHouseholderQr().solve(y);
        if ((cs.array() < 0).any() || !cs.allFinite())
            continue;
        const double res = (As * cs - y).squaredNorm();
        if (res < best) {
            best = res;
            best_c = Eigen::VectorXd::Zero(nt);
            for (std::size_t j = 0; j < cols.size(); ++j)
                best_c(cols[j]) = cs(static_cast<Eigen::Index>(j));
        }
    }
    return best_c;
}

// Least squares of the variance model Q, N, B, K, R (weights: the sd of a
// variance ~ var sqrt(2 / edf)); empty with fewer than 3 points or no fit.
std::optional<NoiseModelFit> fitNoiseModel(const std::vector<Pt> &p)
{
    if (p.size() < 3)
        return std::nullopt;
    const int nt = 5;
    const Eigen::Index np = static_cast<Eigen::Index>(p.size());
    Eigen::MatrixXd A(np, nt);
    Eigen::VectorXd y(np);
    for (Eigen::Index i = 0; i < np; ++i) {
        const double tau = p[static_cast<std::size_t>(i)].tau;
        const double var = std::pow(p[static_cast<std::size_t>(i)].dev, 2);
        const double w = std::sqrt(p[static_cast<std::size_t>(i)].edf) / var;  // sd of var ~ var sqrt(2/edf)
        A(i, 0) = 3.0 / (tau * tau) * w;
        A(i, 1) = 1.0 / tau * w;
        A(i, 2) = 2.0 * std::log(2.0) / M_PI * w;
        A(i, 3) = tau / 3.0 * w;
        A(i, 4) = tau * tau / 2.0 * w;
        y(i) = var * w;
    }
    const Eigen::VectorXd best_c = nonNegativeFit(A, y);
    if (best_c.size() != nt)
        return std::nullopt;
    NoiseModelFit f;
    f.q_deg = std::sqrt(best_c(0));
    f.n_dps_per_rt_hz = std::sqrt(best_c(1));
    f.b_dps = std::sqrt(best_c(2));
    f.k_dps_per_rt_s = std::sqrt(best_c(3));
    f.r_dps_per_s = std::sqrt(best_c(4));
    double ss = 0;
    for (const Pt &q : p) {
        const double model = std::sqrt(3 * best_c(0) / (q.tau * q.tau) + best_c(1) / q.tau +
                                       2 * std::log(2.0) / M_PI * best_c(2) + best_c(3) * q.tau / 3 +
                                       best_c(4) * q.tau * q.tau / 2);
        ss += std::pow((model - q.dev) / q.dev, 2);
    }
    f.points = static_cast<int>(p.size());
    f.rms_rel_residual = std::sqrt(ss / static_cast<double>(p.size()));
    return f;
}

}  // namespace

NoiseTerms readNoiseTerms(const DevCurve &curve)
{
    require(curve.kind == DevKind::OverlappingAllan || curve.kind == DevKind::Allan || curve.kind == DevKind::TotalDev,
            "curve kind", static_cast<int>(curve.kind), "noise terms need an Allan-type curve (oadev, adev, totdev)");
    std::vector<Pt> p;
    for (const DevPoint &d : curve.points)
        if (d.n >= 2 && d.dev > 0 && d.tau_s > 0)
            p.push_back({d.tau_s, d.dev, d.edf > 0 ? d.edf : static_cast<double>(d.n)});
    require(p.size() >= 2, "usable curve points", static_cast<double>(p.size()), "need at least 2");

    NoiseTerms t;
    const double sqrt3 = std::sqrt(3.0);
    // Q: dev = sqrt(3) Q / tau.
    t.quantization_deg = readLine(p, -1.0, 1.0 / sqrt3, "slope -1 line (quantization)");
    // N: dev = N / sqrt(tau); N in deg/s/sqrt(Hz) = deg/sqrt(s); x60 -> deg/sqrt(h).
    t.arw_deg_per_rt_h = readLine(p, -0.5, 60.0, "slope -1/2 line (angle random walk) read at tau 1 s,");
    t.arw_dps_per_rt_hz = t.arw_deg_per_rt_h.value / 60.0;
    // K: dev = K sqrt(tau / 3); K in deg/s/sqrt(s) -> deg/h/sqrt(h) is x 3600 x 60.
    t.rrw_dph_per_rt_h = readLine(p, 0.5, sqrt3 * 216000.0, "slope +1/2 line (rate random walk) read at tau 3 s,");
    t.bias_instability_dph = readBiasInstability(p);
    t.fit = fitNoiseModel(p);
    return t;
}

}  // namespace imualign
