#pragma once
// A pseudo-translator that wraps every tr() text in ⟦ ⟧, and a walk over a
// widget tree listing the texts a person reads (labels, buttons, group boxes,
// placeholders, tabs, horizontal headers, list items, tooltips) that have a
// word outside the marks: literals that would stay English in a translation.
// tst_gui_texts walks the whole main window; the page tests walk their page
// in states the window does not reach (examples, refusals, a run shown).
#include <QAbstractButton>
#include <QAbstractItemView>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QStringList>
#include <QTabWidget>
#include <QTranslator>
#include <QWidget>

#include <algorithm>

namespace imualign::test {

inline const QString kOpenMark = QStringLiteral("\u27e6");
inline const QString kCloseMark = QStringLiteral("\u27e7");

class PseudoTranslator : public QTranslator {
public:
    bool isEmpty() const override { return false; }
    QString translate(const char *, const char *source, const char *, int) const override
    {
        return kOpenMark + QString::fromUtf8(source) + kCloseMark;
    }
};

// A word: two letters in a row. A lone letter is a symbol (the axes x, y, z
// over a matrix, a unit's "s"), the same in every language.
inline bool hasWord(const QString &s)
{
    for (qsizetype i = 1; i < s.size(); ++i)
        if (s[i].isLetter() && s[i - 1].isLetter())
            return true;
    return false;
}

// Every letter of `s` lies inside ⟦ ⟧ (or it has none).
inline bool markedOrNoLetters(const QString &s)
{
    int depth = 0;
    for (const QChar c : s) {
        if (c == kOpenMark[0])
            ++depth;
        else if (c == kCloseMark[0])
            depth = std::max(0, depth - 1);
        else if (c.isLetter() && depth == 0)
            return false;
    }
    return true;
}

// The widget's place in the tree, Class(objectName)/... from the top.
inline QString widgetPath(const QObject *o)
{
    QStringList path;
    for (; o; o = o->parent())
        path.prepend(QStringLiteral("%1(%2)").arg(QString::fromLatin1(o->metaObject()->className()), o->objectName()));
    return path.join(QLatin1Char('/'));
}

// Texts of one widget that a person reads.
inline QStringList textsOf(QWidget *w)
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
    if (auto *view = qobject_cast<QAbstractItemView *>(w); view && view->model())
        for (int c = 0; c < view->model()->columnCount(); ++c)
            t << view->model()->headerData(c, Qt::Horizontal).toString();
    if (auto *list = qobject_cast<QListWidget *>(w))
        for (int i = 0; i < list->count(); ++i)
            t << list->item(i)->text();
    if (!w->toolTip().isEmpty())
        t << w->toolTip();
    return t;
}

// Texts under `root` with a word outside the marks, each with its widget's
// path; *checked counts the texts with a word.
inline QStringList untranslatedTexts(QWidget *root, int *checked)
{
    QStringList bad;
    for (QWidget *w : root->findChildren<QWidget *>()) {
        for (const QString &s : textsOf(w)) {
            if (!hasWord(s))
                continue;
            ++*checked;
            if (!markedOrNoLetters(s))
                bad << QStringLiteral("%1: \"%2\"").arg(widgetPath(w), s);
        }
    }
    return bad;
}

}  // namespace imualign::test
