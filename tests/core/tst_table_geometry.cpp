// Two-axis table geometry (core/table_geometry.h): the fixture's rate against
// an independent numerical derivative of its orientation, the poses that
// reach each fixture direction, the non-orthogonality, and the refusals.
#include "imualign/core/profile.h"
#include "imualign/core/table_geometry.h"
#include "imualign/core/units.h"

#include <Eigen/Geometry>

#include <QtTest>

#include <cmath>

using namespace imualign;

namespace {

double angleDeg(const Eigen::Vector3d &a, const Eigen::Vector3d &b)
{
    return units::radToDeg(std::atan2(a.cross(b).norm(), a.dot(b)));
}

// w_F from R(t) = B_R_F at positions moving at the rates: R^T dR/dt = [w]x (central difference).
Eigen::Vector3d numericalRateDps(const TableGeometry &g, double wo, double po, double wi, double pi)
{
    const double h = 1e-4;  // s
    const Eigen::Matrix3d Rp = g.baseRFixture(po + wo * h, pi + wi * h);
    const Eigen::Matrix3d Rm = g.baseRFixture(po - wo * h, pi - wi * h);
    const Eigen::Matrix3d R = g.baseRFixture(po, pi);
    const Eigen::Matrix3d W = R.transpose() * (Rp - Rm) / (2 * h);
    return units::radToDeg(1.0) * Eigen::Vector3d(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) / 2;
}

}  // namespace

class TstTableGeometry : public QObject {
    Q_OBJECT
private slots:
    void fixtureRate_matchesTheDerivativeOfTheOrientation_data()
    {
        QTest::addColumn<double>("arcsec");
        QTest::addColumn<double>("wo");
        QTest::addColumn<double>("po");
        QTest::addColumn<double>("wi");
        QTest::addColumn<double>("pi");
        QTest::newRow("outer turns, inner at 0") << 0.0 << 180.0 << 12.0 << 0.0 << 0.0;
        QTest::newRow("outer turns, inner at 270, 30 arcsec") << 30.0 << -120.0 << 200.0 << 0.0 << 270.0;
        QTest::newRow("inner turns, outer at 77") << 30.0 << 0.0 << 77.0 << 90.0 << 33.0;
        QTest::newRow("both turn, -500 arcsec") << -500.0 << 17.0 << 300.0 << -40.0 << 123.0;
    }
    void fixtureRate_matchesTheDerivativeOfTheOrientation()
    {
        QFETCH(double, arcsec);
        QFETCH(double, wo);
        QFETCH(double, po);
        QFETCH(double, wi);
        QFETCH(double, pi);
        const TableGeometry g = nominalTwoAxisGeometry(arcsec);
        const Eigen::Vector3d w = g.fixtureRateDps(wo, po, wi, pi);
        const Eigen::Vector3d n = numericalRateDps(g, wo, po, wi, pi);
        QVERIFY2((w - n).norm() < 1e-6 * std::max(1.0, n.norm()),
                 qPrintable(QString::fromStdString(vectorText(w) + " vs " + vectorText(n))));
    }

