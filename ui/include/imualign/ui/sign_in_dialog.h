#pragma once
// The engineer's sign-in: user name and password; a refusal is shown inside
// the dialog (with the attempts left before the lockout) and the password
// field is cleared; the dialog closes (accepted) once signed in. Enter in the
// name field moves to the password; Enter in the password field is one
// attempt; the dialog grows when the refusal shows.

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

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void attempt();
    void growToFit();

    EngineerSession *session_;
    QLineEdit *name_ = nullptr;
    QLineEdit *password_ = nullptr;
    QLabel *error_ = nullptr;
    QPushButton *sign_in_ = nullptr;
};

}  // namespace imualign::ui
