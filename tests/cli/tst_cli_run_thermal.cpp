// `imualign run` with a thermal profile (issue 21), the real executables: a
// station without a chamber and a set point beyond the station's chamber are
// refused before anything opens (exit 2, the message naming the station and
// the key); on the simulated thermal station imualign-sim serves the chamber
// and the session connects and identifies it before the run starts (then a
// SIGTERM aborts the run). Over the real transports (Modbus TCP for the table
// and the chamber, the IMUs on ptys), with the short test profile
// tests/cli/data/thermal-short.json: a three-set-point run passes, every unit
// judged and its model stored, the chamber and the table safe at the end; and
// a chamber alarm mid-run (imualign-sim --chamber-alarm-at) aborts it like an
// e-stop, the simulator's table and chamber read back afterwards by pymodbus.
#include "cli_runner.h"

#include "imualign/devices/modbus_link.h"
#include "imualign/devices/sim_registers.h"

#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QRegularExpression>
#include <QDir>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QSqlRecord>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <optional>

using namespace imualign::test;

namespace {

const QString kSimStation = QStringLiteral(IMUALIGN_SOURCE_DIR "/resources/stations/sim.json");
const QString kThermalStation = QStringLiteral(IMUALIGN_SOURCE_DIR "/resources/stations/sim-thermal.json");

const QString kThermalProfile = QStringLiteral(IMUALIGN_SOURCE_DIR "/resources/profiles/thermal.json");
const QString kShortProfile = QStringLiteral(IMUALIGN_SOURCE_DIR "/tests/cli/data/thermal-short.json");
// A 5 s controller watchdog, as tst_cli_run_two_axis: the heartbeat is not
// under test here (tst_cli_table), and a simulator starved on a loaded 2-core
// machine would count a late beat as silence.
const QString kWatchdog = QStringLiteral("--sim-arg=--watchdog-ms=5000");
// The simulated chamber's time scale of the real-transport runs: the test
// profile's soak rule (stable 60 s, 0.1 C/min over 120 s) and the units'
// 600 s time constants take about a second per set point on the clock.
constexpr int kTimeScale = 1200;

QString editedThermalProfile(const QString &dir, const QString &from, const QString &to, const QString &source = kThermalProfile)
{
    QFile in(source);
    if (!in.open(QIODevice::ReadOnly))
        return {};
    QString text = QString::fromUtf8(in.readAll());
    if (!text.contains(from))
        return {};
    text.replace(from, to);
    const QString path = QDir(dir).filePath(QStringLiteral("thermal-edited.json"));
    QFile out(path);
    if (!out.open(QIODevice::WriteOnly) || out.write(text.toUtf8()) < 0)
        return {};
    return path;
}


std::vector<QJsonObject> events(const QString &out)
{
    std::vector<QJsonObject> v;
    for (const QString &line : out.split(QLatin1Char('\n'), Qt::SkipEmptyParts))
        v.push_back(QJsonDocument::fromJson(line.toUtf8()).object());
    return v;
}

// The rows of one query on the run's database (SQLite, a read-only connection
// of its own), each as its values' text joined by '|'.
QStringList sqlRows(const QString &path, const QString &sql)
{
    static int connections = 0;
    const QString name = QStringLiteral("tst_cli_run_thermal_%1").arg(++connections);
    QStringList rows;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
        db.setDatabaseName(path);
        db.setConnectOptions(QStringLiteral("QSQLITE_OPEN_READONLY"));
        if (db.open()) {
            QSqlQuery q(db);
            if (q.exec(sql))
                while (q.next()) {
                    QStringList r;
                    for (int i = 0; i < q.record().count(); ++i)
                        r << q.value(i).toString();
                    rows << r.join(QLatin1Char('|'));
                }
            else
                rows << QStringLiteral("query failed: ") + sql;
        }
    }
    QSqlDatabase::removeDatabase(name);
    return rows;
}
qlonglong sqlCount(const QString &path, const QString &sql)
{
    const QStringList r = sqlRows(path, sql);
    bool ok = false;
    const qlonglong n = r.size() == 1 ? r[0].toLongLong(&ok) : -1;
    return ok ? n : -1;
}

