// The simulated IMU's sensor model against its own specification, judged by
// the station's Allan engine: white noise at the stated angle random walk,
// the bias instability near its read-off, the response through M_true,
// quantisation and saturation.
#include "imualign/core/allan.h"
#include "imualign/core/allan_noise.h"
#include "imualign/core/imu_model.h"

#include <QTest>

#include <cmath>

using namespace imualign;

class TstImuModel : public QObject {
    Q_OBJECT

private slots:
    void staticCapture_allanMatchesSpecification()
    {
        ImuTruth t;
        t.seed = 11;
        t.bias_dps = Eigen::Vector3d(0.1, -0.05, 0.02);
        ImuModel imu(t);
        const FrameScale scale;
        const std::size_t n = std::size_t(2460 * 1800);  // 30 minutes
        std::vector<double> rate(n);
        for (std::size_t k = 0; k < n; ++k)
            rate[k] = imu.next(Eigen::Vector3d::Zero(), 25.0).gyro[0] * scale.gyro_lsb_dps;
        const PhaseSeries phase = phaseFromRate(std::move(rate), 2460.0);
        QCOMPARE_LE(std::abs(phase.removed_mean - 0.1), 0.002);  // bias plus a slow Gauss-Markov excursion
        const auto ms = tauGridFactors(parseTauGrid("octave"), DevKind::OverlappingAllan, std::int64_t(phase.x.size()), 2460.0);
        const DevCurve curve = computeCurve(phase, ms, {});
        const NoiseTerms terms = readNoiseTerms(curve);
        qInfo("ARW %.4f deg/rt-h (spec 0.3), bias instability %.2f deg/h (spec 6) at tau %.0f s",
              terms.arw_deg_per_rt_h.value, terms.bias_instability_dph.value, terms.bias_instability_dph.tau_s);
        QCOMPARE_LE(std::abs(terms.arw_deg_per_rt_h.value / 0.3 - 1), 0.03);
        QCOMPARE_LE(std::abs(terms.bias_instability_dph.value / 6.0 - 1), 0.35);
    }

    void rotation_outputIsMtrueTimesRatePlusBias()
    {
        ImuTruth t = randomImuTruth(5);
        t.noise.arw_deg_per_rt_h = 0.3;
        t.noise.bias_instability_dph = 0;
        ImuModel imu(t);
        const Eigen::Vector3d w(0, 100, 0);
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        const int n = 2460 * 4;
        const FrameScale scale;
        for (int k = 0; k < n; ++k) {
            const FrameFields f = imu.next(w, 25.0);
            for (int i = 0; i < 3; ++i)
                sum[i] += f.gyro[i] * scale.gyro_lsb_dps;
        }
        const Eigen::Vector3d mean = sum / n, expected = t.M * w + t.bias_dps;
        const double sigma_mean = 0.005 / std::sqrt(4.0);  // (N/60)/sqrt(tau)
        for (int i = 0; i < 3; ++i)
            QVERIFY2(std::abs(mean[i] - expected[i]) < 4 * sigma_mean,
                     qPrintable(QStringLiteral("axis %1: %2 vs %3").arg(i).arg(mean[i]).arg(expected[i])));
    }

    void overRange_saturatesAndFlags()
    {
        ImuTruth t;
        t.noise.arw_deg_per_rt_h = 0;
        t.noise.bias_instability_dph = 0;
        ImuModel imu(t);
        const FrameFields f = imu.next(Eigen::Vector3d(500, -10, 0), 25.0);
        QVERIFY(f.status & kStatusGyroSaturatedX);
        QVERIFY(!(f.status & kStatusGyroSaturatedY));
        QCOMPARE_LE(std::abs(f.gyro[0] * FrameScale{}.gyro_lsb_dps - 450.0), 1e-6);
        QCOMPARE_LE(std::abs(f.gyro[1] * FrameScale{}.gyro_lsb_dps + 10.0), FrameScale{}.gyro_lsb_dps);
    }

    void randomTruth_withinItsBounds()
    {
        for (std::uint64_t seed = 1; seed <= 200; ++seed) {
            const ImuTruth t = randomImuTruth(seed);
            for (int i = 0; i < 3; ++i) {
                QVERIFY(std::abs(t.M.row(i).norm() - 1) <= 0.005 + 1e-12);
                for (int j = 0; j < 3; ++j)
                    if (i != j)
                        QVERIFY(std::abs(std::asin(t.M(i, j) / t.M.row(i).norm())) * 180 / M_PI <= 1.0 + 1e-9);
                QVERIFY(std::abs(t.bias_dps[i]) <= 0.2);
            }
        }
        QVERIFY(randomImuTruth(1).M != randomImuTruth(2).M);
        QVERIFY(randomImuTruth(3).M == randomImuTruth(3).M);  // seeded
    }

    void sequenceAndTime_advancePerSample()
    {
        ImuModel imu(ImuTruth{});
        const FrameFields a = imu.next(Eigen::Vector3d::Zero(), 25), b = imu.next(Eigen::Vector3d::Zero(), 25.5);
        QCOMPARE(b.sequence, std::uint16_t(a.sequence + 1));
        QCOMPARE(b.device_time_us - a.device_time_us, std::uint32_t(407));  // 1e6 / 2460 = 406.5, rounded per sample
        QCOMPARE(b.temperature_centi_c, std::int16_t(2550));
    }
};

QTEST_APPLESS_MAIN(TstImuModel)
#include "tst_imu_model.moc"
