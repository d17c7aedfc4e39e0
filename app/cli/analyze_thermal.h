#pragma once
// `imualign analyze` (cmd_analyze.cpp): a run recomputed from its recordings.
// The units' recordings read once, and a thermal run's part (analyze_thermal.cpp):
// each set point against its plan, the per-temperature estimates, the models
// M(T) and bias(T), the held-out verification and the sensor-vs-chamber check,
// with core's functions (thermal_analysis.h), as the live run made them.

#include "imualign/core/profile.h"
#include "imualign/core/run_analysis.h"
#include "imualign/devices/run_manifest.h"

#include <QDir>

#include <optional>
#include <vector>

namespace imualign::cli {

// One unit of the manifest with its recording's samples, each put at its
// measurement time (SampleClock over every sample, in order, as the live run did).
struct RecordedUnit {
    const devices::ManifestUnit *manifest = nullptr;
    QString path;
    std::vector<ImuSample> samples;
};
// Throws UsageError naming the file when a recording is missing or damaged.
std::vector<RecordedUnit> readRecordedUnits(const QDir &dir, const devices::RunManifest &manifest);

// The unit's static capture over [t0, t1): its noise, or nullopt with fewer
// than 64 samples when the unit failed; fewer from a unit that did not fail
// contradicts the run (UsageError).
std::optional<StaticNoise> recordedStaticNoise(const RecordedUnit &unit, qint64 t0_ns, qint64 t1_ns, bool failed);
// The unit's windows over the manifest's `windows`, stopping at the first
// without samples when the unit failed (the live run has none after it).
std::vector<WindowStats> recordedWindows(const RecordedUnit &unit, const std::vector<WindowStats> &windows, bool failed);

// The thermal run's analysis, printed (text or JSON) as the single-temperature
// one; the exit code (0 every unit passes, 1 otherwise or incomplete).
int analyzeThermal(const QDir &dir, const devices::RunManifest &manifest, const Profile &profile,
                   const std::vector<RecordedUnit> &units, bool json);

}  // namespace imualign::cli
