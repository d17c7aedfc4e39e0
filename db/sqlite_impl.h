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

}  // namespace detail
}  // namespace imualign::db
