#include "imualign/ui/calculators_page.h"

#include "calc_field.h"

#include <QScrollArea>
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
    // Each form scrolls when the window is small (its columns stack first).
    const auto scrolled = [this](QWidget *form) {
        auto *area = new QScrollArea(tabs_);
        area->setFrameShape(QFrame::NoFrame);
        area->setWidgetResizable(true);
        area->setWidget(form);
        return area;
    };
    tabs_->addTab(scrolled(budget_), tr("Misalignment budget"));
    tabs_->addTab(scrolled(requirement_), tr("Maneuver requirement"));
    tabs_->addTab(scrolled(plan_), tr("Averaging time"));
    root->addWidget(tabs_);
}

void CalculatorsPage::showForm(Form form) { tabs_->setCurrentIndex(int(form)); }

}  // namespace imualign::ui
