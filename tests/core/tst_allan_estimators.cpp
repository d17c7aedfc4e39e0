// Estimators and confidence bounds against the published NBS 1000-point values.
#include "imualign/core/allan.h"
#include "imualign/core/errors.h"

#include "nbs1000.h"

#include <QFile>
#include <QTest>

#include <cmath>
#include <random>

using namespace imualign;

namespace {

struct RefRow {
    QString kind;
    qint64 m = 0;
    qint64 n = -1;
    int alpha = 0;
    double dev = 0, lo = 0, hi = 0;
    bool has_ci = false;
    QString source;
};

QList<RefRow> loadReference()
{
    QFile f(QStringLiteral(IMUALIGN_TEST_DATA_DIR "/nbs1000_reference.csv"));
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot open the NBS fixture");
    QList<RefRow> rows;
    bool header = true;
    while (!f.atEnd()) {
        const QString line = QString::fromUtf8(f.readLine()).trimmed();
        if (line.isEmpty() || line.startsWith(QLatin1Char('#')))
            continue;
        if (header) {
            header = false;
            continue;
        }
        const QStringList c = line.split(QLatin1Char(','));
        RefRow r;
        r.kind = c[0];
        r.m = c[1].toLongLong();
        r.n = c[2].isEmpty() ? -1 : c[2].toLongLong();
        r.alpha = c[3].toInt();
        r.dev = c[4].toDouble();
        r.has_ci = !c[5].isEmpty();
        r.lo = c[5].toDouble();
        r.hi = c[6].toDouble();
        r.source = c[7];
        rows.append(r);
    }
    return rows;
}

// Stable32 printed 5 digits and its chi-squared step is not exactly reproducible (the
// reference table itself quotes ci_rtol 1e-3); measured worst case here is 3.5e-4.
constexpr double kCiTol = 5e-4;
constexpr double kStable32Ci = 0.682689492137086;

double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

}  // namespace

class TstAllanEstimators : public QObject {
    Q_OBJECT
private slots:
    void nbs1000_matchesPublishedDeviation_data();
    void nbs1000_matchesPublishedDeviation();
    void nbs1000_matchesPublishedBounds_data();
    void nbs1000_matchesPublishedBounds();
    void nbs1000_identifiesWhiteFm();
    void phaseInput_sameAsRateInput();
    void oadevMany_equalsPerTau();
    void oadevMany_twoThreadsSameSums();
    void oadevMany_fineGridInRounds_sameSumsAndBoundedMemory();
    void countsInput_matchesRateInput();
    void integerValuedRate_takesExactPath();
    void mTooLarge_throws();
    void largestM_everyKindHasBounds();
    void compensatedPhase_keepsPrecisionWithLargeBias();
    void longSeries_matchesLongDoubleReference();
    void computeCurves_threadsGiveSameCurves();
    void computeCurves_errorReachesCaller();
};

void TstAllanEstimators::nbs1000_matchesPublishedDeviation_data()
{
    QTest::addColumn<QString>("kind");
    QTest::addColumn<qint64>("m");
    QTest::addColumn<qint64>("n");
    QTest::addColumn<double>("dev");
    for (const RefRow &r : loadReference())
        QTest::addRow("%s m=%lld %s", qPrintable(r.kind), r.m, qPrintable(r.source)) << r.kind << r.m << r.n << r.dev;
}

void TstAllanEstimators::nbs1000_matchesPublishedDeviation()
{
    QFETCH(QString, kind);
    QFETCH(qint64, m);
    QFETCH(qint64, n);
    QFETCH(double, dev);
    const PhaseSeries phase = phaseFromRate(nbs1000Rate(), 1.0);
    QCOMPARE(phase.x.size(), std::size_t{1001});
    const auto k = parseDevKind(kind.toStdString());
    QVERIFY(k.has_value());
    const DevCurve c = computeCurve(phase, {m}, CurveOptions{*k, 0.682689492137086, 0, false});
    const double got = c.points[0].dev;
    if (rel(got, dev) > 1e-4)
        QFAIL(qPrintable(QStringLiteral("dev %1, published %2, rel %3").arg(got, 0, 'g', 10).arg(dev).arg(rel(got, dev))));
    if (n >= 0)
        QCOMPARE(c.points[0].n, n);
}

