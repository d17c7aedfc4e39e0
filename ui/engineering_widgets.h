#pragma once
// Private to ui/: the building blocks the engineering pages share (a page's
// title and subtitle, a white panel with a small-caps title, an inline
// problem marker on a field).

#include <QFrame>
#include <QLabel>
#include <QStyle>
#include <QVBoxLayout>

namespace imualign::ui::detail {

// Title (large) and subtitle (grey) at the top of a page.
inline QVBoxLayout *pageHeader(QWidget *page, const QString &title, QLabel **subtitle_out = nullptr)
{
    auto *l = new QVBoxLayout;
    l->setSpacing(2);
    auto *t = new QLabel(title, page);
    t->setObjectName(QStringLiteral("pageTitle"));
    auto *s = new QLabel(page);
    s->setObjectName(QStringLiteral("pageSubtitle"));
    s->setWordWrap(true);
    l->addWidget(t);
    l->addWidget(s);
    if (subtitle_out)
        *subtitle_out = s;
    return l;
}

inline QFrame *panel(const QString &title, QVBoxLayout *&body, QWidget *parent)
{
    auto *f = new QFrame(parent);
    f->setObjectName(QStringLiteral("panel"));
    body = new QVBoxLayout(f);
    body->setContentsMargins(16, 12, 16, 14);
    body->setSpacing(8);
    if (!title.isEmpty()) {
        auto *t = new QLabel(title.toUpper(), f);
        t->setObjectName(QStringLiteral("panelTitle"));
        body->addWidget(t);
    }
    return f;
}

inline void markRefused(QWidget *w, bool refused)
{
    if (w->property("refused").toBool() == refused)
        return;
    w->setProperty("refused", refused);
    w->style()->unpolish(w);
    w->style()->polish(w);
}

}  // namespace imualign::ui::detail
