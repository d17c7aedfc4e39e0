// IMU streams as they come (issue 15): a slot's stream keys in the station
// file (each bad value names its key), the rate check, and text-line IMUs of
// the simulator at 1000 Hz, in rad/s and with swapped, negated axes, read over
// real ptys by the station's readers with the matching slot declaration.
#include "imualign/devices/imu_reader.h"
#include "imualign/devices/sim_imus.h"
#include "imualign/devices/station_config.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace imualign;
using namespace imualign::devices;

namespace {

QJsonObject stationWithSlot(const QJsonObject &slot)
{
    QFile f(QStringLiteral(IMUALIGN_RESOURCES_DIR "/stations/sim.json"));
    f.open(QIODevice::ReadOnly);
    QJsonObject o = QJsonDocument::fromJson(f.readAll()).object();
    QJsonObject fx = o.value("fixture").toObject();
    fx["slots"] = QJsonArray{QJsonObject{{"port", "/tmp/a"}}, slot};
    o["fixture"] = fx;
    return o;
}

Outcome<StationConfig> parse(const QJsonObject &o)
{
    return parseStationConfig(QJsonDocument(o).toJson(), QStringLiteral("s.json"), QStringLiteral(IMUALIGN_RESOURCES_DIR "/stations"));
}

// `count` samples at `rate_hz` device time, arriving at host_ns.
std::vector<ImuSample> batch(std::uint64_t &seq, double rate_hz, int count, bool device_time)
{
    std::vector<ImuSample> b(static_cast<std::size_t>(count));
    for (ImuSample &s : b) {
        s.device_sequence = seq;
        s.device_time_s = device_time ? double(seq) / rate_hz : 0;
        ++seq;
    }
    return b;
}

// Feeds a stream at true_hz to a check declaring declared_hz in 2 ms batches,
// every seventh batch held up 15 ms (a busy machine); returns the verdict.
StreamRateCheck::State runCheck(StreamRateCheck &c, double true_hz, bool device_time)
{
    std::uint64_t seq = 0;
    double emitted = 0;
    for (int k = 1; k <= 2000 && c.state() == StreamRateCheck::State::Measuring; ++k) {
        const double t = k * 0.002;
        const int due = int(t * true_hz) - int(emitted);
        emitted += due;
        const double delay = k % 7 == 0 ? 0.015 : 0.0002;
        c.add(batch(seq, true_hz, due, device_time), std::int64_t((t + delay) * 1e9));
    }
    return c.state();
}

std::unique_ptr<ImuReader> openReader(const std::string &path, const ImuPortSettings &base)
{
    ImuPortSettings s = base;
    s.port_path = QString::fromStdString(path);
    s.buffer_capacity = 1 << 20;
    auto r = std::make_unique<ImuReader>(s);
    QSignalSpy opened(r.get(), &ImuReader::opened);
    r->start();
    if (!opened.wait(5000))
        return nullptr;
    return r;
}

Eigen::Vector3d meanGyro(const std::vector<ImuSample> &v)
{
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    for (const ImuSample &s : v)
        m += s.gyro_dps;
    return v.empty() ? m : Eigen::Vector3d(m / double(v.size()));
}

}  // namespace

class TstSlotStream : public QObject {
    Q_OBJECT

private slots:
    void textSlot_readsEveryKey()
    {
        const Outcome<StationConfig> c = parse(stationWithSlot(QJsonObject{
            {"port", "/tmp/b"}, {"decoder", "text"}, {"rate_hz", 1000}, {"gyro_unit", "counts"}, {"gyro_scale_dps", 0.01},
            {"accel_unit", "m_s2"}, {"axes", "-y,x,z"}, {"columns", QJsonArray{"skip", "gx", "gy", "gz", "temp_c"}}}));
        QVERIFY2(c.ok(), c.ok() ? "" : c.error().message().c_str());
        const SlotStream &s = c.value().fixture_slots[1].stream;
        QCOMPARE(c.value().fixture_slots[1].decoder, QStringLiteral("text"));
        QCOMPARE(s.rate_hz, 1000.0);
        QCOMPARE(s.text.rate_hz, 1000.0);
        QCOMPARE(s.text.gyro_unit, TextFormat::GyroUnit::Counts);
        QCOMPARE(s.text.gyro_scale_dps, 0.01);
        QCOMPARE(s.text.accel_unit, TextFormat::AccelUnit::Mps2);
        QCOMPARE(s.axes.source, (std::array<int, 3>{1, 0, 2}));
        QCOMPARE(s.axes.sign, (std::array<int, 3>{-1, 1, 1}));
        QCOMPARE(s.text.columns.size(), std::size_t(5));
        QCOMPARE(s.text.columns[0], TextColumn::Skip);
        QCOMPARE(s.text.columns[4], TextColumn::TempC);
        // A binary slot: counts with its own scale, a declared rate to check.
        const Outcome<StationConfig> b = parse(stationWithSlot(QJsonObject{{"port", "/tmp/b"}, {"rate_hz", 2000}, {"gyro_scale_dps", 1e-5}}));
        QVERIFY(b.ok());
        QCOMPARE(b.value().fixture_slots[1].stream.scale.gyro_lsb_dps, 1e-5);
        QCOMPARE(b.value().fixture_slots[1].stream.rate_hz, 2000.0);
        QCOMPARE(b.value().fixture_slots[0].stream.rate_hz, 0.0);  // binary without rate_hz: not checked
    }