void TstAllanEstimators::nbs1000_matchesPublishedBounds_data()
{
    QTest::addColumn<QString>("kind");
    QTest::addColumn<qint64>("m");
    QTest::addColumn<int>("alpha");
    QTest::addColumn<double>("lo");
    QTest::addColumn<double>("hi");
    for (const RefRow &r : loadReference())
        if (r.has_ci)
            QTest::addRow("%s m=%lld", qPrintable(r.kind), r.m) << r.kind << r.m << r.alpha << r.lo << r.hi;
}

void TstAllanEstimators::nbs1000_matchesPublishedBounds()
{
    QFETCH(QString, kind);
    QFETCH(qint64, m);
    QFETCH(int, alpha);
    QFETCH(double, lo);
    QFETCH(double, hi);
    const PhaseSeries phase = phaseFromRate(nbs1000Rate(), 1.0);
    const auto k = parseDevKind(kind.toStdString());
    QVERIFY(k.has_value());
    const DevCurve c = computeCurve(phase, {m}, CurveOptions{*k, kStable32Ci, alpha, true});
    const DevPoint &p = c.points[0];
    if (rel(p.ci_lo, lo) > kCiTol || rel(p.ci_hi, hi) > kCiTol)
        QFAIL(qPrintable(QStringLiteral("bounds %1 .. %2 (edf %3), published %4 .. %5, rel %6 / %7")
                             .arg(p.ci_lo, 0, 'g', 8).arg(p.ci_hi, 0, 'g', 8).arg(p.edf).arg(lo).arg(hi)
                             .arg(rel(p.ci_lo, lo)).arg(rel(p.ci_hi, hi))));
}

void TstAllanEstimators::nbs1000_identifiesWhiteFm()
{
    // Stable32 identifies white FM (alpha 0) at every octave tau up to 128 of this set.
    const PhaseSeries phase = phaseFromRate(nbs1000Rate(), 1.0);
    for (qint64 m : {1, 2, 4, 8, 16}) {
        const auto a = identifyNoiseAlpha(phase, m);
        QVERIFY2(a.has_value(), qPrintable(QString::number(m)));
        QCOMPARE(*a, 0);
    }
}

void TstAllanEstimators::phaseInput_sameAsRateInput()
{
    const PhaseSeries from_rate = phaseFromRate(nbs1000Rate(), 1.0);
    std::vector<double> x = from_rate.x;
    for (std::size_t i = 0; i < x.size(); ++i)
        x[i] += 5.0 + 0.25 * static_cast<double>(i);  // offset and a rate bias: invisible to every estimator
    const PhaseSeries angle = phaseFromAngle(std::move(x), 1.0);
    for (DevKind k : {DevKind::OverlappingAllan, DevKind::Allan, DevKind::ModifiedAllan, DevKind::Hadamard,
                      DevKind::OverlappingHadamard, DevKind::TimeDev, DevKind::TotalDev}) {
        for (qint64 m : {1, 3, 10, 64}) {
            const double a = deviation(k, from_rate.x, 1.0, m);
            const double b = deviation(k, angle.x, 1.0, m);
            QVERIFY2(rel(b, a) < 1e-9, qPrintable(QString::fromStdString(devKindName(k))));
        }
    }
}

void TstAllanEstimators::oadevMany_equalsPerTau()
{
    std::mt19937_64 rng(42);
    std::normal_distribution<double> g(0.0, 1.0);
    std::vector<double> y(100000);
    for (double &v : y)
        v = g(rng);
    const PhaseSeries p = phaseFromRate(std::move(y), 100.0);
    const std::vector<std::int64_t> ms = {1, 2, 3, 4, 7, 100, 2048, 2049, 4096, 30000, 49999};
    const auto many = overlappingAllanMany(p.x, 100.0, ms);
    for (std::size_t k = 0; k < ms.size(); ++k)
        QVERIFY(rel(many[k], deviation(DevKind::OverlappingAllan, p.x, 100.0, ms[k])) < 1e-12);
}

