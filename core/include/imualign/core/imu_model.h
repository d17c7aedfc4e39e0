#pragma once
// The simulated IMU's sensor model: what a gyro triad outputs for a true
// angular rate, with a known ("true") response matrix, bias, noise and
// saturation, so tests can judge the station's answers against ground truth.
// Pure and deterministic for a seed. Units: deg/s, g, degC, seconds.
//
// Output of gyro i at sample k (unit frame):
//   g = M_true w + b0 + b_gm(t) + b_rrw(t) + tc (T - T0) + n_white, then quantised
//   to the frame's LSB and clipped at the measurement range (flagged saturated).
// - white noise: angle random walk N -> per-sample sigma (N/60) sqrt(fs);
// - bias instability B: a first-order Gauss-Markov bias with correlation
//   time tau_c and sigma 1.07 B, whose Allan deviation peaks near 0.664 B
//   (the IEEE 952 read-off) at about 1.9 tau_c;
// - rate random walk K (deg/h/sqrt(h)): a random walk of K/216000 deg/s per sqrt(s).

#include "imualign/core/imu_frame.h"

#include <Eigen/Core>

#include <cstdint>
#include <random>

namespace imualign {

struct ImuNoiseParams {
    double arw_deg_per_rt_h = 0.3;            // white rate noise (ADIS16485)
    double bias_instability_dph = 6.0;        // 0 = none
    double bias_correlation_s = 100.0;        // Gauss-Markov correlation time
    double rrw_deg_per_h_per_rt_h = 0.0;      // rate random walk; 0 = none
    double range_dps = 450.0;                 // measurement range
    Eigen::Vector3d temp_coeff_dps_per_c = Eigen::Vector3d::Zero();
};

struct ImuTruth {
    Eigen::Matrix3d M = Eigen::Matrix3d::Identity();  // unit outputs = M * rate in the unit's nominal frame
    Eigen::Vector3d bias_dps = Eigen::Vector3d::Zero();
    ImuNoiseParams noise;
    double sample_rate_hz = 2460.0;
    double reference_temperature_c = 25.0;
    std::uint64_t seed = 1;
    // Temperature dependence (issue 21), with d = T - reference_temperature_c:
    // M(T) = M + M_per_c d + M_per_c2 d^2, bias(T) = bias + bias_per_c d + bias_per_c2 d^2
    // (noise.temp_coeff_dps_per_c adds to bias_per_c on every gyro). Zero: none.
    Eigen::Matrix3d M_per_c = Eigen::Matrix3d::Zero();
    Eigen::Matrix3d M_per_c2 = Eigen::Matrix3d::Zero();
    Eigen::Vector3d bias_per_c = Eigen::Vector3d::Zero();
    Eigen::Vector3d bias_per_c2 = Eigen::Vector3d::Zero();
    Eigen::Matrix3d responseAt(double temperature_c) const;
    Eigen::Vector3d biasAt(double temperature_c) const;  // without noise.temp_coeff_dps_per_c
};

// A plausible unit: axis-to-frame misalignment up to max_misalignment_deg per
// element, scale errors up to +/- max_scale, bias up to +/- max_bias_dps.
ImuTruth randomImuTruth(std::uint64_t seed, double max_misalignment_deg = 1.0, double max_scale = 0.005,
                        double max_bias_dps = 0.2);

class ImuModel {
public:
    explicit ImuModel(const ImuTruth &truth, const FrameScale &scale = {});

    // The next sample for the true rate (unit's nominal frame, deg/s) held
    // over this sample period and the unit's temperature. Advances time by 1/fs.
    FrameFields next(const Eigen::Vector3d &true_rate_dps, double temperature_c);
    // The same value in deg/s before quantisation (for tests of the model).
    const Eigen::Vector3d &lastOutputDps() const { return last_dps_; }

    const ImuTruth &truth() const { return truth_; }
    std::uint64_t samples() const { return k_; }

private:
    ImuTruth truth_;
    FrameScale scale_;
    std::mt19937_64 rng_;
    std::normal_distribution<double> unit_{0.0, 1.0};
    Eigen::Vector3d gm_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d rrw_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d last_dps_ = Eigen::Vector3d::Zero();
    double white_sigma_dps_ = 0;
    double gm_decay_ = 0;
    double gm_sigma_step_ = 0;
    double rrw_sigma_step_ = 0;
    std::uint64_t k_ = 0;
};

}  // namespace imualign
