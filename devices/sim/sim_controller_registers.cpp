// The register half of the simulated controller: serving the register map
// from the table model, executing writes, and the fault-injection registers.
#include "sim_controller_impl.h"

#include "imualign/devices/register_codec.h"
#include "imualign/devices/sim_registers.h"

#include <algorithm>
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
        const RegisterSpec &en = m.at(fn::kServoEnable);
        if (en.kind == RegisterKind::Coil)
            writeWords(en, axis, {std::uint16_t(st.enabled)});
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

int SimController::Impl::onWrite(bool bits, int address, int count)
{
    int exception = 0;
    for (int a = address; a < address + count; ++a)
        if (!bits && a >= sim::kFaultBase && a < sim::kFaultEnd)
            applyFaultRegister(a, mapping->tab_registers[a]);
    const RegisterMap &m = opt.map;
    auto touched = [&](const RegisterSpec &s, int axis) {
        const bool isBits = s.kind == RegisterKind::Coil;
        if (isBits != bits || (s.kind != RegisterKind::Holding && s.kind != RegisterKind::Coil))
            return false;
        const int lo = m.address(s, axis), hi = lo + s.words();
        return lo < address + count && address < hi;
    };
    auto value = [&](const RegisterSpec &s, int axis) { return decodeValue(s, readWords(s, axis)); };
    const bool first_motion = drive_fault_at_s == -1;
    const bool first_motion_estop = estop_at_s == -1;
    bool motion = false;
    for (int axis = 0; axis < model.axes(); ++axis) {
        SimSetpoints &sp = setpoints[size_t(axis)];
        const AxisState &st = model.axis(axis);
        // Set points first, then enable and command, whatever their address order.
        bool rate_changed = false;
        if (const RegisterSpec &s = m.at(fn::kRateCommand); touched(s, axis)) {
            sp.rate_dps = value(s, axis);
            rate_changed = true;
        }
        if (const RegisterSpec &s = m.at(fn::kAccelLimit); touched(s, axis)) {
            sp.accel_dps2 = value(s, axis);
            rate_changed = true;
        }
        if (const RegisterSpec &s = m.at(fn::kPositionCommand); touched(s, axis))
            sp.position_deg = value(s, axis);
        if (const RegisterSpec *s = m.find(fn::kMoveRate); s && touched(*s, axis))
            sp.move_rate_dps = value(*s, axis);
        // A drive in rate mode follows a new set point at once.
        if (rate_changed && st.mode == AxisMode::Rate)
            model.commandRate(axis, sp.rate_dps, sp.accel_dps2 > 0 ? sp.accel_dps2 : opt.model.axis.max_accel_dps2);
        if (const RegisterSpec &s = m.at(fn::kServoEnable); touched(s, axis)) {
            const CommandResult r = value(s, axis) != 0 ? model.enable(axis) : model.disable(axis);
            if (r != CommandResult::Accepted)
                exception = MODBUS_EXCEPTION_SLAVE_OR_SERVER_FAILURE;
        }
        if (const RegisterSpec &s = m.at(fn::kCommand); touched(s, axis)) {
            const auto code = int(decodeRaw(s, readWords(s, axis)));
            std::string name;
            for (const auto &[n, v] : s.values)
                if (v == code)
                    name = n;
            CommandResult r = CommandResult::BadValue;
            const double accel = sp.accel_dps2 > 0 ? sp.accel_dps2 : opt.model.axis.max_accel_dps2;
            if (name == "rate") {
                r = model.commandRate(axis, sp.rate_dps, accel);
                motion = true;
            } else if (name == "position") {
                r = model.moveTo(axis, sp.position_deg, sp.move_rate_dps, accel);
                motion = true;
            } else if (name == "stop") {
                r = model.stop(axis);
            } else if (name == "estop") {
                model.emergencyStop();
                r = CommandResult::Accepted;
            } else if (name == "reset") {
                r = model.resetFault(axis);
            } else if (code == 0) {
                r = CommandResult::Accepted;  // "no command"
            }
            if (r != CommandResult::Accepted)
                exception = code == 0 || name.empty() ? MODBUS_EXCEPTION_ILLEGAL_DATA_VALUE
                                                      : MODBUS_EXCEPTION_SLAVE_OR_SERVER_FAILURE;
            else if (motion) {
                if (first_motion && opt.drive_fault_after_s >= 0)
                    drive_fault_at_s = model.time_s() + opt.drive_fault_after_s;
                if (first_motion_estop && opt.estop_after_s >= 0)
                    estop_at_s = model.time_s() + opt.estop_after_s;
            }
        }
    }
    if (const RegisterSpec &s = m.at(fn::kHeartbeat); touched(s, 0)) {
        model.heartbeat();
        ++heartbeat_count;
    }
    publish();
    return exception;
}

}  // namespace imualign::devices
