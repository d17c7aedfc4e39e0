// The register half of the simulated controller: serving the register map
// from the table model, executing writes, and the fault-injection registers.
#include "sim_controller_impl.h"

#include "imualign/devices/register_codec.h"
#include "imualign/devices/sim_registers.h"

#include <algorithm>
#include <set>
#include <cmath>

namespace imualign::devices {

std::vector<std::uint16_t> SimController::Impl::readWords(const RegisterSpec &s, int axis) const
{
    const int a = opt.map.address(s, axis);
    std::vector<std::uint16_t> w(size_t(s.words()));
    for (int i = 0; i < s.words(); ++i) {
        switch (s.kind) {
        case RegisterKind::Holding: w[size_t(i)] = mapping->tab_registers[a + i]; break;
        case RegisterKind::Input: w[size_t(i)] = mapping->tab_input_registers[a + i]; break;
        case RegisterKind::Coil: w[size_t(i)] = mapping->tab_bits[a + i]; break;
        case RegisterKind::Discrete: w[size_t(i)] = mapping->tab_input_bits[a + i]; break;
        }
    }
    return w;
}

void SimController::Impl::writeWords(const RegisterSpec &s, int axis, const std::vector<std::uint16_t> &w)
{
    const int a = opt.map.address(s, axis);
    for (int i = 0; i < s.words(); ++i) {
        switch (s.kind) {
        case RegisterKind::Holding: mapping->tab_registers[a + i] = w[size_t(i)]; break;
        case RegisterKind::Input: mapping->tab_input_registers[a + i] = w[size_t(i)]; break;
        case RegisterKind::Coil: mapping->tab_bits[a + i] = std::uint8_t(w[size_t(i)] != 0); break;
        case RegisterKind::Discrete: mapping->tab_input_bits[a + i] = std::uint8_t(w[size_t(i)] != 0); break;
        }
    }
}

void SimController::Impl::publish()
{
    const RegisterMap &m = opt.map;
    auto put = [&](const char *name, int axis, double value) {
        if (const RegisterSpec *s = m.find(name)) {
            if (auto w = encodeValue(*s, value))
                writeWords(*s, axis, w.value());
        }
    };
    put(fn::kModelId, 0, sim::kModelId);
    put(fn::kFirmware, 0, sim::kFirmwareVersion);
    for (int axis = 0; axis < model.axes(); ++axis) {
        const AxisState &st = model.axis(axis);
        put(fn::kMeasuredRate, axis, st.measured_rate_dps);
        // Position register rounds to its resolution; keep it inside [0, 360).
        put(fn::kPosition, axis, st.position_deg);
        const RegisterSpec &status = m.at(fn::kStatus);
        std::uint32_t bits = 0;
        auto flag = [&](const char *bit, bool on) {
            const auto it = status.bits.find(bit);
            if (it != status.bits.end() && on)
                bits |= 1u << it->second;
        };
        flag("enabled", st.enabled);
        flag("in_motion", st.in_motion);
        flag("at_rate", st.at_rate);
        flag("in_position", st.in_position);
        flag("fault", st.fault);
        flag("estop", st.estop);
        flag("door_open", st.door_open);
        flag("watchdog", st.watchdog_tripped);
        writeWords(status, axis, encodeRaw(status, bits));
        put(fn::kFaultCode, axis, st.fault_code);
        // A real drive shows its enable state on the enable coil too.
        if (const RegisterSpec *en = m.find(fn::kServoEnable); en && en->kind == RegisterKind::Coil)
            writeWords(*en, axis, {std::uint16_t(st.enabled)});
    }
}

void SimController::Impl::tick(double dt_s)
{
    const double step = 1.0 / opt.tick_hz;
    while (dt_s > 1e-12) {
        const double h = std::min(step, dt_s);
        model.step(h);
        dt_s -= h;
    }
    for (int axis = 0; axis < model.axes(); ++axis)
        if (enable_at_s[size_t(axis)] >= 0 && model.time_s() >= enable_at_s[size_t(axis)])
            completeEnable(axis);
    if (drive_fault_at_s >= 0 && model.time_s() >= drive_fault_at_s) {
        model.injectDriveFault(0, kFaultDrive);
        drive_fault_at_s = -2;  // once
    }
    if (estop_at_s >= 0 && model.time_s() >= estop_at_s) {
        model.emergencyStop();
        estop_at_s = -2;  // once
    }
    publish();
}

bool SimController::Impl::applyFaultRegister(int address, std::uint16_t v)
{
    switch (address) {
    case sim::kFaultReplyDelayMs: reply_delay_ms = v; return true;
    case sim::kFaultDropReplies: drop_count = v; return true;
    case sim::kFaultExceptionCode: exception_code = v; return true;
    case sim::kFaultExceptionCount: exception_count = v; return true;
    case sim::kFaultEStop:
        if (v)
            model.emergencyStop();
        else
            model.releaseEStop();
        return true;
    case sim::kFaultDoorOpen: model.setDoorOpen(v != 0); return true;
    case sim::kFaultStallAxis:
        for (int a = 0; a < model.axes(); ++a)
            model.setStall(a, v == a + 1);
        return true;
    case sim::kFaultDriveFault:
        if (v >= 1 && v <= model.axes())
            model.injectDriveFault(v - 1, kFaultDrive);
        return true;
    case sim::kSimMount: return true;  // kept in the table for the IMU simulator
    default: return false;
    }
}

bool SimController::Impl::touched(const RegisterSpec &s, int axis, bool bits, int address, int count) const
{
    const bool isBits = s.kind == RegisterKind::Coil;
    if (isBits != bits || (s.kind != RegisterKind::Holding && s.kind != RegisterKind::Coil))
        return false;
    const int lo = opt.map.address(s, axis), hi = lo + s.words();
    return lo < address + count && address < hi;
}

void SimController::Impl::writeSetpoints(int axis, bool bits, int address, int count)
{
    const RegisterMap &m = opt.map;
    SimSetpoints &sp = setpoints[size_t(axis)];
    const AxisState &st = model.axis(axis);
    auto value = [&](const RegisterSpec &s) { return decodeValue(s, readWords(s, axis)); };
    bool rate_changed = false;
    if (const RegisterSpec *s = m.find(fn::kRateCommand); s && touched(*s, axis, bits, address, count)) {
        sp.rate_dps = value(*s);
        rate_changed = true;
    }
    if (const RegisterSpec *s = m.find(fn::kAccelLimit); s && touched(*s, axis, bits, address, count)) {
        sp.accel_dps2 = value(*s);
        rate_changed = true;
    }
    if (const RegisterSpec *s = m.find(fn::kPositionCommand); s && touched(*s, axis, bits, address, count))
        sp.position_deg = value(*s);
    if (const RegisterSpec *s = m.find(fn::kMoveRate); s && touched(*s, axis, bits, address, count))
        sp.move_rate_dps = value(*s);
    // A drive in rate mode follows a new set point at once; a velocity-mode
    // drive (keep_setpoint, or a map whose 'rate' action writes nothing)
    // follows it whenever enabled.
    const std::vector<ActionStep> *rate = m.action(act::kRate);
    const bool follows = opt.keep_setpoint || (rate && rate->empty());
    if (rate_changed && (st.mode == AxisMode::Rate || (follows && st.enabled && sp.rate_dps != 0)))
        model.commandRate(axis, sp.rate_dps, sp.accel_dps2 > 0 ? sp.accel_dps2 : opt.model.axis.max_accel_dps2);
}

void SimController::Impl::completeEnable(int axis)
{
    enable_at_s[size_t(axis)] = -1;
    if (model.enable(axis) != CommandResult::Accepted)
        return;
    const SimSetpoints &sp = setpoints[size_t(axis)];
    const std::vector<ActionStep> *rate = opt.map.action(act::kRate);
    // What makes a stale set point dangerous: the drive resumes it.
    if ((opt.keep_setpoint || (rate && rate->empty())) && sp.rate_dps != 0)
        model.commandRate(axis, sp.rate_dps, sp.accel_dps2 > 0 ? sp.accel_dps2 : opt.model.axis.max_accel_dps2);
}

CommandResult SimController::Impl::execute(int axis, const std::string &action)
{
    const SimSetpoints &sp = setpoints[size_t(axis)];
    const double accel = sp.accel_dps2 > 0 ? sp.accel_dps2 : opt.model.axis.max_accel_dps2;
    if (action == act::kEnable) {
        const AxisState &st = model.axis(axis);
        if (st.estop)
            return CommandResult::EStop;
        if (st.fault)
            return CommandResult::Faulted;
        if (opt.enable_delay_ms > 0 && !st.enabled) {
            if (enable_at_s[size_t(axis)] < 0)
                enable_at_s[size_t(axis)] = model.time_s() + opt.enable_delay_ms / 1000.0;
            return CommandResult::Accepted;
        }
        completeEnable(axis);
        return CommandResult::Accepted;
    }
    if (action == act::kDisable) {
        enable_at_s[size_t(axis)] = -1;
        return model.disable(axis);
    }
    if (action == act::kRate)
        return model.commandRate(axis, sp.rate_dps, accel);
    if (action == act::kPosition)
        return model.moveTo(axis, sp.position_deg, sp.move_rate_dps, accel);
    if (action == act::kStop)
        return model.stop(axis);
    if (action == act::kEStop) {
        model.emergencyStop();
        return CommandResult::Accepted;
    }
    if (action == act::kReset)
        return model.resetFault(axis);
    return CommandResult::BadValue;
}

// Executes every action whose first write this request made. A write to an
// action's register with a value no action has (other than 0, "no
// command") is an illegal data value.
int SimController::Impl::runActions(int axis, bool bits, int address, int count, bool *motion)
{
    const RegisterMap &m = opt.map;
    int exception = 0;
    std::set<std::string> written, matched;
    for (const auto &[name, steps] : m.actions) {
        if (steps.empty() || name == act::kHeartbeat)
            continue;
        const ActionStep &trigger = steps.front();
        const RegisterSpec &s = m.at(trigger.function);
        if (!touched(s, axis, bits, address, count))
            continue;
        written.insert(trigger.function);
        if (decodeValue(s, readWords(s, axis)) != trigger.value)
            continue;
        matched.insert(trigger.function);
        const CommandResult r = execute(axis, name);
        if (r != CommandResult::Accepted)
            exception = MODBUS_EXCEPTION_SLAVE_OR_SERVER_FAILURE;
        else if (name == act::kRate || name == act::kPosition)
            *motion = true;
        // A command coil is a push button: it reads 0 again once taken.
        if (s.kind == RegisterKind::Coil && trigger.function != fn::kServoEnable)
            writeWords(s, axis, {0});
    }
    for (const std::string &f : written) {
        const RegisterSpec &s = m.at(f);
        if (!matched.count(f) && decodeValue(s, readWords(s, axis)) != 0 && !exception)
            exception = MODBUS_EXCEPTION_ILLEGAL_DATA_VALUE;
    }
    return exception;
}

int SimController::Impl::onWrite(bool bits, int address, int count)
{
    for (int a = address; a < address + count; ++a)
        if (!bits && a >= sim::kFaultBase && a < sim::kFaultEnd)
            applyFaultRegister(a, mapping->tab_registers[a]);
    const bool first_motion = drive_fault_at_s == -1;
    const bool first_motion_estop = estop_at_s == -1;
    int exception = 0;
    for (int axis = 0; axis < model.axes(); ++axis) {
        // Set points first, then enable and command, whatever their address order.
        writeSetpoints(axis, bits, address, count);
        bool motion = false;
        if (const int e = runActions(axis, bits, address, count, &motion); e && !exception)
            exception = e;
        if (motion && !exception) {
            if (first_motion && opt.drive_fault_after_s >= 0)
                drive_fault_at_s = model.time_s() + opt.drive_fault_after_s;
            if (first_motion_estop && opt.estop_after_s >= 0)
                estop_at_s = model.time_s() + opt.estop_after_s;
        }
    }
    if (const std::vector<ActionStep> *hb = opt.map.action(act::kHeartbeat); hb && !hb->empty())
        if (touched(opt.map.at(hb->front().function), 0, bits, address, count)) {
            model.heartbeat();
            ++heartbeat_count;
        }
    publish();
    return exception;
}

}  // namespace imualign::devices
