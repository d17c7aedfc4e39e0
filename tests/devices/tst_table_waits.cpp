// The driver waits for the state the controller reports, never samples once:
// a slow-enabling drive, stops confirmed by the measured rate, the set point
// zeroed before every enable and in every stop (a drive that keeps its set
// point), and a coil-commanded map served by the in-process simulator.
// Real transports: TCP on loopback and RTU over a pty.
#include "table_test_support.h"

#include "imualign/devices/modbus_link.h"
#include "imualign/devices/register_codec.h"
#include "imualign/devices/safe_stop.h"

#include <QElapsedTimer>
#include <QTest>

#include <cmath>

using namespace imualign;
using namespace imualign::devices;
using namespace imualign::test;

namespace {

SimOptions withPersonality(int enable_delay_ms, bool keep_setpoint)
{
    SimOptions o = fastSimOptions(SimOptions::Transport::Tcp, {});
    o.enable_delay_ms = enable_delay_ms;
    o.keep_setpoint = keep_setpoint;
    return o;
}

RegisterMap coilMap()
{
    const Outcome<RegisterMap> m = loadRegisterMap(QStringLiteral(IMUALIGN_RESOURCES_DIR "/maps/coil-table-example.json"));
    if (!m)
        qFatal("%s", m.error().message().c_str());
    return m.value();
}

// The rate set point as the controller holds it, read over its own link.
double setpointOnController(const Bench &b, const RegisterMap &map)
{
    ModbusSettings s;
    s.host = "127.0.0.1";
    s.port = b.sim->port();
    ModbusLink link(s);
    if (!link.open())
        return std::nan("");
    const RegisterSpec &spec = map.at(fn::kRateCommand);
    const auto w = link.read(spec.kind, spec.address, spec.words(), "test");
    return w ? decodeValue(spec, w.value()) : std::nan("");
}

// What a crashed station leaves behind: a set point written, no stop.
void writeStaleSetpoint(const Bench &b, const RegisterMap &map, double rate_dps, bool enable_too)
{
    ModbusSettings s;
    s.host = "127.0.0.1";
    s.port = b.sim->port();
    ModbusLink link(s);
    QVERIFY(link.open().ok());
    const RegisterSpec &spec = map.at(fn::kRateCommand);
    QVERIFY(link.write(spec.kind, spec.address, encodeValue(spec, rate_dps).value(), "stale").ok());
    if (enable_too) {
        const RegisterSpec &en = map.at(fn::kServoEnable);
        QVERIFY(link.write(en.kind, en.address, {1}, "raw enable").ok());
    }
}

bool turns(const SimController &sim, std::chrono::milliseconds within)
{
    return sim.waitUntil([](const TableModel &m) { return std::fabs(m.axis(0).rate_dps) > 1.0; }, within);
}

}  // namespace

