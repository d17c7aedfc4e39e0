// `imualign db ...` through the real executable against a database written
// by the store: output, exports, tamper detection and exit codes.
#include "../db/db_test_support.h"
#include "../db/thermal_test_support.h"
#include "cli_runner.h"

#include "imualign/db/sqlite_store.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

using namespace imualign::db;
using namespace imualign::db::test;

namespace {

using Run = imualign::test::CliRun;
inline Run cli(const QStringList &args) { return imualign::test::runCli(args); }

}  // namespace

class TstCliDb : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    QString db_;
    QStringList uuids_;

private slots:
    void initTestCase()
    {
        db_ = dir_.filePath("results.sqlite");
        SqliteStore store({db_});
        for (int i = 0; i < 9; ++i) {
            const QString uuid = store.beginRun(headerFor(i, i % 2 ? "st-02" : "st-01"));
            for (int seq = 0; seq < 3; ++seq)
                store.addStep(uuid, stepFor(i, 0, seq));
            store.finishRun(uuid, outcomeFor(i));
            uuids_ << uuid;
        }
    }

    void history_listsEveryRun()
    {
        // serialFor(i, 1) repeats every 7 runs: runs 0 and 7.
        const Run r = cli({"db", "history", serialFor(0, 1), "--db", db_});
        QCOMPARE(r.exit_code, 0);
        QVERIFY2(r.out.contains("2 run(s)") && r.out.contains(uuids_[0]) && r.out.contains(uuids_[7]), qPrintable(r.out));
        const Run j = cli({"db", "history", serialFor(0, 1), "--db", db_, "--json"});
        const QJsonArray runs = QJsonDocument::fromJson(j.out.toUtf8()).object()["runs"].toArray();
        QCOMPARE(runs.size(), 2);
        QCOMPARE(runs[1].toObject()["run_uuid"].toString(), uuids_[7]);
        const Run none = cli({"db", "history", "NO-SUCH-SN", "--db", db_});
        QCOMPARE(none.exit_code, 1);
        QVERIFY(none.out.contains("0 run(s)"));
    }

    void export_allFormats()
    {
        const UnitResult expected = resultFor(7, 2);
        const Run j = cli({"db", "export", serialFor(7, 2), "--db", db_, "--format", "json"});
        QCOMPARE(j.exit_code, 0);
        const QJsonObject o = QJsonDocument::fromJson(j.out.toUtf8()).object();
        QCOMPARE(o["run_uuid"].toString(), uuids_[7]);
        QCOMPARE(o["Minv"].toArray()[0].toArray()[1].toDouble(), expected.M_inv(0, 1));
        const Run c = cli({"db", "export", serialFor(7, 2), "--db", db_, "--format", "c-header"});
        QCOMPARE(c.exit_code, 0);
        QVERIFY(c.out.contains("static const double IMUALIGN_SN0_2_MINV[3][3]"));
        const QString out_file = dir_.filePath("sn.csv");
        const Run f = cli({"db", "export", serialFor(7, 2), "--db", db_, "--format", "csv", "--output", out_file});
        QCOMPARE(f.exit_code, 0);
        QVERIFY(f.out.isEmpty());
        QFile csv(out_file);
        QVERIFY(csv.open(QIODevice::ReadOnly));
        QVERIFY(csv.readAll().startsWith("serial,run_uuid,ended_utc,minv11"));
        // A unit that never passed has nothing to export.
        const Run none = cli({"db", "export", "NO-SUCH-SN", "--db", db_, "--format", "json"});
        QCOMPARE(none.exit_code, 1);
        QVERIFY(none.out.isEmpty());
        QVERIFY(none.err.contains("no passing alignment"));
    }

    void stats_yieldAndRetest()
    {
        const Run r = cli({"db", "stats", "--db", db_, "--json"});
        QCOMPARE(r.exit_code, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        qint64 tested = 0;
        for (const auto &v : o["yield_by_station"].toArray())
            tested += v.toObject()["tested"].toInteger();
        QCOMPARE(tested, qint64(9 * kUnitsPerRun));
        QCOMPARE(o["serials_retested"].toInteger(), qint64(2 * kUnitsPerRun));  // runs 7, 8 repeat 0, 1
        QCOMPARE(o["distributions"].toArray().size(), 9);
        const Run s = cli({"db", "stats", "--db", db_, "--station", "st-02"});
        QCOMPARE(s.exit_code, 0);
        QVERIFY(s.out.contains("st-02") && !s.out.contains("st-01"));
        // No thermal unit: the 12 temperature coefficients, none counted, and no such section in the text.
        const QJsonArray thermal = o["thermal_distributions"].toArray();
        QCOMPARE(thermal.size(), 12);
        for (const auto &v : thermal)
            QCOMPARE(v.toObject()["count"].toInteger(), qint64(0));
        QVERIFY(!s.out.contains("Temperature coefficients"));
    }

    // A thermal run's units (issue 21): `db export` carries the model in every
    // format, `db stats` prints the first-order temperature coefficients.
    void thermalUnit_exportAndStats()
    {
        const QString path = dir_.filePath("thermal.sqlite");
        {
            SqliteStore store({path});
            const QString uuid = store.beginRun(headerFor(11));
            store.finishRun(uuid, thermalOutcome(outcomeFor(11), 3));
        }
        const Run j = cli({"db", "export", serialFor(11, 1), "--db", path, "--json"});
        QCOMPARE(j.exit_code, 0);
        const QJsonObject model = QJsonDocument::fromJson(j.out.toUtf8()).object()["thermal"].toObject()["model"].toObject();
        QCOMPARE(model["order"].toInt(), kThermalOrder);
        QCOMPARE(model["quantities"].toArray().size(), 12);
        const Run c = cli({"db", "export", serialFor(11, 1), "--db", path, "--format", "c-header"});
        QCOMPARE(c.exit_code, 0);
        QVERIFY2(c.out.contains("static inline int imualign_SN4_1_thermal_alignment(double t_c, double minv[3][3], double bias_dps[3])"),
                 qPrintable(c.out));
        const Run csv = cli({"db", "export", serialFor(11, 1), "--db", path, "--format", "csv"});
        QVERIFY(csv.out.section('\n', 0, 0).contains(",simulated,thermal_order,thermal_t_ref_c,"));
        const Run t = cli({"db", "stats", "--db", path});
        QCOMPARE(t.exit_code, 0);
        QVERIFY2(t.out.contains("Temperature coefficients over passing units with a model"), qPrintable(t.out));
        QVERIFY(t.out.contains("bias_x_dps_per_c") && t.out.contains("scale_error_z_ppm_per_c") && t.out.contains("phi_zy_deg_per_c"));
        const Run s = cli({"db", "stats", "--db", path, "--json"});
        const QJsonArray thermal = QJsonDocument::fromJson(s.out.toUtf8()).object()["thermal_distributions"].toArray();
        QCOMPARE(thermal.size(), 12);
        QCOMPARE(thermal[0].toObject()["quantity"].toString(), QStringLiteral("bias_x_dps_per_c"));
        QCOMPARE(thermal[0].toObject()["count"].toInteger(), qint64(kUnitsPerRun));  // run 11: every unit passes
    }

    void check_okThenDetectsTampering()
    {
        const QString copy = dir_.filePath("tampered.sqlite");
        {
            SqliteStore store({db_});  // checkpoint so the copy is complete
        }
        QVERIFY(QFile::copy(db_, copy));
        const Run ok = cli({"db", "check", "--db", copy});
        QCOMPARE(ok.exit_code, 0);
        QVERIFY(ok.out.contains("OK"));
        {
            RawConnection raw(copy);
            QVERIFY(raw.exec("DROP TRIGGER results_no_update"));
            QVERIFY(raw.exec("UPDATE results SET minv11 = 1.0 WHERE run_id = 3"));
        }
        const Run bad = cli({"db", "check", "--db", copy, "--json"});
        QCOMPARE(bad.exit_code, 1);
        const QJsonObject o = QJsonDocument::fromJson(bad.out.toUtf8()).object();
        QCOMPARE(o["ok"].toBool(), false);
        QVERIFY(o["chain_breaks"].toInt() >= 1);
        QStringList problems;
        for (const auto &v : o["problems"].toArray())
            problems << v.toString();
        QVERIFY2(problems.join('\n').contains(uuids_[2]), qPrintable(problems.join('\n')));  // run_id 3 is the third run
        QVERIFY(problems.join('\n').contains("trigger results_no_update is missing"));
    }

    void badUsage_exit2_stationFault_exit3_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("code");
        QTest::addColumn<QString>("mention");
        QTest::newRow("no sub-command") << QStringList{"db"} << 2 << "missing db command";
        QTest::newRow("unknown sub-command") << QStringList{"db", "drop"} << 2 << "unknown db command 'drop'";
        QTest::newRow("missing serial") << QStringList{"db", "history"} << 2 << "missing argument SERIAL";
        QTest::newRow("bad format") << QStringList{"db", "export", "SN1", "--format", "xml"} << 2 << "--format: 'xml'";
        QTest::newRow("json against format") << QStringList{"db", "export", "SN1", "--json", "--format", "csv"} << 2
                                             << "--json and --format csv contradict each other";
        QTest::newRow("bad date") << QStringList{"db", "stats", "--since", "yesterday"} << 2 << "--since: 'yesterday'";
        QTest::newRow("missing database") << QStringList{"db", "check", "--db", "/nonexistent/x.sqlite"} << 3
                                          << "database '/nonexistent/x.sqlite' does not exist";
    }
    void badUsage_exit2_stationFault_exit3()
    {
        QFETCH(QStringList, args);
        QFETCH(int, code);
        QFETCH(QString, mention);
        const Run r = cli(args);
        QCOMPARE(r.exit_code, code);
        QVERIFY2(r.out.isEmpty(), qPrintable(r.out));
        QCOMPARE(r.err.count('\n'), 1);
        QVERIFY2(r.err.contains(mention), qPrintable(r.err));
    }

    void notADatabase_exit3()
    {
        const QString path = dir_.filePath("notes.txt");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("not a database at all, just some notes that happen to be long enough\n");
        f.close();
        const Run r = cli({"db", "history", "SN1", "--db", path});
        QCOMPARE(r.exit_code, 3);
        QVERIFY(r.err.contains("is not an SQLite database"));
    }
};

QTEST_GUILESS_MAIN(TstCliDb)
#include "tst_cli_db.moc"
