#include "imualign/db/station_audit.h"

#include "imualign/db/sqlite_store.h"

#include "side_connection.h"
#include "sqlite_impl.h"

#include <QFileInfo>
#include <QRegularExpression>

namespace imualign::db {

using detail::fromIsoUtc;
using detail::isoUtc;
using detail::run;
using detail::Transaction;

namespace audit {
QStringList kinds() { return {kSignIn, kSignInRefused, kSignOut, kUserAdd, kUserPassword, kStationSettings, kRunProfile}; }
}  // namespace audit

namespace {
constexpr int kMaxMessageChars = 65536;

void insertEvent(const QSqlDatabase &db, const QString &kind, const QString &actor, const QString &message)
{
    if (actor.trimmed().isEmpty() || actor.size() > 256)
        throw StoreError(QStringLiteral("audit event %1: the actor must be 1..256 characters").arg(kind));
    run(db, QStringLiteral("log %1").arg(kind),
        QStringLiteral("INSERT INTO events (run_id, time_utc, kind, actor, message) VALUES (NULL, ?, ?, ?, ?)"),
        {isoUtc(QDateTime::currentDateTimeUtc()), kind, actor, message.left(kMaxMessageChars)});
}

UserRecord userFrom(const QSqlQuery &q)
{
    UserRecord u;
    u.name = q.value(0).toString();
    u.role = q.value(1).toString();
    u.algorithm = q.value(2).toString();
    u.password.iterations = q.value(3).toInt();
    u.password.salt = q.value(4).toByteArray();
    u.password.hash = q.value(5).toByteArray();
    u.created_utc = fromIsoUtc(q.value(6).toString());
    u.password_changed_utc = fromIsoUtc(q.value(7).toString());
    return u;
}

const QString kUserColumns =
    QStringLiteral("name, role, algorithm, iterations, salt, hash, created_utc, password_changed_utc");

void checkPassword(const QString &password)
{
    if (const QString why = passwordProblem(password); !why.isEmpty())
        throw UserInputError(why);
}
}  // namespace

struct StationAudit::Impl {
    std::unique_ptr<SideConnection> side;
};

StationAudit::StationAudit(const QString &sqlite_path, Open mode) : impl_(std::make_unique<Impl>()), path_(sqlite_path)
{
    const bool read_only = mode == Open::ExistingReadOnly;
    if (sqlite_path.isEmpty())
        throw StoreError(QStringLiteral("no database path given"));
    if (read_only && !QFileInfo::exists(sqlite_path))
        throw StoreError(QStringLiteral("database '%1' does not exist").arg(sqlite_path));
    if (!read_only && (!QFileInfo::exists(sqlite_path) || QFileInfo(sqlite_path).size() == 0)) {
        SqliteStore create({sqlite_path});  // creates the file at the current schema
    }
    impl_->side = std::make_unique<SideConnection>(sqlite_path, read_only, QStringLiteral("imualign-audit"), QStringLiteral("audit log"));
}

StationAudit::~StationAudit() = default;

void StationAudit::addUser(const QString &name, const QString &role, const QString &password, const QString &actor)
{
    if (!QRegularExpression(QRegularExpression::anchoredPattern(kUserNamePattern)).match(name).hasMatch())
        throw UserInputError(QStringLiteral("user name '%1' is not allowed (a letter, then letters, digits, '.', '_' or '-'; at most 64)")
                                 .arg(name.left(80)));
    if (role != kRoleEngineer)
        throw UserInputError(QStringLiteral("role '%1' is unknown (roles: %2)").arg(role.left(80), kRoleEngineer));
    checkPassword(password);
    const PasswordHash h = hashPassword(password);
    const QString what = QStringLiteral("add user %1").arg(name);
    Transaction t(impl_->side->db(), what);
    if (user(name))
        throw UserInputError(QStringLiteral("user '%1' exists already in %2 (imualign db user passwd changes the password)")
                                 .arg(name, path_));
    const QString now = isoUtc(QDateTime::currentDateTimeUtc());
    run(impl_->side->db(), what,
        QStringLiteral("INSERT INTO users (%1) VALUES (?, ?, ?, ?, ?, ?, ?, ?)").arg(kUserColumns),
        {name, role, kPasswordAlgorithm, h.iterations, h.salt, h.hash, now, now});
    insertEvent(impl_->side->db(), audit::kUserAdd, actor, QStringLiteral("user '%1' added with role %2").arg(name, role));
    t.commit();
}

void StationAudit::setPassword(const QString &name, const QString &password, const QString &actor)
{
    checkPassword(password);
    const PasswordHash h = hashPassword(password);
    const QString what = QStringLiteral("change the password of %1").arg(name);
    Transaction t(impl_->side->db(), what);
    const auto u = user(name);
    if (!u)
        throw UserInputError(QStringLiteral("no user '%1' in %2 (imualign db user add creates one)").arg(name.left(80), path_));
    run(impl_->side->db(), what,
        QStringLiteral("UPDATE users SET algorithm = ?, iterations = ?, salt = ?, hash = ?, password_changed_utc = ? WHERE name = ?"),
        {kPasswordAlgorithm, h.iterations, h.salt, h.hash, isoUtc(QDateTime::currentDateTimeUtc()), u->name});
    insertEvent(impl_->side->db(), audit::kUserPassword, actor, QStringLiteral("password of user '%1' changed").arg(u->name));
    t.commit();
}

std::optional<UserRecord> StationAudit::user(const QString &name) const
{
    QSqlQuery q = run(impl_->side->db(), QStringLiteral("read user"),
                      QStringLiteral("SELECT %1 FROM users WHERE name = ? COLLATE NOCASE").arg(kUserColumns), {name});
    if (!q.next())
        return std::nullopt;
    return userFrom(q);
}

std::vector<UserRecord> StationAudit::users() const
{
    QSqlQuery q = run(impl_->side->db(), QStringLiteral("list users"),
                      QStringLiteral("SELECT %1 FROM users ORDER BY name COLLATE NOCASE").arg(kUserColumns));
    std::vector<UserRecord> out;
    while (q.next())
        out.push_back(userFrom(q));
    return out;
}

StationAudit::SignInResult StationAudit::signIn(const QString &name, const QString &password)
{
    SignInResult r;
    const auto u = user(name.trimmed());
    // An unknown name costs a hash too, so the answer's time does not tell
    // whether the name exists.
    const PasswordHash stored = u ? u->password : PasswordHash{QByteArray(kSaltBytes, '\0'), kPasswordIterations, QByteArray(kHashBytes, '\0')};
    const bool ok = verifyPassword(password, stored) && u.has_value();
    if (ok && u->algorithm == kPasswordAlgorithm) {
        r.ok = true;
        r.name = u->name;
        r.role = u->role;
        log(audit::kSignIn, u->name, QStringLiteral("signed in as %1").arg(u->role));
    } else if (u) {
        log(audit::kSignInRefused, u->name, QStringLiteral("sign-in refused: wrong password"));
    } else {
        log(audit::kSignInRefused, QStringLiteral("unknown"),
            QStringLiteral("sign-in refused: no such user (a name of %1 characters)").arg(name.trimmed().size()));
    }
    return r;
}

void StationAudit::log(const QString &kind, const QString &actor, const QString &message)
{
    Transaction t(impl_->side->db(), QStringLiteral("log %1").arg(kind));
    insertEvent(impl_->side->db(), kind, actor, message);
    t.commit();
}

void StationAudit::recordChange(const QString &kind, const QString &actor, const QString &message, const std::function<void()> &apply)
{
    Transaction t(impl_->side->db(), QStringLiteral("log %1").arg(kind));
    insertEvent(impl_->side->db(), kind, actor, message);
    apply();  // throwing: the transaction rolls back on the way out
    t.commit();
}

std::vector<AuditEntry> StationAudit::recent(int limit) const
{
    const QStringList kinds = audit::kinds();
    QString marks;
    QVariantList binds;
    for (const QString &k : kinds) {
        marks += marks.isEmpty() ? QStringLiteral("?") : QStringLiteral(", ?");
        binds << k;
    }
    binds << limit;
    QSqlQuery q = run(impl_->side->db(), QStringLiteral("read audit log"),
                      QStringLiteral("SELECT id, time_utc, kind, actor, message FROM events WHERE run_id IS NULL AND kind IN (%1) "
                                     "ORDER BY id DESC LIMIT ?").arg(marks),
                      binds);
    std::vector<AuditEntry> out;
    while (q.next())
        out.push_back({q.value(0).toLongLong(), fromIsoUtc(q.value(1).toString()), q.value(2).toString(),
                       q.value(3).toString(), q.value(4).toString()});
    return out;
}

}  // namespace imualign::db