    void badSlotValue_namesItsKey_data()
    {
        QTest::addColumn<QJsonObject>("slot");
        QTest::addColumn<QString>("message");
        const QJsonObject text{{"port", "/tmp/b"}, {"decoder", "text"}, {"rate_hz", 1000}};
        auto with = [](QJsonObject o, const char *k, const QJsonValue &v) {
            o[QLatin1String(k)] = v;
            return o;
        };
        QJsonObject no_rate = text;
        no_rate.remove("rate_hz");
        QTest::newRow("text without rate") << no_rate << "missing key 'fixture.slots[1].rate_hz'";
        QTest::newRow("rate zero") << with(text, "rate_hz", 0) << "'fixture.slots[1].rate_hz' must be a number above 0";
        QTest::newRow("rate text") << with(text, "rate_hz", "fast") << "'fixture.slots[1].rate_hz' must be a number above 0";
        QTest::newRow("rate huge") << with(text, "rate_hz", 1e6) << "'fixture.slots[1].rate_hz' must be a number above 0 and at most 100000";
        QTest::newRow("gyro unit") << with(text, "gyro_unit", "deg") << "'fixture.slots[1].gyro_unit' must be \"dps\", \"rad_s\" or \"counts\"";
        QTest::newRow("counts without scale") << with(text, "gyro_unit", "counts") << "missing key 'fixture.slots[1].gyro_scale_dps'";
        QTest::newRow("scale negative") << with(with(text, "gyro_unit", "counts"), "gyro_scale_dps", -1)
                                        << "'fixture.slots[1].gyro_scale_dps' must be a number above 0";
        QTest::newRow("scale without counts") << with(text, "gyro_scale_dps", 0.1) << "'fixture.slots[1].gyro_scale_dps' is only for gyro_unit \"counts\"";
        QTest::newRow("binary in dps") << QJsonObject{{"port", "/tmp/b"}, {"gyro_unit", "dps"}}
                                       << "'fixture.slots[1].gyro_unit' must be \"counts\" for binary frames";
        QTest::newRow("accel unit") << with(text, "accel_unit", "mg") << "'fixture.slots[1].accel_unit' must be \"g\" or \"m_s2\"";
        QTest::newRow("axes repeated") << with(text, "axes", "x,x,z") << "'fixture.slots[1].axes' must name x, y and z once each";
        QTest::newRow("axes short") << with(text, "axes", "x,y") << "'fixture.slots[1].axes' must name x, y and z once each";
        QTest::newRow("axes four") << with(text, "axes", "x,y,z,x") << "'fixture.slots[1].axes' must name x, y and z once each";
        QTest::newRow("axes number") << with(text, "axes", 3) << "'fixture.slots[1].axes' must be a string";
        QTest::newRow("columns unknown") << with(text, "columns", QJsonArray{"gx", "gy", "gz", "yaw"})
                                         << "'fixture.slots[1].columns[3]' must be one of gx, gy, gz, ax, ay, az, temp_c, skip";
        QTest::newRow("columns no gz") << with(text, "columns", QJsonArray{"gx", "gy"}) << "'fixture.slots[1].columns' must name gx, gy and gz";
        QTest::newRow("columns twice") << with(text, "columns", QJsonArray{"gx", "gy", "gz", "gx"}) << "'fixture.slots[1].columns': 'gx' appears twice";
        QTest::newRow("columns part accel") << with(text, "columns", QJsonArray{"gx", "gy", "gz", "ax"})
                                            << "'fixture.slots[1].columns' must name all of ax, ay, az or none";
        QTest::newRow("columns binary") << QJsonObject{{"port", "/tmp/b"}, {"columns", QJsonArray{"gx", "gy", "gz"}}}
                                        << "'fixture.slots[1].columns' is only for text lines";
        QTest::newRow("decoder") << with(text, "decoder", "csv") << "'fixture.slots[1].decoder' must be \"binary\" or \"text\"";
        QTest::newRow("unknown key") << with(text, "rate", 1000) << "unknown key 'fixture.slots[1].rate'";
    }
    void badSlotValue_namesItsKey()
    {
        QFETCH(QJsonObject, slot);
        QFETCH(QString, message);
        const Outcome<StationConfig> c = parse(stationWithSlot(slot));
        QVERIFY(!c.ok());
        const QString got = QString::fromStdString(c.error().message());
        QVERIFY2(got.contains(message), qPrintable(got));
    }

