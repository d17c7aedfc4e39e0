// Every text the GUI shows goes through tr(), so a translation can be added
// without touching code: a pseudo-translator wraps each translated text in
// ⟦ ⟧; the main window and every one of its views is then walked, and each
// visible text (labels, buttons, group boxes, tabs, placeholders, headers,
// list items) that contains a word must carry the marks. Data shown as
// data (serial numbers typed, numbers) is not text and has no letters, or is
// excluded by the widget it sits in (line edits' contents).
#include "imualign/ui/main_window.h"
#include "imualign/ui/translations.h"

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QComboBox>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTranslator>
#include <QtTest>

namespace {

const QString kOpen = QStringLiteral("⟦");
const QString kClose = QStringLiteral("⟧");

class PseudoTranslator : public QTranslator {
public:
    bool isEmpty() const override { return false; }
    QString translate(const char *, const char *source, const char *, int) const override
    {
        return kOpen + QString::fromUtf8(source) + kClose;
    }
};

// A word: two letters in a row. A lone letter is a symbol (the axes x, y, z
// over a matrix, a unit's "s"), the same in every language.
bool hasWord(const QString &s)
{
    for (qsizetype i = 1; i < s.size(); ++i)
        if (s[i].isLetter() && s[i - 1].isLetter())
            return true;
    return false;
}

// A text passes when it has no letters or every run of letters lies inside ⟦ ⟧.
bool translated(const QString &s)
{
    int depth = 0;
    for (const QChar c : s) {
        if (c == kOpen[0])
            ++depth;
        else if (c == kClose[0])
            depth = std::max(0, depth - 1);
        else if (c.isLetter() && depth == 0)
            return false;
    }
    return true;
}

QString where(const QObject *o)
{
    QStringList path;
    for (; o; o = o->parent())
        path.prepend(QStringLiteral("%1(%2)").arg(QString::fromLatin1(o->metaObject()->className()), o->objectName()));
    return path.join(QLatin1Char('/'));
}

// Texts of one widget that a person reads.
QStringList textsOf(QWidget *w)
{
    QStringList t;
    if (auto *l = qobject_cast<QLabel *>(w))
        t << l->text();
    if (auto *b = qobject_cast<QAbstractButton *>(w))
        t << b->text();
    if (auto *g = qobject_cast<QGroupBox *>(w))
        t << g->title();
    if (auto *e = qobject_cast<QLineEdit *>(w))
        t << e->placeholderText();
    if (auto *tabs = qobject_cast<QTabWidget *>(w))
        for (int i = 0; i < tabs->count(); ++i)
            t << tabs->tabText(i);
    if (auto *view = qobject_cast<QAbstractItemView *>(w); view && view->model()) {
        const auto *m = view->model();
        for (int c = 0; c < m->columnCount(); ++c)
            t << m->headerData(c, Qt::Horizontal).toString();
    }
    if (auto *list = qobject_cast<QListWidget *>(w))
        for (int i = 0; i < list->count(); ++i)
            t << list->item(i)->text();
    if (!w->toolTip().isEmpty())
        t << w->toolTip();
    return t;
}

// Every text under `root` with letters outside the marks; *checked counts the texts seen.
QStringList untranslatedTexts(QWidget *root, int *checked)
{
    QStringList untranslated;
    const auto widgets = root->findChildren<QWidget *>();
    for (QWidget *child : widgets) {
        for (const QString &text : textsOf(child)) {
            if (!hasWord(text))
                continue;
            ++*checked;
            if (!translated(text))
                untranslated << QStringLiteral("%1: \"%2\"").arg(where(child), text);
        }
    }
    return untranslated;
}

}  // namespace

class TstGuiTexts : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    PseudoTranslator pseudo_;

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
        QCOMPARE(QCoreApplication::translate("ctx", "Start"), kOpen + QStringLiteral("Start") + kClose);
        QVERIFY(translated(QCoreApplication::translate("ctx", "Slot %1").arg(3)));
        QVERIFY(!translated(QStringLiteral("Slot 3")));
        QVERIFY(!translated(kOpen + QStringLiteral("PASS") + kClose + QStringLiteral(" units")));
        QVERIFY(translated(QStringLiteral("12.5 / 3")));
        QVERIFY(!hasWord(QStringLiteral("x")) && !hasWord(QStringLiteral("1.5 s")) && hasWord(QStringLiteral("Slot 3")));
        QCoreApplication::removeTranslator(&pseudo_);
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
        QVERIFY(dirs.contains(QStringLiteral(":/imualign/translations")));
    }
};

QTEST_MAIN(TstGuiTexts)
#include "tst_gui_texts.moc"
