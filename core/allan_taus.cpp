#include "imualign/core/allan_taus.h"

#include "imualign/core/allan_estimators.h"
#include "imualign/core/errors.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <sstream>

namespace imualign {

namespace {

bool parseDouble(const std::string &s, double &out)
{
    const char *b = s.data();
    const char *e = s.data() + s.size();
    while (b < e && *b == ' ')
        ++b;
    const auto r = std::from_chars(b, e, out);
    return r.ec == std::errc() && r.ptr == e && std::isfinite(out);
}

}  // namespace

double allTauSecondsEstimate(DevKind kind, std::int64_t n_phase)
{
    // Cost per term measured with bench_allan / the CLI on the project's
    // machine type (one core): the vectorized overlapping sweeps are cheap,
    // the running-window and reflected estimators are not.
    const double n = static_cast<double>(n_phase);
    const double max_m = static_cast<double>(std::max<std::int64_t>(maxAveragingFactor(kind, n_phase), 1));
    switch (kind) {
    case DevKind::OverlappingAllan: return max_m * n * 0.4e-9;
    case DevKind::OverlappingHadamard: return max_m * n * 2e-9;
    case DevKind::ModifiedAllan:
    case DevKind::TimeDev: return max_m * n * 8e-9;
    case DevKind::TotalDev: return max_m * n * 5e-9;
    case DevKind::Allan:
    case DevKind::Hadamard: return n * std::log(max_m + 1) * 5e-9;  // sum of N/m terms
    }
    return 0;
}

TauGrid parseTauGrid(const std::string &text)
{
    TauGrid g;
    if (text == "octave") {
        g.kind = TauGrid::Kind::Octave;
    } else if (text == "decade") {
        g.kind = TauGrid::Kind::Decade;
    } else if (text == "all") {
        g.kind = TauGrid::Kind::All;
    } else if (text.rfind("per-decade:", 0) == 0) {
        g.kind = TauGrid::Kind::PerDecade;
        double n = 0;
        if (!parseDouble(text.substr(11), n) || n < 1 || n > 1000 || n != std::floor(n))
            throw PreconditionError("tau grid '" + text + "': per-decade:N needs a whole N from 1 to 1000");
        g.per_decade = static_cast<int>(n);
    } else if (text.rfind("list:", 0) == 0) {
        g.kind = TauGrid::Kind::List;
        std::string rest = text.substr(5);
        std::size_t start = 0;
        while (start <= rest.size()) {
            const std::size_t comma = rest.find(',', start);
            const std::string item = rest.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
            double t = 0;
            if (!parseDouble(item, t) || !(t > 0))
                throw PreconditionError("tau grid '" + text + "': '" + item + "' is not a positive number of seconds");
            g.taus_s.push_back(t);
            if (comma == std::string::npos)
                break;
            start = comma + 1;
        }
    } else {
        throw PreconditionError("tau grid '" + text +
                                "': expected octave, decade, all, per-decade:N or list:T1,T2,...");
    }
    return g;
}

std::vector<std::int64_t> tauGridFactors(const TauGrid &grid, DevKind kind, std::int64_t n_phase, double rate_hz)
{
    require(rate_hz > 0, "rate_hz", rate_hz, "must be > 0");
    const std::int64_t max_m = maxAveragingFactor(kind, n_phase);
    if (max_m < 1)
        throw PreconditionError("too few samples: " + std::to_string(n_phase) + " phase points give no " +
                                devKindName(kind) + " term even at tau = 1/rate");
    std::set<std::int64_t> ms;
    switch (grid.kind) {
    case TauGrid::Kind::Octave:
        for (std::int64_t m = 1; m <= max_m; m *= 2)
            ms.insert(m);
        break;
    case TauGrid::Kind::Decade:
        for (std::int64_t p = 1; p <= max_m; p *= 10)
            for (std::int64_t f : {1, 2, 4})
                if (f * p <= max_m)
                    ms.insert(f * p);
        break;
    case TauGrid::Kind::PerDecade: {
        const double top = std::log10(static_cast<double>(max_m));
        for (int j = 0; j <= static_cast<int>(std::ceil(top * grid.per_decade)); ++j) {
            const auto m = static_cast<std::int64_t>(std::llround(std::pow(10.0, static_cast<double>(j) / grid.per_decade)));
            if (m >= 1 && m <= max_m)
                ms.insert(m);
        }
        break;
    }
    case TauGrid::Kind::List:
        for (double t : grid.taus_s) {
            const double mf = std::round(t * rate_hz);
            if (mf < 1)
                throw PreconditionError("tau " + formatNumber(t) + " s is shorter than one sample (1/rate = " +
                                        formatNumber(1.0 / rate_hz) + " s)");
            if (mf > static_cast<double>(max_m))
                throw PreconditionError("too few samples for tau " + formatNumber(t) + " s: " +
                                        std::to_string(n_phase) + " phase points allow " + devKindName(kind) +
                                        " up to tau " + formatNumber(static_cast<double>(max_m) / rate_hz) + " s");
            ms.insert(static_cast<std::int64_t>(mf));
        }
        break;
    case TauGrid::Kind::All: {
        const double est_s = allTauSecondsEstimate(kind, n_phase);
        if (est_s > kAllTauMaxSeconds) {
            std::ostringstream c;
            c.precision(2);
            c << "--taus all: " << max_m << " taus over " << n_phase << " points would take about " << est_s
              << " s (over a minute); refused, use per-decade:N";
            throw PreconditionError(c.str());
        }
        for (std::int64_t m = 1; m <= max_m; ++m)
            ms.insert(m);
        break;
    }
    }
    return {ms.begin(), ms.end()};
}

}  // namespace imualign
