#include "imualign/devices/modbus_rate_table.h"

#include "imualign/devices/register_codec.h"

#include <QMetaObject>
#include <QTimer>

#include <algorithm>
#include <future>
#include <map>

namespace imualign::devices {

// Lives on thread_. Owns the link; everything here runs on the worker thread.
class ModbusRateTable::Worker : public QObject {
public:
    Worker(const ModbusTableOptions &o, ModbusRateTable *owner) : o_(o), link_(o.link), owner_(owner)
    {
        heartbeat_ = new QTimer(this);
        heartbeat_->setInterval(o.heartbeat_period_ms);
        heartbeat_->setTimerType(Qt::PreciseTimer);
        QObject::connect(heartbeat_, &QTimer::timeout, this, [this] {
            if (Status s = writeHeartbeat(); !s)
                reportAsync(s.error());
        });
    }

    Outcome<TableIdentity> connectAndIdentify()
    {
        error_reported_ = false;
        if (Status s = link_.open(); !s)
            return s.error();
        TableIdentity id;
        id.axes = o_.map.axes;
        id.map_name = o_.map.name;
        auto model = readValue(fn::kModelId, 0);
        if (!model) {
            link_.close();
            return model.error();
        }
        id.model_id = int(model.value());
        if (o_.map.find(fn::kFirmware)) {
            auto fw = readValue(fn::kFirmware, 0);
            if (!fw) {
                link_.close();
                return fw.error();
            }
            id.firmware_version = int(fw.value());
        }
        return id;
    }

    void close()
    {
        heartbeat_->stop();
        link_.close();
    }

    Outcome<double> readValue(const char *name, int axis)
    {
        const RegisterSpec &s = o_.map.at(name);
        auto w = link_.read(s.kind, o_.map.address(s, axis), s.words(), name);
        if (!w)
            return w.error();
        return decodeValue(s, w.value());
    }

    // Writes the named values; adjacent registers of one kind go out as one request.
    Status writeValues(int axis, const std::vector<std::pair<const char *, double>> &values)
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

    // Writes a command code; a refusal is explained from the status bits.
    Status command(int axis, const std::string &name)
    {
        const RegisterSpec &s = o_.map.at(fn::kCommand);
        const auto w = encodeRaw(s, std::uint32_t(s.values.at(name)));
        Status r = link_.write(s.kind, o_.map.address(s, axis), w, std::string(fn::kCommand) + "=" + name);
        if (r || r.error().code != DeviceError::Code::Exception)
            return r;
        return explainRefusal(axis, "'" + name + "' command", r.error());
    }

    Status setEnable(int axis, bool on)
    {
        const RegisterSpec &s = o_.map.at(fn::kServoEnable);
        Status r = link_.write(s.kind, o_.map.address(s, axis), encodeRaw(s, on ? 1u : 0u), fn::kServoEnable);
        if (r || r.error().code != DeviceError::Code::Exception)
            return r;
        return explainRefusal(axis, on ? "enable" : "disable", r.error());
    }

    Status explainRefusal(int axis, const std::string &what, const DeviceError &e)
    {
        auto st = readState(axis);
        if (!st)
            return e;
        const TableState &t = st.value();
        std::string why = "it gave no reason";
        if (t.estop)
            why = "emergency stop active";
        else if (t.door_open)
            why = "door open (interlock)";
        else if (t.fault)
            why = "drive fault code " + std::to_string(t.fault_code);
        else if (!t.enabled)
            why = "servo not enabled";
        return DeviceError{DeviceError::Code::DeviceFault,
                           "controller refused the " + what + " on axis " + std::to_string(axis) + ": " + why, e.context};
    }

    Outcome<TableState> readState(int axis)
    {
        // Read every state register of one kind in one request when they are close.
        const char *names[] = {fn::kMeasuredRate, fn::kPosition, fn::kStatus, fn::kFaultCode};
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
        t.position_deg = decodeValue(o_.map.at(fn::kPosition), slice(fn::kPosition));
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
        return t;
    }

    Status writeHeartbeat()
    {
        ++heartbeat_counter_;
        const RegisterSpec &s = o_.map.at(fn::kHeartbeat);
        return link_.write(s.kind, o_.map.address(s, 0), encodeRaw(s, heartbeat_counter_ & 0xFFFF), fn::kHeartbeat);
    }

    void setHeartbeat(bool on)
    {
        if (on && !heartbeat_->isActive())
            heartbeat_->start();
        else if (!on)
            heartbeat_->stop();
    }

    LinkCounters counters() const { return link_.counters(); }

