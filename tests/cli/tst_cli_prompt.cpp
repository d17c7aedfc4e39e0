// A human-paced operator at a real (not simulated) station: imualign run
// against imualign-sim over its real transports (Modbus TCP on loopback, one
// pty per unit) with the CLI's own prompt on stdin, answered by this test after
// it remounted the simulated fixture (the simulator's mount register) like a
// person would. The run must pass after 120 s at the first prompt; the JSON
// prompt events carry the axis and the step; a run that ends early lists every
// unit with its reason; a text-line IMU off its declared rate is a stream fault.
#include "imualign/devices/modbus_link.h"
#include "imualign/devices/sim_registers.h"
#include "../devices/station_banner.h"
#include "cli_runner.h"

#include <QDir>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <optional>

using namespace imualign::devices;
using imualign::test::EventStream;

namespace {

// imualign-sim as a child with its table on a free TCP port and its IMUs on ptys.
struct SimChild {
    QProcess proc;
    int port = 0;
    QStringList imus;

    // At real-time priority where permitted (chrt): on a loaded machine a
    // starved simulator sends a second of frames late, which the run rightly
    // takes for a silent unit; the readers under test raise their own priority.
    // A 5 s controller watchdog: the station's heartbeat is not under test here
    // (on a machine at load 20 its thread was late by more than the default 0.5 s).
    bool start(const QString &dir, int units, const QStringList &extra)
    {
        proc.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        const QStringList args = QStringList{QStringLiteral(IMUALIGN_SIM), "--modbus-tcp", "127.0.0.1:0", "--imu-ports", dir, "--units",
                                             QString::number(units), "--imu-seed", "5", "--watchdog-ms", "5000"} + extra;
        QProcess probe;
        probe.start(QStringLiteral("chrt"), {"--fifo", "30", "true"});
        if (probe.waitForFinished(5000) && probe.exitStatus() == QProcess::NormalExit && probe.exitCode() == 0)
            proc.start(QStringLiteral("chrt"), QStringList{"--fifo", "30"} + args);
        else
            proc.start(args.first(), args.mid(1));
        return imualign::test::readStationBanner(proc, units, 15000, port, imus);
    }
    ~SimChild()
    {
        proc.terminate();
        if (!proc.waitForFinished(5000))
            proc.kill();
        proc.waitForFinished(2000);
    }
    // The operator turns the fixture: the simulated IMUs sense the table about it.
    bool mount(const QString &axis)
    {
        ModbusSettings s;
        s.port = port;
        ModbusLink link(s);
        return link.open() && link.write(RegisterKind::Holding, sim::kSimMount, {sim::mountCode(axis.toStdString())}, "sim_mount");
    }
};

QString writeStation(const QString &dir, int port, const QStringList &imus, const QJsonObject &slot_keys)
{
    QJsonArray slot_list;
    for (const QString &p : imus) {
        QJsonObject s = slot_keys;
        s["port"] = p;
        slot_list.append(s);
    }
    const QJsonObject station{
        {"version", 1},
        {"name", "prompt test station"},
        {"table", QJsonObject{{"transport", "tcp"},
                              {"tcp", QJsonObject{{"host", "127.0.0.1"}, {"port", port}}},
                              {"register_map", QStringLiteral(IMUALIGN_RESOURCES "/maps/imualign-sim.json")}}},
        {"limits", QJsonObject{{"max_rate_dps", 300}, {"max_accel_dps2", 200}, {"imu_range_dps", 450}}},
        {"fixture", QJsonObject{{"id", "fx-prompt"}, {"slots", slot_list}}}};
    const QString path = QDir(dir).filePath(QStringLiteral("station.json"));
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return {};
    f.write(QJsonDocument(station).toJson());
    return path;
}


const QJsonObject kBinarySlot{{"decoder", "binary"}, {"rate_hz", 820}};

}  // namespace

class TstCliPrompt : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;

