#pragma once
// Private to db/: each unit's limit checks (schema 4, table unit_checks) -
// written with the unit's verdict, read back for run details and exports, and
// their export form (kept apart from exports.cpp's formats).

#include "imualign/db/records.h"

#include <QJsonArray>
#include <QSqlDatabase>
#include <QStringList>

namespace imualign::db::detail {

// Inserts u.checks under (run_id, u.slot) in analysis order; throws StoreError.
void insertUnitChecks(QSqlDatabase &db, qint64 run_id, const UnitResult &u, const QString &what);
// The stored checks of one unit, in analysis order (empty for runs before schema 4).
std::vector<LimitCheckRecord> readUnitChecks(const QSqlDatabase &db, qint64 run_id, int slot);
bool hasUnitChecks(const QSqlDatabase &db, qint64 run_id);

// [{"id", "value", "u", "limit", "unit", "passed"}, ...]; a NaN value is null.
QJsonArray checksJson(const std::vector<LimitCheckRecord> &checks);
// One column group per check, named after its id: <id>, <id>_u, <id>_limit, <id>_passed.
void appendChecksCsv(const std::vector<LimitCheckRecord> &checks, QStringList &header, QStringList &row);

}  // namespace imualign::db::detail
