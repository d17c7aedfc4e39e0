// imualign run --simulate end to end over the real transports (imualign-sim as
// a child: Modbus TCP on loopback, one pty per unit), judged against the
// simulator's ground truth; the faults that must stop the table; the records
// it leaves (database, recordings, manifest) and analyze recomputing them.
#include "cli_runner.h"

#include "imualign/db/sqlite_store.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QCryptographicHash>
#include <QRandomGenerator>
#include <QSqlRecord>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QtTest>

#include <csignal>
#include <cmath>

using imualign::test::CliRun;
using imualign::test::resultEvent;
using imualign::test::runCli;

namespace {

const QString kSimRate = imualign::test::simRateArg();

double at(const QJsonValue &m, int i, int j) { return m.toArray()[i].toArray()[j].toDouble(); }

QString runStatusInDb(const QString &db, const QString &uuid)
{
    const QString name = QStringLiteral("check-%1").arg(uuid);
    QString status;
    {
        QSqlDatabase d = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
        d.setDatabaseName(db);
        if (d.open()) {
            QSqlQuery q(d);
            q.prepare(QStringLiteral("SELECT status FROM runs WHERE uuid = ?"));
            q.addBindValue(uuid);
            if (q.exec() && q.next())
                status = q.value(0).toString();
        }
    }
    QSqlDatabase::removeDatabase(name);
    return status;
}

// Rows of a query on the results file (read-only use).
QList<QVariantList> rows(const QString &db, const QString &sql, const QVariantList &binds)
{
    const QString name = QStringLiteral("rows-%1").arg(QRandomGenerator::global()->generate());
    QList<QVariantList> out;
    {
        QSqlDatabase d = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
        d.setDatabaseName(db);
        if (d.open()) {
            QSqlQuery q(d);
            q.prepare(sql);
            for (const QVariant &b : binds)
                q.addBindValue(b);
            if (q.exec()) {
                while (q.next()) {
                    QVariantList r;
                    for (int i = 0; i < q.record().count(); ++i)
                        r << q.value(i);
                    out << r;
                }
            }
        }
    }
    QSqlDatabase::removeDatabase(name);
    return out;
}

}  // namespace

class TstCliRun : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    QString db() const { return tmp_.filePath(QStringLiteral("results.sqlite")); }

