#pragma once
// Estimating the gyro response matrix M from rate-table steps
// (the MEMS IMU gyroscope alignment article, eq. 14-31: least squares over
// the steps, bias included).
//
// Model: G = M * w + b (+ d * t), where w is the applied rate in the reference
// (table/global) frame, G the gyro output in the unit's frame, b the bias and
// d an optional linear bias drift. Rates in deg/s, times in s, angles in deg.

#include <Eigen/Core>

#include <array>
#include <optional>
#include <span>
#include <vector>

namespace imualign {

// One averaging window at a constant applied rate.
struct RateStep {
    Eigen::Vector3d table_rate_dps = Eigen::Vector3d::Zero();   // applied rate, reference frame
    Eigen::Vector3d gyro_mean_dps = Eigen::Vector3d::Zero();    // mean output of gyro x, y, z
    Eigen::Vector3d gyro_mean_u_dps = Eigen::Vector3d::Zero();  // standard uncertainty of each mean
    double time_s = 0;                                          // window mid-time (drift terms)
};

// Standard uncertainty of a mean of n samples of white noise with sample
// standard deviation sample_std_dps: sample_std / sqrt(n). For coloured
// noise use the Allan deviation at the window length instead.
// Precondition: n >= 1.
Eigen::Vector3d whiteNoiseMeanUncertainty(const Eigen::Vector3d &sample_std_dps, std::size_t n);

// ---- +/- pairs (eq. 28-30) ------------------------------------------------

struct ColumnEstimate {
    Eigen::Vector3d column = Eigen::Vector3d::Zero();     // column j of M
    Eigen::Vector3d column_u = Eigen::Vector3d::Zero();   // standard uncertainty
};

// Column j of M from two windows about axis j at rates w_pos and w_neg
// (w_pos > w_neg; usually +w and -w): (G_pos - G_neg) / (w_pos - w_neg).
// A bias that is the same in both windows cancels.
ColumnEstimate columnFromPair(const RateStep &pos, const RateStep &neg, int axis);

// Column j from a balanced sequence about axis j (e.g. + - - +): the
// sign-weighted sum of outputs over the sum of |w|. The signs must sum to zero,
// so a constant bias cancels; for + - - + at equal spacing a linear drift
// cancels too, which + - alone does not achieve.
// Preconditions: steps all about axis j, nonzero rates, signs balanced.
ColumnEstimate columnFromSequence(std::span<const RateStep> steps, int axis);

struct PairEstimate {
    Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
    Eigen::Matrix3d M_u = Eigen::Matrix3d::Zero();
};

// Full M from one +/- pair per axis (eq. 19-27 with eq. 30): pairs[j] is the
// (+w, -w) windows about axis j.
PairEstimate responseFromPairs(const std::array<std::array<RateStep, 2>, 3> &pairs);

// ---- general least squares -----------------------------------------------

struct FitOptions {
    bool fit_bias = true;          // b (deg/s)
    bool fit_linear_drift = false;  // d (deg/s per s), uses RateStep::time_s
    // Refuse a design whose (column-equilibrated) condition number exceeds this.
    double max_design_condition = 1e8;
};

struct ResponseFit {
    Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
    Eigen::Matrix3d M_u = Eigen::Matrix3d::Zero();     // per-element standard uncertainty
    Eigen::Vector3d bias_dps = Eigen::Vector3d::Zero();
    Eigen::Vector3d bias_u_dps = Eigen::Vector3d::Zero();
    Eigen::Vector3d drift_dps_per_s = Eigen::Vector3d::Zero();
    Eigen::Vector3d drift_u_dps_per_s = Eigen::Vector3d::Zero();
    // Parameter covariance of row i ([M_i1 M_i2 M_i3 (b_i) (d_i)]), propagated
    // from the per-step uncertainties through the estimator.
    std::array<Eigen::MatrixXd, 3> row_covariance;
    Eigen::Matrix3Xd residual;  // G - fit per step: deg/s for rate steps, deg for angle steps
    int steps = 0;
    int parameters_per_row = 0;
    int dof = 0;                    // steps - parameters_per_row
    double design_condition = 0;    // column-equilibrated 2-norm condition of Phi^T
    // Chi-squared of the residuals over dof, per gyro (about 1 when the
    // stated step uncertainties are honest and the model fits); empty when dof == 0.
    std::array<std::optional<double>, 3> reduced_chi2;
    // Scale-factor nonlinearity per gyro: max |residual| / (|M_ii| * w_max), in
    // ppm of full-scale output; empty when dof == 0.
    std::array<std::optional<double>, 3> nonlinearity_ppm;
    // Scale-factor asymmetry per gyro (K+ - K-) / mean(K+, K-), in ppm, from the
    // single-axis steps about that gyro's axis. Needs either two distinct rates
    // of each sign or a zero-rate step; empty otherwise.
    std::array<std::optional<double>, 3> asymmetry_ppm;
};

// [M b d] = Y Phi^T (Phi Phi^T)^-1 with Phi = [W; 1^T; t^T] (rows as enabled).
// Solved by QR; uncertainties propagated exactly through that linear map.
// Throws PreconditionError when the steps cannot determine the parameters
// (too few steps, an axis never rotated, only one sign, ...), naming why.
ResponseFit fitResponse(std::span<const RateStep> steps, const FitOptions &options = {});

// ---- angle form (eq. 31) ---------------------------------------------------

// One table move of known angle, with the gyros integrated over it.
struct AngleStep {
    Eigen::Vector3d table_angle_deg = Eigen::Vector3d::Zero();    // reference frame
    Eigen::Vector3d gyro_angle_deg = Eigen::Vector3d::Zero();     // integrated gyro x, y, z
    Eigen::Vector3d gyro_angle_u_deg = Eigen::Vector3d::Zero();   // standard uncertainty
    double duration_s = 0;                                        // integration time
};

// theta_G = M theta_w (+ b * T when fit_bias). Bias reported in deg/s.
// Insensitive to rate ripple: only the start and end angles matter.
ResponseFit fitAngleResponse(std::span<const AngleStep> steps, bool fit_bias = true);

// Angle of rate samples taken at sample_rate_hz: sum(g) / fs, each sample
// standing for the mean rate over its own sample period.
// Precondition: sample_rate_hz > 0.
Eigen::Vector3d integrateRateDeg(std::span<const Eigen::Vector3d> samples_dps, double sample_rate_hz);

}  // namespace imualign
