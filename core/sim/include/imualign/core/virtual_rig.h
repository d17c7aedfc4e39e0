#pragma once
// The whole station in simulated time: a rate table (core TableModel), the
// fixture's IMUs (core ImuModel with the shared sim physics), a clock that
// advances the world instead of waiting, and an operator who mounts the
// fixture as asked. It implements every port of the run engine, so the engine
// runs a full calibration in a fraction of a second of CPU, deterministically
// for a seed: the tests use it for the statistics that need many runs
// (uncertainty coverage) and for faults at exact moments.
//
// With a chamber (VirtualRigOptions::chamber, issue 21) the rig also
// implements ChamberPort over core ChamberModel: each unit's temperature is
// then its mass temperature in the model (instead of self-heating), so the
// IMUs' M and bias follow their truths' temperature coefficients
// (ImuTruth::responseAt, biasAt). The model's time constants are the caller's:
// seconds to minutes make a five-temperature run take seconds of CPU.
//
// The samples go through the real binary frame encoder and decoder; host
// timestamps are the virtual time at which a frame's 2 ms burst is "written".
// Not thread-safe: one engine drives it from one thread.

#include "imualign/core/chamber_model.h"
#include "imualign/core/imu_frame.h"
#include "imualign/core/imu_model.h"
#include "imualign/core/run_ports.h"
#include "imualign/core/sim_physics.h"
#include "imualign/core/table_model.h"

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <vector>

namespace imualign {

struct VirtualRigOptions {
    TableModelParams table;            // watchdog off by default: nobody misses a heartbeat in virtual time
    double tick_s = 1e-3;              // table model step
    int units = 4;
    SimUnitSpec unit;                  // farm seed, noise, spreads, rate (unit index is set per unit)
    int misalign_unit = -1;            // this unit drawn with misalign_unit_deg instead
    double misalign_unit_deg = 0;
    double latitude_deg = 45.0;
    double temperature_rise_c = 5.0;
    double temperature_tau_s = 600.0;
    double burst_s = 0.002;            // frames are delivered in bursts of this length
    double operator_s = 0.0;           // how long a remount takes
    // A starved reader: every stall_every_s, nothing arrives for stall_s; what
    // was sent meanwhile arrives at once when the stall ends (arrival stamps late).
    double stall_every_s = 0;
    double stall_s = 0;
    // Faults (times from the first motion command / from the start of the world).
    double drive_fault_after_s = -1;   // after the first nonzero rate command
    double estop_at_s = -1;            // world time
    int unplug_unit = -1;
    double unplug_at_s = 0;            // world time
    bool operator_aborts = false;      // the operator presses Abort at the first prompt
    // A two-axis table (table.axes is then 2): the true geometry the units
    // sense; the station may declare another (an undeclared non-orthogonality).
    // The fixture sits on the inner axis: no mount, a mount prompt is refused.
    std::optional<TableGeometry> geometry;
    int drive_fault_axis = 0;          // the axis drive_fault_after_s trips
    // A temperature chamber around the fixture; empty: none (the ChamberPort
    // calls then fail). unit_tau_s: one time constant per unit, or one for all.
    std::optional<ChamberModelParams> chamber;
    double chamber_safe_c = 23.0;      // safeState()'s set point
    double chamber_alarm_at_s = -1;    // world time: the controller raises an alarm (and stops)
    double chamber_door_open_at_s = -1;  // world time: the chamber door opens

    VirtualRigOptions();
};

class VirtualRig final : public TablePort, public SamplePort, public ClockPort, public OperatorPort, public ChamberPort {
public:
    explicit VirtualRig(VirtualRigOptions options);
    ~VirtualRig() override;

    // TablePort
    PortStatus connect(TableInfo &info) override;
    PortStatus enable() override;
    PortStatus commandRate(double rate_dps, double accel_dps2) override;
    PortStatus read(TableReading &out) override;
    PortStatus stopAll() override;
    void setRunActive(bool) override {}
    PortStatus enableAxis(int axis) override;
    PortStatus commandAxisRate(int axis, double rate_dps, double accel_dps2) override;
    PortStatus moveAxisTo(int axis, double position_deg, double move_rate_dps, double accel_dps2) override;
    PortStatus readAxis(int axis, TableReading &out) override;
    // SamplePort
    int units() const override { return int(units_.size()); }
    void take(int unit, std::vector<ImuSample> &out) override;
    UnitHealth health(int unit) const override;
    // ClockPort
    std::int64_t nowNs() override { return now_ns_; }
    void sleepUntilNs(std::int64_t t_ns) override;
    // OperatorPort
    bool prompt(const OperatorPrompt &prompt) override;
    // ChamberPort (fails without VirtualRigOptions::chamber)
    PortStatus connect(ChamberInfo &info) override;
    PortStatus commandSetPoint(double set_point_c, double ramp_c_per_min) override;
    PortStatus setRunning(bool run) override;
    PortStatus read(ChamberReading &out) override;
    PortStatus safeState() override;

    const ImuTruth &truth(int unit) const;
    const TableModel &table() const { return table_; }
    double worldTimeS() const { return double(now_ns_) * 1e-9; }
    int stopCalls() const { return stop_calls_; }
    int prompts() const { return prompts_; }
    const ChamberModel *chamber() const { return chamber_ ? &*chamber_ : nullptr; }
    ChamberModel *chamberModel() { return chamber_ ? &*chamber_ : nullptr; }  // faults at a moment of the test's choosing
    int safeStateCalls() const { return safe_state_calls_; }
    int setPointCommands() const { return set_point_commands_; }

private:
    struct Unit;
    void advanceTo(std::int64_t t_ns);
    double unitTemperatureC(int unit, double t_s) const;
    PortStatus noChamber() const;

    VirtualRigOptions o_;
    TableModel table_;
    std::vector<std::unique_ptr<Unit>> units_;
    Eigen::Matrix3d table_R_fixture_ = Eigen::Matrix3d::Identity();
    std::int64_t now_ns_ = 0;
    double table_time_s_ = 0;
    double next_burst_s_ = 0;
    double first_motion_s_ = -1;
    bool drive_fault_done_ = false;
    bool estop_done_ = false;
    int stop_calls_ = 0;
    int prompts_ = 0;
    std::optional<ChamberModel> chamber_;
    bool chamber_alarm_done_ = false;
    bool chamber_door_done_ = false;
    int safe_state_calls_ = 0;
    int set_point_commands_ = 0;
};

}  // namespace imualign
