// imualign-sim's simulated chamber as a child process: --chamber-tcp on its
// own port, scaled time (a heating step in about a second), the units' masses
// lagging the air, the fault option, and option errors (exit 2, one line).
#include "sim_process.h"
#include "imualign/core/imu_model.h"
#include "imualign/devices/imu_reader.h"
#include "imualign/devices/modbus_chamber.h"
#include "imualign/devices/sim_chamber_registers.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QTemporaryDir>

#include <QProcess>
#include <QRegularExpression>
#include <QTest>

#include <chrono>
#include <cmath>
#include <csignal>
#include <thread>

using namespace imualign;
using namespace imualign::devices;
using imualign::test::SimProcess;

namespace {

ModbusChamberOptions options(int port)
{
    ModbusChamberOptions o;
    o.link.port = port;
    o.link.response_timeout_ms = 200;
    o.link.retries = 1;
    o.map = defaultChamberMap();
    o.limits = {-40, 85, 5, 23};
    return o;
}

// The next line of the simulator's output that starts with `prefix` (5 s at most).
QString lineStartingWith(QProcess &p, const QString &prefix)
{
    for (;;) {
        while (p.canReadLine()) {
            const QString line = QString::fromUtf8(p.readLine()).trimmed();
            if (line.startsWith(prefix))
                return line;
        }
        if (!p.waitForReadyRead(5000))
            return {};
    }
}

Eigen::Matrix3d matrixOf(const QJsonValue &v)
{
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            m(i, j) = v.toArray()[i].toArray()[j].toDouble();
    return m;
}

Eigen::Vector3d vectorOf(const QJsonValue &v)
{
    return {v.toArray()[0].toDouble(), v.toArray()[1].toDouble(), v.toArray()[2].toDouble()};
}

// Unit 0 of the simulator's truth file as an ImuTruth (its thermal part).
ImuTruth truthOf(const QString &path)
{
    QFile f(path);
    f.open(QIODevice::ReadOnly);
    const QJsonObject u = QJsonDocument::fromJson(f.readAll()).object().value(QStringLiteral("units")).toArray()[0].toObject();
    ImuTruth t;
    t.M = matrixOf(u.value(QStringLiteral("M_true")));
    t.M_per_c = matrixOf(u.value(QStringLiteral("M_per_c")));
    t.M_per_c2 = matrixOf(u.value(QStringLiteral("M_per_c2")));
    t.bias_dps = vectorOf(u.value(QStringLiteral("bias_dps")));
    t.bias_per_c = vectorOf(u.value(QStringLiteral("bias_per_c")));
    t.bias_per_c2 = vectorOf(u.value(QStringLiteral("bias_per_c2")));
    t.reference_temperature_c = u.value(QStringLiteral("reference_temperature_c")).toDouble();
    return t;
}

// Mean gyro output and temperature of the next `n` samples the reader takes (deadline 5 s).
std::pair<Eigen::Vector3d, double> meanOfNext(ImuReader &r, std::size_t n)
{
    r.buffer().take();  // from now on
    std::vector<ImuSample> got;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (got.size() < n && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));  // draining the reader's buffer, deadline above
        const std::vector<ImuSample> b = r.buffer().take();
        got.insert(got.end(), b.begin(), b.end());
    }
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    double t = 0;
    for (const ImuSample &s : got) {
        g += s.gyro_dps;
        t += s.temperature_c;
    }
    return {g / double(std::max<std::size_t>(1, got.size())), got.size() >= n ? t / double(got.size()) : NAN};
}

}  // namespace

