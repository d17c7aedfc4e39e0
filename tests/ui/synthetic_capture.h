#pragma once
// A seeded synthetic static capture for the noise page's test and
// screenshots: white rate noise of a known angle random walk plus a bias
// random walk (rate random walk), stamped at a fixed sample rate.
#include "imualign/core/imu_frame.h"

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace imualign::test {

struct SyntheticNoise {
    double rate_hz = 400;
    double seconds = 60;
    double arw_deg_per_rt_h = 0.3;     // N; white density N/60 deg/s/sqrt(Hz)
    double rrw_dph_per_rt_h = 300;     // K; bias random walk K/216000 deg/s/sqrt(s)
    double bias_dps = 0.02;
    std::uint64_t seed = 1;
};

inline std::vector<ImuSample> syntheticCapture(const SyntheticNoise &o)
{
    std::mt19937_64 rng(o.seed);
    std::normal_distribution<double> gauss(0.0, 1.0);
    const std::size_t n = std::size_t(std::llround(o.rate_hz * o.seconds));
    const double white_sigma = o.arw_deg_per_rt_h / 60.0 * std::sqrt(o.rate_hz);
    const double walk_step = o.rrw_dph_per_rt_h / 216000.0 * std::sqrt(1.0 / o.rate_hz);
    std::vector<ImuSample> out(n);
    double walk[3] = {0, 0, 0};
    for (std::size_t k = 0; k < n; ++k) {
        ImuSample &s = out[k];
        s.device_sequence = k;
        s.device_time_s = double(k) / o.rate_hz;
        s.host_time_ns = std::int64_t(std::llround(double(k) * 1e9 / o.rate_hz));
        for (int g = 0; g < 3; ++g) {
            walk[g] += walk_step * gauss(rng);
            s.gyro_dps[g] = o.bias_dps * (g + 1) + walk[g] + white_sigma * gauss(rng);
        }
        s.accel_g = Eigen::Vector3d(0, 0, 1);
        s.temperature_c = 25;
    }
    return out;
}

}  // namespace imualign::test
