// Every text the GUI shows goes through tr(), so a translation can be added
// without touching code: a pseudo-translator wraps each translated text in
// ⟦ ⟧; the main window and every one of its views is then walked, and each
// visible text (labels, buttons, group boxes, tabs, placeholders, headers,
// list items) that contains a word must carry the marks. Data shown as
// data (serial numbers typed, numbers) is not text and has no letters, or is
// excluded by the widget it sits in (line edits' contents).
#include "imualign/ui/main_window.h"
#include "imualign/ui/operator_text.h"
#include "imualign/ui/translations.h"

#include "pseudo_translation.h"

#include <QLabel>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QtTest>

using imualign::test::hasWord;
using imualign::test::kCloseMark;
using imualign::test::kOpenMark;
using imualign::test::untranslatedTexts;

class TstGuiTexts : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    imualign::test::PseudoTranslator pseudo_;

private slots:
    void initTestCase()
    {
        QVERIFY(tmp_.isValid());
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("imualign-test"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_gui_texts"));
        QSettings().clear();
    }

    void pseudoTranslator_marksTrTexts()
    {
        // The check itself: a tr() text is marked, a literal is not, and the
        // walk finds an unmarked label.
        QVERIFY(QCoreApplication::installTranslator(&pseudo_));
        QCOMPARE(QCoreApplication::translate("ctx", "Start"), kOpenMark + QStringLiteral("Start") + kCloseMark);
        QVERIFY(imualign::test::markedOrNoLetters(QCoreApplication::translate("ctx", "Slot %1").arg(3)));
        QVERIFY(!imualign::test::markedOrNoLetters(QStringLiteral("Slot 3")));
        QVERIFY(!imualign::test::markedOrNoLetters(kOpenMark + QStringLiteral("PASS") + kCloseMark + QStringLiteral(" units")));
        QVERIFY(imualign::test::markedOrNoLetters(QStringLiteral("12.5 / 3")));
        QVERIFY(!hasWord(QStringLiteral("x")) && !hasWord(QStringLiteral("1.5 s")) && hasWord(QStringLiteral("Slot 3")));
        QCoreApplication::removeTranslator(&pseudo_);
    }

    void soakText_namesSetPointChamberUnitsAndTimeout()
    {
        // A thermal run's soak event in the operator's words: the set point of
        // all, the chamber, the units' range (a unit without a reading left
        // out), the stable time and the time to the timeout.
        QLocale::setDefault(QLocale::c());
        imualign::EngineEvent e;
        e.kind = imualign::EngineEvent::Kind::Soak;
        e.thermal_step = 1;
        e.thermal_steps = 5;
        e.set_point_c = -10;
        e.chamber_c = -9.64;
        e.unit_c = {std::nan(""), -8.13, -9.21, -8.9};
        e.stable_s = 120.4;
        e.stable_for_s = 300;
        e.time_left_s = 95;
        const QString minus(QChar(0x2212));
        QCOMPARE(imualign::ui::OperatorText::soakText(e),
                 QStringLiteral("Soak 2 of 5 at %1 \u00b0C: chamber %2 \u00b0C, units %3 to %4 \u00b0C; stable 120 of 300 s; ")
                         .arg(minus + "10.0", minus + "9.6", minus + "9.2", minus + "8.1") +
                     imualign::ui::OperatorText::minutesSeconds(95) + QStringLiteral(" to the timeout"));
        e.unit_c = {std::nan(""), std::nan("")};
        QVERIFY(imualign::ui::OperatorText::soakText(e).contains(QStringLiteral("no unit reading yet")));
    }

    void everyViewText_goesThroughTr()
    {
        QVERIFY(QCoreApplication::installTranslator(&pseudo_));
        imualign::ui::OperatorViewOptions o;
        o.profile = QStringLiteral("short");
        o.db_path = tmp_.filePath(QStringLiteral("texts.sqlite"));
        o.operator_name = QStringLiteral("tester");
        imualign::ui::MainWindow w(o);
        w.resize(1280, 800);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QCoreApplication::processEvents();

        int checked = 0;
        const QStringList untranslated = untranslatedTexts(&w, &checked);
        // The walk itself finds a literal label anywhere in the window.
        auto *literal = new QLabel(QStringLiteral("Literal text"), w.tabs()->widget(w.tabs()->count() - 1));
        literal->setObjectName(QStringLiteral("planted"));
        int ignored = 0;
        const QStringList planted = untranslatedTexts(&w, &ignored);
        QCOMPARE(planted.size(), untranslated.size() + 1);
        QVERIFY(planted.filter(QStringLiteral("QLabel(planted)")).size() == 1);
        delete literal;
        QCoreApplication::removeTranslator(&pseudo_);
        qInfo("%d texts checked across %d tabs", checked, w.tabs()->count());
        QVERIFY2(checked > 20, "the walk found almost no text: the check would pass vacuously");
        QVERIFY2(untranslated.isEmpty(), qPrintable(QStringLiteral("texts not through tr():\n") + untranslated.join(QLatin1Char('\n'))));
    }

    void translationDirectories_envFirst()
    {
        qputenv("IMUALIGN_TRANSLATIONS", tmp_.path().toUtf8());
        const QStringList dirs = imualign::ui::translationDirectories();
        qunsetenv("IMUALIGN_TRANSLATIONS");
        QVERIFY(dirs.size() >= 2);
        QCOMPARE(dirs.front(), tmp_.path());
        // Then the data directory's translations/ (core/data_dir.h): the build's staged copy here.
        QVERIFY(dirs.back().endsWith(QStringLiteral("share/imualign/translations")));
    }
};

QTEST_MAIN(TstGuiTexts)
#include "tst_gui_texts.moc"
