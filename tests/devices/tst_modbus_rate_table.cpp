// The Modbus driver against the simulated controller over real transports:
// TCP on loopback and RTU over a pty (in-process openpty, the simulator's side).
#include "table_test_support.h"

#include "imualign/devices/safe_stop.h"
#include "imualign/devices/sim_registers.h"

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>

#include <cmath>
#include <stdexcept>

using namespace imualign;
using namespace imualign::devices;
using namespace imualign::test;

namespace {

bool atRate(SimController &sim, double rate, std::chrono::milliseconds within = 2000ms)
{
    return sim.waitUntil([rate](const TableModel &m) { return m.axis(0).at_rate && m.axis(0).command_rate_dps == rate; }, within);
}

}  // namespace

class TstModbusRateTable : public QObject {
    Q_OBJECT
private slots:
    void connect_identifiesController_data() { addTransportRows(); }
    void connect_identifiesController()
    {
        QFETCH(bool, rtu);
        Bench b(rtu);
        QVERIFY_OK(b.start());
        QSignalSpy connected(b.table.get(), &ModbusRateTable::connectedChanged);
        QVERIFY(!b.table->isConnected());
        const Outcome<TableIdentity> id = b.table->connect();
        QVERIFY2(id.ok(), id.ok() ? "" : id.error().message().c_str());
        QCOMPARE(id.value().model_id, int(sim::kModelId));
        QCOMPARE(id.value().firmware_version, int(sim::kFirmwareVersion));
        QVERIFY(b.table->isConnected());
        QCOMPARE(connected.count(), 1);
    }
    void connect_toNothing_isConnectionErrorNamingTheLink()
    {
        // A port nobody listens on: bind one, note it, close it.
        SimController probe(fastSimOptions(SimOptions::Transport::Tcp, {}));
        QVERIFY_OK(probe.start());
        ModbusTableOptions o = tableOptionsFor(probe, SimOptions::Transport::Tcp, {});
        probe.stop();
        ModbusRateTable table(o);
        const Outcome<TableIdentity> id = table.connect();
        QVERIFY(!id.ok());
        QCOMPARE(id.error().code, DeviceError::Code::Connection);
        QVERIFY2(id.error().context.find("tcp 127.0.0.1:" + std::to_string(o.link.port)) != std::string::npos,
                 id.error().context.c_str());
        QVERIFY2(id.error().context.find("Connection refused") != std::string::npos, id.error().context.c_str());
        QVERIFY(!table.isConnected());
    }
    void rtu_missingDevice_isConnectionError()
    {
        ModbusTableOptions o;
        o.link.transport = ModbusSettings::Transport::Rtu;
        o.link.path = "/nonexistent/ttyTable";
        o.map = defaultRegisterMap();
        o.limits = {300, 1000, 450};
        ModbusRateTable table(o);
        const Outcome<TableIdentity> id = table.connect();
        QVERIFY(!id.ok());
        QCOMPARE(id.error().code, DeviceError::Code::Connection);
        QVERIFY2(id.error().context.find("rtu /nonexistent/ttyTable 115200 8N1 slave 1") != std::string::npos,
                 id.error().context.c_str());
    }
    void commandRate_reachesRateAndStops_data() { addTransportRows(); }
    void commandRate_reachesRateAndStops()
    {
        QFETCH(bool, rtu);
        Bench b(rtu);
        START(b);
        QVERIFY_OK(b.table->enable(0));
        QVERIFY_OK(b.table->setRunActive(true));
        QVERIFY_OK(b.table->commandRate(0, -123.25, 1000));
        QVERIFY(atRate(*b.sim, -123.25));
        const Outcome<TableState> st = b.table->readState(0);
        QVERIFY_OK(st);
        QVERIFY(st.value().enabled && st.value().in_motion && st.value().at_rate);
        QVERIFY(!st.value().fault && !st.value().estop && !st.value().door_open);
        QCOMPARE(st.value().measured_rate_dps, -123.25);
        QCOMPARE(b.sim->axis(0).accel_limit_dps2, 1000.0);
        QVERIFY_OK(b.table->stopAll());
        QVERIFY(b.stopped());
        QVERIFY(!b.sim->axis(0).enabled);  // disable_on_stop
    }
    void atRate_onlyAfterSettling()
    {
        Bench b(false);
        START(b);
        QVERIFY_OK(b.table->enable(0));
        QVERIFY_OK(b.table->commandRate(0, 100, 200));  // 0.5 s ramp
        const Outcome<TableState> st = b.table->readState(0);
        QVERIFY_OK(st);
        QVERIFY(st.value().in_motion || st.value().measured_rate_dps < 1);
        QVERIFY(!st.value().at_rate);
        QVERIFY_OK(b.table->stopAll());
    }
    void moveTo_reachesPosition_data() { addTransportRows(); }
    void moveTo_reachesPosition()
    {
        QFETCH(bool, rtu);
        Bench b(rtu);
        START(b);
        QVERIFY_OK(b.table->enable(0));
        QVERIFY_OK(b.table->setRunActive(true));
        QVERIFY_OK(b.table->moveTo(0, 45.1234, 200, 1000));
        QVERIFY(b.sim->waitUntil([](const TableModel &m) { return m.axis(0).in_position; }, 3000ms));
        const Outcome<TableState> st = b.table->readState(0);
        QVERIFY_OK(st);
        QVERIFY(st.value().in_position);
        QVERIFY(std::fabs(st.value().position_deg - 45.1234) < 1e-9);
        QCOMPARE(b.sim->axis(0).command_rate_dps, 200.0);  // move_rate (f32, CDAB) arrived intact
    }
    void beyondLimits_isRefusedBeforeSending_data()
    {
        QTest::addColumn<double>("rate");
        QTest::addColumn<double>("accel");
        QTest::addColumn<int>("axis");
        QTest::addColumn<QString>("message");
        QTest::newRow("table max rate") << 301.0 << 100.0 << 0 << "rate 301 deg/s exceeds the table limit max_rate_dps 300";
        QTest::newRow("negative rate") << -301.0 << 100.0 << 0 << "rate -301 deg/s exceeds the table limit max_rate_dps 300";
        QTest::newRow("max accel") << 10.0 << 1000.5 << 0 << "acceleration 1000.5 deg/s^2 exceeds max_accel_dps2 1000";
        QTest::newRow("zero accel") << 10.0 << 0.0 << 0 << "acceleration 0 deg/s^2 must be > 0";
        QTest::newRow("nan") << std::nan("") << 10.0 << 0 << "rate is not a finite number";
        QTest::newRow("axis") << 10.0 << 10.0 << 1 << "axis 1 does not exist (the table has 1)";
    }
    void beyondLimits_isRefusedBeforeSending()
    {
        QFETCH(double, rate);
        QFETCH(double, accel);
        QFETCH(int, axis);
        QFETCH(QString, message);
        Bench b(false);
        START(b);
        QVERIFY_OK(b.table->enable(0));
        const std::uint64_t before = b.sim->requests();
        const Status s = b.table->commandRate(axis, rate, accel);
        QVERIFY(!s.ok());
        QCOMPARE(s.error().code, DeviceError::Code::Refused);
        QCOMPARE(QString::fromStdString(s.error().text), message);
        QCOMPARE(b.sim->requests(), before);  // nothing went out
        QCOMPARE(b.sim->axis(0).mode, AxisMode::Idle);
    }
    void imuRange_limitsRate()
    {
        Bench b(false);
        QVERIFY_OK(b.start());
        ModbusTableOptions o = tableOptionsFor(*b.sim, b.transport, b.link);
        o.limits = {500, 1000, 250};
        ModbusRateTable table(o);
        QVERIFY_OK(table.connect());
        const Status s = table.commandRate(0, 260, 100);
        QVERIFY(!s.ok());
        QCOMPARE(QString::fromStdString(s.error().text),
                 QStringLiteral("rate 260 deg/s exceeds the IMU measurement range imu_range_dps 250"));
        QVERIFY_OK(table.enable(0));
        QVERIFY_OK(table.commandRate(0, 240, 1000));
    }
    void notConnected_isRefused()
    {
        Bench b(false);
        QVERIFY_OK(b.start());
        const Status s = b.table->enable(0);
        QVERIFY(!s.ok());
        QCOMPARE(s.error().code, DeviceError::Code::NotConnected);
    }
    void heartbeat_keepsWatchdogQuiet_data() { addTransportRows(); }
    void heartbeat_keepsWatchdogQuiet()
    {
        QFETCH(bool, rtu);
        Bench b(rtu);
        START(b);
        QVERIFY_OK(b.table->enable(0));
        QVERIFY_OK(b.table->setRunActive(true));
        QVERIFY_OK(b.table->commandRate(0, 50, 1000));
        // Two watchdog timeouts with the heartbeat running: still turning.
        const bool tripped = b.sim->waitUntil([](const TableModel &m) { return m.axis(0).watchdog_tripped; }, 2 * b.watchdog);
        const LinkCounters c = b.table->linkCounters();
        const QByteArray diag = QStringLiteral("heartbeats %1, link requests %2 retries %3 timeouts %4")
                                    .arg(b.sim->heartbeats()).arg(c.requests).arg(c.retries).arg(c.timeouts).toUtf8();
        QVERIFY2(!tripped, diag.constData());
        QVERIFY2(b.sim->heartbeats() >= 12, diag.constData());
        QCOMPARE(b.sim->axis(0).rate_dps, 50.0);
        // Heartbeat off: the controller stops the table by itself.
        QVERIFY_OK(b.table->setRunActive(false));
        QElapsedTimer t;
        t.start();
        QVERIFY(b.stopped(2000ms));
        QVERIFY2(t.elapsed() < b.watchdog.count() + 50 + 250, qPrintable(QString::number(t.elapsed())));  // timeout + brake + margin
        const Outcome<TableState> st = b.table->readState(0);
        QVERIFY_OK(st);
        QVERIFY(st.value().watchdog);
    }
    void destructor_stopsTable_data() { addTransportRows(); }
    void destructor_stopsTable()
    {
        QFETCH(bool, rtu);
        Bench b(rtu);
        START(b);
        QVERIFY_OK(b.table->enable(0));
        QVERIFY_OK(b.table->commandRate(0, 80, 1000));
        QVERIFY(atRate(*b.sim, 80));
        b.table.reset();
        // Stopped and disabled at once, not by the watchdog.
        QVERIFY(b.sim->waitUntil([](const TableModel &m) { return m.axis(0).mode == AxisMode::Stopping || m.axis(0).mode == AxisMode::Idle; }, 50ms));
        QVERIFY(b.stopped());
        QVERIFY(!b.sim->axis(0).watchdog_tripped);
        QVERIFY(!b.sim->axis(0).enabled);
    }
    void safeStop_exceptionLeavingScope_stopsTable()
    {
        Bench b(false);
        START(b);
        QVERIFY_OK(b.table->enable(0));
        try {
            SafeStop guard(*b.table);
            QVERIFY_OK(b.table->commandRate(0, 60, 1000));
            QVERIFY(atRate(*b.sim, 60));
            throw std::runtime_error("the run engine failed");
        } catch (const std::runtime_error &) {
        }
        QVERIFY(b.stopped());
        QVERIFY(!b.sim->axis(0).watchdog_tripped);
        QVERIFY(!b.sim->axis(0).enabled);
    }

