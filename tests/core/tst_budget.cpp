// Article Example 1 and eq. 1-4.
#include "imualign/core/budget.h"
#include "imualign/core/errors.h"

#include <QTest>

#include <cmath>

using namespace imualign;

class TstBudget : public QObject {
    Q_OBJECT

private:
    static MountingGeometry example1()
    {
        MountingGeometry g;
        g.imu_misalignment_deg = 1.0;
        g.ledge_height_tol_mm = 0.2;
        g.package_width_mm = 44.0;
        g.ledge_width_mm = 6.0;
        g.hole_diameter_mm = 2.85;
        g.screw_diameter_mm = 2.0;
        g.hole_spacing_a_mm = 39.6;
        g.hole_spacing_b_mm = 42.6;
        return g;
    }

private slots:
    // Every number Example 1 prints, at the precision it prints it.
    void example1_reproducesArticleNumbers_data()
    {
        QTest::addColumn<QString>("quantity");
        QTest::addColumn<double>("article");
        QTest::addColumn<double>("tolerance");
        QTest::newRow("psi_x 0.3 deg") << "psi_x" << 0.30 << 0.005;
        QTest::newRow("R_S 29.1 mm") << "r_s" << 29.1 << 0.05;
        QTest::newRow("psi_z 0.83 deg") << "psi_z" << 0.83 << 0.01;  // article: 0.83; unrounded 0.837
        QTest::newRow("psi_sys = psi_z") << "psi_sys" << 0.83 << 0.01;
        QTest::newRow("total 1.30 deg (unrounded)") << "total" << 1.30 << 0.005;
    }
    void example1_reproducesArticleNumbers()
    {
        QFETCH(QString, quantity);
        QFETCH(double, article);
        QFETCH(double, tolerance);
        const MisalignmentBudget b = misalignmentBudget(example1());
        const double got = quantity == "psi_x"   ? b.psi_x_deg
                           : quantity == "r_s"   ? b.screw_radius_mm
                           : quantity == "psi_z" ? b.psi_z_deg
                           : quantity == "psi_sys" ? b.psi_sys_deg
                                                   : b.psi_total_deg;
        QVERIFY2(std::abs(got - article) <= tolerance,
                 qPrintable(QStringLiteral("%1 = %2, article %3").arg(quantity).arg(got, 0, 'g', 10).arg(article)));
    }

    void example1_exactValues()
    {
        const MisalignmentBudget b = misalignmentBudget(example1());
        QCOMPARE_LE(std::abs(b.psi_x_deg - 0.301554), 1e-6);           // atan(0.2/38)
        QCOMPARE_LE(std::abs(b.screw_radius_mm - 29.081437), 1e-6);     // hypot(39.6, 42.6)/2
        QCOMPARE_LE(std::abs(b.psi_z_deg - 0.837313), 1e-6);            // 2 atan(0.425/58.1629)
        QCOMPARE_LE(std::abs(b.psi_total_deg - std::hypot(1.0, b.psi_z_deg)), 1e-15);
        QCOMPARE(b.governing_axis, Axis::Z);
        QCOMPARE(b.length_used_mm, 44.0);  // L defaults to W
    }

    // The article rounds psi_z to 0.8 before eq. 1 and prints 1.28.
    void example1_articleRounding_gives128()
    {
        QCOMPARE_LE(std::abs(totalMisalignmentDeg(1.0, 0.8) - 1.28), 0.005);  // sqrt(1.64) = 1.2806
    }

    // The typeset eq. 4 (D_H - D_M/2) gives 3.64 deg, which the worked example contradicts.
    void equation4_typesetFormIsNotTheWorkedOne()
    {
        const double typeset = 2 * std::atan((2.85 - 2.0 / 2) / (2 * 29.1)) * 180 / M_PI;
        QCOMPARE_LE(std::abs(typeset - 3.64), 0.005);
        QVERIFY(std::abs(screwClearanceSkewDeg(2.85, 2.0, 29.1) - typeset) > 2.0);
    }

    void packageLength_usedForYAxis()
    {
        MountingGeometry g = example1();
        g.package_length_mm = 47.0;
        const MisalignmentBudget b = misalignmentBudget(g);
        QCOMPARE_LE(std::abs(b.psi_y_deg - std::atan(0.2 / 41.0) * 180 / M_PI), 1e-12);
        QVERIFY(b.psi_y_deg < b.psi_x_deg);
    }

    void badGeometry_throwsNamingTheField_data()
    {
        QTest::addColumn<int>("field");
        QTest::addColumn<double>("value");
        QTest::addColumn<QString>("mention");
        QTest::newRow("negative tolerance") << 0 << -0.1 << "ledge height";
        QTest::newRow("zero width") << 1 << 0.0 << "package width";
        QTest::newRow("screw equals hole") << 2 << 2.85 << "hole diameter";
        QTest::newRow("screw larger than hole") << 2 << 3.0 << "hole diameter";
        QTest::newRow("ledge wider than package") << 3 << 50.0 << "package width";
        QTest::newRow("zero hole spacing") << 4 << 0.0 << "hole spacing";
    }
    void badGeometry_throwsNamingTheField()
    {
        QFETCH(int, field);
        QFETCH(double, value);
        QFETCH(QString, mention);
        MountingGeometry g = example1();
        switch (field) {
        case 0: g.ledge_height_tol_mm = value; break;
        case 1: g.package_width_mm = value; break;
        case 2: g.screw_diameter_mm = value; break;
        case 3: g.ledge_width_mm = value; break;
        case 4: g.hole_spacing_a_mm = value; break;
        }
        try {
            misalignmentBudget(g);
            QFAIL("expected PreconditionError");
        } catch (const PreconditionError &e) {
            QVERIFY2(QString::fromStdString(e.what()).contains(mention), e.what());
        }
    }
};

QTEST_APPLESS_MAIN(TstBudget)
#include "tst_budget.moc"
