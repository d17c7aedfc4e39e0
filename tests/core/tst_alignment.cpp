// Alignment matrix A = M^-1 (eq. 15), decomposition and verification residuals.
#include "test_support.h"

#include "imualign/core/alignment.h"
#include "imualign/core/errors.h"

#include <Eigen/Geometry>
#include <QTest>

#include <cmath>
#include <random>

using namespace imualign;
using namespace imualign::test;

namespace {

// Unit rows from misalignment angles, then scaled: M = diag(s) U.
Eigen::Matrix3d responseFromDecomposition(const Eigen::Vector3d &scale, const Eigen::Matrix3d &phi_deg)
{
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i) {
        double rest = 1.0;
        for (int j = 0; j < 3; ++j)
            if (j != i) {
                m(i, j) = std::sin(phi_deg(i, j) * kDegToRad);
                rest -= m(i, j) * m(i, j);
            }
        m(i, i) = std::sqrt(rest);
        m.row(i) *= scale[i];
    }
    return m;
}

VerificationPair pairThrough(const Eigen::Matrix3d &M, const Eigen::Vector3d &axis, double w, const Eigen::Vector3d &bias)
{
    VerificationPair p;
    p.axis = axis;
    p.rate_dps = w;
    p.gyro_pos_dps = M * (axis.normalized() * w) + bias;
    p.gyro_neg_dps = M * (-axis.normalized() * w) + bias;
    p.gyro_pos_u_dps = p.gyro_neg_u_dps = Eigen::Vector3d::Constant(0.001);
    return p;
}

}  // namespace

