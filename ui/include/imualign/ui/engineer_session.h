#pragma once
// Who is signed in at the station's window: nobody (the operator) or an
// engineer, checked against the users of the station's database
// (db::StationAudit). Every sign-in, refusal and sign-out goes to the audit
// log; so does every change an engineering page makes, through
// recordChange(), with the engineer as the actor. After kMaxFailures refused
// attempts in a row, sign-in is refused for kLockout without checking (no
// sleeping: the time is compared at the next attempt). No widgets here.

#include "imualign/db/station_audit.h"

#include <QDeadlineTimer>
#include <QObject>
#include <QString>

#include <chrono>
#include <functional>

namespace imualign::ui {

class EngineerSession : public QObject {
    Q_OBJECT
public:
    static constexpr int kMaxFailures = 5;
    static constexpr std::chrono::seconds kLockout{60};

    // db_path: the station's results database (created when missing).
    explicit EngineerSession(QString db_path, QObject *parent = nullptr);

    QString databasePath() const { return db_path_; }
    bool signedIn() const { return !engineer_.isEmpty(); }
    QString engineer() const { return engineer_; }

    struct Attempt {
        enum Result { Ok, Refused, LockedOut, Failed } result = Refused;
        QString message;         // for the person, empty when Ok
        int failures_left = 0;   // attempts before the lockout (Refused)
    };
    // Checks the password (about a third of a second: PBKDF2), logs the outcome.
    Attempt signIn(const QString &name, const QString &password);
    void signOut();

    // Logs `kind` with the engineer as the actor and runs apply() in the same
    // database transaction (db::StationAudit::recordChange). Returns the error
    // for a person (apply() threw, the database failed), empty when done.
    QString recordChange(const QString &kind, const QString &message, const std::function<void()> &apply);

    // The newest audit entries; empty with `error` set when the database cannot be read.
    std::vector<db::AuditEntry> recentAudit(int limit, QString *error) const;

signals:
    void changed();        // signed in or out
    void auditChanged();   // something was logged

private:
    QString db_path_;
    QString engineer_;
    int failures_ = 0;
    QDeadlineTimer locked_until_;
};

}  // namespace imualign::ui
