// bench_allan: speed, memory and precision of the Allan engine (issue 3).
// Not a CTest test. Usage: bench_allan [N=10000000] [N_long=100000000]
// Prints: fast vs plain reference times (octave and decade grids, cold and
// steady state), their ratio, peak memory per sample, three axes on 1 and 2
// threads, the 1e8-sample run, and the precision check against a long-double
// reference.
#include "imualign/core/allan.h"

#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <thread>
#include <vector>

using namespace imualign;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

double maxRssBytes()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) * 1024.0;
}

double currentRssBytes()
{
    std::FILE *f = std::fopen("/proc/self/statm", "r");
    long pages = 0, resident = 0;
    if (f) {
        if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2)
            resident = 0;
        std::fclose(f);
    }
    return static_cast<double>(resident) * 4096.0;
}

// White rate noise (deg/s) of density 0.005 deg/s/sqrt(Hz) at fs, plus a bias,
// written straight into a buffer with one spare slot for the phase.
std::vector<double> whiteRate(std::size_t n, double fs, std::uint64_t seed)
{
    std::vector<double> y;
    y.reserve(n + 1);
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g(0.0, 0.005 * std::sqrt(fs));
    for (std::size_t i = 0; i < n; ++i)
        y.push_back(0.2 + g(rng));
    return y;
}

// The plain reference: naive cumulative sum, then per tau one loop with one accumulator.
std::vector<double> plainPhase(const std::vector<double> &y, double fs)
{
    double mean = 0;
    for (double v : y)
        mean += v;
    mean /= static_cast<double>(y.size());
    std::vector<double> x(y.size() + 1);
    x[0] = 0;
    for (std::size_t i = 0; i < y.size(); ++i)
        x[i + 1] = x[i] + (y[i] - mean) / fs;
    return x;
}

std::vector<double> plainOadev(const std::vector<double> &x, double fs, const std::vector<std::int64_t> &ms)
{
    std::vector<double> out;
    const auto n = static_cast<std::int64_t>(x.size());
    for (auto m : ms) {
        double s = 0;
        for (std::int64_t i = 0; i + 2 * m < n; ++i) {
            const double d = x[i + 2 * m] - 2 * x[i + m] + x[i];
            s += d * d;
        }
        const double tau = static_cast<double>(m) / fs;
        out.push_back(std::sqrt(s / (2.0 * static_cast<double>(n - 2 * m)) / (tau * tau)));
    }
    return out;
}

// High-precision reference: long double throughout, in sample units (phase x fs,
// tau x fs), which gives the same deviation in rate units.
std::vector<long double> longDoubleOadev(const std::vector<double> &y, const std::vector<std::int64_t> &ms)
{
    long double mean = 0;
    for (double v : y)
        mean += v;
    mean /= static_cast<long double>(y.size());
    std::vector<long double> x(y.size() + 1);
    x[0] = 0;
    for (std::size_t i = 0; i < y.size(); ++i)
        x[i + 1] = x[i] + (static_cast<long double>(y[i]) - mean);
    std::vector<long double> out;
    const auto n = static_cast<std::int64_t>(x.size());
    for (auto m : ms) {
        long double s = 0;
        for (std::int64_t i = 0; i + 2 * m < n; ++i) {
            const long double d = x[i + 2 * m] - 2 * x[i + m] + x[i];
            s += d * d;
        }
        const long double tau = static_cast<long double>(m);
        out.push_back(std::sqrt(s / (2.0L * static_cast<long double>(n - 2 * m)) / (tau * tau)));
    }
    return out;
}

double threadCpuSeconds()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Best wall time of reps runs; *first gets the first run's wall time and *cpu
// the best thread CPU time (the machine is shared: CPU time leaves out the
// time this thread waited for a core).
template <class F>
double bestOf(int reps, F &&f, double *first = nullptr, double *cpu = nullptr)
{
    double best = 1e300, best_cpu = 1e300;
    for (int r = 0; r < reps; ++r) {
        const double c0 = threadCpuSeconds();
        const auto a = Clock::now();
        f();
        const double t = seconds(a, Clock::now());
        best_cpu = std::min(best_cpu, threadCpuSeconds() - c0);
        if (r == 0 && first)
            *first = t;
        best = std::min(best, t);
    }
    if (cpu)
        *cpu = best_cpu;
    return best;
}

}  // namespace

