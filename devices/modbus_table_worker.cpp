// The worker half of ModbusRateTable (modbus_table_worker.h): actions,
// state reads with derived flags, the heartbeat.
#include "modbus_table_worker.h"

#include "imualign/core/errors.h"
#include "imualign/devices/register_codec.h"

#include <QThread>

#include <algorithm>
#include <cmath>
#include <map>

namespace imualign::devices {

ModbusRateTable::Worker::Worker(const ModbusTableOptions &o, ModbusRateTable *owner)
    : o_(o), link_(o.link), owner_(owner), commanded_(std::size_t(o.map.axes))
{
    heartbeat_ = new QTimer(this);
    heartbeat_->setInterval(o.heartbeat_period_ms);
    heartbeat_->setTimerType(Qt::PreciseTimer);
    QObject::connect(heartbeat_, &QTimer::timeout, this, [this] {
        if (Status s = writeHeartbeat(); !s)
            reportAsync(s.error());
    });
}

Outcome<TableIdentity> ModbusRateTable::Worker::connectAndIdentify()
{
    error_reported_ = false;
    if (Status s = link_.open(); !s)
        return s.error();
    TableIdentity id;
    id.axes = o_.map.axes;
    id.map_name = o_.map.name;
    // The controller identifies itself by its model register, or (a map
    // without one) at least answers a state read.
    if (o_.map.find(fn::kModelId)) {
        auto model = readValue(fn::kModelId, 0);
        if (!model) {
            link_.close();
            return model.error();
        }
        id.model_id = int(model.value());
    } else if (auto st = readState(0); !st) {
        link_.close();
        return st.error();
    }
    if (o_.map.find(fn::kFirmware)) {
        auto fw = readValue(fn::kFirmware, 0);
        if (!fw) {
            link_.close();
            return fw.error();
        }
        id.firmware_version = int(fw.value());
    }
    commanded_.assign(std::size_t(o_.map.axes), AxisCommand{});
    return id;
}

void ModbusRateTable::Worker::close()
{
    heartbeat_->stop();
    link_.close();
}

Outcome<double> ModbusRateTable::Worker::readValue(const char *name, int axis)
{
    const RegisterSpec &s = o_.map.at(name);
    auto w = link_.read(s.kind, o_.map.address(s, axis), s.words(), name);
    if (!w)
        return w.error();
    return decodeValue(s, w.value());
}

Status ModbusRateTable::Worker::writeValues(int axis, const std::vector<std::pair<const char *, double>> &values)
{
    struct Item {
        const RegisterSpec *spec;
        int address;
        std::vector<std::uint16_t> words;
    };
    std::vector<Item> items;
    for (const auto &[name, v] : values) {
        const RegisterSpec *s = o_.map.find(name);
        if (!s)
            continue;  // optional function absent from this map
        auto w = encodeValue(*s, v);
        if (!w)
            return w.error();
        items.push_back({s, o_.map.address(*s, axis), w.value()});
    }
    std::sort(items.begin(), items.end(), [](const Item &a, const Item &b) {
        return std::tie(a.spec->kind, a.address) < std::tie(b.spec->kind, b.address);
    });
    for (size_t i = 0; i < items.size();) {
        std::vector<std::uint16_t> block = items[i].words;
        std::string names = items[i].spec->function;
        size_t j = i + 1;
        while (j < items.size() && items[j].spec->kind == items[i].spec->kind &&
               items[j].address == items[i].address + int(block.size()) && block.size() + items[j].words.size() <= 120) {
            block.insert(block.end(), items[j].words.begin(), items[j].words.end());
            names += "+" + items[j].spec->function;
            ++j;
        }
        if (Status s = link_.write(items[i].spec->kind, items[i].address, block, names); !s)
            return s;
        i = j;
    }
    return ok();
}

Status ModbusRateTable::Worker::writeStep(int axis, const ActionStep &step, const std::string &action)
{
    if (step.delay_ms > 0)
        QThread::msleep(unsigned(step.delay_ms));
    const RegisterSpec &s = o_.map.at(step.function);
    std::vector<std::uint16_t> words;
    if (step.counter) {
        words = encodeRaw(s, ++heartbeat_counter_ & 0xFFFF);
    } else {
        auto w = encodeValue(s, step.value);
        if (!w)
            return w.error();
        words = w.value();
    }
    // Named in errors: "writing command=3 (stop) at holding 10", "writing heartbeat at holding 1".
    const std::string what = step.counter ? step.function : step.function + "=" + formatNumber(step.value) + " (" + action + ")";
    return link_.write(s.kind, o_.map.address(s, axis), words, what);
}

Status ModbusRateTable::Worker::runAction(int axis, const std::string &action)
{
    const std::vector<ActionStep> &steps = *o_.map.action(action);
    for (const ActionStep &step : steps) {
        Status r = writeStep(axis, step, action);
        if (!r && r.error().code == DeviceError::Code::Exception && action != act::kHeartbeat)
            return explainRefusal(axis, action == act::kEnable || action == act::kDisable ? action : "'" + action + "' command",
                                  r.error());
        if (!r)
            return r;
    }
    if (action == act::kStop || action == act::kEStop || action == act::kDisable)
        commanded_[std::size_t(axis)].mode = Mode::None;
    return ok();
}

Status ModbusRateTable::Worker::zeroRate(int axis)
{
    AxisCommand &c = commanded_[std::size_t(axis)];
    c.rate_dps = 0;
    if (c.mode == Mode::Rate)
        c.mode = Mode::None;
    return writeValues(axis, {{fn::kRateCommand, 0.0}});
}

Status ModbusRateTable::Worker::commandRate(int axis, double rate_dps, double accel_dps2)
{
    AxisCommand &c = commanded_[std::size_t(axis)];
    c.mode = Mode::Rate;  // before sending: a lost reply may still have started it
    c.rate_dps = rate_dps;
    if (Status s = writeValues(axis, {{fn::kAccelLimit, accel_dps2}, {fn::kRateCommand, rate_dps}}); !s)
        return s;
    return runAction(axis, act::kRate);
}

Status ModbusRateTable::Worker::moveTo(int axis, double position_deg, double move_rate_dps, double accel_dps2)
{
    AxisCommand &c = commanded_[std::size_t(axis)];
    c.mode = Mode::Position;
    c.target_deg = position_deg;
    if (Status s = writeValues(axis, {{fn::kPositionCommand, position_deg}, {fn::kMoveRate, move_rate_dps}, {fn::kAccelLimit, accel_dps2}}); !s)
        return s;
    return runAction(axis, act::kPosition);
}

Status ModbusRateTable::Worker::explainRefusal(int axis, const std::string &what, const DeviceError &e)
{
    auto st = readState(axis);
    if (!st)
        return e;
    const TableState &t = st.value();
    std::string why = t.alarm();
    if (why.empty())
        why = t.enabled ? "it gave no reason" : "servo not enabled";
    return DeviceError{DeviceError::Code::DeviceFault,
                       "controller refused the " + what + " on axis " + std::to_string(axis) + ": " + why, e.context};
}

Outcome<TableState> ModbusRateTable::Worker::readState(int axis)
{
    // Read every state register of one kind in one request when they are close.
    std::vector<const char *> names;
    for (const char *n : {fn::kMeasuredRate, fn::kPosition, fn::kStatus, fn::kFaultCode})
        if (o_.map.find(n))
            names.push_back(n);
    std::map<RegisterKind, std::pair<int, int>> span;  // kind -> [lo, hi)
    for (const char *n : names) {
        const RegisterSpec &s = o_.map.at(n);
        const int a = o_.map.address(s, axis);
        auto it = span.find(s.kind);
        if (it == span.end())
            span[s.kind] = {a, a + s.words()};
        else
            it->second = {std::min(it->second.first, a), std::max(it->second.second, a + s.words())};
    }
    std::map<RegisterKind, std::vector<std::uint16_t>> data;
    for (const auto &[kind, range] : span) {
        if (range.second - range.first > 120)
            return DeviceError{DeviceError::Code::Config, "state registers are too far apart to poll", o_.map.name};
        auto w = link_.read(kind, range.first, range.second - range.first, "state");
        if (!w)
            return w.error();
        data[kind] = w.value();
    }
    auto slice = [&](const char *n) {
        const RegisterSpec &s = o_.map.at(n);
        const int off = o_.map.address(s, axis) - span[s.kind].first;
        const auto &d = data[s.kind];
        return std::vector<std::uint16_t>(d.begin() + off, d.begin() + off + s.words());
    };
    TableState t;
    t.measured_rate_dps = decodeValue(o_.map.at(fn::kMeasuredRate), slice(fn::kMeasuredRate));
    if (o_.map.find(fn::kPosition))
        t.position_deg = decodeValue(o_.map.at(fn::kPosition), slice(fn::kPosition));
    if (o_.map.find(fn::kFaultCode))
        t.fault_code = int(decodeValue(o_.map.at(fn::kFaultCode), slice(fn::kFaultCode)));
    const RegisterSpec &st = o_.map.at(fn::kStatus);
    const std::uint32_t bits = decodeRaw(st, slice(fn::kStatus));
    auto bit = [&](const char *b) {
        const auto it = st.bits.find(b);
        return it != st.bits.end() && (bits >> it->second) & 1u;
    };
    t.enabled = bit("enabled");
    t.in_motion = bit("in_motion");
    t.at_rate = bit("at_rate");
    t.in_position = bit("in_position");
    t.fault = bit("fault");
    t.estop = bit("estop");
    t.door_open = bit("door_open");
    t.watchdog = bit("watchdog");
    deriveFlags(axis, t, st.bits.count("fault") > 0);
    return t;
}

// Flags the map has no bit for, from the measurements and what was commanded.
void ModbusRateTable::Worker::deriveFlags(int axis, TableState &t, bool fault_bit) const
{
    const TableWaits &w = o_.waits;
    const AxisCommand &c = commanded_[std::size_t(axis)];
    if (!o_.map.hasStatusBit("in_motion"))
        t.in_motion = std::fabs(t.measured_rate_dps) > w.rest_tolerance_dps;
    if (!o_.map.hasStatusBit("at_rate"))
        t.at_rate = c.mode == Mode::Rate && std::fabs(t.measured_rate_dps - c.rate_dps) <= w.rate_tolerance_dps;
    const double off_deg = std::fabs(std::remainder(t.position_deg - c.target_deg, 360.0));
    if (!o_.map.hasStatusBit("in_position"))
        t.in_position = c.mode == Mode::Position && off_deg <= w.position_tolerance_deg && !t.in_motion;
    else if (c.mode == Mode::Position)
        t.in_position = t.in_position && off_deg <= w.position_tolerance_deg;  // not a stale bit of an earlier move
    if (!fault_bit)
        t.fault = t.fault_code != 0;
}

Status ModbusRateTable::Worker::writeHeartbeat()
{
    if (!o_.map.action(act::kHeartbeat))
        return ok();  // a controller without a watchdog
    return runAction(0, act::kHeartbeat);
}

void ModbusRateTable::Worker::setHeartbeat(bool on)
{
    if (on && !heartbeat_->isActive() && o_.map.action(act::kHeartbeat))
        heartbeat_->start();
    else if (!on)
        heartbeat_->stop();
}

void ModbusRateTable::Worker::reportAsync(const DeviceError &e)
{
    if (error_reported_)
        return;
    error_reported_ = true;
    emit owner_->deviceError(e);
}

}  // namespace imualign::devices
