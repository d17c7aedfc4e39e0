#include "side_connection.h"

#include "imualign/db/sqlite_store.h"

#include "sqlite_impl.h"

#include <QAtomicInteger>

namespace imualign::db {

using detail::run;
namespace {
QAtomicInteger<quint64> g_side_counter;
}

SideConnection::SideConnection(const QString &sqlite_path, bool read_only, const QString &prefix, const QString &what)
    : connection_(QStringLiteral("%1-%2").arg(prefix).arg(g_side_counter.fetchAndAddRelaxed(1)))
{
    const auto version = [&] {
        QSqlQuery q = run(db_, QStringLiteral("read schema version"), QStringLiteral("PRAGMA user_version"));
        return q.next() ? q.value(0).toInt() : 0;
    };
    open(sqlite_path, read_only);
    int v = version();
    if (v < kSchemaVersion && !read_only) {
        close();
        { SqliteStore migrate({sqlite_path}); }
        open(sqlite_path, read_only);
        v = version();
    }
    if (v != kSchemaVersion) {
        close();
        throw StoreError(QStringLiteral("database '%1' has schema version %2, this build reads %3%4")
                             .arg(sqlite_path).arg(v).arg(kSchemaVersion)
                             .arg(v < kSchemaVersion ? QStringLiteral(" (open it once for writing to migrate)")
                                                     : QStringLiteral(" (use a newer imualign)")));
    }
    if (!read_only) {
        try {
            run(db_, QStringLiteral("open %1").arg(what), QStringLiteral("PRAGMA synchronous = FULL"));
            run(db_, QStringLiteral("open %1").arg(what), QStringLiteral("PRAGMA foreign_keys = ON"));
        } catch (...) {
            close();
            throw;
        }
    }
}

SideConnection::~SideConnection() { close(); }

void SideConnection::open(const QString &sqlite_path, bool read_only)
{
    db_ = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), connection_);
    db_.setDatabaseName(sqlite_path);
    db_.setConnectOptions(read_only ? QStringLiteral("QSQLITE_BUSY_TIMEOUT=5000;QSQLITE_OPEN_READONLY")
                                    : QStringLiteral("QSQLITE_BUSY_TIMEOUT=5000"));
    if (!db_.open()) {
        const QString why = db_.lastError().text();
        close();
        throw StoreError(QStringLiteral("cannot open database '%1': %2").arg(sqlite_path, why));
    }
}

void SideConnection::close()
{
    if (!db_.isValid())
        return;
    db_.close();
    db_ = QSqlDatabase();
    QSqlDatabase::removeDatabase(connection_);
}

}  // namespace imualign::db
