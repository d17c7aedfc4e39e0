#include "imualign/ui/main_window.h"

#include <QCloseEvent>
#include <QMessageBox>
#include <QSettings>

namespace imualign::ui {

MainWindow::MainWindow(OperatorViewOptions options, QWidget *parent) : QMainWindow(parent)
{
    setWindowTitle(tr("imualign — IMU alignment station"));
    view_ = new OperatorView(std::move(options), this);
    setCentralWidget(view_);
    QSettings settings;
    if (!restoreGeometry(settings.value(QStringLiteral("operator/geometry")).toByteArray()))
        resize(1280, 800);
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
    QSettings().setValue(QStringLiteral("operator/geometry"), saveGeometry());
    event->accept();
}

}  // namespace imualign::ui
