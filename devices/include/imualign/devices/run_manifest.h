#pragma once
// The run manifest: run.json beside a run's raw recordings (one slotK.imr per
// unit), holding what `imualign analyze` needs to recompute the run from the
// samples alone: the profile's own text, each unit's slot, serial and slot
// rotation, the static capture's and every window's host-clock interval with
// the table's measured rate over it, the frame counts, and how the run ended.
// Format in docs/run.md; written atomically (QSaveFile) after every window.

#include "imualign/core/run_analysis.h"
#include "imualign/core/thermal_result.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace imualign::devices {

struct ManifestUnit {
    int slot = 0;
    QString serial;
    Eigen::Matrix3d fixture_R_unit = Eigen::Matrix3d::Identity();
    QString recording;            // file name inside the run directory
    QString failure;              // why the unit failed during the run (empty: it did not)
    quint64 frames_ok = 0;        // over the run
    quint64 dropped_frames = 0;
    quint64 corrupt_frames = 0;
};

// A thermal run's set point (issue 21): its static capture's interval, and
// once measured, what its analysis takes beyond the samples (thermal_result.h
// ThermalStepRecord). The windows of the set point carry its index.
struct ManifestThermalStep {
    int index = 0;                // ThermalPlan::set_points index
    qint64 static_start_ns = 0;   // 0, 0: no static capture recorded
    qint64 static_end_ns = 0;
    bool measured = false;        // the set point's windows all ran (its record below)
    ThermalStepRecord record;     // when measured: soak, chamber, measure time, chamber mean, flagged slots
};

struct RunManifest {
    QString run_uuid;
    QString station_id;
    QString started_utc;
    QString profile_source;
    QString profile_json;         // the profile file's bytes, as run
    QString status = QStringLiteral("running");
    QStringList failure_codes;
    QString message;
    std::vector<ManifestUnit> units;
    qint64 static_start_ns = 0;
    qint64 static_end_ns = 0;
    std::vector<WindowStats> windows;  // timing, rates and plan fields only (per table window)
    // A thermal run: its set points as far as the run reached them, in index
    // order (each window's thermal_step names its own); empty otherwise. The
    // top-level static capture is then the last set point's.
    std::vector<ManifestThermalStep> thermal_steps;
    // The latitude the analysis took for the Earth-rate term
    // (analysisLatitudeDeg); absent: none (also every manifest before it).
    std::optional<double> latitude_deg;
};

bool writeManifest(const QString &path, const RunManifest &manifest, QString *error);
// nullopt with `error` naming the file and the key when it cannot be read
// (the strict reader of input_file.h, then manifestProblem()).
std::optional<RunManifest> readManifest(const QString &path, QString *error);
// The same from the file's bytes (`path` names it in messages).
std::optional<RunManifest> parseManifest(const QByteArray &bytes, const QString &path, QString *error);
// Why a manifest cannot be trusted, empty when it can: a recording that is
// not a plain file name in the run folder (absolute, ../), a slot, serial,
// recording or window given twice (a thermal run: twice in one set point), a
// window of zero or negative length, a set point given twice.
QString manifestProblem(const RunManifest &manifest);

}  // namespace imualign::devices