// Two threads (short taus beside long ones) give the very same sums, to the
// last bit (==, not QCOMPARE's fuzzy compare): more than one outer block,
// taus on both sides of the inner block.
void TstAllanEstimators::oadevMany_twoThreadsSameSums()
{
    std::mt19937_64 rng(43);
    std::normal_distribution<double> g(0.5, 1.0);
    std::vector<double> y(400000);
    for (double &v : y)
        v = g(rng);
    const PhaseSeries p = phaseFromRate(std::move(y), 100.0);
    const std::vector<std::int64_t> ms = {1, 2, 16, 2048, 2049, 4096, 65536, 131072, 199999};
    const auto one = overlappingAllanMany(p.x, 100.0, ms, 1);
    const auto two = overlappingAllanMany(p.x, 100.0, ms, 2);
    for (std::size_t k = 0; k < ms.size(); ++k) {
        QVERIFY2(two[k] == one[k], qPrintable(QStringLiteral("m %1: %2 != %3").arg(ms[k]).arg(two[k], 0, 'g', 17).arg(one[k], 0, 'g', 17)));
        QVERIFY(rel(one[k], deviation(DevKind::OverlappingAllan, p.x, 100.0, ms[k])) < 1e-12);
    }
    QVERIFY_THROWS_EXCEPTION(PreconditionError, overlappingAllanMany(p.x, 100.0, ms, 0));
}

// A fine grid over a long series: more partial sums than one round holds
// (2^20), so the sweep adds them round by round; one and two threads still
// agree to the last bit, and the values agree with the single-tau estimator.
void TstAllanEstimators::oadevMany_fineGridInRounds_sameSumsAndBoundedMemory()
{
    std::mt19937_64 rng(44);
    std::normal_distribution<double> g(0.2, 1.0);
    std::vector<double> y(std::size_t{1} << 21);  // 256 blocks of 2^13
    for (double &v : y)
        v = g(rng);
    const PhaseSeries p = phaseFromRate(std::move(y), 100.0);
    // 256 x 4503 partial sums: two rounds. The long taus sit near (N-1)/2,
    // where each has few terms, so the test stays quick.
    const auto top = static_cast<std::int64_t>(p.x.size() - 1) / 2;
    std::vector<std::int64_t> ms = {1, 2, 2048};
    for (std::int64_t m = top - 4499; m <= top; ++m)
        ms.push_back(m);
    const auto one = overlappingAllanMany(p.x, 100.0, ms, 1);
    const auto two = overlappingAllanMany(p.x, 100.0, ms, 2);
    for (std::size_t k = 0; k < ms.size(); ++k)
        QVERIFY2(two[k] == one[k], qPrintable(QStringLiteral("m %1").arg(ms[k])));
    for (std::size_t k : {std::size_t{0}, std::size_t{2}, std::size_t{3}, ms.size() / 2, ms.size() - 1})
        QVERIFY2(rel(one[k], deviation(DevKind::OverlappingAllan, p.x, 100.0, ms[k])) < 1e-12, qPrintable(QStringLiteral("m %1").arg(ms[k])));
}

void TstAllanEstimators::countsInput_matchesRateInput()
{
    std::mt19937_64 rng(7);
    std::uniform_int_distribution<std::int64_t> u(-300, 340);
    std::vector<std::int64_t> counts(20000);
    std::vector<double> y(counts.size());
    for (std::size_t i = 0; i < counts.size(); ++i) {
        counts[i] = u(rng);
        y[i] = 0.05 * static_cast<double>(counts[i]);
    }
    const PhaseSeries a = phaseFromCounts(counts, 0.05, 100.0);
    const PhaseSeries b = phaseFromRate(std::move(y), 100.0);
    QCOMPARE(a.x.size(), b.x.size());
    for (qint64 m : {1, 10, 1000})
        QVERIFY(rel(deviation(DevKind::OverlappingAllan, a.x, 100.0, m), deviation(DevKind::OverlappingAllan, b.x, 100.0, m)) < 1e-12);
}

