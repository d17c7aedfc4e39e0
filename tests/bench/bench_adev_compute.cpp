// bench_adev_compute: the compute-only half of bench_adev_vs_allantools.sh.
// Reads a text file of rate samples (untimed), then times what
// allantools.oadev(y, rate, 'freq', taus='octave') does: phase build (mean
// removed, cumulative sum) and the overlapping Allan deviation at every
// octave tau. Usage: bench_adev_compute FILE RATE_HZ [REPS=5] [THREADS=1]
// (THREADS 1 is like for like with AllanTools; 2 splits the sweep as the CLI does).
// Prints one line: "compute_s <median> min_s <min> cpu_s <median thread CPU> read_s <s> n <samples>".
#include "imualign/core/allan.h"
#include "imualign/core/allan_io.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <vector>

using namespace imualign;
using Clock = std::chrono::steady_clock;

// This thread's CPU time: on a shared machine it leaves out the waits for a core.
static double threadCpuS()
{
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        std::fprintf(stderr, "usage: bench_adev_compute FILE RATE_HZ [REPS=5] [THREADS=1]\n");
        return 2;
    }
    try {
        const double rate_hz = std::atof(argv[2]);
        const int reps = argc > 3 ? std::max(1, std::atoi(argv[3])) : 5;
        const int threads = argc > 4 ? std::max(1, std::atoi(argv[4])) : 1;
        const auto t0 = Clock::now();
        SampleColumns data = readSamples(argv[1], SampleReadOptions{});
        const double read_s = std::chrono::duration<double>(Clock::now() - t0).count();
        const std::vector<double> &y = data.columns[0];
        std::vector<double> work;
        work.reserve(y.size() + 1);
        std::vector<double> times, cpu;
        double check = 0;
        for (int r = 0; r < reps; ++r) {
            work.assign(y.begin(), y.end());  // untimed: the input as the reader leaves it
            const auto a = Clock::now();
            const double c0 = threadCpuS();
            PhaseSeries ph = phaseFromRate(std::move(work), rate_hz);
            const auto ms = tauGridFactors(parseTauGrid("octave"), DevKind::OverlappingAllan,
                                           static_cast<std::int64_t>(ph.x.size()), rate_hz);
            const std::vector<double> dev = overlappingAllanMany(ph.x, rate_hz, ms, threads);
            times.push_back(std::chrono::duration<double>(Clock::now() - a).count());
            cpu.push_back(threadCpuS() - c0);
            check += dev.front();
            work = std::move(ph.x);
        }
        std::sort(times.begin(), times.end());
        std::sort(cpu.begin(), cpu.end());
        std::printf("compute_s %.6f min_s %.6f cpu_s %.6f read_s %.6f n %zu dev0 %.17g\n", times[times.size() / 2], times.front(),
                    cpu[cpu.size() / 2], read_s, y.size(), check / reps);
    } catch (const std::exception &e) {
        std::fprintf(stderr, "bench_adev_compute: %s\n", e.what());
        return 2;
    }
    return 0;
}
