#pragma once
// imualign-gui's window: the operator view, with the window's geometry kept
// in QSettings between sessions. Closing during a run asks first and aborts
// it (the table is stopped by the engine on its way out).

#include "imualign/ui/operator_view.h"

#include <QMainWindow>

namespace imualign::ui {

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(OperatorViewOptions options, QWidget *parent = nullptr);
    OperatorView *operatorView() const { return view_; }

protected:
    void closeEvent(QCloseEvent *event) override;

private:
    OperatorView *view_ = nullptr;
};

}  // namespace imualign::ui