int main(int argc, char **argv)
{
    const std::size_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 10000000;
    const std::size_t n_long = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 100000000;
    const double fs = 2460.0;
    std::printf("bench_allan: %zu white-noise rate samples at %.0f Hz, overlapping Allan deviation, one thread\n", n, fs);
    const double rss0 = currentRssBytes();

    std::vector<double> y = whiteRate(n, fs, 1);
    auto t0 = Clock::now();
    PhaseSeries phase = phaseFromRate(std::move(y), fs);
    const double t_phase = seconds(t0, Clock::now());
    const auto np = static_cast<std::int64_t>(phase.x.size());
    const auto oct = tauGridFactors(parseTauGrid("octave"), DevKind::OverlappingAllan, np, fs);
    const auto dec = tauGridFactors(parseTauGrid("decade"), DevKind::OverlappingAllan, np, fs);

    std::vector<double> dev_oct, dev_dec;
    double cold_oct = 0, cold_dec = 0, cpu_oct = 0, cpu_dec = 0;
    const double fast_oct = bestOf(10, [&] { dev_oct = overlappingAllanMany(phase.x, fs, oct); }, &cold_oct, &cpu_oct);
    const double fast_dec = bestOf(10, [&] { dev_dec = overlappingAllanMany(phase.x, fs, dec); }, &cold_dec, &cpu_dec);
    CurveOptions with_ci;
    DevCurve curve;
    const double fast_oct_ci = bestOf(3, [&] { curve = computeCurve(phase, oct, with_ci); });
    const double peak = maxRssBytes();
    std::printf("phase build (compensated cumulative sum, in place): %.1f ms\n", t_phase * 1e3);
    std::printf("fast   octave (%zu taus): %.1f ms steady, %.1f ms thread CPU (first run %.1f ms); with noise ID + CI: %.1f ms\n",
                oct.size(), fast_oct * 1e3, cpu_oct * 1e3, cold_oct * 1e3, fast_oct_ci * 1e3);
    std::printf("fast   decade (%zu taus): %.1f ms steady, %.1f ms thread CPU (first run %.1f ms)\n", dec.size(),
                fast_dec * 1e3, cpu_dec * 1e3, cold_dec * 1e3);
    std::printf("peak memory: maxrss %.1f MB, %.2f bytes/sample above the %.1f MB baseline (limit 1.3 x 8 = 10.4)\n",
                peak / 1e6, (peak - rss0) / static_cast<double>(n), rss0 / 1e6);

    // The plain reference, same data (its own phase array: made after the peak was measured).
    std::vector<double> y2 = whiteRate(n, fs, 1);
    double t_ref_phase = 0;
    std::vector<double> xr;
    t_ref_phase = bestOf(1, [&] { xr = plainPhase(y2, fs); });
    std::vector<double> ref_oct, ref_dec;
    double ref_oct_cpu = 0, ref_dec_cpu = 0;
    const double ref_oct_t = bestOf(2, [&] { ref_oct = plainOadev(xr, fs, oct); }, nullptr, &ref_oct_cpu);
    const double ref_dec_t = bestOf(2, [&] { ref_dec = plainOadev(xr, fs, dec); }, nullptr, &ref_dec_cpu);
    double maxdiff = 0;
    for (std::size_t k = 0; k < oct.size(); ++k)
        maxdiff = std::max(maxdiff, std::fabs(ref_oct[k] - dev_oct[k]) / ref_oct[k]);
    std::printf("plain  octave: %.1f ms (%.1f ms CPU), decade: %.1f ms (%.1f ms CPU) (phase %.1f ms)\n", ref_oct_t * 1e3,
                ref_oct_cpu * 1e3, ref_dec_t * 1e3, ref_dec_cpu * 1e3, t_ref_phase * 1e3);
    std::printf("ratio plain / fast: octave %.1fx, decade %.1fx wall; %.1fx, %.1fx thread CPU (goal: under 70 ms, 20x AllanTools' ~1.4 s)\n",
                ref_oct_t / fast_oct, ref_dec_t / fast_dec, ref_oct_cpu / cpu_oct, ref_dec_cpu / cpu_dec);
    std::printf("fast vs plain max relative difference: %.2e\n", maxdiff);

    // Precision against long double.
    {
        const auto ld = longDoubleOadev(y2, oct);
        double worst = 0;
        std::int64_t worst_m = 0;
        for (std::size_t k = 0; k < oct.size(); ++k) {
            const double exact = static_cast<double>(ld[k]);
            const double e = std::fabs(dev_oct[k] - exact) / exact;
            if (e > worst) {
                worst = e;
                worst_m = oct[k];
            }
        }
        std::printf("precision: max relative error vs long-double reference over %zu octave taus: %.2e (at m = %lld; goal <= 1e-9)\n",
                    oct.size(), worst, static_cast<long long>(worst_m));
    }
    xr.clear();
    xr.shrink_to_fit();
    y2.clear();
    y2.shrink_to_fit();

    // Three axes: 1 thread vs 2 threads.
    {
        std::vector<PhaseSeries> axes;
        for (int a = 0; a < 3; ++a)
            axes.push_back(phaseFromRate(whiteRate(n, fs, 10 + static_cast<std::uint64_t>(a)), fs));
        std::vector<const PhaseSeries *> ptrs{&axes[0], &axes[1], &axes[2]};
        CurveOptions o;
        o.confidence = false;
        const double t1 = bestOf(2, [&] { computeCurves(ptrs, oct, o, 1); });
        const double t2 = bestOf(2, [&] { computeCurves(ptrs, oct, o, 2); });
        std::printf("three axes, octave: %.1f ms on 1 thread, %.1f ms on 2 threads (%u cores)\n", t1 * 1e3, t2 * 1e3,
                    std::thread::hardware_concurrency());
    }

    if (n_long > 0) {
        phase.x.clear();
        phase.x.shrink_to_fit();
        const auto a = Clock::now();
        std::vector<double> yl = whiteRate(n_long, fs, 99);
        const auto b = Clock::now();
        PhaseSeries pl = phaseFromRate(std::move(yl), fs);
        const auto oct_l = tauGridFactors(parseTauGrid("octave"), DevKind::OverlappingAllan,
                                          static_cast<std::int64_t>(pl.x.size()), fs);
        const DevCurve cl = computeCurve(pl, oct_l, CurveOptions{});
        const auto c = Clock::now();
        std::printf("long run: %zu samples, octave (%zu taus) with CI: %.2f s (phase + curve; generating the noise took %.2f s), maxrss %.2f GB = %.2f bytes/sample\n",
                    n_long, oct_l.size(), seconds(b, c), seconds(a, b), maxRssBytes() / 1e9, maxRssBytes() / static_cast<double>(n_long));
        (void)cl;
    }
    return 0;
}
