// Chi-squared quantiles, EDF and noise identification.
#include "imualign/core/allan.h"
#include "imualign/core/errors.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace imualign;

class TstAllanConfidence : public QObject {
    Q_OBJECT
private slots:
    void chiSquaredQuantile_matchesTables_data();
    void chiSquaredQuantile_matchesTables();
    void chiSquaredQuantile_twoDofIsExponential_data();
    void chiSquaredQuantile_twoDofIsExponential();
    void chiSquaredQuantile_inverseOfGammaP();
    void chiSquaredQuantile_badArguments_throw();
    void totdevEdf_isSp1065Table7();
    void greenhallEdf_whiteFmLongSeries_approachesTable2();
    void greenhallEdf_whitePmFewTerms_joinsLongForm();
    void identifyNoise_syntheticTypes_data();
    void identifyNoise_syntheticTypes();
};

void TstAllanConfidence::chiSquaredQuantile_matchesTables_data()
{
    // Values from standard chi-squared tables (Abramowitz & Stegun 26.8, NIST handbook).
    QTest::addColumn<double>("p");
    QTest::addColumn<double>("dof");
    QTest::addColumn<double>("x");
    QTest::newRow("0.95 1") << 0.95 << 1.0 << 3.841458820694124;
    QTest::newRow("0.05 10") << 0.05 << 10.0 << 3.940299136119;
    QTest::newRow("0.975 100") << 0.975 << 100.0 << 129.5611971;
    QTest::newRow("0.99 5") << 0.99 << 5.0 << 15.08627247;
    QTest::newRow("0.01 5") << 0.01 << 5.0 << 0.5542980767;
    QTest::newRow("0.5 1") << 0.5 << 1.0 << 0.4549364231;
    QTest::newRow("0.001 3") << 0.001 << 3.0 << 0.0242975858;  // erf(sqrt(x/2)) - sqrt(2x/pi) e^(-x/2) = 0.001
    QTest::newRow("0.999 30") << 0.999 << 30.0 << 59.70306;
}

void TstAllanConfidence::chiSquaredQuantile_matchesTables()
{
    QFETCH(double, p);
    QFETCH(double, dof);
    QFETCH(double, x);
    const double got = chiSquaredQuantile(p, dof);
    QVERIFY2(std::fabs(got - x) / x < 2e-6, qPrintable(QString::number(got, 'g', 12)));
}

void TstAllanConfidence::chiSquaredQuantile_twoDofIsExponential_data()
{
    QTest::addColumn<double>("p");
    for (double p : {1e-6, 0.01, 0.158655, 0.5, 0.841345, 0.99, 0.999999})
        QTest::addRow("p=%g", p) << p;
}

void TstAllanConfidence::chiSquaredQuantile_twoDofIsExponential()
{
    QFETCH(double, p);
    const double exact = -2.0 * std::log1p(-p);
    QVERIFY(std::fabs(chiSquaredQuantile(p, 2.0) - exact) / exact < 1e-11);
}

void TstAllanConfidence::chiSquaredQuantile_inverseOfGammaP()
{
    for (double dof : {0.7, 4.3, 782.03, 1e5, 2e7}) {
        for (double p : {0.158655, 0.841345}) {
            const double x = chiSquaredQuantile(p, dof);
            QVERIFY2(std::fabs(regularizedGammaP(dof / 2, x / 2) - p) < 1e-9, qPrintable(QString::number(dof)));
        }
    }
    // Large dof: the median is close to dof (1 - 2/(9 dof))^3.
    const double k = 1e6;
    QVERIFY(std::fabs(chiSquaredQuantile(0.5, k) - k * std::pow(1 - 2 / (9 * k), 3)) < 1e-3);
}

void TstAllanConfidence::chiSquaredQuantile_badArguments_throw()
{
    QVERIFY_THROWS_EXCEPTION(PreconditionError, chiSquaredQuantile(0.0, 3));
    QVERIFY_THROWS_EXCEPTION(PreconditionError, chiSquaredQuantile(1.0, 3));
    QVERIFY_THROWS_EXCEPTION(PreconditionError, chiSquaredQuantile(0.5, 0));
    QVERIFY_THROWS_EXCEPTION(PreconditionError, chiSquaredInterval(1.0, 10, 1.5));
}