class TstTableWaits : public QObject {
    Q_OBJECT
private slots:
    void slowEnable_enableReturnsOnceEnabled_data() { addTransportRows(); }
    void slowEnable_enableReturnsOnceEnabled()
    {
        QFETCH(bool, rtu);
        Bench b(rtu, withPersonality(400, false));
        START(b);
        QElapsedTimer t;
        t.start();
        QVERIFY_OK(b.table->enable(0));
        const qint64 enable_ms = t.elapsed();
        QVERIFY(b.sim->axis(0).enabled);  // confirmed, not just commanded
        // Motion is accepted at once: the engine's preflight no longer faults.
        QVERIFY_OK(b.table->commandRate(0, 100, 1000));
        QVERIFY(b.sim->waitUntil([](const TableModel &m) { return m.axis(0).at_rate; }, 2000ms));
        t.restart();
        QVERIFY_OK(b.table->stopAll());
        const qint64 stop_ms = t.elapsed();
        QVERIFY(std::fabs(b.sim->axis(0).rate_dps) <= 0.1);  // at rest when stopAll returned
        qInfo("slow enable (400 ms): enable confirmed after %lld ms; stop from 100 deg/s at 1000 deg/s^2 confirmed after %lld ms",
              enable_ms, stop_ms);
        QVERIFY2(enable_ms >= 390, qPrintable(QString::number(enable_ms)));
        QVERIFY2(stop_ms >= 90, qPrintable(QString::number(stop_ms)));  // 0.1 s of braking, not the command's reply
    }
    void slowEnable_beyondTimeout_namesWhatWasAwaitedAndLastRead()
    {
        SimOptions o = withPersonality(1500, false);
        Bench b(false, o);
        QVERIFY_OK(b.sim->start());
        ModbusTableOptions t = tableOptionsFor(*b.sim, SimOptions::Transport::Tcp, {});
        t.waits.enable_timeout_ms = 300;
        ModbusRateTable table(t);
        QVERIFY_OK(table.connect());
        const Status s = table.enable(0);
        QVERIFY(!s.ok());
        QCOMPARE(s.error().code, DeviceError::Code::Timeout);
        QCOMPARE(QString::fromStdString(s.error().message()),
                 QStringLiteral("the table did not report enabled within 300 ms on axis 0 "
                                "(last read: rate 0.0000 deg/s, position 0.0000 deg, disabled, fault code 0)"));
    }
    void staleSetpoint_enableZeroesItFirst()
    {
        const RegisterMap map = defaultRegisterMap();
        {
            // The control: this drive resumes a stale set point on a plain enable.
            Bench raw(false, withPersonality(0, true));
            QVERIFY_OK(raw.sim->start());
            writeStaleSetpoint(raw, map, 90, true);
            QVERIFY(turns(*raw.sim, 1000ms));
        }
        Bench b(false, withPersonality(200, true));
        START(b);
        writeStaleSetpoint(b, map, 90, false);
        QCOMPARE(setpointOnController(b, map), 90.0);
        QVERIFY_OK(b.table->enable(0));
        QVERIFY(b.sim->axis(0).enabled);
        QCOMPARE(setpointOnController(b, map), 0.0);
        QVERIFY(!turns(*b.sim, 600ms));
    }
    void everyStopPath_zeroesTheSetpoint_data()
    {
        QTest::addColumn<int>("path");
        QTest::newRow("stopAll") << 0;
        QTest::newRow("stop(axis)") << 1;
        QTest::newRow("SafeStop on an exception") << 2;
        QTest::newRow("destructor") << 3;
        QTest::newRow("emergency stop") << 4;
    }
    void everyStopPath_zeroesTheSetpoint()
    {
        QFETCH(int, path);
        const RegisterMap map = defaultRegisterMap();
        Bench b(false, withPersonality(0, true));
        START(b);
        QVERIFY_OK(b.table->enable(0));
        QVERIFY_OK(b.table->commandRate(0, 80, 1000));
        QVERIFY(b.sim->waitUntil([](const TableModel &m) { return m.axis(0).at_rate; }, 2000ms));
        QCOMPARE(setpointOnController(b, map), 80.0);
        switch (path) {
        case 0: QVERIFY_OK(b.table->stopAll()); break;
        case 1: QVERIFY_OK(b.table->stop(0)); break;
        case 2:
            try {
                SafeStop guard(*b.table);
                throw std::runtime_error("the run failed");
            } catch (const std::runtime_error &) {
            }
            break;
        case 3: b.table.reset(); break;
        case 4: QVERIFY_OK(b.table->emergencyStop()); break;
        }
        if (path != 3 && path != 4)  // returned only once at rest
            QVERIFY(std::fabs(b.sim->axis(0).rate_dps) <= 0.1);
        QVERIFY(b.stopped());
        QCOMPARE(setpointOnController(b, map), 0.0);
        QVERIFY(!b.sim->axis(0).watchdog_tripped);
    }
    void stopNotConfirmed_isTimeoutNamingTheRate()
    {
        Bench b(false);
        START(b);
        QVERIFY_OK(b.table->enable(0));
        QVERIFY_OK(b.table->setRunActive(true));
        QVERIFY_OK(b.table->commandRate(0, 100, 1000));
        QVERIFY(b.sim->waitUntil([](const TableModel &m) { return m.axis(0).at_rate; }, 2000ms));
        ModbusTableOptions t = b.table->options();
        t.waits.stop_timeout_ms = 30;
        t.disable_on_stop = false;
        ModbusRateTable impatient(t);
        QVERIFY_OK(impatient.connect());
        const Status s = impatient.stop(0);  // 100 ms of braking: not at rest within 30 ms
        QVERIFY(!s.ok());
        QCOMPARE(s.error().code, DeviceError::Code::Timeout);
        QVERIFY2(s.error().text.rfind("the stop was not confirmed: the table did not report at rest within 30 ms on axis 0", 0) == 0,
                 s.error().text.c_str());
        QVERIFY2(s.error().context.rfind("last read: rate ", 0) == 0, s.error().context.c_str());
        QVERIFY(b.stopped());
    }
    void coilMap_onTheSimulator_everyVerbWorksOrIsRefusedByName_data() { addTransportRows(); }
    void coilMap_onTheSimulator_everyVerbWorksOrIsRefusedByName()
    {
        QFETCH(bool, rtu);
        SimOptions o = withPersonality(300, false);
        o.map = coilMap();
        Bench b(rtu, o);
        QVERIFY_OK(b.sim->start());
        ModbusTableOptions t = tableOptionsFor(*b.sim, b.transport, b.link);
        t.map = o.map;
        b.table = std::make_unique<ModbusRateTable>(t);
        const Outcome<TableIdentity> id = b.table->connect();
        QVERIFY_OK(id);
        QCOMPARE(id.value().model_id, -1);
        QVERIFY_OK(b.table->enable(0));
        QVERIFY(b.sim->axis(0).enabled);
        QVERIFY_OK(b.table->setRunActive(true));
        QVERIFY_OK(b.table->commandRate(0, 30, 1000));  // the drive follows its set point: no command
        const Outcome<TableState> at = b.table->awaitState(0, Awaited::AtRate, 2000);
        QVERIFY_OK(at);
        QVERIFY(std::fabs(at.value().measured_rate_dps - 30.0) <= 0.1);
        QVERIFY(at.value().in_motion);  // derived: the map has no in_motion bit
        QVERIFY_OK(b.table->stop(0));   // the stop coil
        QVERIFY(b.stopped());
        const Status e = b.table->emergencyStop();
        QVERIFY(!e.ok());
        QCOMPARE(e.error().code, DeviceError::Code::Refused);
        QCOMPARE(QString::fromStdString(e.error().text),
                 QStringLiteral("the register map 'coil-commanded rate table (example)' has no 'estop' action "
                                "(neither actions.estop nor a 'command' value 'estop')"));
        const Status m = b.table->moveTo(0, 10, 30, 100);
        QVERIFY2(!m.ok() && m.error().text.find("has no 'position' action") != std::string::npos, m.error().message().c_str());
        b.sim->injectDriveFault(0);
        QVERIFY(b.sim->waitUntil([](const TableModel &mm) { return mm.axis(0).fault; }, 500ms));
        QVERIFY_OK(b.table->resetFault(0));  // estop_reset then fault_reset coils
        QVERIFY(!b.sim->axis(0).fault);
    }
};

QTEST_GUILESS_MAIN(TstTableWaits)
#include "tst_table_waits.moc"