    void nominalTable_reachesEveryFixtureAxisAndTheSkew_data()
    {
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("y");
        QTest::addColumn<double>("z");
        QTest::addColumn<int>("turning");
        QTest::addColumn<double>("sign");
        QTest::addColumn<double>("inner_hold");
        QTest::newRow("+x") << 1.0 << 0.0 << 0.0 << 0 << 1.0 << 0.0;
        QTest::newRow("-x") << -1.0 << 0.0 << 0.0 << 0 << 1.0 << 180.0;
        QTest::newRow("+y") << 0.0 << 1.0 << 0.0 << 0 << 1.0 << 270.0;
        QTest::newRow("+z") << 0.0 << 0.0 << 1.0 << 1 << 1.0 << 0.0;
        QTest::newRow("-z") << 0.0 << 0.0 << -1.0 << 1 << -1.0 << 0.0;
        QTest::newRow("[1,1,0]") << 1.0 << 1.0 << 0.0 << 0 << 1.0 << 315.0;
    }
    void nominalTable_reachesEveryFixtureAxisAndTheSkew()
    {
        QFETCH(double, x);
        QFETCH(double, y);
        QFETCH(double, z);
        QFETCH(int, turning);
        QFETCH(double, sign);
        QFETCH(double, inner_hold);
        const Eigen::Vector3d v = Eigen::Vector3d(x, y, z).normalized();
        const auto pose = poseFor(nominalTwoAxisGeometry(), v);
        QVERIFY(pose);
        QCOMPARE(pose->turning, turning);
        QCOMPARE(pose->rate_sign, sign);
        if (turning == 0)
            QCOMPARE(pose->hold_deg[1], inner_hold);
        QVERIFY(angleDeg(pose->axis_fixture, v) < 1e-9);
        // The table turning as the pose says senses that direction.
        const double rates[2] = {turning == 0 ? 100 * sign : 0, turning == 1 ? 100 * sign : 0};
        const Eigen::Vector3d w = nominalTwoAxisGeometry().fixtureRateDps(rates[0], pose->hold_deg[0], rates[1], pose->hold_deg[1]);
        QVERIFY((w - 100 * v).norm() < 1e-9);
    }

