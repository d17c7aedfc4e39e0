#include "imualign/db/postgres_store.h"

#include "imualign/db/sqlite_store.h"

#include "sqlite_impl.h"
#include "store_queries.h"

#include <QAtomicInteger>
#include <QDir>
#include <QFile>
#include <QHash>
#include <QSqlDriver>
#include <QSqlRecord>

#include <map>

static void initCentralMigrationResources() { Q_INIT_RESOURCE(db_migrations); }

namespace imualign::db {

using detail::isoUtc;

namespace {

QAtomicInteger<quint64> g_pg_counter;
constexpr qint64 kMigrationLock = 0x696d75616c69676e;  // "imualign"

// Never let the password reach a message, whatever a driver puts in one.
QString redact(QString message, const QString &password)
{
    if (password.size() >= 4)
        message.replace(password, QStringLiteral("***"));
    return message.trimmed();
}

QString errorText(const QSqlError &e)
{
    QString db = e.databaseText().trimmed();
    const QString driver = e.driverText().trimmed();
    if (db.isEmpty())
        return driver;
    db.replace(QLatin1Char('\n'), QLatin1Char(' '));
    return db;
}

QString quoteIdentifier(const QString &name)
{
    QString q = name;
    q.replace(QLatin1Char('"'), QStringLiteral("\"\""));
    return QLatin1Char('"') + q + QLatin1Char('"');
}

}  // namespace

QString centralMigrationSql(int version)
{
    initCentralMigrationResources();
    const QDir dir(QStringLiteral(":/imualign/db/postgres"));
    const QStringList matches =
        dir.entryList({QStringLiteral("%1_*.sql").arg(version, 4, 10, QLatin1Char('0'))}, QDir::Files);
    if (matches.size() != 1)
        return {};
    QFile f(dir.filePath(matches.front()));
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QString::fromUtf8(f.readAll());
}

QStringList centralMigrationStatements(int version)
{
    QStringList statements;
    QString statement;
    for (const QString &line : centralMigrationSql(version).split(QLatin1Char('\n'))) {
        const QString t = line.trimmed();
        const bool in_body = statement.count(QStringLiteral("$$")) % 2 == 1;
        if (!in_body && (t.startsWith(QLatin1String("--")) || t.isEmpty()))
            continue;
        statement += line + QLatin1Char('\n');
        if (t.endsWith(QLatin1Char(';')) && statement.count(QStringLiteral("$$")) % 2 == 0) {
            statements << statement;
            statement.clear();
        }
    }
    return statements;
}

struct PostgresStore::Impl {
    QString connection;
    QSqlDatabase db;
    QString password;
    std::map<QString, std::unique_ptr<QSqlQuery>> prepared;  // server-side prepared statements, by text

    [[noreturn]] void fail(const QString &what, const QSqlError &e) const
    {
        throw StoreError(redact(QStringLiteral("%1 (%2): %3").arg(what, db.databaseName(), errorText(e)), password));
    }
    // Prepares once per connection, then only executes.
    QSqlQuery &exec(const QString &what, const QString &sql, const QVariantList &values)
    {
        auto it = prepared.find(sql);
        if (it == prepared.end()) {
            if (prepared.size() > 64)
                prepared.clear();
            auto q = std::make_unique<QSqlQuery>(db);
            q->setForwardOnly(true);
            if (!q->prepare(sql))
                fail(what, q->lastError());
            it = prepared.emplace(sql, std::move(q)).first;
        }
        QSqlQuery &q = *it->second;
        for (int i = 0; i < values.size(); ++i)
            q.bindValue(i, detail::bindable(values[i]));
        if (!q.exec())
            fail(what, q.lastError());
        return q;
    }
    // Without values: a simple query (DDL cannot be prepared on PostgreSQL).
    QSqlQuery plain(const QString &what, const QString &sql, const QVariantList &values = {}) const
    {
        if (values.isEmpty()) {
            QSqlQuery q(db);
            q.setForwardOnly(true);
            if (!q.exec(sql))
                fail(what, q.lastError());
            return q;
        }
        try {
            return detail::run(db, what, sql, values);
        } catch (const StoreError &e) {
            throw StoreError(redact(QString::fromStdString(e.what()), password));
        }
    }
    void begin(const QString &what)
    {
        if (!db.transaction())
            fail(what + QStringLiteral(": begin"), db.lastError());
    }
    void commit(const QString &what)
    {
        if (!db.commit())
            fail(what + QStringLiteral(": commit"), db.lastError());
    }
};

namespace {

// RAII: rolls back unless committed.
class PgTransaction {
public:
    PgTransaction(PostgresStore::Impl &impl, const QString &what) : impl_(impl), what_(what) { impl_.begin(what_); }
    ~PgTransaction()
    {
        if (!done_)
            impl_.db.rollback();
    }
    void commit()
    {
        impl_.commit(what_);
        done_ = true;
    }

private:
    PostgresStore::Impl &impl_;
    QString what_;
    bool done_ = false;
};

QSqlDatabase connectTo(const CentralConfig &c, const QString &database, const QString &connection)
{
    QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), connection);
    if (!db.isValid())
        throw StoreError(QStringLiteral("the Qt PostgreSQL driver (QPSQL) is not available; install libqt6sql6-psql"));
    db.setHostName(c.host);
    db.setPort(c.port);
    db.setDatabaseName(database);
    db.setUserName(c.user);
    db.setPassword(c.password);
    db.setConnectOptions(c.connectOptions());
    db.open();
    return db;
}