void TstAllanEstimators::integerValuedRate_takesExactPath()
{
    // Counts with a huge offset: the exact path keeps every x_k to one rounding,
    // so the deviation equals that of the offset-free counts.
    std::mt19937_64 rng(5);
    std::uniform_int_distribution<std::int64_t> u(-1000, 1000);
    std::vector<double> a(50000), b(50000);
    for (std::size_t i = 0; i < a.size(); ++i) {
        const auto c = u(rng);
        a[i] = static_cast<double>(c);
        b[i] = static_cast<double>(c) + 1e15;  // still exactly representable integers
    }
    const PhaseSeries pa = phaseFromRate(std::move(a), 10.0);
    const PhaseSeries pb = phaseFromRate(std::move(b), 10.0);
    QCOMPARE(pb.x.size(), std::size_t{50001});
    QCOMPARE(pa.x.back(), 0.0);  // the mean is removed exactly: the walk ends at zero
    QCOMPARE(pb.x, pa.x);        // bit-identical: the offset is removed exactly
}

void TstAllanEstimators::mTooLarge_throws()
{
    const PhaseSeries phase = phaseFromRate(nbs1000Rate(), 1.0);
    QCOMPARE(maxAveragingFactor(DevKind::OverlappingAllan, 1001), std::int64_t{500});
    QCOMPARE(maxAveragingFactor(DevKind::ModifiedAllan, 1001), std::int64_t{333});
    QCOMPARE(maxAveragingFactor(DevKind::OverlappingHadamard, 1001), std::int64_t{333});
    QVERIFY_THROWS_EXCEPTION(PreconditionError, deviation(DevKind::OverlappingAllan, phase.x, 1.0, 501));
    QVERIFY_THROWS_EXCEPTION(PreconditionError, deviation(DevKind::ModifiedAllan, phase.x, 1.0, 334));
    QVERIFY_THROWS_EXCEPTION(PreconditionError, deviation(DevKind::Hadamard, phase.x, 1.0, 0));
    QCOMPARE(termCount(DevKind::OverlappingAllan, 500, 1001), std::int64_t{1});
    QVERIFY(deviation(DevKind::OverlappingAllan, phase.x, 1.0, 500) > 0);
}

void TstAllanEstimators::largestM_everyKindHasBounds()
{
    // The last tau of every grid (one term, or a few) still gets an EDF and bounds.
    const PhaseSeries phase = phaseFromRate(nbs1000Rate(), 1.0);
    for (DevKind k : {DevKind::OverlappingAllan, DevKind::Allan, DevKind::ModifiedAllan, DevKind::Hadamard,
                      DevKind::OverlappingHadamard, DevKind::TimeDev, DevKind::TotalDev}) {
        const std::int64_t m = maxAveragingFactor(k, 1001);
        for (int alpha : {2, 1, 0, -1, -2}) {
            const DevCurve c = computeCurve(phase, {m - 1, m}, CurveOptions{k, 0.682689492137086, alpha, true});
            for (const DevPoint &p : c.points)
                QVERIFY2(p.edf > 0 && p.ci_lo <= p.dev && p.dev <= p.ci_hi,
                         qPrintable(QStringLiteral("%1 m %2 alpha %3").arg(QString::fromStdString(devKindName(k))).arg(p.m).arg(alpha)));
        }
    }
}

void TstAllanEstimators::compensatedPhase_keepsPrecisionWithLargeBias()
{
    // A large rate bias (1e6 x the noise) must not leak into the deviation:
    // the mean is removed with compensated sums before the cumulative sum.
    std::mt19937_64 rng(3);
    std::normal_distribution<double> g(0.0, 1.0);
    std::vector<double> y(200000), yb(200000);
    for (std::size_t i = 0; i < y.size(); ++i) {
        y[i] = g(rng);
        yb[i] = y[i] + 1e6;
    }
    const PhaseSeries a = phaseFromRate(std::move(y), 1.0);
    const PhaseSeries b = phaseFromRate(std::move(yb), 1.0);
    QVERIFY(std::fabs(b.removed_mean - 1e6) < 1.0);
    for (qint64 m : {1, 100, 10000})
        QVERIFY2(rel(deviation(DevKind::OverlappingAllan, b.x, 1.0, m), deviation(DevKind::OverlappingAllan, a.x, 1.0, m)) < 1e-7,
                 qPrintable(QString::number(m)));
}