// pymodbus (tests/devices/modbus_peer.py, decoding by the map file's own
// description, no imualign code) reads `functions` of the server on `port`.
// Sets `skipped` when /usr/bin/python3 has no pymodbus, `error` on a failure.
struct PeerRead {
    QJsonObject values;
    QString error;
    bool skipped = false;
    double value(const char *f) const { return values.value(QLatin1String(f)).toObject().value(QStringLiteral("value")).toDouble(NAN); }
    int raw(const char *f) const { return values.value(QLatin1String(f)).toObject().value(QStringLiteral("raw")).toArray().at(0).toInt(-1); }
};
PeerRead peerRead(int port, const QString &map, const QStringList &functions)
{
    const QJsonObject cfg{{"transport", "tcp"}, {"host", "127.0.0.1"}, {"port", port}, {"map", map}, {"read", QJsonArray::fromStringList(functions)}};
    QProcess py;
    py.start(QStringLiteral("/usr/bin/python3"), {QStringLiteral(IMUALIGN_SOURCE_DIR "/tests/devices/modbus_peer.py"),
                                                  QString::fromUtf8(QJsonDocument(cfg).toJson(QJsonDocument::Compact))});
    PeerRead r;
    if (!py.waitForStarted(5000) || !py.waitForFinished(20000)) {
        r.error = QStringLiteral("modbus_peer.py did not run");
        return r;
    }
    const QByteArray err = py.readAllStandardError();
    r.skipped = err.contains("No module named 'pymodbus'");
    if (py.exitCode() != 0)
        r.error = QString::fromUtf8(err);
    r.values = QJsonDocument::fromJson(py.readAllStandardOutput()).object();
    return r;
}

// imualign-sim started by the test (not by `run --simulate`, which stops it
// on the way out): the table, the chamber and the IMUs outlive the run, so
// their state after it can be read back.
struct ThermalSim {
    QProcess proc;
    int table_port = 0, chamber_port = 0;
    QStringList imus;

    bool start(const QString &dir, int units, const QStringList &extra)
    {
        proc.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        proc.start(QStringLiteral(IMUALIGN_SIM), QStringList{"--modbus-tcp", "127.0.0.1:0", "--imu-ports", dir, "--units", QString::number(units),
                                                             "--imu-seed", "7", "--seed", "7", "--watchdog-ms", "5000", "--imu-rate-hz", "820",
                                                             "--chamber-tcp", "127.0.0.1:0"} + extra);
        const QRegularExpression table(QStringLiteral("^listening on 127\\.0\\.0\\.1:(\\d+)$"));
        const QRegularExpression chamber(QStringLiteral("^chamber listening on 127\\.0\\.0\\.1:(\\d+) "));
        QElapsedTimer t;
        t.start();
        while ((table_port == 0 || chamber_port == 0 || imus.size() < units) && t.elapsed() < 15000) {
            if (!proc.canReadLine() && !proc.waitForReadyRead(500))
                continue;
            const QString line = QString::fromUtf8(proc.readLine()).trimmed();
            if (const auto m = table.match(line); m.hasMatch())
                table_port = m.captured(1).toInt();
            else if (const auto m2 = chamber.match(line); m2.hasMatch())
                chamber_port = m2.captured(1).toInt();
            else if (line.startsWith(QLatin1String("imu ")))
                imus << line.section(QLatin1String(" on "), 1);
        }
        return table_port > 0 && chamber_port > 0 && imus.size() == units;
    }
    ~ThermalSim()
    {
        proc.terminate();
        if (!proc.waitForFinished(5000))
            proc.kill();
        proc.waitForFinished(2000);
    }
    // The operator turns the fixture (the simulator's mount register).
    bool mount(const QString &axis) const
    {
        imualign::devices::ModbusSettings s;
        s.port = table_port;
        imualign::devices::ModbusLink link(s);
        return link.open() &&
               link.write(imualign::devices::RegisterKind::Holding, imualign::devices::sim::kSimMount,
                          {imualign::devices::sim::mountCode(axis.toStdString())}, "sim_mount");
    }
};

