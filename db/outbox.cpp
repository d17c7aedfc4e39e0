#include "imualign/db/outbox.h"

#include "imualign/db/sqlite_store.h"

#include "side_connection.h"
#include "sqlite_impl.h"

#include <QFileInfo>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QSqlRecord>

namespace imualign::db {

using detail::fromIsoUtc;
using detail::isoUtc;
using detail::run;

namespace {

// Every row of `sql` as records.
std::vector<QSqlRecord> rows(const QSqlDatabase &db, const QString &what, const QString &sql, const QVariantList &binds)
{
    QSqlQuery q = run(db, what, sql, binds);
    std::vector<QSqlRecord> out;
    while (q.next())
        out.push_back(q.record());
    return out;
}

QSqlRecord oneRow(const QSqlDatabase &db, const QString &what, const QString &sql, const QVariantList &binds)
{
    auto r = rows(db, what, sql, binds);
    if (r.size() != 1)
        throw StoreError(QStringLiteral("%1 (%2): expected one row, found %3").arg(what, db.databaseName()).arg(r.size()));
    return r.front();
}

// Reads in one snapshot: BEGIN ... COMMIT around the reads (WAL readers never block the writer).
class ReadSnapshot {
public:
    explicit ReadSnapshot(QSqlDatabase &db) : db_(db) { ok_ = db_.transaction(); }
    ~ReadSnapshot()
    {
        if (ok_)
            db_.commit();
    }

private:
    QSqlDatabase &db_;
    bool ok_ = false;
};
}  // namespace

struct Outbox::Impl {
    std::unique_ptr<SideConnection> side;
    QString origin;
};

Outbox::Outbox(const QString &sqlite_path, bool read_only) : impl_(std::make_unique<Impl>()), path_(sqlite_path)
{
    if (!QFileInfo::exists(sqlite_path))
        throw StoreError(QStringLiteral("database '%1' does not exist").arg(sqlite_path));
    impl_->side = std::make_unique<SideConnection>(sqlite_path, read_only, QStringLiteral("imualign-outbox"), QStringLiteral("outbox"));
    QSqlQuery o = run(impl_->side->db(), QStringLiteral("read origin"), QStringLiteral("SELECT value FROM replication WHERE key = 'origin'"));
    if (!o.next())
        throw StoreError(QStringLiteral("database '%1' has no replication origin").arg(sqlite_path));
    impl_->origin = o.value(0).toString();
}

Outbox::~Outbox() = default;

QString Outbox::origin() const { return impl_->origin; }

OutboxBacklog Outbox::backlog() const
{
    const QString what = QStringLiteral("outbox backlog");
    OutboxBacklog b;
    ReadSnapshot snap(impl_->side->db());
    QSqlQuery q = run(impl_->side->db(), what,
                      QStringLiteral("SELECT COUNT(*) FILTER (WHERE sent_utc IS NULL), COUNT(*) FILTER (WHERE sent_utc IS NOT NULL), "
                                     "MIN(queued_utc) FILTER (WHERE sent_utc IS NULL), "
                                     "COALESCE(SUM(attempts) FILTER (WHERE sent_utc IS NULL), 0) FROM outbox"));
    if (q.next()) {
        b.pending = q.value(0).toLongLong();
        b.sent = q.value(1).toLongLong();
        if (!q.value(2).isNull())
            b.oldest_pending_utc = fromIsoUtc(q.value(2).toString());
        b.failed_attempts = q.value(3).toLongLong();
    }
    q.finish();
    QSqlQuery f = run(impl_->side->db(), what,
                      QStringLiteral("SELECT last_attempt_utc, last_error FROM outbox WHERE sent_utc IS NULL AND "
                                     "last_attempt_utc IS NOT NULL ORDER BY last_attempt_utc DESC LIMIT 1"));
    if (f.next()) {
        b.last_attempt_utc = fromIsoUtc(f.value(0).toString());
        b.last_error = f.value(1).toString();
    }
    f.finish();
    QSqlQuery e = run(impl_->side->db(), what,
                      QStringLiteral("SELECT COUNT(*) FROM events WHERE id > (SELECT CAST(value AS INTEGER) FROM replication "
                                     "WHERE key = 'events_sent_through')"));
    if (e.next())
        b.pending_events = e.value(0).toLongLong();
    return b;
}

std::optional<RunPayload> Outbox::nextPending() const
{
    const QString what = QStringLiteral("read the next run to send");
    QSqlDatabase &db = impl_->side->db();
    ReadSnapshot snap(db);
    QSqlQuery q = run(db, what,
                      QStringLiteral("SELECT o.run_id FROM outbox o JOIN runs r ON r.id = o.run_id WHERE o.sent_utc IS NULL "
                                     "ORDER BY r.chain_seq LIMIT 1"));
    if (!q.next())
        return std::nullopt;
    RunPayload p;
    p.origin = impl_->origin;
    p.local_run_id = q.value(0).toLongLong();
    q.finish();
    const QVariantList id = {p.local_run_id};
    p.run = oneRow(db, what, QStringLiteral("SELECT * FROM runs WHERE id = ?"), id);
    p.uuid = p.run.value(QStringLiteral("uuid")).toString();
    p.station = oneRow(db, what, QStringLiteral("SELECT * FROM stations WHERE id = ?"), {p.run.value(QStringLiteral("station_id"))});
    p.fixture = oneRow(db, what, QStringLiteral("SELECT * FROM fixtures WHERE id = ?"), {p.run.value(QStringLiteral("fixture_id"))});
    p.units = rows(db, what,
                   QStringLiteral("SELECT * FROM units WHERE serial IN (SELECT serial FROM run_units WHERE run_id = ?) ORDER BY serial"), id);
    p.run_units = rows(db, what, QStringLiteral("SELECT * FROM run_units WHERE run_id = ? ORDER BY slot"), id);
    p.steps = rows(db, what, QStringLiteral("SELECT * FROM steps WHERE run_id = ? ORDER BY slot, seq"), id);
    p.results = rows(db, what, QStringLiteral("SELECT * FROM results WHERE run_id = ? ORDER BY slot"), id);
    p.raw_data = rows(db, what, QStringLiteral("SELECT * FROM raw_data WHERE run_id = ? ORDER BY slot, path"), id);
    p.unit_checks = rows(db, what, QStringLiteral("SELECT * FROM unit_checks WHERE run_id = ? ORDER BY slot, seq"), id);
    p.thermal_steps = rows(db, what, QStringLiteral("SELECT * FROM thermal_steps WHERE run_id = ? ORDER BY step_index"), id);
    p.thermal_points = rows(db, what, QStringLiteral("SELECT * FROM thermal_points WHERE run_id = ? ORDER BY slot, step_index"), id);
    p.thermal_models = rows(db, what, QStringLiteral("SELECT * FROM thermal_models WHERE run_id = ? ORDER BY slot"), id);
    p.thermal_fits = rows(db, what, QStringLiteral("SELECT * FROM thermal_fits WHERE run_id = ? ORDER BY slot, quantity"), id);
    p.events = rows(db, what, QStringLiteral("SELECT * FROM events WHERE run_id = ? ORDER BY id"), id);
    return p;
}

void Outbox::markSent(qint64 local_run_id, qint64 events_through)
{
    run(impl_->side->db(), QStringLiteral("mark run sent"),
        QStringLiteral("UPDATE outbox SET sent_utc = ?, events_sent_through = ? WHERE run_id = ? AND sent_utc IS NULL"),
        {isoUtc(QDateTime::currentDateTimeUtc()), events_through, local_run_id});
}

void Outbox::markFailed(qint64 local_run_id, const QString &error)
{
    run(impl_->side->db(), QStringLiteral("record a failed send"),
        QStringLiteral("UPDATE outbox SET attempts = attempts + 1, last_attempt_utc = ?, last_error = ? "
                       "WHERE run_id = ? AND sent_utc IS NULL"),
        {isoUtc(QDateTime::currentDateTimeUtc()), error.left(4000), local_run_id});
}

Outbox::PendingEvents Outbox::pendingEvents(int limit) const
{
    QSqlQuery q = run(impl_->side->db(), QStringLiteral("read events to send"),
                      QStringLiteral("SELECT e.*, r.uuid AS imualign_run_uuid, "
                                     "(e.run_id IS NULL OR o.sent_utc IS NOT NULL) AS imualign_sendable, "
                                     "(e.run_id IS NOT NULL AND o.events_sent_through >= e.id) AS imualign_sent_with_run "
                                     "FROM events e LEFT JOIN runs r ON r.id = e.run_id LEFT JOIN outbox o ON o.run_id = e.run_id "
                                     "WHERE e.id > (SELECT CAST(value AS INTEGER) FROM replication WHERE key = 'events_sent_through') "
                                     "ORDER BY e.id LIMIT ?"),
                      {limit});
    PendingEvents out;
    while (q.next()) {
        QSqlRecord rec = q.record();
        if (!rec.value(QStringLiteral("imualign_sendable")).toBool())
            break;  // its run is still running or unsent: later events wait for it
        out.through = rec.value(QStringLiteral("id")).toLongLong();
        if (rec.value(QStringLiteral("imualign_sent_with_run")).toBool())
            continue;
        EventPayload e;
        e.run_uuid = rec.value(QStringLiteral("imualign_run_uuid")).toString();
        for (const char *extra : {"imualign_sendable", "imualign_run_uuid", "imualign_sent_with_run"})
            rec.remove(rec.indexOf(QLatin1String(extra)));
        e.row = rec;
        out.events.push_back(e);
    }
    return out;
}

void Outbox::markEventsSentThrough(qint64 event_id)
{
    run(impl_->side->db(), QStringLiteral("mark events sent"),
        QStringLiteral("UPDATE replication SET value = CAST(? AS TEXT) WHERE key = 'events_sent_through' AND "
                       "CAST(value AS INTEGER) < ?"),
        {event_id, event_id});
}

}  // namespace imualign::db
