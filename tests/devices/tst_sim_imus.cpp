// Simulated IMUs streaming over real ptys to the station's serial readers:
// the readers' sample and drop counts match what the simulator sent, dropped
// and corrupted; the units sense the table's motion through their true M;
// an unplugged unit is reported and its neighbours keep streaming.
#include "imualign/devices/imu_reader.h"
#include "imualign/devices/sim_imus.h"

#include <Eigen/LU>

#include <QJsonArray>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <atomic>

using namespace imualign;
using namespace imualign::devices;

namespace {

std::vector<std::unique_ptr<ImuReader>> openReaders(const SimImuFarm &farm)
{
    std::vector<std::unique_ptr<ImuReader>> readers;
    for (const std::string &path : farm.portPaths()) {
        ImuPortSettings s;
        s.port_path = QString::fromStdString(path);
        s.buffer_capacity = 1 << 20;
        readers.push_back(std::make_unique<ImuReader>(s));
    }
    for (auto &r : readers) {
        QSignalSpy opened(r.get(), &ImuReader::opened);
        r->start();
        if (!opened.wait(5000))
            return {};
    }
    return readers;
}

}  // namespace

class TstSimImus : public QObject {
    Q_OBJECT

private slots:
    void faultyStreams_countsMatchTheSimulator()
    {
        QTemporaryDir dir;
        SimImuOptions o;
        o.dir = dir.path().toStdString();
        o.units = 4;
        o.seed = 7;
        o.drop_frame_rate = 0.01;
        o.corrupt_frame_rate = 0.01;
        SimImuFarm farm(o, [] { return TableMotion{}; });
        QVERIFY(farm.start());
        auto readers = openReaders(farm);
        QCOMPARE(readers.size(), std::size_t(4));
        // Let about 1.5 s of data flow, then stop the simulator and drain.
        QTRY_VERIFY_WITH_TIMEOUT(farm.stats(0).frames_sent > 3500, 20000);
        farm.pause();
        for (int k = 0; k < 4; ++k) {
            const SimImuStats s = farm.stats(k);
            QTRY_COMPARE_WITH_TIMEOUT(readers[k]->status().counters.frames_ok, s.frames_sent, 10000);
            const DecodeCounters c = readers[k]->status().counters;
            QVERIFY(s.frames_dropped > 0 && s.frames_corrupted > 0);
            QCOMPARE(s.frames_unread, std::uint64_t(0));  // the readers kept up
            QCOMPARE(c.crc_errors, s.frames_corrupted);
            // Every dropped or corrupted frame shows as a gap, except those before the
            // first and after the last intact frame (no counter reveals them).
            QCOMPARE(c.dropped_frames, s.frames_dropped + s.frames_corrupted - s.leading_faulty - s.trailing_faulty);
            QCOMPARE(readers[k]->status().overflowed, std::uint64_t(0));
            QCOMPARE(readers[k]->buffer().size(), std::size_t(s.frames_sent));
        }
        farm.stop();
    }

    void rotation_sensedThroughTrueM()
    {
        QTemporaryDir dir;
        SimImuOptions o;
        o.dir = dir.path().toStdString();
        o.units = 2;
        o.seed = 3;
        o.noise.arw_deg_per_rt_h = 0;
        o.noise.bias_instability_dph = 0;
        o.latitude_deg = std::numeric_limits<double>::quiet_NaN();  // no Earth rate
        o.temperature_rise_c = 0;                                   // constant temperature: constant bias
        SimImuFarm farm(o, [] { return TableMotion{100.0, 0.0}; });
        farm.setMount(*mountRotation("+y"));  // fixture +y along the table axis
        QVERIFY(farm.start());
        auto readers = openReaders(farm);
        QCOMPARE(readers.size(), std::size_t(2));
        QTRY_VERIFY_WITH_TIMEOUT(readers[1]->status().counters.frames_ok > 500, 20000);
        farm.stop();
        for (int k = 0; k < 2; ++k) {
            const std::vector<ImuSample> samples = readers[k]->buffer().take();
            QVERIFY(!samples.empty());
            const Eigen::Vector3d expected = farm.truth(k).M * Eigen::Vector3d(0, 100, 0) + farm.truth(k).bias_dps;
            QCOMPARE_LE((samples.back().gyro_dps - expected).cwiseAbs().maxCoeff(), FrameScale{}.gyro_lsb_dps);
        }
        const QJsonObject truth = farm.truthJson();
        QCOMPARE(truth["units"].toArray().size(), 2);
        QCOMPARE(truth["units"].toArray()[1].toObject()["M_true"].toArray()[0].toArray()[1].toDouble(), farm.truth(1).M(0, 1));
    }