// sim-thermal.json pointed at the test's simulator: its table and chamber
// ports, its IMUs (820 Hz binary frames); no sim_time_scale (not simulating).
QString writeStation(const QString &dir, const ThermalSim &sim)
{
    QFile in(kThermalStation);
    if (!in.open(QIODevice::ReadOnly))
        return {};
    QJsonObject st = QJsonDocument::fromJson(in.readAll()).object();
    QJsonObject table = st.value("table").toObject();
    table["tcp"] = QJsonObject{{"host", "127.0.0.1"}, {"port", sim.table_port}, {"unit_id", 1}};
    table["register_map"] = QStringLiteral(IMUALIGN_SOURCE_DIR "/resources/maps/imualign-sim.json");
    st["table"] = table;
    QJsonObject chamber = st.value("chamber").toObject();
    chamber["tcp"] = QJsonObject{{"host", "127.0.0.1"}, {"port", sim.chamber_port}, {"unit_id", 1}};
    chamber["register_map"] = QStringLiteral(IMUALIGN_SOURCE_DIR "/resources/maps/imualign-sim-chamber.json");
    chamber.remove("sim_time_scale");
    chamber.remove("comment");
    st["chamber"] = chamber;
    QJsonArray slot_list;
    for (const QString &p : sim.imus)
        slot_list.append(QJsonObject{{"port", p}, {"decoder", "binary"}, {"rate_hz", 820}});
    st["fixture"] = QJsonObject{{"id", "fx-thermal-test"}, {"slots", slot_list}};
    const QString path = QDir(dir).filePath(QStringLiteral("station.json"));
    QFile out(path);
    if (!out.open(QIODevice::WriteOnly) || out.write(QJsonDocument(st).toJson()) < 0)
        return {};
    return path;
}


}  // namespace

class TstCliRunThermal : public QObject {
    Q_OBJECT
private slots:
    void thermalProfileOnAStationWithoutChamber_exit2NamingTheStation()
    {
        QTemporaryDir tmp;
        const QString db = tmp.filePath(QStringLiteral("r.db"));
        const CliRun r = runCli({"run", "--simulate", "--station", kSimStation, "--profile", "thermal", "--units", "A,B", "--db", db});
        QCOMPARE(r.exit_code, 2);
        QVERIFY2(r.err.startsWith("imualign run: --profile: 'thermal' cannot run on station 'simulated station (imualign-sim on localhost)': "
                                  "thermal: a thermal profile needs a temperature chamber, and this station has none"),
                 qPrintable(r.err));
        QVERIFY(r.out.isEmpty());
        QVERIFY(!QFileInfo::exists(db));  // nothing opened
    }

    void chamberBeyondTheStationsLimits_exit2NamingTheKey_data()
    {
        QTest::addColumn<QString>("from");
        QTest::addColumn<QString>("to");
        QTest::addColumn<QString>("problem");
        QTest::newRow("set point") << R"({"set_point_c": 85})" << R"({"set_point_c": 120})"
                                   << "thermal.set_points[4].set_point_c: 120 C is outside the chamber's set-point range -40 C .. 85 C";
        QTest::newRow("ramp") << R"("ramp_c_per_min": 3)" << R"("ramp_c_per_min": 10)"
                              << "thermal.ramp_c_per_min: 10 C/min is beyond the chamber's 5 C/min";
    }
    void chamberBeyondTheStationsLimits_exit2NamingTheKey()
    {
        QFETCH(QString, from);
        QFETCH(QString, to);
        QFETCH(QString, problem);
        QTemporaryDir tmp;
        const QString profile = editedThermalProfile(tmp.path(), from, to);
        QVERIFY(!profile.isEmpty());
        const QString db = tmp.filePath(QStringLiteral("r.db"));
        const CliRun r = runCli({"run", "--simulate", "--station", kThermalStation, "--profile", profile, "--units", "A,B", "--db", db});
        QCOMPARE(r.exit_code, 2);
        QVERIFY2(r.err.contains("cannot run on station 'simulated thermal station (imualign-sim with a chamber on localhost)': " + problem),
                 qPrintable(r.err));
        QVERIFY(!QFileInfo::exists(db));
    }