    void rateCheck_decidesWithinTwoPercent_data()
    {
        QTest::addColumn<double>("true_hz");
        QTest::addColumn<bool>("device_time");
        QTest::addColumn<bool>("ok");
        for (const bool dev : {false, true}) {
            const char *how = dev ? "timestamps" : "arrival";
            QTest::newRow(qPrintable(QStringLiteral("%1 exact").arg(how))) << 1000.0 << dev << true;
            QTest::newRow(qPrintable(QStringLiteral("%1 +1.5 %").arg(how))) << 1015.0 << dev << true;
            QTest::newRow(qPrintable(QStringLiteral("%1 -1.5 %").arg(how))) << 985.0 << dev << true;
            QTest::newRow(qPrintable(QStringLiteral("%1 +3 %").arg(how))) << 1030.0 << dev << false;
            QTest::newRow(qPrintable(QStringLiteral("%1 -3 %").arg(how))) << 970.0 << dev << false;
            QTest::newRow(qPrintable(QStringLiteral("%1 2460 declared 1000").arg(how))) << 2460.0 << dev << false;
        }
    }
    void rateCheck_decidesWithinTwoPercent()
    {
        QFETCH(double, true_hz);
        QFETCH(bool, device_time);
        QFETCH(bool, ok);
        StreamRateCheck c(1000, device_time);
        const StreamRateCheck::State st = runCheck(c, true_hz, device_time);
        QCOMPARE(st, ok ? StreamRateCheck::State::Ok : StreamRateCheck::State::Mismatch);
        QVERIFY2(std::abs(c.measuredHz() / true_hz - 1) < 0.005, qPrintable(QString::number(c.measuredHz())));
    }

