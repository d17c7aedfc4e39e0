#include "imualign/ui/engineering_view.h"

#include "imualign/ui/audit_page.h"
#include "imualign/ui/engineer_session.h"
#include "imualign/ui/engineering_style.h"
#include "imualign/ui/profile_page.h"
#include "imualign/ui/station_page.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QStackedWidget>
#include <QVBoxLayout>

namespace imualign::ui {

EngineeringView::EngineeringView(EngineerSession *session, const QString &station_path, const QString &profile, QWidget *parent)
    : QWidget(parent), session_(session)
{
    setObjectName(QStringLiteral("engineeringView"));
    setAttribute(Qt::WA_StyledBackground);
    setStyleSheet(engineeringViewStyleSheet());
    auto *root = new QHBoxLayout(this);
    root->setContentsMargins(16, 16, 16, 16);
    root->setSpacing(16);

    auto *side = new QVBoxLayout;
    side->setSpacing(6);
    list_ = new QListWidget(this);
    list_->setObjectName(QStringLiteral("engineeringPages"));
    list_->setFixedWidth(210);
    list_->setFocusPolicy(Qt::NoFocus);
    side->addWidget(list_, 1);
    signed_in_ = new QLabel(this);
    signed_in_->setObjectName(QStringLiteral("signedInAs"));
    signed_in_->setWordWrap(true);
    side->addWidget(signed_in_);
    root->addLayout(side);

    stack_ = new QStackedWidget(this);
    stack_->setObjectName(QStringLiteral("engineeringStack"));
    root->addWidget(stack_, 1);
    connect(list_, &QListWidget::currentRowChanged, stack_, &QStackedWidget::setCurrentIndex);

    station_page_ = new StationPage(session_, station_path, this);
    profile_page_ = new ProfilePage(session_, profile, station_page_->stationPath(), this);
    audit_page_ = new AuditPage(session_, this);
    addPage(profile_page_, tr("Profile"));
    addPage(station_page_, tr("Device settings"));
    addPage(audit_page_, tr("Audit log"));
    list_->setCurrentRow(0);

    connect(profile_page_, &ProfilePage::profileUsed, this, &EngineeringView::profileChosen);
    connect(station_page_, &StationPage::stationChanged, this, [this](const QString &path) {
        profile_page_->setStation(path);
        emit stationChosen(path);
    });
    // A saved file in place keeps its path but not its content: validate the profile again.
    connect(station_page_, &StationPage::stationSaved, profile_page_, &ProfilePage::setStation);
    connect(session_, &EngineerSession::changed, this, &EngineeringView::updateSignedIn);
    updateSignedIn();
}

void EngineeringView::addPage(QWidget *page, const QString &title)
{
    page->setParent(stack_);
    stack_->addWidget(page);
    list_->addItem(title);
}

int EngineeringView::pageCount() const { return stack_->count(); }
QWidget *EngineeringView::page(int index) const { return stack_->widget(index); }
QWidget *EngineeringView::currentPage() const { return stack_->currentWidget(); }

void EngineeringView::showPage(QWidget *page)
{
    const int i = stack_->indexOf(page);
    if (i >= 0)
        list_->setCurrentRow(i);
}

void EngineeringView::updateSignedIn()
{
    signed_in_->setText(session_->signedIn() ? tr("Signed in as %1 (engineer). Changes are recorded in the audit log.")
                                                   .arg(session_->engineer())
                                             : QString());
}

}  // namespace imualign::ui
