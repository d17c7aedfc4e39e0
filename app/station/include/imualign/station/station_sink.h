#pragma once
// The run's record: the results store, plus the raw recordings (one .imr per
// unit, attached when the run is recorded) and the run manifest beside them.
// Called on the engine's thread (the store's thread).

#include "imualign/core/run_engine.h"
#include "imualign/db/run_sink.h"
#include "imualign/devices/recording.h"
#include "imualign/devices/run_manifest.h"
#include "imualign/devices/port_adapters.h"

#include <QJsonObject>
#include <QString>

#include <memory>
#include <vector>

namespace imualign::station {

class StationSink final : public RunSink {
public:
    // raw_out receives the recordings' references (closed, with SHA-256) at
    // finish(), just before the store's sink commits the outcome.
    StationSink(db::StoreRunSink &store, std::vector<db::RawDataRef> &raw_out, devices::SampleRecorder &samples,
                QString run_dir, devices::RunManifest manifest, QJsonObject recording_meta);
    std::string begin(const RunSetup &setup) override;
    void windowDone(const std::vector<std::pair<int, WindowStats>> &per_slot) override;
    void event(const std::string &kind, const std::string &message) override { store_.event(kind, message); }
    void thermalStepDone(const ThermalStepRecord &record) override;
    void finish(const RunReport &report) override;
    const QString &dir() const { return dir_; }

private:
    void writeManifest();
    devices::ManifestThermalStep &thermalStep(int index);
    void checkRecordings() const;
    db::StoreRunSink &store_;
    std::vector<db::RawDataRef> &raw_out_;
    devices::SampleRecorder &samples_;
    QString dir_;
    devices::RunManifest manifest_;
    QJsonObject meta_;
    std::vector<std::unique_ptr<devices::RecordingWriter>> writers_;
};

}  // namespace imualign::station
