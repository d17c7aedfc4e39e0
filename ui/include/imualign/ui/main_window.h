#pragma once
// imualign-gui's window: one tab per view over the same station and results
// database: the operator view (always), the history of runs, and the
// engineering view (behind the engineer role). The window's geometry and
// last tab are kept in QSettings between sessions. Closing during a run
// asks first and aborts it (the table is stopped by the engine on its way out).

#include "imualign/ui/operator_view.h"

#include <QMainWindow>

class QTabWidget;

namespace imualign::ui {

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(OperatorViewOptions options, QWidget *parent = nullptr);
    OperatorView *operatorView() const { return view_; }
    QTabWidget *tabs() const { return tabs_; }

protected:
    void closeEvent(QCloseEvent *event) override;
    void showEvent(QShowEvent *event) override;

private:
    OperatorView *view_ = nullptr;
    QTabWidget *tabs_ = nullptr;
    bool restored_tab_ = false;
};

}  // namespace imualign::ui
