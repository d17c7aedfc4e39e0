// The SQLite results store on real files: writes, reads, immutability,
// tamper evidence, corrupt files, recovery, hostile text and statistics.
#include "db_test_support.h"

#include "imualign/core/id_text.h"
#include "imualign/db/sqlite_store.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace imualign::db;
using namespace imualign::db::test;

namespace {

QString writeRun(SqliteStore &store, int index, const QString &station = QStringLiteral("st-01"))
{
    const QString uuid = store.beginRun(headerFor(index, station));
    for (int slot = 0; slot < kUnitsPerRun; ++slot)
        for (int seq = 0; seq < kStepsPerUnit; ++seq)
            store.addStep(uuid, stepFor(index, slot, seq));
    store.finishRun(uuid, outcomeFor(index));
    return uuid;
}

template <typename F>
QString storeErrorOf(F &&f)
{
    try {
        f();
    } catch (const StoreError &e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

}  // namespace

class TstSqliteStore : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    QString freshPath(const QString &name) { return dir_.filePath(name); }

private slots:
    void open_setsPragmasAndSchema()
    {
        const QString path = freshPath("open.sqlite");
        {
            SqliteStore store({path});
            QCOMPARE(store.schemaVersion(), kSchemaVersion);
        }
        RawConnection raw(path);
        QCOMPARE(raw.scalar("PRAGMA journal_mode").toString(), QStringLiteral("wal"));
        QCOMPARE(raw.scalar("PRAGMA user_version").toInt(), kSchemaVersion);
        SqliteStore again({path});  // reopening an up-to-date file applies nothing
        QVERIFY(again.check().ok());
    }

    void writtenRun_readsBackExactly()
    {
        SqliteStore store({freshPath("rw.sqlite")});
        const QString uuid = writeRun(store, 4);  // slot 1 fails: (4 + 1) % 5 == 0
        const auto history = store.unitHistory(serialFor(4, 2));
        QCOMPARE(history.size(), size_t(1));
        QCOMPARE(history[0].run_uuid, uuid);
        QCOMPARE(history[0].slot, 2);
        QCOMPARE(toString(history[0].status), QStringLiteral("failed"));  // one unit failed, so the run did
        QCOMPARE(toString(history[0].verdict), QStringLiteral("pass"));
        QCOMPARE(history[0].started_utc, headerFor(4).started_utc);
        QCOMPARE(history[0].operator_name, headerFor(4).operator_name);

        const auto a = store.latestPassingAlignment(serialFor(4, 2));
        QVERIFY(a.has_value());
        const UnitResult expected = resultFor(4, 2);
        QCOMPARE(a->run_uuid, uuid);
        QVERIFY(a->M == expected.M);          // bit-exact round trip
        QVERIFY(a->M_inv == expected.M_inv);
        QVERIFY(a->M_u == expected.M_u);
        QVERIFY(a->bias_dps == expected.bias_dps);
        QCOMPARE(a->phi_deg(1, 2), expected.phi_deg(1, 2));
        QCOMPARE(a->chain_hash.size(), 64);
        // The failed unit has no passing alignment, and its reason is kept.
        QVERIFY(!store.latestPassingAlignment(serialFor(4, 1)).has_value());
        const auto failed = store.unitHistory(serialFor(4, 1));
        QCOMPARE(toString(failed[0].verdict), QStringLiteral("fail"));
        QCOMPARE(failed[0].failure_reason, resultFor(4, 1).failure_reason);
        QVERIFY(store.check().ok());
    }

    void latestPassing_isTheNewestPass()
    {
        SqliteStore store({freshPath("latest.sqlite")});
        writeRun(store, 0);
        const QString second = writeRun(store, 7);  // serialFor(7, s) == serialFor(0, s)
        QCOMPARE(store.unitHistory(serialFor(0, 1)).size(), size_t(2));
        QCOMPARE(store.latestPassingAlignment(serialFor(0, 1))->run_uuid, second);
    }

    void finishedRun_isImmutable_data()
    {
        QTest::addColumn<QString>("sql");
        QTest::addColumn<QString>("mention");
        QTest::newRow("update result") << "UPDATE results SET m12 = 0.5" << "immutable";
        QTest::newRow("delete result") << "DELETE FROM results" << "never deleted";
        QTest::newRow("update run") << "UPDATE runs SET operator = 'mallory'" << "immutable";
        QTest::newRow("update verdict") << "UPDATE run_units SET verdict = 'pass'" << "immutable";
        QTest::newRow("update step") << "UPDATE steps SET gyro_mean_x_dps = 0" << "immutable";
        QTest::newRow("delete run") << "DELETE FROM runs" << "never deleted";
        QTest::newRow("edit audit log") << "UPDATE events SET message = 'nothing happened'" << "append-only";
        QTest::newRow("add step to finished run")
            << "INSERT INTO steps SELECT NULL, run_id, slot, seq + 100, kind, unit_axis, axis_x, axis_y, axis_z, "
               "commanded_rate_dps, measured_rate_dps, window_start_s, window_s, sample_count, dropped_frames, "
               "corrupt_frames, saturated_samples, gyro_mean_x_dps, gyro_mean_y_dps, gyro_mean_z_dps, gyro_std_x_dps, "
               "gyro_std_y_dps, gyro_std_z_dps, temperature_c, thermal_step FROM steps LIMIT 1"
            << "finished";
    }
    void finishedRun_isImmutable()
    {
        QFETCH(QString, sql);
        QFETCH(QString, mention);
        const QString path = freshPath(QStringLiteral("immutable-%1.sqlite").arg(QTest::currentDataTag()).replace(' ', '-'));
        SqliteStore store({path});
        writeRun(store, 3);
        RawConnection raw(path);
        QString error;
        QVERIFY2(!raw.exec(sql, &error), "the statement was accepted");
        QVERIFY2(error.contains(mention), qPrintable(error));
        QVERIFY(store.check().ok());
        // Through the store too: a finished run takes no more steps or outcomes.
        const QString uuid = store.unitHistory(serialFor(3, 0)).front().run_uuid;
        QVERIFY(storeErrorOf([&] { store.addStep(uuid, stepFor(3, 0, 99)); }).contains("not running"));
        QVERIFY(storeErrorOf([&] { store.finishRun(uuid, outcomeFor(3)); }).contains("already"));
    }

    void editBehindTheStoresBack_detectedByCheck_data()
    {
        QTest::addColumn<QStringList>("sql");
        QTest::addColumn<QString>("mention");
        QTest::newRow("matrix element edited")
            << QStringList{"DROP TRIGGER results_no_update", "UPDATE results SET minv12 = minv12 + 1e-9 WHERE run_id = 2"}
            << "does not match its content";
        QTest::newRow("verdict flipped")
            << QStringList{"DROP TRIGGER run_units_immutable_update",
                           "UPDATE run_units SET verdict = 'pass' WHERE verdict = 'fail'"}
            << "does not match its content";
        QTest::newRow("run removed")
            << QStringList{"DROP TRIGGER runs_no_delete", "DROP TRIGGER run_units_no_delete", "DROP TRIGGER steps_no_delete",
                           "DROP TRIGGER results_no_delete", "DROP TRIGGER raw_data_no_delete", "PRAGMA foreign_keys = OFF",
                           "DELETE FROM steps WHERE run_id = 2", "DELETE FROM results WHERE run_id = 2",
                           "DELETE FROM raw_data WHERE run_id = 2", "DELETE FROM run_units WHERE run_id = 2",
                           "DELETE FROM runs WHERE id = 2"}
            << "a run was removed";
        QTest::newRow("guard dropped") << QStringList{"DROP TRIGGER results_no_update"} << "trigger results_no_update is missing";
    }
    void editBehindTheStoresBack_detectedByCheck()
    {
        QFETCH(QStringList, sql);
        QFETCH(QString, mention);
        const QString path = freshPath(QStringLiteral("tamper-%1.sqlite").arg(QTest::currentDataTag()).replace(' ', '-'));
        SqliteStore store({path});
        for (int i = 1; i <= 3; ++i)
            writeRun(store, i);
        QVERIFY(store.check().ok());
        {
            RawConnection raw(path);
            for (const QString &s : sql) {
                QString error;
                QVERIFY2(raw.exec(s, &error), qPrintable(s + ": " + error));
            }
        }
        const CheckReport c = store.check();
        QVERIFY(!c.ok());
        QVERIFY2(c.problems.join('\n').contains(mention), qPrintable(c.problems.join('\n')));
    }

    void notSqlite_refusedWithMessage()
    {
        const QString path = freshPath("garbage.sqlite");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        const QByteArray content("this is a CSV file, not a database\n1,2,3\n");
        f.write(content);
        f.close();
        const QString e = storeErrorOf([&] { SqliteStore s({path}); });
        QVERIFY2(e.contains("is not an SQLite database") && e.contains(path), qPrintable(e));
        QCOMPARE(QFileInfo(path).size(), qint64(content.size()));  // untouched
    }

    void corruptPages_refusedAtOpen()
    {
        const QString path = freshPath("corrupt.sqlite");
        {
            SqliteStore store({path});
            for (int i = 0; i < 30; ++i)
                writeRun(store, i);
        }  // closing checkpoints the WAL into the main file
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadWrite));
        const qint64 size = f.size();
        QVERIFY(size > 8 * 4096);
        // Scribble over the b-tree pages past the schema page.
        for (qint64 page = 2; page * 4096 < size; page += 3) {
            f.seek(page * 4096 + 8);
            f.write(QByteArray(64, '\xA5'));
        }
        f.close();
        QFile::remove(path + "-wal");
        QFile::remove(path + "-shm");
        const QString e = storeErrorOf([&] { SqliteStore s({path}); });
        QVERIFY2(e.contains("integrity check") || e.contains("malformed"), qPrintable(e));
    }

    // The full scan is skipped only after a clean close of this very file.
    void integrityScan_skippedOnlyAfterACleanClose()
    {
        const QString path = freshPath("scan.sqlite");
        {
            SqliteStore store({path});
            QVERIFY(store.integrityScanned());  // new file: no marker
            writeRun(store, 1);
        }
        QVERIFY(QFile::exists(path + ".clean"));
        {
            SqliteStore store({path});
            QVERIFY(!store.integrityScanned());           // clean close, recent scan
            QVERIFY(!QFile::exists(path + ".clean"));     // gone while a writer has the file
            writeRun(store, 2);
        }
        {
            SqliteOptions o{path};
            o.full_check_interval_days = 0;  // the last scan is always too old
            SqliteStore store(o);
            QVERIFY(store.integrityScanned());
        }
        // A crash leaves no marker.
        QFile::remove(path + ".clean");
        { SqliteStore store({path}); QVERIFY(store.integrityScanned()); }
        // The file changed while closed (copied over, restored, touched).
        QVERIFY(QFile::exists(path + ".clean"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadWrite));
        QVERIFY(f.setFileTime(QDateTime::currentDateTimeUtc().addSecs(-3600), QFileDevice::FileModificationTime));
        f.close();
        { SqliteStore store({path}); QVERIFY(store.integrityScanned()); QVERIFY(store.check().ok()); }
        // Readers neither need nor touch the marker.
        SqliteOptions ro{path};
        ro.read_only = true;
        { SqliteStore reader(ro); QVERIFY(!reader.integrityScanned()); }
        QVERIFY(QFile::exists(path + ".clean"));
    }

    void newerSchema_refused()
    {
        const QString path = freshPath("newer.sqlite");
        { SqliteStore store({path}); }
        {
            RawConnection raw(path);
            QVERIFY(raw.exec(QStringLiteral("PRAGMA user_version = %1").arg(kSchemaVersion + 1)));
        }
        const QString e = storeErrorOf([&] { SqliteStore s({path}); });
        QVERIFY2(e.contains("newer than this build"), qPrintable(e));
    }

    void badHeaders_refusedNamingTheField_data()
    {
        QTest::addColumn<int>("case_");
        QTest::addColumn<QString>("mention");
        QTest::newRow("serial with a quote") << 0 << "does not match the pattern";
        QTest::newRow("empty serial") << 1 << "serial is empty";
        QTest::newRow("duplicate slot") << 2 << "slot 2 given twice";  // index 1: the person's slot 2
        QTest::newRow("duplicate serial") << 3 << "given twice in one run";
        QTest::newRow("empty operator") << 4 << "operator is empty";
        QTest::newRow("huge operator") << 5 << "longer than 256 characters";
        QTest::newRow("slot outside fixture") << 6 << "outside the fixture";
    }
    void badHeaders_refusedNamingTheField()
    {
        QFETCH(int, case_);
        QFETCH(QString, mention);
        SqliteStore store({freshPath(QStringLiteral("bad-%1.sqlite").arg(case_))});
        RunHeader h = headerFor(0);
        switch (case_) {
        case 0: h.units[0].serial = "SN1'; DROP TABLE runs; --"; break;
        case 1: h.units[0].serial = ""; break;
        case 2: h.units[2].slot = 1; break;
        case 3: h.units[2].serial = h.units[1].serial; break;
        case 4: h.operator_name = "  "; break;
        case 5: h.operator_name = QString(300, 'x'); break;
        case 6: h.units[3].slot = 9; break;
        }
        const QString e = storeErrorOf([&] { store.beginRun(h); });
        QVERIFY2(e.contains(mention), qPrintable(e));
        QVERIFY(store.unitHistory(serialFor(0, 0)).empty());  // nothing half-written
    }

    void hostileText_roundTripsLiterally()
    {
        const QString path = freshPath("hostile.sqlite");
        SqliteStore store({path});
        const QStringList hostile = {
            "Robert'); DROP TABLE runs;--", "\"quoted\" and 'single' and `back`", "tab\tnew\nline\r\x01\x02\x1f bell\a",
            QString::fromUtf8("\xc3\xa9\xe2\x80\x94\xf0\x9f\x94\xa7 unicode"), "%1 %s %n {} $(rm -rf /) \\ \\\\",
            QString(10000, QChar(0x2603))};
        for (int k = 0; k < hostile.size(); ++k) {
            RunHeader h = headerFor(k);
            // The operator is an id: printable, one line (core/id_text.h); the other texts are stored literally.
            h.operator_name = imualign::idProblem(hostile[k].left(256).toStdString(), "operator").empty() ? hostile[k].left(256)
                                                                                                          : QStringLiteral("op-%1").arg(k);
            h.profile_name = hostile[(k + 1) % hostile.size()].left(256);
            const QString uuid = store.beginRun(h);
            store.addEvent(uuid, "prompt", h.operator_name, hostile[k]);
            RunOutcome o = outcomeFor(k);
            o.failure_message = hostile[k];
            o.units[0].failure_reason = hostile[(k + 2) % hostile.size()];
            store.finishRun(uuid, o);
            const auto row = store.unitHistory(serialFor(k, 0)).back();
            QCOMPARE(row.operator_name, h.operator_name);
            QCOMPARE(row.profile_name, h.profile_name);
            QCOMPARE(row.failure_reason, o.units[0].failure_reason);
        }
        RawConnection raw(path);
        QCOMPARE(raw.scalar("SELECT COUNT(*) FROM runs").toInt(), hostile.size());  // no table was dropped
        QSqlQuery q(raw.db());
        QVERIFY(q.exec("SELECT failure_message FROM runs ORDER BY id"));
        for (const QString &h : hostile) {
            QVERIFY(q.next());
            QCOMPARE(q.value(0).toString(), h);
        }
        QVERIFY(store.check().ok());
        RunHeader bad = headerFor(99);
        bad.operator_name = hostile[2];
        const QString control = storeErrorOf([&] { store.beginRun(bad); });
        QVERIFY2(control.contains("operator 'tab\\x09new\\x0Aline") && control.contains("control character"), qPrintable(control));
        const QString too_long = storeErrorOf([&] { store.addEvent({}, "note", "op", QString(70000, 'x')); });
        QVERIFY2(too_long.contains("event message is 70000 characters long"), qPrintable(too_long));
    }

    void interruptedRun_abortedAtNextOpen()
    {
        const QString path = freshPath("recover.sqlite");
        QString uuid;
        {
            SqliteStore store({path});
            writeRun(store, 1);
            uuid = store.beginRun(headerFor(2));
            store.addStep(uuid, stepFor(2, 0, 0));
            store.addStep(uuid, stepFor(2, 0, 1));
            QVERIFY(store.recoveredRuns().isEmpty());
        }
        {
            // A store opened while the writer lives leaves the run alone.
            SqliteStore other({path});
            QVERIFY(other.recoveredRuns().isEmpty());
        }
        {
            // Play a crashed writer: a pid that cannot be alive.
            RawConnection raw(path);
            QVERIFY(raw.exec("UPDATE runs SET writer_pid = 2147483646 WHERE status = 'running'"));
        }
        SqliteStore store({path});
        QCOMPARE(store.recoveredRuns(), QStringList{uuid});
        const auto row = store.unitHistory(serialFor(2, 0)).back();
        QCOMPARE(toString(row.status), QStringLiteral("aborted"));
        QVERIFY(row.ended_utc.isValid());
        RawConnection raw(path);
        QCOMPARE(raw.scalar(QStringLiteral("SELECT COUNT(*) FROM steps s JOIN runs r ON r.id = s.run_id WHERE r.uuid = '%1'").arg(uuid)).toInt(), 2);
        QCOMPARE(raw.scalar(QStringLiteral("SELECT failure_codes FROM runs WHERE uuid = '%1'").arg(uuid)).toString(),
                 QStringLiteral("interrupted"));
        QVERIFY(store.check().ok());
    }

    void stats_matchHandCounts()
    {
        SqliteStore store({freshPath("stats.sqlite")});
        // 12 runs on two stations over two days (runs are 10 min apart from 08:00).
        std::vector<UnitResult> passing;
        qint64 tested = 0, passed = 0;
        for (int i = 0; i < 12; ++i) {
            RunHeader h = headerFor(i, i % 2 ? "st-02" : "st-01");
            h.started_utc = QDateTime(QDate(2026, 12, 1 + i / 6), QTime(8, 0), Qt::UTC).addSecs(600 * (i % 6));
            const QString uuid = store.beginRun(h);
            store.finishRun(uuid, outcomeFor(i));
            for (const UnitResult &u : outcomeFor(i).units) {
                ++tested;
                if (u.verdict == Verdict::Pass) {
                    ++passed;
                    passing.push_back(u);
                }
            }
        }
        const StatsReport all = store.stats({});
        QCOMPARE(all.yield_by_day.size(), size_t(2));
        QCOMPARE(all.yield_by_day[0].group, QStringLiteral("2026-12-01"));
        QCOMPARE(all.yield_by_day[0].units_tested + all.yield_by_day[1].units_tested, tested);
        QCOMPARE(all.yield_by_day[0].units_passed + all.yield_by_day[1].units_passed, passed);
        QCOMPARE(all.yield_by_station.size(), size_t(2));
        QCOMPARE(all.yield_by_slot.size(), size_t(kUnitsPerRun));
        QCOMPARE(all.yield_by_slot[0].group, QStringLiteral("fx-4a/0"));
        // Serials repeat every 7 runs: 7 distinct per slot, 5 of them seen twice.
        QCOMPARE(all.serials_tested, qint64(7 * kUnitsPerRun));
        QCOMPARE(all.serials_retested, qint64(5 * kUnitsPerRun));
        // Distribution of phi_xy over passing units.
        double sum = 0, sum2 = 0;
        for (const auto &u : passing) {
            sum += u.phi_deg(0, 1);
            sum2 += u.phi_deg(0, 1) * u.phi_deg(0, 1);
        }
        const double n = passing.size(), mean = sum / n;
        const Distribution &d = all.distributions[0];
        QCOMPARE(d.quantity, QStringLiteral("phi_xy_deg"));
        QCOMPARE(d.count, qint64(passing.size()));
        QCOMPARE_LE(std::abs(d.mean - mean), 1e-12);
        QCOMPARE_LE(std::abs(d.std_dev - std::sqrt((sum2 - n * mean * mean) / (n - 1))), 1e-9);

        StatsFilter one_station;
        one_station.station_id = "st-02";
        one_station.since_utc = QDateTime(QDate(2026, 12, 2), QTime(0, 0), Qt::UTC);
        const StatsReport f = store.stats(one_station);
        QCOMPARE(f.yield_by_station.size(), size_t(1));
        QCOMPARE(f.yield_by_station[0].units_tested, qint64(3 * kUnitsPerRun));  // runs 7, 9, 11
        QVERIFY(store.check().ok());
    }
};

QTEST_GUILESS_MAIN(TstSqliteStore)
#include "tst_sqlite_store.moc"
