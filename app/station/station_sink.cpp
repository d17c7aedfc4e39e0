#include "imualign/station/station_sink.h"

#include <QDir>

#include <algorithm>

#include <stdexcept>

namespace imualign::station {

using namespace imualign::devices;

StationSink::StationSink(db::StoreRunSink &store, std::vector<db::RawDataRef> &raw_out, SampleRecorder &samples,
                         QString run_dir, RunManifest manifest, QJsonObject recording_meta)
    : store_(store), raw_out_(raw_out), samples_(samples), dir_(std::move(run_dir)), manifest_(std::move(manifest)),
      meta_(std::move(recording_meta))
{
}

std::string StationSink::begin(const RunSetup &setup)
{
    const std::string uuid = store_.begin(setup);
    manifest_.latitude_deg = analysisLatitudeDeg(setup);
    if (!QDir().mkpath(dir_))
        throw std::runtime_error(("cannot create the recording directory " + dir_).toStdString());
    for (std::size_t k = 0; k < setup.units.size(); ++k) {
        QJsonObject meta = meta_;
        meta["slot"] = setup.units[k].slot;
        meta["serial"] = QString::fromStdString(setup.units[k].serial);
        meta["run_uuid"] = QString::fromStdString(uuid);
        const QString path = QDir(dir_).filePath(manifest_.units[k].recording);
        writers_.push_back(std::make_unique<RecordingWriter>(path, meta));
        if (!writers_.back()->ok())
            throw std::runtime_error(writers_.back()->error().toStdString());
        samples_.record(int(k), writers_.back().get());
        store_.announceRecording(setup.units[k].slot, path);  // for the recovery after a crash
    }
    writeManifest();
    return uuid;
}

void StationSink::windowDone(const std::vector<std::pair<int, WindowStats>> &per_slot)
{
    checkRecordings();
    store_.windowDone(per_slot);
    if (per_slot.empty())
        return;
    const WindowStats &w = per_slot.front().second;
    if (w.window < 0) {
        manifest_.static_start_ns = w.t_start_ns;
        manifest_.static_end_ns = w.t_end_ns;
        if (w.thermal_step >= 0) {  // a thermal run: each set point has its own
            ManifestThermalStep &t = thermalStep(w.thermal_step);
            t.static_start_ns = w.t_start_ns;
            t.static_end_ns = w.t_end_ns;
        }
    } else {
        manifest_.windows.push_back(w);
    }
    writeManifest();
}

void StationSink::thermalStepDone(const ThermalStepRecord &record)
{
    ManifestThermalStep &t = thermalStep(record.index);
    t.measured = true;
    t.record = record;
    writeManifest();
}

// The manifest's entry of set point `index`, added (in index order) when new.
ManifestThermalStep &StationSink::thermalStep(int index)
{
    auto &steps = manifest_.thermal_steps;
    auto it = std::find_if(steps.begin(), steps.end(), [&](const ManifestThermalStep &t) { return t.index >= index; });
    if (it == steps.end() || it->index != index) {
        ManifestThermalStep t;
        t.index = index;
        t.record.index = index;
        it = steps.insert(it, t);
    }
    return *it;
}

void StationSink::finish(const RunReport &report)
{
    std::vector<db::RawDataRef> refs;
    for (std::size_t k = 0; k < writers_.size(); ++k) {
        samples_.record(int(k), nullptr);
        const qint64 bytes = writers_[k]->bytesWritten();
        const QString sha = writers_[k]->close();
        refs.push_back(db::RawDataRef{manifest_.units[k].slot, QDir(dir_).filePath(manifest_.units[k].recording), sha, bytes});
    }
    // A verdict from samples that are not all on disk is no record: such a
    // run stays unfinished (the next open recovers it as interrupted). An
    // aborted run is stored as aborted, its recordings as far as they went.
    if (report.status != RunStatus::Aborted)
        checkRecordings();
    manifest_.status = report.status == RunStatus::Passed ? QStringLiteral("passed")
                       : report.status == RunStatus::Failed ? QStringLiteral("failed")
                                                            : QStringLiteral("aborted");
    manifest_.message = QString::fromStdString(report.message);
    for (const FailureCode c : report.failure_codes)
        manifest_.failure_codes << QString::fromStdString(toString(c));
    for (std::size_t k = 0; k < report.data.size() && k < manifest_.units.size(); ++k) {
        manifest_.units[k].failure = QString::fromStdString(report.data[k].failure);
        manifest_.units[k].frames_ok = report.data[k].frames_ok;
        manifest_.units[k].dropped_frames = report.data[k].dropped_frames;
        manifest_.units[k].corrupt_frames = report.data[k].corrupt_frames;
    }
    try {
        writeManifest();
    } catch (const std::exception &) {
        // An aborted run (a full disk ended it, say) is still stored as
        // aborted; run.json keeps its last whole version. A verdict without
        // its manifest stays unfinished (recovered as interrupted).
        if (report.status != RunStatus::Aborted)
            throw;
    }
    raw_out_ = refs;
    store_.finish(report);
}

// A recording that failed to write (a full disk) ends the run: its samples
// are no longer all on disk, so `analyze` could not reproduce the verdict.
void StationSink::checkRecordings() const
{
    for (const auto &w : writers_)
        if (!w->ok())
            throw std::runtime_error(w->error().toStdString());
}

void StationSink::writeManifest()
{
    QString error;
    if (!imualign::devices::writeManifest(QDir(dir_).filePath(QStringLiteral("run.json")), manifest_, &error))
        throw std::runtime_error(error.toStdString());
}

}  // namespace imualign::station
