// `imualign run` with a thermal profile (issue 21), the real executables: a
// station without a chamber and a set point beyond the station's chamber are
// refused before anything opens (exit 2, the message naming the station and
// the key); on the simulated thermal station imualign-sim serves the chamber
// and the session connects and identifies it before the run starts (then a
// SIGTERM aborts the run: the engine's thermal phase is tested in tests/core).
#include "cli_runner.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <csignal>

using namespace imualign::test;

namespace {

const QString kSimStation = QStringLiteral(IMUALIGN_SOURCE_DIR "/resources/stations/sim.json");
const QString kThermalStation = QStringLiteral(IMUALIGN_SOURCE_DIR "/resources/stations/sim-thermal.json");

QString editedThermalProfile(const QString &dir, const QString &from, const QString &to)
{
    QFile in(QStringLiteral(IMUALIGN_SOURCE_DIR "/resources/profiles/thermal.json"));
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
};

QTEST_GUILESS_MAIN(TstCliRunThermal)
#include "tst_cli_run_thermal.moc"
