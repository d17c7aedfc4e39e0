#include "imualign/ui/main_window.h"

#include "imualign/station/station_session.h"
#include "imualign/ui/calculators_page.h"
#include "imualign/ui/engineer_session.h"
#include "imualign/ui/engineering_view.h"
#include "imualign/ui/history_view.h"
#include "imualign/ui/noise_page.h"
#include "imualign/ui/profile_page.h"
#include "imualign/ui/sign_in_dialog.h"

#include <QCloseEvent>
#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QTabWidget>

namespace imualign::ui {

namespace {

// The database of the station's users and audit log: the one its runs write.
QString auditDatabase(const OperatorViewOptions &o)
{
    try {
        return station::resolveDatabasePath(o.db_path, station::loadStation(o.station_path).config);
    } catch (const std::exception &) {
        return station::resolveDatabasePath(o.db_path, {});
    }
}

}  // namespace

void applyRememberedChoices(OperatorViewOptions &o, bool station_given, bool profile_given)
{
    const QSettings s;
    const QString station = s.value(kSettingStation).toString();
    if (!station_given && !station.isEmpty() && QFileInfo::exists(station))
        o.station_path = station;
    const QString profile = s.value(kSettingProfile).toString();
    // A remembered file that is gone is not used: the built-in default is.
    if (!profile_given && !profile.isEmpty() && (!profile.contains(QLatin1Char('/')) || QFileInfo::exists(profile)))
        o.profile = profile;
}

MainWindow::MainWindow(OperatorViewOptions options, QWidget *parent) : QMainWindow(parent)
{
    setWindowTitle(tr("imualign — IMU alignment station"));
    tabs_ = new QTabWidget(this);
    tabs_->setObjectName(QStringLiteral("views"));
    tabs_->setDocumentMode(true);
    session_ = new EngineerSession(auditDatabase(options), this);
    const QString station_path = options.station_path, profile = options.profile;
    auto *history = new HistoryView(HistoryViewOptions{options.db_path, options.station_path}, tabs_);
    view_ = new OperatorView(std::move(options), tabs_);
    tabs_->addTab(view_, tr("Operator"));
    tabs_->addTab(history, tr("History"));
    connect(view_, &OperatorView::runFinished, history, &HistoryView::refresh);
    engineering_ = new EngineeringView(session_, station_path, profile, tabs_);
    // The noise of the last run's static captures, and the article's design calculators.
    auto *noise = new NoisePage(engineering_);
    noise->setObjectName(QStringLiteral("noisePage"));
    engineering_->addPage(noise, tr("Static noise"));
    connect(view_, &OperatorView::runFinished, noise, [noise](const RunOutcome &outcome) {
        if (outcome.opened)
            noise->showRun(outcome.report);
    });
    auto *calculators = new CalculatorsPage(engineering_);
    calculators->setObjectName(QStringLiteral("calculatorsPage"));
    engineering_->addPage(calculators, tr("Calculators"));
    tabs_->addTab(engineering_, tr("Engineering"));
    sign_in_ = new QPushButton(tabs_);
    sign_in_->setObjectName(QStringLiteral("signIn"));
    sign_in_->setCursor(Qt::PointingHandCursor);
    sign_in_->setStyleSheet(QStringLiteral("QPushButton { font-size: 10pt; padding: 1px 12px; margin: 1px 6px; border: 1px solid #bcccdc; "
                                           "border-radius: 5px; background: white; color: #243b53; } "
                                           "QPushButton:hover { background: #f0f4f8; }"));
    tabs_->setCornerWidget(sign_in_, Qt::TopRightCorner);
    connect(sign_in_, &QPushButton::clicked, this, [this] {
        if (session_->signedIn()) {
            session_->signOut();
            return;
        }
        auto *dialog = new SignInDialog(session_, this);
        dialog->setAttribute(Qt::WA_DeleteOnClose);
        connect(dialog, &QDialog::accepted, this, [this] { tabs_->setCurrentWidget(engineering_); });
        dialog->open();
    });
    connect(session_, &EngineerSession::changed, this, &MainWindow::updateRole);
    connect(engineering_, &EngineeringView::profileChosen, this, [this](const QString &p) {
        if (const QString why = view_->setProfile(p); !why.isEmpty())
            QMessageBox::warning(this, tr("Profile not taken"), tr("The operator view keeps its profile: %1").arg(why));
    });
    connect(engineering_, &EngineeringView::stationChosen, this, [this](const QString &path) {
        if (const QString why = view_->setStationPath(path); !why.isEmpty())
            QMessageBox::warning(this, tr("Station not taken"), tr("The operator view keeps its station: %1").arg(why));
    });
    updateRole();
    setCentralWidget(tabs_);
    QSettings settings;
    if (!restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray()))
        resize(1280, 800);
}

void MainWindow::updateRole()
{
    const bool engineer = session_->signedIn();
    const int index = tabs_->indexOf(engineering_);
    tabs_->setTabEnabled(index, engineer);
    tabs_->setTabVisible(index, engineer);
    if (!engineer)
        tabs_->setCurrentWidget(view_);
    sign_in_->setText(engineer ? tr("%1 (engineer)  ·  Sign out").arg(session_->engineer()) : tr("Engineer sign-in"));
}

void MainWindow::showEvent(QShowEvent *event)
{
    // The last view, once the views are all in place (a locked one stays closed).
    if (!restored_tab_) {
        restored_tab_ = true;
        const int tab = QSettings().value(QStringLiteral("window/tab"), 0).toInt();
        if (tab > 0 && tab < tabs_->count() && tabs_->isTabEnabled(tab) && tabs_->isTabVisible(tab))
            tabs_->setCurrentIndex(tab);
    }
    QMainWindow::showEvent(event);
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (view_->running()) {
        const auto answer = QMessageBox::question(this, tr("A run is in progress"),
                                                  tr("Abort the run and close? The table will be stopped and the run recorded as aborted."));
        if (answer != QMessageBox::Yes) {
            event->ignore();
            return;
        }
    }
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/tab"), tabs_->currentIndex());
    session_->signOut();
    event->accept();
}

}  // namespace imualign::ui
