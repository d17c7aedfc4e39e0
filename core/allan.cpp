#include "imualign/core/allan.h"

#include "imualign/core/errors.h"

#include <atomic>
#include <cmath>
#include <exception>
#include <thread>

namespace imualign {

std::string devKindName(DevKind kind)
{
    switch (kind) {
    case DevKind::OverlappingAllan: return "oadev";
    case DevKind::Allan: return "adev";
    case DevKind::ModifiedAllan: return "mdev";
    case DevKind::Hadamard: return "hdev";
    case DevKind::OverlappingHadamard: return "ohdev";
    case DevKind::TimeDev: return "tdev";
    case DevKind::TotalDev: return "totdev";
    }
    return "?";
}

std::optional<DevKind> parseDevKind(const std::string &name)
{
    for (DevKind k : {DevKind::OverlappingAllan, DevKind::Allan, DevKind::ModifiedAllan, DevKind::Hadamard,
                      DevKind::OverlappingHadamard, DevKind::TimeDev, DevKind::TotalDev})
        if (devKindName(k) == name)
            return k;
    return std::nullopt;
}

std::string noiseTypeName(int alpha)
{
    switch (alpha) {
    case 2: return "white PM";
    case 1: return "flicker PM";
    case 0: return "white FM";
    case -1: return "flicker FM";
    case -2: return "random walk FM";
    }
    return "alpha " + std::to_string(alpha);
}

DevCurve computeCurve(const PhaseSeries &phase, const std::vector<std::int64_t> &ms, const CurveOptions &options,
                      int threads)
{
    require(!ms.empty(), "number of taus", 0, "must be >= 1");
    require(options.ci > 0 && options.ci < 1, "confidence level", options.ci, "must be in (0, 1)");
    const auto n = static_cast<std::int64_t>(phase.x.size());
    DevCurve curve;
    curve.kind = options.kind;
    curve.rate_hz = phase.rate_hz;
    curve.n_phase = n;
    curve.ci = options.ci;
    std::vector<double> devs;
    if (options.kind == DevKind::OverlappingAllan) {
        devs = overlappingAllanMany(phase.x, phase.rate_hz, ms, threads);
    } else {
        devs.reserve(ms.size());
        for (auto m : ms)
            devs.push_back(deviation(options.kind, phase.x, phase.rate_hz, m));
    }
    const int d = (options.kind == DevKind::Hadamard || options.kind == DevKind::OverlappingHadamard) ? 3 : 2;
    int last_alpha = 0;
    for (std::size_t k = 0; k < ms.size(); ++k) {
        DevPoint p;
        p.m = ms[k];
        p.tau_s = static_cast<double>(p.m) / phase.rate_hz;
        p.n = termCount(options.kind, p.m, n);
        p.dev = devs[k];
        p.ci_lo = p.ci_hi = p.dev;
        if (options.confidence) {
            if (options.alpha) {
                p.alpha = *options.alpha;
                p.alpha_identified = false;
            } else if (auto a = identifyNoiseAlpha(phase, p.m)) {
                p.alpha = *a;
                last_alpha = *a;
            } else {
                p.alpha = last_alpha;
                p.alpha_identified = false;
            }
            // Greenhall's EDF needs alpha + 2d > 1.
            int alpha = std::max(p.alpha, 2 - 2 * d);
            if (options.kind == DevKind::ModifiedAllan || options.kind == DevKind::TimeDev)
                alpha = std::max(alpha, -2);
            p.edf = equivalentDof(options.kind, alpha, p.m, n);
            if (p.edf > 0 && std::isfinite(p.edf)) {
                const Interval iv = chiSquaredInterval(p.dev, p.edf, options.ci);
                p.ci_lo = iv.lo;
                p.ci_hi = iv.hi;
            }
        }
        curve.points.push_back(p);
    }
    return curve;
}

std::vector<AdevPoint> toAdevPoints(const DevCurve &curve)
{
    std::vector<AdevPoint> out;
    for (const DevPoint &p : curve.points)
        if (p.dev > 0)
            out.push_back({p.tau_s, p.dev});
    return out;
}

std::vector<DevCurve> computeCurves(const std::vector<const PhaseSeries *> &channels,
                                    const std::vector<std::int64_t> &ms, const CurveOptions &options, int threads)
{
    require(threads >= 1, "threads", threads, "must be >= 1");
    std::vector<DevCurve> out(channels.size());
    std::vector<std::exception_ptr> errors(channels.size());
    std::atomic<std::size_t> next{0};
    // Fewer channels than threads: the spare threads go into each curve's sweep.
    const int per_curve = std::max<int>(1, threads / static_cast<int>(std::max<std::size_t>(channels.size(), 1)));
    auto worker = [&] {
        for (std::size_t k; (k = next.fetch_add(1)) < channels.size();) {
            try {
                out[k] = computeCurve(*channels[k], ms, options, per_curve);
            } catch (...) {
                errors[k] = std::current_exception();  // rethrown on the calling thread
            }
        }
    };
    const auto n_threads = std::min<std::size_t>(static_cast<std::size_t>(threads), channels.size());
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < n_threads; ++t)
        pool.emplace_back(worker);
    worker();
    for (auto &t : pool)
        t.join();
    for (auto &e : errors)
        if (e)
            std::rethrow_exception(e);
    return out;
}

}  // namespace imualign
