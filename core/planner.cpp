#include "imualign/core/planner.h"

#include "imualign/core/errors.h"
#include "imualign/core/units.h"

#include <charconv>
#include <cmath>
#include <istream>

namespace imualign {
namespace {

void requirePlanInputs(double rate_dps, double accuracy_deg, double noise_ratio)
{
    require(std::isfinite(rate_dps) && rate_dps > 0, "rate (deg/s)", rate_dps, "must be > 0");
    require(std::isfinite(accuracy_deg) && accuracy_deg > 0 && accuracy_deg < 90, "accuracy goal (deg)", accuracy_deg,
            "must be in (0, 90)");
    require(std::isfinite(noise_ratio) && noise_ratio > 0, "noise ratio", noise_ratio, "must be > 0");
}

std::string trim(const std::string &s)
{
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos)
        return {};
    const auto e = s.find_last_not_of(" \t\r");
    return s.substr(b, e - b + 1);
}

// Parses the whole field as a double; empty optional when it is not a number.
std::optional<double> parseField(const std::string &field)
{
    const std::string t = trim(field);
    double v = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size())
        return std::nullopt;
    return v;
}

}  // namespace

double noiseLimitDps(double rate_dps, double accuracy_deg, double noise_ratio)
{
    requirePlanInputs(rate_dps, accuracy_deg, noise_ratio);
    return rate_dps * std::sin(units::degToRad(accuracy_deg)) / noise_ratio;
}

double averagingTimeFromArwS(double arw_deg_per_rt_h, double noise_limit_dps)
{
    require(std::isfinite(arw_deg_per_rt_h) && arw_deg_per_rt_h > 0, "angle random walk (deg/sqrt(h))",
            arw_deg_per_rt_h, "must be > 0");
    require(std::isfinite(noise_limit_dps) && noise_limit_dps > 0, "noise limit (deg/s)", noise_limit_dps,
            "must be > 0");
    const double density = units::arwDegPerRtHourToDpsPerRtHz(arw_deg_per_rt_h);
    const double r = density / noise_limit_dps;
    return r * r;
}

std::vector<AdevPoint> readAdevCsv(std::istream &in, const std::string &source_name)
{
    std::vector<AdevPoint> curve;
    std::string line;
    int line_no = 0;
    bool seen_row = false;
    // Columns of tau and dev: the first two, or the ones a header names
    // "tau_s" and "dev" (the layout of `imualign adev --csv`).
    std::size_t tau_col = 0, dev_col = 1;
    auto split = [](const std::string &t) {
        std::vector<std::string> f;
        std::size_t start = 0;
        while (true) {
            const auto comma = t.find(',', start);
            f.push_back(t.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
            if (comma == std::string::npos)
                return f;
            start = comma + 1;
        }
    };
    while (std::getline(in, line)) {
        ++line_no;
        const std::string t = trim(line);
        if (t.empty() || t[0] == '#')
            continue;
        const std::string where = source_name + ":" + std::to_string(line_no);
        if (t.find(',') == std::string::npos)
            throw PreconditionError(where + ": expected 'tau_s,dev', got '" + t + "'");
        const std::vector<std::string> fields = split(t);
        if (!seen_row && !parseField(fields[0])) {  // header row
            seen_row = true;
            for (std::size_t i = 0; i < fields.size(); ++i) {
                if (trim(fields[i]) == "tau_s")
                    tau_col = i;
                if (trim(fields[i]) == "dev")
                    dev_col = i;
            }
            continue;
        }
        std::optional<double> tau, dev;
        if (tau_col < fields.size())
            tau = parseField(fields[tau_col]);
        if (dev_col < fields.size())
            dev = parseField(fields[dev_col]);
        if (!tau || !dev)
            throw PreconditionError(where + ": not a number in '" + t + "'");
        seen_row = true;
        if (!std::isfinite(*tau) || *tau <= 0)
            throw PreconditionError(where + ": tau_s = " + formatNumber(*tau) + " must be > 0");
        if (!std::isfinite(*dev) || *dev <= 0)
            throw PreconditionError(where + ": dev = " + formatNumber(*dev) + " must be > 0");
        if (!curve.empty() && *tau <= curve.back().tau_s)
            throw PreconditionError(where + ": tau_s = " + formatNumber(*tau) + " does not increase (previous " +
                                    formatNumber(curve.back().tau_s) + ")");
        curve.push_back({*tau, *dev});
    }
    if (curve.empty())
        throw PreconditionError(source_name + ": no data rows (expected 'tau_s,dev' lines)");
    return curve;
}

AveragingPlan planFromAdevCurve(const std::vector<AdevPoint> &curve, double rate_dps, double accuracy_deg,
                                double noise_ratio)
{
    require(!curve.empty(), "Allan curve points", 0, "must be at least one");
    AveragingPlan plan;
    plan.noise_limit_dps = noiseLimitDps(rate_dps, accuracy_deg, noise_ratio);
    const double limit = plan.noise_limit_dps;

    plan.floor_dps = curve[0].adev_dps;
    plan.floor_tau_s = curve[0].tau_s;
    for (const auto &p : curve)
        if (p.adev_dps < plan.floor_dps) {
            plan.floor_dps = p.adev_dps;
            plan.floor_tau_s = p.tau_s;
        }

    for (std::size_t k = 0; k < curve.size(); ++k) {
        if (curve[k].adev_dps > limit)
            continue;
        if (k == 0) {
            plan.averaging_time_s = curve[0].tau_s;
            plan.limit_met_at_first_point = true;
        } else {
            // Straight line in log-log between the last point above and this one.
            const double x0 = std::log(curve[k - 1].tau_s), x1 = std::log(curve[k].tau_s);
            const double y0 = std::log(curve[k - 1].adev_dps), y1 = std::log(curve[k].adev_dps);
            const double x = x0 + (std::log(limit) - y0) * (x1 - x0) / (y1 - y0);
            plan.averaging_time_s = std::exp(x);
        }
        break;
    }
    if (!plan.averaging_time_s)
        plan.rate_needed_dps = noise_ratio * plan.floor_dps / std::sin(units::degToRad(accuracy_deg));
    return plan;
}

double roundUpToWholeRevolutionsS(double time_s, double rate_dps)
{
    require(std::isfinite(time_s) && time_s >= 0, "averaging time (s)", time_s, "must be >= 0");
    require(std::isfinite(rate_dps) && rate_dps != 0, "rate (deg/s)", rate_dps, "must be nonzero");
    const double revolution_s = 360.0 / std::abs(rate_dps);
    return std::ceil(time_s / revolution_s - 1e-12) * revolution_s;
}

}  // namespace imualign