private slots:
    // The operator takes 120 s at the first mount prompt (longer than the
    // readers' buffers hold at this rate: 65536 samples = 80 s at 820 Hz); the
    // samples of the prompt are drained and counted, none is lost, the run passes.
    void operatorWaits120sAtThePrompt_runPasses()
    {
        // CTest runs this slot as its own entry (tst_cli_prompt_wait, outside
        // the transport lock: it is idle for two minutes); the other entry
        // runs every other slot.
        if (qEnvironmentVariableIsSet("IMUALIGN_TEST_SKIP_OPERATOR_WAIT"))
            QSKIP("runs as the CTest entry tst_cli_prompt_wait");
        QTemporaryDir dir;
        SimChild sim;
        QVERIFY(sim.start(dir.path(), 2, {"--imu-rate-hz", "820"}));
        const QString station = writeStation(dir.path(), sim.port, sim.imus, kBinarySlot);
        EventStream run;
        run.start({"run", "--station", station, "--profile", "short", "--units", "P1,P2", "--json", "--db",
                   tmp_.filePath(QStringLiteral("wait.sqlite"))});
        int prompts = 0;
        QElapsedTimer waited;
        for (;;) {
            const std::optional<QJsonObject> e = run.next(120000);
            QVERIFY2(e, qPrintable(run.err));
            const QString kind = e->value("event").toString();
            if (kind == QLatin1String("result"))
                break;
            if (kind != QLatin1String("prompt"))
                continue;
            ++prompts;
            const QString axis = e->value("fixture_axis_up").toString();
            QVERIFY2(sim.mount(axis), qPrintable(axis));
            if (prompts == 1) {
                QCOMPARE(axis, QStringLiteral("+z"));
                QCOMPARE(e->value("step").toInt(), 1);
                QCOMPARE(e->value("step_index").toInt(), 0);
                // 120 s by the clock, the run still waiting (no event but none expected).
                waited.start();
                while (waited.elapsed() < 120000) {
                    const std::optional<QJsonObject> more = run.next(int(120000 - waited.elapsed()));
                    QVERIFY2(!more, more ? QJsonDocument(*more).toJson().constData() : "");
                    QVERIFY(run.proc.state() == QProcess::Running);
                }
            }
            run.proc.write("\n");
        }
        const int rc = run.finish(60000);
        const QJsonObject result = run.events.last();
        for (const QJsonValue &u : result.value("units").toArray())
            qInfo("slot %d: verdict %s, dropped fraction %g, reasons %s", u["slot"].toInt(), qPrintable(u["verdict"].toString()),
                  u["dropped_fraction"].toDouble(), QJsonDocument(u["reasons"].toArray()).toJson(QJsonDocument::Compact).constData());
        QVERIFY2(rc == 0, qPrintable(QStringLiteral("exit %1: %2").arg(rc).arg(result.value("message").toString())));
        QCOMPARE(prompts, 3);
        QCOMPARE(result.value("status").toString(), QStringLiteral("passed"));
        const QJsonArray streams = result.value("streams").toArray();
        QCOMPARE(streams.size(), 2);
        for (const QJsonValue &s : streams) {
            const double drained = s["samples_drained_in_prompts"].toDouble();
            qInfo("slot %d: %.0f frames, %.0f samples drained during the prompts, %.0f lost in windows, %.0f dropped frames, "
                  "measured %.1f Hz",
                  s["slot"].toInt(), s["frames_ok"].toDouble(), drained, s["samples_lost"].toDouble(), s["dropped_frames"].toDouble(),
                  s["measured_rate_hz"].toDouble());
            QVERIFY2(drained > 0.95 * 120 * 820, qPrintable(QString::number(drained)));
            QCOMPARE(s["samples_lost"].toDouble(), 0.0);
            QVERIFY(std::abs(s["measured_rate_hz"].toDouble() - 820) < 0.02 * 820);
        }
        for (const QJsonValue &u : result.value("units").toArray())
            QCOMPARE(u["verdict"].toString(), QStringLiteral("pass"));
    }

    // The prompt events name the axis and the step; aborting at the second
    // prompt ends the run early, and its result still lists every unit with why.
    void abortAtSecondPrompt_resultListsEveryUnitWithItsReason()
    {
        QTemporaryDir dir;
        SimChild sim;
        QVERIFY(sim.start(dir.path(), 2, {"--imu-rate-hz", "820"}));
        const QString station = writeStation(dir.path(), sim.port, sim.imus, kBinarySlot);
        EventStream run;
        run.start({"run", "--station", station, "--profile", "short", "--units", "Q1,Q2", "--json", "--db",
                   tmp_.filePath(QStringLiteral("abort.sqlite"))});
        std::optional<QJsonObject> p = run.until(QStringLiteral("prompt"), 60000);
        QVERIFY2(p, qPrintable(run.err));
        QCOMPARE(p->value("fixture_axis_up").toString(), QStringLiteral("+z"));
        QCOMPARE(p->value("window").toInt(), 1);
        QVERIFY(sim.mount(QStringLiteral("+z")));
        run.proc.write("\n");
        p = run.until(QStringLiteral("prompt"), 120000);
        QVERIFY2(p, qPrintable(run.err));
        // Step 3 of the short profile (index 2) is the +x calibration; its
        // first window is the 7th (4 + 2 windows about +z before it).
        QCOMPARE(p->value("fixture_axis_up").toString(), QStringLiteral("+x"));
        QCOMPARE(p->value("step").toInt(), 3);
        QCOMPARE(p->value("step_index").toInt(), 2);
        QCOMPARE(p->value("window").toInt(), 7);
        QCOMPARE(p->value("windows").toInt(), 18);
        QVERIFY(p->value("text").toString().contains(QLatin1String("+X")));
        run.proc.write("abort\n");
        QCOMPARE(run.finish(60000), 3);
        const QJsonObject result = run.events.last();
        QCOMPARE(result.value("event").toString(), QStringLiteral("result"));
        QCOMPARE(result.value("status").toString(), QStringLiteral("aborted"));
        const QJsonArray units = result.value("units").toArray();
        QCOMPARE(units.size(), 2);
        for (int k = 0; k < 2; ++k) {
            QCOMPARE(units[k]["slot"].toInt(), k);
            QCOMPARE(units[k]["serial"].toString(), QStringLiteral("Q%1").arg(k + 1));
            // not_judged with why the run ended; or, when the unit had failed on
            // its own before the abort (a loaded machine), fail with its reason.
            const QString verdict = units[k]["verdict"].toString(), why = units[k]["reasons"][0].toString();
            QVERIFY2(verdict == QLatin1String("not_judged") || verdict == QLatin1String("fail"), qPrintable(verdict));
            if (verdict == QLatin1String("not_judged"))
                QVERIFY2(why.startsWith(QLatin1String("the run ended before this unit was judged: aborted by the operator")), qPrintable(why));
            else
                QVERIFY2(!why.isEmpty() && !why.startsWith(QLatin1String("the run ended")), qPrintable(why));
            QVERIFY(!units[k]["has_matrix"].toBool());
        }
    }

    // Text lines at 1030 Hz where the station declares 1000: the run faults in
    // preflight naming the slot and both rates (exit 3), nothing calibrated.
    void textLineRateOffByThreePercent_runFaultsNamingSlotAndRates()
    {
        QTemporaryDir dir;
        SimChild sim;
        QVERIFY(sim.start(dir.path(), 1, {"--imu-rate-hz", "1030", "--imu-format", "text"}));
        const QString station = writeStation(dir.path(), sim.port, sim.imus, QJsonObject{{"decoder", "text"}, {"rate_hz", 1000}});
        EventStream run;
        run.start({"run", "--station", station, "--profile", "short", "--units", "R1", "--json", "--db",
                   tmp_.filePath(QStringLiteral("rate.sqlite"))});
        QCOMPARE(run.finish(60000), 3);
        QVERIFY2(run.err.contains(QLatin1String("slot 1: IMU port")) && run.err.contains(QLatin1String("declares rate_hz 1000 Hz")),
                 qPrintable(run.err));
        const QJsonObject result = run.events.last();
        QVERIFY(result.value("failure_codes").toArray().contains(QStringLiteral("unit_port")));
        QVERIFY(result.value("message").toString().contains(QRegularExpression(QStringLiteral("slot 1: IMU port .*: the stream runs at \\d+\\.\\d Hz, the station file declares rate_hz 1000 Hz"))));
        QCOMPARE(result.value("units").toArray().size(), 1);
    }
};

QTEST_GUILESS_MAIN(TstCliPrompt)
#include "tst_cli_prompt.moc"
