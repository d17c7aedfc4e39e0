#include "imualign/core/imu_model.h"

#include "imualign/core/errors.h"
#include "imualign/core/units.h"

#include <cmath>

namespace imualign {

ImuTruth randomImuTruth(std::uint64_t seed, double max_misalignment_deg, double max_scale, double max_bias_dps)
{
    std::mt19937_64 rng(seed ^ 0x9E3779B97F4A7C15ull);
    std::uniform_real_distribution<double> angle(-max_misalignment_deg, max_misalignment_deg), scale(-max_scale, max_scale),
        bias(-max_bias_dps, max_bias_dps);
    ImuTruth t;
    for (int i = 0; i < 3; ++i) {
        const double s = 1.0 + scale(rng);
        for (int j = 0; j < 3; ++j)
            if (j != i)
                t.M(i, j) = std::sin(units::degToRad(angle(rng)));
        t.M(i, i) = std::sqrt(1.0 - t.M(i, (i + 1) % 3) * t.M(i, (i + 1) % 3) - t.M(i, (i + 2) % 3) * t.M(i, (i + 2) % 3));
        t.M.row(i) *= s;
        t.bias_dps[i] = bias(rng);
    }
    t.seed = seed;
    return t;
}

ImuModel::ImuModel(const ImuTruth &truth, const FrameScale &scale) : truth_(truth), scale_(scale), rng_(truth.seed)
{
    const double fs = truth.sample_rate_hz;
    require(std::isfinite(fs) && fs > 0, "IMU sample rate (Hz)", fs, "must be > 0");
    const ImuNoiseParams &n = truth.noise;
    require(n.arw_deg_per_rt_h >= 0 && n.bias_instability_dph >= 0 && n.rrw_deg_per_h_per_rt_h >= 0,
            "IMU noise parameter", std::min({n.arw_deg_per_rt_h, n.bias_instability_dph, n.rrw_deg_per_h_per_rt_h}),
            "must be >= 0");
    require(n.bias_correlation_s > 0, "bias correlation time (s)", n.bias_correlation_s, "must be > 0");
    const double dt = 1.0 / fs;
    white_sigma_dps_ = units::arwDegPerRtHourToDpsPerRtHz(n.arw_deg_per_rt_h) * std::sqrt(fs);
    // Gauss-Markov: b' = b e^{-dt/tc} + w, stationary sigma 1.07 B (ADEV peak ~0.62 sigma ~ 0.664 B).
    const double gm_sigma = 1.07 * units::dphToDps(n.bias_instability_dph);
    gm_decay_ = std::exp(-dt / n.bias_correlation_s);
    gm_sigma_step_ = gm_sigma * std::sqrt(1.0 - gm_decay_ * gm_decay_);
    // Rate random walk K deg/h/sqrt(h) = K/3600/60 deg/s/sqrt(s): step sigma K' sqrt(dt).
    rrw_sigma_step_ = n.rrw_deg_per_h_per_rt_h / 3600.0 / 60.0 * std::sqrt(dt);
    for (int i = 0; i < 3; ++i)
        gm_[i] = gm_sigma * unit_(rng_);  // start in the stationary distribution
}

Eigen::Matrix3d ImuTruth::responseAt(double temperature_c) const
{
    const double d = temperature_c - reference_temperature_c;
    return M + M_per_c * d + M_per_c2 * (d * d);
}

Eigen::Vector3d ImuTruth::biasAt(double temperature_c) const
{
    const double d = temperature_c - reference_temperature_c;
    return bias_dps + bias_per_c * d + bias_per_c2 * (d * d);
}

FrameFields ImuModel::next(const Eigen::Vector3d &true_rate_dps, double temperature_c)
{
    for (int i = 0; i < 3; ++i) {
        gm_[i] = gm_[i] * gm_decay_ + gm_sigma_step_ * unit_(rng_);
        rrw_[i] += rrw_sigma_step_ * unit_(rng_);
    }
    Eigen::Vector3d g = truth_.responseAt(temperature_c) * true_rate_dps + truth_.biasAt(temperature_c) + gm_ + rrw_ +
                        truth_.noise.temp_coeff_dps_per_c * (temperature_c - truth_.reference_temperature_c);
    for (int i = 0; i < 3; ++i)
        g[i] += white_sigma_dps_ * unit_(rng_);

    FrameFields f;
    f.sequence = static_cast<std::uint16_t>(k_);
    f.device_time_us = static_cast<std::uint32_t>(static_cast<std::uint64_t>(std::llround(double(k_) * 1e6 / truth_.sample_rate_hz)));
    const double range = truth_.noise.range_dps;
    for (int i = 0; i < 3; ++i) {
        if (std::abs(g[i]) >= range) {
            g[i] = std::copysign(range, g[i]);
            f.status |= static_cast<std::uint16_t>(kStatusGyroSaturatedX << i);
        }
        f.gyro[i] = toCounts(g[i], scale_.gyro_lsb_dps);
    }
    f.accel = {0, 0, toCounts(1.0, scale_.accel_lsb_g)};
    f.temperature_centi_c = static_cast<std::int16_t>(std::lround(temperature_c * 100.0));
    last_dps_ = g;
    ++k_;
    return f;
}

}  // namespace imualign
