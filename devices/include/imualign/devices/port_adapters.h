#pragma once
// The run engine's ports (core/run_ports.h) on the station's real devices:
// the Modbus rate table, the serial IMU readers (with the raw recorder tapped
// in), the host's monotonic clock, and the simulated operator who remounts
// the simulated fixture through the simulator's mount register.

#include "imualign/core/run_ports.h"
#include "imualign/devices/imu_reader.h"
#include "imualign/devices/live_trace.h"
#include "imualign/devices/modbus_chamber.h"
#include "imualign/devices/modbus_link.h"
#include "imualign/devices/rate_table.h"
#include "imualign/devices/recording.h"

#include <QString>

#include <atomic>
#include <memory>
#include <mutex>
#include <vector>

namespace imualign::devices {

// Axis 0 of a RateTable, and each axis of a two-axis one (per-axis verbs).
// Errors carry the DeviceError's message (what and where). Every poll's
// measured rate (or failure) also goes to the live trace, if any: on two axes,
// once per pair of reads (axis 0 then 1), the rate of the one turning faster.
class TablePortAdapter final : public TablePort {
public:
    explicit TablePortAdapter(RateTable &table, LiveTrace *live = nullptr) : table_(table), live_(live) {}
    PortStatus connect(TableInfo &info) override;
    PortStatus enable() override;
    PortStatus commandRate(double rate_dps, double accel_dps2) override;
    PortStatus read(TableReading &out) override;
    PortStatus stopAll() override;
    void setRunActive(bool active) override;
    PortStatus enableAxis(int axis) override;
    PortStatus commandAxisRate(int axis, double rate_dps, double accel_dps2) override;
    PortStatus moveAxisTo(int axis, double position_deg, double move_rate_dps, double accel_dps2) override;
    PortStatus readAxis(int axis, TableReading &out) override;

private:
    RateTable &table_;
    LiveTrace *live_;
    double axis0_rate_dps_ = 0;  // two axes: axis 0's last rate, for the live trace
};

// The Modbus chamber behind the engine's ChamberPort. commandSetPoint writes
// the ramp first (a non-zero ramp on a map without 'ramp_rate' is refused),
// then the set point; safeState() is ModbusChamber::goSafe(), reconnecting
// first when the link was lost.
class ChamberPortAdapter final : public ChamberPort {
public:
    explicit ChamberPortAdapter(ModbusChamber &chamber) : chamber_(chamber) {}
    PortStatus connect(ChamberInfo &info) override;
    PortStatus commandSetPoint(double set_point_c, double ramp_c_per_min) override;
    PortStatus setRunning(bool run) override;
    PortStatus read(ChamberReading &out) override;
    PortStatus safeState() override;

private:
    ModbusChamber &chamber_;
};

// The fixture's readers; every batch taken is appended to the unit's raw
// recording when one is attached (the recording holds exactly what the run saw).
// Where a run's recordings are attached to the units' sample streams: the
// station's readers (ReaderSamplePort), or a test's recording wrapper around
// another SamplePort. Each sample the port hands out is appended to the unit's
// writer, in the order it is handed out.
class SampleRecorder {
public:
    virtual ~SampleRecorder() = default;
    // Attaches a recording to a unit from now on (nullptr detaches).
    virtual void record(int unit, RecordingWriter *writer) = 0;
};

class ReaderSamplePort final : public SamplePort, public SampleRecorder {
public:
    explicit ReaderSamplePort(std::vector<ImuReader *> readers, LiveTrace *live = nullptr)
        : readers_(std::move(readers)), writers_(readers_.size()), live_(live) {}
    int units() const override { return int(readers_.size()); }
    void take(int unit, std::vector<ImuSample> &out) override;
    UnitHealth health(int unit) const override;
    // Every reader's buffer drops (and counts) what arrives while on; the
    // live trace still gets it (the plots keep running at a prompt).
    void setDraining(bool on) override;

    void record(int unit, RecordingWriter *writer) override;
    // The first recording error, if any (the run goes on; the store says so).
    QString recordingError() const;

private:
    std::vector<ImuReader *> readers_;
    std::vector<RecordingWriter *> writers_;
    LiveTrace *live_;
    mutable std::mutex mutex_;
    QString recording_error_;
};

class SteadyClock final : public ClockPort {
public:
    std::int64_t nowNs() override { return monotonicNs(); }
    void sleepUntilNs(std::int64_t t_ns) override;
};

// Answers mount prompts in simulation: writes the simulator's mount register
// over its own Modbus connection and continues. Any other prompt continues.
class SimOperatorPort final : public OperatorPort {
public:
    explicit SimOperatorPort(ModbusSettings link) : link_(std::move(link)) {}
    bool prompt(const OperatorPrompt &prompt) override;
    QString lastError() const { return error_; }

private:
    ModbusLink link_;
    QString error_;
};

}  // namespace imualign::devices
