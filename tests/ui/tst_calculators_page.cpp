// The design calculators through their widgets (offscreen): each form opens
// with its article example and shows the article's numbers as the CLI prints
// them; a bad value typed into a field shows a red line naming the field and
// leaves no result; fixing it brings the result back.
#include "pseudo_translation.h"

#include "imualign/ui/allan_plot.h"
#include "imualign/ui/calculators_page.h"

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QRegularExpression>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QLocale>
#include <QTest>

using imualign::ui::CalculatorsPage;

namespace {

QWidget *form(CalculatorsPage &page, int index)
{
    switch (index) {
    case 0:
        return page.budget();
    case 1:
        return page.requirement();
    default:
        return page.plan();
    }
}

bool hasResult(CalculatorsPage &page, int index)
{
    switch (index) {
    case 0:
        return page.budget()->hasResult();
    case 1:
        return page.requirement()->hasResult();
    default:
        return page.plan()->hasResult();
    }
}

QString labelText(QWidget *w, const QString &name)
{
    auto *l = w->findChild<QLabel *>(name);
    return l ? l->text() : QStringLiteral("<no label %1>").arg(name);
}

QString cell(QWidget *w, int row, int col)
{
    auto *t = w->findChild<QTableWidget *>(QStringLiteral("limits"));
    return t && t->item(row, col) ? t->item(row, col)->text() : QString();
}

// The leading number of a displayed value ("0.3016 deg" -> 0.3016).
double leadingNumber(const QString &text)
{
    bool ok = false;
    const double v = text.section(QLatin1Char(' '), 0, 0).toDouble(&ok);
    return ok ? v : std::nan("");
}

void typeInto(QLineEdit *edit, const QString &text)
{
    edit->setFocus();
    edit->selectAll();
    QTest::keyClick(edit, Qt::Key_Backspace);
    QTest::keyClicks(edit, text);
}

}  // namespace

class TstCalculatorsPage : public QObject {
    Q_OBJECT

private slots:
    void examples_showCliNumbers_data()
    {
        QTest::addColumn<int>("form");
        QTest::addColumn<QString>("label");
        QTest::addColumn<QString>("expected");
        // The CLI's output for the same inputs (tests/cli/tst_cli_calculators.cpp).
        QTest::newRow("Ex1 psi_x") << 0 << "psi_x_deg" << "0.3016 deg";
        QTest::newRow("Ex1 R_S") << 0 << "screw_radius_mm" << "29.08 mm";
        QTest::newRow("Ex1 psi_z") << 0 << "psi_z_deg" << "0.8373 deg";
        QTest::newRow("Ex1 psi_sys") << 0 << "psi_sys_deg" << "0.8373 deg";
        QTest::newRow("Ex1 total") << 0 << "psi_total_deg" << "1.3043 deg";
        QTest::newRow("Ex2 governing") << 1 << "governing" << "governing requirement: 1.910 deg (phi_YZ)";
        QTest::newRow("Ex3 limit") << 2 << "noise_limit" << "0.017453 deg/s = 62.83 deg/h";
        QTest::newRow("Ex3 density") << 2 << "noise_density" << "0.005000 deg/s/\u221aHz";
        QTest::newRow("Ex3 tau") << 2 << "averaging_time" << "0.0821 s";
        QTest::newRow("Ex3 whole revolutions") << 2 << "whole_revolutions" << "3.6000 s (1 rev at 100 deg/s)";
    }
    void examples_showCliNumbers()
    {
        QFETCH(int, form);
        QFETCH(QString, label);
        QFETCH(QString, expected);
        CalculatorsPage page;
        page.resize(1280, 800);
        page.show();
        QVERIFY(hasResult(page, form));
        QCOMPARE(labelText(::form(page, form), label), expected);
    }

    void example2_termTable()
    {
        CalculatorsPage page;
        QWidget *f = page.requirement();
        // Gyro Y about Z (phi_YZ) and gyro Z on-axis (Psi_Z); gyro X carries no requirement.
        QCOMPARE(cell(f, 1, 3), QStringLiteral("1.910"));
        QCOMPARE(cell(f, 2, 3), QStringLiteral("14.835"));
        QCOMPARE(cell(f, 1, 1), QStringLiteral("no limit"));
        QCOMPARE(cell(f, 0, 0), QStringLiteral("(no requirement)"));
        QCOMPARE(cell(f, 1, 0), QStringLiteral("1.000"));
    }

