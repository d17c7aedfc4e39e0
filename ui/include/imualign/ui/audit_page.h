#pragma once
// The engineering view's audit log: the station's newest audit events (sign-in
// and refusals, sign-out, users provisioned, settings and profile changes),
// newest first: when (local time), what, who, and the message (old -> new).
// Refreshed whenever the session logs something and when shown.

#include <QWidget>

class QLabel;
class QTableWidget;

namespace imualign::ui {

class EngineerSession;

class AuditPage : public QWidget {
    Q_OBJECT
public:
    explicit AuditPage(EngineerSession *session, QWidget *parent = nullptr);
    void refresh();

protected:
    void showEvent(QShowEvent *event) override;

private:
    EngineerSession *session_;
    QLabel *subtitle_ = nullptr;
    QTableWidget *table_ = nullptr;
};

}  // namespace imualign::ui
