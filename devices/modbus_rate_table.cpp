#include "imualign/devices/modbus_rate_table.h"

#include "modbus_table_worker.h"

#include <QMetaObject>

#include <algorithm>
#include <cmath>
#include <future>
#include <thread>

namespace imualign::devices {

const char *awaitedName(Awaited what)
{
    switch (what) {
    case Awaited::Enabled: return "enabled";
    case Awaited::Disabled: return "disabled";
    case Awaited::AtRest: return "at rest";
    case Awaited::AtRate: return "at rate";
    case Awaited::InPosition: return "in position";
    case Awaited::FaultCleared: return "the fault cleared";
    }
    return "?";
}

namespace {

bool reached(Awaited what, const TableState &s, double rest_tolerance_dps)
{
    switch (what) {
    case Awaited::Enabled: return s.enabled;
    case Awaited::Disabled: return !s.enabled;
    case Awaited::AtRest: return std::fabs(s.measured_rate_dps) <= rest_tolerance_dps && !s.in_motion;
    case Awaited::AtRate: return s.at_rate;
    case Awaited::InPosition: return s.in_position;
    case Awaited::FaultCleared: return !s.fault && !s.estop && !s.watchdog;
    }
    return false;
}

}  // namespace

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
    // The longest call stops every axis: per axis the zero set point, the stop
    // action's writes and a refusal explained from the state (~4 requests);
    // plus every delay an action may hold.
    std::size_t steps = 0;
    int delays_ms = 0;
    for (const auto &[name, list] : options_.map.actions) {
        steps = std::max(steps, list.size());
        for (const ActionStep &step : list)
            delays_ms += step.delay_ms;
    }
    const int requests = std::max(6, options_.map.axes * (2 + int(steps) + 4));
    return std::chrono::milliseconds(requests * per_request + options_.map.axes * delays_ms + 1000);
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

Status ModbusRateTable::checkAction(const std::string &action) const
{
    if (!options_.map.action(action))
        return DeviceError{DeviceError::Code::Refused, options_.map.missing(action), {}};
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

Outcome<TableState> ModbusRateTable::awaitState(int axis, Awaited what, int timeout_ms, const std::function<bool()> &cancel)
{
    if (Status s = checkAxis(axis); !s)
        return s.error();
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    const bool alarms_matter = what == Awaited::Enabled || what == Awaited::AtRate || what == Awaited::InPosition;
    for (;;) {
        Outcome<TableState> st = call<Outcome<TableState>>([axis](Worker &w) { return w.readState(axis); });
        if (!st)
            return st;
        const TableState &t = st.value();
        if (reached(what, t, options_.waits.rest_tolerance_dps) || (cancel && cancel()))
            return st;
        const std::string why = "waiting until " + std::string(awaitedName(what)) + " on axis " + std::to_string(axis);
        // An alarm makes a wait for enable or motion hopeless (a stop wait goes on: the drive brakes).
        if (const std::string alarm = t.alarm(); alarms_matter && !alarm.empty())
            return DeviceError{DeviceError::Code::DeviceFault, alarm + " while " + why, "last read: " + describeState(t)};
        if (std::chrono::steady_clock::now() >= deadline)
            return DeviceError{DeviceError::Code::Timeout,
                               "the table did not report " + std::string(awaitedName(what)) + " within " +
                                   std::to_string(timeout_ms) + " ms on axis " + std::to_string(axis),
                               "last read: " + describeState(t)};
        std::this_thread::sleep_for(std::chrono::milliseconds(options_.waits.poll_ms));
    }
}

Status ModbusRateTable::enable(int axis)
{
    if (Status s = checkAxis(axis); !s)
        return s;
    // A drive that kept its last set point would resume it once enabled.
    Status r = call<Status>([axis](Worker &w) {
        if (Status s = w.zeroRate(axis); !s)
            return s;
        return w.runAction(axis, act::kEnable);
    });
    if (!r)
        return r;
    auto st = awaitState(axis, Awaited::Enabled, options_.waits.enable_timeout_ms);
    return st ? ok() : Status(st.error());
}

Status ModbusRateTable::disable(int axis)
{
    if (Status s = checkAxis(axis); !s)
        return s;
    Status r = call<Status>([axis](Worker &w) {
        if (Status s = w.zeroRate(axis); !s)
            return s;
        return w.runAction(axis, act::kDisable);
    });
    if (!r)
        return r;
    auto st = awaitState(axis, Awaited::Disabled, options_.waits.enable_timeout_ms);
    return st ? ok() : Status(st.error());
}

Status ModbusRateTable::commandRate(int axis, double rate_dps, double accel_dps2)
{
    if (Status s = checkAxis(axis); !s)
        return s;
    if (Status s = checkRateCommand(options_.limits, rate_dps, accel_dps2); !s)
        return s;
    motion_commanded_ = true;  // before sending: a lost reply may still have started it
    return call<Status>([=](Worker &w) { return w.commandRate(axis, rate_dps, accel_dps2); });
}

Status ModbusRateTable::moveTo(int axis, double position_deg, double move_rate_dps, double accel_dps2)
{
    if (Status s = checkAxis(axis); !s)
        return s;
    if (Status s = checkAction(act::kPosition); !s)
        return s;
    if (Status s = checkMoveCommand(options_.limits, position_deg, move_rate_dps, accel_dps2); !s)
        return s;
    motion_commanded_ = true;
    return call<Status>([=](Worker &w) { return w.moveTo(axis, position_deg, move_rate_dps, accel_dps2); });
}

// Zero set point and stop command on each axis of [first, last], then the
// wait until each is at rest, then disable where configured (confirmed too). Every axis is
// tried; the first error is returned.
Status ModbusRateTable::stopAxes(int first, int last)
{
    Status result = call<Status>([first, last, stop = has(act::kStop)](Worker &w) {
        Status first_error = ok();
        for (int a = first; a <= last; ++a) {
            if (Status s = w.zeroRate(a); !s && first_error)
                first_error = s;
            if (stop)
                if (Status s = w.runAction(a, act::kStop); !s && first_error)
                    first_error = s;
        }
        return first_error;
    });
    for (int a = first; a <= last; ++a) {
        auto st = awaitState(a, Awaited::AtRest, options_.waits.stop_timeout_ms);
        if (!st && result)
            result = DeviceError{st.error().code, "the stop was not confirmed: " + st.error().text, st.error().context};
    }
    if (options_.disable_on_stop) {
        Status d = call<Status>([first, last](Worker &w) {
            Status first_error = ok();
            for (int a = first; a <= last; ++a)
                if (Status s = w.runAction(a, act::kDisable); !s && first_error)
                    first_error = s;
            return first_error;
        });
        if (!d && result)
            result = d;
        for (int a = first; d && a <= last; ++a) {  // a controller may show it a few ms later
            auto st = awaitState(a, Awaited::Disabled, options_.waits.enable_timeout_ms);
            if (!st && result)
                result = st.error();
        }
    }
    return result;
}

Status ModbusRateTable::stop(int axis)
{
    if (Status s = checkAxis(axis); !s)
        return s;
    return stopAxes(axis, axis);
}

Status ModbusRateTable::emergencyStop()
{
    if (Status s = checkAxis(0); !s)
        return s;
    if (Status s = checkAction(act::kEStop); !s)
        return s;
    Status r = call<Status>([n = axes()](Worker &w) {
        Status first = ok();
        for (int a = 0; a < n; ++a)
            if (Status s = w.runAction(a, act::kEStop); !s && first)
                first = s;
        for (int a = 0; a < n; ++a)
            if (Status s = w.zeroRate(a); !s && first)
                first = s;
        return first;
    });
    for (int a = 0; a < axes(); ++a) {
        auto st = awaitState(a, Awaited::AtRest, options_.waits.stop_timeout_ms);
        if (!st && r)
            r = DeviceError{st.error().code, "the emergency stop was not confirmed: " + st.error().text, st.error().context};
    }
    return r;
}

Status ModbusRateTable::resetFault(int axis)
{
    if (Status s = checkAxis(axis); !s)
        return s;
    if (Status s = checkAction(act::kReset); !s)
        return s;
    Status r = call<Status>([axis](Worker &w) { return w.runAction(axis, act::kReset); });
    if (!r)
        return r;
    auto st = awaitState(axis, Awaited::FaultCleared, options_.waits.enable_timeout_ms);
    return st ? ok() : Status(st.error());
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
    // Never connected and nothing commanded: there is nothing of ours to stop
    // (and "not connected" would only hide the connect failure before it).
    if (!connected_ && !motion_commanded_)
        return ok();
    if (Status s = checkAxis(0); !s)
        return s;
    Status result = stopAxes(0, axes() - 1);
    if (result)
        motion_commanded_ = false;
    return result;
}

}  // namespace imualign::devices
