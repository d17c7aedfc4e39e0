#pragma once
// The embedded results store: one SQLite file on the station.
//
// At open for writing: refuses a file that is not an SQLite database, fails
// its integrity scan (PRAGMA quick_check, about 7-20 ms per MB here; see
// SqliteOptions::full_check_interval_days for when it is skipped), or carries a
// newer schema than this build knows; applies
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
    // A reader (history, export, stats, check) opens read-only: no integrity
    // scan at open (it never writes; SQLite reports a corrupt page it touches,
    // and `check()` scans everything), no migration, no crash recovery. The
    // file must exist and carry the current schema.
    bool read_only = false;
    // false only for bulk imports and benchmarks: a station always syncs each
    // commit to disk (synchronous=FULL) so a power cut loses no committed step.
    bool synchronous_full = true;
    // The writer's full integrity scan (PRAGMA quick_check) reads the whole
    // file. It is skipped when the file was closed cleanly by a writer (a
    // "<path>.clean" marker with the file's size and modification time, which
    // both still match, and no WAL left over) and the last full scan is younger
    // than this; a crash, a file changed while closed, or an old scan means a scan.
    int full_check_interval_days = 7;
};

// The schema version this build writes; migrations 1..kSchemaVersion ship in
// resources/db/sqlite/ and are compiled in.
inline constexpr int kSchemaVersion = 6;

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
    void addSteps(const QString &run_uuid, std::span<const StepRecord> steps) override;
    void addEvent(const QString &run_uuid, const QString &kind, const QString &actor, const QString &message) override;
    void finishRun(const QString &run_uuid, const RunOutcome &outcome) override;

    std::vector<HistoryRow> unitHistory(const QString &serial) const override;
    std::optional<UnitAlignment> latestPassingAlignment(const QString &serial) const override;
    std::vector<YieldRow> yield(const StatsFilter &filter, YieldGroup group) const override;
    std::vector<Distribution> distributions(const StatsFilter &filter) const override;
    std::vector<Distribution> thermalDistributions(const StatsFilter &filter) const override;
    std::pair<qint64, qint64> retests(const StatsFilter &filter) const override;
    CheckReport check() const override;
    std::optional<RunDetails> runDetails(const QString &uuid) const override;  // sqlite_details.cpp
    // Runs matching `filter`, newest first (started time, then insertion),
    // `limit` of them from `offset`, and how many match in all. A page is one
    // indexed query plus a count, so a station's 100k runs list in
    // milliseconds (sqlite_runs.cpp).
    RunPage listRuns(const RunFilter &filter, int limit, int offset = 0) const override;
    // Every station that has recorded a run here (the stations table), sorted.
    QStringList stationIds() const override;

    // Runs marked aborted by the crash-recovery rule when this store opened.
    const QStringList &recoveredRuns() const { return recovered_; }
    int schemaVersion() const;
    // Whether this open ran the full integrity scan (false: trusted a clean close).
    bool integrityScanned() const { return scanned_; }
    QString path() const { return options_.path; }

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    SqliteOptions options_;
    QStringList recovered_;
    bool scanned_ = false;
    QDateTime last_full_check_;
};

}  // namespace imualign::db