    // The values the article itself states, at the precision it states them
    // (Example 1 with eq. 4 corrected: docs/math.md, "Article corrections").
    void examples_matchTheArticle()
    {
        CalculatorsPage page;
        auto near = [](double v, double article, double half_step) { return std::abs(v - article) <= half_step; };
        QVERIFY(near(leadingNumber(labelText(page.budget(), "psi_x_deg")), 0.3, 0.05));        // "0.3 deg"
        QVERIFY(near(leadingNumber(labelText(page.budget(), "screw_radius_mm")), 29.1, 0.05)); // "29.1 mm"
        QVERIFY(near(leadingNumber(labelText(page.budget(), "psi_z_deg")), 0.83, 0.01));       // "0.83 deg"
        QVERIFY(near(leadingNumber(labelText(page.budget(), "psi_total_deg")), 1.30, 0.005));  // unrounded psi_z
        QVERIFY(near(cell(page.requirement(), 1, 3).toDouble(), 1.9, 0.05));                    // "1.9 deg"
        QVERIFY(near(cell(page.requirement(), 2, 3).toDouble(), 14.8, 0.05));                   // "14.8 deg"
        const QString limit = labelText(page.plan(), "noise_limit");
        QVERIFY(near(limit.section(QLatin1Char('='), 1).trimmed().section(QLatin1Char(' '), 0, 0).toDouble(), 62, 1));
        const double tau = leadingNumber(labelText(page.plan(), "averaging_time"));
        QVERIFY2(tau > 0.07 && tau < 0.1, qPrintable(QString::number(tau)));  // "0.1 s meets it, with some margin"
    }

    void planner_builtInCurves()
    {
        CalculatorsPage page;
        imualign::ui::PlanForm *f = page.plan();
        f->findChild<QRadioButton *>(QStringLiteral("useCurve"))->click();
        auto *choice = f->findChild<QComboBox *>(QStringLiteral("curveChoice"));
        choice->setCurrentIndex(0);  // ADIS16485 model: as `plan --adev-csv adis16485-model-adev.csv`
        QVERIFY(f->hasResult());
        QCOMPARE(labelText(f, "averaging_time"), QStringLiteral("0.0824 s"));
        QVERIFY(f->plot()->hasData());
        QCOMPARE(f->plot()->markers().size(), std::size_t(1));
        QCOMPARE_LE(std::abs(f->plot()->markers()[0].tau_s - 0.0824), 5e-5);
        choice->setCurrentIndex(1);  // poor gyro: floor above the limit
        QCOMPARE(labelText(f, "rate_needed"), QStringLiteral("159.4 deg/s"));
        QCOMPARE(labelText(f, "averaging_time"), QStringLiteral("none"));
        QVERIFY(labelText(f, "status").contains("no averaging time meets the limit"));
        QVERIFY(f->plot()->markers().empty());
        f->findChild<QPushButton *>(QStringLiteral("loadExample3"))->click();
        QCOMPARE(labelText(f, "averaging_time"), QStringLiteral("0.0821 s"));
    }

