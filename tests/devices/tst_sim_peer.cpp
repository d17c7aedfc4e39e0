// Independent peers against the simulator and the driver: pymodbus reads what
// the driver wrote and what the driver read (floats included) and agrees on
// every value; pymodbus commands the simulator and the driver sees it; mbpoll
// injects faults through the fault registers.
#include "table_test_support.h"

#include "imualign/devices/sim_registers.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTest>

#include <cmath>

using namespace imualign;
using namespace imualign::devices;
using namespace imualign::test;

namespace {

struct PeerResult {
    bool skipped = false;
    QString error;
    QJsonObject values;
};

PeerResult runPeer(const Bench &b, const QStringList &read, const QJsonArray &write = {})
{
    QJsonObject cfg{{QStringLiteral("map"), QStringLiteral(IMUALIGN_RESOURCES_DIR "/maps/imualign-sim.json")},
                    {QStringLiteral("read"), QJsonArray::fromStringList(read)},
                    {QStringLiteral("write"), write}};
    if (b.transport == SimOptions::Transport::Tcp) {
        cfg[QStringLiteral("transport")] = QStringLiteral("tcp");
        cfg[QStringLiteral("host")] = QStringLiteral("127.0.0.1");
        cfg[QStringLiteral("port")] = b.sim->port();
    } else {
        cfg[QStringLiteral("transport")] = QStringLiteral("rtu");
        cfg[QStringLiteral("path")] = b.link;
    }
    QProcess py;
    py.start(QStringLiteral("/usr/bin/python3"),
             {QStringLiteral(IMUALIGN_TESTS_DIR "/modbus_peer.py"), QString::fromUtf8(QJsonDocument(cfg).toJson(QJsonDocument::Compact))});
    PeerResult r;
    if (!py.waitForStarted(5000)) {
        r.skipped = true;
        return r;
    }
    py.waitForFinished(20000);
    const QByteArray err = py.readAllStandardError();
    if (err.contains("No module named 'pymodbus'") || err.contains("No module named 'serial'")) {
        r.skipped = true;
        return r;
    }
    if (py.exitCode() != 0)
        r.error = QString::fromUtf8(err);
    r.values = QJsonDocument::fromJson(py.readAllStandardOutput()).object();
    return r;
}

double value(const PeerResult &r, const char *name) { return r.values.value(QLatin1String(name)).toObject().value(QStringLiteral("value")).toDouble(); }

#define PEER(var, ...)                                                                     \
    const PeerResult var = runPeer(__VA_ARGS__);                                           \
    if (var.skipped)                                                                       \
        QSKIP("pymodbus not available (/usr/bin/python3 with python3-pymodbus; scripts/setup installs it)"); \
    QVERIFY2(var.error.isEmpty(), qPrintable(var.error))

SimOptions quietSim()
{
    // No watchdog: the driver stays silent while the peer holds the (RTU) line.
    SimOptions o = fastSimOptions(SimOptions::Transport::Tcp, {});
    o.model.watchdog_timeout_s = 0;
    return o;
}

}  // namespace