void dropConnection(QSqlDatabase &db, const QString &connection)
{
    db.close();
    db = QSqlDatabase();
    QSqlDatabase::removeDatabase(connection);
}

QString connectError(const CentralConfig &c, const QSqlError &e)
{
    const QString text = errorText(e);
    QString hint;
    if (text.contains(QLatin1String("password authentication failed")) || text.contains(QLatin1String("no password supplied")) ||
        (text.contains(QLatin1String("role")) && text.contains(QLatin1String("does not exist"))))
        hint = QStringLiteral(" (wrong user or password)");
    else if (text.contains(QLatin1String("Connection refused")))
        hint = QStringLiteral(" (nothing listens there: server down or wrong host/port)");
    return redact(QStringLiteral("cannot connect to the central database %1: %2%3").arg(c.describe(), text, hint), c.password);
}

bool isMissingDatabase(const QSqlError &e) { return errorText(e).contains(QLatin1String("does not exist")) && errorText(e).contains(QLatin1String("database \"")); }

}  // namespace

PostgresStore::PostgresStore(const CentralConfig &config, bool read_only) : impl_(std::make_unique<Impl>()), config_(config)
{
    initCentralMigrationResources();
    impl_->password = config.password;
    impl_->connection = QStringLiteral("imualign-pg-%1").arg(g_pg_counter.fetchAndAddRelaxed(1));
    impl_->db = connectTo(config, config.database, impl_->connection);
    if (!impl_->db.isOpen()) {
        const QSqlError e = impl_->db.lastError();
        dropConnection(impl_->db, impl_->connection);
        if (!isMissingDatabase(e) || read_only || !config.create_database)
            throw StoreError(connectError(config, e));
        // Create the database through the maintenance database; a concurrent
        // station may win the race (duplicate_database), which is fine.
        const QString admin = impl_->connection + QStringLiteral("-admin");
        {
            QSqlDatabase m = connectTo(config, QStringLiteral("postgres"), admin);
            if (!m.isOpen()) {
                const QSqlError me = m.lastError();
                dropConnection(m, admin);
                throw StoreError(connectError(config, me));
            }
            QSqlQuery q(m);
            if (!q.exec(QStringLiteral("CREATE DATABASE %1").arg(quoteIdentifier(config.database))) &&
                q.lastError().nativeErrorCode() != QLatin1String("42P04")) {
                const QString text = errorText(q.lastError());
                q = QSqlQuery();
                dropConnection(m, admin);
                throw StoreError(redact(QStringLiteral("central database %1 does not exist and cannot be created: %2")
                                            .arg(config.describe(), text), config.password));
            }
            q = QSqlQuery();
            dropConnection(m, admin);
        }
        impl_->db = connectTo(config, config.database, impl_->connection);
        if (!impl_->db.isOpen()) {
            const QSqlError e2 = impl_->db.lastError();
            dropConnection(impl_->db, impl_->connection);
            throw StoreError(connectError(config, e2));
        }
    }
    try {
        // Notices ("already exists, skipping") are not for the station's log.
        impl_->plain(QStringLiteral("open"), QStringLiteral("SET client_min_messages TO warning"));
        if (read_only) {
            const int v = schemaVersion();
            if (v != kCentralSchemaVersion)
                throw StoreError(QStringLiteral("central database %1 has schema version %2, this build reads %3%4")
                                     .arg(config.describe()).arg(v).arg(kCentralSchemaVersion)
                                     .arg(v < kCentralSchemaVersion ? QStringLiteral(" (run imualign db sync once to create/migrate it)")
                                                                    : QStringLiteral(" (use a newer imualign)")));
            return;
        }
        const QString what = QStringLiteral("migrate the central schema");
        PgTransaction t(*impl_, what);
        // One station migrates; the others wait here and then find it done.
        impl_->plain(what, QStringLiteral("SELECT pg_advisory_xact_lock(%1)").arg(kMigrationLock));
        impl_->plain(what, QStringLiteral("CREATE TABLE IF NOT EXISTS schema_version (version INTEGER PRIMARY KEY, "
                                          "applied_utc TEXT NOT NULL, software TEXT NOT NULL)"));
        QSqlQuery vq = impl_->plain(what, QStringLiteral("SELECT COALESCE(MAX(version), 0) FROM schema_version"));
        const int version = vq.next() ? vq.value(0).toInt() : 0;
        vq.finish();
        if (version > kCentralSchemaVersion)
            throw StoreError(QStringLiteral("central database %1 has schema version %2, newer than this build's %3; "
                                            "use a newer imualign")
                                 .arg(config.describe()).arg(version).arg(kCentralSchemaVersion));
        for (int v = version + 1; v <= kCentralSchemaVersion; ++v) {
            const QStringList statements = centralMigrationStatements(v);
            if (statements.isEmpty())
                throw StoreError(QStringLiteral("central migration %1 is missing from this build").arg(v));
            for (const QString &s : statements)
                impl_->plain(QStringLiteral("central migration %1").arg(v), s);
            impl_->plain(what, QStringLiteral("INSERT INTO schema_version (version, applied_utc, software) VALUES (?, ?, ?)"),
                         {v, isoUtc(QDateTime::currentDateTimeUtc()), QStringLiteral("imualign")});
        }
        t.commit();
    } catch (...) {
        impl_->prepared.clear();
        dropConnection(impl_->db, impl_->connection);
        throw;
    }
}

