#pragma once
// A pseudo-translator that wraps every tr() text in ⟦ ⟧, and a walk over a
// widget tree listing the texts a person reads (labels, buttons, group boxes,
// placeholders, tabs, horizontal headers, tooltips) that have letters outside
// the marks: literals that would stay English in a translation. The same
// check as tst_gui_texts (which walks the main window), for pages that are
// not in it yet.
#include <QAbstractButton>
#include <QAbstractItemView>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QStringList>
#include <QTabWidget>
#include <QTranslator>
#include <QWidget>

#include <algorithm>

namespace imualign::test {

class PseudoTranslator : public QTranslator {
public:
    bool isEmpty() const override { return false; }
    QString translate(const char *, const char *source, const char *, int) const override
    {
        return QStringLiteral("\u27e6") + QString::fromUtf8(source) + QStringLiteral("\u27e7");
    }
};

inline bool markedOrNoLetters(const QString &s)
{
    int depth = 0;
    for (const QChar c : s) {
        if (c == QChar(0x27e6))
            ++depth;
        else if (c == QChar(0x27e7))
            depth = std::max(0, depth - 1);
        else if (c.isLetter() && depth == 0)
            return false;
    }
    return true;
}

// Texts under `root` with letters outside the marks; *checked counts the texts with letters.
inline QStringList untranslatedTexts(QWidget *root, int *checked)
{
    QStringList bad;
    for (QWidget *w : root->findChildren<QWidget *>()) {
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
        if (!w->toolTip().isEmpty())
            t << w->toolTip();
        for (const QString &s : t) {
            bool letters = false;
            for (const QChar c : s)
                letters = letters || c.isLetter();
            if (!letters)
                continue;
            ++*checked;
            if (!markedOrNoLetters(s))
                bad << QStringLiteral("%1(%2): \"%3\"").arg(QString::fromLatin1(w->metaObject()->className()), w->objectName(), s);
        }
    }
    return bad;
}

}  // namespace imualign::test