class TstAlignment : public QObject {
    Q_OBJECT

private slots:
    void inverse_randomM_isExact()
    {
        std::mt19937_64 rng(15);
        for (int k = 0; k < 100; ++k) {
            const Eigen::Matrix3d M = randomResponse(rng);
            const AlignmentMatrix a = alignmentFromResponse(M);
            QCOMPARE_LE((a.A * M - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
            QVERIFY(a.condition >= 1.0 && a.condition < 1.2);
            // Corrected output of a rotation equals the rotation (eq. 15).
            const Eigen::Vector3d w(10, -20, 30), b(0.1, 0.2, 0.3);
            QCOMPARE_LE((applyAlignment(a.A, M * w + b, b) - w).norm(), 1e-12);
        }
    }

    void singularOrIllConditioned_refusedWithConditionNumber_data()
    {
        QTest::addColumn<int>("case_");
        QTest::newRow("dead gyro z") << 0;
        QTest::newRow("two gyros on one axis") << 1;
        QTest::newRow("condition 50 > 10") << 2;
        QTest::newRow("non-finite") << 3;
    }
    void singularOrIllConditioned_refusedWithConditionNumber()
    {
        QFETCH(int, case_);
        Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
        if (case_ == 0)
            M(2, 2) = 0;
        else if (case_ == 1)
            M.row(1) = M.row(0);
        else if (case_ == 2)
            M(2, 2) = 0.02;
        else
            M(0, 1) = NAN;
        try {
            alignmentFromResponse(M);
            QFAIL("expected IllConditionedError");
        } catch (const IllConditionedError &e) {
            const QString msg = QString::fromStdString(e.what());
            QVERIFY2(case_ == 3 || msg.contains("condition number"), e.what());
            if (case_ == 2)
                QCOMPARE_LE(std::abs(e.condition() - 50.0), 1e-9);
        }
    }

    void illConditioned_acceptedUnderHigherLimit()
    {
        Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
        M(2, 2) = 0.02;
        QCOMPARE_LE(std::abs(alignmentFromResponse(M, Eigen::Matrix3d::Zero(), 100).A(2, 2) - 50.0), 1e-12);
    }

    void batchApply_equalsPerSample()
    {
        std::mt19937_64 rng(2);
        const Eigen::Matrix3d A = alignmentFromResponse(randomResponse(rng)).A;
        const Eigen::Vector3d b(0.5, -0.5, 0.25);
        Eigen::Matrix<double, Eigen::Dynamic, 3> batch(50, 3);
        std::normal_distribution<double> n(0, 50);
        for (int r = 0; r < batch.rows(); ++r)
            batch.row(r) << n(rng), n(rng), n(rng);
        const Eigen::Matrix<double, Eigen::Dynamic, 3> original = batch;
        applyAlignmentInPlace(A, batch, b);
        for (int r = 0; r < batch.rows(); ++r)
            QCOMPARE_LE((batch.row(r).transpose() - applyAlignment(A, original.row(r).transpose(), b)).norm(), 1e-12);
    }

    void decomposition_recoversAnglesAndScale()
    {
        Eigen::Matrix3d phi;
        phi << 0, 0.5, -1.2, 0.8, 0, 1.9, -0.3, 0.05, 0;
        const Eigen::Vector3d scale(1.004, 0.997, 1.0001);
        const MisalignmentDecomposition d = decomposeResponse(responseFromDecomposition(scale, phi));
        QCOMPARE_LE((d.phi_deg - phi).cwiseAbs().maxCoeff(), 1e-12);
        QCOMPARE_LE((d.scale_error_ppm - Eigen::Vector3d(4000, -3000, 100)).cwiseAbs().maxCoeff(), 1e-6);
        // Psi_x: the angle between gyro x's axis and X.
        QCOMPARE_LE(std::abs(std::cos(d.psi_deg[0] * kDegToRad) -
                             std::sqrt(1 - std::pow(std::sin(0.5 * kDegToRad), 2) - std::pow(std::sin(1.2 * kDegToRad), 2))),
                    1e-12);
    }

    // First-order uncertainties agree with a Monte-Carlo spread.
    void uncertainties_matchMonteCarlo()
    {
        std::mt19937_64 rng(99);
        const Eigen::Matrix3d M = randomResponse(rng);
        Eigen::Matrix3d M_u;
        M_u << 1e-4, 2e-4, 3e-4, 4e-4, 1e-4, 2e-4, 3e-4, 4e-4, 1e-4;
        const AlignmentMatrix a = alignmentFromResponse(M, M_u);
        const MisalignmentDecomposition d = decomposeResponse(M, M_u);
        std::normal_distribution<double> n(0, 1);
        Eigen::Matrix3d sumA = Eigen::Matrix3d::Zero(), sumPhi = Eigen::Matrix3d::Zero();
        Eigen::Vector3d sumScale = Eigen::Vector3d::Zero();
        const int trials = 20000;
        for (int t = 0; t < trials; ++t) {
            Eigen::Matrix3d Mp = M;
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j)
                    Mp(i, j) += M_u(i, j) * n(rng);
            sumA += (Mp.inverse() - a.A).array().square().matrix();
            const MisalignmentDecomposition dp = decomposeResponse(Mp);
            sumPhi += (dp.phi_deg - d.phi_deg).array().square().matrix();
            sumScale += (dp.scale_error_ppm - d.scale_error_ppm).array().square().matrix();
        }
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) {
                const double ratio = std::sqrt(sumA(i, j) / trials) / a.A_u(i, j);
                QVERIFY2(std::abs(ratio - 1) < 0.03, qPrintable(QStringLiteral("A(%1,%2) ratio %3").arg(i).arg(j).arg(ratio)));
                if (i != j) {
                    const double r = std::sqrt(sumPhi(i, j) / trials) / d.phi_u_deg(i, j);
                    QVERIFY2(std::abs(r - 1) < 0.03, qPrintable(QStringLiteral("phi(%1,%2) ratio %3").arg(i).arg(j).arg(r)));
                }
            }
            const double r = std::sqrt(sumScale[i] / trials) / d.scale_error_u_ppm[i];
            QVERIFY2(std::abs(r - 1) < 0.03, qPrintable(QStringLiteral("scale %1 ratio %2").arg(i).arg(r)));
        }
    }

    void verification_perfectMatrix_zeroResidual()
    {
        std::mt19937_64 rng(5);
        const Eigen::Matrix3d M = randomResponse(rng);
        const Eigen::Matrix3d A = alignmentFromResponse(M).A;
        const std::vector<VerificationPair> pairs = {
            pairThrough(M, Eigen::Vector3d::UnitX(), 150, {0.3, 0.1, -0.2}),
            pairThrough(M, Eigen::Vector3d(1, 1, 1), 80, {0.3, 0.1, -0.2}),  // a skewed axis
        };
        for (const auto &r : verifyAlignment(A, pairs)) {
            QCOMPARE_LE(r.misalignment_deg, 1e-9);
            QCOMPARE_LE(std::abs(r.scale_error_ppm), 1e-6);
            QVERIFY(r.misalignment_u_deg > 0 && r.scale_error_u_ppm > 0);
        }
    }

    void verification_wrongMatrix_showsTheResidual()
    {
        const Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
        // A shipped matrix that is off by 0.1 deg about z and 500 ppm in scale.
        const Eigen::Matrix3d A = 1.0005 * Eigen::AngleAxisd(0.1 * kDegToRad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        const std::vector<VerificationPair> pairs = {pairThrough(M, Eigen::Vector3d::UnitX(), 100, kZero),
                                                     pairThrough(M, Eigen::Vector3d::UnitZ(), 100, kZero)};
        const auto r = verifyAlignment(A, pairs);
        QCOMPARE_LE(std::abs(r[0].misalignment_deg - 0.1), 1e-9);
        QCOMPARE_LE(std::abs(r[0].scale_error_ppm - (1.0005 * std::cos(0.1 * kDegToRad) - 1) * 1e6), 1e-6);
        QCOMPARE_LE(r[1].misalignment_deg, 1e-9);  // rotation about z leaves z alone
        QCOMPARE_LE(std::abs(r[1].scale_error_ppm - 500), 1e-6);
    }

    void badInput_refused()
    {
        Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
        M.row(1).setZero();
        QVERIFY_THROWS_EXCEPTION(PreconditionError, decomposeResponse(M));
        VerificationPair p;
        p.rate_dps = 0;
        QVERIFY_THROWS_EXCEPTION(PreconditionError, verifyAlignment(Eigen::Matrix3d::Identity(), std::vector{p}));
    }
};

QTEST_APPLESS_MAIN(TstAlignment)
#include "tst_alignment.moc"
