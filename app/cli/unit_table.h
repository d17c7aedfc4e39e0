#pragma once
// The per-unit result table of a run, as text and as JSON: shared by
// `imualign run` and `imualign analyze`, so a recomputed run prints exactly
// the same way.

#include "imualign/core/run_analysis.h"
#include "imualign/core/run_engine.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QString>

namespace imualign::cli {

QJsonArray matrixToJson(const Eigen::Matrix3d &m);
// One unit: serial, slot, verdict, reasons, M, Minv, M_u, Minv_u, misalignment
// angles (phi_xy ... phi_zy) and scale errors with standard uncertainties,
// verification residuals.
QJsonObject unitToJson(const UnitAnalysis &unit, const ProfileLimits &limits);
QString unitTable(const UnitAnalysis &unit, const ProfileLimits &limits);

}  // namespace imualign::cli
