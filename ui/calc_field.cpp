#include "calc_field.h"

#include <QFrame>
#include <QGridLayout>
#include <QLabel>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QResizeEvent>
#include <QStyle>
#include <QVBoxLayout>

#include <cmath>

namespace imualign::ui {
namespace {

QString trField(const char *text) { return QCoreApplication::translate("imualign::ui::NumberField", text); }

}  // namespace

ParsedNumber parseTypedNumber(const QString &text, NumberDomain domain)
{
    const QString t = text.trimmed();
    if (t.isEmpty())
        return {std::nullopt, trField("required")};
    // QString::toDouble reads the C locale: '.' is the decimal point on every
    // station, so "0,2" is refused rather than read as 2 or 0.2.
    bool ok = false;
    const double v = t.toDouble(&ok);
    if (!ok || !std::isfinite(v)) {
        if (t.contains(QLatin1Char(',')) && !ok)
            return {std::nullopt, trField("'%1' is not a number (use '.' for decimals)").arg(t)};
        return {std::nullopt, trField("'%1' is not a finite number").arg(t)};
    }
    if (domain == NumberDomain::Positive && !(v > 0))
        return {std::nullopt, trField("'%1' must be > 0").arg(t)};
    if (domain == NumberDomain::NonNegative && !(v >= 0))
        return {std::nullopt, trField("'%1' must be >= 0").arg(t)};
    return {v, QString()};
}

NumberField::NumberField(QGridLayout *grid, int row, const QString &name_, const QString &unit, NumberDomain domain,
                         const QString &key, const QString &initial, QWidget *parent)
    : name(name_), domain_(domain)
{
    auto *label = new QLabel(name_, parent);
    label->setObjectName(QStringLiteral("fieldLabel"));
    edit = new QLineEdit(initial, parent);
    edit->setObjectName(key);
    edit->setAccessibleName(name_);
    edit->setMinimumWidth(110);
    edit->setMaximumWidth(170);
    auto *u = new QLabel(unit, parent);
    u->setObjectName(QStringLiteral("unit"));
    label->setBuddy(edit);
    error = new QLabel(parent);
    error->setObjectName(key + QStringLiteral("Error"));
    error->setWordWrap(true);
    error->hide();
    grid->addWidget(label, 2 * row, 0);
    grid->addWidget(edit, 2 * row, 1);
    grid->addWidget(u, 2 * row, 2);
    grid->addWidget(error, 2 * row + 1, 0, 1, 3);
}

std::optional<double> NumberField::read()
{
    if (!edit->isEnabled()) {
        clearError();
        return std::nullopt;
    }
    if (optional && edit->text().trimmed().isEmpty()) {
        clearError();
        return std::nullopt;
    }
    const ParsedNumber p = parseTypedNumber(edit->text(), domain_);
    if (!p.value) {
        refuse(p.problem);
        return std::nullopt;
    }
    clearError();
    return p.value;
}

void NumberField::refuse(const QString &problem)
{
    error->setText(QStringLiteral("%1: %2").arg(name, problem));
    error->show();
    edit->setProperty("refused", true);
    edit->style()->unpolish(edit);
    edit->style()->polish(edit);
}

void NumberField::clearError()
{
    error->clear();
    error->hide();
    if (edit->property("refused").toBool()) {
        edit->setProperty("refused", false);
        edit->style()->unpolish(edit);
        edit->style()->polish(edit);
    }
}

void NumberField::setText(const QString &text) { edit->setText(text); }

void NumberField::setEnabled(bool on) { edit->setEnabled(on); }

ResultRow::ResultRow(QGridLayout *grid, int row, const QString &label_text, const QString &formula_text, const QString &key,
                     QWidget *parent)
{
    auto *l = new QLabel(label_text, parent);
    l->setObjectName(QStringLiteral("resultLabel"));
    label = l;
    formula = new QLabel(formula_text, parent);
    formula->setObjectName(QStringLiteral("formula"));
    value = new QLabel(parent);
    value->setObjectName(key);
    value->setProperty("role", QStringLiteral("result"));
    value->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    value->setTextInteractionFlags(Qt::TextSelectableByMouse);
    value->setMinimumHeight(26);
    grid->addWidget(l, row, 0);
    grid->addWidget(formula, row, 1);
    grid->addWidget(value, row, 2);
    clear();
}

void ResultRow::show(const QString &value_with_unit) { value->setText(value_with_unit); }

void ResultRow::clear() { value->setText(QStringLiteral("\u2014")); }

void ResultRow::setVisible(bool on)
{
    label->setVisible(on);
    formula->setVisible(on);
    value->setVisible(on);
}

QFrame *enginePanel(const QString &title, QVBoxLayout *&body, QWidget *parent)
{
    auto *f = new QFrame(parent);
    f->setObjectName(QStringLiteral("panel"));
    body = new QVBoxLayout(f);
    body->setContentsMargins(18, 12, 18, 14);
    body->setSpacing(8);
    auto *t = new QLabel(title.toUpper(), f);
    t->setObjectName(QStringLiteral("panelTitle"));
    body->addWidget(t);
    return f;
}

ResponsiveRow::ResponsiveRow(QWidget *first, QWidget *second, int first_stretch, int second_stretch, QWidget *parent)
    : QWidget(parent), first_(first), second_(second)
{
    box_ = new QBoxLayout(QBoxLayout::LeftToRight, this);
    box_->setContentsMargins(0, 0, 0, 0);
    box_->setSpacing(14);
    // The row decides its own minimum (below); the layout must not enforce the sum.
    box_->setSizeConstraint(QLayout::SetNoConstraint);
    box_->addWidget(first_, first_stretch);
    box_->addWidget(second_, second_stretch);
}

bool ResponsiveRow::stacked() const { return box_->direction() == QBoxLayout::TopToBottom; }

QSize ResponsiveRow::minimumSizeHint() const
{
    const QSize a = first_->minimumSizeHint(), b = second_->minimumSizeHint();
    const int w = std::max(a.width(), b.width());
    return stacked() ? QSize(w, a.height() + box_->spacing() + b.height()) : QSize(w, std::max(a.height(), b.height()));
}

QSize ResponsiveRow::sizeHint() const
{
    const QSize a = first_->sizeHint(), b = second_->sizeHint();
    return stacked() ? QSize(std::max(a.width(), b.width()), a.height() + box_->spacing() + b.height())
                     : QSize(a.width() + box_->spacing() + b.width(), std::max(a.height(), b.height()));
}

void ResponsiveRow::arrange(int width)
{
    const int side_by_side = first_->minimumSizeHint().width() + box_->spacing() + second_->minimumSizeHint().width();
    const auto want = width >= side_by_side ? QBoxLayout::LeftToRight : QBoxLayout::TopToBottom;
    if (want != box_->direction()) {
        box_->setDirection(want);
        updateGeometry();  // the scroll area above asks the new minimum height
    }
}

void ResponsiveRow::resizeEvent(QResizeEvent *event)
{
    arrange(event->size().width());
    QWidget::resizeEvent(event);
}

QGridLayout *addFieldGrid(QVBoxLayout *body)
{
    auto *grid = new QGridLayout;
    grid->setHorizontalSpacing(10);
    grid->setVerticalSpacing(2);
    body->addLayout(grid);
    return grid;
}

FormLayout makeFormLayout(QWidget *form, const QString &title, const QString &subtitle, const QString &example_text,
                          const QString &example_key)
{
    auto *root = new QVBoxLayout(form);
    root->setContentsMargins(18, 14, 18, 14);
    root->setSpacing(12);
    auto *header = new QHBoxLayout;
    auto *titles = new QVBoxLayout;
    titles->setSpacing(2);
    auto *t = new QLabel(title, form);
    t->setObjectName(QStringLiteral("pageTitle"));
    auto *s = new QLabel(subtitle, form);
    s->setObjectName(QStringLiteral("pageSubtitle"));
    s->setWordWrap(true);
    titles->addWidget(t);
    titles->addWidget(s);
    header->addLayout(titles, 1);
    FormLayout f;
    f.example = new QPushButton(example_text, form);
    f.example->setObjectName(example_key);
    header->addWidget(f.example, 0, Qt::AlignTop);
    root->addLayout(header);
    auto *body = new QHBoxLayout;
    body->setSpacing(14);
    auto *inputs = new QWidget(form);
    auto *results = new QWidget(form);
    f.inputs = new QVBoxLayout(inputs);
    f.results = new QVBoxLayout(results);
    for (QVBoxLayout *column : {f.inputs, f.results})
        column->setContentsMargins(0, 0, 0, 0);
    root->addWidget(new ResponsiveRow(inputs, results, 5, 6, form), 1);
    return f;
}

void setInvalid(QLabel *headline, QLabel *status, bool invalid, const QString &status_text)
{
    status->setText(status_text);
    for (QLabel *l : {headline, status}) {
        if (!l)
            continue;
        l->setProperty("invalid", invalid);
        l->style()->unpolish(l);
        l->style()->polish(l);
    }
}

QString engineeringPageStyleSheet()
{
    // The operator view's palette (operator_style.cpp) at desk-reading sizes.
    static const char *const kStyle = R"(
QWidget#calculatorsPage, QWidget#noisePage, QWidget#budgetForm, QWidget#requirementForm, QWidget#planForm { background: #eef1f5; }
QLabel { color: #1f2933; font-size: 11pt; }
QLabel#pageTitle { font-size: 18pt; font-weight: 700; color: #102a43; }
QLabel#pageSubtitle { font-size: 11pt; color: #52606d; }
QFrame#panel { background: white; border: 1px solid #d9e2ec; border-radius: 10px; }
QLabel#panelTitle { font-size: 11pt; font-weight: 700; color: #334e68; letter-spacing: 1px; }
QLabel#fieldLabel { color: #334e68; }
QLabel#unit { color: #52606d; }
QLabel#resultLabel { color: #334e68; }
QLabel#formula { color: #7b8794; font-family: "DejaVu Sans Mono", monospace; font-size: 10pt; }
QLabel[role="result"] { font-size: 13pt; font-weight: 700; color: #102a43; font-family: "DejaVu Sans Mono", monospace; }
QLabel[role="headline"] { font-size: 20pt; font-weight: 800; color: #1b873f; }
QLabel[role="headline"][invalid="true"] { color: #9fb3c8; }
QLabel[role="headline"][notmet="true"] { color: #c62828; }
QLabel#status { font-size: 11pt; font-weight: 600; color: #52606d; }
QLabel#status[invalid="true"] { color: #c62828; }
QLabel#note { color: #52606d; font-size: 10pt; }
QLabel[objectName$="Error"] { color: #c62828; font-size: 10pt; font-weight: 600; }
QLineEdit { font-size: 12pt; padding: 4px 8px; border: 2px solid #bcccdc; border-radius: 6px; background: #f8fafc; }
QLineEdit:focus { border-color: #2680c2; background: white; }
QLineEdit[refused="true"] { border-color: #d64545; background: #fff5f5; }
QLineEdit:disabled { color: #9aa5b1; background: #f0f4f8; border-color: #d9e2ec; }
QPushButton { font-size: 11pt; font-weight: 600; padding: 6px 14px; border-radius: 6px; border: 1px solid #2680c2; color: #2680c2; background: white; }
QPushButton:hover { background: #e3f0fb; }
QPushButton:pressed { background: #cfe3f7; }
QComboBox { font-size: 11pt; }
QCheckBox, QRadioButton { font-size: 11pt; color: #1f2933; }
QTabWidget::pane { border: none; }
QTabBar::tab { font-size: 12pt; font-weight: 600; color: #486581; padding: 8px 18px; margin-right: 4px; border: 1px solid #d9e2ec;
               border-bottom: none; border-top-left-radius: 8px; border-top-right-radius: 8px; background: #e1e7ee; }
QTabBar::tab:selected { background: white; color: #102a43; }
QTableWidget { font-size: 11pt; border: none; gridline-color: #e4e7eb; background: white; }
QHeaderView::section { font-size: 10pt; font-weight: 700; color: #486581; background: #f0f4f8; border: none;
                       border-bottom: 1px solid #d9e2ec; padding: 4px 6px; }
)";
    return QString::fromUtf8(kStyle);
}

}  // namespace imualign::ui
