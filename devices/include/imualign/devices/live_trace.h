#pragma once
// A decimated picture of the last seconds of a run, for a display: per unit
// the gyro rates (x, y, z), and the rate table's measured rate, each as the
// min and max over fixed time buckets (20 ms by default) on the host's
// monotonic clock, kept for a bounded span (60 s). No widgets, no signals:
// the engine's thread writes through the sample and table taps (port_adapters),
// a display pulls snapshots on its own timer. Memory is fixed at
// construction; a writer holds the lock for one batch only.
//
// Threads: every member may be called from any thread.

#include "imualign/core/imu_frame.h"

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

namespace imualign::devices {

struct LiveBucket {
    std::int64_t index = 0;   // bucket number: host time / bucket length
    float min[3] = {0, 0, 0}; // deg/s; only [0] for the table
    float max[3] = {0, 0, 0};
};

struct LiveSeries {
    int channels = 3;
    std::vector<LiveBucket> buckets;  // oldest first, only buckets that hold data
};

struct LiveTableLink {
    std::int64_t last_ok_ns = 0;      // last answered poll (0: none yet)
    std::int64_t last_failed_ns = 0;  // last poll that failed (0: none)
    std::string last_error;           // of that failure
};

struct LiveSnapshot {
    std::uint64_t version = 0;        // changes whenever data was added
    double bucket_s = 0;              // length of one (merged) bucket in this snapshot
    std::int64_t end_ns = 0;          // the snapshot's "now"
    double span_s = 0;
    std::vector<LiveSeries> units;    // per slot in use
    LiveSeries table;                 // channels == 1
    LiveTableLink table_link;
    std::uint64_t samples_total = 0;  // samples added since construction (all units)
};

class LiveTrace {
public:
    explicit LiveTrace(int units, double bucket_s = 0.02, double span_s = 60.0);

    int units() const { return int(units_.size()); }
    // Sample tap: a batch as the engine takes it (host_time_ns on monotonicNs()).
    void addSamples(int unit, const std::vector<ImuSample> &batch);
    // Table tap: one poll's measured rate, or its failure.
    void addTableRate(std::int64_t t_ns, double rate_dps);
    void tableFailed(std::int64_t t_ns, const std::string &error);

    std::uint64_t version() const { return version_.load(std::memory_order_acquire); }
    LiveTableLink tableLink() const;
    // The last span_s seconds up to now_ns, at most max_buckets per series:
    // adjacent buckets merged in groups aligned to absolute bucket numbers,
    // so consecutive snapshots show the same groups (no shimmer).
    LiveSnapshot snapshot(std::int64_t now_ns, double span_s, int max_buckets) const;

private:
    struct Ring {
        int channels = 3;
        std::vector<LiveBucket> cells;  // slot = index % size; stale when cells[k].index != index
        void add(std::int64_t index, const float *v);
        void collect(std::int64_t first, std::int64_t last, std::int64_t group, LiveSeries &out) const;
    };
    std::int64_t bucket_ns_;
    mutable std::mutex mutex_;
    std::vector<Ring> units_;
    Ring table_;
    LiveTableLink link_;
    std::uint64_t samples_ = 0;
    std::atomic<std::uint64_t> version_{0};
};

}  // namespace imualign::devices
