#pragma once
// The embedded results store: one SQLite file on the station.
//
// At open: refuses a file that is not an SQLite database, fails its quick
// integrity check, or carries a newer schema than this build knows; applies
// forward migrations (PRAGMA user_version); sets WAL, synchronous=FULL,
// foreign keys and a busy timeout; marks runs whose writing process is gone
// as aborted (the crash-recovery rule). Not thread-safe: one store per thread.

#include "imualign/db/results_store.h"

#include <QRegularExpression>
#include <QString>

#include <memory>

namespace imualign::db {

struct SqliteOptions {
    QString path;                     // the database file (created if absent)
    // Serial numbers must match this (anchored) pattern.
    QString serial_pattern = QStringLiteral("[A-Za-z0-9][A-Za-z0-9._-]{0,63}");
    int busy_timeout_ms = 5000;
};

// The schema version this build writes; migrations 1..kSchemaVersion ship in
// resources/db/sqlite/ and are compiled in.
inline constexpr int kSchemaVersion = 1;

// The default database path: <user data dir>/imualign/results.sqlite.
QString defaultDatabasePath();

// SQL text of migration `version` (1-based); empty when there is none.
QString migrationSql(int version);
// The same split into single statements (trigger bodies kept whole), in order.
QStringList migrationStatements(int version);

class SqliteStore final : public ResultsStore {
public:
    explicit SqliteStore(const SqliteOptions &options);  // throws StoreError
    ~SqliteStore() override;
    SqliteStore(const SqliteStore &) = delete;
    SqliteStore &operator=(const SqliteStore &) = delete;

    QString beginRun(const RunHeader &header) override;
    void addStep(const QString &run_uuid, const StepRecord &step) override;
    void addEvent(const QString &run_uuid, const QString &kind, const QString &actor, const QString &message) override;
    void finishRun(const QString &run_uuid, const RunOutcome &outcome) override;

    std::vector<HistoryRow> unitHistory(const QString &serial) const override;
    std::optional<UnitAlignment> latestPassingAlignment(const QString &serial) const override;
    StatsReport stats(const StatsFilter &filter) const override;
    CheckReport check() const override;

    // Runs marked aborted by the crash-recovery rule when this store opened.
    const QStringList &recoveredRuns() const { return recovered_; }
    int schemaVersion() const;
    QString path() const { return options_.path; }

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    SqliteOptions options_;
    QStringList recovered_;
};

}  // namespace imualign::db
