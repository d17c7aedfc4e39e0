// ResultsStore::runDetails on the SQLite store: a run written through the
// store reads back whole (header, units, results, steps, events, raw data);
// an unknown uuid is nullopt; a unit without a results row has no matrix; a
// store that does not implement it throws StoreError.
#include "db_test_support.h"

#include "imualign/db/sqlite_store.h"

#include <QTemporaryDir>
#include <QTest>

using namespace imualign::db;
using namespace imualign::db::test;

namespace {

// Implements only the pure virtuals: runDetails falls back to the default.
class MinimalStore final : public ResultsStore {
public:
    QString beginRun(const RunHeader &) override { return {}; }
    void addStep(const QString &, const StepRecord &) override {}
    void addSteps(const QString &, std::span<const StepRecord>) override {}
    void addEvent(const QString &, const QString &, const QString &, const QString &) override {}
    void finishRun(const QString &, const RunOutcome &) override {}
    std::vector<HistoryRow> unitHistory(const QString &) const override { return {}; }
    std::optional<UnitAlignment> latestPassingAlignment(const QString &) const override { return std::nullopt; }
    std::vector<YieldRow> yield(const StatsFilter &, YieldGroup) const override { return {}; }
    std::vector<Distribution> distributions(const StatsFilter &) const override { return {}; }
    std::vector<Distribution> thermalDistributions(const StatsFilter &) const override { return {}; }
    std::pair<qint64, qint64> retests(const StatsFilter &) const override { return {0, 0}; }
    CheckReport check() const override { return {}; }
};

}  // namespace

class TstRunDetails : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    QString path() const { return tmp_.filePath(QStringLiteral("results.sqlite")); }

