// `imualign record` against simulated IMUs (an imualign-sim child process)
// over real ptys: readable recordings with every sample, and a unit unplugged
// mid-capture ends the command with exit 3 naming the slot.
#include "cli_runner.h"

#include "imualign/devices/recording.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using imualign::test::runCli;
using namespace imualign::devices;

namespace {

// Starts imualign-sim with IMUs in dir; returns once it printed every "imu K on" line.
bool startSim(QProcess &sim, const QString &dir, int units, const QStringList &extra = {})
{
    sim.start(QStringLiteral(IMUALIGN_SIM), QStringList{"--imu-ports", dir, "--units", QString::number(units)} + extra);
    int seen = 0;
    while (seen < units && sim.waitForReadyRead(10000))
        while (sim.canReadLine())
            seen += sim.readLine().startsWith("imu ") ? 1 : 0;
    return seen == units;
}

QString writeStation(const QString &dir, int units, bool fixture = true)
{
    QJsonArray slots_json;
    for (int k = 0; k < units; ++k)
        slots_json.append(QJsonObject{{"port", dir + QStringLiteral("/imu%1").arg(k)}});
    QJsonObject o{{"version", 1},
                  {"name", "test station"},
                  {"table", QJsonObject{{"transport", "tcp"},
                                        {"tcp", QJsonObject{{"host", "127.0.0.1"}, {"port", 1502}}},
                                        {"register_map", "builtin"}}},
                  {"limits", QJsonObject{{"max_rate_dps", 300}, {"max_accel_dps2", 200}, {"imu_range_dps", 450}}}};
    if (fixture)
        o["fixture"] = QJsonObject{{"id", "fx-test"}, {"slots", slots_json}};
    const QString path = dir + (fixture ? "/station.json" : "/bare.json");
    QFile f(path);
    f.open(QIODevice::WriteOnly);
    f.write(QJsonDocument(o).toJson());
    return path;
}

}  // namespace

class TstCliRecord : public QObject {
    Q_OBJECT

private slots:
    void capture_everySlotRecorded()
    {
        QTemporaryDir dir;
        QProcess sim;
        QVERIFY(startSim(sim, dir.path(), 2));
        const auto r = runCli({"record", "--station", writeStation(dir.path(), 2), "--seconds", "1", "--out", dir.path(), "--json"});
        sim.terminate();
        sim.waitForFinished(5000);
        QCOMPARE(r.exit_code, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        const QJsonArray slots_json = o["slots"].toArray();
        QCOMPARE(slots_json.size(), 2);
        for (const auto &v : slots_json) {
            const QJsonObject s = v.toObject();
            QString error;
            const auto rec = readRecording(s["file"].toString(), &error);
            QVERIFY2(rec, qPrintable(error));
            QVERIFY2(rec->damage.isEmpty(), qPrintable(rec->damage));
            QCOMPARE(qint64(rec->samples.size()), s["samples"].toInteger());
            QVERIFY2(rec->samples.size() > 2000 && rec->samples.size() < 3000, qPrintable(QString::number(rec->samples.size())));
            QCOMPARE(s["dropped_frames"].toInteger(), qint64(0));
            QCOMPARE(rec->metadata["slot"].toInt(), s["slot"].toInt());
            for (std::size_t k = 1; k < rec->samples.size(); ++k)
                QCOMPARE(rec->samples[k].device_sequence, rec->samples[k - 1].device_sequence + 1);
            QFile f(s["file"].toString());
            QVERIFY(f.open(QIODevice::ReadOnly));
            QCOMPARE(QString::fromLatin1(QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256).toHex()),
                     s["sha256"].toString());
        }
    }

    void unpluggedMidCapture_exit3NamingTheSlot()
    {
        QTemporaryDir dir;
        QProcess sim;
        QVERIFY(startSim(sim, dir.path(), 2, {"--imu-unplug", "1:1.5"}));
        const auto r = runCli({"record", "--station", writeStation(dir.path(), 2), "--seconds", "5", "--out", dir.path()});
        sim.terminate();
        sim.waitForFinished(5000);
        QCOMPARE(r.exit_code, 3);
        QVERIFY2(r.err.contains("slot 2") && r.err.contains("vanished"), qPrintable(r.err));  // unit index 1, the second slot
        QCOMPARE(r.err.count('\n'), 1);
        // What was captured up to the fault is readable.
        const QStringList dirs = QDir(dir.path()).entryList({"record-*"}, QDir::Dirs);
        QCOMPARE(dirs.size(), 1);
        QString error;
        const auto rec = readRecording(dir.path() + "/" + dirs[0] + "/slot0.imr", &error);
        QVERIFY2(rec, qPrintable(error));
        QVERIFY(rec->damage.isEmpty());
        QVERIFY(rec->samples.size() > 0);
    }

    void badUsage_exit2_missingPort_exit3()
    {
        QTemporaryDir dir;
        auto r = runCli({"record", "--station", writeStation(dir.path(), 2, false), "--seconds", "1"});
        QCOMPARE(r.exit_code, 2);
        QVERIFY(r.err.contains("has no fixture section"));
        r = runCli({"record", "--station", writeStation(dir.path(), 2), "--seconds", "-1"});
        QCOMPARE(r.exit_code, 2);
        QVERIFY(r.err.contains("--seconds: '-1'"));
        r = runCli({"record", "--station", dir.path() + "/nope.json", "--seconds", "1"});
        QCOMPARE(r.exit_code, 2);
        QVERIFY(r.err.contains("cannot read"));
        r = runCli({"record", "--station", writeStation(dir.path(), 2), "--seconds", "1", "--out", dir.path()});  // no sim running
        QCOMPARE(r.exit_code, 3);
        QVERIFY2(r.err.contains("cannot open IMU port"), qPrintable(r.err));
        QVERIFY(r.out.isEmpty());
    }
};

QTEST_GUILESS_MAIN(TstCliRecord)
#include "tst_cli_record.moc"
