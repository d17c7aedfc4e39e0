#pragma once
// Private to db/: the SQLite connection and the helpers both halves of the
// store (writes in sqlite_store.cpp, reads in sqlite_queries.cpp) share.

#include "imualign/db/results_store.h"

#include <QHash>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QString>
#include <QVariant>

#include <initializer_list>
#include <optional>
#include <vector>

namespace imualign::db {

struct SqliteStore::Impl {
    QString connection;
    QSqlDatabase db;
};

namespace detail {

// Text as it will be stored: a null QString becomes '' (columns are NOT NULL).
QVariant bindable(const QVariant &v);

// Prepares and binds positionally; throws StoreError naming `what` and the database.
QSqlQuery run(const QSqlDatabase &db, const QString &what, const QString &sql,
              const QVariantList &values = {});

QString isoUtc(const QDateTime &t);
QDateTime fromIsoUtc(const QString &s);

// Canonical text of a finished run as stored (every non-NULL column of the
// run, its units, steps, results and raw-data rows, in a fixed order) and its
// chain hash sha256(previous hash || text), lower-case hex.
// `overrides` replaces columns of the run's row (used while sealing a run,
// before its final values are written).
using RunOverrides = QHash<QString, QVariant>;
// `extra_excluded` names columns of the runs row outside the hashed content
// (the central copy's origin and arrival time).
QString canonicalRunText(const QSqlDatabase &db, qint64 run_id, const RunOverrides &overrides = {},
                         const QStringList &extra_excluded = {});
QString chainHash(const QString &previous_hash, const QString &canonical_text);
inline const QString kChainGenesis = QString(64, QLatin1Char('0'));

// An event row of a run (or of the station when run_id is empty).
void addEventRow(const QSqlDatabase &db, std::optional<qint64> run_id, const QString &kind, const QString &actor,
                 const QString &message);
// Sets the final status and chain hash of a running run (sqlite_store.cpp).
void sealRun(const QSqlDatabase &db, qint64 run_id, RunStatus status, const QString &codes, const QString &message,
             const QDateTime &ended);

// Crash recovery (sqlite_recovery.cpp). The kernel's start time of a process,
// to tell a live writer from a reused pid.
std::optional<qint64> processStartTicks(qint64 pid);
// Runs still 'running' whose writer (on this host) is gone: interrupted, not
// yet recovered.
struct InterruptedRun {
    qint64 id = 0;
    QString uuid;
    qint64 pid = 0;
};
std::vector<InterruptedRun> interruptedRuns(const QSqlDatabase &db);
// Seals every interrupted run as aborted ("interrupted"), each in one
// transaction with its recordings linked in raw_data (the paths the station
// announced in its raw-data events, with their SHA-256 as on disk) and its
// pending units set to error, reason "interrupted". Returns their uuids.
QStringList recoverInterruptedRuns(QSqlDatabase &db);

// RAII transaction: rolls back unless committed.
class Transaction {
public:
    // BEGIN IMMEDIATE: take the write lock first (waiting up to the busy
    // timeout). A deferred BEGIN that reads and then writes fails at once
    // (SQLITE_BUSY_SNAPSHOT) when another connection - the outbox's
    // replicator - committed in between.
    Transaction(QSqlDatabase &db, const QString &what) : db_(db), what_(what)
    {
        QSqlQuery begin(db_);
        if (!begin.exec(QStringLiteral("BEGIN IMMEDIATE")))
            throw StoreError(QStringLiteral("%1: cannot begin a transaction in %2: %3")
                                 .arg(what_, db_.databaseName(), begin.lastError().text()));
    }
    ~Transaction()
    {
        if (!done_)
            db_.rollback();
    }
    void commit()
    {
        if (!db_.commit())
            throw StoreError(
                QStringLiteral("%1: commit failed in %2: %3").arg(what_, db_.databaseName(), db_.lastError().text()));
        done_ = true;
    }

private:
    QSqlDatabase &db_;
    QString what_;
    bool done_ = false;
};

}  // namespace detail
}  // namespace imualign::db