    void linkBreak_reconnectsOnNextAttempt()
    {
        Bench b(false);
        START(b);
        const int port = b.sim->port();
        b.sim->stop();  // the controller reboots: every connection is gone
        SimOptions o = fastSimOptions(SimOptions::Transport::Tcp, {});
        o.port = port;
        SimController again(o);
        QVERIFY_OK(again.start());
        QVERIFY_OK(b.table->readState(0));
        QVERIFY(b.table->linkCounters().reconnects >= 1);
        QVERIFY_OK(b.table->enable(0));
        QVERIFY(again.axis(0).enabled);
    }
    void threeAxes_commandsReachTheirAxis()
    {
        SimOptions o = fastSimOptions(SimOptions::Transport::Tcp, {});
        o.map.axes = 3;
        o.model.axes = 3;
        o.model.watchdog_timeout_s = 0;
        SimController sim(o);
        QVERIFY_OK(sim.start());
        ModbusTableOptions t = tableOptionsFor(sim, SimOptions::Transport::Tcp, {});
        t.map.axes = 3;
        ModbusRateTable table(t);
        QVERIFY_OK(table.connect());
        QCOMPARE(table.axes(), 3);
        QVERIFY_OK(table.enable(0));
        QVERIFY_OK(table.enable(2));
        QVERIFY_OK(table.commandRate(2, 33, 1000));
        QVERIFY_OK(table.commandRate(0, -10, 1000));
        QVERIFY(sim.waitUntil([](const TableModel &m) { return m.axis(0).at_rate && m.axis(2).at_rate; }, 2000ms));
        QCOMPARE(sim.axis(1).mode, AxisMode::Idle);
        const Outcome<TableState> st = table.readState(2);
        QVERIFY_OK(st);
        QCOMPARE(st.value().measured_rate_dps, 33.0);
        QCOMPARE(table.readState(0).value().measured_rate_dps, -10.0);
        QVERIFY(!table.readState(1).value().enabled);
        const Status bad = table.commandRate(3, 1, 1);
        QVERIFY(!bad.ok());
        QCOMPARE(QString::fromStdString(bad.error().text), QStringLiteral("axis 3 does not exist (the table has 3)"));
        QVERIFY_OK(table.stopAll());
        QVERIFY(sim.waitUntil([](const TableModel &m) {
            return m.axis(0).mode == AxisMode::Idle && m.axis(2).mode == AxisMode::Idle && !m.axis(0).enabled && !m.axis(2).enabled;
        }, 1000ms));
    }

