#pragma once
// The engineer's sign-in: user name and password; a refusal is shown inside
// the dialog (with the attempts left before the lockout) and the password
// field is cleared; the dialog closes (accepted) once signed in.

#include <QDialog>

class QLabel;
class QLineEdit;
class QPushButton;

namespace imualign::ui {

class EngineerSession;

class SignInDialog : public QDialog {
    Q_OBJECT
public:
    explicit SignInDialog(EngineerSession *session, QWidget *parent = nullptr);

private:
    void attempt();

    EngineerSession *session_;
    QLineEdit *name_ = nullptr;
    QLineEdit *password_ = nullptr;
    QLabel *error_ = nullptr;
    QPushButton *sign_in_ = nullptr;
};

}  // namespace imualign::ui
