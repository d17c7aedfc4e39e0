#pragma once
// The rate table as the run engine sees it: no Modbus, no threads. One to
// three axes, addressed by index. Every call is synchronous, returns within
// its implementation's documented deadline, and reports failure as a value.
// Rates in deg/s, accelerations in deg/s^2, angles in deg.

#include "imualign/core/run_ports.h"
#include "imualign/devices/device_error.h"

#include <string>

namespace imualign::devices {

struct TableIdentity {
    int model_id = -1;          // -1: the map has no model register
    int firmware_version = -1;  // -1: the map has no firmware register
    int axes = 1;
    std::string map_name;
};

// The state of one axis as the controller reports it: core's TableReading
// (one vocabulary for the engine, the device layer and the CLI; its alarm()
// is the one wording of e-stop, interlock, fault and watchdog).
using TableState = TableReading;

// What the station allows, from its configuration. A command outside these is
// refused before anything is sent.
struct TableLimits {
    double max_rate_dps = 0;     // > 0
    double max_accel_dps2 = 0;   // > 0
    double imu_range_dps = 0;    // > 0: the unit under test must not saturate
    double effectiveMaxRateDps() const { return max_rate_dps < imu_range_dps ? max_rate_dps : imu_range_dps; }
};

// "enabled in-motion at-rate" (or "disabled"): the state's flags in words.
std::string stateFlags(const TableState &s);
// "rate 0.0000 deg/s, position 0.0000 deg, disabled, fault code 0".
std::string describeState(const TableState &s);

// Checks a rate command against the limits (Code::Refused, naming the limit).
Status checkRateCommand(const TableLimits &limits, double rate_dps, double accel_dps2);
Status checkMoveCommand(const TableLimits &limits, double position_deg, double move_rate_dps, double accel_dps2);

class RateTable {
public:
    virtual ~RateTable() = default;

    virtual Outcome<TableIdentity> connect() = 0;   // connect and identify
    virtual void disconnect() = 0;                  // stops first if motion was commanded
    virtual bool isConnected() const = 0;
    virtual int axes() const = 0;

    virtual Status enable(int axis) = 0;
    virtual Status disable(int axis) = 0;
    virtual Status commandRate(int axis, double rate_dps, double accel_dps2) = 0;
    virtual Status moveTo(int axis, double position_deg, double move_rate_dps, double accel_dps2) = 0;
    virtual Status stop(int axis) = 0;                // controlled stop
    virtual Status emergencyStop() = 0;               // all axes
    virtual Status resetFault(int axis) = 0;
    virtual Outcome<TableState> readState(int axis) = 0;

    // While a run is active the implementation writes the heartbeat
    // periodically, so the controller's watchdog stays quiet.
    virtual Status setRunActive(bool active) = 0;
    virtual Status keepAlive() = 0;                   // one heartbeat now

    // Stops every axis, then disables them when the station is configured to.
    // Returns the first error but always tries every axis.
    virtual Status stopAll() = 0;
};

}  // namespace imualign::devices
