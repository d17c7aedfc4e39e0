#pragma once
// The central-database tests' plumbing: the throwaway server scripts/test
// started (IMUALIGN_TEST_PG_*), a fresh database per test, and the oracle
// "the central database holds exactly the stations' finished runs, each
// once and whole".

#include "imualign/db/central_config.h"
#include "imualign/db/postgres_store.h"

#include <QAtomicInteger>
#include <QMap>
#include <QProcess>
#include <QSet>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QTest>

#include <unistd.h>

namespace imualign::db::test {

// Fails (never skips) when the server is not there: CI installs PostgreSQL 15
// and scripts/test starts it.
inline bool pgEnvironment(QString *why)
{
    for (const char *v : {"IMUALIGN_TEST_PG_HOST", "IMUALIGN_TEST_PG_PORT", "IMUALIGN_TEST_PG_USER", "IMUALIGN_TEST_PG_PASSWORD"})
        if (qEnvironmentVariableIsEmpty(v)) {
            *why = QStringLiteral("%1 is not set: run the tests through scripts/test, which starts a throwaway PostgreSQL 15 "
                                  "server (scripts/pg-throwaway; Debian package postgresql-15)")
                       .arg(QLatin1String(v));
            return false;
        }
    return true;
}

#define REQUIRE_PG()                                                                                                   \
    do {                                                                                                               \
        QString why_;                                                                                                  \
        if (!imualign::db::test::pgEnvironment(&why_))                                                                 \
            QFAIL(qPrintable(why_));                                                                                   \
    } while (0)

inline CentralConfig serverConfig(const QString &database)
{
    CentralConfig c;
    c.host = qEnvironmentVariable("IMUALIGN_TEST_PG_HOST");
    c.port = qEnvironmentVariableIntValue("IMUALIGN_TEST_PG_PORT");
    c.user = qEnvironmentVariable("IMUALIGN_TEST_PG_USER");
    c.password = qEnvironmentVariable("IMUALIGN_TEST_PG_PASSWORD");
    c.database = database;
    c.connect_timeout_s = 3;
    return c;
}

// A database name no other test (or earlier run) uses.
inline QString freshDatabaseName(const QString &tag)
{
    static QAtomicInteger<int> n;
    return QStringLiteral("imualign_%1_%2_%3_%4")
        .arg(tag)
        .arg(::getpid())
        .arg(QDateTime::currentMSecsSinceEpoch() % 100000000)
        .arg(n.fetchAndAddRelaxed(1));
}

// The environment a child process needs to reach `c` (no config file).
inline QProcessEnvironment centralEnv(const CentralConfig &c)
{
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("IMUALIGN_CENTRAL_HOST"), c.host);
    env.insert(QStringLiteral("IMUALIGN_CENTRAL_PORT"), QString::number(c.port));
    env.insert(QStringLiteral("IMUALIGN_CENTRAL_DATABASE"), c.database);
    env.insert(QStringLiteral("IMUALIGN_CENTRAL_USER"), c.user);
    env.insert(QStringLiteral("IMUALIGN_CENTRAL_PASSWORD"), c.password);
    env.insert(QStringLiteral("IMUALIGN_CENTRAL_CONNECT_TIMEOUT_S"), QString::number(c.connect_timeout_s));
    return env;
}

// A plain connection, bypassing the store (to count and compare).
class PgRaw {
public:
    explicit PgRaw(const CentralConfig &c) : name_(QStringLiteral("pgraw-%1").arg(quintptr(this)))
    {
        db_ = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), name_);
        db_.setHostName(c.host);
        db_.setPort(c.port);
        db_.setDatabaseName(c.database);
        db_.setUserName(c.user);
        db_.setPassword(c.password);
        ok_ = db_.open();
    }
    ~PgRaw()
    {
        db_.close();
        db_ = QSqlDatabase();
        QSqlDatabase::removeDatabase(name_);
    }
    bool ok() const { return ok_; }
    QString error() const { return db_.lastError().text(); }
    QSqlDatabase &db() { return db_; }
    QVariant scalar(const QString &sql)
    {
        QSqlQuery q(db_);
        return q.exec(sql) && q.next() ? q.value(0) : QVariant();
    }
    bool exec(const QString &sql, QString *error = nullptr)
    {
        QSqlQuery q(db_);
        const bool ok = q.exec(sql);
        if (error)
            *error = q.lastError().text();
        return ok;
    }
    // key column -> value column over a query's rows.
    QMap<QString, QString> map(const QString &sql)
    {
        QMap<QString, QString> m;
        QSqlQuery q(db_);
        if (q.exec(sql))
            while (q.next())
                m.insert(q.value(0).toString(), q.value(1).toString());
        return m;
    }