PostgresStore::~PostgresStore()
{
    impl_->prepared.clear();
    dropConnection(impl_->db, impl_->connection);
}

int PostgresStore::schemaVersion() const
{
    QSqlQuery t = impl_->plain(QStringLiteral("read central schema version"),
                               QStringLiteral("SELECT to_regclass('schema_version') IS NOT NULL"));
    if (!t.next() || !t.value(0).toBool())
        return 0;
    t.finish();
    QSqlQuery q = impl_->plain(QStringLiteral("read central schema version"),
                               QStringLiteral("SELECT COALESCE(MAX(version), 0) FROM schema_version"));
    return q.next() ? q.value(0).toInt() : 0;
}

namespace {

struct Extra {
    QString column;
    QVariant value;
};

// INSERT INTO table (record columns but `drop`, then extras) VALUES (...), (...) suffix
void insertRows(PostgresStore::Impl &impl, const QString &what, const QString &table, const std::vector<QSqlRecord> &records,
                const QStringList &drop, const std::vector<Extra> &extras, const QString &suffix = {})
{
    if (records.empty())
        return;
    QStringList columns;
    std::vector<int> fields;
    const QSqlRecord &first = records.front();
    for (int i = 0; i < first.count(); ++i)
        if (!drop.contains(first.fieldName(i))) {
            columns << first.fieldName(i);
            fields.push_back(i);
        }
    for (const Extra &e : extras)
        columns << e.column;
    const QString row = QLatin1Char('(') + QStringList(columns.size(), QStringLiteral("?")).join(QStringLiteral(", ")) + QLatin1Char(')');
    QVariantList binds;
    for (const QSqlRecord &r : records) {
        // A NULL from SQLite reads as a null QString, which the driver would
        // send as '' (refused by numeric columns): send NULL.
        for (int i : fields)
            binds << (r.isNull(i) ? QVariant() : r.value(i));
        for (const Extra &e : extras)
            binds << e.value;
    }
    const QString sql = QStringLiteral("INSERT INTO %1 (%2) VALUES %3 %4")
                            .arg(table, columns.join(QStringLiteral(", ")),
                                 QStringList(int(records.size()), row).join(QStringLiteral(", ")), suffix);
    impl.exec(what, sql, binds);
}

}  // namespace

