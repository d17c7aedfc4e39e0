#include "imualign/devices/live_trace.h"

#include <algorithm>
#include <cmath>

namespace imualign::devices {

namespace {

// Floor division (bucket numbers of times before the epoch stay ordered).
std::int64_t floorDiv(std::int64_t a, std::int64_t b) { return a / b - ((a % b != 0) && ((a < 0) != (b < 0))); }

}  // namespace

LiveTrace::LiveTrace(int units, double bucket_s, double span_s)
    : bucket_ns_(std::max<std::int64_t>(1'000'000, std::int64_t(std::llround(bucket_s * 1e9)))), units_(std::size_t(std::max(0, units)))
{
    const std::size_t n = std::size_t(std::max(2.0, std::ceil(span_s * 1e9 / double(bucket_ns_)) + 2));
    for (Ring &r : units_) {
        r.channels = 3;
        r.cells.assign(n, LiveBucket{-1, {}, {}});
    }
    table_.channels = 1;
    table_.cells.assign(n, LiveBucket{-1, {}, {}});
}

void LiveTrace::Ring::add(std::int64_t index, const float *v)
{
    LiveBucket &b = cells[std::size_t(index % std::int64_t(cells.size()))];
    if (b.index != index) {
        b.index = index;
        for (int c = 0; c < channels; ++c)
            b.min[c] = b.max[c] = v[c];
        return;
    }
    for (int c = 0; c < channels; ++c) {
        b.min[c] = std::min(b.min[c], v[c]);
        b.max[c] = std::max(b.max[c], v[c]);
    }
}

void LiveTrace::Ring::collect(std::int64_t first, std::int64_t last, std::int64_t group, LiveSeries &out) const
{
    out.channels = channels;
    out.buckets.clear();
    const std::int64_t n = std::int64_t(cells.size());
    first = std::max({first, last - n + 1, std::int64_t(0)});
    for (std::int64_t i = first; i <= last; ++i) {
        const LiveBucket &b = cells[std::size_t(i % n)];
        if (b.index != i)
            continue;
        const std::int64_t g = floorDiv(i, group);
        if (!out.buckets.empty() && out.buckets.back().index == g) {
            LiveBucket &m = out.buckets.back();
            for (int c = 0; c < channels; ++c) {
                m.min[c] = std::min(m.min[c], b.min[c]);
                m.max[c] = std::max(m.max[c], b.max[c]);
            }
        } else {
            LiveBucket m = b;
            m.index = g;
            out.buckets.push_back(m);
        }
    }
}

void LiveTrace::addSamples(int unit, const std::vector<ImuSample> &batch)
{
    if (batch.empty() || unit < 0 || unit >= int(units_.size()))
        return;
    {
        std::lock_guard lock(mutex_);
        Ring &r = units_[std::size_t(unit)];
        for (const ImuSample &s : batch) {
            if (s.host_time_ns < 0)
                continue;
            const float v[3] = {float(s.gyro_dps.x()), float(s.gyro_dps.y()), float(s.gyro_dps.z())};
            r.add(s.host_time_ns / bucket_ns_, v);
        }
        samples_ += batch.size();
    }
    version_.fetch_add(1, std::memory_order_release);
}

void LiveTrace::addTableRate(std::int64_t t_ns, double rate_dps)
{
    if (t_ns < 0)
        return;
    {
        std::lock_guard lock(mutex_);
        const float v[1] = {float(rate_dps)};
        table_.add(t_ns / bucket_ns_, v);
        link_.last_ok_ns = t_ns;
    }
    version_.fetch_add(1, std::memory_order_release);
}

void LiveTrace::tableFailed(std::int64_t t_ns, const std::string &error)
{
    {
        std::lock_guard lock(mutex_);
        link_.last_failed_ns = t_ns;
        link_.last_error = error;
    }
    version_.fetch_add(1, std::memory_order_release);
}

LiveTableLink LiveTrace::tableLink() const
{
    std::lock_guard lock(mutex_);
    return link_;
}

LiveSnapshot LiveTrace::snapshot(std::int64_t now_ns, double span_s, int max_buckets) const
{
    LiveSnapshot s;
    const std::int64_t last = now_ns / bucket_ns_;
    const std::int64_t span_buckets = std::max<std::int64_t>(1, std::int64_t(std::ceil(span_s * 1e9 / double(bucket_ns_))));
    const std::int64_t group = std::max<std::int64_t>(1, (span_buckets + std::max(1, max_buckets) - 1) / std::max(1, max_buckets));
    // Whole groups only: the first shown group starts on a group boundary.
    const std::int64_t first = floorDiv(last - span_buckets + 1, group) * group;
    s.bucket_s = double(group * bucket_ns_) * 1e-9;
    s.end_ns = now_ns;
    s.span_s = span_s;
    s.units.resize(units_.size());
    s.version = version_.load(std::memory_order_acquire);
    std::lock_guard lock(mutex_);
    for (std::size_t u = 0; u < units_.size(); ++u)
        units_[u].collect(first, last, group, s.units[u]);
    table_.collect(first, last, group, s.table);
    s.table_link = link_;
    s.samples_total = samples_;
    return s;
}

}  // namespace imualign::devices