    void reportAsync(const DeviceError &e)
    {
        if (error_reported_)
            return;
        error_reported_ = true;
        emit owner_->deviceError(e);
    }

private:
    const ModbusTableOptions &o_;
    ModbusLink link_;
    ModbusRateTable *owner_;
    QTimer *heartbeat_;
    std::uint32_t heartbeat_counter_ = 0;
    bool error_reported_ = false;
};

ModbusRateTable::ModbusRateTable(ModbusTableOptions options, QObject *parent)
    : QObject(parent), options_(std::move(options))
{
    qRegisterMetaType<imualign::devices::DeviceError>();
    worker_ = new Worker(options_, this);
    worker_->moveToThread(&thread_);
    thread_.setObjectName(QStringLiteral("rate-table"));
    thread_.start();
}

ModbusRateTable::~ModbusRateTable()
{
    disconnect();
    thread_.quit();
    thread_.wait();
    delete worker_;  // its timer is stopped; the thread is gone
}

std::chrono::milliseconds ModbusRateTable::callDeadline() const
{
    const ModbusSettings &l = options_.link;
    const int per_request = (l.retries + 1) * (l.response_timeout_ms + 2 * l.byte_timeout_ms) +
                            l.retry_backoff_ms * ((1 << (l.retries + 1)) - 1);
    // The longest call (a refused command explained from the state) makes ~4 requests.
    return std::chrono::milliseconds(6 * per_request + 1000);
}

LinkCounters ModbusRateTable::linkCounters() const { return worker_->counters(); }

template <class R>
R ModbusRateTable::call(std::function<R(Worker &)> fn)
{
    auto promise = std::make_shared<std::promise<R>>();
    std::future<R> future = promise->get_future();
    Worker *w = worker_;
    QMetaObject::invokeMethod(
        worker_, [promise, fn = std::move(fn), w] { promise->set_value(fn(*w)); }, Qt::QueuedConnection);
    if (future.wait_for(callDeadline()) != std::future_status::ready)
        return DeviceError{DeviceError::Code::Internal,
                           "the table worker did not answer within " + std::to_string(callDeadline().count()) + " ms",
                           options_.link.describe()};
    return future.get();
}

Status ModbusRateTable::checkAxis(int axis) const
{
    if (axis < 0 || axis >= axes())
        return DeviceError{DeviceError::Code::Refused,
                           "axis " + std::to_string(axis) + " does not exist (the table has " + std::to_string(axes()) +
                               ")",
                           options_.map.name};
    if (!connected_)
        return DeviceError{DeviceError::Code::NotConnected, "the table is not connected", options_.link.describe()};
    return ok();
}

Outcome<TableIdentity> ModbusRateTable::connect()
{
    auto r = call<Outcome<TableIdentity>>([](Worker &w) { return w.connectAndIdentify(); });
    if (r.ok() && !connected_) {
        connected_ = true;  // published only once the controller identified itself
        emit connectedChanged(true);
    }
    return r;
}

void ModbusRateTable::disconnect()
{
    if (!connected_)
        return;
    if (motion_commanded_)
        stopAll();
    call<Status>([](Worker &w) {
        w.close();
        return ok();
    });
    connected_ = false;
    emit connectedChanged(false);
}

Status ModbusRateTable::enable(int axis)
{
    if (Status s = checkAxis(axis); !s)
        return s;
    return call<Status>([axis](Worker &w) { return w.setEnable(axis, true); });
}

Status ModbusRateTable::disable(int axis)
{
    if (Status s = checkAxis(axis); !s)
        return s;
    return call<Status>([axis](Worker &w) { return w.setEnable(axis, false); });
}

Status ModbusRateTable::commandRate(int axis, double rate_dps, double accel_dps2)
{
    if (Status s = checkAxis(axis); !s)
        return s;
    if (Status s = checkRateCommand(options_.limits, rate_dps, accel_dps2); !s)
        return s;
    motion_commanded_ = true;  // before sending: a lost reply may still have started it
    return call<Status>([=](Worker &w) {
        if (Status s = w.writeValues(axis, {{fn::kAccelLimit, accel_dps2}, {fn::kRateCommand, rate_dps}}); !s)
            return s;
        return w.command(axis, "rate");
    });
}

Status ModbusRateTable::moveTo(int axis, double position_deg, double move_rate_dps, double accel_dps2)
{
    if (Status s = checkAxis(axis); !s)
        return s;
    if (Status s = checkMoveCommand(options_.limits, position_deg, move_rate_dps, accel_dps2); !s)
        return s;
    motion_commanded_ = true;
    return call<Status>([=](Worker &w) {
        if (Status s = w.writeValues(axis, {{fn::kPositionCommand, position_deg},
                                            {fn::kMoveRate, move_rate_dps},
                                            {fn::kAccelLimit, accel_dps2}});
            !s)
            return s;
        return w.command(axis, "position");
    });
}

Status ModbusRateTable::stop(int axis)
{
    if (Status s = checkAxis(axis); !s)
        return s;
    return call<Status>([axis](Worker &w) { return w.command(axis, "stop"); });
}

Status ModbusRateTable::emergencyStop()
{
    if (Status s = checkAxis(0); !s)
        return s;
    return call<Status>([n = axes()](Worker &w) {
        Status first = ok();
        for (int a = 0; a < n; ++a)
            if (Status s = w.command(a, "estop"); !s && first)
                first = s;
        return first;
    });
}

Status ModbusRateTable::resetFault(int axis)
{
    if (Status s = checkAxis(axis); !s)
        return s;
    return call<Status>([axis](Worker &w) { return w.command(axis, "reset"); });
}

Outcome<TableState> ModbusRateTable::readState(int axis)
{
    if (Status s = checkAxis(axis); !s)
        return s.error();
    return call<Outcome<TableState>>([axis](Worker &w) { return w.readState(axis); });
}

Status ModbusRateTable::setRunActive(bool active)
{
    return call<Status>([active](Worker &w) {
        w.setHeartbeat(active);
        return ok();
    });
}

Status ModbusRateTable::keepAlive()
{
    if (Status s = checkAxis(0); !s)
        return s;
    return call<Status>([](Worker &w) { return w.writeHeartbeat(); });
}

Status ModbusRateTable::stopAll()
{
    if (Status s = checkAxis(0); !s)
        return s;
    Status result = call<Status>([n = axes(), disable = options_.disable_on_stop](Worker &w) {
        Status first = ok();
        for (int a = 0; a < n; ++a) {
            if (Status s = w.command(a, "stop"); !s && first)
                first = s;
            if (disable)
                if (Status s = w.setEnable(a, false); !s && first)
                    first = s;
        }
        return first;
    });
    if (result)
        motion_commanded_ = false;
    return result;
}

}  // namespace imualign::devices