PostgresStore::Replicated PostgresStore::replicateRun(const RunPayload &p)
{
    const QString what = QStringLiteral("replicate run %1").arg(p.uuid);
    Impl &impl = *impl_;
    PgTransaction t(impl, what);
    const QString now = isoUtc(QDateTime::currentDateTimeUtc());
    insertRows(impl, what, QStringLiteral("stations"), {p.station}, {}, {}, QStringLiteral("ON CONFLICT DO NOTHING"));
    insertRows(impl, what, QStringLiteral("fixtures"), {p.fixture}, {}, {}, QStringLiteral("ON CONFLICT DO NOTHING"));
    insertRows(impl, what, QStringLiteral("units"), p.units, {}, {}, QStringLiteral("ON CONFLICT DO NOTHING"));
    insertRows(impl, what, QStringLiteral("runs"), {p.run}, {QStringLiteral("id")},
               {{QStringLiteral("origin"), p.origin}, {QStringLiteral("replicated_utc"), now}},
               QStringLiteral("ON CONFLICT (uuid) DO NOTHING"));
    QSqlQuery &ins = impl.exec(what, QStringLiteral("SELECT id, chain_hash, origin, xmin = pg_current_xact_id()::xid FROM runs WHERE uuid = ?"),
                               {p.uuid});
    if (!ins.next())
        throw StoreError(QStringLiteral("%1: the run row is missing after its insert").arg(what));
    const qint64 run_id = ins.value(0).toLongLong();
    const QString central_hash = ins.value(1).toString();
    const QString central_origin = ins.value(2).toString();
    const bool inserted_now = ins.value(3).toBool();
    ins.finish();
    if (!inserted_now) {
        if (central_hash != p.run.value(QStringLiteral("chain_hash")).toString() || central_origin != p.origin)
            throw ReplicationConflict(QStringLiteral("%1: the central database %2 holds a different run under this uuid "
                                                     "(origin %3, hash %4; this station: origin %5, hash %6)")
                                          .arg(what, config_.describe(), central_origin, central_hash.left(16), p.origin,
                                               p.run.value(QStringLiteral("chain_hash")).toString().left(16)));
        return Replicated::AlreadyPresent;  // rolled back: nothing new
    }
    const QStringList child_drop = {QStringLiteral("id"), QStringLiteral("run_id")};
    const std::vector<Extra> child_extra = {{QStringLiteral("run_id"), run_id}};
    insertRows(impl, what, QStringLiteral("run_units"), p.run_units, child_drop, child_extra);
    insertRows(impl, what, QStringLiteral("steps"), p.steps, child_drop, child_extra);
    insertRows(impl, what, QStringLiteral("results"), p.results, child_drop, child_extra);
    insertRows(impl, what, QStringLiteral("raw_data"), p.raw_data, child_drop, child_extra);
    insertRows(impl, what, QStringLiteral("unit_checks"), p.unit_checks, child_drop, child_extra);
    // The set points before the points that refer to them, the models before their coefficients.
    insertRows(impl, what, QStringLiteral("thermal_steps"), p.thermal_steps, child_drop, child_extra);
    insertRows(impl, what, QStringLiteral("thermal_points"), p.thermal_points, child_drop, child_extra);
    insertRows(impl, what, QStringLiteral("thermal_models"), p.thermal_models, child_drop, child_extra);
    insertRows(impl, what, QStringLiteral("thermal_fits"), p.thermal_fits, child_drop, child_extra);
    if (!p.events.empty()) {
        // origin_event_id from each row's own id: insertRows binds the same
        // extras for every row, so events go one statement per row set here.
        QStringList cols = {QStringLiteral("run_id"), QStringLiteral("time_utc"), QStringLiteral("kind"), QStringLiteral("actor"),
                            QStringLiteral("message"), QStringLiteral("origin"), QStringLiteral("origin_event_id")};
        QVariantList binds;
        for (const QSqlRecord &e : p.events)
            binds << run_id << e.value(QStringLiteral("time_utc")) << e.value(QStringLiteral("kind"))
                  << e.value(QStringLiteral("actor")) << e.value(QStringLiteral("message")) << p.origin
                  << e.value(QStringLiteral("id"));
        const QString row = QStringLiteral("(?, ?, ?, ?, ?, ?, ?)");
        impl.exec(what,
                  QStringLiteral("INSERT INTO events (%1) VALUES %2 ON CONFLICT (origin, origin_event_id) DO NOTHING")
                      .arg(cols.join(QStringLiteral(", ")), QStringList(int(p.events.size()), row).join(QStringLiteral(", "))),
                  binds);
    }
    impl.exec(what,
              QStringLiteral("INSERT INTO yield_daily (day, station_id, fixture_id, slot, tested, passed) "
                             "SELECT substr(r.started_utc, 1, 10), r.station_id, r.fixture_id, u.slot, 1, "
                             "CASE WHEN u.verdict = 'pass' THEN 1 ELSE 0 END "
                             "FROM run_units u JOIN runs r ON r.id = u.run_id WHERE u.run_id = ? AND u.verdict <> 'pending' "
                             "ORDER BY u.slot "
                             "ON CONFLICT (day, station_id, fixture_id, slot) DO UPDATE SET "
                             "tested = yield_daily.tested + excluded.tested, passed = yield_daily.passed + excluded.passed"),
              {run_id});
    t.commit();
    return Replicated::Inserted;
}

