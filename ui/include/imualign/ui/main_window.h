#pragma once
// imualign-gui's window: one tab per view over the same station and results
// database: the operator view (always), the history of runs, and the
// engineering view (behind the engineer role: its tab exists only while an
// engineer is signed in, with the Sign in / Sign out control at the tab
// bar's right). The window's geometry and last tab are kept in QSettings
// between sessions. Closing during a run asks first and aborts it (the table
// is stopped by the engine on its way out).

#include "imualign/ui/operator_view.h"

#include <QMainWindow>

class QPushButton;
class QTabWidget;

namespace imualign::ui {

class EngineerSession;
class EngineeringView;

// The engineer's remembered choices (QSettings) where the command line gave
// none: the station file last saved as, the profile last used for runs.
void applyRememberedChoices(OperatorViewOptions &options, bool station_given, bool profile_given);

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(OperatorViewOptions options, QWidget *parent = nullptr);
    OperatorView *operatorView() const { return view_; }
    QTabWidget *tabs() const { return tabs_; }
    EngineeringView *engineeringView() const { return engineering_; }
    EngineerSession *engineerSession() const { return session_; }
    // Sign in (opens the dialog) / Sign out.
    QPushButton *signInButton() const { return sign_in_; }

protected:
    void closeEvent(QCloseEvent *event) override;
    void showEvent(QShowEvent *event) override;

private:
    void updateRole();
    bool confirmCloseDuringRun();

    OperatorView *view_ = nullptr;
    QTabWidget *tabs_ = nullptr;
    EngineerSession *session_ = nullptr;
    EngineeringView *engineering_ = nullptr;
    QPushButton *sign_in_ = nullptr;
    bool restored_tab_ = false;
};

}  // namespace imualign::ui
