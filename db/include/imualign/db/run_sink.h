#pragma once
// The run engine's RunSink on the results store: the run is recorded Running
// before anything moves, each table window's steps commit as they complete,
// and the outcome with every unit's results and the raw-data references
// commits in one transaction at the end (ResultsStore's guarantees).
// Use it on the thread that opened the store (QtSql connections are per thread).

#include "imualign/core/run_engine.h"
#include "imualign/db/results_store.h"

#include <functional>

namespace imualign::db {

class StoreRunSink final : public RunSink {
public:
    // header: provenance; units are filled from the setup at begin().
    // raw_data: called at finish() for the recordings' references (closing them).
    StoreRunSink(ResultsStore &store, RunHeader header, std::function<std::vector<RawDataRef>()> raw_data = {});

    std::string begin(const RunSetup &setup) override;
    void windowDone(const std::vector<std::pair<int, WindowStats>> &per_slot) override;
    void event(const std::string &kind, const std::string &message) override;
    void finish(const RunReport &report) override;

    const QString &runUuid() const { return uuid_; }
    // Records, right after begin(), where the unit in `slot` is recorded (a
    // "raw-data" event), so the recovery of an interrupted run can link the
    // recording with its SHA-256 when the station never reached finish().
    void announceRecording(int slot, const QString &path);

private:
    ResultsStore &store_;
    RunHeader header_;
    std::function<std::vector<RawDataRef>()> raw_data_;
    QString uuid_;
    std::int64_t t0_ns_ = 0;
    std::vector<Eigen::Matrix3d> unit_R_fixture_;  // per slot index
    std::vector<int> slots_;
    // A thermal run measures the plan's windows at every set point: a step's
    // seq is thermal_step * seq_stride_ + window + 1, unique in the run.
    int seq_stride_ = 0;
    bool thermal_ = false;  // a thermal profile: the outcome carries the chamber totals
};

// The message of a "raw-data" event: {"slot": K, "path": "..."} (compact
// JSON), read back by the SQLite store's crash recovery.
QString rawDataAnnouncement(int slot, const QString &path);

// The unit's result record from the engine's analysis.
UnitResult toUnitResult(const UnitAnalysis &analysis, const UnitRunData &data);

}  // namespace imualign::db
