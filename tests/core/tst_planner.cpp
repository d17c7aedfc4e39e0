// Article Example 3: noise limit and averaging time.
#include "imualign/core/errors.h"
#include "imualign/core/planner.h"

#include <QTest>

#include <cmath>
#include <sstream>

using namespace imualign;

class TstPlanner : public QObject {
    Q_OBJECT

private slots:
    void example3_reproducesArticleNumbers_data()
    {
        QTest::addColumn<QString>("quantity");
        QTest::addColumn<double>("article");
        QTest::addColumn<double>("tolerance");
        QTest::newRow("limit 0.017 deg/s") << "limit_dps" << 0.017 << 0.0005;
        QTest::newRow("limit 0.01745 deg/s") << "limit_dps" << 0.01745 << 0.000005;
        QTest::newRow("limit ~62 deg/h") << "limit_dph" << 62.0 << 1.0;
        QTest::newRow("limit 62.8 deg/h") << "limit_dph" << 62.8 << 0.05;
        QTest::newRow("tau 0.082 s from 0.3 deg/rt-h") << "tau_s" << 0.082 << 0.0005;
    }
    void example3_reproducesArticleNumbers()
    {
        QFETCH(QString, quantity);
        QFETCH(double, article);
        QFETCH(double, tolerance);
        const double limit = noiseLimitDps(100, 0.1, 10);
        const double got = quantity == "limit_dps"   ? limit
                           : quantity == "limit_dph" ? limit * 3600
                                                     : averagingTimeFromArwS(0.3, limit);
        QVERIFY2(std::abs(got - article) <= tolerance, qPrintable(QString::number(got, 'g', 10)));
    }

    // The ADIS16485's noise density: 0.005/sqrt(0.1) = 0.016 deg/s = 57 deg/h at the article's 0.1 s.
    void example3_articleAveragingTimeHasMargin()
    {
        const double sigma_at_0p1 = 0.005 / std::sqrt(0.1);
        QCOMPARE_LE(std::abs(sigma_at_0p1 * 3600 - 56.9), 0.1);
        QVERIFY(sigma_at_0p1 < noiseLimitDps(100, 0.1, 10));
    }

    // A white-noise curve sampled at octaves: the crossing is exact in log-log.
    void curve_whiteNoiseCrossingMatchesArw()
    {
        std::vector<AdevPoint> curve;
        for (double tau = 1.0 / 2460; tau < 100; tau *= 2)
            curve.push_back({tau, 0.005 / std::sqrt(tau)});
        const AveragingPlan plan = planFromAdevCurve(curve, 100, 0.1, 10);
        QVERIFY(plan.averaging_time_s.has_value());
        QCOMPARE_LE(std::abs(*plan.averaging_time_s / averagingTimeFromArwS(0.3, plan.noise_limit_dps) - 1), 1e-12);
        QVERIFY(!plan.rate_needed_dps);
    }

    void curve_floorAboveLimit_saysWhichRateWould()
    {
        // Floor of 0.05 deg/s (180 deg/h) at tau = 10 s.
        const std::vector<AdevPoint> curve = {{0.1, 0.2}, {1, 0.08}, {10, 0.05}, {100, 0.07}};
        const AveragingPlan plan = planFromAdevCurve(curve, 100, 0.1, 10);
        QVERIFY(!plan.averaging_time_s);
        QCOMPARE(plan.floor_dps, 0.05);
        QCOMPARE(plan.floor_tau_s, 10.0);
        QVERIFY(plan.rate_needed_dps.has_value());
        // At that rate the limit equals the floor.
        QCOMPARE_LE(std::abs(noiseLimitDps(*plan.rate_needed_dps, 0.1, 10) - 0.05), 1e-15);
    }

    void curve_belowLimitAtFirstPoint()
    {
        const AveragingPlan plan = planFromAdevCurve({{0.5, 0.001}, {1, 0.0008}}, 100, 0.1, 10);
        QVERIFY(plan.limit_met_at_first_point);
        QCOMPARE(*plan.averaging_time_s, 0.5);
    }

    void readCsv_acceptsHeaderCommentsAndExtraColumns()
    {
        std::istringstream in("# from a static capture\ntau_s,dev,ci_lo\n\n0.1, 0.02, 0.019\n1,0.006,0.005\n");
        const auto c = readAdevCsv(in, "curve.csv");
        QCOMPARE(c.size(), size_t(2));
        QCOMPARE(c[1].tau_s, 1.0);
        QCOMPARE(c[1].adev_dps, 0.006);
    }

    void readCsv_badRows_nameFileAndLine_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("mention");
        QTest::newRow("empty") << "" << "curve.csv: no data rows";
        QTest::newRow("only comments") << "# x\n" << "curve.csv: no data rows";
        QTest::newRow("non-numeric") << "0.1,0.02\n1,abc\n" << "curve.csv:2";
        QTest::newRow("nan") << "0.1,nan\n" << "curve.csv:1";
        QTest::newRow("one column") << "0.1\n" << "curve.csv:1";
        QTest::newRow("negative tau") << "-1,0.1\n" << "curve.csv:1";
        QTest::newRow("zero dev") << "1,0\n" << "curve.csv:1";
        QTest::newRow("tau not increasing") << "1,0.1\n1,0.05\n" << "curve.csv:2";
    }
    void readCsv_badRows_nameFileAndLine()
    {
        QFETCH(QString, text);
        QFETCH(QString, mention);
        std::istringstream in(text.toStdString());
        try {
            readAdevCsv(in, "curve.csv");
            QFAIL("expected PreconditionError");
        } catch (const PreconditionError &e) {
            QVERIFY2(QString::fromStdString(e.what()).startsWith(mention), e.what());
        }
    }

    void wholeRevolutions_roundsUp()
    {
        QCOMPARE_LE(std::abs(roundUpToWholeRevolutionsS(0.082, 100) - 3.6), 1e-12);
        QCOMPARE_LE(std::abs(roundUpToWholeRevolutionsS(3.6, 100) - 3.6), 1e-12);
        QCOMPARE_LE(std::abs(roundUpToWholeRevolutionsS(3.7, -100) - 7.2), 1e-12);
    }

    void badInput_throws()
    {
        QVERIFY_THROWS_EXCEPTION(PreconditionError, noiseLimitDps(0, 0.1, 10));
        QVERIFY_THROWS_EXCEPTION(PreconditionError, noiseLimitDps(100, 90, 10));
        QVERIFY_THROWS_EXCEPTION(PreconditionError, noiseLimitDps(100, 0.1, -1));
        QVERIFY_THROWS_EXCEPTION(PreconditionError, averagingTimeFromArwS(0, 0.01));
    }
};

QTEST_APPLESS_MAIN(TstPlanner)
#include "tst_planner.moc"
