#pragma once
// Private to db/: the records of a thermal run (schema 5 on the station,
// central schema 3; resources/db/sqlite/0005_thermal.sql): the run's set
// points, each unit's estimates per set point, its model M(T), bias(T) and
// the held-out check - written with the run's finish, read back for run
// details, exports and the certificate by both backends (portable SQL), and
// their export form (thermal_exports.cpp).

#include "imualign/db/records.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QSqlDatabase>
#include <QStringList>

namespace imualign::db::detail {

// Refuses an outcome whose thermal records cannot be stored as they are
// (a value not finite, an order outside 0..3, coefficient or covariance sizes
// that disagree with the order, a point whose set point the run does not
// have, two set points with one index); throws StoreError naming the slot,
// set point and field. Called before the finishing transaction opens.
void checkThermalOutcome(const RunOutcome &o, const QString &what);
// Inserts the outcome's set points and every unit's thermal record under
// run_id (inside the caller's transaction); throws StoreError.
void insertThermalRecords(QSqlDatabase &db, qint64 run_id, const RunOutcome &o, const QString &what);

// The run's set points in index order (empty for a rate-only run).
std::vector<ThermalStepRecord> readThermalSteps(const QSqlDatabase &db, qint64 run_id);
// The unit's record: the points in set-point order, the model (its residuals
// recomputed from the fitted points and the stored coefficients) and the
// held-out check; nullopt when the unit has none.
std::optional<UnitThermal> readUnitThermal(const QSqlDatabase &db, qint64 run_id, int slot);
// Whether the run has any thermal row (the chain hash covers the thermal
// tables only then, so every older run hashes as before).
bool hasThermalRecords(const QSqlDatabase &db, qint64 run_id);
// The thermal tables in the order the canonical run text lists them, with
// the ORDER BY of each.
const std::vector<std::pair<QString, QString>> &thermalTables();

// The 12 quantities' names as the exports and the CSV columns use them:
// m11 .. m33 (M row-major), bias_x_dps, bias_y_dps, bias_z_dps.
QString thermalQuantityName(int q);

// A 3x3 matrix as JSON rows (every export's form of a matrix).
QJsonArray matrixJson(const Eigen::Matrix3d &m);
// The export forms (thermal_exports.cpp, docs/records.md "Thermal records").
QJsonObject thermalJson(const UnitThermal &t);
// Columns after the CSV export's own: thermal_order, thermal_t_ref_c,
// thermal_t_scale_c, thermal_t_min_c, thermal_t_max_c, then per quantity q
// and power j <q>_c<j> and <q>_c<j>_u (sqrt of the covariance diagonal), then
// thermal_held_out_c, thermal_held_out_residual_deg (empty when absent).
void appendThermalCsv(const UnitThermal &t, QStringList &header, QStringList &row);
// The C header's thermal part for identifier part `id` (cIdentifierPart):
// constants and the static inline evaluation functions; empty without a model.
QString thermalCHeader(const UnitThermal &t, const QString &id);

}  // namespace imualign::db::detail
