// Two-axis shortcut under the orthogonality assumption (article eq. 32-38).
#include "test_support.h"

#include "imualign/core/errors.h"
#include "imualign/core/two_axis.h"

#include <Eigen/Geometry>
#include <QTest>

#include <cmath>
#include <random>

using namespace imualign;
using namespace imualign::test;

namespace {

// An orthogonal triad turned rigidly by small angles, with scale errors on y and z:
// M = diag(1, s_y, s_z) R^T (rows are the gyro axes in the reference frame).
Eigen::Matrix3d rotatedTriad(double rx_deg, double ry_deg, double rz_deg, double sy, double sz)
{
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(rz_deg * kDegToRad, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(ry_deg * kDegToRad, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(rx_deg * kDegToRad, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    return Eigen::Vector3d(1, sy, sz).asDiagonal() * R.transpose();
}

}  // namespace

class TstTwoAxis : public QObject {
    Q_OBJECT

private slots:
    void orthogonalTriad_completedExactly()
    {
        std::mt19937_64 rng(38);
        std::uniform_real_distribution<double> a(-2, 2), s(-0.01, 0.01);
        for (int k = 0; k < 100; ++k) {
            const Eigen::Matrix3d M = rotatedTriad(a(rng), a(rng), a(rng), 1 + s(rng), 1 + s(rng));
            const TwoAxisEstimate e = responseFromTwoAxes(M.col(1), M.col(2), 0.05);
            QCOMPARE_LE((e.M - M).cwiseAbs().maxCoeff(), 1e-12);
            QVERIFY(!e.x_scale_measured);
        }
    }

    // The article's M21 = M12 has the wrong sign for a rotated triad: its error is 2|M12|.
    void articleEq35_wrongSignForRotatedTriad()
    {
        const Eigen::Matrix3d M = rotatedTriad(0, 0, 1.0, 1, 1);  // 1 deg about z
        QVERIFY(M(0, 1) * M(1, 0) < 0);                           // M21 = -M12 physically
        const TwoAxisEstimate art = responseFromTwoAxes(M.col(1), M.col(2), 0.05, TwoAxisCompletion::ArticleEq35to37);
        const TwoAxisEstimate ort = responseFromTwoAxes(M.col(1), M.col(2), 0.05);
        QCOMPARE_LE(std::abs(std::abs(art.M(1, 0) - M(1, 0)) - 2 * std::abs(M(0, 1))), 1e-12);
        QCOMPARE_LE(std::abs(ort.M(1, 0) - M(1, 0)), 1e-15);
        QCOMPARE_LE(std::abs(art.M(0, 0) - M(0, 0)), 1e-15);  // eq. 37 itself is right
    }

    // For a symmetric M (a shear, not a rotation) eq. 35-36 hold as printed.
    void articleEq35_exactForSymmetricM()
    {
        Eigen::Matrix3d M;
        const double a = 0.01, b = -0.02, c = 0.005;
        M << std::sqrt(1 - a * a - b * b), a, b, a, 1.0, c, b, c, 1.0;
        const TwoAxisEstimate art = responseFromTwoAxes(M.col(1), M.col(2), 0, TwoAxisCompletion::ArticleEq35to37);
        QCOMPARE_LE((art.M - M).cwiseAbs().maxCoeff(), 1e-15);
    }

    // A triad that is not orthogonal by phi_e: the inferred elements stay within the bound.
    void nonOrthogonalTriad_errorWithinStatedBound_data()
    {
        QTest::addColumn<double>("phi_e_deg");
        QTest::newRow("ADIS16485 0.05 deg") << 0.05;
        QTest::newRow("0.5 deg") << 0.5;
    }
    void nonOrthogonalTriad_errorWithinStatedBound()
    {
        QFETCH(double, phi_e_deg);
        std::mt19937_64 rng(3);
        std::uniform_real_distribution<double> a(-2, 2), dir(0, 2 * M_PI);
        double worst_ratio = 0;
        for (int k = 0; k < 200; ++k) {
            Eigen::Matrix3d M = rotatedTriad(a(rng), a(rng), a(rng), 1.003, 0.998);
            // Tilt gyro y's axis by phi_e within the plane it shares with x (worst case for M21).
            Eigen::Vector3d y_axis = M.row(1).normalized().transpose();
            const Eigen::Vector3d x_axis = M.row(0).transpose();
            const double tilt = phi_e_deg * kDegToRad * std::cos(dir(rng));
            y_axis = (std::cos(tilt) * y_axis + std::sin(tilt) * x_axis).normalized();
            M.row(1) = 1.003 * y_axis.transpose();
            const TwoAxisEstimate e = responseFromTwoAxes(M.col(1), M.col(2), phi_e_deg);
            const double err = std::abs(e.M(1, 0) - M(1, 0));
            QVERIFY2(err <= e.max_error_M21 * (1 + 1e-6),
                     qPrintable(QStringLiteral("error %1 > bound %2").arg(err).arg(e.max_error_M21)));
            worst_ratio = std::max(worst_ratio, err / e.max_error_M21);
        }
        QVERIFY2(worst_ratio > 0.9, qPrintable(QStringLiteral("bound is loose: worst %1").arg(worst_ratio)));
    }

    void badInput_refused()
    {
        QVERIFY_THROWS_EXCEPTION(PreconditionError,
                                 responseFromTwoAxes(Eigen::Vector3d(0.8, 1, 0), Eigen::Vector3d(0.8, 0, 1), 0.05));
        QVERIFY_THROWS_EXCEPTION(PreconditionError,
                                 responseFromTwoAxes(Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1), -1));
    }
};

QTEST_APPLESS_MAIN(TstTwoAxis)
#include "tst_two_axis.moc"
