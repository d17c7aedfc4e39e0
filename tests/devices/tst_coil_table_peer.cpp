// An independent, coil-commanded rate-table controller (coil_table_peer.py,
// pymodbus, Modbus TCP unit 7, slow to report enabled, keeps its set point
// across a stop) driven end to end by `imualign table` with only its map
// (resources/maps/coil-table-example.json) and a station file: every verb does
// what it says or exits non-zero naming why. Also the driver's enable and stop
// confirmation times against it.
#include "imualign/devices/modbus_rate_table.h"
#include "imualign/devices/station_config.h"

#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <csignal>

using namespace imualign;
using namespace imualign::devices;

namespace {

const QString kPython = QStringLiteral("/usr/bin/python3");

struct Run {
    int code = -1;
    QString out, err;
};

}  // namespace

class TstCoilTablePeer : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QProcess peer_;
    int port_ = 0;
    QString station_;

    Run table(const QStringList &verb, int timeout_ms = 30000)
    {
        QProcess p;
        p.start(QStringLiteral(IMUALIGN_CLI), QStringList{QStringLiteral("table"), QStringLiteral("--station"), station_} + verb);
        Run r;
        if (!p.waitForFinished(timeout_ms)) {
            p.kill();
            p.waitForFinished();
            r.err = QStringLiteral("timed out");
            return r;
        }
        r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
        r.out = QString::fromUtf8(p.readAllStandardOutput());
        r.err = QString::fromUtf8(p.readAllStandardError());
        return r;
    }
    // The peer's own view of a register, read with pymodbus (modbus_peer.py).
    double peerValue(const QString &function)
    {
        const QJsonObject cfg{{"transport", "tcp"}, {"host", "127.0.0.1"}, {"port", port_}, {"unit", 7},
                              {"map", QStringLiteral(IMUALIGN_RESOURCES_DIR "/maps/coil-table-example.json")},
                              {"read", QJsonArray{function}}};
        QProcess p;
        p.start(kPython, {QStringLiteral(IMUALIGN_TESTS_DIR "/modbus_peer.py"),
                          QString::fromUtf8(QJsonDocument(cfg).toJson(QJsonDocument::Compact))});
        if (!p.waitForFinished(10000) || p.exitCode() != 0)
            return std::nan("");
        return QJsonDocument::fromJson(p.readAllStandardOutput()).object().value(function).toObject().value("value").toDouble();
    }
    // Polls `table status` until its line contains `what` (a deadline, no sleep).
    bool statusShows(const QString &what, int within_ms)
    {
        QElapsedTimer t;
        t.start();
        do {
            const Run r = table({QStringLiteral("status")});
            if (r.code == 0 && r.out.contains(what))
                return true;
        } while (t.elapsed() < within_ms);
        return false;
    }
    ModbusTableOptions options() const
    {
        const Outcome<StationConfig> c = loadStationConfig(station_);
        return c.value().table;
    }

