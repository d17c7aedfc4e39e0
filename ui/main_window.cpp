#include "imualign/ui/main_window.h"

#include "imualign/station/station_session.h"
#include "imualign/ui/calculators_page.h"
#include "imualign/ui/design_page.h"
#include "imualign/ui/engineer_session.h"
#include "imualign/ui/engineering_view.h"
#include "imualign/ui/history_view.h"
#include "imualign/ui/noise_page.h"
#include "imualign/ui/thermal_page.h"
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
    // Touch-sized tabs; every drop-down's highlighted item readable (dark on
    // light blue), whatever the platform's palette.
    setStyleSheet(QStringLiteral("QTabBar::tab { font-size: 13pt; min-height: 40px; padding: 2px 22px; } "
                                 "QComboBox QAbstractItemView { color: #1f2933; background: white; "
                                 "selection-background-color: #d6eaf8; selection-color: #102a43; } "
                                 "QComboBox QAbstractItemView::item { min-height: 28px; } "
                                 "QComboBox QAbstractItemView::item:selected, QComboBox QAbstractItemView::item:hover "
                                 "{ background: #d6eaf8; color: #102a43; }"));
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
    // A thermal run's models per unit (the certificate's plots).
    auto *thermal = new ThermalPage(engineering_);
    engineering_->addPage(thermal, tr("Temperature models"));
    connect(view_, &OperatorView::runFinished, thermal, [thermal](const RunOutcome &outcome) {
        if (outcome.opened)
            thermal->showRun(outcome.report);
    });
    auto *calculators = new CalculatorsPage(engineering_);
    calculators->setObjectName(QStringLiteral("calculatorsPage"));
    engineering_->addPage(calculators, tr("Calculators"));
    engineering_->addPage(new DesignPage(station_path, engineering_), tr("Profile designer"));
    tabs_->addTab(engineering_, tr("Engineering"));
    sign_in_ = new QPushButton(tabs_);
    sign_in_->setObjectName(QStringLiteral("signIn"));
    sign_in_->setCursor(Qt::PointingHandCursor);
    sign_in_->setStyleSheet(QStringLiteral("QPushButton { font-size: 13pt; min-height: 40px; padding: 0 16px; margin: 1px 6px; border: 1px solid #bcccdc; "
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
    view_->setEngineer(engineer);  // Simulate on a real station file is the engineer's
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

bool MainWindow::confirmCloseDuringRun()
{
    // Large and plain: the operator reads it standing at the station.
    QMessageBox box(QMessageBox::Warning, tr("A run is in progress"), tr("A run is in progress"), QMessageBox::NoButton, this);
    box.setObjectName(QStringLiteral("closeDuringRun"));
    box.setInformativeText(tr("Closing aborts the run: the table is stopped and the run is recorded as aborted."));
    QPushButton *keep = box.addButton(tr("Keep running"), QMessageBox::RejectRole);
    QPushButton *close = box.addButton(tr("Abort the run and close"), QMessageBox::AcceptRole);
    close->setObjectName(QStringLiteral("abortAndClose"));
    box.setDefaultButton(keep);
    box.setStyleSheet(QStringLiteral("QLabel { font-size: 16pt; min-width: 520px; } QPushButton { font-size: 16pt; font-weight: 700; "
                                     "min-height: 56px; min-width: 220px; padding: 0 16px; }"));
    box.exec();
    return box.clickedButton() == close;
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (view_->running() && !confirmCloseDuringRun()) {
        event->ignore();
        return;
    }
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/tab"), tabs_->currentIndex());
    session_->signOut();
    event->accept();
}

}  // namespace imualign::ui
