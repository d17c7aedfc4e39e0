// imualign analyze: recomputes a run from its raw recordings (the run
// directory: run.json + slotK.imr) with the same analysis the live run used,
// and prints the same per-unit table; a thermal run's part in analyze_thermal.cpp.
#include "analyze_thermal.h"
#include "cli_common.h"
#include "commands.h"
#include "unit_table.h"

#include "imualign/core/run_analysis.h"
#include "imualign/core/run_completeness.h"
#include "imualign/devices/recording.h"
#include "imualign/devices/run_manifest.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>

#include <cstdio>

namespace imualign::cli {

std::vector<RecordedUnit> readRecordedUnits(const QDir &dir, const devices::RunManifest &manifest)
{
    std::vector<RecordedUnit> units;
    for (const devices::ManifestUnit &mu : manifest.units) {
        RecordedUnit u;
        u.manifest = &mu;
        u.path = dir.filePath(mu.recording);
        QString error;
        auto rec = devices::readRecording(u.path, &error);
        if (!rec)
            throw UsageError(error);
        if (!rec->damage.isEmpty())
            throw UsageError(QStringLiteral("%1: %2").arg(u.path, rec->damage));
        // The live run put each sample at its measurement time (SampleClock over
        // every sample it took, in order: exactly what the recording holds).
        u.samples = std::move(rec->samples);
        SampleClock clock;
        clock.correct(u.samples);
        units.push_back(std::move(u));
    }
    return units;
}

std::optional<StaticNoise> recordedStaticNoise(const RecordedUnit &unit, qint64 t0_ns, qint64 t1_ns, bool failed)
{
    std::vector<ImuSample> stat;
    for (const ImuSample &s : unit.samples)
        if (s.host_time_ns >= t0_ns && s.host_time_ns < t1_ns)
            stat.push_back(s);
    if (failed && stat.size() < 64)
        return std::nullopt;
    if (stat.size() < 64)
        throw UsageError(QStringLiteral("%1: only %2 samples in the static capture").arg(unit.path).arg(stat.size()));
    return characteriseStatic(stat);
}

std::vector<WindowStats> recordedWindows(const RecordedUnit &unit, const std::vector<WindowStats> &windows, bool failed)
{
    std::vector<WindowStats> out;
    for (const WindowStats &plan : windows) {
        WindowAccumulator acc(plan.t_start_ns, plan.t_end_ns);
        acc.add(unit.samples);
        WindowStats w = plan;
        acc.finish(w);
        if (w.samples == 0 && failed)
            break;  // the unit had failed: the live run has no more windows from it
        out.push_back(w);
    }
    return out;
}

int analyzeCommand(const QStringList &args)
{
    VerbParser p(QStringLiteral("analyze"),
                 QStringLiteral("Recompute a run from its raw recordings: RUN_DIR holds run.json and one slotK.imr per unit\n"
                                "(imualign run writes them under the recordings directory, one folder per run uuid).\n"
                                "A thermal run: each set point against the profile's plan, the per-temperature estimates,\n"
                                "the models M(T) and bias(T), the held-out verification and the sensor-vs-chamber check.\n"
                                "Exit codes: 0 every unit passes, 1 a unit fails or the run is incomplete (windows or set points of\n"
                                "the profile were not recorded: no unit passes, stderr names them), 2 unreadable or inconsistent files."));
    p.addPositional(QStringLiteral("run_dir"), QStringLiteral("The run's recording directory."));
    if (!p.parse(args))
        return kExitOk;
    const QDir dir(p.positional(0));
    QString error;
    const auto manifest = devices::readManifest(dir.filePath(QStringLiteral("run.json")), &error);
    if (!manifest)
        throw UsageError(error);
    const Profile profile = parseProfile(manifest->profile_json.toStdString(), (dir.filePath(QStringLiteral("run.json")) + QStringLiteral(": profile_json")).toStdString());
    const std::vector<RecordedUnit> recorded = readRecordedUnits(dir, *manifest);
    if (profile.thermal)
        return analyzeThermal(dir, *manifest, profile, recorded, p.json());

    std::vector<UnitRunData> units;
    for (const RecordedUnit &r : recorded) {
        const devices::ManifestUnit &mu = *r.manifest;
        UnitRunData d;
        d.slot = mu.slot;
        d.serial = mu.serial.toStdString();
        d.fixture_R_unit = mu.fixture_R_unit;
        d.failure = mu.failure.toStdString();
        d.frames_ok = mu.frames_ok;
        d.dropped_frames = mu.dropped_frames;
        d.corrupt_frames = mu.corrupt_frames;
        d.latitude_deg = manifest->latitude_deg;
        d.noise = recordedStaticNoise(r, manifest->static_start_ns, manifest->static_end_ns, !d.failure.empty());
        d.windows = recordedWindows(r, manifest->windows, !d.failure.empty());
        units.push_back(std::move(d));
    }
    std::vector<const StaticNoise *> noises;
    for (const UnitRunData &d : units)
        noises.push_back(d.noise ? &*d.noise : nullptr);
    const AveragingDecision decision = decideAveraging(profile, expandProfile(profile), noises);
    for (std::size_t k = 0; k < units.size(); ++k)
        if (units[k].failure.empty())
            units[k].averaging_failure = decision.unit_failure[k];

    // A verdict only for what was measured: the recorded windows against the profile's plan.
    const std::vector<PlannedWindow> plan = expandProfile(profile);
    const RunCompleteness run_complete = checkCompleteness(plan, manifest->windows, manifest->static_end_ns > manifest->static_start_ns);
    bool all_pass = true;
    QJsonArray json_units;
    QString t = QStringLiteral("Run %1 recomputed from %2 (profile %3 %4, limits %5; recorded status %6)\n\n")
                    .arg(manifest->run_uuid, dir.path(), QString::fromStdString(profile.name), QString::fromStdString(profile.version),
                         QString::fromStdString(profile.limits.version), manifest->status);
    for (const UnitRunData &d : units) {
        UnitAnalysis a = analyzeUnit(d, profile.limits);
        if (d.failure.empty())
            requireComplete(a, checkCompleteness(plan, d.windows, d.noise.has_value() && run_complete.static_capture));
        all_pass = all_pass && a.pass;
        json_units.append(unitToJson(a, profile.limits));
        t += unitTable(a, profile.limits) + QLatin1Char('\n');
    }
    QJsonArray missing;
    for (const std::string &m : run_complete.missing)
        missing.append(QString::fromStdString(m));
    if (p.json())
        printJson(QJsonObject{{"run_uuid", manifest->run_uuid}, {"recorded_status", manifest->status},
                              {"complete", run_complete.complete()}, {"static_capture", run_complete.static_capture},
                              {"missing_windows", missing}, {"units", json_units}});
    else
        printText(t);
    if (!run_complete.complete())
        std::fprintf(stderr, "imualign analyze: %s: no unit passes\n", run_complete.text().c_str());
    return all_pass ? kExitOk : kExitNotMet;
}

}  // namespace imualign::cli
