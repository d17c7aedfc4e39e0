// Estimating M (article eq. 14-31): +/- pairs, general least squares,
// drift-robust ordering, the angle form, and honest uncertainties.
#include "test_support.h"

#include "imualign/core/errors.h"
#include "imualign/core/response_fit.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace imualign;
using namespace imualign::test;

class TstResponseFit : public QObject {
    Q_OBJECT

private slots:
    // Eq. 28-30: G_ZP = M32 w + b, G_ZN = -M32 w + b -> M32 = (G_ZP - G_ZN) / 2w.
    void pair_biasCancels()
    {
        Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
        M(2, 1) = 0.0123;
        const Eigen::Vector3d bias(0.5, -0.3, 0.7);
        const ColumnEstimate c = columnFromPair(makeStep(M, bias, 1, 100), makeStep(M, bias, 1, -100), 1);
        QCOMPARE_LE(std::abs(c.column[2] - 0.0123), 1e-15);
        QCOMPARE_LE((c.column - M.col(1)).norm(), 1e-15);
    }

    void noiseFree_randomM_recoveredTo1e12_data()
    {
        QTest::addColumn<int>("method");
        QTest::newRow("pairs (eq. 30)") << 0;
        QTest::newRow("least squares, one rate") << 1;
        QTest::newRow("least squares, three rates") << 2;
        QTest::newRow("least squares with drift term, + - - +") << 3;
        QTest::newRow("+ - - + sequence") << 4;
    }
    void noiseFree_randomM_recoveredTo1e12()
    {
        QFETCH(int, method);
        std::mt19937_64 rng(20261213 + method);
        std::uniform_real_distribution<double> b(-1.0, 1.0);
        for (int trial = 0; trial < 200; ++trial) {
            const Eigen::Matrix3d M = randomResponse(rng);
            const Eigen::Vector3d bias(b(rng), b(rng), b(rng));
            Eigen::Matrix3d est;
            if (method == 0) {
                std::array<std::array<RateStep, 2>, 3> pairs;
                for (int j = 0; j < 3; ++j)
                    pairs[j] = {makeStep(M, bias, j, 100), makeStep(M, bias, j, -100)};
                est = responseFromPairs(pairs).M;
            } else if (method == 1) {
                est = fitResponse(plusMinusSteps(M, bias, 100)).M;
            } else if (method == 2) {
                std::vector<RateStep> steps;
                for (double w : {50.0, 100.0, 300.0})
                    for (const auto &s : plusMinusSteps(M, bias, w))
                        steps.push_back(s);
                const ResponseFit f = fitResponse(steps);
                est = f.M;
                QCOMPARE_LE((f.bias_dps - bias).norm(), 1e-12);
                for (int i = 0; i < 3; ++i)
                    QCOMPARE_LE(*f.nonlinearity_ppm[i], 1e-6);  // a linear gyro has no nonlinearity
            } else {
                const Eigen::Vector3d drift(1e-3, -2e-3, 5e-4);
                std::vector<RateStep> steps;
                double t = 0;
                for (int j = 0; j < 3; ++j)
                    for (double sign : {1.0, -1.0, -1.0, 1.0})
                        steps.push_back(makeStep(M, bias, j, sign * 100, t += 10, drift));
                if (method == 3) {
                    FitOptions o;
                    o.fit_linear_drift = true;
                    const ResponseFit f = fitResponse(steps, o);
                    est = f.M;
                    QCOMPARE_LE((f.drift_dps_per_s - drift).norm(), 1e-12);
                } else {
                    for (int j = 0; j < 3; ++j)
                        est.col(j) = columnFromSequence(std::span(steps).subspan(4 * j, 4), j).column;
                }
            }
            QVERIFY2((est - M).cwiseAbs().maxCoeff() <= 1e-12,
                     qPrintable(QStringLiteral("trial %1: max error %2").arg(trial).arg((est - M).cwiseAbs().maxCoeff())));
        }
    }

