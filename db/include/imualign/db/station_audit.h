#pragma once
// The station's users and its audit log, in the station's SQLite file.
//
// Users (schema 3, table `users`): name, role (today only "engineer"), the
// PBKDF2-HMAC-SHA256 hash of the password with its salt and iteration count,
// creation and password-change times. They stay on the station: the
// replicator copies runs and events, never this table.
//
// Audit events are rows of the append-only `events` table without a run
// (station-level events, which the replicator sends to the central database):
// who (actor), what (kind), and the message (old -> new for a change). A
// change that has a transaction of its own is logged inside it: the user
// rows here, and recordChange() for a change made elsewhere (a file) whose
// failure must leave no event behind.
//
// Opens its own connection (busy timeout, synchronous=FULL), like Outbox; a
// missing or older file is created / migrated through SqliteStore first.
// Not thread-safe: one object per thread.

#include "imualign/db/passwords.h"

#include <QDateTime>
#include <QString>
#include <QStringList>

#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

namespace imualign::db {

// Bad input from a person (a name that breaks the pattern or exists already,
// an unknown user, a password too short): the message names the value.
class UserInputError : public std::runtime_error {
public:
    explicit UserInputError(const QString &message) : std::runtime_error(message.toStdString()) {}
};

inline const QString kRoleEngineer = QStringLiteral("engineer");
// User names: a letter, then letters, digits, '.', '_', '-'; at most 64.
inline const QString kUserNamePattern = QStringLiteral("[A-Za-z][A-Za-z0-9._-]{0,63}");

// The kinds of audit event (events.kind), as stored.
namespace audit {
inline const QString kSignIn = QStringLiteral("sign-in");
inline const QString kSignInRefused = QStringLiteral("sign-in-refused");
inline const QString kSignOut = QStringLiteral("sign-out");
inline const QString kUserAdd = QStringLiteral("user-add");
inline const QString kUserPassword = QStringLiteral("user-passwd");
inline const QString kStationSettings = QStringLiteral("station-settings");
inline const QString kRunProfile = QStringLiteral("run-profile");
QStringList kinds();
}  // namespace audit

struct UserRecord {
    QString name;
    QString role;
    QString algorithm;
    PasswordHash password;
    QDateTime created_utc;
    QDateTime password_changed_utc;
};

struct AuditEntry {
    qint64 id = 0;
    QDateTime time_utc;
    QString kind;
    QString actor;
    QString message;
};

class StationAudit {
public:
    enum class Open { CreateOrMigrate, ExistingReadOnly };
    // Throws StoreError (missing file for ExistingReadOnly, not SQLite, newer schema ...).
    explicit StationAudit(const QString &sqlite_path, Open mode = Open::CreateOrMigrate);
    ~StationAudit();
    StationAudit(const StationAudit &) = delete;
    StationAudit &operator=(const StationAudit &) = delete;

    QString path() const { return path_; }

    // Adds a user and logs user-add (actor: who provisioned it) in one
    // transaction. Throws UserInputError for a bad or taken name, an unknown
    // role or an unusable password; StoreError for the database.
    void addUser(const QString &name, const QString &role, const QString &password, const QString &actor);
    // Replaces the password (new salt) and logs user-passwd, in one transaction.
    void setPassword(const QString &name, const QString &password, const QString &actor);
    // Names compare case-insensitively ("Alice" is "alice").
    std::optional<UserRecord> user(const QString &name) const;
    std::vector<UserRecord> users() const;

    struct SignInResult {
        bool ok = false;
        QString name;   // as stored, when ok
        QString role;
    };
    // Verifies the password and logs sign-in or sign-in-refused. A refused
    // name that is no user is logged by its length only (it may be a
    // password typed into the wrong field, and events replicate).
    SignInResult signIn(const QString &name, const QString &password);

    // One audit event, in its own transaction.
    void log(const QString &kind, const QString &actor, const QString &message);
    // Logs the event and runs apply() inside one write transaction: apply()
    // throwing rolls the event back (and is rethrown); the commit failing
    // throws StoreError after apply() ran (the caller undoes its change).
    void recordChange(const QString &kind, const QString &actor, const QString &message, const std::function<void()> &apply);
    // The newest audit events (kinds in audit::kinds()), newest first.
    std::vector<AuditEntry> recent(int limit = 200) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    QString path_;
};

}  // namespace imualign::db
