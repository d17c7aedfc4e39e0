#include "imualign/core/table_model.h"

#include "imualign/core/errors.h"
#include "imualign/core/units.h"

#include <algorithm>
#include <cmath>

namespace imualign {

namespace {

double wrap360(double deg)
{
    double w = std::fmod(deg, 360.0);
    if (w < 0)
        w += 360.0;
    return w;
}

// Signed shortest distance from `from` to `to` in degrees, in (-180, 180].
double shortestDeg(double from, double to)
{
    double d = std::fmod(to - from, 360.0);
    if (d > 180.0)
        d -= 360.0;
    if (d <= -180.0)
        d += 360.0;
    return d;
}

double approach(double value, double target, double max_step)
{
    if (target > value)
        return std::min(target, value + max_step);
    return std::max(target, value - max_step);
}

}  // namespace

TableModel::TableModel(const TableModelParams &params) : params_(params), rng_(params.seed)
{
    require(params.axes >= 1 && params.axes <= 3, "axes", params.axes, "must be 1, 2 or 3");
    require(params.axis.max_accel_dps2 > 0, "max_accel_dps2", params.axis.max_accel_dps2, "must be > 0");
    require(params.axis.estop_decel_dps2 > 0, "estop_decel_dps2", params.axis.estop_decel_dps2, "must be > 0");
    require(params.watchdog_timeout_s >= 0, "watchdog_timeout_s", params.watchdog_timeout_s, "must be >= 0");
    axes_.resize(static_cast<size_t>(params.axes));
}

const AxisState &TableModel::axis(int index) const
{
    require(index >= 0 && index < axes(), "axis", index, "out of range");
    return axes_[static_cast<size_t>(index)].s;
}

CommandResult TableModel::checkMotion(int axis) const
{
    if (axis < 0 || axis >= axes())
        return CommandResult::BadAxis;
    const AxisState &s = axes_[static_cast<size_t>(axis)].s;
    if (s.estop)
        return CommandResult::EStop;
    if (s.fault)
        return CommandResult::Faulted;
    if (door_open_)
        return CommandResult::DoorOpen;
    if (!s.enabled)
        return CommandResult::NotEnabled;
    return CommandResult::Accepted;
}

CommandResult TableModel::enable(int axis)
{
    if (axis < 0 || axis >= axes())
        return CommandResult::BadAxis;
    AxisState &s = axes_[static_cast<size_t>(axis)].s;
    if (s.estop)
        return CommandResult::EStop;
    if (s.fault)
        return CommandResult::Faulted;
    s.enabled = true;
    heartbeat();
    return CommandResult::Accepted;
}

CommandResult TableModel::disable(int axis)
{
    if (axis < 0 || axis >= axes())
        return CommandResult::BadAxis;
    Internal &a = axes_[static_cast<size_t>(axis)];
    // Torque off while turning would let the table coast; the drive brakes first.
    a.s.enabled = false;
    if (a.s.mode != AxisMode::Idle || a.s.rate_dps != 0.0)
        a.s.mode = AxisMode::Stopping;
    return CommandResult::Accepted;
}

CommandResult TableModel::commandRate(int axis, double rate_dps, double accel_dps2)
{
    if (const CommandResult r = checkMotion(axis); r != CommandResult::Accepted)
        return r;
    if (!std::isfinite(rate_dps) || !std::isfinite(accel_dps2) || accel_dps2 <= 0)
        return CommandResult::BadValue;
    Internal &a = axes_[static_cast<size_t>(axis)];
    if (a.s.mode != AxisMode::Rate || a.s.command_rate_dps != rate_dps)
        a.settled_s = 0;
    a.s.mode = AxisMode::Rate;
    a.s.command_rate_dps = rate_dps;
    a.s.accel_limit_dps2 = std::min(accel_dps2, params_.axis.max_accel_dps2);
    a.s.in_position = false;
    a.s.watchdog_tripped = false;
    heartbeat();
    return CommandResult::Accepted;
}

CommandResult TableModel::moveTo(int axis, double position_deg, double move_rate_dps, double accel_dps2)
{
    if (const CommandResult r = checkMotion(axis); r != CommandResult::Accepted)
        return r;
    if (!std::isfinite(position_deg) || !std::isfinite(accel_dps2) || accel_dps2 <= 0)
        return CommandResult::BadValue;
    Internal &a = axes_[static_cast<size_t>(axis)];
    a.s.mode = AxisMode::Position;
    a.s.target_deg = wrap360(position_deg);
    a.s.command_rate_dps = std::fabs(move_rate_dps) > 0 ? std::fabs(move_rate_dps) : params_.axis.default_move_rate_dps;
    a.s.accel_limit_dps2 = std::min(accel_dps2, params_.axis.max_accel_dps2);
    a.s.at_rate = false;
    a.s.in_position = false;
    a.s.watchdog_tripped = false;
    a.settled_s = 0;
    heartbeat();
    return CommandResult::Accepted;
}

CommandResult TableModel::stop(int axis)
{
    if (axis < 0 || axis >= axes())
        return CommandResult::BadAxis;
    Internal &a = axes_[static_cast<size_t>(axis)];
    if (a.s.mode != AxisMode::Idle || a.s.rate_dps != 0.0)
        a.s.mode = AxisMode::Stopping;
    a.s.at_rate = false;
    return CommandResult::Accepted;
}

void TableModel::emergencyStop()
{
    for (Internal &a : axes_) {
        a.estop_pressed = true;
        a.s.estop = true;
        a.s.enabled = false;
        a.s.mode = AxisMode::Stopping;
        a.s.at_rate = false;
        a.s.in_position = false;
    }
}

void TableModel::releaseEStop()
{
    for (Internal &a : axes_)
        a.estop_pressed = false;
}

CommandResult TableModel::resetFault(int axis)
{
    if (axis < 0 || axis >= axes())
        return CommandResult::BadAxis;
    Internal &a = axes_[static_cast<size_t>(axis)];
    if (a.estop_pressed)
        return CommandResult::EStop;
    a.s.estop = false;
    a.s.fault = false;
    a.s.fault_code = kFaultNone;
    a.s.watchdog_tripped = false;
    a.stalled_s = 0;
    return CommandResult::Accepted;
}

void TableModel::heartbeat() { since_heartbeat_s_ = 0; }

void TableModel::setDoorOpen(bool open)
{
    door_open_ = open;
    for (Internal &a : axes_) {
        a.s.door_open = open;
        if (open && (a.s.mode == AxisMode::Rate || a.s.mode == AxisMode::Position))
            a.s.mode = AxisMode::Stopping;
    }
}

void TableModel::setStall(int axis, bool stalled)
{
    require(axis >= 0 && axis < axes(), "axis", axis, "out of range");
    axes_[static_cast<size_t>(axis)].stalled = stalled;
}

void TableModel::injectDriveFault(int axis, int code)
{
    require(axis >= 0 && axis < axes(), "axis", axis, "out of range");
    trip(axes_[static_cast<size_t>(axis)], code);
}

void TableModel::trip(Internal &a, int code)
{
    a.s.fault = true;
    a.s.fault_code = code;
    a.s.enabled = false;
    a.s.mode = AxisMode::Stopping;
    a.s.at_rate = false;
    a.s.in_position = false;
}

void TableModel::stepAxis(Internal &a, double dt_s)
{
    AxisState &s = a.s;
    const TableAxisParams &p = params_.axis;
    const double accel = s.accel_limit_dps2 > 0 ? s.accel_limit_dps2 : p.max_accel_dps2;
    double desired = 0;
    double limit = accel;
    bool snap_to_target = false;
    switch (s.mode) {
    case AxisMode::Idle:
        desired = 0;
        break;
    case AxisMode::Rate:
        desired = s.command_rate_dps;
        break;
    case AxisMode::Position: {
        const double err = shortestDeg(s.position_deg, s.target_deg);
        // Largest rate from which the axis can still brake to the target.
        const double v = std::min(s.command_rate_dps, std::sqrt(2.0 * accel * std::fabs(err)));
        desired = err >= 0 ? v : -v;
        // Inside the band and slow enough to stop within it: settle on the target.
        if (std::fabs(err) <= std::max(p.position_band_deg, std::fabs(s.rate_dps) * dt_s) &&
            std::fabs(s.rate_dps) <= std::sqrt(2.0 * accel * p.position_band_deg) + accel * dt_s)
            snap_to_target = true;
        break;
    }
    case AxisMode::Stopping:
        desired = 0;
        if (s.estop || s.fault)
            limit = p.estop_decel_dps2;
        break;
    }

    const double old_rate = s.rate_dps;
    if (a.stalled) {
        s.rate_dps = 0;
        a.stalled_s = (desired != 0.0) ? a.stalled_s + dt_s : 0.0;
        if (a.stalled_s > p.stall_fault_s && !s.fault)
            trip(a, kFaultFollowingError);
    } else if (snap_to_target) {
        s.rate_dps = 0;
        s.position_deg = s.target_deg;
    } else {
        s.rate_dps = approach(s.rate_dps, desired, limit * dt_s);
    }
    if (!snap_to_target)
        s.position_deg = wrap360(s.position_deg + 0.5 * (old_rate + s.rate_dps) * dt_s);

    if (std::fabs(s.rate_dps) > p.overspeed_dps && !s.fault)
        trip(a, kFaultOverspeed);
    if (s.mode == AxisMode::Stopping && s.rate_dps == 0.0)
        s.mode = AxisMode::Idle;

    if (s.mode == AxisMode::Rate && std::fabs(s.rate_dps - s.command_rate_dps) < p.settle_band_dps)
        a.settled_s += dt_s;
    else if (s.mode != AxisMode::Position)
        a.settled_s = 0;
    s.at_rate = s.mode == AxisMode::Rate && a.settled_s >= p.settle_time_s;
    if (s.mode == AxisMode::Position && snap_to_target)
        a.settled_s += dt_s;
    s.in_position = s.mode == AxisMode::Position && snap_to_target && a.settled_s >= p.settle_time_s;
    s.in_motion = std::fabs(s.rate_dps) > p.motion_threshold_dps;

    double measured = s.rate_dps;
    if (p.ripple_dps != 0.0)
        measured += p.ripple_dps * std::sin(p.ripple_cycles_per_rev * units::degToRad(s.position_deg));
    if (p.noise_dps > 0.0)
        measured += p.noise_dps * noise_(rng_);
    s.measured_rate_dps = measured;
}

void TableModel::step(double dt_s)
{
    require(dt_s > 0 && std::isfinite(dt_s), "dt_s", dt_s, "must be > 0");
    time_s_ += dt_s;
    bool active = false;
    for (const Internal &a : axes_)
        active = active || a.s.mode == AxisMode::Rate || a.s.mode == AxisMode::Position;
    if (active && params_.watchdog_timeout_s > 0) {
        since_heartbeat_s_ += dt_s;
        if (since_heartbeat_s_ > params_.watchdog_timeout_s) {
            for (Internal &a : axes_) {
                if (a.s.mode == AxisMode::Rate || a.s.mode == AxisMode::Position) {
                    a.s.mode = AxisMode::Stopping;
                    a.s.watchdog_tripped = true;
                }
            }
        }
    } else {
        since_heartbeat_s_ = 0;
    }
    for (Internal &a : axes_)
        stepAxis(a, dt_s);
}

}  // namespace imualign
