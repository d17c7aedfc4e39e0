// LiveTrace: the display's decimated copy of a run (devices/live_trace.h):
// min and max per bucket, merging aligned to absolute bucket numbers, the
// ring's span, the table's link state, and the version that tells a display
// whether to repaint.
#include "imualign/devices/live_trace.h"

#include <QtTest>

using imualign::ImuSample;
using imualign::devices::LiveTrace;

namespace {

constexpr std::int64_t kMs = 1'000'000;

ImuSample sample(std::int64_t t_ns, double x, double y, double z)
{
    ImuSample s;
    s.host_time_ns = t_ns;
    s.gyro_dps = Eigen::Vector3d(x, y, z);
    return s;
}

}  // namespace

class TstLiveTrace : public QObject {
    Q_OBJECT
private slots:
    void samples_minMaxPerBucket()
    {
        LiveTrace t(2, 0.02, 10);
        // Bucket 100 (2.000-2.020 s): three samples; bucket 101: one.
        t.addSamples(1, {sample(2000 * kMs, 1, -5, 0), sample(2005 * kMs, 3, -1, 0), sample(2019 * kMs, 2, -9, 7), sample(2021 * kMs, 4, 4, 4)});
        const auto s = t.snapshot(2030 * kMs, 1.0, 1000);
        QCOMPARE(s.units.size(), std::size_t(2));
        QVERIFY(s.units[0].buckets.empty());
        QCOMPARE(s.units[1].buckets.size(), std::size_t(2));
        const auto &b = s.units[1].buckets[0];
        QCOMPARE(b.index, std::int64_t(100));
        QCOMPARE(b.min[0], 1.0f);
        QCOMPARE(b.max[0], 3.0f);
        QCOMPARE(b.min[1], -9.0f);
        QCOMPARE(b.max[1], -1.0f);
        QCOMPARE(b.max[2], 7.0f);
        QCOMPARE(s.units[1].buckets[1].min[0], 4.0f);
        QCOMPARE(s.samples_total, std::uint64_t(4));
    }

    void snapshot_mergesAlignedGroups_stableAcrossFrames()
    {
        LiveTrace t(1, 0.02, 60);
        std::vector<ImuSample> batch;
        for (int i = 0; i < 1000; ++i)  // 20 s of one sample per bucket, value = bucket number
            batch.push_back(sample(std::int64_t(i) * 20 * kMs + kMs, i, 0, 0));
        t.addSamples(0, batch);
        // 10 s in at most 100 buckets: groups of 5 buckets (100 ms).
        const auto a = t.snapshot(20000 * kMs, 10.0, 100);
        QCOMPARE(a.bucket_s, 0.1);
        QVERIFY(a.units[0].buckets.size() <= 101);
        for (const auto &b : a.units[0].buckets) {
            QCOMPARE(b.min[0], float(b.index * 5));      // the group's first bucket
            QCOMPARE(b.max[0], float(b.index * 5 + 4));  // and its last
        }
        // 20 ms later the same groups are the same (no shimmer); only the window moved.
        const auto later = t.snapshot(20020 * kMs, 10.0, 100);
        QCOMPARE(later.units[0].buckets.back().index, a.units[0].buckets.back().index);
        QCOMPARE(later.units[0].buckets.back().max[0], a.units[0].buckets.back().max[0]);
    }

    void ring_keepsOnlyItsSpan()
    {
        LiveTrace t(1, 0.02, 2.0);  // about 100 buckets
        std::vector<ImuSample> batch;
        for (int i = 0; i < 500; ++i)
            batch.push_back(sample(std::int64_t(i) * 20 * kMs, i, 0, 0));
        t.addSamples(0, batch);
        const auto s = t.snapshot(500 * 20 * kMs, 60.0, 100000);  // ask for more than it keeps
        QVERIFY(!s.units[0].buckets.empty());
        QVERIFY(s.units[0].buckets.size() <= 102);
        QCOMPARE(s.units[0].buckets.back().max[0], 499.0f);
        QVERIFY(s.units[0].buckets.front().min[0] >= 397.0f);  // older buckets were overwritten
    }

    void table_rateAndLink_versionChanges()
    {
        LiveTrace t(1);
        const std::uint64_t v0 = t.version();
        t.addTableRate(1000 * kMs, 90.0);
        QVERIFY(t.version() != v0);
        auto link = t.tableLink();
        QCOMPARE(link.last_ok_ns, 1000 * kMs);
        QCOMPARE(link.last_failed_ns, std::int64_t(0));
        t.tableFailed(1100 * kMs, "table: no answer (timeout)");
        link = t.tableLink();
        QVERIFY(link.last_failed_ns > link.last_ok_ns);
        QCOMPARE(QString::fromStdString(link.last_error), QStringLiteral("table: no answer (timeout)"));
        const auto s = t.snapshot(1200 * kMs, 1.0, 100);
        QCOMPARE(s.table.channels, 1);
        QCOMPARE(s.table.buckets.size(), std::size_t(1));
        QCOMPARE(s.table.buckets[0].max[0], 90.0f);
        const std::uint64_t v1 = t.version();
        (void)t.snapshot(1300 * kMs, 1.0, 100);
        QCOMPARE(t.version(), v1);  // reading does not change it
    }
};

QTEST_GUILESS_MAIN(TstLiveTrace)
#include "tst_live_trace.moc"