    void simulatedThermalStation_servesTheChamberAndTheSessionIdentifiesIt_data()
    {
        QTest::addColumn<QStringList>("sim_args");
        QTest::addColumn<double>("time_scale");
        QTest::newRow("the station's time scale") << QStringList{} << 60.0;
        QTest::newRow("the caller's") << QStringList{QStringLiteral("--sim-arg=--chamber-time-scale=120")} << 120.0;
    }
    void simulatedThermalStation_servesTheChamberAndTheSessionIdentifiesIt()
    {
        QFETCH(QStringList, sim_args);
        QFETCH(double, time_scale);
        QTemporaryDir tmp;
        const QString truth_path = tmp.filePath(QStringLiteral("truth.json"));
        QProcess p;
        p.start(QStringLiteral(IMUALIGN_CLI), QStringList{"run", "--simulate", "--seed", "5", "--station", kThermalStation, "--profile", "thermal",
                                                          "--units", "A,B", "--db", tmp.filePath("r.db"), simRateArg(), "--sim-truth", truth_path} +
                                                  sim_args);
        QVERIFY(p.waitForStarted(5000));
        // The banner comes once the session is open: store, simulator, table, chamber (connected, identified), readers.
        QString banner;
        while (banner.isEmpty() && p.waitForReadyRead(20000))
            while (p.canReadLine())
                if (const QString line = QString::fromUtf8(p.readLine()).trimmed(); line.startsWith("imualign run: 2 units"))
                    banner = line;
        QVERIFY2(!banner.isEmpty(), qPrintable(QString::fromUtf8(p.readAllStandardError())));
        const QRegularExpressionMatch m =
            QRegularExpression(QStringLiteral(", chamber 'imualign-sim chamber controller \\(model \\d+\\)' on 127\\.0\\.0\\.1:(\\d+)$")).match(banner);
        QVERIFY2(m.hasMatch(), qPrintable(banner));
        QVERIFY(m.captured(1).toInt() > 0);
        QVERIFY2(banner.contains("profile 'thermal' 1.0.0, station 'sim-thermal-01'"), qPrintable(banner));
        ::kill(pid_t(p.processId()), SIGTERM);
        QVERIFY(p.waitForFinished(30000));
        QCOMPARE(p.exitCode(), 3);  // aborted: the table stopped (and, with the engine's thermal phase, the chamber safe)
        // The simulator ran its IMUs in the chamber, with the realistic thermal spreads drawn.
        QFile tf(truth_path);
        QVERIFY(tf.open(QIODevice::ReadOnly));
        const QJsonObject truth = QJsonDocument::fromJson(tf.readAll()).object();
        QCOMPARE(truth.value("temperature_source").toString(), QStringLiteral("chamber"));
        QCOMPARE(truth.value("chamber").toObject().value("time_scale").toDouble(), time_scale);
        const QJsonArray units = truth.value("units").toArray();
        QCOMPARE(units.size(), 2);
        QCOMPARE(units[0].toObject().value("serial").toString(), QStringLiteral("A"));
        for (const char *key : {"M_per_c", "M_per_c2"}) {
            double largest = 0;
            for (const QJsonValue &row : units[1].toObject().value(key).toArray())
                for (const QJsonValue &x : row.toArray())
                    largest = std::max(largest, std::abs(x.toDouble()));
            QVERIFY2(largest > 0 && largest <= (QByteArray(key) == "M_per_c" ? 5e-5 : 2e-7), key);
        }
        QCOMPARE(units[1].toObject().value("bias_per_c").toArray().size(), 3);
        QCOMPARE(units[1].toObject().value("bias_per_c2").toArray().size(), 3);
    }