class TstSimChamber : public QObject {
    Q_OBJECT
private slots:
    void executable_servesAChamberInScaledTime()
    {
        SimProcess sim;
        QVERIFY2(sim.start({QStringLiteral("--chamber-tcp"), QStringLiteral("127.0.0.1:0"), QStringLiteral("--chamber-time-scale"),
                            QStringLiteral("600"), QStringLiteral("--chamber-unit-tau-s"), QStringLiteral("200,2000")},
                           QStringLiteral("chamber listening on ")),
                 qPrintable(sim.line + QString::fromUtf8(sim.p.readAllStandardError())));
        QVERIFY2(sim.line.endsWith(QStringLiteral("(time scale 600)")), qPrintable(sim.line));
        ModbusChamber chamber(options(sim.port()));
        const Outcome<std::string> id = chamber.connect();
        QVERIFY2(id.ok(), id.ok() ? "" : id.error().message().c_str());
        QVERIFY(chamber.setSetPoint(50).ok());
        // 120 s of air time constant at x600: 50 C within a few real seconds (polled, with a deadline).
        ModbusLink units(options(sim.port()).link);
        QVERIFY(units.open().ok());
        std::vector<std::uint16_t> unit_raw;
        double air = 0;
        for (auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
             air < 49.5 && std::chrono::steady_clock::now() < deadline;) {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));  // polling the device, deadline above
            const Outcome<ChamberState> s = chamber.read();
            QVERIFY2(s.ok(), s.ok() ? "" : s.error().message().c_str());
            air = s.value().process_c;
            const auto u = units.read(RegisterKind::Input, sim::kChamberUnitBase, 2, "unit temperatures");
            QVERIFY(u.ok());
            unit_raw = u.value();
        }
        QVERIFY2(air >= 49.5, qPrintable(QString::number(air)));
        const double light = std::int16_t(unit_raw[0]) * sim::kChamberUnitScale;
        const double heavy = std::int16_t(unit_raw[1]) * sim::kChamberUnitScale;
        QVERIFY2(light > heavy && heavy > 23 && light < air, qPrintable(QStringLiteral("%1 %2").arg(light).arg(heavy)));
        ::kill(pid_t(sim.p.processId()), SIGTERM);
        QVERIFY(sim.p.waitForFinished(5000));
        QCOMPARE(sim.p.exitCode(), 0);
    }
    void noReplyOption_connectIsATimeout()
    {
        SimProcess sim;
        QVERIFY(sim.start({QStringLiteral("--chamber-tcp"), QStringLiteral("127.0.0.1:0"), QStringLiteral("--chamber-no-reply")}, QStringLiteral("chamber listening on ")));
        ModbusChamber chamber(options(sim.port()));
        const Outcome<std::string> id = chamber.connect();
        QVERIFY(!id.ok());
        QCOMPARE(id.error().code, DeviceError::Code::Timeout);
        QVERIFY2(QString::fromStdString(id.error().message()).contains("reading model_id at input 0"), id.error().message().c_str());
    }
    // --chamber-alarm-at: no alarm before a set point is written (however long
    // the chamber waits), then the alarm S chamber seconds after the first
    // write: the controller stops and latches code 3, and still takes a set point.
    void alarmAtOption_raisesTheAlarmAfterTheFirstSetPoint()
    {
        SimProcess sim;
        QVERIFY2(sim.start({QStringLiteral("--chamber-tcp"), QStringLiteral("127.0.0.1:0"), QStringLiteral("--chamber-time-scale"),
                            QStringLiteral("1000"), QStringLiteral("--chamber-alarm-at"), QStringLiteral("500")},
                           QStringLiteral("chamber listening on ")),
                 qPrintable(sim.line + QString::fromUtf8(sim.p.readAllStandardError())));
        ModbusChamber chamber(options(sim.port()));
        QVERIFY(chamber.connect().ok());
        QVERIFY(chamber.setRunning(true).ok());
        // 1000 chamber seconds pass without a set point written: no alarm (polled, deadline 5 s).
        const Outcome<ChamberState> first = chamber.read();
        QVERIFY(first.ok());
        const auto elapsed = std::chrono::steady_clock::now();
        while (std::chrono::steady_clock::now() - elapsed < std::chrono::seconds(1)) {
            std::this_thread::sleep_for(std::chrono::milliseconds(100));  // watching the device for a second of chamber time x1000
            const Outcome<ChamberState> s = chamber.read();
            QVERIFY(s.ok());
            QVERIFY2(!s.value().alarm && s.value().alarm_code == 0, "an alarm before any set point was written");
        }
        QVERIFY(chamber.setSetPoint(30).ok());
        const auto written = std::chrono::steady_clock::now();
        ChamberState st;
        for (auto deadline = written + std::chrono::seconds(5); !st.alarm && std::chrono::steady_clock::now() < deadline;) {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));  // polling the device, deadline above
            const Outcome<ChamberState> s = chamber.read();
            QVERIFY(s.ok());
            st = s.value();
        }
        const double after_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - written).count();
        QVERIFY2(st.alarm && st.alarm_code == 3 && !st.running, qPrintable(QString::fromStdString(st.problem())));
        QVERIFY2(after_s > 0.4, qPrintable(QString::number(after_s)));  // 500 chamber s at x1000, not at once
        QVERIFY(chamber.goSafe().ok());  // the safe set point is taken, the alarm stays latched
        const Outcome<ChamberState> safe = chamber.read();
        QVERIFY(safe.ok());
        QCOMPARE(safe.value().set_point_c, 23.0);
        QVERIFY(safe.value().alarm && !safe.value().running);
    }
    // The IMUs sit in the chamber (issue 21): each takes its own unit mass's
    // temperature (a light and a heavy one part while heating), and a unit's
    // output at rest moves with it by its truth's biasAt(T).
    void imusInTheChamber_followTheirUnitMassAndBiasAt()
    {
        QTemporaryDir dir;
        const QString truth = dir.filePath(QStringLiteral("truth.json"));
        SimProcess sim;
        QVERIFY2(sim.start({QStringLiteral("--chamber-tcp"), QStringLiteral("127.0.0.1:0"), QStringLiteral("--chamber-time-scale"),
                            QStringLiteral("600"), QStringLiteral("--chamber-air-tau-s"), QStringLiteral("30"),
                            QStringLiteral("--chamber-unit-tau-s"), QStringLiteral("60,900"), QStringLiteral("--imu-ports"), dir.path(),
                            QStringLiteral("--units"), QStringLiteral("2"), QStringLiteral("--imu-seed"), QStringLiteral("11"),
                            QStringLiteral("--truth"), truth, QStringLiteral("--imu-bias-per-c"), QStringLiteral("0.005"),
                            QStringLiteral("--arw"), QStringLiteral("0.01"), QStringLiteral("--bias-instability"), QStringLiteral("0"),
                            QStringLiteral("--latitude-deg"), QStringLiteral("none")},
                           QStringLiteral("chamber listening on ")),
                 qPrintable(sim.line + QString::fromUtf8(sim.p.readAllStandardError())));
        std::vector<std::unique_ptr<ImuReader>> readers;
        for (const QString &prefix : {QStringLiteral("imu 0 on "), QStringLiteral("imu 1 on ")}) {
            const QString line = lineStartingWith(sim.p, prefix);
            QVERIFY2(!line.isEmpty(), qPrintable(QString::fromUtf8(sim.p.readAllStandardError())));
            ImuPortSettings ps;
            ps.port_path = line.mid(prefix.size());
            ps.buffer_capacity = 1 << 18;
            readers.push_back(std::make_unique<ImuReader>(ps));
            QSignalSpy opened(readers.back().get(), &ImuReader::opened);
            readers.back()->start();
            QVERIFY(opened.wait(5000));
        }
        const ImuTruth t = truthOf(truth);
        // The chamber's default spreads of M (5e-5 /C, 2e-7 /C^2) and the given bias spread were drawn.
        QVERIFY(t.M_per_c.cwiseAbs().maxCoeff() > 0 && t.M_per_c.cwiseAbs().maxCoeff() <= 5e-5);
        QVERIFY(t.M_per_c2.cwiseAbs().maxCoeff() > 0 && t.M_per_c2.cwiseAbs().maxCoeff() <= 2e-7);
        QVERIFY(t.bias_per_c.cwiseAbs().maxCoeff() <= 0.005);
        const auto [cold_dps, cold_c] = meanOfNext(*readers[0], 1200);
        QVERIFY2(std::abs(cold_c - 23) < 0.2, qPrintable(QString::number(cold_c)));  // the chamber's ambient

        ModbusChamber chamber(options(sim.port()));
        QVERIFY(chamber.connect().ok());
        QVERIFY(chamber.setSetPoint(80).ok());
        // x600: the light unit's 60 s are 0.1 s, the heavy one's 900 s are 1.5 s.
        ModbusLink masses(options(sim.port()).link);
        QVERIFY(masses.open().ok());
        double light = cold_c, heavy = cold_c, heavy_mass = 0;
        for (auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
             std::chrono::steady_clock::now() < deadline && !(light > 79.9);) {
            const double before = light;
            light = meanOfNext(*readers[0], 25).second;
            heavy = meanOfNext(*readers[1], 25).second;
            const auto u = masses.read(RegisterKind::Input, sim::kChamberUnitBase, 2, "unit temperatures");
            QVERIFY(u.ok());
            heavy_mass = std::int16_t(u.value()[1]) * sim::kChamberUnitScale;
            QVERIFY2(light >= before - 0.05 && light <= 80.05, qPrintable(QStringLiteral("%1 after %2").arg(light).arg(before)));
        }
        QVERIFY2(light > 79.9, qPrintable(QStringLiteral("light unit %1 C").arg(light)));
        // The heavy unit lags as its mass does (the air is at 80 C by now).
        QVERIFY2(heavy < 75 && std::abs(heavy - heavy_mass) < 5,
                 qPrintable(QStringLiteral("heavy unit %1 C, its mass %2 C").arg(heavy).arg(heavy_mass)));
        const auto [hot_dps, hot_c] = meanOfNext(*readers[0], 1200);
        const auto u = masses.read(RegisterKind::Input, sim::kChamberUnitBase, 1, "unit temperature");
        QVERIFY(u.ok());
        QVERIFY2(std::abs(hot_c - std::int16_t(u.value()[0]) * sim::kChamberUnitScale) < 0.05, qPrintable(QString::number(hot_c)));
        // At rest (no table, no Earth rate) the output is the bias: it moved by biasAt(hot) - biasAt(cold).
        const Eigen::Vector3d expected = t.biasAt(hot_c) - t.biasAt(cold_c);
        const Eigen::Vector3d measured = hot_dps - cold_dps;
        QVERIFY2(expected.cwiseAbs().maxCoeff() > 0.05, "the seed draws a bias coefficient too small to see");
        QVERIFY2((measured - expected).cwiseAbs().maxCoeff() < 2e-3,
                 qPrintable(QStringLiteral("measured %1 %2 %3, expected %4 %5 %6")
                                .arg(measured[0]).arg(measured[1]).arg(measured[2]).arg(expected[0]).arg(expected[1]).arg(expected[2])));
        for (auto &r : readers)
            r->stop();
    }
    void badOptions_exit2WithOneLine_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("text");
        const QString tcp = QStringLiteral("--chamber-tcp");
        QTest::newRow("time scale") << QStringList{tcp, QStringLiteral("127.0.0.1:0"), QStringLiteral("--chamber-time-scale"), QStringLiteral("0")}
                                    << "--chamber-time-scale: '0' must be a number in [1, 100000]";
        QTest::newRow("no server") << QStringList{QStringLiteral("--chamber-time-scale"), QStringLiteral("10")}
                                   << "--chamber-time-scale needs --chamber-tcp";
        QTest::newRow("unit tau") << QStringList{tcp, QStringLiteral("127.0.0.1:0"), QStringLiteral("--chamber-unit-tau-s"), QStringLiteral("300,x")}
                                  << "--chamber-unit-tau-s: '300,x' must be 1 to 16 numbers in [1, 1e6], comma-separated";
        QTest::newRow("map") << QStringList{tcp, QStringLiteral("127.0.0.1:0"), QStringLiteral("--chamber-map"), QStringLiteral("/nonexistent.json")}
                             << "--chamber-map: chamber map /nonexistent.json: ";
        QTest::newRow("alarm at") << QStringList{tcp, QStringLiteral("127.0.0.1:0"), QStringLiteral("--chamber-alarm-at"), QStringLiteral("-1")}
                                  << "--chamber-alarm-at: '-1' must be a number in [0, 1e+07]";
        QTest::newRow("alarm without a chamber") << QStringList{QStringLiteral("--chamber-alarm-at"), QStringLiteral("10")}
                                                 << "--chamber-alarm-at needs --chamber-tcp";
        QTest::newRow("address") << QStringList{tcp, QStringLiteral("localhost")} << "--chamber-tcp: 'localhost' is not HOST:PORT";
        QTest::newRow("self-heating in a chamber")
            << QStringList{tcp, QStringLiteral("127.0.0.1:0"), QStringLiteral("--imu-ports"), QStringLiteral("/tmp"), QStringLiteral("--temp-rise-c"), QStringLiteral("5")}
            << "--temp-rise-c: with --chamber-tcp the IMUs take the chamber's unit temperatures";
        QTest::newRow("a mass per IMU")
            << QStringList{tcp, QStringLiteral("127.0.0.1:0"), QStringLiteral("--imu-ports"), QStringLiteral("/tmp"), QStringLiteral("--units"),
                           QStringLiteral("3"), QStringLiteral("--chamber-unit-tau-s"), QStringLiteral("600,600")}
            << "--chamber-unit-tau-s gives 2 unit masses but --units is 3: give one per IMU";
        QTest::newRow("spread") << QStringList{tcp, QStringLiteral("127.0.0.1:0"), QStringLiteral("--imu-ports"), QStringLiteral("/tmp"),
                                              QStringLiteral("--imu-m-per-c"), QStringLiteral("1")}
                                << "--imu-m-per-c: '1' must be a number in [0, 0.01]";
    }
    void badOptions_exit2WithOneLine()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, text);
        QProcess p;
        p.start(QStringLiteral(IMUALIGN_SIM), args);
        QVERIFY(p.waitForFinished(10000));
        QCOMPARE(p.exitCode(), 2);
        const QString err = QString::fromUtf8(p.readAllStandardError());
        QVERIFY2(err.startsWith("imualign-sim: " + text), qPrintable(err));
        QCOMPARE(err.count(QLatin1Char('\n')), 1);
    }
};

QTEST_GUILESS_MAIN(TstSimChamber)
#include "tst_sim_chamber.moc"