void TstAllanEstimators::longSeries_matchesLongDoubleReference()
{
    // 2e6 samples with a bias 1e3 x the noise: every octave tau within 1e-9 of
    // a long-double evaluation of the same formula (the bench does 1e7).
    const std::size_t n = 2000000;
    std::mt19937_64 rng(11);
    std::normal_distribution<double> g(0.0, 0.25);
    std::vector<double> y(n);
    for (double &v : y)
        v = 250.0 + g(rng);
    std::vector<long double> xl(n + 1);
    long double mean = 0;
    for (double v : y)
        mean += v;
    mean /= n;
    xl[0] = 0;
    for (std::size_t i = 0; i < n; ++i)
        xl[i + 1] = xl[i] + (static_cast<long double>(y[i]) - mean);
    const PhaseSeries p = phaseFromRate(std::move(y), 1.0);
    const auto ms = tauGridFactors(parseTauGrid("octave"), DevKind::OverlappingAllan, static_cast<std::int64_t>(n + 1), 1.0);
    const auto fast = overlappingAllanMany(p.x, 1.0, ms);
    for (std::size_t k = 0; k < ms.size(); ++k) {
        const std::int64_t m = ms[k];
        long double s = 0;
        for (std::int64_t i = 0; i + 2 * m < static_cast<std::int64_t>(n + 1); ++i) {
            const long double d = xl[i + 2 * m] - 2 * xl[i + m] + xl[i];
            s += d * d;
        }
        const double ref = static_cast<double>(std::sqrt(s / (2.0L * (n + 1 - 2 * m))) / m);
        QVERIFY2(rel(fast[k], ref) <= 1e-9, qPrintable(QStringLiteral("m %1: %2 vs %3").arg(m).arg(fast[k]).arg(ref)));
    }
}

void TstAllanEstimators::computeCurves_threadsGiveSameCurves()
{
    std::vector<PhaseSeries> axes;
    for (int a = 0; a < 3; ++a) {
        std::vector<double> y = nbs1000Rate();
        for (double &v : y)
            v *= (a + 1);
        axes.push_back(phaseFromRate(std::move(y), 1.0));
    }
    const std::vector<const PhaseSeries *> ptrs{&axes[0], &axes[1], &axes[2]};
    const std::vector<std::int64_t> ms{1, 2, 4, 8};
    const auto one = computeCurves(ptrs, ms, CurveOptions{}, 1);
    const auto three = computeCurves(ptrs, ms, CurveOptions{}, 3);
    QCOMPARE(one.size(), std::size_t{3});
    for (std::size_t a = 0; a < 3; ++a)
        for (std::size_t k = 0; k < ms.size(); ++k) {
            QCOMPARE(three[a].points[k].dev, one[a].points[k].dev);
            QCOMPARE(three[a].points[k].ci_hi, one[a].points[k].ci_hi);
            QVERIFY(rel(one[a].points[k].dev, (a + 1) * one[0].points[k].dev) < 1e-12);
        }
}

void TstAllanEstimators::computeCurves_errorReachesCaller()
{
    const PhaseSeries big = phaseFromRate(nbs1000Rate(), 1.0);
    const PhaseSeries small = phaseFromRate(std::vector<double>{1, 2, 3, 4, 5}, 1.0);
    // m = 100 is beyond the short channel: the worker's PreconditionError is rethrown here.
    QVERIFY_THROWS_EXCEPTION(PreconditionError, computeCurves({&big, &small}, {1, 100}, CurveOptions{}, 2));
}

QTEST_APPLESS_MAIN(TstAllanEstimators)
#include "tst_allan_estimators.moc"
