#include "imualign/ui/serial_fields.h"

#include <QEvent>
#include <QFocusEvent>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QStyle>
#include <QTimer>

namespace imualign::ui {
namespace {

// A break opportunity every 12 characters: a serial without spaces wraps too.
QString breakable(const QString &s)
{
    QString out;
    for (qsizetype i = 0; i < s.size(); i += 12)
        out += s.mid(i, 12) + QChar(0x200B);
    return out;
}

}  // namespace

SerialFields::SerialFields(int n_slots, QWidget *parent) : QWidget(parent)
{
    auto *grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setHorizontalSpacing(10);
    grid->setVerticalSpacing(2);
    for (int k = 0; k < n_slots; ++k) {
        auto *label = new QLabel(tr("Slot %1").arg(k + 1), this);
        label->setObjectName(QStringLiteral("slotLabel"));
        auto *edit = new QLineEdit(this);
        edit->setObjectName(QStringLiteral("serial%1").arg(k));
        edit->setPlaceholderText(tr("scan serial number"));
        edit->setMinimumWidth(240);
        edit->installEventFilter(this);
        edit->ensurePolished();
        edit->setMinimumHeight(edit->sizeHint().height());  // never squashed by the results below
        auto *whole = new QLabel(this);
        whole->setObjectName(QStringLiteral("serialWhole%1").arg(k));
        whole->setProperty("role", QStringLiteral("serialWhole"));
        whole->setWordWrap(true);
        whole->hide();
        auto *err = new QLabel(this);
        err->setObjectName(QStringLiteral("serialError%1").arg(k));
        err->setProperty("role", QStringLiteral("serialError"));
        err->setWordWrap(true);
        err->hide();
        grid->addWidget(label, 3 * k, 0);
        grid->addWidget(edit, 3 * k, 1);
        grid->addWidget(whole, 3 * k + 1, 1);
        grid->addWidget(err, 3 * k + 2, 1);
        connect(edit, &QLineEdit::returnPressed, this, [this, k] { emit returnPressed(k); });
        connect(edit, &QLineEdit::textEdited, this, [this, k] {
            setRefusal(k, {});
            emit edited(k);
        });
        connect(edit, &QLineEdit::textChanged, this, [this, k] { showWhole(k); });
        fields_.push_back(edit);
        errors_.push_back(err);
        wholes_.push_back(whole);
    }
}

QString SerialFields::serial(int slot) const { return field(slot)->text().trimmed(); }

QStringList SerialFields::serials() const
{
    QStringList out;
    for (int k = 0; k < count(); ++k)
        out << serial(k);
    return out;
}

void SerialFields::setRefusal(int slot, const QString &why)
{
    QLabel *err = errors_.at(std::size_t(slot));
    err->setText(why);
    err->setVisible(!why.isEmpty());
    QLineEdit *e = field(slot);
    e->setProperty("refused", !why.isEmpty());
    e->style()->unpolish(e);
    e->style()->polish(e);
}

QString SerialFields::refusal(int slot) const { return errors_.at(std::size_t(slot))->text(); }

void SerialFields::clear(int keep)
{
    for (int k = 0; k < count(); ++k) {
        if (k != keep)
            field(k)->clear();
        setRefusal(k, {});
    }
}

void SerialFields::setFieldsEnabled(bool enabled)
{
    for (QLineEdit *e : fields_)
        e->setEnabled(enabled);
}

void SerialFields::focusFirst()
{
    if (fields_.empty())
        return;
    fields_.front()->setFocus(Qt::OtherFocusReason);
    fields_.front()->selectAll();
}

bool SerialFields::eventFilter(QObject *watched, QEvent *event)
{
    auto *e = qobject_cast<QLineEdit *>(watched);
    if (e && event->type() == QEvent::FocusIn) {
        // Selected: the next scan replaces what the field holds. A click
        // places the cursor after the focus arrives: select once it did.
        if (static_cast<QFocusEvent *>(event)->reason() == Qt::MouseFocusReason)
            e->setProperty("selectOnRelease", true);
        QTimer::singleShot(0, e, [e] { e->selectAll(); });
    } else if (e && event->type() == QEvent::MouseButtonRelease && e->property("selectOnRelease").toBool()) {
        e->setProperty("selectOnRelease", false);
        QTimer::singleShot(0, e, [e] { e->selectAll(); });
    } else if (e && event->type() == QEvent::FocusOut) {
        e->setCursorPosition(0);  // the serial's head shows; the whole one below when it does not fit
    }
    return QWidget::eventFilter(watched, event);
}

void SerialFields::resizeEvent(QResizeEvent *event)
{
    QWidget::resizeEvent(event);
    for (int k = 0; k < count(); ++k)
        showWhole(k);
}

void SerialFields::showWhole(int slot)
{
    QLineEdit *e = field(slot);
    QLabel *whole = wholes_.at(std::size_t(slot));
    const QString s = e->text();
    const int room = e->width() - 2 * 12;  // the field's padding and border
    const bool fits = s.isEmpty() || QFontMetrics(e->font()).horizontalAdvance(s) <= room;
    whole->setText(fits ? QString() : breakable(s));
    whole->setProperty("serial", fits ? QString() : s);
    whole->setVisible(!fits);
}

}  // namespace imualign::ui
