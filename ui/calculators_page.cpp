#include "imualign/ui/calculators_page.h"

#include "calc_field.h"

#include <QTabWidget>
#include <QVBoxLayout>

namespace imualign::ui {

CalculatorsPage::CalculatorsPage(QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("calculatorsPage"));
    setAttribute(Qt::WA_StyledBackground);
    setStyleSheet(engineeringPageStyleSheet());
    auto *root = new QVBoxLayout(this);
    root->setContentsMargins(12, 10, 12, 10);
    tabs_ = new QTabWidget(this);
    tabs_->setObjectName(QStringLiteral("calculatorTabs"));
    tabs_->setDocumentMode(true);
    budget_ = new BudgetForm(tabs_);
    requirement_ = new RequirementForm(tabs_);
    plan_ = new PlanForm(tabs_);
    tabs_->addTab(budget_, tr("Misalignment budget"));
    tabs_->addTab(requirement_, tr("Maneuver requirement"));
    tabs_->addTab(plan_, tr("Averaging time"));
    root->addWidget(tabs_);
}

void CalculatorsPage::showForm(Form form) { tabs_->setCurrentIndex(int(form)); }

}  // namespace imualign::ui
