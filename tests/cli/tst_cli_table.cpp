// imualign table, run as a child process against the simulator (in-process,
// Modbus TCP on loopback): exit codes, messages, stop on SIGTERM, and the
// controller's watchdog when the client is killed mid-rotation.
#include "imualign/devices/sim_controller.h"

#include <QElapsedTimer>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <csignal>

using namespace imualign;
using namespace imualign::devices;
using namespace std::chrono_literals;

namespace {

SimOptions simOptions()
{
    SimOptions o;
    o.tick_hz = 2000;
    o.model.watchdog_timeout_s = 0.3;
    o.model.axis.settle_time_s = 0.05;
    o.model.axis.max_accel_dps2 = 2000;
    return o;
}

}  // namespace

class TstCliTable : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString station_;

    QStringList args(const SimController &sim, QStringList rest) const
    {
        return QStringList{QStringLiteral("table"), QStringLiteral("--station"), station_, QStringLiteral("--tcp"),
                           QStringLiteral("127.0.0.1:%1").arg(sim.port())} + rest;
    }
    struct Run {
        int code;
        QString out, err;
    };
    Run run(const QStringList &a)
    {
        QProcess p;
        p.start(QStringLiteral(IMUALIGN_CLI), a);
        if (!p.waitForFinished(20000))
            return {-1, {}, QStringLiteral("timed out")};
        return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
    }
    static bool stopped(const SimController &sim, std::chrono::milliseconds within)
    {
        return sim.waitUntil([](const TableModel &m) { return m.axis(0).rate_dps == 0.0 && m.axis(0).mode == AxisMode::Idle; }, within);
    }

