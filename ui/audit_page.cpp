#include "imualign/ui/audit_page.h"

#include "engineering_widgets.h"

#include "imualign/db/station_audit.h"
#include "imualign/ui/engineer_session.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>

namespace imualign::ui {

namespace {

constexpr int kRows = 500;

QString kindText(const QString &kind)
{
    using namespace db::audit;
    if (kind == kSignIn) return QObject::tr("Signed in");
    if (kind == kSignInRefused) return QObject::tr("Sign-in refused");
    if (kind == kSignOut) return QObject::tr("Signed out");
    if (kind == kUserAdd) return QObject::tr("User added");
    if (kind == kUserPassword) return QObject::tr("Password changed");
    if (kind == kStationSettings) return QObject::tr("Device settings");
    if (kind == kRunProfile) return QObject::tr("Profile for runs");
    return kind;
}

}  // namespace

AuditPage::AuditPage(EngineerSession *session, QWidget *parent) : QWidget(parent), session_(session)
{
    setObjectName(QStringLiteral("auditPage"));
    auto *root = new QVBoxLayout(this);
    root->setContentsMargins(4, 0, 4, 0);
    root->setSpacing(12);
    auto *top = new QHBoxLayout;
    top->addLayout(detail::pageHeader(this, tr("Audit log"), &subtitle_), 1);
    auto *refresh_button = new QPushButton(tr("Refresh"), this);
    refresh_button->setObjectName(QStringLiteral("auditRefresh"));
    top->addWidget(refresh_button, 0, Qt::AlignTop);
    root->addLayout(top);

    QVBoxLayout *body = nullptr;
    QFrame *p = detail::panel(QString(), body, this);
    table_ = new QTableWidget(0, 4, p);
    table_->setObjectName(QStringLiteral("auditTable"));
    table_->setHorizontalHeaderLabels({tr("Time"), tr("Event"), tr("Who"), tr("What")});
    table_->verticalHeader()->hide();
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setShowGrid(false);
    table_->setAlternatingRowColors(true);
    table_->setWordWrap(true);
    table_->horizontalHeader()->setDefaultAlignment(Qt::AlignLeft | Qt::AlignVCenter);
    table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setSectionResizeMode(3, QHeaderView::Stretch);
    body->addWidget(table_, 1);
    root->addWidget(p, 1);

    connect(refresh_button, &QPushButton::clicked, this, &AuditPage::refresh);
    connect(session_, &EngineerSession::auditChanged, this, &AuditPage::refresh);
}

void AuditPage::showEvent(QShowEvent *event)
{
    QWidget::showEvent(event);
    refresh();
}

void AuditPage::refresh()
{
    if (!session_->signedIn()) {
        table_->setRowCount(0);
        subtitle_->setText(tr("Sign in as an engineer to read the audit log."));
        return;
    }
    QString error;
    const std::vector<db::AuditEntry> rows = session_->recentAudit(kRows, &error);
    subtitle_->setText(error.isEmpty() ? tr("The newest %n event(s) of %1, newest first. Station-level events are also sent to the "
                                            "line's central database.", nullptr, int(rows.size()))
                                             .arg(session_->databasePath())
                                       : tr("Cannot read the audit log: %1").arg(error));
    table_->setRowCount(int(rows.size()));
    for (int r = 0; r < int(rows.size()); ++r) {
        const db::AuditEntry &e = rows[std::size_t(r)];
        const bool refused = e.kind == db::audit::kSignInRefused;
        const QStringList cells = {e.time_utc.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss")), kindText(e.kind), e.actor,
                                   e.message};
        for (int c = 0; c < cells.size(); ++c) {
            auto *it = new QTableWidgetItem(cells[c]);
            if (refused)
                it->setForeground(QColor(0xc6, 0x28, 0x28));
            if (c == 1)
                it->setData(Qt::UserRole, e.kind);
            it->setToolTip(c == 3 ? e.message : QString());
            table_->setItem(r, c, it);
        }
    }
    table_->resizeRowsToContents();
}

}  // namespace imualign::ui
