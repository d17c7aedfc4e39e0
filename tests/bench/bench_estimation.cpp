// Monte-Carlo benchmark of the M estimators against white gyro noise and a
// linear bias drift.
//
//   build/bin/bench_estimation [--trials N] [--seed S] [--tau-s T]
//
// 1. White noise at the reference IMU's angle random walk (ADIS16485:
//    0.3 deg/sqrt(h) = 0.005 deg/s/sqrt(Hz)) sampled at 2460 Hz; each +/-w
//    window is averaged sample by sample. The observed RMS error of the nine
//    M elements is compared with the prediction sigma(tau) / (sqrt(2) w),
//    sigma(tau) = (N/60) / sqrt(tau) being the Allan deviation of white noise
//    (docs/math.md). Goal: ratio <= 1.05.
// 2. The same with a linear bias drift: + - against + - - + ordering.
#include "imualign/core/response_fit.h"

#include <Eigen/Core>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

using namespace imualign;

namespace {

constexpr double kFsHz = 2460.0;
constexpr double kArwDegPerRtH = 0.3;
constexpr double kDensityDpsPerRtHz = kArwDegPerRtH / 60.0;
constexpr double kRateDps = 100.0;

struct Options {
    int trials = 2000;
    unsigned long long seed = 20261213;
    double tau_s = 1.0;
};

Options parse(int argc, char **argv)
{
    Options o;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--trials"))
            o.trials = std::atoi(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--seed"))
            o.seed = std::strtoull(argv[i + 1], nullptr, 10);
        else if (!std::strcmp(argv[i], "--tau-s"))
            o.tau_s = std::atof(argv[i + 1]);
        else {
            std::fprintf(stderr, "bench_estimation: unknown option %s\n", argv[i]);
            std::exit(2);
        }
    }
    if (o.trials < 10 || !(o.tau_s > 0)) {
        std::fprintf(stderr, "bench_estimation: need --trials >= 10 and --tau-s > 0\n");
        std::exit(2);
    }
    return o;
}

Eigen::Matrix3d randomResponse(std::mt19937_64 &rng)
{
    std::uniform_real_distribution<double> angle(-2.0, 2.0), scale(-0.01, 0.01);
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            m(i, j) = i == j ? 1.0 + scale(rng) : std::sin(angle(rng) * M_PI / 180.0);
    return m;
}

// Averages n samples of M w + b(t) + white noise, sample by sample; b(t) =
// bias + drift * t over the window starting at t0. Returns the window with its
// mean, the standard uncertainty of the mean from the sample spread, and the mid-time.
RateStep averageWindow(const Eigen::Matrix3d &M, const Eigen::Vector3d &bias, const Eigen::Vector3d &drift, int axis,
                       double rate_dps, double t0_s, int n, std::mt19937_64 &rng)
{
    const double sample_sigma = kDensityDpsPerRtHz * std::sqrt(kFsHz);
    std::normal_distribution<double> noise(0.0, sample_sigma);
    Eigen::Vector3d w = Eigen::Vector3d::Zero();
    w[axis] = rate_dps;
    const Eigen::Vector3d truth = M * w + bias;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
    for (int k = 0; k < n; ++k) {
        const double t = t0_s + k / kFsHz;
        for (int i = 0; i < 3; ++i) {
            const double g = truth[i] + drift[i] * t + noise(rng);
            sum[i] += g;
            sum2[i] += g * g;
        }
    }
    RateStep s;
    s.table_rate_dps = w;
    s.gyro_mean_dps = sum / n;
    const Eigen::Vector3d var = (sum2 - sum.cwiseProduct(sum) / n) / (n - 1);
    s.gyro_mean_u_dps = whiteNoiseMeanUncertainty(var.cwiseSqrt(), static_cast<std::size_t>(n));
    s.time_s = t0_s + 0.5 * n / kFsHz;
    return s;
}

}  // namespace

