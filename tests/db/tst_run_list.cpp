// SqliteStore::listRuns and stationIds (the GUI's history) and alignmentOf
// (the export of one stored run's unit) over runs written through the store:
// order, paging and total, each filter against the runs' known content, a
// serial's wildcard characters taken literally, and the export record equal
// to the stored results.
#include "db_test_support.h"

#include "imualign/db/exports.h"
#include "imualign/db/sqlite_store.h"

#include <QTemporaryDir>
#include <QTest>

#include <algorithm>

using namespace imualign::db;
using namespace imualign::db::test;

namespace {

constexpr int kRuns = 30;
QString stationOf(int index) { return QStringLiteral("st-%1").arg(index % 3 + 1, 2, 10, QLatin1Char('0')); }

}  // namespace

class TstRunList : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    QString path_;
    QStringList uuids_;  // by index (oldest first)
    QString running_;

    std::unique_ptr<SqliteStore> reader() const
    {
        SqliteOptions o;
        o.path = path_;
        o.read_only = true;
        return std::make_unique<SqliteStore>(o);
    }
    // The indexes of the runs the filter must list, newest first.
    QStringList expected(const std::function<bool(int)> &keep) const
    {
        QStringList out;
        for (int i = kRuns - 1; i >= 0; --i)
            if (keep(i))
                out << uuids_[i];
        return out;
    }
    static QStringList uuidsOf(const RunPage &p)
    {
        QStringList out;
        for (const RunSummary &r : p.runs)
            out << r.run_uuid;
        return out;
    }

private slots:
    void initTestCase()
    {
        path_ = tmp_.filePath(QStringLiteral("results.sqlite"));
        SqliteOptions o;
        o.path = path_;
        o.synchronous_full = false;
        SqliteStore store(o);
        for (int i = 0; i < kRuns; ++i) {
            const QString uuid = store.beginRun(headerFor(i, stationOf(i)));
            store.addStep(uuid, stepFor(i, 0, 0));
            RunOutcome out = outcomeFor(i);
            out.ended_utc = headerFor(i).started_utc.addSecs(300);
            store.finishRun(uuid, out);
            uuids_ << uuid;
        }
        // Newest of all, never finished.
        RunHeader h = headerFor(40, QStringLiteral("st-09"));
        h.units.resize(1);
        h.units[0].serial = QStringLiteral("SN_X");
        running_ = store.beginRun(h);
    }

    void unfiltered_newestFirstPagedWithTheTotal()
    {
        const auto s = reader();
        const RunPage first = s->listRuns({}, 10);
        QCOMPARE(first.total, qint64(kRuns + 1));
        QCOMPARE(int(first.runs.size()), 10);
        QCOMPARE(first.runs[0].run_uuid, running_);
        QCOMPARE(toString(first.runs[0].status), QStringLiteral("running"));
        QVERIFY(!first.runs[0].ended_utc.isValid());
        QCOMPARE(first.runs[0].pending, 1);
        QCOMPARE(uuidsOf(first).mid(1), expected([](int) { return true; }).mid(0, 9));
        const RunPage last = s->listRuns({}, 10, 25);
        QCOMPARE(uuidsOf(last), expected([](int i) { return i < 6; }));
        QCOMPARE(last.total, qint64(kRuns + 1));
        // Each row as stored: station, operator, serials in slot order, verdict counts.
        const RunSummary &r = last.runs.back();  // run 0
        QCOMPARE(r.station_id, stationOf(0));
        QCOMPARE(r.operator_name, headerFor(0).operator_name);
        QCOMPARE(r.started_utc, headerFor(0).started_utc);
        QCOMPARE(r.serials, (QStringList{serialFor(0, 0), serialFor(0, 1), serialFor(0, 2), serialFor(0, 3)}));
        int passed = 0;
        for (int slot = 0; slot < kUnitsPerRun; ++slot)
            passed += resultFor(0, slot).verdict == Verdict::Pass;
        QCOMPARE(r.units, kUnitsPerRun);
        QCOMPARE(r.passed, passed);
        QCOMPARE(r.failed, kUnitsPerRun - passed);
        QCOMPARE(toString(r.status), toString(outcomeFor(0).status));
    }

    void filters_listTheMatchingRuns()
    {
        const auto s = reader();
        RunFilter serial;
        serial.serial_contains = QStringLiteral("sn3-");  // case-insensitive
        QCOMPARE(uuidsOf(s->listRuns(serial, 100)), expected([](int i) { return i % 7 == 3; }));
        RunFilter literal;
        literal.serial_contains = QStringLiteral("SN_");  // '_' is not a wildcard: only the running run's SN_X
        QCOMPARE(uuidsOf(s->listRuns(literal, 100)), QStringList{running_});
        RunFilter fail_unit;
        fail_unit.serial_contains = QStringLiteral("-0");
        fail_unit.unit_verdict = Verdict::Fail;  // the same unit: slot 0 failed
        QCOMPARE(uuidsOf(s->listRuns(fail_unit, 100)), expected([](int i) { return resultFor(i, 0).verdict == Verdict::Fail; }));
        RunFilter running;
        running.status = RunStatus::Running;
        QCOMPARE(uuidsOf(s->listRuns(running, 100)), QStringList{running_});
        RunFilter station;
        station.station_id = QStringLiteral("st-02");
        QCOMPARE(uuidsOf(s->listRuns(station, 100)), expected([](int i) { return i % 3 == 1; }));
        RunFilter window;  // runs 10..19 started in [start(10), start(20))
        window.since_utc = headerFor(10).started_utc;
        window.until_utc = headerFor(20).started_utc;
        const RunPage w = s->listRuns(window, 4);
        QCOMPARE(w.total, qint64(10));
        QCOMPARE(uuidsOf(w), expected([](int i) { return i >= 16 && i < 20; }));
        QCOMPARE(s->stationIds(), (QStringList{"st-01", "st-02", "st-03", "st-09"}));
    }

    void alignmentOf_isTheStoredResultWithTheRunsProvenance()
    {
        const auto s = reader();
        const auto run = s->runDetails(uuids_[12]);
        QVERIFY(run);
        const auto a = alignmentOf(*run, 2);
        QVERIFY(a);
        const UnitResult want = resultFor(12, 2);
        QCOMPARE(a->serial, serialFor(12, 2));
        QCOMPARE(a->run_uuid, uuids_[12]);
        QCOMPARE(a->station_id, stationOf(12));
        QCOMPARE(a->chain_hash, run->chain_hash);
        QVERIFY(a->M_inv == want.M_inv);
        QVERIFY(a->M == want.M);
        QVERIFY(a->bias_dps == want.bias_dps);
        QVERIFY(!alignmentOf(*run, 7));  // no such slot
        const auto open = s->runDetails(running_);
        QVERIFY(open);
        QVERIFY(!alignmentOf(*open, 0));  // no results yet
    }
};

QTEST_GUILESS_MAIN(TstRunList)
#include "tst_run_list.moc"