private slots:
    void finishedRun_readsBackEverything()
    {
        QString uuid;
        const RunHeader h = headerFor(3);
        RunOutcome o = outcomeFor(3);
        o.units.erase(o.units.begin() + 2);  // slot 2: no outcome row at all (verdict stays pending)
        o.units[1].has_matrix = false;       // slot 1: a verdict without a matrix
        o.units[1].verdict = Verdict::Error;
        o.units[1].failure_reason = QStringLiteral("vanished at 14 s");
        {
            SqliteOptions so;
            so.path = path();
            SqliteStore store(so);
            uuid = store.beginRun(h);
            for (int slot = 0; slot < kUnitsPerRun; ++slot)
                for (int seq = 0; seq < kStepsPerUnit; ++seq)
                    store.addStep(uuid, stepFor(3, slot, seq));
            store.addEvent(uuid, QStringLiteral("prompt"), QStringLiteral("engine"), QStringLiteral("mount +x up"));
            store.addEvent(uuid, QStringLiteral("table-identity"), QStringLiteral("station"), QStringLiteral("model 0x5A10"));
            store.finishRun(uuid, o);
        }
        SqliteOptions ro;
        ro.path = path();
        ro.read_only = true;
        const SqliteStore store(ro);
        QVERIFY(!store.runDetails(QStringLiteral("no-such-run")));
        const auto d = store.runDetails(uuid);
        QVERIFY(d);
        QCOMPARE(d->header.uuid, uuid);
        QCOMPARE(d->header.station_id, h.station_id);
        QCOMPARE(d->header.fixture_id, h.fixture_id);
        QCOMPARE(d->header.fixture_slots, h.fixture_slots);
        QCOMPARE(d->header.operator_name, h.operator_name);
        QCOMPARE(d->header.profile_sha256, h.profile_sha256);
        QCOMPARE(d->header.limits_version, h.limits_version);
        QCOMPARE(d->header.station_config_sha256, h.station_config_sha256);
        QVERIFY(d->header.sim_seed == h.sim_seed);
        QCOMPARE(d->header.started_utc, h.started_utc);
        QCOMPARE(d->ended_utc, o.ended_utc);
        QCOMPARE(toString(d->status), toString(o.status));
        QCOMPARE(d->failure_codes, o.failure_codes);
        QVERIFY(d->chain_seq);
        QCOMPARE(d->chain_hash.size(), 64);

        QCOMPARE(int(d->header.units.size()), kUnitsPerRun);
        QCOMPARE(int(d->units.size()), kUnitsPerRun);
        for (int s = 0; s < kUnitsPerRun; ++s) {
            QCOMPARE(d->header.units[std::size_t(s)].serial, h.units[std::size_t(s)].serial);
            QCOMPARE(d->header.units[std::size_t(s)].part_number, h.units[std::size_t(s)].part_number);
            QCOMPARE(d->header.units[std::size_t(s)].model, h.units[std::size_t(s)].model);
            QCOMPARE(d->units[std::size_t(s)].slot, s);
        }
        const UnitResult &u0 = d->units[0];
        const UnitResult &w0 = o.units[0];
        QVERIFY(u0.has_matrix);
        QCOMPARE(toString(u0.verdict), toString(w0.verdict));
        QVERIFY(u0.M == w0.M);  // exact: stored as REAL, read back bit for bit
        QVERIFY(u0.M_inv == w0.M_inv);
        QVERIFY(u0.M_u == w0.M_u);
        QVERIFY(u0.bias_dps == w0.bias_dps);
        QVERIFY(u0.phi_deg == w0.phi_deg);
        QVERIFY(u0.scale_error_ppm == w0.scale_error_ppm);
        QVERIFY(u0.residual_misalignment_deg == w0.residual_misalignment_deg);
        QVERIFY(u0.averaging_time_s == w0.averaging_time_s);
        QVERIFY(!d->units[1].has_matrix);
        QCOMPARE(toString(d->units[1].verdict), QStringLiteral("error"));
        QCOMPARE(d->units[1].failure_reason, QStringLiteral("vanished at 14 s"));
        QVERIFY(!d->units[2].has_matrix);
        QCOMPARE(toString(d->units[2].verdict), QStringLiteral("pending"));

        QCOMPARE(int(d->steps.size()), kUnitsPerRun * kStepsPerUnit);
        const StepRecord want = stepFor(3, 1, 4);
        const StepRecord &got = d->steps[std::size_t(1 * kStepsPerUnit + 4)];
        QCOMPARE(got.slot, 1);
        QCOMPARE(got.seq, 4);
        QCOMPARE(toString(got.kind), toString(want.kind));
        QCOMPARE(got.unit_axis, want.unit_axis);
        QVERIFY(got.axis_unit == want.axis_unit);
        QCOMPARE(got.measured_rate_dps, want.measured_rate_dps);
        QVERIFY(got.gyro_mean_dps == want.gyro_mean_dps);
        QCOMPARE(got.dropped_frames, want.dropped_frames);
        QVERIFY(got.temperature_c == want.temperature_c);

        QStringList kinds;
        for (const RunEvent &e : d->events)
            kinds << e.kind;
        QCOMPARE(kinds, (QStringList{"run-start", "prompt", "table-identity", "run-end"}));
        QCOMPARE(d->events[2].message, QStringLiteral("model 0x5A10"));
        QCOMPARE(int(d->raw_data.size()), kUnitsPerRun);
        QCOMPARE(d->raw_data[3].path, o.raw_data[3].path);
        QCOMPARE(d->raw_data[3].bytes, o.raw_data[3].bytes);
    }

    void storeWithoutIt_throwsStoreError()
    {
        const MinimalStore store;
        bool thrown = false;
        try {
            (void)store.runDetails(QStringLiteral("x"));
        } catch (const StoreError &e) {
            thrown = QString::fromUtf8(e.what()).contains(QLatin1String("not supported"));
        }
        QVERIFY(thrown);
    }
};

QTEST_GUILESS_MAIN(TstRunDetails)
#include "tst_run_details.moc"
