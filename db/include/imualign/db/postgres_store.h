#pragma once
// The line's central results store on PostgreSQL (QtSql's QPSQL driver).
//
// Same schema as the station's SQLite store (resources/db/postgres/, created
// and migrated at open under an advisory lock, version in schema_version) and
// the same read queries. It is written only by replication: replicateRun()
// stores one finished station run with everything under it in one
// transaction, keyed by the run uuid, so a resend is a no-op and a failed send
// leaves nothing; the ResultsStore write methods refuse (a station writes its
// own SQLite store first; see Outbox and Replicator). Throws StoreError; the
// messages name user@host:port/database and never the password. Not
// thread-safe: one store per thread.

#include "imualign/db/central_config.h"
#include "imualign/db/outbox.h"
#include "imualign/db/results_store.h"

#include <memory>
#include <span>

namespace imualign::db {

// The central schema version this build writes (resources/db/postgres/NNNN_*.sql).
inline constexpr int kCentralSchemaVersion = 4;
QString centralMigrationSql(int version);
// Single statements of a migration (function bodies between $$ kept whole).
QStringList centralMigrationStatements(int version);

// The server has a different run under the same uuid (a copied or forged
// station database): never overwritten, reported.
class ReplicationConflict : public StoreError {
public:
    using StoreError::StoreError;
};

class PostgresStore final : public ResultsStore {
public:
    // read_only: no database creation or migration; the schema must be current.
    explicit PostgresStore(const CentralConfig &config, bool read_only = false);
    ~PostgresStore() override;
    PostgresStore(const PostgresStore &) = delete;
    PostgresStore &operator=(const PostgresStore &) = delete;

    enum class Replicated { Inserted, AlreadyPresent };
    // One transaction: the run, its units, steps, results, raw-data refs,
    // events and the daily yield; AlreadyPresent when the uuid is there with
    // the same chain hash (ReplicationConflict when the hash differs).
    Replicated replicateRun(const RunPayload &run);
    // Station-level and late events, one transaction, duplicates ignored.
    void replicateEvents(const QString &origin, std::span<const EventPayload> events);

    // Refused: the central database is written by replication only.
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
    // Immutability triggers, each origin's hash chain (contiguous from 1 and
    // every run's hash recomputed from its central rows), the daily yield.
    CheckReport check() const override;

    int schemaVersion() const;
    QString describe() const { return config_.describe(); }
    // Counts for tests and the bench: runs, events.
    qint64 runCount() const;
    qint64 eventCount() const;

    struct Impl;  // the connection; defined in postgres_store.cpp only

private:
    std::unique_ptr<Impl> impl_;
    CentralConfig config_;
};

}  // namespace imualign::db
