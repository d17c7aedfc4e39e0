#include "imualign/devices/rate_table.h"

#include "imualign/core/errors.h"

#include <cmath>

namespace imualign::devices {

namespace {

DeviceError refused(const std::string &text) { return DeviceError{DeviceError::Code::Refused, text, "station limits"}; }

}  // namespace

std::string stateFlags(const TableState &s)
{
    std::string f;
    auto add = [&](bool on, const char *name) {
        if (!on)
            return;
        if (!f.empty())
            f.append(" ");
        f.append(name);  // (append: GCC 12 warns falsely on an operator+ chain here)
    };
    add(s.enabled, "enabled");
    add(s.in_motion, "in-motion");
    add(s.at_rate, "at-rate");
    add(s.in_position, "in-position");
    add(s.fault, "FAULT");
    add(s.estop, "E-STOP");
    add(s.door_open, "DOOR-OPEN");
    add(s.watchdog, "WATCHDOG-STOP");
    return f.empty() ? "disabled" : f;
}

std::string describeState(const TableState &s)
{
    return "rate " + formatFixed(s.measured_rate_dps, 4) + " deg/s, position " + formatFixed(s.position_deg, 4) + " deg, " +
           stateFlags(s) + ", fault code " + std::to_string(s.fault_code);
}

Status checkRateCommand(const TableLimits &limits, double rate_dps, double accel_dps2)
{
    if (!std::isfinite(rate_dps))
        return refused("rate is not a finite number");
    if (std::fabs(rate_dps) > limits.max_rate_dps)
        return refused("rate " + formatNumber(rate_dps) + " deg/s exceeds the table limit max_rate_dps " +
                       formatNumber(limits.max_rate_dps));
    if (std::fabs(rate_dps) > limits.imu_range_dps)
        return refused("rate " + formatNumber(rate_dps) + " deg/s exceeds the IMU measurement range imu_range_dps " +
                       formatNumber(limits.imu_range_dps));
    if (!(accel_dps2 > 0) || !std::isfinite(accel_dps2))
        return refused("acceleration " + formatNumber(accel_dps2) + " deg/s^2 must be > 0");
    if (accel_dps2 > limits.max_accel_dps2)
        return refused("acceleration " + formatNumber(accel_dps2) + " deg/s^2 exceeds max_accel_dps2 " +
                       formatNumber(limits.max_accel_dps2));
    return ok();
}

Status checkMoveCommand(const TableLimits &limits, double position_deg, double move_rate_dps, double accel_dps2)
{
    if (!std::isfinite(position_deg))
        return refused("position is not a finite number");
    if (!(move_rate_dps > 0))
        return refused("move rate " + formatNumber(move_rate_dps) + " deg/s must be > 0");
    return checkRateCommand(limits, move_rate_dps, accel_dps2);
}

}  // namespace imualign::devices
