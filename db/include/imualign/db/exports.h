#pragma once
// Exports of a unit's alignment for the host system and firmware. The IMU
// holds no 3x3 matrix itself: the host applies w = M^-1 (g - b).
// All numbers with 17 significant digits, so they read back exactly.

#include "imualign/db/records.h"

#include <QByteArray>
#include <QJsonObject>

namespace imualign::db {

enum class ExportFormat { Json, Csv, CHeader };

// Parses "json", "csv" or "c-header".
std::optional<ExportFormat> exportFormatFromString(const QString &s);

QByteArray exportAlignment(const UnitAlignment &a, ExportFormat format);

// The alignment of the unit in `slot` of a stored run, with the run's
// provenance, as latestPassingAlignment() gives it for `db export`; nullopt
// when the run has no such unit or the unit has no matrix. Whether the
// verdict allows its use is the caller's decision.
std::optional<UnitAlignment> alignmentOf(const RunDetails &run, int slot);

// A unit's thermal record (set points, model, held-out check) in the form
// the JSON export carries it under "thermal" (docs/records.md, "Thermal
// records"); `imualign analyze` prints a recomputed one the same way.
QJsonObject thermalRecordJson(const UnitThermal &thermal);

}  // namespace imualign::db
