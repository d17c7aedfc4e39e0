#include "imualign/ui/engineer_session.h"

#include "imualign/db/results_store.h"

namespace imualign::ui {

EngineerSession::EngineerSession(QString db_path, QObject *parent) : QObject(parent), db_path_(std::move(db_path))
{
    locked_until_ = QDeadlineTimer(0);
}

EngineerSession::Attempt EngineerSession::signIn(const QString &name, const QString &password)
{
    Attempt a;
    if (failures_ >= kMaxFailures && !locked_until_.hasExpired()) {
        a.result = Attempt::LockedOut;
        a.message = tr("Too many wrong passwords: sign-in is locked for %1 s more.")
                        .arg((locked_until_.remainingTime() + 999) / 1000);
        return a;
    }
    if (failures_ >= kMaxFailures)
        failures_ = 0;  // the lockout is over: a fresh count
    if (name.trimmed().isEmpty()) {
        a.message = tr("Enter your user name.");
        a.failures_left = kMaxFailures - failures_;
        return a;
    }
    try {
        db::StationAudit audit(db_path_);
        if (audit.users().empty()) {
            // Nobody to check against: say how to provision, count nothing.
            a.result = Attempt::Failed;
            a.message = tr("No engineer is set up on this station. Add one with: imualign db user add NAME --role engineer --db %1")
                            .arg(db_path_);
            return a;
        }
        const db::StationAudit::SignInResult r = audit.signIn(name, password);
        emit auditChanged();
        if (r.ok && r.role == db::kRoleEngineer) {
            failures_ = 0;
            engineer_ = r.name;
            a.result = Attempt::Ok;
            emit changed();
            return a;
        }
        ++failures_;
        a.failures_left = kMaxFailures - failures_;
        if (failures_ >= kMaxFailures) {
            locked_until_ = QDeadlineTimer(kLockout);
            audit.log(db::audit::kSignInRefused, QStringLiteral("station"),
                      QStringLiteral("sign-in locked for %1 s after %2 refused attempts").arg(kLockout.count()).arg(kMaxFailures));
            emit auditChanged();
            a.result = Attempt::LockedOut;
            a.message = tr("Wrong user name or password. Sign-in is locked for %1 s.").arg(kLockout.count());
        } else {
            a.message = tr("Wrong user name or password (%n attempt(s) left before a %1 s lockout).", nullptr, a.failures_left)
                            .arg(kLockout.count());
        }
    } catch (const std::exception &e) {
        a.result = Attempt::Failed;
        a.message = tr("Cannot check the password: %1").arg(QString::fromUtf8(e.what()));
    }
    return a;
}

void EngineerSession::signOut()
{
    if (engineer_.isEmpty())
        return;
    const QString who = engineer_;
    engineer_.clear();
    try {
        db::StationAudit(db_path_).log(db::audit::kSignOut, who, QStringLiteral("signed out"));
        emit auditChanged();
    } catch (const std::exception &) {
        // Signing out never fails: the window goes back to the operator either way.
    }
    emit changed();
}

QString EngineerSession::recordChange(const QString &kind, const QString &message, const std::function<void()> &apply)
{
    if (!signedIn())
        return tr("Sign in as an engineer first.");
    try {
        db::StationAudit(db_path_).recordChange(kind, engineer_, message, apply);
    } catch (const std::exception &e) {
        return QString::fromUtf8(e.what());
    }
    emit auditChanged();
    return {};
}

std::vector<db::AuditEntry> EngineerSession::recentAudit(int limit, QString *error) const
{
    try {
        return db::StationAudit(db_path_).recent(limit);
    } catch (const std::exception &e) {
        if (error)
            *error = QString::fromUtf8(e.what());
        return {};
    }
}

}  // namespace imualign::ui