    void faultRegisters_overModbus_injectEachFault()
    {
        Bench b(false);
        START(b);
        ModbusSettings ls;
        ls.port = b.sim->port();
        ModbusLink injector(ls);  // a second client, like a test bench operator
        QVERIFY_OK(injector.open());
        auto poke = [&](int address, std::uint16_t v) { return injector.write(RegisterKind::Holding, address, {v}, "fault"); };

        QVERIFY_OK(poke(sim::kFaultReplyDelayMs, 150));  // slow device: beyond the 100 ms timeout
        const Outcome<TableState> slow = b.table->readState(0);
        QVERIFY(!slow.ok());
        QCOMPARE(slow.error().code, DeviceError::Code::Timeout);
        QVERIFY_OK(poke(sim::kFaultReplyDelayMs, 0));  // fault registers themselves are never delayed

        const std::uint64_t timeouts = b.table->linkCounters().timeouts;
        QVERIFY_OK(poke(sim::kFaultDropReplies, 1));  // one lost reply: the retry recovers
        QVERIFY_OK(b.table->readState(0));
        QCOMPARE(b.table->linkCounters().timeouts, timeouts + 1);

        QVERIFY_OK(poke(sim::kFaultExceptionCode, 3));
        QVERIFY_OK(poke(sim::kFaultExceptionCount, 1));
        const Outcome<TableState> ex = b.table->readState(0);
        QVERIFY(!ex.ok());
        QCOMPARE(ex.error().code, DeviceError::Code::Exception);
        QVERIFY2(ex.error().context.find("Illegal data value") != std::string::npos, ex.error().context.c_str());
        QVERIFY_OK(b.table->readState(0));  // only one

        QVERIFY_OK(b.table->enable(0));
        QVERIFY_OK(b.table->setRunActive(true));
        QVERIFY_OK(poke(sim::kFaultStallAxis, 1));  // axis 0
        QVERIFY_OK(b.table->commandRate(0, 20, 1000));
        QVERIFY(b.sim->waitUntil([](const TableModel &m) { return m.axis(0).fault_code == kFaultFollowingError; }, 1000ms));
        QVERIFY_OK(poke(sim::kFaultStallAxis, 0));
        QVERIFY_OK(b.table->resetFault(0));
        QVERIFY_OK(b.table->enable(0));
        QVERIFY_OK(b.table->commandRate(0, 20, 1000));
        QVERIFY(atRate(*b.sim, 20));
        QVERIFY_OK(poke(sim::kFaultDriveFault, 1));
        QVERIFY(b.stopped(500ms));
        QCOMPARE(b.table->readState(0).value().fault_code, kFaultDrive);
        QVERIFY_OK(b.table->resetFault(0));

        QVERIFY_OK(poke(sim::kFaultDoorOpen, 1));
        QVERIFY(b.table->readState(0).value().door_open);
        QVERIFY_OK(poke(sim::kFaultDoorOpen, 0));
        QVERIFY_OK(poke(sim::kFaultEStop, 1));
        QVERIFY(b.table->readState(0).value().estop);
        QVERIFY_OK(poke(sim::kFaultEStop, 0));
        QVERIFY_OK(b.table->resetFault(0));
        const TableState clear = b.table->readState(0).value();
        QVERIFY(!clear.estop && !clear.door_open && !clear.fault);
    }

