// Chi-squared quantiles, EDF and noise identification.
#include "imualign/core/allan.h"
#include "imualign/core/errors.h"

#include "nbs1000.h"

#include <QFile>
#include <QTest>

#include <algorithm>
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
    void chiSquaredQuantile_stable32Convention();
    void nbs1000_stable32BoundsMatchPublished_data();
    void nbs1000_stable32BoundsMatchPublished();
    void nbs1000_exactQuantilesMissPublishedAboveEdf100();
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

void TstAllanConfidence::chiSquaredQuantile_stable32Convention()
{
    // edf <= 100: Stable32 solves for the quantile; the convention is the exact quantile.
    for (double dof : {0.8, 2.866, 50.0, 100.0})
        for (double p : {0.158655, 0.5, 0.841345})
            QCOMPARE(chiSquaredQuantile(p, dof, ChiSquaredConvention::Stable32), chiSquaredQuantile(p, dof));
    // edf > 100: A&S 26.4.17 with 26.2.22 and c1 = 0.27601 (values worked out
    // independently from the printed formulas, in double precision).
    const double pl = (1 - 0.682689492137086) / 2;
    const double lo = chiSquaredQuantile(pl, 782.03, ChiSquaredConvention::Stable32);
    const double hi = chiSquaredQuantile(1 - pl, 782.03, ChiSquaredConvention::Stable32);
    QVERIFY2(std::fabs(lo / 742.7134243716246 - 1) < 1e-12, qPrintable(QString::number(lo, 'g', 16)));
    QVERIFY2(std::fabs(hi / 821.3317623336761 - 1) < 1e-12, qPrintable(QString::number(hi, 'g', 16)));
    QVERIFY(std::fabs(chiSquaredQuantile(0.975, 1000.0, ChiSquaredConvention::Stable32) / 1089.3825476039362 - 1) < 1e-12);
    // It is an approximation: close to the exact quantile, but not equal (the
    // published bounds tell the two apart, see the NBS test below).
    const double exact_lo = chiSquaredQuantile(pl, 782.03);
    QVERIFY(std::fabs(lo / exact_lo - 1) > 2e-4 && std::fabs(lo / exact_lo - 1) < 5e-4);
    const Interval s = chiSquaredInterval(1.0, 782.03, 0.682689492137086, ChiSquaredConvention::Stable32);
    QVERIFY(std::fabs(s.lo - std::sqrt(782.03 / hi)) < 1e-15 && std::fabs(s.hi - std::sqrt(782.03 / lo)) < 1e-15);
    QVERIFY_THROWS_EXCEPTION(PreconditionError, chiSquaredQuantile(1.0, 200, ChiSquaredConvention::Stable32));
}

namespace {

struct BoundRow {
    QString kind;
    qint64 m = 0;
    int alpha = 0;
    double lo = 0, hi = 0;
};

// The rows of the NBS 1000-point fixture that carry published (Stable32) bounds.
QList<BoundRow> publishedBounds()
{
    QList<BoundRow> rows;
    QFile f(QFINDTESTDATA("data/nbs1000_reference.csv"));
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text))
        return rows;
    while (!f.atEnd()) {
        const QString line = QString::fromUtf8(f.readLine()).trimmed();
        if (line.isEmpty() || line.startsWith('#') || line.startsWith(QLatin1String("kind,")))
            continue;
        const QStringList c = line.split(',');
        if (c.size() < 8 || c[5].isEmpty())
            continue;
        rows.append({c[0], c[1].toLongLong(), c[3].toInt(), c[5].toDouble(), c[6].toDouble()});
    }
    return rows;
}

constexpr double kOneSigma = 0.682689492137086;