    // 30 arcsec: the outer axis' directions lie 30 arcsec off the fixture's
    // xy plane; the pose reports that vector, not the nominal one.
    void nonOrthogonality_tiltsTheOuterDirectionsByItsAngle()
    {
        const TableGeometry g = nominalTwoAxisGeometry(30);
        QVERIFY(std::abs(angleDeg(g.innerAxis(), g.outer_axis) - (90 - 30.0 / 3600)) < 1e-9);
        for (const Eigen::Vector3d &v : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, 1, 0).normalized()}) {
            const auto pose = poseFor(g, v);
            QVERIFY(pose);
            QCOMPARE(pose->turning, 0);
            QVERIFY2(std::abs(pose->off_target_deg * 3600 - 30) < 0.01, qPrintable(QString::number(pose->off_target_deg * 3600)));
            QVERIFY(std::abs(angleDeg(pose->axis_fixture, Eigen::Vector3d::UnitZ()) - (90 - 30.0 / 3600)) < 1e-9);
        }
        const auto z = poseFor(g, Eigen::Vector3d::UnitZ());
        QVERIFY(z && z->turning == 1 && z->off_target_deg < 1e-9);  // the inner axis carries the fixture: exact
    }

    void unreachableDirection_refusedNamingTheStep()
    {
        Profile p;
        ProfileStep s;
        s.axis = "[0.5774, 0.5774, 0.5774]";
        s.axis_fixture = Eigen::Vector3d(1, 1, 1).normalized();
        s.rates_dps = {100};
        p.steps = {ProfileStep{}, s};
        QVERIFY(!poseFor(nominalTwoAxisGeometry(), s.axis_fixture));
        const auto problems = validateProfileOnTable(p, nominalTwoAxisGeometry());
        QCOMPARE(int(problems.size()), 1);
        QVERIFY2(problems[0].rfind("steps[1].axis: [0.5774, 0.5774, 0.5774] is out of this table's reach", 0) == 0, problems[0].c_str());
    }

    // The built-in two-axis profile's poses: +z (inner turns, outer held at 0),
    // +x, +y, [1,1,0] (outer turns, inner held at 0, 270, 315 deg). Counted by
    // hand at 90 deg/s, 200 deg/s^2, 0.2 s settle: the outer's first move and
    // the inner's move after it turned the +z windows start where the plan
    // cannot know (settle only); 0 -> 270 is 90 deg the short way (90/90 +
    // 90/200 s), 270 -> 315 45 deg (45/90 + 90/200 s); a 10 deg move never
    // reaches 90 deg/s (2 sqrt(10/200) s).
    void positioningMinimum_countsEachMoveAndSettle()
    {
        const TableGeometry g = nominalTwoAxisGeometry();
        std::vector<TablePose> poses;
        for (const Eigen::Vector3d &v : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 0),
                                         Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, 1, 0).normalized()})
            poses.push_back(*poseFor(g, v));
        QCOMPARE(poses[3].hold_deg[1], 270.0);
        QCOMPARE(poses[4].hold_deg[1], 315.0);
        PositioningSpec ps;
        ps.rate_dps = 90;
        ps.accel_dps2 = 200;
        ps.settle_s = 0.2;
        const double moves = 0.2 + 0.2 + (1.0 + 0.45 + 0.2) + (0.5 + 0.45 + 0.2);
        QVERIFY(std::abs(positioningMinimumS(poses, ps) - moves) < 1e-12);
        // From the +y pose on (the table standing in it): only the 45 deg move.
        const std::vector<TablePose> rest(poses.begin() + 4, poses.end());
        QVERIFY(std::abs(positioningMinimumS(rest, ps, poses[3]) - (0.5 + 0.45 + 0.2)) < 1e-12);
        QCOMPARE(positioningMinimumS({poses[3]}, ps, poses[3]), 0.0);  // no move at all
        TablePose near = poses[3];
        near.hold_deg[1] = 280;
        QVERIFY(std::abs(positioningMinimumS({near}, ps, poses[3]) - (2 * std::sqrt(10.0 / 200) + 0.2)) < 1e-12);
        QCOMPARE(positioningMinimumS({}, ps), 0.0);
    }

    // The picture's pose: the held axis at its position, the turning one at 0.
    void poseView_fixtureAttitudeAtTheHeldPosition()
    {
        const TableGeometry g = nominalTwoAxisGeometry();
        const PoseView skew = poseView(g, *poseFor(g, Eigen::Vector3d(1, 1, 0).normalized()));
        QCOMPARE(skew.pose.turning, 0);
        // The outer axis (vertical) is the fixture's [1,1,0]/sqrt(2) in the base frame.
        QVERIFY(angleDeg(skew.base_R_fixture * Eigen::Vector3d(1, 1, 0).normalized(), skew.outer_axis_base) < 1e-9);
        QVERIFY(angleDeg(skew.inner_axis_base, Eigen::Vector3d::UnitX()) < 1e-9);
        const PoseView z = poseView(g, *poseFor(g, Eigen::Vector3d::UnitZ()));
        QCOMPARE(z.pose.turning, 1);
        QVERIFY(angleDeg(z.base_R_fixture * Eigen::Vector3d::UnitZ(), z.inner_axis_base) < 1e-9);  // +z along the inner axis
    }

    void badGeometry_namesTheProblem_data()
    {
        QTest::addColumn<int>("which");
        QTest::addColumn<QString>("expected");
        QTest::newRow("outer not unit") << 0 << "outer_axis is not a unit vector";
        QTest::newRow("not orthogonal") << 1 << "inner_axis is not orthogonal";
        QTest::newRow("not a rotation") << 2 << "inner_R_fixture is not a rotation";
        QTest::newRow("huge skew") << 3 << "non_orthogonality_arcsec";
    }
    void badGeometry_namesTheProblem()
    {
        QFETCH(int, which);
        QFETCH(QString, expected);
        TableGeometry g = nominalTwoAxisGeometry();
        if (which == 0)
            g.outer_axis = Eigen::Vector3d(0, 0, 2);
        else if (which == 1)
            g.inner_axis_nominal = Eigen::Vector3d(1, 0, 1).normalized();
        else if (which == 2)
            g.inner_R_fixture(0, 0) = -g.inner_R_fixture(0, 0) + 0.5;
        else
            g.non_orthogonality_arcsec = 4000;
        QVERIFY(QString::fromStdString(geometryProblem(g)).startsWith(expected));
        QVERIFY(QString::fromStdString(validateProfileOnTable(Profile{}, g).front()).contains(expected));
    }
};

QTEST_GUILESS_MAIN(TstTableGeometry)
#include "tst_table_geometry.moc"