    // The simulator's text lines at 1000 Hz in rad/s with its axes sent as
    // "-y,x,z"; the fixture's +x up at 90 deg/s. A slot declaring the same reads
    // the unit's x rate; one declaring deg/s and no axis map would not.
    void textLinesRadPerSecondSwappedAxes_readAsTheUnitSensesThem()
    {
        QTemporaryDir dir;
        SimImuOptions o;
        o.dir = dir.path().toStdString();
        o.units = 2;
        o.seed = 3;
        o.rate_hz = 1000;
        o.format = SimImuOptions::Format::Text;
        o.text_rad_s = true;
        o.stream_axes = *parseAxisMap("-y,x,z");
        SimImuFarm farm(o, [] { return TableMotion{90.0, 0.0}; });
        farm.setMount(*mountRotation("+x"));
        QVERIFY(farm.start());
        SlotStream declared;
        declared.decoder = QStringLiteral("text");
        declared.rate_hz = 1000;
        declared.text.rate_hz = 1000;
        declared.text.gyro_unit = TextFormat::GyroUnit::Rps;
        declared.axes = *parseAxisMap("-y,x,z");
        ImuPortSettings matching;
        applySlotStream(declared, matching);
        ImuPortSettings naive;  // text in deg/s, no axis map, right rate
        naive.decoder = QStringLiteral("text");
        naive.text.rate_hz = 1000;
        auto good = openReader(farm.portPaths()[0], matching);
        auto raw = openReader(farm.portPaths()[1], naive);
        QVERIFY(good && raw);
        // The rate is measured first (about 1.25 s), then samples flow.
        QTRY_VERIFY_WITH_TIMEOUT(good->status().measured_rate_hz > 0, 10000);
        QVERIFY2(std::abs(good->status().measured_rate_hz / 1000 - 1) < 0.02, qPrintable(QString::number(good->status().measured_rate_hz)));
        QVERIFY(good->status().rate_check_samples > 500);
        QTRY_VERIFY_WITH_TIMEOUT(good->buffer().size() > 1000, 10000);
        const std::vector<ImuSample> g = good->buffer().take(), r = raw->buffer().take();
        QVERIFY(r.size() > 1000);
        const Eigen::Vector3d mg = meanGyro(g), mr = meanGyro(r);
        // Unit x about the table axis at 90 deg/s (true M within 0.5 % scale, 1 deg misalignment).
        QVERIFY2(std::abs(mg.x() - 90) < 1.0 && std::abs(mg.y()) < 2.5 && std::abs(mg.z()) < 2.5,
                 qPrintable(QStringLiteral("%1 %2 %3").arg(mg.x()).arg(mg.y()).arg(mg.z())));
        // Read naively: the rate in rad/s on the second column, negated.
        QVERIFY2(std::abs(mr.y() + 90 * M_PI / 180) < 0.02 && std::abs(mr.x()) < 0.05,
                 qPrintable(QStringLiteral("%1 %2 %3").arg(mr.x()).arg(mr.y()).arg(mr.z())));
        // Every line the simulator got onto the wire decoded, none malformed
        // (lines a pty could not take on a loaded machine, frames_unread, are
        // dropped whole and never reach the wire).
        farm.pause();
        for (auto *rd : {good.get(), raw.get()}) {
            const int k = rd == good.get() ? 0 : 1;
            QTRY_COMPARE_WITH_TIMEOUT(rd->status().counters.frames_ok, farm.stats(k).frames_sent, 10000);
            QCOMPARE(rd->status().counters.malformed_lines, std::uint64_t(0));
        }
        farm.stop();
    }

    // Lines at 1030 Hz where the slot declares 1000 Hz: the reader closes the
    // port with a message naming both rates instead of dating lines wrongly.
    void textLinesThreePercentFast_streamFaultNamesBothRates()
    {
        QTemporaryDir dir;
        SimImuOptions o;
        o.dir = dir.path().toStdString();
        o.rate_hz = 1030;
        o.format = SimImuOptions::Format::Text;
        SimImuFarm farm(o, [] { return TableMotion{}; });
        QVERIFY(farm.start());
        SlotStream declared;
        declared.decoder = QStringLiteral("text");
        declared.rate_hz = 1000;
        declared.text.rate_hz = 1000;
        ImuPortSettings s;
        applySlotStream(declared, s);
        auto r = openReader(farm.portPaths()[0], s);
        QVERIFY(r);
        QSignalSpy failed(r.get(), &ImuReader::failed);
        QVERIFY(failed.wait(10000));
        const QString e = failed.first().first().toString();
        QVERIFY2(e.contains(QStringLiteral("declares rate_hz 1000 Hz")) && e.contains(QStringLiteral("more than 2 %")), qPrintable(e));
        QVERIFY2(std::abs(r->status().measured_rate_hz - 1030) < 20, qPrintable(e));
        QTRY_VERIFY_WITH_TIMEOUT(!r->status().open, 5000);
        QCOMPARE(r->status().error, e);
        QCOMPARE(r->buffer().size(), std::size_t(0));  // nothing dated at the wrong rate was passed on
        farm.stop();
    }

    void draining_countsAndDropsWithoutOverflow()
    {
        SampleBuffer b(10);
        std::uint64_t seq = 0;
        std::vector<ImuSample> x = batch(seq, 100, 4, true);
        b.push(x);
        b.setDraining(true);
        for (int k = 0; k < 50; ++k) {
            x = batch(seq, 100, 4, true);
            b.push(x);
        }
        b.setDraining(false);
        x = batch(seq, 100, 3, true);
        b.push(x);
        QCOMPARE(b.drained(), std::uint64_t(200));
        QCOMPARE(b.overflowed(), std::uint64_t(0));
        const std::vector<ImuSample> held = b.take();
        QCOMPARE(held.size(), std::size_t(7));
        QCOMPARE(held[3].device_sequence, std::uint64_t(3));
        QCOMPARE(held[4].device_sequence, std::uint64_t(204));  // nothing from the drained stretch
    }
};

QTEST_GUILESS_MAIN(TstSlotStream)
#include "tst_slot_stream.moc"