private slots:
    void simulatedRun_matchesTruth_recordsAndReanalyzes()
    {
        const QString truth_path = tmp_.filePath(QStringLiteral("truth.json"));
        // The short profile naming its product: every unit is recorded with it.
        QFile src(QStringLiteral(IMUALIGN_PROFILES "/short.json"));
        QVERIFY(src.open(QIODevice::ReadOnly));
        QString text = QString::fromUtf8(src.readAll());
        const QString anchor = QStringLiteral("\"static_capture\"");
        QVERIFY(text.contains(anchor));
        text.replace(text.indexOf(anchor), anchor.size(),
                     QStringLiteral("\"product\": {\"model\": \"GX-3 tactical IMU\", \"part_number\": \"PN-4410-02\"},\n  ") + anchor);
        const QString profile_path = tmp_.filePath(QStringLiteral("short-product.json"));
        QFile pf(profile_path);
        QVERIFY(pf.open(QIODevice::WriteOnly | QIODevice::Truncate));
        pf.write(text.toUtf8());
        pf.close();
        const CliRun r = runCli({"run", "--simulate", "--seed", "42", "--profile", profile_path, "--units", "A1,A2,A3,A4",
                                 "--db", db(), "--sim-truth", truth_path, "--json", "--operator", "tester", kSimRate},
                                180000);
        QVERIFY2(r.exit_code == 0, qPrintable(r.err + r.out.right(2000)));
        const QJsonObject result = resultEvent(r.out);
        QCOMPARE(result.value("status").toString(), QStringLiteral("passed"));
        QVERIFY(result.value("table_stopped").toBool());
        // Progress events came before the result, one per window (18 in the short profile).
        QCOMPARE(r.out.count(QStringLiteral("\"event\":\"progress\"")), 18);

        QFile tf(truth_path);
        QVERIFY(tf.open(QIODevice::ReadOnly));
        const QJsonArray truth = QJsonDocument::fromJson(tf.readAll()).object().value("units").toArray();
        const QJsonArray units = result.value("units").toArray();
        QCOMPARE(units.size(), 4);
        QCOMPARE(truth.size(), 4);
        int inside = 0;
        for (int k = 0; k < 4; ++k) {
            const QJsonObject u = units[k].toObject();
            QCOMPARE(u.value("serial").toString(), truth[k].toObject().value("serial").toString());
            QCOMPARE(u.value("verdict").toString(), QStringLiteral("pass"));
            QVERIFY(u.contains("Minv") && u.contains("misalignment_deg"));
            const QJsonValue Mt = truth[k].toObject().value("M_true");
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) {
                    const double e = std::abs(at(u.value("M"), i, j) - at(Mt, i, j));
                    const double uu = at(u.value("M_u"), i, j);
                    QVERIFY2(e < 5 * uu, qPrintable(QStringLiteral("unit %1 M(%2,%3): error %4, u %5").arg(k).arg(i).arg(j).arg(e).arg(uu)));
                    inside += e <= 1.96 * uu ? 1 : 0;
                }
        }
        QVERIFY2(inside >= 28, qPrintable(QString::number(inside)));  // of 36; 95 % expects 34.2

        // The database holds the run as passed, with its provenance.
        const QString uuid = result.value("run_uuid").toString();
        QCOMPARE(runStatusInDb(db(), uuid), QStringLiteral("passed"));
        // Provenance, every window of every unit as a step, the raw recordings' SHA-256.
        const auto run = rows(db(), "SELECT profile_name, profile_version, length(profile_sha256), limits_version, "
                                    "length(station_config_sha256), sim_seed, operator FROM runs WHERE uuid = ?", {uuid});
        QCOMPARE(run.size(), 1);
        QCOMPARE(run[0][0].toString(), QStringLiteral("short"));
        QCOMPARE(run[0][2].toInt(), 64);
        QCOMPARE(run[0][3].toString(), QStringLiteral("L-short-1"));
        QCOMPARE(run[0][4].toInt(), 64);
        QCOMPARE(run[0][5].toLongLong(), 42);
        QCOMPARE(run[0][6].toString(), QStringLiteral("tester"));
        const auto products = rows(db(), "SELECT serial, model, part_number FROM units ORDER BY serial", {});
        QCOMPARE(products.size(), 4);
        for (const auto &u : products) {
            QCOMPARE(u[1].toString(), QStringLiteral("GX-3 tactical IMU"));
            QCOMPARE(u[2].toString(), QStringLiteral("PN-4410-02"));
        }
        const auto steps = rows(db(), "SELECT count(*) FROM steps JOIN runs ON runs.id = steps.run_id WHERE runs.uuid = ?", {uuid});
        QCOMPARE(steps[0][0].toInt(), 4 * (1 + 18));
        const auto raw = rows(db(), "SELECT path, sha256, bytes FROM raw_data JOIN runs ON runs.id = raw_data.run_id WHERE runs.uuid = ? ORDER BY slot", {uuid});
        QCOMPARE(raw.size(), 4);
        for (const QVariantList &r : raw) {
            QFile f(r[0].toString());
            QVERIFY(f.open(QIODevice::ReadOnly));
            const QByteArray bytes = f.readAll();
            QCOMPARE(qint64(bytes.size()), r[2].toLongLong());
            QCOMPARE(QString::fromLatin1(QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex()), r[1].toString());
        }
        const CliRun h = runCli({"db", "history", "A3", "--db", db()});
        QCOMPARE(h.exit_code, 0);
        QVERIFY(h.out.contains(uuid));

        // analyze recomputes the same matrices from the raw recordings.
        const QString dir = result.value("recordings").toString();
        QVERIFY(QFile::exists(QDir(dir).filePath("run.json")));
        const CliRun a = runCli({"analyze", dir, "--json"});
        QVERIFY2(a.exit_code == 0, qPrintable(a.err));
        const QJsonArray again = QJsonDocument::fromJson(a.out.toUtf8()).object().value("units").toArray();
        QCOMPARE(again.size(), 4);
        for (int k = 0; k < 4; ++k)
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j)
                    QVERIFY(std::abs(at(again[k].toObject().value("M"), i, j) - at(units[k].toObject().value("M"), i, j)) < 1e-12);
    }

    void outOfSpecAndUnplug_failThoseUnitsOnly_data()
    {
        QTest::addColumn<QString>("sim_arg");
        QTest::addColumn<int>("bad_slot");
        QTest::addColumn<QString>("reason");
        QTest::newRow("out-of-spec M") << "--imu-misalign=1:4" << 1 << "out of spec: misalignment";
        QTest::newRow("unit unplugged mid-run") << "--imu-unplug=2:14" << 2 << "vanished";
    }
    void outOfSpecAndUnplug_failThoseUnitsOnly()
    {
        QFETCH(QString, sim_arg);
        QFETCH(int, bad_slot);
        QFETCH(QString, reason);
        const CliRun r = runCli({"run", "--simulate", "--seed", "5", "--profile", "short", "--units", "B1,B2,B3",
                                 "--db", db(), "--json", "--sim-arg=" + sim_arg, kSimRate},
                                180000);
        QVERIFY2(r.exit_code == 1, qPrintable(r.err + r.out.right(1500)));
        const QJsonObject result = resultEvent(r.out);
        QCOMPARE(result.value("status").toString(), QStringLiteral("failed"));
        QVERIFY(result.value("table_stopped").toBool());
        const QJsonArray units = result.value("units").toArray();
        for (int k = 0; k < 3; ++k) {
            const QJsonObject u = units[k].toObject();
            if (k == bad_slot) {
                QCOMPARE(u.value("verdict").toString(), QStringLiteral("fail"));
                const QString reasons = QJsonDocument(u.value("reasons").toArray()).toJson();
                QVERIFY2(reasons.contains(reason), qPrintable(reasons));
            } else {
                QCOMPARE(u.value("verdict").toString(), QStringLiteral("pass"));
            }
        }
        QCOMPARE(runStatusInDb(db(), result.value("run_uuid").toString()), QStringLiteral("failed"));
    }

    void tableFaults_abortWithTheTableStopped_data()
    {
        QTest::addColumn<QString>("sim_arg");
        QTest::addColumn<QString>("code");
        QTest::addColumn<QString>("message");
        QTest::newRow("drive fault mid-run") << "--drive-fault-after-s=8" << "table_fault" << "drive fault code 3";
        QTest::newRow("e-stop mid-run") << "--estop-after-s=8" << "estop" << "emergency stop active";
    }
    void tableFaults_abortWithTheTableStopped()
    {
        QFETCH(QString, sim_arg);
        QFETCH(QString, code);
        QFETCH(QString, message);
        const CliRun r = runCli({"run", "--simulate", "--profile", "short", "--units", "C1,C2", "--db", db(), "--json",
                                 "--sim-arg=" + sim_arg, kSimRate},
                                120000);
        QCOMPARE(r.exit_code, 3);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
        QCOMPARE(r.err.count(QLatin1Char('\n')), 1);
        const QJsonObject result = resultEvent(r.out);
        QCOMPARE(result.value("status").toString(), QStringLiteral("aborted"));
        QCOMPARE(result.value("failure_codes").toArray().first().toString(), code);
        QVERIFY(result.value("table_stopped").toBool());
        QCOMPARE(runStatusInDb(db(), result.value("run_uuid").toString()), QStringLiteral("aborted"));
        QVERIFY(r.out.contains(QStringLiteral("\"state\":\"safe stop\"")));
    }

    void slowEnablingDriveKeepingItsSetpoint_runPasses()
    {
        // The drive reports enabled 1.5 s after the enable (a preflight that sampled
        // once faulted "the servo did not enable") and resumes its set point once
        // enabled (the station zeroes it first).
        const CliRun r = runCli({"run", "--simulate", "--seed", "7", "--profile", "short", "--units", "E1", "--db", db(), "--json",
                                 "--sim-arg=--enable-delay-ms=1500", "--sim-arg=--keep-setpoint", kSimRate},
                                240000);
        QVERIFY2(r.exit_code == 0, qPrintable(r.err + r.out.right(1500)));
        const QJsonObject result = resultEvent(r.out);
        QCOMPARE(result.value("status").toString(), QStringLiteral("passed"));
        QVERIFY(result.value("table_stopped").toBool());
        QVERIFY(!r.out.contains(QStringLiteral("did not enable")));
    }
    void sigterm_abortsRecordsAndStopsTheSimulator()
    {
        QProcess p;
        p.start(QStringLiteral(IMUALIGN_CLI), {"run", "--simulate", "--profile", "short", "--units", "D1", "--db", db(), "--json", kSimRate});
        QVERIFY(p.waitForStarted());
        // Wait (on the event stream, with a deadline) for the rotation windows to begin.
        QByteArray out;
        QDeadlineTimer deadline(60000);
        while (!out.contains("\"window\":3") && !deadline.hasExpired()) {
            p.waitForReadyRead(1000);
            out += p.readAllStandardOutput();
        }
        QVERIFY2(out.contains("\"window\":3"), out.constData());
        const qint64 cli_pid = p.processId();
        QProcess pg;
        pg.start(QStringLiteral("pgrep"), {"-P", QString::number(cli_pid), "imualign-sim"});
        QVERIFY(pg.waitForFinished());
        const qint64 sim_pid = pg.readAllStandardOutput().trimmed().toLongLong();
        QVERIFY(sim_pid > 0);
        ::kill(pid_t(cli_pid), SIGTERM);
        QVERIFY(p.waitForFinished(20000));
        out += p.readAllStandardOutput();
        const QString err = QString::fromUtf8(p.readAllStandardError());
        QCOMPARE(p.exitCode(), 3);
        QVERIFY2(err.contains(QStringLiteral("terminated (SIGTERM)")), qPrintable(err));
        const QJsonObject result = resultEvent(QString::fromUtf8(out));
        QCOMPARE(result.value("status").toString(), QStringLiteral("aborted"));
        QVERIFY(result.value("table_stopped").toBool());
        QCOMPARE(runStatusInDb(db(), result.value("run_uuid").toString()), QStringLiteral("aborted"));
        // The simulator child is gone: run stopped it before exiting.
        QVERIFY(::kill(pid_t(sim_pid), 0) != 0 && errno == ESRCH);
    }

    void badInput_exit2NamingTheProblem_nothingWritten_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        QTest::newRow("no units") << QStringList{"run", "--simulate"} << "--units";
        QTest::newRow("duplicate serial") << QStringList{"run", "--simulate", "--units", "X1,X1"} << "given twice";
        // One unit however its label was typed (issue 16): imu0009 is IMU0009.
        QTest::newRow("duplicate serial in another case") << QStringList{"run", "--simulate", "--units", "IMU0009,imu0009"}
                                                          << "'imu0009' is given twice (slot 1 and slot 2; serials are compared without case)";
        QTest::newRow("bad serial") << QStringList{"run", "--simulate", "--units", "bad serial"} << "does not match";
        QTest::newRow("too many units") << QStringList{"run", "--simulate", "--units", "a,b,c,d,e"} << "has 4 slots";
        QTest::newRow("unknown profile") << QStringList{"run", "--simulate", "--units", "a", "--profile", "nope"} << "neither a file";
        QTest::newRow("seed without simulate") << QStringList{"run", "--units", "a", "--seed", "3"} << "need --simulate";
        QTest::newRow("bad seed") << QStringList{"run", "--simulate", "--units", "a", "--seed", "x"} << "--seed";
        // The id rule at the door (issue 17): before the simulator or the database opens.
        QTest::newRow("operator 300 characters") << QStringList{"run", "--simulate", "--units", "a", "--operator", QString(300, 'o')}
                                                 << "--operator 'oooo";
        QTest::newRow("operator with newline and ESC") << QStringList{"run", "--simulate", "--units", "a", "--operator", "eve\n\x1b[2J"}
                                                       << "--operator 'eve\\x0A\\x1B[2J': holds a control character";
        QTest::newRow("serial with newline") << QStringList{"run", "--simulate", "--units", "SN1\nSN2"} << "control character";
        QTest::newRow("repeated simulator fault") << QStringList{"run", "--simulate", "--units", "a", "--sim-arg=--imu-stop=0:5",
                                                                 "--sim-arg=--imu-stop=0:9"}
                                                  << "--imu-stop is given 2 times";
    }
    void badInput_exit2NamingTheProblem_nothingWritten()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        const QString fresh = tmp_.filePath(QStringLiteral("never.sqlite"));
        const CliRun r = runCli(args + QStringList{"--db", fresh});
        QCOMPARE(r.exit_code, 2);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
        QCOMPARE(r.err.count(QLatin1Char('\n')), 1);
        QVERIFY(r.out.isEmpty());
        QVERIFY(!QFile::exists(fresh));
    }

    void badProfile_exit2NamingTheKey_data()
    {
        QTest::addColumn<QString>("edit_from");
        QTest::addColumn<QString>("edit_to");
        QTest::addColumn<QString>("message");
        QTest::newRow("unknown key") << "\"order\": \"+-\"}" << "\"order\": \"+-\", \"rats\": 1}" << "steps[1].rats: unknown key";
        QTest::newRow("rate beyond table") << "\"rates_dps\": [90]" << "\"rates_dps\": [400]" << "steps[0].rates_dps[0]: 400 deg/s is beyond the table's 300";
        QTest::newRow("settle shorter than ramp") << "\"timeout_s\": 3" << "\"timeout_s\": 0.5" << "motion.settle.timeout_s: 0.5 s is shorter than the ramp";
        QTest::newRow("bad axis") << "\"axis\": \"+y\"" << "\"axis\": \"+w\"" << "axis: '+w' is not";
    }
    void badProfile_exit2NamingTheKey()
    {
        QFETCH(QString, edit_from);
        QFETCH(QString, edit_to);
        QFETCH(QString, message);
        QFile src(QStringLiteral(IMUALIGN_PROFILES "/short.json"));
        QVERIFY(src.open(QIODevice::ReadOnly));
        QString text = QString::fromUtf8(src.readAll());
        QVERIFY(text.contains(edit_from));
        text.replace(text.indexOf(edit_from), edit_from.size(), edit_to);
        const QString path = tmp_.filePath(QStringLiteral("edited.json"));
        QFile out(path);
        QVERIFY(out.open(QIODevice::WriteOnly | QIODevice::Truncate));
        out.write(text.toUtf8());
        out.close();
        const CliRun r = runCli({"run", "--simulate", "--units", "P1", "--profile", path, "--db", tmp_.filePath("never2.sqlite")});
        QCOMPARE(r.exit_code, 2);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
        QVERIFY(!QFile::exists(tmp_.filePath("never2.sqlite")));
    }
};

QTEST_GUILESS_MAIN(TstCliRun)
#include "tst_cli_run.moc"