    // The simulated thermal station over its real transports (imualign run
    // --simulate: imualign-sim's table and chamber on Modbus TCP, its IMUs on
    // ptys), three set points of the short test profile at x1200: every unit
    // passes at every set point, its first-order model is stored, the table
    // stopped and the chamber sent to its safe set point at the end.
    void threeSetPoints_overRealTransports_everyUnitPassesModelsStoredEndSafe()
    {
        QTemporaryDir tmp;
        const QString db = tmp.filePath(QStringLiteral("r.db"));
        QElapsedTimer took;
        took.start();
        const CliRun r = runCli({"run", "--simulate", "--seed", "5", "--station", kThermalStation, "--profile", kShortProfile, "--units", "A,B",
                                 "--db", db, "--json", simRateArg(), kWatchdog, QStringLiteral("--sim-arg=--chamber-time-scale=%1").arg(kTimeScale)},
                                120000);
        qInfo("the three-set-point run took %.1f s", double(took.elapsed()) / 1000);
        const auto ev = events(r.out);
        QVERIFY2(r.exit_code == 0 && !ev.empty(), qPrintable(r.err + r.out.right(3000)));
        // Soaked at each set point in the profile's order.
        std::vector<double> soaked;
        for (const QJsonObject &e : ev)
            if (e.value("event").toString() == QLatin1String("soak") &&
                (soaked.empty() || soaked.back() != e.value("set_point_c").toDouble()))
                soaked.push_back(e.value("set_point_c").toDouble());
        QCOMPARE(soaked, (std::vector<double>{22, 25, 28}));
        const QJsonObject result = ev.back();
        QCOMPARE(result.value("event").toString(), QStringLiteral("result"));
        QCOMPARE(result.value("status").toString(), QStringLiteral("passed"));
        QVERIFY(result.value("table_stopped").toBool());
        QVERIFY2(result.value("chamber_safe").toBool(), qPrintable(result.value("chamber_error").toString()));
        const QJsonArray units = result.value("units").toArray();
        QCOMPARE(units.size(), 2);
        for (const QJsonValue &u : units)
            QVERIFY2(u.toObject().value("verdict").toString() == QLatin1String("pass"), qPrintable(QJsonDocument(u.toObject()).toJson()));
        // The database: the run passed, both units with a verdict, the three
        // set points, an estimate per unit and set point, one order-1 model
        // per unit with its 12 fitted quantities (slope, no curvature).
        QCOMPARE(sqlRows(db, "SELECT status, failure_codes FROM runs"), QStringList{"passed|"});
        QCOMPARE(sqlCount(db, "SELECT COUNT(*) FROM run_units WHERE verdict = 'pass'"), 2);
        QCOMPARE(sqlRows(db, "SELECT set_point_c, held_out FROM thermal_steps ORDER BY step_index"),
                 (QStringList{"22|0", "25|0", "28|0"}));
        QCOMPARE(sqlCount(db, "SELECT COUNT(*) FROM thermal_steps WHERE soak_s > 0 AND measure_s > 0 AND abs(chamber_c - set_point_c) <= 0.5"), 3);
        QCOMPARE(sqlCount(db, "SELECT COUNT(*) FROM thermal_points WHERE has_estimate = 1 AND sensor_flagged = 0 AND m11 IS NOT NULL "
                              "AND abs(temperature_c - chamber_c) <= 2"), 6);
        QCOMPARE(sqlRows(db, "SELECT slot, model_order, model_problem, t_min_c < t_max_c FROM thermal_models ORDER BY slot"),
                 (QStringList{"0|1||1", "1|1||1"}));
        QCOMPARE(sqlCount(db, "SELECT COUNT(*) FROM thermal_fits WHERE coef_1 IS NOT NULL AND coef_2 IS NULL AND dof = 1"), 24);
    }

