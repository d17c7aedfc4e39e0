// Article Example 2 and eq. 5-13, plus the forward direction.
#include "imualign/core/errors.h"
#include "imualign/core/maneuver.h"

#include <QTest>

#include <cmath>

using namespace imualign;

namespace {
constexpr double kDeg = M_PI / 180.0;
}

class TstManeuver : public QObject {
    Q_OBJECT

private slots:
    void example2_reproducesArticleNumbers_data()
    {
        QTest::addColumn<int>("gyro");
        QTest::addColumn<int>("axis");
        QTest::addColumn<double>("article");
        QTest::addColumn<double>("tolerance");
        QTest::newRow("phi_YZ <= 1.9 deg") << 1 << 2 << 1.9 << 0.05;
        QTest::newRow("phi_YZ <= 1.91 deg") << 1 << 2 << 1.91 << 0.005;
        QTest::newRow("Psi_Z <= 14.8 deg") << 2 << 2 << 14.8 << 0.05;
    }
    void example2_reproducesArticleNumbers()
    {
        QFETCH(int, gyro);
        QFETCH(int, axis);
        QFETCH(double, article);
        QFETCH(double, tolerance);
        const auto a = allowableMisalignment({0, 0, 30}, {1, 1, 1}, {false, true, true});
        QVERIFY(a.term_limit_deg[gyro][axis].has_value());
        const double got = *a.term_limit_deg[gyro][axis];
        QVERIFY2(std::abs(got - article) <= tolerance, qPrintable(QString::number(got, 'g', 10)));
    }

    void example2_exactAndGoverning()
    {
        const auto a = allowableMisalignment({0, 0, 30}, {1, 1, 1}, {false, true, true});
        QCOMPARE_LE(std::abs(*a.term_limit_deg[1][2] - std::asin(1.0 / 30.0) / kDeg), 1e-12);
        QCOMPARE_LE(std::abs(*a.term_limit_deg[2][2] - std::acos(1.0 - 1.0 / 30.0) / kDeg), 1e-12);
        QVERIFY(a.governing_deg.has_value());
        QCOMPARE_LE(std::abs(*a.governing_deg - 1.9), 0.05);  // "~1.9 deg" drives the requirement
        QCOMPARE(a.governing_terms.size(), size_t(1));
        QCOMPARE(a.governing_terms[0].gyro, 1);
        QCOMPARE(a.governing_terms[0].axis, 2);
        // No rotation about X or Y: those terms are unconstrained, gyro X carries no requirement.
        QVERIFY(!a.term_limit_deg[1][0] && !a.term_limit_deg[1][1] && !a.term_limit_deg[0][2]);
    }

    void allGyrosConstrained_tieIsReported()
    {
        const auto a = allowableMisalignment({0, 0, 30}, {1, 1, 1});
        QCOMPARE(a.governing_terms.size(), size_t(2));  // phi_XZ and phi_YZ
        QCOMPARE_LE(std::abs(*a.joint_limit_deg[2] - *a.term_limit_deg[2][2]), 1e-9);
    }

    // When several terms act at once the joint limit is the tighter one, and
    // it is exactly at the boundary of the error budget.
    void jointLimit_meetsErrorBudgetExactly()
    {
        const Eigen::Vector3d theta(10, -20, 30), e(0.5, 1.0, 2.0);
        const auto a = allowableMisalignment(theta, e);
        for (int i = 0; i < 3; ++i) {
            QVERIFY(a.joint_limit_deg[i].has_value());
            const double r = *a.joint_limit_deg[i] * kDeg;
            double err = std::abs(theta[i]) * (1 - std::cos(r));
            for (int j = 0; j < 3; ++j)
                if (j != i)
                    err += std::abs(theta[j]) * std::sin(r);
            QCOMPARE_LE(std::abs(err - e[i]), 1e-9);
            for (int j = 0; j < 3; ++j)
                if (a.term_limit_deg[i][j])
                    QVERIFY(*a.joint_limit_deg[i] <= *a.term_limit_deg[i][j] + 1e-12);
        }
    }

    // Forward direction: at the allowed limit the predicted error equals the allowed error.
    void forward_atLimitPredictsAllowedError()
    {
        const auto a = allowableMisalignment({0, 0, 30}, {1, 1, 1}, {false, true, true});
        Eigen::Matrix3d angles = Eigen::Matrix3d::Zero();
        angles(1, 2) = *a.term_limit_deg[1][2];  // phi_YZ at its limit
        angles(2, 2) = *a.term_limit_deg[2][2];  // Psi_Z at its limit
        const Eigen::Vector3d err = predictedAngleErrorDeg(responseFromAngles(angles), {0, 0, 30});
        QCOMPARE_LE(std::abs(err[1] - 1.0), 1e-12);
        QCOMPARE_LE(std::abs(err[2] + 1.0), 1e-12);  // theta_ZG falls short of theta_Zw by 1 deg
        QCOMPARE_LE(std::abs(err[0]), 1e-12);
    }

    void responseFromAngles_isEquation16()
    {
        Eigen::Matrix3d angles;
        angles << 1, 2, 3, 4, 5, 6, 7, 8, 9;
        const Eigen::Matrix3d m = responseFromAngles(angles);
        QCOMPARE(m(0, 0), std::cos(1 * kDeg));
        QCOMPARE(m(0, 1), std::sin(2 * kDeg));
        QCOMPARE(m(2, 1), std::sin(8 * kDeg));
        QCOMPARE(m(2, 2), std::cos(9 * kDeg));
    }

    void badInput_throws()
    {
        QVERIFY_THROWS_EXCEPTION(PreconditionError, allowableMisalignment({0, 0, 30}, {0, 1, 1}));
        QVERIFY_THROWS_EXCEPTION(PreconditionError, allowableMisalignment({0, NAN, 30}, {1, 1, 1}));
        // An unconstrained gyro's limit is not checked.
        QVERIFY(allowableMisalignment({0, 0, 30}, {0, 1, 1}, {false, true, true}).governing_deg);
    }
};

QTEST_APPLESS_MAIN(TstManeuver)
#include "tst_maneuver.moc"
