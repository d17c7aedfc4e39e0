// Noise terms read off Allan curves (IEEE 952 conventions).
#include "imualign/core/allan.h"
#include "imualign/core/allan_noise.h"
#include "imualign/core/errors.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace imualign;

namespace {

// A curve from the model itself: N (deg/s/sqrt(Hz)), B (deg/s), K (deg/s/sqrt(s)).
DevCurve modelCurve(double N, double B, double K)
{
    DevCurve c;
    for (double tau = 0.01; tau < 20000; tau *= 1.5) {
        DevPoint p;
        p.tau_s = tau;
        p.n = 1000;
        p.edf = 100;
        p.dev = std::sqrt(N * N / tau + 2 * std::log(2.0) / M_PI * B * B + K * K * tau / 3);
        c.points.push_back(p);
    }
    return c;
}

double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

}  // namespace

class TstAllanNoise : public QObject {
    Q_OBJECT
private slots:
    void modelCurve_fitRecoversTerms();
    void modelCurve_readOffsNearTruthAndSayWhere();
    void whiteNoiseRecording_arwMatchesDensity();
    void nonAllanCurve_throws();
};

void TstAllanNoise::modelCurve_fitRecoversTerms()
{
    // ADIS16485-like: 0.005 deg/s/sqrt(Hz) (0.3 deg/sqrt(h)), B 6 deg/h, K 1e-5 deg/s/sqrt(s).
    const double N = 0.005, B = 6.0 / 3600, K = 1e-5;
    const NoiseTerms t = readNoiseTerms(modelCurve(N, B, K));
    QVERIFY(t.fit.has_value());
    QVERIFY2(rel(t.fit->n_dps_per_rt_hz, N) < 1e-6, qPrintable(QString::number(t.fit->n_dps_per_rt_hz)));
    QVERIFY(rel(t.fit->b_dps, B) < 1e-6);
    QVERIFY(rel(t.fit->k_dps_per_rt_s, K) < 1e-6);
    QVERIFY(t.fit->q_deg < 1e-9 && t.fit->r_dps_per_s < 1e-9);
    QVERIFY(t.fit->rms_rel_residual < 1e-9);
}

void TstAllanNoise::modelCurve_readOffsNearTruthAndSayWhere()
{
    const double N = 0.005, B = 6.0 / 3600, K = 1e-4;
    const NoiseTerms t = readNoiseTerms(modelCurve(N, B, K));
    // Read on the slope regions: the other terms add a little.
    QVERIFY2(t.arw_deg_per_rt_h.value >= 0.3 && t.arw_deg_per_rt_h.value < 0.3 * 1.1, qPrintable(QString::number(t.arw_deg_per_rt_h.value)));
    QVERIFY(t.arw_deg_per_rt_h.on_slope);
    QVERIFY(QString::fromStdString(t.arw_deg_per_rt_h.part).contains(QStringLiteral("points with that slope")));
    QCOMPARE(t.arw_dps_per_rt_hz, t.arw_deg_per_rt_h.value / 60);
    // Minimum / 0.664: within a few percent above 6 deg/h (white and RRW lift the minimum).
    QVERIFY2(t.bias_instability_dph.value > 6.0 && t.bias_instability_dph.value < 6.0 * 1.5,
             qPrintable(QString::number(t.bias_instability_dph.value)));
    QVERIFY(t.bias_instability_dph.on_slope);
    QVERIFY(QString::fromStdString(t.bias_instability_dph.part).contains(QStringLiteral("0.664")));
    // K in deg/h/sqrt(h) = 1e-4 * 216000 = 21.6.
    QVERIFY2(t.rrw_dph_per_rt_h.value >= 21.6 && t.rrw_dph_per_rt_h.value < 21.6 * 1.1, qPrintable(QString::number(t.rrw_dph_per_rt_h.value)));
    QVERIFY(t.rrw_dph_per_rt_h.on_slope);
    // No quantization in the model: the slope -1 read-off is not on its slope.
    QVERIFY(!t.quantization_deg.on_slope);
}

void TstAllanNoise::whiteNoiseRecording_arwMatchesDensity()
{
    // White rate noise of density N at fs: per-sample sigma = N sqrt(fs).
    const double fs = 100, N = 0.005;
    std::mt19937_64 rng(2024);
    std::normal_distribution<double> g(0.0, N * std::sqrt(fs));
    std::vector<double> y(400000);
    for (double &v : y)
        v = g(rng) + 0.3;  // bias is removed
    const PhaseSeries p = phaseFromRate(std::move(y), fs);
    const auto ms = tauGridFactors(parseTauGrid("octave"), DevKind::OverlappingAllan, static_cast<std::int64_t>(p.x.size()), fs);
    const DevCurve c = computeCurve(p, ms, CurveOptions{});
    const NoiseTerms t = readNoiseTerms(c);
    QVERIFY2(rel(t.arw_dps_per_rt_hz, N) < 0.03, qPrintable(QString::number(t.arw_dps_per_rt_hz)));
    QVERIFY(t.fit.has_value());
    QVERIFY2(rel(t.fit->n_dps_per_rt_hz, N) < 0.03, qPrintable(QString::number(t.fit->n_dps_per_rt_hz)));
}

void TstAllanNoise::nonAllanCurve_throws()
{
    DevCurve c = modelCurve(0.005, 0.001, 0);
    c.kind = DevKind::ModifiedAllan;
    QVERIFY_THROWS_EXCEPTION(PreconditionError, readNoiseTerms(c));
}

QTEST_APPLESS_MAIN(TstAllanNoise)
#include "tst_allan_noise.moc"
