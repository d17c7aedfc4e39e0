#include "imualign/ui/sign_in_dialog.h"

#include "imualign/ui/engineer_session.h"

#include <QApplication>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>

namespace imualign::ui {

SignInDialog::SignInDialog(EngineerSession *session, QWidget *parent) : QDialog(parent), session_(session)
{
    setObjectName(QStringLiteral("signInDialog"));
    setWindowTitle(tr("Engineer sign-in"));
    setStyleSheet(QStringLiteral(
        "QDialog { background: white; } QLabel { color: #1f2933; font-size: 11pt; }"
        "QLabel#signInTitle { font-size: 16pt; font-weight: 700; color: #102a43; }"
        "QLabel#signInNote { color: #52606d; }"
        "QLabel#signInError { color: #c62828; font-weight: 600; }"
        "QLineEdit { font-size: 12pt; padding: 5px 8px; border: 2px solid #bcccdc; border-radius: 6px; background: #f8fafc; }"
        "QLineEdit:focus { border-color: #2680c2; background: white; }"
        "QPushButton { font-size: 11pt; padding: 6px 16px; border-radius: 6px; border: 1px solid #bcccdc; background: #f0f4f8; }"
        "QPushButton#signInButton { background: #2680c2; color: white; border: none; font-weight: 700; }"
        "QPushButton#signInButton:disabled { background: #9fb3c8; }"));
    auto *root = new QVBoxLayout(this);
    root->setContentsMargins(24, 20, 24, 18);
    root->setSpacing(10);
    auto *title = new QLabel(tr("Sign in as an engineer"), this);
    title->setObjectName(QStringLiteral("signInTitle"));
    auto *note = new QLabel(tr("Engineers may change the station's settings and the profile for runs. "
                               "Every change is recorded with your name."), this);
    note->setObjectName(QStringLiteral("signInNote"));
    note->setWordWrap(true);
    root->addWidget(title);
    root->addWidget(note);
    auto *form = new QFormLayout;
    name_ = new QLineEdit(this);
    name_->setObjectName(QStringLiteral("signInName"));
    password_ = new QLineEdit(this);
    password_->setObjectName(QStringLiteral("signInPassword"));
    password_->setEchoMode(QLineEdit::Password);
    form->addRow(tr("User name"), name_);
    form->addRow(tr("Password"), password_);
    root->addLayout(form);
    error_ = new QLabel(this);
    error_->setObjectName(QStringLiteral("signInError"));
    error_->setWordWrap(true);
    error_->hide();
    root->addWidget(error_);
    auto *buttons = new QDialogButtonBox(this);
    sign_in_ = buttons->addButton(tr("Sign in"), QDialogButtonBox::AcceptRole);
    sign_in_->setObjectName(QStringLiteral("signInButton"));
    sign_in_->setDefault(true);
    QPushButton *cancel = buttons->addButton(QDialogButtonBox::Cancel);
    cancel->setObjectName(QStringLiteral("signInCancel"));
    root->addWidget(buttons);
    connect(sign_in_, &QPushButton::clicked, this, &SignInDialog::attempt);
    connect(cancel, &QPushButton::clicked, this, &QDialog::reject);
    // One Enter is one attempt: Enter in the password field reaches the
    // default button (Sign in) alone; Enter in the name field only moves on
    // to the password (the filter eats it before the default button sees it).
    name_->installEventFilter(this);
    cancel->setAutoDefault(false);
    setMinimumWidth(420);
    name_->setFocus();
}

void SignInDialog::attempt()
{
    sign_in_->setEnabled(false);
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const EngineerSession::Attempt a = session_->signIn(name_->text(), password_->text());
    QApplication::restoreOverrideCursor();
    sign_in_->setEnabled(true);
    password_->clear();
    if (a.result == EngineerSession::Attempt::Ok) {
        error_->hide();
        accept();
        return;
    }
    error_->setText(a.message);
    error_->show();
    growToFit();
    password_->setFocus();
}

// The error takes room of its own: the dialog grows to its layout's height
// for the current width instead of squashing the fields.
void SignInDialog::growToFit()
{
    layout()->activate();
    const int need = layout()->hasHeightForWidth() ? layout()->totalHeightForWidth(width()) : layout()->totalSizeHint().height();
    const int min = std::max(need, layout()->totalMinimumSize().height());
    setMinimumHeight(min);
    if (height() < min)
        resize(width(), min);
}

bool SignInDialog::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == name_ && event->type() == QEvent::KeyPress) {
        const int key = static_cast<QKeyEvent *>(event)->key();
        if (key == Qt::Key_Return || key == Qt::Key_Enter) {
            password_->setFocus();
            return true;
        }
    }
    return QDialog::eventFilter(watched, event);
}

}  // namespace imualign::ui