void TstAllanConfidence::totdevEdf_isSp1065Table7()
{
    QCOMPARE(totdevEdf(0, 1, 1001), 1.5 * 1001);
    QCOMPARE(totdevEdf(-1, 10, 1001), 1.17 * 100.1 - 0.22);
    QCOMPARE(totdevEdf(-2, 10, 1001), 0.93 * 100.1 - 0.36);
}

void TstAllanConfidence::greenhallEdf_whiteFmLongSeries_approachesTable2()
{
    // For a long series, oadev white FM edf -> r / (a0 - a1/r) with Greenhall Table 2 (2/3, 1/3), r = M/S.
    const std::int64_t n = 1000001, m = 1000;
    const double M = static_cast<double>(n - 2 * m);  // S = F = m, L = 1 + 2m: M = 1 + (N - L)
    const double r = M / m;
    const double expected = 1.0 / ((1.0 / r) * (2.0 / 3 - (1.0 / 3) / r));
    QVERIFY(std::fabs(greenhallEdf(0, 2, m, n, true, false) - expected) / expected < 1e-12);
    // Ordering: overlapping beats non-overlapping, more data beats less.
    QVERIFY(greenhallEdf(0, 2, 16, 1001, true, false) > greenhallEdf(0, 2, 16, 1001, false, false));
    QVERIFY(greenhallEdf(0, 2, 16, 10001, true, false) > greenhallEdf(0, 2, 16, 1001, true, false));
}

void TstAllanConfidence::greenhallEdf_whitePmFewTerms_joinsLongForm()
{
    // hdev (d = 3) at m = 200 of 1001 points: M = 3 terms, r = 3 = d. With
    // rho_k = C(6, 3-k) / C(6, 3): 1/edf = (1/3)(1 + 2 (2/3 (15/20)^2 + 1/3 (6/20)^2)) = 1.81 / 3.
    QVERIFY(std::fabs(greenhallEdf(2, 3, 200, 1001, false, false) - 3 / 1.81) < 1e-12);
    // One more term (r = 4 > d): the long form M / (a0 - a1/r), a0 = C(12,6)/C(6,3)^2 = 2.31, a1 = 1.5.
    QVERIFY(std::fabs(greenhallEdf(2, 3, 200, 1201, false, false) - 4 / (2.31 - 1.5 / 4)) < 1e-12);
}

void TstAllanConfidence::identifyNoise_syntheticTypes_data()
{
    QTest::addColumn<int>("alpha");
    QTest::newRow("white PM") << 2;
    QTest::newRow("white FM") << 0;
    QTest::newRow("random walk FM") << -2;
}

void TstAllanConfidence::identifyNoise_syntheticTypes()
{
    QFETCH(int, alpha);
    std::mt19937_64 rng(12345);
    std::normal_distribution<double> g(0.0, 1.0);
    const std::size_t n = 20000;
    std::vector<double> y(n);
    double walk = 0, prev = g(rng);
    for (std::size_t i = 0; i < n; ++i) {
        const double w = g(rng);
        if (alpha == 2) {  // white phase: y = difference of white noise
            y[i] = w - prev;
            prev = w;
        } else if (alpha == 0) {
            y[i] = w;
        } else {
            walk += w;
            y[i] = walk;
        }
    }
    const PhaseSeries p = phaseFromRate(std::move(y), 1.0);
    for (std::int64_t m : {1, 4, 16}) {
        const auto a = identifyNoiseAlpha(p, m);
        QVERIFY(a.has_value());
        QCOMPARE(*a, alpha);
    }
    // Too few points left at large m: no identification.
    QVERIFY(!identifyNoiseAlpha(p, 5000).has_value());
}

QTEST_APPLESS_MAIN(TstAllanConfidence)
#include "tst_allan_confidence.moc"