    void warmUp_biasFollowsTemperature()
    {
        QTemporaryDir dir;
        SimImuOptions o;
        o.dir = dir.path().toStdString();
        o.seed = 9;
        o.noise.arw_deg_per_rt_h = 0;
        o.noise.bias_instability_dph = 0;
        o.latitude_deg = std::numeric_limits<double>::quiet_NaN();
        o.temperature_rise_c = 10;
        o.temperature_tau_s = 0.5;  // a fast warm-up, so the test sees it
        o.max_temp_coeff_dps_per_c = 0.01;
        SimImuFarm farm(o, [] { return TableMotion{}; });
        QVERIFY(farm.start());
        auto readers = openReaders(farm);
        QCOMPARE(readers.size(), std::size_t(1));
        QTRY_VERIFY_WITH_TIMEOUT(readers[0]->status().counters.frames_ok > 2460 * 3, 20000);
        farm.stop();
        const std::vector<ImuSample> s = readers[0]->buffer().take();
        const ImuTruth &t = farm.truth(0);
        // Late samples: near T0 + 10 degC; the gyro output follows bias + coefficient * (T - T0).
        const ImuSample &last = s.back();
        QVERIFY2(last.temperature_c > 34 && last.temperature_c <= 35.01, qPrintable(QString::number(last.temperature_c)));
        for (int i = 0; i < 3; ++i)
            QCOMPARE_LE(std::abs(last.gyro_dps[i] - (t.bias_dps[i] + t.noise.temp_coeff_dps_per_c[i] * (last.temperature_c - 25.0))),
                        3 * FrameScale{}.gyro_lsb_dps + std::abs(t.noise.temp_coeff_dps_per_c[i]) * 0.006);
        QVERIFY(farm.truthJson()["units"].toArray()[0].toObject()["temp_coeff_dps_per_c"].toArray().size() == 3);
    }

    void unpluggedUnit_reportedNeighboursContinue()
    {
        QTemporaryDir dir;
        SimImuOptions o;
        o.dir = dir.path().toStdString();
        o.units = 3;
        o.unplug_unit = 1;
        o.unplug_after_s = 0.5;
        SimImuFarm farm(o, [] { return TableMotion{}; });
        QVERIFY(farm.start());
        auto readers = openReaders(farm);
        QCOMPARE(readers.size(), std::size_t(3));
        QSignalSpy vanished(readers[1].get(), &ImuReader::vanished);
        QVERIFY(vanished.wait(5000));
        QVERIFY(farm.stats(1).unplugged);
        const std::uint64_t before = readers[2]->status().counters.frames_ok;
        QTRY_VERIFY_WITH_TIMEOUT(readers[2]->status().counters.frames_ok > before + 1000, 10000);
        QVERIFY(!readers[0]->status().vanished && !readers[2]->status().vanished);
        farm.stop();
    }

    void mountRotations_putTheAxisUp_data()
    {
        QTest::addColumn<QString>("axis");
        for (const char *a : {"+x", "-x", "+y", "-y", "+z", "-z"})
            QTest::newRow(a) << QString::fromLatin1(a);
    }
    void mountRotations_putTheAxisUp()
    {
        QFETCH(QString, axis);
        const auto r = mountRotation(axis.toStdString());
        QVERIFY(r.has_value());
        Eigen::Vector3d v = Eigen::Vector3d::Zero();
        v["xyz"[0] == axis[1].toLatin1() ? 0 : axis[1] == 'y' ? 1 : 2] = axis[0] == '+' ? 1 : -1;
        QCOMPARE_LE((*r * v - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
        QCOMPARE_LE(std::abs(r->determinant() - 1), 1e-12);
        QVERIFY(!mountRotation("up").has_value());
    }
};

QTEST_GUILESS_MAIN(TstSimImus)
#include "tst_sim_imus.moc"
