#pragma once
// Physical model of a rate table: one to three axes, each an acceleration-
// limited servo with rate and position modes, plus the controller behaviour a
// real drive shows (settling before "at rate", a heartbeat watchdog, overspeed
// and following-error faults, e-stop and door interlock).
//
// Pure and deterministic: no I/O, no clock, no threads. The caller steps it by
// a time delta. The simulated controller (devices/sim) and the simulated IMUs
// both read the same instance, so the gyros sense exactly this motion: use
// AxisState::rate_dps / position_deg (the true motion); measured_rate_dps is
// what the table's encoder reports (true rate + ripple + noise).
// Units: deg, deg/s, deg/s^2, seconds.

#include <cstdint>
#include <random>
#include <vector>

namespace imualign {

struct TableAxisParams {
    double max_accel_dps2 = 500.0;     // the drive never accelerates harder than this
    double overspeed_dps = 1000.0;     // |true rate| above this -> fault kFaultOverspeed
    double settle_band_dps = 0.05;     // at-rate: |rate - command| below this ...
    double settle_time_s = 0.1;        // ... continuously for this long
    double position_band_deg = 0.01;   // in-position: |error| below this and stopped
    double default_move_rate_dps = 30.0;
    double estop_decel_dps2 = 5000.0;  // e-stop and drive faults brake this hard
    double motion_threshold_dps = 0.01;  // "in motion" above this |rate|
    double stall_fault_s = 0.3;        // commanded motion but shaft stuck this long -> following error
    double ripple_dps = 0.0;           // encoder ripple amplitude on the measured rate
    double ripple_cycles_per_rev = 1.0;
    double noise_dps = 0.0;            // white noise (1 sigma) on the measured rate
};

struct TableModelParams {
    int axes = 1;                      // 1..3
    TableAxisParams axis;
    double watchdog_timeout_s = 0.5;   // heartbeat silence that stops the table; 0 = off
    std::uint64_t seed = 1;            // measurement noise
};

enum class AxisMode { Idle, Rate, Position, Stopping };

// Fault codes reported by the controller (fault_code register).
inline constexpr int kFaultNone = 0;
inline constexpr int kFaultOverspeed = 1;
inline constexpr int kFaultFollowingError = 2;
inline constexpr int kFaultDrive = 3;       // injected drive fault (amplifier, encoder ...)

struct AxisState {
    double rate_dps = 0;               // true rate
    double position_deg = 0;           // true position, wrapped to [0, 360)
    double measured_rate_dps = 0;      // encoder rate: true + ripple + noise
    double command_rate_dps = 0;       // active rate set point (rate mode)
    double accel_limit_dps2 = 0;       // active acceleration limit
    double target_deg = 0;             // position mode target
    AxisMode mode = AxisMode::Idle;
    bool enabled = false;
    bool in_motion = false;
    bool at_rate = false;
    bool in_position = false;
    bool fault = false;
    bool estop = false;
    bool door_open = false;
    bool watchdog_tripped = false;
    int fault_code = kFaultNone;
};

// Why a command was not accepted by the controller.
enum class CommandResult { Accepted, NotEnabled, Faulted, EStop, DoorOpen, BadAxis, BadValue };

class TableModel {
public:
    explicit TableModel(const TableModelParams &params);

    int axes() const { return static_cast<int>(axes_.size()); }
    const TableModelParams &params() const { return params_; }
    const AxisState &axis(int index) const;
    double time_s() const { return time_s_; }

    CommandResult enable(int axis);
    CommandResult disable(int axis);
    // Rate mode: ramps to rate_dps at min(accel_dps2, max_accel). accel > 0.
    CommandResult commandRate(int axis, double rate_dps, double accel_dps2);
    // Position mode: trapezoidal move to position_deg (shortest way) at move_rate_dps.
    CommandResult moveTo(int axis, double position_deg, double move_rate_dps, double accel_dps2);
    CommandResult stop(int axis);      // controlled stop at the active acceleration limit
    void emergencyStop();              // all axes: brake at estop_decel, disable, latch e-stop
    void releaseEStop();               // the e-stop button pulled out again (the latch stays until reset)
    CommandResult resetFault(int axis);  // clears fault / e-stop latch / watchdog flag when safe
    void heartbeat();                  // the station is alive

    // Fault injection (the simulator's fault registers and options).
    void setDoorOpen(bool open);       // interlock: controlled stop, commands refused while open
    void setStall(int axis, bool stalled);  // shaft blocked: no motion, following error later
    void injectDriveFault(int axis, int code);

    void step(double dt_s);            // dt_s > 0

private:
    struct Internal {
        AxisState s;
        double settled_s = 0;
        double stalled_s = 0;
        bool stalled = false;
        bool estop_pressed = false;
    };
    void trip(Internal &a, int code);
    void stepAxis(Internal &a, double dt_s);
    CommandResult checkMotion(int axis) const;

    TableModelParams params_;
    std::vector<Internal> axes_;
    double time_s_ = 0;
    double since_heartbeat_s_ = 0;
    bool door_open_ = false;
    std::mt19937_64 rng_;
    std::normal_distribution<double> noise_{0.0, 1.0};
};

}  // namespace imualign