    // A chamber alarm mid-run (imualign-sim --chamber-alarm-at: 4200 chamber
    // seconds after the first set point, 3.5 s on the clock at x1200, after
    // its soak (about 1.5 s) and static capture (1 s): while the table turns
    // through the first set point's rate steps) aborts the run like an
    // e-stop: exit 3, failure code chamber_alarm, no unit passes, the run and
    // its units recorded as aborted and errors; read back afterwards by
    // pymodbus, the simulator's table is stopped (stop command, servo off, at
    // rest) and the chamber holds the safe set point (23.0 C, its alarm latched).
    // The simulator is the test's (a station file pointing at it), so it is
    // there to be read after the run; the soak rule is in station time.
    void chamberAlarmMidRun_abortsLikeAnEStop_tableStoppedChamberSafe()
    {
        QTemporaryDir tmp;
        ThermalSim sim;
        QVERIFY(sim.start(tmp.path(), 2, {"--chamber-time-scale", QString::number(kTimeScale), "--chamber-alarm-at", "4200"}));
        const QString station = writeStation(tmp.path(), sim);
        const QString profile = editedThermalProfile(tmp.path(), R"("unit_rate_limit_c_per_min": 0.1, "rate_window_s": 120, "stable_for_s": 60, "timeout_s": 7200)",
                                                     R"("unit_rate_limit_c_per_min": 100, "rate_window_s": 1, "stable_for_s": 0.5, "timeout_s": 60)", kShortProfile);
        QVERIFY(!station.isEmpty() && !profile.isEmpty());
        const QString db = tmp.filePath(QStringLiteral("r.db"));
        QElapsedTimer took;
        took.start();
        EventStream run;
        run.start({"run", "--station", station, "--profile", profile, "--units", "T1,T2", "--json", "--db", db});
        int prompts = 0;
        std::optional<QJsonObject> e;
        while ((e = run.next(30000)) && e->value("event").toString() != QLatin1String("result"))
            if (e->value("event").toString() == QLatin1String("prompt")) {  // the operator remounts and continues
                ++prompts;
                QVERIFY(sim.mount(e->value("fixture_axis_up").toString()));
                run.proc.write("\n");
            }
        const int rc = run.finish(30000);
        qInfo("the aborted run took %.1f s, %d prompts", double(took.elapsed()) / 1000, prompts);
        QVERIFY2(e, qPrintable(run.err));
        const QJsonObject result = *e;
        const QString message = result.value("message").toString();
        qInfo("aborted with: %s", qPrintable(message));
        QCOMPARE(rc, 3);
        QCOMPARE(result.value("status").toString(), QStringLiteral("aborted"));
        QCOMPARE(result.value("failure_codes").toArray(), QJsonArray{QStringLiteral("chamber_alarm")});
        QVERIFY2(message.contains(QStringLiteral("chamber alarm code 3")), qPrintable(message));
        QVERIFY(result.value("table_stopped").toBool());
        QVERIFY2(result.value("chamber_safe").toBool(), qPrintable(result.value("chamber_error").toString()));
        // Mid-run: the first set point was commanded and soaked before the alarm.
        QVERIFY(std::any_of(run.events.begin(), run.events.end(), [](const QJsonObject &o) { return o.value("event").toString() == QLatin1String("soak"); }));
        const QJsonArray units = result.value("units").toArray();
        QCOMPARE(units.size(), 2);
        for (const QJsonValue &u : units)
            QVERIFY(u.toObject().value("verdict").toString() != QLatin1String("pass"));
        // The simulator's hardware after the run, by an independent peer.
        const PeerRead table = peerRead(sim.table_port, QStringLiteral(IMUALIGN_SOURCE_DIR "/resources/maps/imualign-sim.json"),
                                        {"command", "servo_enable", "measured_rate", "status"});
        if (table.skipped)
            QSKIP("pymodbus not available (/usr/bin/python3 with python3-pymodbus; scripts/setup installs it)");
        QVERIFY2(table.error.isEmpty(), qPrintable(table.error));
        QCOMPARE(table.raw("command"), 3);  // the map's "stop"
        QCOMPARE(table.raw("servo_enable"), 0);  // disable_on_stop
        QVERIFY2(std::abs(table.value("measured_rate")) < 0.01, qPrintable(QString::number(table.value("measured_rate"))));
        QCOMPARE(table.raw("status") & 0b11, 0);  // neither enabled nor in motion
        const PeerRead chamber = peerRead(sim.chamber_port, QStringLiteral(IMUALIGN_SOURCE_DIR "/resources/maps/imualign-sim-chamber.json"),
                                          {"set_point", "run", "status", "alarm_code"});
        QVERIFY2(chamber.error.isEmpty(), qPrintable(chamber.error));
        QCOMPARE(chamber.raw("set_point"), 230);  // 23.0 C, one decimal
        QCOMPARE(chamber.raw("alarm_code"), 3);
        QCOMPARE(chamber.raw("status") & 0b11, 0b10);  // alarm latched, not running
        // Nothing half-written: the run finished as aborted, its units as errors, no model.
        QCOMPARE(sqlRows(db, "SELECT status, failure_codes FROM runs"), QStringList{"aborted|chamber_alarm"});
        QCOMPARE(sqlCount(db, "SELECT COUNT(*) FROM run_units WHERE verdict = 'error'"), 2);
        QCOMPARE(sqlCount(db, "SELECT COUNT(*) FROM thermal_models"), 0);
        QCOMPARE(sqlCount(db, "SELECT COUNT(*) FROM thermal_fits"), 0);
        const CliRun check = runCli({"db", "check", "--db", db});
        QVERIFY2(check.exit_code == 0, qPrintable(check.out + check.err));
    }
};

QTEST_GUILESS_MAIN(TstCliRunThermal)
#include "tst_cli_run_thermal.moc"