    // With seeded noise the errors must be consistent with the reported
    // uncertainties: normalised errors with unit variance, ~95 % within 1.96 u.
    void noisy_errorsConsistentWithUncertainty_data()
    {
        QTest::addColumn<int>("method");
        QTest::newRow("pairs") << 0;
        QTest::newRow("least squares, two rates") << 1;
        QTest::newRow("least squares with drift") << 2;
    }
    void noisy_errorsConsistentWithUncertainty()
    {
        QFETCH(int, method);
        std::mt19937_64 rng(777 + method);
        const double u = 0.005;  // standard uncertainty of each window mean, deg/s
        double sum_z2 = 0;
        int within = 0, count = 0;
        for (int trial = 0; trial < 1000; ++trial) {
            const Eigen::Matrix3d M = randomResponse(rng);
            const Eigen::Vector3d bias(0.1, -0.2, 0.05);
            Eigen::Matrix3d est, est_u;
            if (method == 0) {
                std::array<std::array<RateStep, 2>, 3> pairs;
                for (int j = 0; j < 3; ++j)
                    pairs[j] = {makeStep(M, bias, j, 100, 0, kZero, u, &rng), makeStep(M, bias, j, -100, 0, kZero, u, &rng)};
                const PairEstimate e = responseFromPairs(pairs);
                est = e.M;
                est_u = e.M_u;
            } else {
                std::vector<RateStep> steps;
                double t = 0;
                for (double w : {60.0, 120.0})
                    for (int j = 0; j < 3; ++j)
                        for (double sign : {1.0, -1.0})
                            steps.push_back(makeStep(M, bias, j, sign * w, t += 5, kZero, u, &rng));
                FitOptions o;
                o.fit_linear_drift = method == 2;
                const ResponseFit f = fitResponse(steps, o);
                est = f.M;
                est_u = f.M_u;
            }
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) {
                    const double z = (est(i, j) - M(i, j)) / est_u(i, j);
                    sum_z2 += z * z;
                    within += std::abs(z) <= 1.959964 ? 1 : 0;
                    ++count;
                }
        }
        const double var = sum_z2 / count;
        const double frac = double(within) / count;
        QVERIFY2(var > 0.93 && var < 1.07, qPrintable(QStringLiteral("normalised error variance %1").arg(var)));
        QVERIFY2(frac > 0.94 && frac < 0.96, qPrintable(QStringLiteral("fraction within 95 %% interval %1").arg(frac)));
    }

    // Pair uncertainty is sigma / (sqrt(2) w) for window sigma (two independent window means).
    void pairUncertainty_isSigmaOverRoot2W()
    {
        const Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
        const ColumnEstimate c =
            columnFromPair(makeStep(M, kZero, 0, 100, 0, kZero, 0.004), makeStep(M, kZero, 0, -100, 0, kZero, 0.004), 0);
        QCOMPARE_LE(std::abs(c.column_u[1] - 0.004 / (std::sqrt(2.0) * 100)), 1e-18);
    }

    // A linear bias drift biases + - by d*dt/(2w); + - - + cancels it.
    void drift_plusMinusBiased_plusMinusMinusPlusCancels()
    {
        const Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
        const Eigen::Vector3d drift(0, 0.01, 0);  // deg/s per s on gyro y
        const double dt = 20, w = 100;
        const std::vector<RateStep> pm = {makeStep(M, kZero, 0, w, 0, drift), makeStep(M, kZero, 0, -w, dt, drift)};
        const std::vector<RateStep> pmmp = {makeStep(M, kZero, 0, w, 0, drift), makeStep(M, kZero, 0, -w, dt, drift),
                                            makeStep(M, kZero, 0, -w, 2 * dt, drift), makeStep(M, kZero, 0, w, 3 * dt, drift)};
        const double err_pm = columnFromSequence(pm, 0).column[1] - M(1, 0);
        const double err_pmmp = columnFromSequence(pmmp, 0).column[1] - M(1, 0);
        QCOMPARE_LE(std::abs(err_pm - (-0.01 * dt / (2 * w))), 1e-15);  // -0.001: 0.057 deg of false misalignment
        QVERIFY(std::abs(err_pm) > 5e-4);
        QCOMPARE_LE(std::abs(err_pmmp), 1e-15);
    }

    void unbalancedSequence_refused()
    {
        const Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
        const std::vector<RateStep> s = {makeStep(M, kZero, 0, 100), makeStep(M, kZero, 0, 100), makeStep(M, kZero, 0, -100)};
        QVERIFY_THROWS_EXCEPTION(PreconditionError, columnFromSequence(s, 0));
    }

    void singularDesign_refusedWithReason_data()
    {
        QTest::addColumn<int>("case_");
        QTest::addColumn<QString>("mention");
        QTest::newRow("z never rotated") << 0 << "no step rotates about z";
        QTest::newRow("only positive rates") << 1 << "bias is not separable";
        QTest::newRow("too few steps") << 2 << "cannot determine";
    }
    void singularDesign_refusedWithReason()
    {
        QFETCH(int, case_);
        QFETCH(QString, mention);
        const Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
        std::vector<RateStep> steps;
        if (case_ == 0) {
            for (int j = 0; j < 2; ++j) {
                steps.push_back(makeStep(M, kZero, j, 100));
                steps.push_back(makeStep(M, kZero, j, -100));
            }
        } else if (case_ == 1) {
            // One positive rate per axis: the bias cannot be told from the scale.
            steps = {makeStep(M, kZero, 0, 100), makeStep(M, kZero, 1, 100), makeStep(M, kZero, 2, 100), makeStep(M, kZero, 0, 100)};
        } else {
            steps = {makeStep(M, kZero, 0, 100), makeStep(M, kZero, 1, 100), makeStep(M, kZero, 2, -100)};
        }
        try {
            fitResponse(steps);
            QFAIL("expected PreconditionError");
        } catch (const PreconditionError &e) {
            QVERIFY2(QString::fromStdString(e.what()).contains(mention), e.what());
        }
    }

    // Quadratic scale error shows up as nonlinearity; its size is predictable.
    void nonlinearity_detectsQuadraticTerm()
    {
        const Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
        const double c = 1e-6;  // deg/s per (deg/s)^2 on gyro x
        std::vector<RateStep> steps;
        for (double w : {100.0, 200.0, 300.0})
            for (int j = 0; j < 3; ++j)
                for (double sign : {1.0, -1.0}) {
                    RateStep s = makeStep(M, kZero, j, sign * w);
                    s.gyro_mean_u_dps = Eigen::Vector3d::Constant(1e-4);
                    s.gyro_mean_dps[0] += c * s.table_rate_dps[0] * s.table_rate_dps[0];
                    steps.push_back(s);
                }
        const ResponseFit f = fitResponse(steps);
        QVERIFY(*f.nonlinearity_ppm[0] > 100);  // ~ c*w^2 residual / (1 * 300) ~ 1e-4 = 100s of ppm
        QCOMPARE_LE(*f.nonlinearity_ppm[1], 1e-6);
        QVERIFY(*f.reduced_chi2[0] > 10);        // the model does not fit gyro x
        QCOMPARE_LE(*f.reduced_chi2[1], 1e-12);  // noise-free and linear
    }

    void asymmetry_measuredWhenIdentifiable()
    {
        // Gyro x scale 1.001 for positive, 0.999 for negative rates: 2000 ppm asymmetry.
        std::vector<RateStep> steps;
        const Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
        for (double w : {50.0, 100.0, -50.0, -100.0})
            for (int j = 0; j < 3; ++j) {
                RateStep s = makeStep(M, Eigen::Vector3d(0.2, 0, 0), j, w);
                if (j == 0)
                    s.gyro_mean_dps[0] = (w > 0 ? 1.001 : 0.999) * w + 0.2;
                steps.push_back(s);
            }
        const ResponseFit f = fitResponse(steps);
        QVERIFY(f.asymmetry_ppm[0].has_value());
        QCOMPARE_LE(std::abs(*f.asymmetry_ppm[0] - 2000.0), 1e-6);
        QCOMPARE_LE(std::abs(*f.asymmetry_ppm[1]), 1e-6);

        // One rate per sign and no static step: not identifiable, so not reported.
        const ResponseFit g = fitResponse(plusMinusSteps(M, kZero, 100));
        QVERIFY(!g.asymmetry_ppm[0].has_value());
    }

    // Eq. 31: integrated gyro angles against table angles.
    void angleForm_recoversMAndBias()
    {
        std::mt19937_64 rng(31);
        const Eigen::Matrix3d M = randomResponse(rng);
        const Eigen::Vector3d bias(0.01, -0.02, 0.03);
        std::vector<AngleStep> steps;
        for (int j = 0; j < 3; ++j)
            for (double angle : {360.0, -360.0, 720.0}) {
                AngleStep s;
                s.table_angle_deg = Eigen::Vector3d::Zero();
                s.table_angle_deg[j] = angle;
                s.duration_s = std::abs(angle) / 90.0;
                s.gyro_angle_deg = M * s.table_angle_deg + bias * s.duration_s;
                s.gyro_angle_u_deg = Eigen::Vector3d::Constant(0.01);
                steps.push_back(s);
            }
        const ResponseFit f = fitAngleResponse(steps);
        QCOMPARE_LE((f.M - M).cwiseAbs().maxCoeff(), 1e-12);
        QCOMPARE_LE((f.bias_dps - bias).norm(), 1e-12);
    }

    // Rate ripple over a move does not change the integrated angle.
    void angleForm_insensitiveToRateRipple()
    {
        const double fs = 1000, T = 4.0, w = 90.0;  // a 360 deg move
        std::vector<Eigen::Vector3d> samples;
        for (int k = 0; k < int(fs * T); ++k) {
            const double t = (k + 0.5) / fs;
            // 5 % ripple at 10 Hz, integrating to zero over whole periods.
            samples.emplace_back(0, 0, w * (1 + 0.05 * std::sin(2 * M_PI * 10 * t)));
        }
        const Eigen::Vector3d angle = integrateRateDeg(samples, fs);
        QCOMPARE_LE(std::abs(angle[2] - 360.0), 1e-9);
        QVERIFY_THROWS_EXCEPTION(PreconditionError, integrateRateDeg(samples, 0));
    }
};

QTEST_APPLESS_MAIN(TstResponseFit)
#include "tst_response_fit.moc"
