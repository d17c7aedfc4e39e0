#pragma once
// A side connection to the station's SQLite file, beside the store's own
// writer (the outbox, the audit log; possibly in another thread or process):
// busy timeout; read-only, or synchronous = FULL with foreign keys. A writer
// migrates a file of an older schema first (through SqliteStore, which also
// recovers crashed runs); either way the file must end at kSchemaVersion.
// Private to db/.

#include <QSqlDatabase>
#include <QString>

namespace imualign::db {

class SideConnection {
public:
    // `prefix` names the connection ("imualign-outbox"), `what` the user in
    // errors ("outbox"). The file must exist. Throws StoreError.
    SideConnection(const QString &sqlite_path, bool read_only, const QString &prefix, const QString &what);
    ~SideConnection();
    SideConnection(const SideConnection &) = delete;
    SideConnection &operator=(const SideConnection &) = delete;

    QSqlDatabase &db() { return db_; }
    const QSqlDatabase &db() const { return db_; }

private:
    void open(const QString &sqlite_path, bool read_only);
    void close();
    QString connection_;
    QSqlDatabase db_;
};

}  // namespace imualign::db
