#include "imualign/core/response_fit.h"

#include "imualign/core/errors.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

namespace imualign {
namespace {

constexpr const char *kAxis = "xyz";

// Least squares of K observations (rows of y, three gyros as columns) on a
// K x p design, with the exact propagation of independent per-observation
// uncertainties u (K x 3) through the estimator (Phi Phi^T)^-1 Phi.
struct LinearSolution {
    Eigen::MatrixXd params;  // p x 3: column i holds gyro i's parameters
    std::array<Eigen::MatrixXd, 3> covariance;
    Eigen::MatrixXd residual;  // K x 3
    double condition = 0;
};

LinearSolution solveDesign(const Eigen::MatrixXd &design, const Eigen::MatrixXd &y, const Eigen::MatrixXd &u,
                           double max_condition, const std::string &what_is_missing)
{
    const auto K = design.rows();
    const auto p = design.cols();
    if (K < p)
        throw PreconditionError(std::to_string(K) + " steps cannot determine " + std::to_string(p) +
                                " parameters per gyro: " + what_is_missing);

    // Equilibrate columns so the condition number speaks of the design's
    // geometry, not of the units (deg/s against 1 against seconds).
    Eigen::VectorXd scale(p);
    for (Eigen::Index c = 0; c < p; ++c) {
        const double n = design.col(c).norm();
        scale[c] = n > 0 ? 1.0 / n : 0.0;
    }
    const Eigen::MatrixXd scaled = design * scale.asDiagonal();
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(scaled);
    const auto &sv = svd.singularValues();
    const double smax = sv[0];
    const double smin = sv[p - 1];
    const double condition = smin > 0 ? smax / smin : std::numeric_limits<double>::infinity();
    if (!(condition <= max_condition))
        throw PreconditionError("the steps do not determine M (design condition number " + formatNumber(condition) +
                                "): " + what_is_missing);

    const auto qr = scaled.colPivHouseholderQr();
    LinearSolution s;
    s.condition = condition;
    // Estimator map H (p x K): params = H * y.
    const Eigen::MatrixXd H = scale.asDiagonal() * qr.solve(Eigen::MatrixXd::Identity(K, K));
    s.params = H * y;
    s.residual = y - design * s.params;
    for (int i = 0; i < 3; ++i) {
        const Eigen::VectorXd var = u.col(i).array().square();
        s.covariance[i] = H * var.asDiagonal() * H.transpose();
    }
    return s;
}

std::string missingExcitation(std::span<const RateStep> steps, bool fit_bias, bool fit_drift)
{
    std::string why;
    for (int j = 0; j < 3; ++j) {
        const bool rotated = std::any_of(steps.begin(), steps.end(),
                                         [j](const RateStep &s) { return s.table_rate_dps[j] != 0.0; });
        if (!rotated)
            why += std::string(why.empty() ? "" : "; ") + "no step rotates about " + kAxis[j];
    }
    if (why.empty() && fit_bias)
        why = "the bias is not separable: use both signs of each rate, or a zero-rate step";
    if (fit_drift)
        why += std::string(why.empty() ? "" : "; ") + "a drift term also needs steps spread in time";
    return why;
}

// Single-axis steps about gyro j's axis, split by sign of the rate.
struct AxisGroups {
    std::vector<const RateStep *> pos, neg, zero;
};

AxisGroups groupAbout(std::span<const RateStep> steps, int j)
{
    AxisGroups g;
    for (const auto &s : steps) {
        const double along = s.table_rate_dps[j];
        const double off = std::sqrt(std::max(0.0, s.table_rate_dps.squaredNorm() - along * along));
        if (s.table_rate_dps.norm() == 0.0)
            g.zero.push_back(&s);
        else if (off <= 1e-9 * std::abs(along))
            (along > 0 ? g.pos : g.neg).push_back(&s);
    }
    return g;
}

std::optional<double> slopeOf(const std::vector<const RateStep *> &group, int j)
{
    std::set<double> rates;
    for (auto *s : group)
        rates.insert(s->table_rate_dps[j]);
    if (rates.size() < 2)
        return std::nullopt;
    double sx = 0, sy = 0;
    for (auto *s : group) {
        sx += s->table_rate_dps[j];
        sy += s->gyro_mean_dps[j];
    }
    const double mx = sx / group.size(), my = sy / group.size();
    double sxx = 0, sxy = 0;
    for (auto *s : group) {
        const double dx = s->table_rate_dps[j] - mx;
        sxx += dx * dx;
        sxy += dx * (s->gyro_mean_dps[j] - my);
    }
    return sxy / sxx;
}

std::optional<double> asymmetryPpm(std::span<const RateStep> steps, int j)
{
    const AxisGroups g = groupAbout(steps, j);
    std::optional<double> kp = slopeOf(g.pos, j), kn = slopeOf(g.neg, j);
    if ((!kp || !kn) && !g.zero.empty() && !g.pos.empty() && !g.neg.empty()) {
        double g0 = 0;
        for (auto *s : g.zero)
            g0 += s->gyro_mean_dps[j];
        g0 /= g.zero.size();
        auto meanScale = [&](const std::vector<const RateStep *> &grp) {
            double k = 0;
            for (auto *s : grp)
                k += (s->gyro_mean_dps[j] - g0) / s->table_rate_dps[j];
            return k / grp.size();
        };
        kp = meanScale(g.pos);
        kn = meanScale(g.neg);
    }
    if (!kp || !kn || *kp + *kn == 0.0)
        return std::nullopt;
    return (*kp - *kn) / (0.5 * (*kp + *kn)) * 1e6;
}

void requireAlong(const RateStep &s, int axis, const char *what)
{
    const double along = s.table_rate_dps[axis];
    const double off = std::sqrt(std::max(0.0, s.table_rate_dps.squaredNorm() - along * along));
    require(along != 0.0, std::string(what) + " rate about " + kAxis[axis] + " (deg/s)", along, "must be nonzero");
    require(off <= 1e-9 * std::abs(along), std::string(what) + " off-axis rate (deg/s)", off,
            std::string("must be zero for a step about ") + kAxis[axis]);
}

void requireAxis(int axis)
{
    require(axis >= 0 && axis <= 2, "axis index", axis, "must be 0 (x), 1 (y) or 2 (z)");
}

}  // namespace

Eigen::Vector3d whiteNoiseMeanUncertainty(const Eigen::Vector3d &sample_std_dps, std::size_t n)
{
    require(n >= 1, "sample count", static_cast<double>(n), "must be >= 1");
    return sample_std_dps / std::sqrt(static_cast<double>(n));
}

ColumnEstimate columnFromPair(const RateStep &pos, const RateStep &neg, int axis)
{
    requireAxis(axis);
    requireAlong(pos, axis, "positive step");
    requireAlong(neg, axis, "negative step");
    const double dw = pos.table_rate_dps[axis] - neg.table_rate_dps[axis];
    require(dw > 0, "rate difference w_pos - w_neg (deg/s)", dw, "must be > 0");
    ColumnEstimate c;
    c.column = (pos.gyro_mean_dps - neg.gyro_mean_dps) / dw;
    c.column_u = (pos.gyro_mean_u_dps.array().square() + neg.gyro_mean_u_dps.array().square()).sqrt() / dw;
    return c;
}

ColumnEstimate columnFromSequence(std::span<const RateStep> steps, int axis)
{
    requireAxis(axis);
    require(steps.size() >= 2, "steps in sequence", static_cast<double>(steps.size()), "must be >= 2");
    int sign_sum = 0;
    double abs_rate_sum = 0;
    Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
    Eigen::Vector3d var = Eigen::Vector3d::Zero();
    for (const auto &s : steps) {
        requireAlong(s, axis, "sequence step");
        const double w = s.table_rate_dps[axis];
        const int sign = w > 0 ? 1 : -1;
        sign_sum += sign;
        abs_rate_sum += std::abs(w);
        weighted += sign * s.gyro_mean_dps;
        var += s.gyro_mean_u_dps.array().square().matrix();
    }
    require(sign_sum == 0, "sum of step signs", sign_sum, "must be 0 (as many + as - steps) so the bias cancels");
    ColumnEstimate c;
    c.column = weighted / abs_rate_sum;
    c.column_u = var.array().sqrt() / abs_rate_sum;
    return c;
}

PairEstimate responseFromPairs(const std::array<std::array<RateStep, 2>, 3> &pairs)
{
    PairEstimate e;
    for (int j = 0; j < 3; ++j) {
        const ColumnEstimate c = columnFromPair(pairs[j][0], pairs[j][1], j);
        e.M.col(j) = c.column;
        e.M_u.col(j) = c.column_u;
    }
    return e;
}

ResponseFit fitResponse(std::span<const RateStep> steps, const FitOptions &options)
{
    const int K = static_cast<int>(steps.size());
    const int p = 3 + (options.fit_bias ? 1 : 0) + (options.fit_linear_drift ? 1 : 0);
    Eigen::MatrixXd design(K, p), y(K, 3), u(K, 3);
    for (int k = 0; k < K; ++k) {
        const auto &s = steps[k];
        for (int i = 0; i < 3; ++i)
            require(std::isfinite(s.table_rate_dps[i]) && std::isfinite(s.gyro_mean_dps[i]) &&
                        std::isfinite(s.gyro_mean_u_dps[i]) && s.gyro_mean_u_dps[i] >= 0,
                    "step " + std::to_string(k + 1) + " value on " + kAxis[i], s.gyro_mean_dps[i],
                    "rates, means and uncertainties must be finite, uncertainties >= 0");
        int c = 0;
        design.block<1, 3>(k, 0) = s.table_rate_dps.transpose();
        c = 3;
        if (options.fit_bias)
            design(k, c++) = 1.0;
        if (options.fit_linear_drift)
            design(k, c++) = s.time_s;
        y.row(k) = s.gyro_mean_dps.transpose();
        u.row(k) = s.gyro_mean_u_dps.transpose();
    }

    const LinearSolution sol =
        solveDesign(design, y, u, options.max_design_condition,
                    missingExcitation(steps, options.fit_bias, options.fit_linear_drift));

    ResponseFit f;
    f.steps = K;
    f.parameters_per_row = p;
    f.dof = K - p;
    f.design_condition = sol.condition;
    f.M = sol.params.topRows(3).transpose();
    f.row_covariance = sol.covariance;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            f.M_u(i, j) = std::sqrt(sol.covariance[i](j, j));
    int c = 3;
    if (options.fit_bias) {
        f.bias_dps = sol.params.row(c).transpose();
        for (int i = 0; i < 3; ++i)
            f.bias_u_dps[i] = std::sqrt(sol.covariance[i](c, c));
        ++c;
    }
    if (options.fit_linear_drift) {
        f.drift_dps_per_s = sol.params.row(c).transpose();
        for (int i = 0; i < 3; ++i)
            f.drift_u_dps_per_s[i] = std::sqrt(sol.covariance[i](c, c));
    }
    f.residual = sol.residual.transpose();

    double w_max = 0;
    for (const auto &s : steps)
        w_max = std::max(w_max, s.table_rate_dps.norm());
    for (int i = 0; i < 3; ++i) {
        if (f.dof > 0) {
            if ((u.col(i).array() > 0).all())
                f.reduced_chi2[i] = (sol.residual.col(i).array() / u.col(i).array()).square().sum() / f.dof;
            if (f.M(i, i) != 0.0 && w_max > 0)
                f.nonlinearity_ppm[i] = sol.residual.col(i).cwiseAbs().maxCoeff() / (std::abs(f.M(i, i)) * w_max) * 1e6;
        }
        f.asymmetry_ppm[i] = asymmetryPpm(steps, i);
    }
    return f;
}

ResponseFit fitAngleResponse(std::span<const AngleStep> steps, bool fit_bias)
{
    const int K = static_cast<int>(steps.size());
    const int p = 3 + (fit_bias ? 1 : 0);
    Eigen::MatrixXd design(K, p), y(K, 3), u(K, 3);
    for (int k = 0; k < K; ++k) {
        const auto &s = steps[k];
        require(s.duration_s >= 0 && std::isfinite(s.duration_s), "angle step " + std::to_string(k) + " duration (s)",
                s.duration_s, "must be >= 0");
        design.block<1, 3>(k, 0) = s.table_angle_deg.transpose();
        if (fit_bias)
            design(k, 3) = s.duration_s;
        y.row(k) = s.gyro_angle_deg.transpose();
        u.row(k) = s.gyro_angle_u_deg.transpose();
    }
    std::string why;
    for (int j = 0; j < 3; ++j)
        if (std::none_of(steps.begin(), steps.end(), [j](const AngleStep &s) { return s.table_angle_deg[j] != 0.0; }))
            why += std::string(why.empty() ? "" : "; ") + "no move turns about " + kAxis[j];
    if (why.empty())
        why = "moves must differ in angle per unit time so the bias is separable (e.g. moves of both signs)";
    const LinearSolution sol = solveDesign(design, y, u, 1e8, why);

    ResponseFit f;
    f.steps = K;
    f.parameters_per_row = p;
    f.dof = K - p;
    f.design_condition = sol.condition;
    f.M = sol.params.topRows(3).transpose();
    f.row_covariance = sol.covariance;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j)
            f.M_u(i, j) = std::sqrt(sol.covariance[i](j, j));
        if (fit_bias) {
            f.bias_dps[i] = sol.params(3, i);
            f.bias_u_dps[i] = std::sqrt(sol.covariance[i](3, 3));
        }
        if (f.dof > 0 && (u.col(i).array() > 0).all())
            f.reduced_chi2[i] = (sol.residual.col(i).array() / u.col(i).array()).square().sum() / f.dof;
    }
    f.residual = sol.residual.transpose();
    return f;
}

Eigen::Vector3d integrateRateDeg(std::span<const Eigen::Vector3d> samples_dps, double sample_rate_hz)
{
    require(std::isfinite(sample_rate_hz) && sample_rate_hz > 0, "sample rate (Hz)", sample_rate_hz, "must be > 0");
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Vector3d comp = Eigen::Vector3d::Zero();  // Kahan: long captures hold millions of samples
    for (const auto &g : samples_dps) {
        const Eigen::Vector3d yv = g - comp;
        const Eigen::Vector3d t = sum + yv;
        comp = (t - sum) - yv;
        sum = t;
    }
    return sum / sample_rate_hz;
}

}  // namespace imualign