    // --- injected faults: reported clearly, within the timeout, table ends stopped ---
    void noReply_isTimeoutWithinDeadline_data() { addTransportRows(); }
    void noReply_isTimeoutWithinDeadline()
    {
        QFETCH(bool, rtu);
        Bench b(rtu);
        START(b);
        QVERIFY_OK(b.table->enable(0));
        QVERIFY_OK(b.table->commandRate(0, 40, 1000));
        b.sim->dropReplies(65535);
        QElapsedTimer t;
        t.start();
        const Outcome<TableState> st = b.table->readState(0);
        const qint64 ms = t.elapsed();
        QVERIFY(!st.ok());
        QCOMPARE(st.error().code, DeviceError::Code::Timeout);
        QCOMPARE(QString::fromStdString(st.error().text), QStringLiteral("no reply within %1 ms (2 attempts)").arg(b.response_timeout_ms));
        QVERIFY2(QString::fromStdString(st.error().context).startsWith(QStringLiteral("reading state at input 10+5")),
                 st.error().context.c_str());
        QVERIFY2(st.error().context.find("Connection timed out") != std::string::npos, st.error().context.c_str());
        const int rt = b.response_timeout_ms;
        QVERIFY2(ms >= 2 * rt && ms < 2 * (rt + 40) + 10 + 150, qPrintable(QString::number(ms)));
        // The silent station also starved the watchdog; the table stops by itself.
        QVERIFY(b.stopped(b.watchdog + 1000ms));
        b.sim->dropReplies(0);
        QVERIFY_OK(b.table->readState(0));  // the link recovers
    }
    void slowReply_beyondTimeoutFails_belowSucceeds()
    {
        Bench b(false);
        START(b);
        b.sim->setReplyDelayMs(150);
        const Outcome<TableState> slow = b.table->readState(0);
        QVERIFY(!slow.ok());
        QCOMPARE(slow.error().code, DeviceError::Code::Timeout);
        b.sim->setReplyDelayMs(10);
        QVERIFY_OK(b.table->readState(0));
        b.sim->setReplyDelayMs(0);
    }
    void exceptionReply_isReportedWithLibmodbusMessage_data() { addTransportRows(); }
    void exceptionReply_isReportedWithLibmodbusMessage()
    {
        QFETCH(bool, rtu);
        Bench b(rtu);
        START(b);
        QVERIFY_OK(b.table->enable(0));
        b.sim->setExceptionReplies(6, 1);  // server busy, once
        const Status s = b.table->commandRate(0, 10, 100);
        QVERIFY(!s.ok());
        QCOMPARE(s.error().code, DeviceError::Code::Exception);
        QVERIFY2(s.error().context.find("writing rate_command+accel_limit at holding 12+3") != std::string::npos, s.error().context.c_str());
        QVERIFY2(s.error().context.find("Slave device or server is busy") != std::string::npos, s.error().context.c_str());
        QVERIFY_OK(b.table->stopAll());
        QVERIFY(b.stopped());
    }
    void estopMidRun_stopsAndRefusesCommands_data() { addTransportRows(); }
    void estopMidRun_stopsAndRefusesCommands()
    {
        QFETCH(bool, rtu);
        Bench b(rtu);
        START(b);
        QVERIFY_OK(b.table->enable(0));
        QVERIFY_OK(b.table->commandRate(0, 90, 1000));
        QVERIFY(atRate(*b.sim, 90));
        b.sim->setEStop(true);
        QVERIFY(b.stopped(500ms));
        const Outcome<TableState> st = b.table->readState(0);
        QVERIFY_OK(st);
        QVERIFY(st.value().estop);
        QVERIFY(!st.value().enabled);
        const Status s = b.table->commandRate(0, 90, 1000);
        QVERIFY(!s.ok());
        QCOMPARE(s.error().code, DeviceError::Code::DeviceFault);
        QCOMPARE(QString::fromStdString(s.error().text),
                 QStringLiteral("controller refused the 'rate' command on axis 0: emergency stop active"));
        const Status e = b.table->enable(0);
        QVERIFY(!e.ok());
        QCOMPARE(QString::fromStdString(e.error().text), QStringLiteral("controller refused the enable on axis 0: emergency stop active"));
        // Released and reset: usable again.
        b.sim->setEStop(false);
        QVERIFY_OK(b.table->resetFault(0));
        QVERIFY_OK(b.table->enable(0));
    }
    void driverEmergencyStop_stopsHard()
    {
        Bench b(false);
        START(b);
        QVERIFY_OK(b.table->enable(0));
        QVERIFY_OK(b.table->commandRate(0, 200, 1000));
        QVERIFY(atRate(*b.sim, 200));
        QVERIFY_OK(b.table->emergencyStop());
        QVERIFY(b.stopped(200ms));  // 200 deg/s at 5000 deg/s^2: 40 ms
        QVERIFY(b.sim->axis(0).estop);
    }
    void doorOpenMidRun_stopsAndRefusesCommands()
    {
        Bench b(false);
        START(b);
        QVERIFY_OK(b.table->enable(0));
        QVERIFY_OK(b.table->commandRate(0, 90, 1000));
        QVERIFY(atRate(*b.sim, 90));
        b.sim->setDoorOpen(true);
        QVERIFY(b.stopped(500ms));
        const Outcome<TableState> st = b.table->readState(0);
        QVERIFY_OK(st);
        QVERIFY(st.value().door_open);
        const Status s = b.table->commandRate(0, 90, 1000);
        QVERIFY(!s.ok());
        QCOMPARE(QString::fromStdString(s.error().text),
                 QStringLiteral("controller refused the 'rate' command on axis 0: door open (interlock)"));
    }
    void stall_isFollowingErrorFault_data() { addTransportRows(); }
    void stall_isFollowingErrorFault()
    {
        QFETCH(bool, rtu);
        Bench b(rtu);
        START(b);
        QVERIFY_OK(b.table->enable(0));
        b.sim->setStall(0);
        QVERIFY_OK(b.table->setRunActive(true));
        QVERIFY_OK(b.table->commandRate(0, 30, 1000));
        QVERIFY(b.sim->waitUntil([](const TableModel &m) { return m.axis(0).fault; }, 1000ms));
        const Outcome<TableState> st = b.table->readState(0);
        QVERIFY_OK(st);
        QVERIFY(st.value().fault);
        QCOMPARE(st.value().fault_code, kFaultFollowingError);
        QVERIFY(b.stopped());
    }
    void driveFaultMidRun_isReportedAndTableStops_data() { addTransportRows(); }
    void driveFaultMidRun_isReportedAndTableStops()
    {
        QFETCH(bool, rtu);
        SimOptions o = fastSimOptions(SimOptions::Transport::Tcp, {});
        o.drive_fault_after_s = 0.2;
        Bench b(rtu, o);
        START(b);
        QVERIFY_OK(b.table->enable(0));
        QVERIFY_OK(b.table->setRunActive(true));
        QVERIFY_OK(b.table->commandRate(0, 150, 1000));
        QVERIFY(b.sim->waitUntil([](const TableModel &m) { return m.axis(0).fault; }, 1000ms));
        QVERIFY(b.stopped(500ms));
        const Outcome<TableState> st = b.table->readState(0);
        QVERIFY_OK(st);
        QVERIFY(st.value().fault && !st.value().enabled);
        QCOMPARE(st.value().fault_code, kFaultDrive);
        const Status s = b.table->commandRate(0, 150, 1000);
        QVERIFY(!s.ok());
        QCOMPARE(QString::fromStdString(s.error().text),
                 QStringLiteral("controller refused the 'rate' command on axis 0: drive fault code 3"));
    }
    void overspeed_faultsInController()
    {
        // The station allows more than this controller: the controller's own limit trips.
        Bench b(false);
        START(b);
        QVERIFY_OK(b.table->enable(0));
        QVERIFY_OK(b.table->setRunActive(true));
        QVERIFY_OK(b.table->commandRate(0, 300, 1000));  // below the controller's 400 deg/s overspeed
        QVERIFY(atRate(*b.sim, 300));
        ModbusTableOptions o = tableOptionsFor(*b.sim, b.transport, b.link);
        o.limits = {1000, 1000, 1000};
        ModbusRateTable loose(o);
        QVERIFY_OK(loose.connect());
        QVERIFY_OK(loose.commandRate(0, 450, 1000));
        QVERIFY(b.sim->waitUntil([](const TableModel &m) { return m.axis(0).fault; }, 1000ms));
        const Outcome<TableState> st = loose.readState(0);
        QVERIFY_OK(st);
        QCOMPARE(st.value().fault_code, kFaultOverspeed);
        QVERIFY(b.stopped());
    }
    void heartbeatFailure_isEmittedOncePerConnectCycle()
    {
        Bench b(false);
        START(b);
        QSignalSpy errors(b.table.get(), &ModbusRateTable::deviceError);
        QVERIFY_OK(b.table->setRunActive(true));
        b.sim->dropReplies(65535);
        QVERIFY(errors.wait(2000));
        QVERIFY(!errors.wait(600));  // several failed heartbeats later: still one
        QCOMPARE(errors.count(), 1);
        const auto e = errors.first().first().value<DeviceError>();
        QCOMPARE(e.code, DeviceError::Code::Timeout);
        QVERIFY2(e.context.find("writing heartbeat at holding 1") != std::string::npos, e.context.c_str());
        b.sim->dropReplies(0);
        QVERIFY_OK(b.table->setRunActive(false));
    }
};

QTEST_GUILESS_MAIN(TstModbusRateTable)
#include "tst_modbus_rate_table.moc"