class TstSimPeer : public QObject {
    Q_OBJECT
private slots:
    void peer_agreesWithDriverOnEveryValue_data() { addTransportRows(); }
    void peer_agreesWithDriverOnEveryValue()
    {
        QFETCH(bool, rtu);
        Bench b(rtu, quietSim());
        QVERIFY_OK(b.start());
        QVERIFY_OK(b.table->connect());
        QVERIFY_OK(b.table->enable(0));

        // Rate mode: the set points and the (constant) measured rate.
        QVERIFY_OK(b.table->commandRate(0, -37.3, 321.7));
        QVERIFY(b.sim->waitUntil([](const TableModel &m) { return m.axis(0).at_rate; }, 2000ms));
        const Outcome<TableState> st = b.table->readState(0);
        QVERIFY_OK(st);
        PEER(p, b, {QStringLiteral("rate_command"), QStringLiteral("accel_limit"), QStringLiteral("measured_rate"),
                    QStringLiteral("status"), QStringLiteral("fault_code"), QStringLiteral("servo_enable"),
                    QStringLiteral("model_id"), QStringLiteral("command")});
        QCOMPARE(value(p, "rate_command"), double(float(-37.3)));  // ABCD float, written by the driver
        QCOMPARE(value(p, "accel_limit"), double(float(321.7)));
        QCOMPARE(value(p, "measured_rate"), double(float(-37.3)));  // CDAB float, read by the driver
        QCOMPARE(value(p, "measured_rate"), st.value().measured_rate_dps);
        QCOMPARE(value(p, "command"), 1.0);
        QCOMPARE(value(p, "model_id"), double(sim::kModelId));
        QCOMPARE(value(p, "fault_code"), 0.0);
        QCOMPARE(p.values.value(QStringLiteral("servo_enable")).toObject().value(QStringLiteral("value")).toBool(), true);
        const int status = int(value(p, "status"));
        QCOMPARE(bool(status & 1), st.value().enabled);
        QCOMPARE(bool(status & 2), st.value().in_motion);
        QCOMPARE(bool(status & 4), st.value().at_rate);
        QCOMPARE(status & 0x78, 0);

        // Position mode: the scaled i32 set point and position, the CDAB move rate.
        QVERIFY_OK(b.table->moveTo(0, 123.4567, 250.5, 1000));
        QVERIFY(b.sim->waitUntil([](const TableModel &m) { return m.axis(0).in_position; }, 5000ms));
        const Outcome<TableState> at = b.table->readState(0);
        QVERIFY_OK(at);
        PEER(q, b, {QStringLiteral("position_command"), QStringLiteral("move_rate"), QStringLiteral("position"), QStringLiteral("status")});
        QCOMPARE(q.values.value(QStringLiteral("position_command")).toObject().value(QStringLiteral("raw")).toArray(),
                 (QJsonArray{0x0012, 0xD687}));  // 1234567 = 0x0012D687, high word first
        QCOMPARE(value(q, "position_command"), 1234567 * 0.0001);
        QCOMPARE(value(q, "move_rate"), 250.5);
        QCOMPARE(value(q, "position"), at.value().position_deg);
        QCOMPARE(q.values.value(QStringLiteral("position")).toObject().value(QStringLiteral("raw")).toArray(),
                 (QJsonArray{0xD687, 0x0012}));  // low word first
        QVERIFY(int(value(q, "status")) & 8);  // in position
        QVERIFY(at.value().in_position);
    }
    void peerCommands_driverSeesMotion_data() { addTransportRows(); }
    void peerCommands_driverSeesMotion()
    {
        QFETCH(bool, rtu);
        Bench b(rtu, quietSim());
        QVERIFY_OK(b.start());
        QVERIFY_OK(b.table->connect());
        PEER(p, b, {QStringLiteral("status")},
             QJsonArray{QJsonArray{QStringLiteral("servo_enable"), 1}, QJsonArray{QStringLiteral("accel_limit"), 500.0},
                        QJsonArray{QStringLiteral("rate_command"), 12.625}, QJsonArray{QStringLiteral("command"), 1}});
        QVERIFY(b.sim->waitUntil([](const TableModel &m) { return m.axis(0).at_rate; }, 2000ms));
        const Outcome<TableState> st = b.table->readState(0);
        QVERIFY_OK(st);
        QCOMPARE(st.value().measured_rate_dps, 12.625);
        QCOMPARE(b.sim->axis(0).accel_limit_dps2, 500.0);
        QVERIFY_OK(b.table->stopAll());
        QVERIFY(b.stopped());
    }
    void mbpoll_faultRegisters_injectEStopAndReadsFloat()
    {
        Bench b(false, quietSim());
        QVERIFY_OK(b.start());
        QVERIFY_OK(b.table->connect());
        QVERIFY_OK(b.table->enable(0));
        QVERIFY_OK(b.table->commandRate(0, 42.5, 1000));
        QVERIFY(b.sim->waitUntil([](const TableModel &m) { return m.axis(0).at_rate; }, 2000ms));
        const QString port = QString::number(b.sim->port());
        auto mbpoll = [&](QStringList args, QByteArray *out) {
            QProcess p;
            p.start(QStringLiteral("mbpoll"), QStringList{QStringLiteral("-m"), QStringLiteral("tcp"), QStringLiteral("-p"), port,
                                                          QStringLiteral("-a"), QStringLiteral("1"), QStringLiteral("-1")} + args);
            if (!p.waitForStarted(5000))
                return -1;
            p.waitForFinished(10000);
            *out = p.readAllStandardOutput();
            return p.exitCode();
        };
        QByteArray out;
        // Holding rate_command (address 12 -> reference 13), big-endian words.
        const int rc = mbpoll({QStringLiteral("-t"), QStringLiteral("4:float"), QStringLiteral("-B"), QStringLiteral("-r"),
                               QStringLiteral("13"), QStringLiteral("127.0.0.1")}, &out);
        if (rc == -1)
            QSKIP("mbpoll not installed (scripts/setup installs it)");
        QCOMPARE(rc, 0);
        QVERIFY2(out.contains("[13]: \t42.5"), out.constData());
        // Input measured_rate (address 10 -> 11), mbpoll's default little-endian words = the map's CDAB.
        QCOMPARE(mbpoll({QStringLiteral("-t"), QStringLiteral("3:float"), QStringLiteral("-r"), QStringLiteral("11"),
                         QStringLiteral("127.0.0.1")}, &out), 0);
        QVERIFY2(out.contains("[11]: \t42.5"), out.constData());
        // E-stop through its fault register.
        QCOMPARE(mbpoll({QStringLiteral("-r"), QString::number(sim::kFaultEStop + 1), QStringLiteral("127.0.0.1"), QStringLiteral("1")}, &out), 0);
        QVERIFY(b.stopped(500ms));
        const Outcome<TableState> st = b.table->readState(0);
        QVERIFY_OK(st);
        QVERIFY(st.value().estop);
    }
};

QTEST_GUILESS_MAIN(TstSimPeer)
#include "tst_sim_peer.moc"
