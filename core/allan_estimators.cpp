// Allan-family estimators. The hot loops are written so that GCC vectorizes
// them at -O2/-O3 for baseline x86-64 (independent accumulators, no
// reassociation needed); on x86-64 a second clone for x86-64-v3 (AVX2) is
// picked at run time, so the binary stays portable.
#include "imualign/core/allan_estimators.h"

#include "imualign/core/errors.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <thread>

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define IMUALIGN_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"), optimize("fp-contract=fast")))
#else
#define IMUALIGN_CLONES
#endif

namespace imualign {

namespace {

// Neumaier's compensated sum: exact to about one rounding of the total.
struct CompensatedSum {
    double sum = 0;
    double comp = 0;
    void add(double v)
    {
        const double t = sum + v;
        if (std::fabs(sum) >= std::fabs(v))
            comp += (sum - t) + v;
        else
            comp += (v - t) + sum;
        sum = t;
    }
    double value() const { return sum + comp; }
};

constexpr std::int64_t kBlock = 2048;  // terms per partial sum
// The many-tau sweep's block: each tau's sum is the compensated sum, in
// block order, of one partial sum per block of kSweepBlock terms (the same
// sums whatever the thread count). Within a block the short taus (2m <=
// kInnerBlock) run on inner blocks that stay in L1/L2, while the long taus'
// streams of the block are prefetched, so their memory time overlaps that
// arithmetic; then the long taus run on the block. On the project's machine
// type this took 0.052 s for the 23 octave taus of 10^7 points on one thread,
// against 0.062 s for the earlier sweep (blocks of 2^17, no prefetch).
constexpr std::int64_t kSweepBlock = std::int64_t{1} << 13;
constexpr std::int64_t kInnerBlock = std::int64_t{1} << 12;  // 32 KiB: stays in L1/L2
constexpr std::int64_t kSweepChunk = 16;  // blocks a thread takes at a time (1 MiB of phase)

// sum_{i<n} (x2[i] - 2 x1[i] + x0[i])^2 with eight independent accumulators.
IMUALIGN_CLONES
double sumSecondDiffSq(const double *x0, const double *x1, const double *x2, std::int64_t n)
{
    constexpr int kAcc = 16;  // enough independent chains to hide add latency at 4 lanes
    double a[kAcc] = {};
    std::int64_t i = 0;
    for (; i + kAcc <= n; i += kAcc) {
        for (int j = 0; j < kAcc; ++j) {
            const double d = (x2[i + j] + x0[i + j]) - 2.0 * x1[i + j];
            a[j] += d * d;
        }
    }
    for (; i < n; ++i) {
        const double d = (x2[i] + x0[i]) - 2.0 * x1[i];
        a[0] += d * d;
    }
    double s = 0;
    for (int j = 0; j < kAcc; ++j)
        s += a[j];
    return s;
}

// sum_{i<n} (x3[i] - 3 x2[i] + 3 x1[i] - x0[i])^2.
IMUALIGN_CLONES
double sumThirdDiffSq(const double *x0, const double *x1, const double *x2, const double *x3, std::int64_t n)
{
    double a[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    std::int64_t i = 0;
    for (; i + 8 <= n; i += 8) {
        for (int j = 0; j < 8; ++j) {
            const double d = (x3[i + j] - x0[i + j]) - 3.0 * (x2[i + j] - x1[i + j]);
            a[j] += d * d;
        }
    }
    for (; i < n; ++i) {
        const double d = (x3[i] - x0[i]) - 3.0 * (x2[i] - x1[i]);
        a[0] += d * d;
    }
    return ((a[0] + a[1]) + (a[2] + a[3])) + ((a[4] + a[5]) + (a[6] + a[7]));
}

// Blocked sum over [0, n) so that each partial sum has at most kBlock terms.
template <class F>
double blockedSum(std::int64_t n, F &&partial)
{
    CompensatedSum total;
    for (std::int64_t b = 0; b < n; b += kBlock)
        total.add(partial(b, std::min(kBlock, n - b)));
    return total.value();
}

double secondDiff(const double *x, std::int64_t i, std::int64_t m)
{
    return (x[i + 2 * m] + x[i]) - 2.0 * x[i + m];
}

}  // namespace

namespace {

// sum_{i<n} (p[i] - c) with independent accumulators (vectorized).
IMUALIGN_CLONES
double plainSum(const double *p, std::int64_t n, double c)
{
    constexpr int kAcc = 16;
    double a[kAcc] = {};
    std::int64_t i = 0;
    for (; i + kAcc <= n; i += kAcc)
        for (int j = 0; j < kAcc; ++j)
            a[j] += p[i + j] - c;
    for (; i < n; ++i)
        a[0] += p[i] - c;
    double s = 0;
    for (int j = 0; j < kAcc; ++j)
        s += a[j];
    return s;
}

bool allIntegral(const std::vector<double> &y)
{
    for (double v : y)  // stops at the first non-integer: float data costs one sample
        if (!(v == std::nearbyint(v) && std::fabs(v) <= 9007199254740992.0))
            return false;
    return true;
}

// Raw counts: x_k = (n S_k - k total) / n / rate, exact numerator, one rounding.
void integralPhase(std::vector<double> &buf, std::size_t n, double tau0, double &removed_mean)
{
    __int128 total = 0;
    for (std::size_t k = 0; k < n; ++k)
        total += static_cast<std::int64_t>(buf[k]);
    const auto nn = static_cast<__int128>(n);
    const double scale = tau0 / static_cast<double>(n);
    __int128 sk = 0;
    double prev = buf[0];
    buf[0] = 0.0;
    for (std::size_t k = 1; k <= n; ++k) {
        const double cur = buf[k];
        sk += static_cast<std::int64_t>(prev);
        buf[k] = static_cast<double>(nn * sk - static_cast<__int128>(k) * total) * scale;
        prev = cur;
    }
    removed_mean = static_cast<double>(total) / static_cast<double>(n);
}

// The running sum of y - mean, blocked: each block's offset is the
// compensated (hi + lo) sum of the blocks before it, and within a block a
// plain running sum of at most kPhaseBlock terms; kLanes blocks run side by
// side so their add chains overlap. x[k+1] = (offset + local) * tau0 lands
// where y[k+1] was: each block's first y is saved before any block writes.
// Two passes over the data: block sums (about the first sample, so that an
// offset as large as 1e6 does not cancel digits) and from them the mean, then
// the running sums. Returns the mean.
constexpr std::int64_t kPhaseBlock = 4096;
constexpr int kLanes = 4;

double floatPhase(std::vector<double> &buf, std::int64_t n, double tau0)
{
    double *y = buf.data();
    const std::int64_t blocks = (n + kPhaseBlock - 1) / kPhaseBlock;
    std::vector<double> hi(static_cast<std::size_t>(blocks)), lo(hi.size()), first(hi.size());
    const double pivot = y[0];
    CompensatedSum total;
    for (std::int64_t b = 0; b < blocks; ++b) {
        const std::int64_t s0 = b * kPhaseBlock;
        first[b] = y[s0];
        hi[b] = plainSum(y + s0, std::min(kPhaseBlock, n - s0), pivot);  // the block's sum, for now
        total.add(hi[b]);
    }
    const double shift = total.value() / static_cast<double>(n);  // mean - pivot
    const double mean = pivot + shift;
    CompensatedSum offset;
    for (std::int64_t b = 0; b < blocks; ++b) {
        const double block = hi[b] - shift * static_cast<double>(std::min(kPhaseBlock, n - b * kPhaseBlock));
        hi[b] = offset.sum;
        lo[b] = offset.comp;
        offset.add(block);
    }
    auto lane = [&](std::int64_t b, std::int64_t j, double &local, double &prev) {
        const std::int64_t k = b * kPhaseBlock + j;
        const double cur = y[k + 1];
        local += prev - mean;
        y[k + 1] = (hi[b] + (lo[b] + local)) * tau0;
        prev = cur;
    };
    std::int64_t b = 0;
    for (; b + kLanes <= n / kPhaseBlock; b += kLanes) {  // whole blocks, kLanes at a time
        double local[kLanes] = {}, prev[kLanes];
        for (int l = 0; l < kLanes; ++l)
            prev[l] = first[b + l];
        for (std::int64_t j = 0; j < kPhaseBlock; ++j)
            for (int l = 0; l < kLanes; ++l)
                lane(b + l, j, local[l], prev[l]);
    }
    for (; b < blocks; ++b) {
        double local = 0, prev = first[b];
        for (std::int64_t j = 0, len = std::min(kPhaseBlock, n - b * kPhaseBlock); j < len; ++j)
            lane(b, j, local, prev);
    }
    y[0] = 0.0;
    return mean;
}

}  // namespace

PhaseSeries phaseFromRate(std::vector<double> &&buf, double rate_hz)
{
    require(rate_hz > 0 && std::isfinite(rate_hz), "rate_hz", rate_hz, "must be > 0");
    require(!buf.empty(), "rate samples", 0, "need at least one");
    const std::size_t n = buf.size();
    const double tau0 = 1.0 / rate_hz;
    const bool integral = allIntegral(buf);  // integer-valued samples (raw counts): the exact path
    buf.push_back(0.0);  // uses spare capacity when the caller reserved it
    PhaseSeries s;
    if (integral) {
        integralPhase(buf, n, tau0, s.removed_mean);
    } else {
        s.removed_mean = floatPhase(buf, static_cast<std::int64_t>(n), tau0);
    }
    s.x = std::move(buf);
    s.rate_hz = rate_hz;
    s.from_rate = true;
    return s;
}

PhaseSeries phaseFromCounts(const std::vector<std::int64_t> &counts, double lsb, double rate_hz)
{
    require(rate_hz > 0 && std::isfinite(rate_hz), "rate_hz", rate_hz, "must be > 0");
    require(lsb > 0 && std::isfinite(lsb), "lsb", lsb, "must be > 0");
    require(!counts.empty(), "count samples", 0, "need at least one");
    const auto n = static_cast<__int128>(counts.size());
    __int128 total = 0;
    for (auto c : counts)
        total += c;
    // x_k = lsb/rate * (S_k - k*total/n) = lsb/rate * (n*S_k - k*total) / n, exact numerator.
    PhaseSeries s;
    s.x.resize(counts.size() + 1);
    const double scale = lsb / rate_hz / static_cast<double>(n);
    __int128 sk = 0;
    s.x[0] = 0;
    for (std::size_t k = 1; k <= counts.size(); ++k) {
        sk += counts[k - 1];
        const __int128 num = n * sk - static_cast<__int128>(k) * total;
        s.x[k] = static_cast<double>(num) * scale;
    }
    s.rate_hz = rate_hz;
    s.from_rate = true;
    s.removed_mean = static_cast<double>(total) / static_cast<double>(n) * lsb;
    return s;
}

PhaseSeries phaseFromAngle(std::vector<double> &&x, double rate_hz)
{
    require(rate_hz > 0 && std::isfinite(rate_hz), "rate_hz", rate_hz, "must be > 0");
    require(x.size() >= 2, "angle samples", static_cast<double>(x.size()), "need at least 2");
    PhaseSeries s;
    s.x = std::move(x);
    s.rate_hz = rate_hz;
    s.from_rate = false;
    return s;
}

std::int64_t maxAveragingFactor(DevKind kind, std::int64_t n_phase)
{
    switch (kind) {
    case DevKind::OverlappingAllan:
    case DevKind::Allan:
    case DevKind::TotalDev:
        return (n_phase - 1) / 2;
    case DevKind::ModifiedAllan:
    case DevKind::TimeDev:
        return n_phase / 3;
    case DevKind::Hadamard:
    case DevKind::OverlappingHadamard:
        return (n_phase - 1) / 3;
    }
    return 0;
}

std::int64_t termCount(DevKind kind, std::int64_t m, std::int64_t n)
{
    switch (kind) {
    case DevKind::OverlappingAllan: return n - 2 * m;
    case DevKind::Allan: return (n - 1) / m - 1;
    case DevKind::ModifiedAllan:
    case DevKind::TimeDev: return n - 3 * m + 1;
    case DevKind::Hadamard: return (n - 1) / m - 2;
    case DevKind::OverlappingHadamard: return n - 3 * m;
    case DevKind::TotalDev: return n - 2;
    }
    return 0;
}

namespace {

double oadevVariance(const double *x, std::int64_t n_phase, std::int64_t m)
{
    const std::int64_t terms = n_phase - 2 * m;
    const double s = blockedSum(terms, [&](std::int64_t b, std::int64_t len) {
        return sumSecondDiffSq(x + b, x + b + m, x + b + 2 * m, len);
    });
    return s / (2.0 * static_cast<double>(terms));
}

double adevVariance(const double *x, std::int64_t n_phase, std::int64_t m)
{
    const std::int64_t terms = (n_phase - 1) / m - 1;
    CompensatedSum s;
    for (std::int64_t k = 0; k < terms; ++k) {
        const double d = secondDiff(x, k * m, m);
        s.add(d * d);
    }
    return s.value() / (2.0 * static_cast<double>(terms));
}

double hdevVariance(const double *x, std::int64_t n_phase, std::int64_t m)
{
    const std::int64_t terms = (n_phase - 1) / m - 2;
    CompensatedSum s;
    for (std::int64_t k = 0; k < terms; ++k) {
        const std::int64_t i = k * m;
        const double d = (x[i + 3 * m] - x[i]) - 3.0 * (x[i + 2 * m] - x[i + m]);
        s.add(d * d);
    }
    return s.value() / (6.0 * static_cast<double>(terms));
}

double ohdevVariance(const double *x, std::int64_t n_phase, std::int64_t m)
{
    const std::int64_t terms = n_phase - 3 * m;
    const double s = blockedSum(terms, [&](std::int64_t b, std::int64_t len) {
        return sumThirdDiffSq(x + b, x + b + m, x + b + 2 * m, x + b + 3 * m, len);
    });
    return s / (6.0 * static_cast<double>(terms));
}

// Modified Allan: the inner m-sum of second differences is a running window
// (compensated), so the cost is O(N) per tau whatever m is.
double mdevVariance(const double *x, std::int64_t n_phase, std::int64_t m)
{
    const std::int64_t terms = n_phase - 3 * m + 1;
    CompensatedSum window;
    for (std::int64_t i = 0; i < m; ++i)
        window.add(secondDiff(x, i, m));
    CompensatedSum total;
    double block = 0;
    for (std::int64_t j = 0; j < terms; ++j) {
        const double w = window.value();
        block += w * w;
        if ((j + 1) % kBlock == 0) {
            total.add(block);
            block = 0;
        }
        if (j + 1 < terms) {
            window.add(secondDiff(x, j + m, m));
            window.add(-secondDiff(x, j, m));
        }
    }
    total.add(block);
    const double md = static_cast<double>(m);
    return total.value() / (2.0 * md * md * static_cast<double>(terms));
}

// Total variance (SP 1065 eq. 25): phase reflected about both ends, no bias
// correction; terms i = 1 .. N-2 (0-based).
double totdevVariance(const double *x, std::int64_t n_phase, std::int64_t m)
{
    const std::int64_t last = n_phase - 1;
    auto ext = [&](std::int64_t p) {
        if (p < 0)
            return 2.0 * x[0] - x[-p];
        if (p > last)
            return 2.0 * x[last] - x[2 * last - p];
        return x[p];
    };
    CompensatedSum s;
    for (std::int64_t i = 1; i < last; ++i) {
        const double d = (ext(i - m) + ext(i + m)) - 2.0 * x[i];
        s.add(d * d);
    }
    return s.value() / (2.0 * static_cast<double>(n_phase - 2));
}

}  // namespace

double deviation(DevKind kind, const std::vector<double> &x, double rate_hz, std::int64_t m)
{
    const auto n = static_cast<std::int64_t>(x.size());
    require(rate_hz > 0, "rate_hz", rate_hz, "must be > 0");
    require(m >= 1 && m <= maxAveragingFactor(kind, n), "averaging factor m", static_cast<double>(m),
            "must be between 1 and " + std::to_string(maxAveragingFactor(kind, n)) + " for " +
                std::to_string(n) + " phase points (" + devKindName(kind) + ")");
    const double tau_s = static_cast<double>(m) / rate_hz;
    const double tau2 = tau_s * tau_s;
    double var = 0;
    switch (kind) {
    case DevKind::OverlappingAllan: var = oadevVariance(x.data(), n, m); break;
    case DevKind::Allan: var = adevVariance(x.data(), n, m); break;
    case DevKind::ModifiedAllan:
    case DevKind::TimeDev: var = mdevVariance(x.data(), n, m); break;
    case DevKind::Hadamard: var = hdevVariance(x.data(), n, m); break;
    case DevKind::OverlappingHadamard: var = ohdevVariance(x.data(), n, m); break;
    case DevKind::TotalDev: var = totdevVariance(x.data(), n, m); break;
    }
    const double dev = std::sqrt(var / tau2);
    return kind == DevKind::TimeDev ? dev * tau_s / std::sqrt(3.0) : dev;
}

namespace {

// Asks for the cache lines of [p, p + len) ahead of their use (a hint: it
// never faults, whatever the address).
inline void prefetchLines(const double *p, std::int64_t len)
{
    const char *c = reinterpret_cast<const char *>(p);
    const char *const e = reinterpret_cast<const char *>(p + len);
    for (; c < e; c += 64)
        __builtin_prefetch(c, 0, 1);
}

// The offsets from a block's start of the streams the taus `large` read
// besides the block itself (m and 2m; 2m of one octave tau is m of the next).
std::vector<std::int64_t> streamOffsets(const std::vector<std::int64_t> &ms, const std::vector<std::size_t> &large)
{
    std::vector<std::int64_t> out;
    for (std::size_t k : large) {
        out.push_back(ms[k]);
        out.push_back(2 * ms[k]);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

// The taus of one sweep: indices into ms, short ones and long ones, and the
// long ones' stream offsets.
struct SweepPlan {
    const std::vector<std::int64_t> &ms;
    std::vector<std::size_t> small, large;
    std::vector<std::int64_t> offsets;
};

// Block b's partial sums (terms [b, b + kSweepBlock)) of every tau into row.
void sweepBlock(const double *p, std::int64_t n, std::int64_t b, const SweepPlan &plan, double *row)
{
    const std::int64_t b_end = std::min(n, b + kSweepBlock);
    const std::int64_t inner = (b_end - b + kInnerBlock - 1) / kInnerBlock;
    const std::int64_t share = (b_end - b + inner - 1) / inner;  // of each long stream, per inner block
    std::int64_t q = 0;
    for (std::int64_t bi = b; bi < b_end && !plan.small.empty(); bi += kInnerBlock, ++q) {
        const std::int64_t bi_end = std::min(b_end, bi + kInnerBlock);
        for (std::int64_t o : plan.offsets) {
            const std::int64_t s = b + o + q * share, e = std::min({s + share, b_end + o, n});
            if (e > s)
                prefetchLines(p + s, e - s);
        }
        for (std::size_t k : plan.small) {
            const std::int64_t m = plan.ms[k];
            const std::int64_t end = std::min(bi_end, n - 2 * m);
            if (end > bi)
                row[k] += sumSecondDiffSq(p + bi, p + bi + m, p + bi + 2 * m, end - bi);
        }
    }
    for (std::size_t k : plan.large) {
        const std::int64_t m = plan.ms[k];
        const std::int64_t end = std::min(b_end, n - 2 * m);
        if (end > b)
            row[k] = sumSecondDiffSq(p + b, p + b + m, p + b + 2 * m, end - b);
    }
}

// Blocks [b0, b1)'s partial sums (partial[(block - b0) * ms.size() + k]),
// on up to `threads` threads taking kSweepChunk blocks at a time.
void sweepRound(const double *p, std::int64_t n, const SweepPlan &plan, int threads, std::int64_t b0, std::int64_t b1,
                std::vector<double> &partial)
{
    const std::size_t taus = plan.ms.size();
    std::fill(partial.begin(), partial.end(), 0.0);
    std::atomic<std::int64_t> next{b0};
    auto work = [&] {
        for (std::int64_t c; (c = next.fetch_add(kSweepChunk)) < b1;)
            for (std::int64_t b = c; b < std::min(b1, c + kSweepChunk); ++b)
                sweepBlock(p, n, b * kSweepBlock, plan, &partial[static_cast<std::size_t>(b - b0) * taus]);
    };
    const int helpers = static_cast<int>(std::min<std::int64_t>(threads, (b1 - b0 + kSweepChunk - 1) / kSweepChunk)) - 1;
    std::vector<std::thread> pool;
    for (int t = 0; t < helpers; ++t)
        pool.emplace_back(work);
    work();
    for (auto &t : pool)
        t.join();
}

// Every tau's sum: the blocks' partial sums added in block order, in rounds
// of at most kRoundPartials partial sums (a fine tau grid over a long
// recording keeps its memory bounded: 8 MiB).
std::vector<CompensatedSum> sweepSums(const double *p, std::int64_t n, const SweepPlan &plan, int threads)
{
    constexpr std::int64_t kRoundPartials = std::int64_t{1} << 20;
    const auto taus = static_cast<std::int64_t>(plan.ms.size());
    std::vector<CompensatedSum> sums(plan.ms.size());
    if (taus == 0)
        return sums;
    const std::int64_t blocks = (n + kSweepBlock - 1) / kSweepBlock;
    const std::int64_t round = std::max<std::int64_t>(kSweepChunk * threads, kRoundPartials / taus);
    std::vector<double> partial(static_cast<std::size_t>(std::min(round, blocks) * taus));
    for (std::int64_t b0 = 0; b0 < blocks; b0 += round) {
        const std::int64_t b1 = std::min(blocks, b0 + round);
        sweepRound(p, n, plan, threads, b0, b1, partial);
        for (std::int64_t b = 0; b < b1 - b0; ++b)
            for (std::int64_t k = 0; k < taus; ++k)
                sums[static_cast<std::size_t>(k)].add(partial[static_cast<std::size_t>(b * taus + k)]);
    }
    return sums;
}

}  // namespace

std::vector<double> overlappingAllanMany(const std::vector<double> &x, double rate_hz, const std::vector<std::int64_t> &ms,
                                         int threads)
{
    const auto n = static_cast<std::int64_t>(x.size());
    require(rate_hz > 0, "rate_hz", rate_hz, "must be > 0");
    require(threads >= 1, "threads", threads, "must be >= 1");
    for (auto m : ms)
        require(m >= 1 && 2 * m < n, "averaging factor m", static_cast<double>(m),
                "must be between 1 and (N-1)/2 = " + std::to_string((n - 1) / 2));
    SweepPlan plan{ms, {}, {}, {}};
    for (std::size_t k = 0; k < ms.size(); ++k)
        (2 * ms[k] <= kInnerBlock ? plan.small : plan.large).push_back(k);
    if (!plan.small.empty())  // the long streams are prefetched during the short taus' arithmetic
        plan.offsets = streamOffsets(ms, plan.large);
    const std::vector<CompensatedSum> sums = sweepSums(x.data(), n, plan, threads);
    std::vector<double> out(ms.size());
    for (std::size_t k = 0; k < ms.size(); ++k) {
        const std::int64_t m = ms[k];
        const double tau_s = static_cast<double>(m) / rate_hz;
        out[k] = std::sqrt(sums[k].value() / (2.0 * static_cast<double>(n - 2 * m)) / (tau_s * tau_s));
    }
    return out;
}

}  // namespace imualign
