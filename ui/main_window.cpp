#include "imualign/ui/main_window.h"

#include <QCloseEvent>
#include <QMessageBox>
#include <QSettings>
#include <QTabWidget>

namespace imualign::ui {

MainWindow::MainWindow(OperatorViewOptions options, QWidget *parent) : QMainWindow(parent)
{
    setWindowTitle(tr("imualign — IMU alignment station"));
    tabs_ = new QTabWidget(this);
    tabs_->setObjectName(QStringLiteral("views"));
    tabs_->setDocumentMode(true);
    view_ = new OperatorView(std::move(options), tabs_);
    tabs_->addTab(view_, tr("Operator"));
    setCentralWidget(tabs_);
    QSettings settings;
    if (!restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray()))
        resize(1280, 800);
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
    event->accept();
}

}  // namespace imualign::ui