void PostgresStore::replicateEvents(const QString &origin, std::span<const EventPayload> events)
{
    if (events.empty())
        return;
    const QString what = QStringLiteral("replicate %1 event(s)").arg(events.size());
    PgTransaction t(*impl_, what);
    for (const EventPayload &e : events) {
        QVariant run_id(QMetaType(QMetaType::LongLong));
        if (!e.run_uuid.isEmpty()) {
            QSqlQuery &r = impl_->exec(what, QStringLiteral("SELECT id FROM runs WHERE uuid = ?"), {e.run_uuid});
            if (!r.next())
                throw StoreError(QStringLiteral("%1: event %2 belongs to run %3, which the central database does not hold")
                                     .arg(what, e.row.value(QStringLiteral("id")).toString(), e.run_uuid));
            run_id = r.value(0).toLongLong();
            r.finish();
        }
        impl_->exec(what,
                    QStringLiteral("INSERT INTO events (run_id, time_utc, kind, actor, message, origin, origin_event_id) "
                                   "VALUES (?, ?, ?, ?, ?, ?, ?) ON CONFLICT (origin, origin_event_id) DO NOTHING"),
                    {run_id, e.row.value(QStringLiteral("time_utc")), e.row.value(QStringLiteral("kind")),
                     e.row.value(QStringLiteral("actor")), e.row.value(QStringLiteral("message")), origin,
                     e.row.value(QStringLiteral("id"))});
    }
    t.commit();
}

namespace {
[[noreturn]] void refuseWrite(const CentralConfig &c)
{
    throw StoreError(QStringLiteral("the central database %1 is written only by replication (imualign db sync): a "
                                    "station writes its own SQLite store first")
                         .arg(c.describe()));
}
}  // namespace

QString PostgresStore::beginRun(const RunHeader &) { refuseWrite(config_); }
void PostgresStore::addStep(const QString &, const StepRecord &) { refuseWrite(config_); }
void PostgresStore::addSteps(const QString &, std::span<const StepRecord>) { refuseWrite(config_); }
void PostgresStore::addEvent(const QString &, const QString &, const QString &, const QString &) { refuseWrite(config_); }
void PostgresStore::finishRun(const QString &, const RunOutcome &) { refuseWrite(config_); }

std::vector<HistoryRow> PostgresStore::unitHistory(const QString &serial) const { return detail::unitHistory(impl_->db, serial); }
std::optional<UnitAlignment> PostgresStore::latestPassingAlignment(const QString &serial) const
{
    return detail::latestPassingAlignment(impl_->db, serial, detail::Dialect::Postgres);
}
std::vector<YieldRow> PostgresStore::yield(const StatsFilter &f, YieldGroup g) const { return detail::yield(impl_->db, f, g); }
std::vector<Distribution> PostgresStore::distributions(const StatsFilter &f) const { return detail::distributions(impl_->db, f); }
std::vector<Distribution> PostgresStore::thermalDistributions(const StatsFilter &f) const
{
    return detail::thermalDistributions(impl_->db, f);
}
std::pair<qint64, qint64> PostgresStore::retests(const StatsFilter &f) const { return detail::retests(impl_->db, f); }

qint64 PostgresStore::runCount() const
{
    QSqlQuery q = impl_->plain(QStringLiteral("count runs"), QStringLiteral("SELECT COUNT(*) FROM runs"));
    return q.next() ? q.value(0).toLongLong() : 0;
}

qint64 PostgresStore::eventCount() const
{
    QSqlQuery q = impl_->plain(QStringLiteral("count events"), QStringLiteral("SELECT COUNT(*) FROM events"));
    return q.next() ? q.value(0).toLongLong() : 0;
}