int main(int argc, char **argv)
{
    const Options opt = parse(argc, argv);
    const int n = static_cast<int>(std::lround(opt.tau_s * kFsHz));
    const double sigma_tau = kDensityDpsPerRtHz / std::sqrt(n / kFsHz);
    const double predicted = sigma_tau / (std::sqrt(2.0) * kRateDps);
    std::mt19937_64 rng(opt.seed);
    const auto t_start = std::chrono::steady_clock::now();

    std::printf("bench_estimation: %d trials, seed %llu, fs %.0f Hz, ARW %.2f deg/sqrt(h) (%.4f deg/s/sqrt(Hz)), "
                "w %.0f deg/s, tau %.4f s (%d samples per window)\n",
                opt.trials, opt.seed, kFsHz, kArwDegPerRtH, kDensityDpsPerRtHz, kRateDps, n / kFsHz, n);
    std::printf("predicted sigma(tau) / (sqrt(2) w) = %.4e  (sigma(tau) = %.4e deg/s)\n\n", predicted, sigma_tau);

    // ---- 1. white noise ---------------------------------------------------
    Eigen::Matrix3d sq_pairs = Eigen::Matrix3d::Zero(), sq_lsq = Eigen::Matrix3d::Zero();
    Eigen::Matrix3d sum_reported_u = Eigen::Matrix3d::Zero();
    const Eigen::Vector3d no_drift = Eigen::Vector3d::Zero();
    std::uniform_real_distribution<double> bias_dist(-0.5, 0.5);
    for (int t = 0; t < opt.trials; ++t) {
        const Eigen::Matrix3d M = randomResponse(rng);
        const Eigen::Vector3d bias(bias_dist(rng), bias_dist(rng), bias_dist(rng));
        std::array<std::array<RateStep, 2>, 3> pairs;
        std::vector<RateStep> steps;
        double t0 = 0;
        for (int j = 0; j < 3; ++j)
            for (int s = 0; s < 2; ++s) {
                pairs[j][s] = averageWindow(M, bias, no_drift, j, s == 0 ? kRateDps : -kRateDps, t0, n, rng);
                steps.push_back(pairs[j][s]);
                t0 += opt.tau_s + 2.0;
            }
        const PairEstimate pe = responseFromPairs(pairs);
        const ResponseFit lf = fitResponse(steps);
        sq_pairs += (pe.M - M).array().square().matrix();
        sq_lsq += (lf.M - M).array().square().matrix();
        sum_reported_u += pe.M_u;
    }
    const Eigen::Matrix3d rms_pairs = (sq_pairs / opt.trials).cwiseSqrt();
    const Eigen::Matrix3d mean_u = sum_reported_u / opt.trials;
    std::printf("1. white noise: observed RMS error / predicted, per element of M (+/- pairs, eq. 30)\n");
    double worst = 0, all_sq = 0;
    for (int i = 0; i < 3; ++i) {
        std::printf("   ");
        for (int j = 0; j < 3; ++j) {
            const double r = rms_pairs(i, j) / predicted;
            worst = std::max(worst, r);
            all_sq += sq_pairs(i, j);
            std::printf("  M%d%d %.4f", i + 1, j + 1, r);
        }
        std::printf("\n");
    }
    const double overall = std::sqrt(all_sq / (9.0 * opt.trials)) / predicted;
    // Statistical spread of an RMS from 9 * trials normal errors: 1/sqrt(2 * 9 * trials).
    std::printf("   all nine elements: ratio %.4f (statistical 1-sigma %.4f); worst single element %.4f "
                "(1-sigma %.4f)\n",
                overall, 1.0 / std::sqrt(18.0 * opt.trials), worst, 1.0 / std::sqrt(2.0 * opt.trials));
    std::printf("   least squares on the same steps: ratio %.4f\n",
                std::sqrt((sq_lsq.sum()) / (9.0 * opt.trials)) / predicted);
    std::printf("   estimator's own reported uncertainty / predicted: %.4f\n", mean_u.mean() / predicted);
    std::printf("   goal <= 1.05: %s\n\n", overall <= 1.05 ? "met" : "NOT met");

    // ---- 2. linear drift ----------------------------------------------------
    // 0.002 deg/s per second (7.2 deg/h per s) on every gyro, e.g. a warm-up;
    // windows start every tau + 2 s (acceleration and settling between them).
    const Eigen::Vector3d drift = Eigen::Vector3d::Constant(0.002);
    const double spacing_s = opt.tau_s + 2.0;
    Eigen::Matrix3d sum_pm = Eigen::Matrix3d::Zero(), sq_pm = Eigen::Matrix3d::Zero();
    Eigen::Matrix3d sum_pmmp = Eigen::Matrix3d::Zero(), sq_pmmp = Eigen::Matrix3d::Zero();
    for (int t = 0; t < opt.trials; ++t) {
        const Eigen::Matrix3d M = randomResponse(rng);
        const Eigen::Vector3d bias(bias_dist(rng), bias_dist(rng), bias_dist(rng));
        Eigen::Matrix3d est_pm, est_pmmp;
        double t0 = 0;
        for (int j = 0; j < 3; ++j) {
            std::vector<RateStep> seq;
            for (double sign : {1.0, -1.0, -1.0, 1.0}) {
                seq.push_back(averageWindow(M, bias, drift, j, sign * kRateDps, t0, n, rng));
                t0 += spacing_s;
            }
            est_pm.col(j) = columnFromSequence(std::span(seq).first(2), j).column;
            est_pmmp.col(j) = columnFromSequence(seq, j).column;
        }
        sum_pm += est_pm - M;
        sq_pm += (est_pm - M).array().square().matrix();
        sum_pmmp += est_pmmp - M;
        sq_pmmp += (est_pmmp - M).array().square().matrix();
    }
    const double expected_bias = drift[0] * spacing_s / (2 * kRateDps);
    std::printf("2. linear bias drift %.4f deg/s per s, windows every %.2f s\n", drift[0], spacing_s);
    std::printf("   + -     : mean error %+.3e (expected -d*dt/(2w) = %+.3e), RMS error %.3e = %.4f deg of false misalignment\n",
                sum_pm.mean() / opt.trials, -expected_bias, std::sqrt(sq_pm.mean() / opt.trials),
                std::sqrt(sq_pm.mean() / opt.trials) * 180 / M_PI);
    std::printf("   + - - + : mean error %+.3e, RMS error %.3e = %.4f deg (noise only: predicted %.3e)\n",
                sum_pmmp.mean() / opt.trials, std::sqrt(sq_pmmp.mean() / opt.trials),
                std::sqrt(sq_pmmp.mean() / opt.trials) * 180 / M_PI, predicted / std::sqrt(2.0));
    std::printf("   RMS error ratio (+ -) / (+ - - +): %.1f\n",
                std::sqrt(sq_pm.mean() / opt.trials) / std::sqrt(sq_pmmp.mean() / opt.trials));

    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    std::printf("\nelapsed %.1f s\n", elapsed);
    return 0;
}