private slots:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        peer_.start(kPython, {QStringLiteral(IMUALIGN_TESTS_DIR "/coil_table_peer.py"), QStringLiteral("--port"), QStringLiteral("0"),
                              QStringLiteral("--enable-delay-ms"), QStringLiteral("400")});
        QVERIFY(peer_.waitForStarted(5000));
        while (!peer_.canReadLine())
            QVERIFY2(peer_.waitForReadyRead(15000), qPrintable(QString::fromUtf8(peer_.readAllStandardError())));
        const QString line = QString::fromUtf8(peer_.readLine()).trimmed();
        port_ = QRegularExpression(QStringLiteral(":(\\d+)$")).match(line).captured(1).toInt();
        QVERIFY2(port_ > 0, qPrintable(line));
        // The example station, pointed at this peer.
        QFile in(QStringLiteral(IMUALIGN_RESOURCES_DIR "/stations/coil-table-example.json"));
        QVERIFY(in.open(QIODevice::ReadOnly));
        QJsonObject s = QJsonDocument::fromJson(in.readAll()).object();
        QJsonObject t = s.value("table").toObject();
        t["tcp"] = QJsonObject{{"host", "127.0.0.1"}, {"port", port_}, {"unit_id", 7}};
        t["register_map"] = QStringLiteral(IMUALIGN_RESOURCES_DIR "/maps/coil-table-example.json");
        s["table"] = t;
        station_ = dir_.filePath(QStringLiteral("station.json"));
        QFile out(station_);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(QJsonDocument(s).toJson());
    }
    void cleanupTestCase()
    {
        peer_.terminate();
        if (!peer_.waitForFinished(5000))
            peer_.kill();
    }
    void status_readsTheForeignLayout()
    {
        const Run r = table({QStringLiteral("status")});
        QCOMPARE(r.code, 0);
        QCOMPARE(r.out, QStringLiteral("axis 0: rate 0.0000 deg/s  position 0.0000 deg  disabled  fault code 0\n"));
    }
    void verbsTheMapLacks_exitTwoNamingTheFunction_data()
    {
        QTest::addColumn<QStringList>("verb");
        QTest::addColumn<QString>("message");
        QTest::newRow("estop") << QStringList{"estop"}
                               << "imualign table: the register map 'coil-commanded rate table (example)' has no 'estop' action "
                                  "(neither actions.estop nor a 'command' value 'estop')\n";
        QTest::newRow("position") << QStringList{"position", "10"}
                                  << "imualign table: the register map 'coil-commanded rate table (example)' has no 'position' action "
                                     "(neither actions.position nor a 'command' value 'position')\n";
        QTest::newRow("rate while disabled") << QStringList{"rate", "20"}
                                             << "imualign table: the servo on axis 0 is disabled: run 'imualign table enable' first, "
                                                "or give --enable\n";
    }
    void verbsTheMapLacks_exitTwoNamingTheFunction()
    {
        QFETCH(QStringList, verb);
        QFETCH(QString, message);
        const Run r = table(verb);
        QCOMPARE(r.code, 2);
        QCOMPARE(r.err, message);
        QVERIFY(r.out.isEmpty());
    }
    void enableThenRate_confirmedAndStoppedAtRest()
    {
        QElapsedTimer t;
        t.start();
        const Run e = table({QStringLiteral("enable")});
        const qint64 enable_ms = t.elapsed();
        QCOMPARE(e.code, 0);
        QVERIFY2(e.out.contains(QStringLiteral("  enabled  ")), qPrintable(e.out));  // the confirmed state, not "disabled"
        QVERIFY2(enable_ms >= 400, qPrintable(QString::number(enable_ms)));
        const Run r = table({QStringLiteral("rate"), QStringLiteral("-25"), QStringLiteral("--accel-dps2"), QStringLiteral("100"),
                             QStringLiteral("--duration-s"), QStringLiteral("1.0")});
        QVERIFY2(r.code == 0, qPrintable(r.err + r.out));
        QVERIFY2(r.out.contains(QStringLiteral("at rate after")), qPrintable(r.out));
        QVERIFY2(r.out.contains(QStringLiteral("rate -25.0000 deg/s")), qPrintable(r.out));
        QVERIFY2(r.out.contains(QRegularExpression(QStringLiteral("axis 0: rate -?0\\.0000 deg/s  position [0-9.]+ deg  disabled  fault code 0\\n$"))),
                 qPrintable(r.out));
        QCOMPARE(peerValue(QStringLiteral("rate_command")), 0.0);  // the stop zeroed the set point
        qInfo("coil peer: 'table enable' (a 400 ms enable, process start included) took %lld ms", enable_ms);
    }
    void staleSetpointAfterKill_watchdogFault_resetAndEnableDoNotTurn()
    {
        QCOMPARE(table({QStringLiteral("enable")}).code, 0);
        QProcess jog;
        jog.start(QStringLiteral(IMUALIGN_CLI), {QStringLiteral("table"), QStringLiteral("--station"), station_, QStringLiteral("rate"),
                                                 QStringLiteral("90"), QStringLiteral("--accel-dps2"), QStringLiteral("200")});
        QElapsedTimer t;
        t.start();
        while (!QString::fromUtf8(jog.readAllStandardOutput()).contains(QStringLiteral("at rate after")) && t.elapsed() < 10000)
            jog.waitForReadyRead(200);
        ::kill(pid_t(jog.processId()), SIGKILL);  // the station dies: no stop, the set point stays
        QVERIFY(jog.waitForFinished(5000));
        QVERIFY(statusShows(QStringLiteral("FAULT  fault code 2"), 5000));  // the peer's watchdog
        QCOMPARE(peerValue(QStringLiteral("rate_command")), 90.0);          // stale
        const Run refused = table({QStringLiteral("enable")});
        QCOMPARE(refused.code, 3);
        QVERIFY2(refused.err.startsWith(QStringLiteral("imualign table: drive fault code 2 while waiting until enabled on axis 0")),
                 qPrintable(refused.err));
        QVERIFY(statusShows(QStringLiteral("rate 0.0000 deg/s"), 5000));  // braked to rest by the watchdog
        const Run reset = table({QStringLiteral("reset")});
        QCOMPARE(reset.code, 0);
        QVERIFY2(!reset.out.contains(QStringLiteral("FAULT")), qPrintable(reset.out));
        const Run e = table({QStringLiteral("enable")});
        QCOMPARE(e.code, 0);
        QCOMPARE(peerValue(QStringLiteral("rate_command")), 0.0);
        // Were the set point still 90 the drive would be turning now: it resumes it on enable.
        QVERIFY(!statusShows(QStringLiteral("in-motion"), 1000));
        QCOMPARE(table({QStringLiteral("disable")}).code, 0);
    }
    void stop_confirmedByTheMeasuredRate()
    {
        ModbusRateTable t(options());
        QVERIFY(t.connect().ok());
        QElapsedTimer clock;
        clock.start();
        QVERIFY(t.enable(0).ok());
        const qint64 enable_ms = clock.elapsed();
        QVERIFY(t.setRunActive(true).ok());
        QVERIFY(t.commandRate(0, 60, 200).ok());
        QVERIFY(t.awaitState(0, Awaited::AtRate, 5000).ok());
        clock.restart();
        const Status s = t.stopAll();
        const qint64 stop_ms = clock.elapsed();
        QVERIFY2(s.ok(), s.ok() ? "" : s.error().message().c_str());
        const Outcome<TableState> st = t.readState(0);
        QVERIFY(st.ok());
        QVERIFY(std::fabs(st.value().measured_rate_dps) <= 0.05 && !st.value().enabled);
        qInfo("coil peer (400 ms enable, 5 ms status): enable confirmed after %lld ms; stop from 60 deg/s at 200 deg/s^2 "
              "confirmed after %lld ms (ideal 300 ms)", enable_ms, stop_ms);
        QVERIFY2(enable_ms >= 400 && stop_ms >= 280, qPrintable(QStringLiteral("%1 %2").arg(enable_ms).arg(stop_ms)));
    }
};

QTEST_GUILESS_MAIN(TstCoilTablePeer)
#include "tst_coil_table_peer.moc"