CheckReport PostgresStore::check() const
{
    const QString what = QStringLiteral("check central");
    CheckReport c;
    c.integrity_ok = true;  // page integrity is the server's (checksums, WAL); checked here: content
    c.integrity_message = QStringLiteral("PostgreSQL %1").arg(config_.describe());
    static const QStringList kTriggers = {
        "runs_immutable_update", "runs_no_delete", "run_units_immutable_update", "run_units_no_delete",
        "run_units_insert_running", "steps_no_update", "steps_no_delete", "steps_insert_running", "results_no_update",
        "results_no_delete", "results_insert_running", "raw_data_no_update", "raw_data_no_delete",
        "raw_data_insert_running", "unit_checks_no_update", "unit_checks_no_delete", "unit_checks_insert_running",
        "thermal_steps_no_update", "thermal_steps_no_delete", "thermal_steps_insert_running", "thermal_points_no_update",
        "thermal_points_no_delete", "thermal_points_insert_running", "thermal_models_no_update", "thermal_models_no_delete",
        "thermal_models_insert_running", "thermal_fits_no_update", "thermal_fits_no_delete", "thermal_fits_insert_running",
        "events_no_update", "events_no_delete"};
    QSqlQuery tr = impl_->plain(what, QStringLiteral("SELECT tgname FROM pg_trigger WHERE NOT tgisinternal AND tgenabled <> 'D'"));
    QStringList present;
    while (tr.next())
        present << tr.value(0).toString();
    tr.finish();
    for (const QString &t : kTriggers)
        if (!present.contains(t))
            c.problems << QStringLiteral("trigger %1 is missing or disabled: the immutability guard was removed").arg(t);

    // Each station database's chain: contiguous from 1, each hash recomputed
    // from the central rows (so the copy is exactly what the station sealed).
    QSqlQuery runs = impl_->plain(what, QStringLiteral("SELECT id, uuid, origin, chain_seq, chain_hash FROM runs ORDER BY origin, chain_seq"));
    struct Row {
        qint64 id;
        QString uuid, origin;
        qint64 seq;
        QString hash;
    };
    std::vector<Row> rows;
    while (runs.next())
        rows.push_back({runs.value(0).toLongLong(), runs.value(1).toString(), runs.value(2).toString(),
                        runs.value(3).toLongLong(), runs.value(4).toString()});
    runs.finish();
    QString origin, previous;
    qint64 expected = 1;
    const QStringList central_only = {QStringLiteral("origin"), QStringLiteral("replicated_utc")};
    for (const Row &r : rows) {
        if (r.origin != origin) {
            origin = r.origin;
            previous = detail::kChainGenesis;
            expected = 1;
        }
        ++c.finished_runs;
        if (r.seq != expected) {
            ++c.chain_breaks;
            c.problems << QStringLiteral("run %1 (origin %2): chain position %3, expected %4 (a run of that station is missing)")
                              .arg(r.uuid, r.origin).arg(r.seq).arg(expected);
        }
        const QString recomputed = detail::chainHash(previous, detail::canonicalRunText(impl_->db, r.id, {}, central_only));
        if (recomputed != r.hash) {
            ++c.chain_breaks;
            c.problems << QStringLiteral("run %1 (origin %2, chain %3): its central rows do not hash to the station's chain hash")
                              .arg(r.uuid, r.origin).arg(r.seq);
        }
        previous = r.hash;
        expected = r.seq + 1;
    }
    QSqlQuery ya = impl_->plain(
        what, QStringLiteral("SELECT COUNT(*) FROM (SELECT substr(r.started_utc, 1, 10) AS day, r.station_id, r.fixture_id, u.slot, "
                             "COUNT(*) AS tested, SUM(CASE WHEN u.verdict = 'pass' THEN 1 ELSE 0 END) AS passed "
                             "FROM run_units u JOIN runs r ON r.id = u.run_id WHERE u.verdict <> 'pending' "
                             "GROUP BY 1, 2, 3, 4) t FULL OUTER JOIN yield_daily y ON y.day = t.day AND "
                             "y.station_id = t.station_id AND y.fixture_id = t.fixture_id AND y.slot = t.slot "
                             "WHERE y.tested IS DISTINCT FROM t.tested OR y.passed IS DISTINCT FROM t.passed"));
    if (ya.next() && ya.value(0).toLongLong() > 0)
        c.problems << QStringLiteral("the daily yield table disagrees with the run verdicts in %1 group(s)").arg(ya.value(0).toLongLong());
    if (c.problems.size() > 50) {
        const qsizetype more = c.problems.size() - 50;
        c.problems = c.problems.mid(0, 50);
        c.problems << QStringLiteral("... and %1 more").arg(more);
    }
    return c;
}

}  // namespace imualign::db