private:
    QString name_;
    QSqlDatabase db_;
    bool ok_ = false;
};

inline QMap<QString, QString> sqliteMap(const QString &path, const QString &sql)
{
    const QString name = QStringLiteral("sqmap-%1").arg(QDateTime::currentMSecsSinceEpoch() ^ quintptr(&path));
    QMap<QString, QString> m;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
        db.setDatabaseName(path);
        db.setConnectOptions(QStringLiteral("QSQLITE_OPEN_READONLY;QSQLITE_BUSY_TIMEOUT=5000"));
        if (db.open()) {
            QSqlQuery q(db);
            if (q.exec(sql))
                while (q.next())
                    m.insert(q.value(0).toString(), q.value(1).toString());
        }
        db.close();
    }
    QSqlDatabase::removeDatabase(name);
    return m;
}

// The oracle: the central database holds exactly the union of the stations'
// finished runs (uuid -> chain hash, once each), every run's events (linked to
// the same run) and the station-level events, and its own check (chains
// contiguous per station, every hash recomputed from the central rows,
// triggers, daily yield) passes. Returns the problems found (empty: all good).
inline QStringList centralHoldsExactly(const QStringList &station_paths, const CentralConfig &c, qint64 *runs_out = nullptr)
{
    QStringList problems;
    QMap<QString, QString> expected_runs;
    qint64 expected_events = 0;
    PgRaw central(c);
    if (!central.ok())
        return {QStringLiteral("cannot connect: %1").arg(central.error())};
    for (const QString &path : station_paths) {
        const QMap<QString, QString> runs =
            sqliteMap(path, QStringLiteral("SELECT uuid, chain_hash FROM runs WHERE status <> 'running'"));
        const QString origin = sqliteMap(path, QStringLiteral("SELECT key, value FROM replication")).value(QStringLiteral("origin"));
        for (auto it = runs.begin(); it != runs.end(); ++it) {
            if (expected_runs.contains(it.key()))
                problems << QStringLiteral("uuid %1 on two stations").arg(it.key());
            expected_runs.insert(it.key(), it.value());
        }
        const QMap<QString, QString> events =
            sqliteMap(path, QStringLiteral("SELECT e.id, COALESCE(r.uuid, '') FROM events e LEFT JOIN runs r ON r.id = e.run_id"));
        const QMap<QString, QString> central_events =
            central.map(QStringLiteral("SELECT e.origin_event_id, COALESCE(r.uuid, '') FROM events e LEFT JOIN runs r ON "
                                       "r.id = e.run_id WHERE e.origin = '%1'").arg(origin));
        if (events != central_events)
            problems << QStringLiteral("station %1: %2 events, central has %3 (or they differ)")
                            .arg(path).arg(events.size()).arg(central_events.size());
        expected_events += events.size();
    }
    const QMap<QString, QString> got = central.map(QStringLiteral("SELECT uuid, chain_hash FROM runs"));
    const qint64 rows = central.scalar(QStringLiteral("SELECT COUNT(*) FROM runs")).toLongLong();
    if (rows != got.size())
        problems << QStringLiteral("central runs: %1 rows but %2 distinct uuids").arg(rows).arg(got.size());
    for (auto it = expected_runs.begin(); it != expected_runs.end(); ++it) {
        if (!got.contains(it.key()))
            problems << QStringLiteral("run %1 lost").arg(it.key());
        else if (got.value(it.key()) != it.value())
            problems << QStringLiteral("run %1: central chain hash differs").arg(it.key());
    }
    for (auto it = got.begin(); it != got.end(); ++it)
        if (!expected_runs.contains(it.key()))
            problems << QStringLiteral("run %1 on central but on no station").arg(it.key());
    const qint64 central_events = central.scalar(QStringLiteral("SELECT COUNT(*) FROM events")).toLongLong();
    if (central_events != expected_events)
        problems << QStringLiteral("central events %1, stations %2").arg(central_events).arg(expected_events);
    try {
        PostgresStore store(c, /*read_only=*/true);
        const CheckReport check = store.check();
        if (!check.ok())
            problems << QStringLiteral("central check: ") + check.problems.mid(0, 5).join(QStringLiteral("; "));
        if (check.finished_runs != expected_runs.size())
            problems << QStringLiteral("central check saw %1 runs, expected %2").arg(check.finished_runs).arg(expected_runs.size());
    } catch (const StoreError &e) {
        problems << QString::fromStdString(e.what());
    }
    if (runs_out)
        *runs_out = got.size();
    return problems;
}

}  // namespace imualign::db::test