    void planner_malformedCurveFile_namesFileAndLine()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("curve.csv");
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("tau_s,dev\n0.1,0.02\n1,oops\n");
        file.close();
        CalculatorsPage page;
        imualign::ui::PlanForm *f = page.plan();
        f->findChild<QRadioButton *>(QStringLiteral("useCurve"))->click();
        f->findChild<QComboBox *>(QStringLiteral("curveChoice"))->setCurrentIndex(2);
        typeInto(f->findChild<QLineEdit *>(QStringLiteral("adev-csv")), path);
        QVERIFY(!f->hasResult());
        QVERIFY2(labelText(f, "adev-csvError").contains(path + ":3"), qPrintable(labelText(f, "adev-csvError")));
        QCOMPARE(labelText(f, "averaging_time"), QStringLiteral("\u2014"));
        QVERIFY(!f->plot()->hasData());
        // Fixed in place: the result comes back.
        QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
        file.write("tau_s,dev\n0.01,0.05\n0.1,0.016\n1,0.005\n");
        file.close();
        typeInto(f->findChild<QLineEdit *>(QStringLiteral("adev-csv")), path);
        QVERIFY(f->hasResult());
        QVERIFY(!f->findChild<QLabel *>(QStringLiteral("adev-csvError"))->isVisibleTo(f));
        QCOMPARE(labelText(f, "rate_needed"), QStringLiteral("\u2014"));
        QVERIFY(labelText(f, "averaging_time").endsWith(" s"));
    }

    void badValue_inlineErrorNoResult_fixBringsItBack_data()
    {
        QTest::addColumn<int>("form");
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("bad");
        QTest::addColumn<QString>("error");
        QTest::addColumn<QString>("result");
        QTest::newRow("not a number") << 0 << "package-width-mm" << "abc" << "Package width W: 'abc' is not a finite number" << "psi_x_deg";
        QTest::newRow("comma decimal") << 0 << "ledge-height-tol-mm" << "0,2" << "Ledge height variation H2 \u2212 H1: '0,2' is not a number (use '.' for decimals)" << "psi_total_deg";
        QTest::newRow("nan") << 0 << "screw-diameter-mm" << "nan" << "Screw diameter D_M: 'nan' is not a finite number" << "psi_z_deg";
        QTest::newRow("negative") << 0 << "ledge-height-tol-mm" << "-0.2" << "Ledge height variation H2 \u2212 H1: '-0.2' must be >= 0" << "psi_x_deg";
        QTest::newRow("zero spacing") << 0 << "hole-spacing-a-mm" << "0" << "Hole spacing, side a: '0' must be > 0" << "screw_radius_mm";
        QTest::newRow("zero clearance") << 0 << "hole-diameter-mm" << "2" << "Hole diameter D_H: 2 mm must exceed the screw diameter D_M 2 mm" << "psi_z_deg";
        QTest::newRow("width under ledge") << 0 << "package-width-mm" << "5" << "Package width W: 5 mm must exceed the ledge width W1 6 mm" << "psi_total_deg";
        QTest::newRow("length under ledge") << 0 << "package-length-mm" << "4" << "Package length L: 4 mm must exceed the ledge width W1 6 mm" << "psi_y_deg";
        QTest::newRow("empty") << 0 << "imu-misalignment-deg" << "" << "IMU misalignment \u03a8_IMU: required" << "psi_total_deg";
        QTest::newRow("maneuver text") << 1 << "maneuver-z-deg" << "30x" << "Rotation about global Z, \u03b8Z\u03c9: '30x' is not a finite number" << "governing";
        QTest::newRow("zero error") << 1 << "max-error-y-deg" << "0" << "Allowed error of gyro Y, eY: '0' must be > 0" << "governing";
        QTest::newRow("negative rate") << 2 << "rate-dps" << "-100" << "Table rate \u03c9_TR: '-100' must be > 0" << "noise_limit";
        QTest::newRow("accuracy 90") << 2 << "accuracy-deg" << "90" << "Alignment accuracy goal \u03a8_T: '90' must be < 90" << "averaging_time";
        QTest::newRow("ratio empty") << 2 << "noise-ratio" << "" << "Noise ratio k: required" << "averaging_time";
        QTest::newRow("arw zero") << 2 << "arw-deg-per-rt-h" << "0" << "Angle random walk N: '0' must be > 0" << "whole_revolutions";
    }
    void badValue_inlineErrorNoResult_fixBringsItBack()
    {
        QFETCH(int, form);
        QFETCH(QString, field);
        QFETCH(QString, bad);
        QFETCH(QString, error);
        QFETCH(QString, result);
        CalculatorsPage page;
        page.resize(1280, 800);
        page.showForm(CalculatorsPage::Form(form));
        page.show();
        QWidget *f = ::form(page, form);
        auto *edit = f->findChild<QLineEdit *>(field);
        QVERIFY(edit);
        auto *err = f->findChild<QLabel *>(field + "Error");
        QVERIFY(err);
        const QString good_text = edit->text();
        const QString good_result = labelText(f, result);
        QVERIFY(hasResult(page, form));
        QVERIFY(!err->isVisibleTo(f));

        typeInto(edit, bad);
        QVERIFY(err->isVisibleTo(f));
        QVERIFY2(err->text().startsWith(error), qPrintable(err->text()));
        QVERIFY(!hasResult(page, form));
        QCOMPARE(labelText(f, result), QStringLiteral("\u2014"));
        QVERIFY(labelText(f, "status").contains("No result"));
        QCOMPARE(edit->property("refused").toBool(), true);
        // No number of the last valid input is left anywhere in the result rows.
        for (QLabel *l : f->findChildren<QLabel *>(QStringLiteral("formula")))
            QVERIFY2(!l->isVisibleTo(f) || !l->text().contains(QRegularExpression(QStringLiteral("\\d\\.\\d"))), qPrintable(l->text()));
        for (QLabel *l : f->findChildren<QLabel *>())
            if (l->property("role").toString() == QLatin1String("result"))
                QVERIFY2(!l->text().contains(QRegularExpression(QStringLiteral("\\d\\.\\d"))), qPrintable(l->objectName() + ": " + l->text()));
        if (auto *t = f->findChild<QTableWidget *>(QStringLiteral("limits")))
            for (int r = 0; r < t->rowCount(); ++r)
                for (int c = 0; c < t->columnCount(); ++c)
                    QCOMPARE(t->item(r, c)->text(), QStringLiteral("\u2014"));

        typeInto(edit, good_text);
        QVERIFY(!err->isVisibleTo(f));
        QVERIFY(hasResult(page, form));
        QCOMPARE(labelText(f, result), good_result);
        QCOMPARE(edit->property("refused").toBool(), false);
    }

    // '.' is the decimal point whatever the locale: a German desk types 0.2, and
    // "0,2" is refused rather than read as 2 or 0.2; results print with '.'.
    void numbers_localeIndependent()
    {
        QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
        CalculatorsPage page;
        QWidget *f = page.budget();
        QCOMPARE(labelText(f, "psi_total_deg"), QStringLiteral("1.3043 deg"));
        typeInto(f->findChild<QLineEdit *>(QStringLiteral("ledge-height-tol-mm")), "0,2");
        QVERIFY(!page.budget()->hasResult());
        typeInto(f->findChild<QLineEdit *>(QStringLiteral("ledge-height-tol-mm")), "0.2");
        QCOMPARE(labelText(f, "psi_x_deg"), QStringLiteral("0.3016 deg"));
        QCOMPARE(labelText(page.plan(), "noise_limit"), QStringLiteral("0.017453 deg/s = 62.83 deg/h"));
        QLocale::setDefault(QLocale::c());
    }

    void requirement_needsAGyro_andEditsRecomputeLive()
    {
        CalculatorsPage page;
        QWidget *f = page.requirement();
        for (const char *g : {"gyroy", "gyroz"})
            f->findChild<QCheckBox *>(QString::fromLatin1(g))->click();
        QVERIFY(!page.requirement()->hasResult());
        QVERIFY(labelText(f, "gyrosError").contains("at least one gyro"));
        QCOMPARE(cell(f, 1, 3), QStringLiteral("\u2014"));
        f->findChild<QCheckBox *>(QStringLiteral("gyroy"))->click();
        QVERIFY(page.requirement()->hasResult());
        // A 60 deg heading change halves the room: asin(1/60) = 0.955 deg.
        typeInto(f->findChild<QLineEdit *>(QStringLiteral("maneuver-z-deg")), "60");
        QCOMPARE(labelText(f, "governing"), QStringLiteral("governing requirement: 0.955 deg (phi_YZ)"));
        f->findChild<QPushButton *>(QStringLiteral("loadExample2"))->click();
        QCOMPARE(labelText(f, "governing"), QStringLiteral("governing requirement: 1.910 deg (phi_YZ)"));
    }

    // The forward direction, as `requirement --angles-deg` (tst_cli_calculators):
    // phi_YZ 2.5 deg breaks the 1 deg limit in a 30 deg heading change.
    void requirement_checkAngles_predictsTheError()
    {
        CalculatorsPage page;
        imualign::ui::RequirementForm *f = page.requirement();
        QVERIFY(!f->withinLimits());
        f->findChild<QCheckBox *>(QStringLiteral("checkAngles"))->click();
        QCOMPARE(f->withinLimits(), std::optional<bool>(true));  // all angles 0
        typeInto(f->findChild<QLineEdit *>(QStringLiteral("angle-yz")), "2.5");
        typeInto(f->findChild<QLineEdit *>(QStringLiteral("angle-zz")), "1");
        QCOMPARE(f->withinLimits(), std::optional<bool>(false));
        QVERIFY2(labelText(f, "predictedy").contains("1.3086 deg") && labelText(f, "predictedy").contains("EXCEEDS"),
                 qPrintable(labelText(f, "predictedy")));               // 30 sin(2.5 deg)
        QVERIFY(labelText(f, "predictedz").contains("-0.0046 deg"));   // 30 (cos(1 deg) - 1)
        QVERIFY(labelText(f, "predictedz").contains("within"));
        typeInto(f->findChild<QLineEdit *>(QStringLiteral("angle-yz")), "1.5");
        QCOMPARE(f->withinLimits(), std::optional<bool>(true));
        QVERIFY(labelText(f, "predictedy").contains("0.7853 deg"));
        typeInto(f->findChild<QLineEdit *>(QStringLiteral("angle-yz")), "abc");
        QVERIFY(!f->withinLimits());
        QVERIFY2(labelText(f, "anglesError").startsWith("Angle phi_YZ (gyro Y toward Z): 'abc' is not a finite number"),
                 qPrintable(labelText(f, "anglesError")));
        QCOMPARE(labelText(f, "predictedy"), QStringLiteral("\u2014"));
        QVERIFY(f->hasResult());  // the requirement itself does not depend on the angles
    }

    // Every text a person reads goes through tr(), in the example state and
    // with refusals showing (the walk of tst_gui_texts, on this page).
    void everyText_goesThroughTr()
    {
        imualign::test::PseudoTranslator pseudo;
        QVERIFY(QCoreApplication::installTranslator(&pseudo));
        CalculatorsPage page;
        page.resize(1280, 800);
        page.show();
        page.requirement()->findChild<QCheckBox *>(QStringLiteral("checkAngles"))->click();
        int checked = 0;
        QStringList bad = imualign::test::untranslatedTexts(&page, &checked);
        typeInto(page.budget()->findChild<QLineEdit *>(QStringLiteral("hole-diameter-mm")), "2");
        typeInto(page.budget()->findChild<QLineEdit *>(QStringLiteral("package-width-mm")), "x");
        typeInto(page.requirement()->findChild<QLineEdit *>(QStringLiteral("angle-xy")), "?");
        typeInto(page.plan()->findChild<QLineEdit *>(QStringLiteral("accuracy-deg")), "90");
        bad += imualign::test::untranslatedTexts(&page, &checked);
        QCoreApplication::removeTranslator(&pseudo);
        QVERIFY2(checked > 100, qPrintable(QString::number(checked)));
        QVERIFY2(bad.isEmpty(), qPrintable(bad.join('\n')));
        // The walk finds a literal.
        auto *planted = new QLabel(QStringLiteral("Literal"), page.plan());
        int ignored = 0;
        QCOMPARE(imualign::test::untranslatedTexts(&page, &ignored).size(), 1);
        delete planted;
    }

    void budget_lengthDefaultsToWidth_andExampleButtonRestores()
    {
        CalculatorsPage page;
        QWidget *f = page.budget();
        QVERIFY(labelText(f, "psi_y_deg") == labelText(f, "psi_x_deg"));
        typeInto(f->findChild<QLineEdit *>(QStringLiteral("package-length-mm")), "47.5");  // the ADIS16485's length
        QVERIFY(page.budget()->hasResult());
        QCOMPARE(labelText(f, "psi_y_deg"), QStringLiteral("0.2761 deg"));                 // atan(0.2 / 41.5)
        typeInto(f->findChild<QLineEdit *>(QStringLiteral("hole-diameter-mm")), "3.2");
        QCOMPARE(labelText(f, "psi_z_deg"), QStringLiteral("1.1821 deg"));                 // 2 atan(0.6 / 58.16)
        f->findChild<QPushButton *>(QStringLiteral("loadExample1"))->click();
        QCOMPARE(labelText(f, "psi_total_deg"), QStringLiteral("1.3043 deg"));
        QCOMPARE(f->findChild<QLineEdit *>(QStringLiteral("package-length-mm"))->text(), QString());
    }
};

QTEST_MAIN(TstCalculatorsPage)
#include "tst_calculators_page.moc"
