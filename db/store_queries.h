#pragma once
// Private to db/: the read queries both backends run (portable SQL over the
// same schema). `Dialect` selects the few differences.

#include "imualign/db/sqlite_store.h"
#include "sqlite_impl.h"

#include <QSqlDatabase>

namespace imualign::db::detail {

enum class Dialect { Sqlite, Postgres };

// A run's chamber totals from its three columns (schema 6 / central 4); nullopt when NULL (a rate-only run).
std::optional<ChamberTotals> chamberTotals(const QVariant &chamber_time_s, const QVariant &soak_time_s, const QVariant &chamber_safe);
std::vector<HistoryRow> unitHistory(const QSqlDatabase &db, const QString &serial);
// The latest passing matrix: SQLite by finishing order (chain), PostgreSQL
// (runs of many stations) by end time.
std::optional<UnitAlignment> latestPassingAlignment(const QSqlDatabase &db, const QString &serial, Dialect dialect);
std::vector<YieldRow> yield(const QSqlDatabase &db, const StatsFilter &f, YieldGroup group);
std::vector<Distribution> distributions(const QSqlDatabase &db, const StatsFilter &f);
std::pair<qint64, qint64> retests(const QSqlDatabase &db, const StatsFilter &f);
// ResultsStore::thermalDistributions over the thermal tables (schema 5 / central 3).
std::vector<Distribution> thermalDistributions(const QSqlDatabase &db, const StatsFilter &f);

}  // namespace imualign::db::detail