// Our bounds for a fixture row under a convention (dev and edf from the engine).
struct Bounds {
    double edf, lo, hi;
};
Bounds boundsFor(const BoundRow &r, ChiSquaredConvention convention)
{
    const PhaseSeries phase = phaseFromRate(nbs1000Rate(), 1.0);
    const DevCurve c = computeCurve(phase, {r.m}, CurveOptions{*parseDevKind(r.kind.toStdString()), kOneSigma, r.alpha, true});
    const DevPoint &p = c.points[0];
    const Interval iv = chiSquaredInterval(p.dev, p.edf, kOneSigma, convention);
    return {p.edf, iv.lo, iv.hi};
}

double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

}  // namespace

void TstAllanConfidence::nbs1000_stable32BoundsMatchPublished_data()
{
    QTest::addColumn<QString>("kind");
    QTest::addColumn<qint64>("m");
    QTest::addColumn<int>("alpha");
    QTest::addColumn<double>("lo");
    QTest::addColumn<double>("hi");
    QTest::addColumn<double>("tol_hi");
    const QList<BoundRow> rows = publishedBounds();  // count checked below
    // Upper bounds at the last octave (edf 2.9 .. 9.6) that stay above 1e-4:
    // there Stable32's own iterative quantile (to about 4 digits) is the
    // difference, and oadev's edf at m = 64, 128 (Greenhall's Table 2 branch)
    // is 0.08 % below ours in both bounds. Measured values, with a margin.
    const QMap<QString, double> known = {{QStringLiteral("hdev 128"), 1.7e-4}, {QStringLiteral("oadev 128"), 1.6e-4},
                                         {QStringLiteral("adev 128"), 1.3e-4}, {QStringLiteral("ohdev 128"), 1.1e-4},
                                         {QStringLiteral("tdev 128"), 1.1e-4}};
    for (const BoundRow &r : rows) {
        const QString key = QStringLiteral("%1 %2").arg(r.kind).arg(r.m);
        QTest::addRow("%s m=%lld", qPrintable(r.kind), r.m) << r.kind << r.m << r.alpha << r.lo << r.hi << known.value(key, 1e-4);
    }
}

void TstAllanConfidence::nbs1000_stable32BoundsMatchPublished()
{
    QFETCH(QString, kind);
    QFETCH(qint64, m);
    QFETCH(int, alpha);
    QFETCH(double, lo);
    QFETCH(double, hi);
    QFETCH(double, tol_hi);
    const Bounds b = boundsFor({kind, m, alpha, lo, hi}, ChiSquaredConvention::Stable32);
    if (rel(b.lo, lo) > 1e-4 || rel(b.hi, hi) > tol_hi)
        QFAIL(qPrintable(QStringLiteral("bounds %1 .. %2 (edf %3), published %4 .. %5, rel %6 / %7")
                             .arg(b.lo, 0, 'g', 8).arg(b.hi, 0, 'g', 8).arg(b.edf).arg(lo).arg(hi)
                             .arg(rel(b.lo, lo)).arg(rel(b.hi, hi))));
}

void TstAllanConfidence::nbs1000_exactQuantilesMissPublishedAboveEdf100()
{
    // The convention is what matches: with exact quantiles the rows with edf > 100
    // miss the published bounds by up to ~4e-4, with Stable32's by < 5e-5.
    const QList<BoundRow> rows = publishedBounds();
    QCOMPARE(rows.size(), 57);  // 8 octave taus x 6 kinds + 9 for totdev
    double worst_exact = 0, worst_stable32 = 0;
    int large = 0;
    for (const BoundRow &r : rows) {
        const Bounds e = boundsFor(r, ChiSquaredConvention::Exact);
        if (e.edf <= 100)
            continue;
        ++large;
        const Bounds s = boundsFor(r, ChiSquaredConvention::Stable32);
        worst_exact = std::max({worst_exact, rel(e.lo, r.lo), rel(e.hi, r.hi)});
        worst_stable32 = std::max({worst_stable32, rel(s.lo, r.lo), rel(s.hi, r.hi)});
    }
    QVERIFY(large >= 25);
    QVERIFY2(worst_exact > 3e-4, qPrintable(QString::number(worst_exact)));
    QVERIFY2(worst_stable32 < 5e-5, qPrintable(QString::number(worst_stable32)));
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