private slots:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        station_ = dir_.filePath(QStringLiteral("station.json"));
        const QJsonObject s{
            {QStringLiteral("version"), 1},
            {QStringLiteral("table"),
             QJsonObject{{QStringLiteral("transport"), QStringLiteral("tcp")},
                         {QStringLiteral("tcp"), QJsonObject{{QStringLiteral("host"), QStringLiteral("127.0.0.1")}, {QStringLiteral("port"), 1}}},
                         {QStringLiteral("register_map"), QStringLiteral("builtin")},
                         {QStringLiteral("response_timeout_ms"), 100},
                         {QStringLiteral("retries"), 1},
                         {QStringLiteral("heartbeat_period_ms"), 50}}},
            {QStringLiteral("limits"), QJsonObject{{QStringLiteral("max_rate_dps"), 300}, {QStringLiteral("max_accel_dps2"), 1000},
                                                   {QStringLiteral("imu_range_dps"), 450}}}};
        QFile f(station_);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QJsonDocument(s).toJson());
    }
    void status_printsStateAndExitsZero()
    {
        SimController sim(simOptions());
        QVERIFY(sim.start().ok());
        const Run r = run(args(sim, {QStringLiteral("status")}));
        QCOMPARE(r.code, 0);
        QCOMPARE(r.out, QStringLiteral("axis 0: rate 0.0000 deg/s  position 0.0000 deg  disabled  fault code 0\n"));
    }
    void beyondLimits_exitsTwoAndSendsNothing()
    {
        SimController sim(simOptions());
        QVERIFY(sim.start().ok());
        const Run r = run(args(sim, {QStringLiteral("rate"), QStringLiteral("-301")}));
        QCOMPARE(r.code, 2);
        QCOMPARE(r.err, QStringLiteral("imualign table: rate -301 deg/s exceeds the table limit max_rate_dps 300 (station limits)\n"));
        QCOMPARE(sim.requests(), std::uint64_t(0));
        QVERIFY(r.out.isEmpty());
    }
    void noController_exitsThree()
    {
        const Run r = run({QStringLiteral("table"), QStringLiteral("--station"), station_, QStringLiteral("status")});
        QCOMPARE(r.code, 3);
        QCOMPARE(r.err, QStringLiteral("imualign table: cannot connect to the table controller (tcp 127.0.0.1:1 unit 1: Connection refused)\n"));
    }
    void badStation_exitsTwoNamingTheKey()
    {
        const QString bad = dir_.filePath(QStringLiteral("bad.json"));
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"version": 1, "table": {"transport": "tcp", "tcp": {"host": "h", "port": 2}, "register_map": "builtin", "speed": 3}, "limits": {}})");
        f.close();
        const Run r = run({QStringLiteral("table"), QStringLiteral("--station"), bad, QStringLiteral("status")});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(QStringLiteral("unknown key 'table.speed'")), qPrintable(r.err));
    }
    void rateWhileDisabled_exitsTwoAndSendsNoCommand()
    {
        SimController sim(simOptions());
        QVERIFY(sim.start().ok());
        const Run r = run(args(sim, {QStringLiteral("rate"), QStringLiteral("20")}));
        QCOMPARE(r.code, 2);
        QCOMPARE(r.err, QStringLiteral("imualign table: the servo on axis 0 is disabled: run 'imualign table enable' first, or give --enable\n"));
        QVERIFY(!sim.axis(0).enabled);
        QCOMPARE(sim.axis(0).mode, AxisMode::Idle);
    }
    void rateWithEnable_enablesFirst_refusalExitsThreeWithReason()
    {
        SimController sim(simOptions());
        QVERIFY(sim.start().ok());
        const Run r = run(args(sim, {QStringLiteral("rate"), QStringLiteral("30"), QStringLiteral("--enable"), QStringLiteral("--duration-s"),
                                     QStringLiteral("0.3")}));
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains(QStringLiteral("at rate after")), qPrintable(r.out));
        sim.setEStop(true);
        const Run refused = run(args(sim, {QStringLiteral("rate"), QStringLiteral("30"), QStringLiteral("--enable")}));
        QCOMPARE(refused.code, 3);
        QVERIFY2(refused.err.startsWith(QStringLiteral("imualign table: controller refused the enable on axis 0: emergency stop active")),
                 qPrintable(refused.err));
    }
    void enable_slowDrive_printsTheConfirmedState()
    {
        SimOptions o = simOptions();
        o.enable_delay_ms = 500;
        SimController sim(o);
        QVERIFY(sim.start().ok());
        QElapsedTimer t;
        t.start();
        const Run r = run(args(sim, {QStringLiteral("enable")}));
        QCOMPARE(r.code, 0);
        QVERIFY2(t.elapsed() >= 500, qPrintable(QString::number(t.elapsed())));
        QCOMPARE(r.out, QStringLiteral("axis 0: rate 0.0000 deg/s  position 0.0000 deg  enabled  fault code 0\n"));
        QVERIFY(sim.axis(0).enabled);
    }
    void enable_tooSlowDrive_exitsThreeNamingWhatWasAwaited()
    {
        SimOptions o = simOptions();
        o.enable_delay_ms = 60000;
        SimController sim(o);
        QVERIFY(sim.start().ok());
        const Run r = run(args(sim, {QStringLiteral("enable")}));  // the station's enable_timeout_ms: 5000 by default
        QCOMPARE(r.code, 3);
        QCOMPARE(r.err, QStringLiteral("imualign table: the table did not report enabled within 5000 ms on axis 0 "
                                       "(last read: rate 0.0000 deg/s, position 0.0000 deg, disabled, fault code 0)\n"));
    }
    void staleSetpointAfterKill_enableDoesNotTurnTheTable()
    {
        SimOptions o = simOptions();
        o.keep_setpoint = true;  // a drive that resumes its set point once enabled
        SimController sim(o);
        QVERIFY(sim.start().ok());
        QCOMPARE(run(args(sim, {QStringLiteral("enable")})).code, 0);
        QProcess p;
        p.start(QStringLiteral(IMUALIGN_CLI), args(sim, {QStringLiteral("rate"), QStringLiteral("90")}));
        QVERIFY(sim.waitUntil([](const TableModel &m) { return m.axis(0).at_rate; }, 5000ms));
        ::kill(pid_t(p.processId()), SIGKILL);  // an aborted station: no stop, no zero
        QVERIFY(p.waitForFinished(5000));
        QVERIFY(stopped(sim, 2000ms));  // the watchdog
        QCOMPARE(run(args(sim, {QStringLiteral("reset")})).code, 0);
        QCOMPARE(sim.holdingRegister(12) != 0 || sim.holdingRegister(13) != 0, true);  // the stale 90 deg/s set point
        const Run e = run(args(sim, {QStringLiteral("enable")}));
        QCOMPARE(e.code, 0);
        QVERIFY(sim.axis(0).enabled);
        QVERIFY(!sim.waitUntil([](const TableModel &m) { return std::fabs(m.axis(0).rate_dps) > 0.5; }, 700ms));
    }
    void rateForDuration_endsStoppedAndDisabled()
    {
        SimController sim(simOptions());
        QVERIFY(sim.start().ok());
        QCOMPARE(run(args(sim, {QStringLiteral("enable")})).code, 0);
        QVERIFY(sim.axis(0).enabled);
        // Longer than the watchdog timeout: the CLI's heartbeat keeps it turning.
        const Run r = run(args(sim, {QStringLiteral("rate"), QStringLiteral("-75.5"), QStringLiteral("--duration-s"), QStringLiteral("0.8")}));
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains(QStringLiteral("rate -75.5000 deg/s")), qPrintable(r.out));
        QVERIFY(r.out.endsWith(QStringLiteral("disabled  fault code 0\n")));
        QCOMPARE(sim.axis(0).rate_dps, 0.0);
        QVERIFY(!sim.axis(0).enabled);
        QVERIFY(!sim.axis(0).watchdog_tripped);
    }
    void position_movesAndExitsInPosition()
    {
        SimController sim(simOptions());
        QVERIFY(sim.start().ok());
        QCOMPARE(run(args(sim, {QStringLiteral("enable")})).code, 0);
        const Run r = run(args(sim, {QStringLiteral("position"), QStringLiteral("30"), QStringLiteral("--move-rate-dps"), QStringLiteral("200")}));
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QCOMPARE(sim.axis(0).position_deg, 30.0);
    }
    void driveFaultDuringRate_exitsThreeAndTableStops()
    {
        SimOptions o = simOptions();
        o.drive_fault_after_s = 0.3;
        SimController sim(o);
        QVERIFY(sim.start().ok());
        QCOMPARE(run(args(sim, {QStringLiteral("enable")})).code, 0);
        const Run r = run(args(sim, {QStringLiteral("rate"), QStringLiteral("120")}));
        QCOMPARE(r.code, 3);
        QCOMPARE(r.err, QStringLiteral("imualign table: drive fault code 3\n"));
        QVERIFY(stopped(sim, 1000ms));
        QVERIFY(!sim.axis(0).watchdog_tripped);
    }
    void stopSignal_midRotation_stopsTable_data()
    {
        QTest::addColumn<int>("signal");
        QTest::newRow("SIGTERM") << int(SIGTERM);
        QTest::newRow("SIGINT") << int(SIGINT);
    }
    void stopSignal_midRotation_stopsTable()
    {
        QFETCH(int, signal);
        SimController sim(simOptions());
        QVERIFY(sim.start().ok());
        QCOMPARE(run(args(sim, {QStringLiteral("enable")})).code, 0);
        QProcess p;
        p.start(QStringLiteral(IMUALIGN_CLI), args(sim, {QStringLiteral("rate"), QStringLiteral("100")}));
        QVERIFY(sim.waitUntil([](const TableModel &m) { return m.axis(0).at_rate; }, 5000ms));
        ::kill(pid_t(p.processId()), signal);
        QVERIFY(p.waitForFinished(5000));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 0);
        QVERIFY(stopped(sim, 1000ms));
        QVERIFY(!sim.axis(0).watchdog_tripped);  // stopped by the CLI itself
        QVERIFY(!sim.axis(0).enabled);
        QVERIFY(p.readAllStandardOutput().contains(QStringLiteral("signal %1: stopping the table").arg(signal).toUtf8()));
    }
    void sigkill_midRotation_watchdogStopsTable()
    {
        SimController sim(simOptions());
        QVERIFY(sim.start().ok());
        QCOMPARE(run(args(sim, {QStringLiteral("enable")})).code, 0);
        QProcess p;
        p.start(QStringLiteral(IMUALIGN_CLI), args(sim, {QStringLiteral("rate"), QStringLiteral("200"), QStringLiteral("--accel-dps2"), QStringLiteral("1000")}));
        QVERIFY(sim.waitUntil([](const TableModel &m) { return m.axis(0).at_rate; }, 5000ms));
        QVERIFY(!sim.waitUntil([](const TableModel &m) { return m.axis(0).watchdog_tripped; }, 400ms));  // heartbeat alive
        QElapsedTimer t;
        ::kill(pid_t(p.processId()), SIGKILL);
        t.start();
        QVERIFY(p.waitForFinished(5000));
        // Watchdog 0.3 s, then braking from 200 deg/s at 1000 deg/s^2 = 0.2 s.
        QVERIFY(sim.waitUntil([](const TableModel &m) { return m.axis(0).watchdog_tripped; }, 1000ms));
        const qint64 trip_ms = t.elapsed();
        QVERIFY(stopped(sim, 1000ms));
        const qint64 stop_ms = t.elapsed();
        qInfo("watchdog: tripped %lld ms after SIGKILL, table at rest %lld ms after SIGKILL (timeout 300 ms + 200 ms braking)",
              trip_ms, stop_ms);
        QVERIFY2(trip_ms <= 300 + 60, qPrintable(QString::number(trip_ms)));
        QVERIFY2(stop_ms <= 300 + 200 + 60, qPrintable(QString::number(stop_ms)));
        QVERIFY(trip_ms >= 300 - 50 - 50);  // the watchdog (last heartbeat <= 50 ms before the kill), not something sooner
    }
};

QTEST_GUILESS_MAIN(TstCliTable)
#include "tst_cli_table.moc"
