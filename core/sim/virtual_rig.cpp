#include "imualign/core/virtual_rig.h"

#include "imualign/core/errors.h"

#include <cmath>
#include <string>

namespace imualign {

VirtualRigOptions::VirtualRigOptions()
{
    table.watchdog_timeout_s = 0;
}

namespace {
std::optional<ChamberModel> chamberFor(const VirtualRigOptions &o)
{
    if (!o.chamber)
        return std::nullopt;
    ChamberModelParams p = *o.chamber;
    if (p.unit_tau_s.size() == 1 && o.units > 1)
        p.unit_tau_s.assign(std::size_t(o.units), p.unit_tau_s.front());
    require(int(p.unit_tau_s.size()) == o.units, "virtual rig chamber unit_tau_s", double(p.unit_tau_s.size()),
            "must name one time constant per unit (" + std::to_string(o.units) + ") or one for all");
    return ChamberModel(p);
}

TableModelParams tableParams(const VirtualRigOptions &o)
{
    TableModelParams p = o.table;
    if (o.geometry)
        p.axes = 2;
    return p;
}
}  // namespace

struct VirtualRig::Unit {
    std::unique_ptr<ImuModel> model;
    BinaryFrameDecoder decoder;
    std::vector<ImuSample> pending;
    std::uint64_t generated = 0;
    bool vanished = false;
};

VirtualRig::VirtualRig(VirtualRigOptions options) : o_(std::move(options)), table_(tableParams(o_)), chamber_(chamberFor(o_))
{
    for (int k = 0; k < o_.units; ++k) {
        SimUnitSpec spec = o_.unit;
        spec.unit = k;
        if (k == o_.misalign_unit)
            spec.max_misalignment_deg = o_.misalign_unit_deg;
        auto u = std::make_unique<Unit>();
        u->model = std::make_unique<ImuModel>(simulatedUnitTruth(spec));
        units_.push_back(std::move(u));
    }
}

VirtualRig::~VirtualRig() = default;

const ImuTruth &VirtualRig::truth(int unit) const { return units_.at(std::size_t(unit))->model->truth(); }

namespace {
std::string refusal(CommandResult r)
{
    switch (r) {
    case CommandResult::Accepted: return {};
    case CommandResult::NotEnabled: return "virtual table: refused, the axis is not enabled";
    case CommandResult::Faulted: return "virtual table: refused, the axis is faulted";
    case CommandResult::EStop: return "virtual table: refused, e-stop";
    case CommandResult::DoorOpen: return "virtual table: refused, door open";
    case CommandResult::BadAxis: return "virtual table: refused, bad axis";
    case CommandResult::BadValue: return "virtual table: refused, bad value";
    }
    return "virtual table: refused";
}
}  // namespace

PortStatus VirtualRig::connect(TableInfo &info)
{
    info.identity = "virtual rate table (core TableModel), " + std::to_string(table_.axes()) + " axis";
    info.axes = table_.axes();
    return PortStatus::success();
}

PortStatus VirtualRig::enable() { return enableAxis(0); }

PortStatus VirtualRig::enableAxis(int axis)
{
    const CommandResult r = table_.enable(axis);
    return r == CommandResult::Accepted ? PortStatus::success() : PortStatus::failure(refusal(r));
}

PortStatus VirtualRig::commandRate(double rate_dps, double accel_dps2) { return commandAxisRate(0, rate_dps, accel_dps2); }

PortStatus VirtualRig::commandAxisRate(int axis, double rate_dps, double accel_dps2)
{
    const CommandResult r = table_.commandRate(axis, rate_dps, accel_dps2);
    if (r != CommandResult::Accepted)
        return PortStatus::failure(refusal(r));
    if (rate_dps != 0 && first_motion_s_ < 0)
        first_motion_s_ = table_time_s_;
    return PortStatus::success();
}

PortStatus VirtualRig::moveAxisTo(int axis, double position_deg, double move_rate_dps, double accel_dps2)
{
    const CommandResult r = table_.moveTo(axis, position_deg, move_rate_dps, accel_dps2);
    return r == CommandResult::Accepted ? PortStatus::success() : PortStatus::failure(refusal(r));
}

PortStatus VirtualRig::read(TableReading &out) { return readAxis(0, out); }

PortStatus VirtualRig::readAxis(int axis, TableReading &out)
{
    if (axis < 0 || axis >= table_.axes())
        return PortStatus::failure(refusal(CommandResult::BadAxis));
    const AxisState &a = table_.axis(axis);
    out.measured_rate_dps = a.measured_rate_dps;
    out.position_deg = a.position_deg;
    out.enabled = a.enabled;
    out.in_motion = a.in_motion;
    out.fault = a.fault;
    out.estop = a.estop;
    out.door_open = a.door_open;
    out.watchdog = a.watchdog_tripped;
    out.fault_code = a.fault_code;
    out.in_position = a.in_position;
    out.at_rate = a.at_rate;
    return PortStatus::success();
}

PortStatus VirtualRig::stopAll()
{
    ++stop_calls_;
    for (int axis = 0; axis < table_.axes(); ++axis) {
        table_.stop(axis);
    }
    return PortStatus::success();
}

void VirtualRig::take(int unit, std::vector<ImuSample> &out)
{
    // What has arrived by now (a stall holds samples back until it ends).
    Unit &u = *units_.at(std::size_t(unit));
    std::size_t k = 0;
    while (k < u.pending.size() && u.pending[k].host_time_ns <= now_ns_)
        ++k;
    out.insert(out.end(), u.pending.begin(), u.pending.begin() + std::ptrdiff_t(k));
    u.pending.erase(u.pending.begin(), u.pending.begin() + std::ptrdiff_t(k));
}

UnitHealth VirtualRig::health(int unit) const
{
    const Unit &u = *units_.at(std::size_t(unit));
    UnitHealth h;
    h.counters = u.decoder.counters();
    h.open = !u.vanished;
    h.vanished = u.vanished;
    if (u.vanished)
        h.error = "virtual unit " + std::to_string(unit) + " unplugged";
    return h;
}

void VirtualRig::sleepUntilNs(std::int64_t t_ns)
{
    if (t_ns > now_ns_)
        advanceTo(t_ns);
}

bool VirtualRig::prompt(const OperatorPrompt &p)
{
    ++prompts_;
    if (o_.operator_aborts)
        return false;
    if (p.id == "mount") {
        if (o_.geometry)
            return false;  // the fixture is bolted to the inner axis: nobody remounts it
        const auto r = mountRotation(p.fixture_axis_up);
        if (!r)
            return false;
        table_R_fixture_ = *r;
    }
    if (o_.operator_s > 0)
        advanceTo(now_ns_ + std::int64_t(o_.operator_s * 1e9));
    return true;
}

void VirtualRig::advanceTo(std::int64_t t_ns)
{
    const double t_end = double(t_ns) * 1e-9;
    const double fs = o_.unit.rate_hz;
    std::vector<std::uint8_t> bytes;
    while (table_time_s_ < t_end) {
        const double dt = std::min(o_.tick_s, t_end - table_time_s_);
        if (dt <= 0)
            break;
        table_.step(dt);
        if (chamber_)
            chamber_->step(dt);
        table_time_s_ += dt;
        if (chamber_ && o_.chamber_alarm_at_s >= 0 && !chamber_alarm_done_ && table_time_s_ >= o_.chamber_alarm_at_s) {
            chamber_->injectAlarm();
            chamber_alarm_done_ = true;
        }
        if (chamber_ && o_.chamber_door_open_at_s >= 0 && !chamber_door_done_ && table_time_s_ >= o_.chamber_door_open_at_s) {
            chamber_->setDoorOpen(true);
            chamber_door_done_ = true;
        }
        if (o_.drive_fault_after_s >= 0 && !drive_fault_done_ && first_motion_s_ >= 0 &&
            table_time_s_ - first_motion_s_ >= o_.drive_fault_after_s) {
            table_.injectDriveFault(o_.drive_fault_axis, kFaultDrive);
            drive_fault_done_ = true;
        }
        if (o_.estop_at_s >= 0 && !estop_done_ && table_time_s_ >= o_.estop_at_s) {
            table_.emergencyStop();
            estop_done_ = true;
        }
        // A burst of frames, delivered when it ends: every sample due by then,
        // sensing the table as it is now.
        while (next_burst_s_ + o_.burst_s <= table_time_s_ + 1e-12) {
            const double burst_end = next_burst_s_ + o_.burst_s;
            const AxisState &a = table_.axis(0);
            const Eigen::Vector3d w =
                o_.geometry ? twoAxisFixtureRateDps(*o_.geometry, a.rate_dps, a.position_deg, table_.axis(1).rate_dps,
                                                    table_.axis(1).position_deg, o_.latitude_deg)
                            : fixtureFrameRateDps(a.rate_dps, a.position_deg, table_R_fixture_, o_.latitude_deg);
            double arrival = burst_end;
            if (o_.stall_every_s > 0 && o_.stall_s > 0) {
                const double phase = std::fmod(burst_end, o_.stall_every_s);
                if (phase < o_.stall_s)
                    arrival = burst_end - phase + o_.stall_s;
            }
            const auto stamp = std::int64_t(arrival * 1e9);
            for (std::size_t k = 0; k < units_.size(); ++k) {
                Unit &u = *units_[k];
                if (int(k) == o_.unplug_unit && next_burst_s_ >= o_.unplug_at_s)
                    u.vanished = true;
                const auto due = std::uint64_t(std::floor(burst_end * fs));
                const double temperature_c = unitTemperatureC(int(k), next_burst_s_);  // once per burst
                bytes.clear();
                for (; u.generated < due; ++u.generated) {
                    const auto f = encodeFrame(u.model->next(w, temperature_c));
                    bytes.insert(bytes.end(), f.begin(), f.end());
                }
                if (!u.vanished)
                    u.decoder.feed(bytes, stamp, u.pending);
            }
            next_burst_s_ = burst_end;
        }
    }
    now_ns_ = t_ns;
}

// The unit's mass in the chamber, else self-heating after power-up.
double VirtualRig::unitTemperatureC(int unit, double t_s) const
{
    if (chamber_)
        return chamber_->unitC(unit);
    return selfHeatingC(o_.unit.reference_temperature_c, o_.temperature_rise_c, o_.temperature_tau_s, t_s);
}

PortStatus VirtualRig::noChamber() const { return PortStatus::failure("virtual rig: no chamber (VirtualRigOptions::chamber)"); }

PortStatus VirtualRig::connect(ChamberInfo &info)
{
    if (!chamber_)
        return noChamber();
    info.identity = "virtual chamber (core ChamberModel, air tau " + formatFixed(chamber_->params().air_tau_s, 0) + " s)";
    info.has_ramp = true;
    info.has_run_stop = true;
    return PortStatus::success();
}

PortStatus VirtualRig::commandSetPoint(double set_point_c, double ramp_c_per_min)
{
    if (!chamber_)
        return noChamber();
    ++set_point_commands_;
    chamber_->setRamp(ramp_c_per_min);
    chamber_->commandSetPoint(set_point_c);
    return PortStatus::success();
}

PortStatus VirtualRig::setRunning(bool run)
{
    if (!chamber_)
        return noChamber();
    chamber_->setRunning(run);
    return PortStatus::success();
}

PortStatus VirtualRig::read(ChamberReading &out)
{
    if (!chamber_)
        return noChamber();
    out.process_c = chamber_->airC();
    out.set_point_c = chamber_->commandedSetPointC();
    out.ramp_c_per_min = chamber_->rampCPerMin();
    out.running = chamber_->running();
    out.alarm = chamber_->alarmCode() != kChamberAlarmNone;
    out.high_limit = chamber_->highLimit();
    out.low_limit = chamber_->lowLimit();
    out.door_open = chamber_->doorOpen();
    out.alarm_code = chamber_->alarmCode();
    return PortStatus::success();
}

PortStatus VirtualRig::safeState()
{
    ++safe_state_calls_;
    if (!chamber_)
        return noChamber();
    chamber_->setRamp(0);
    chamber_->commandSetPoint(o_.chamber_safe_c);
    chamber_->setRunning(true);  // refused while an alarm latches: the controller stays stopped, as a real one
    return PortStatus::success();
}

}  // namespace imualign
