#pragma once
// RateTable over Modbus (libmodbus, RTU or TCP) driven by a RegisterMap.
//
// All Modbus I/O runs on a private worker QThread, reached only by queued
// calls; the public functions are a synchronous facade that waits for the
// worker's answer with a deadline (callDeadline()) and never touches the link
// itself. Do not call them from the worker thread (there is no way to: it is
// private). Settings are copied at construction.
//
// Safety: commands beyond the TableLimits are refused before anything is
// sent; while a run is active the heartbeat is written every
// heartbeat_period_ms; disconnect() and the destructor stop every axis (and
// disable it when disable_on_stop) if any motion was commanded. Before every
// enable and in every stop the rate set point is written to zero, so a drive
// that keeps its set point never resumes a stale one.
//
// Confirmed state: enable() and disable() return once the status reports it,
// stop() and stopAll() once the measured rate is at rest, resetFault() once
// the fault is gone; each within its TableWaits deadline, polling every
// poll_ms. A timeout names what was awaited and the last state read. A verb
// the register map lacks is refused (Code::Refused) naming the missing action.
//
// Errors: every call returns its error; errors of the background heartbeat are
// emitted as deviceError(), at most once per connect cycle.

#include "imualign/devices/modbus_link.h"
#include "imualign/devices/rate_table.h"
#include "imualign/devices/register_map.h"

#include <QObject>
#include <QThread>

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>

namespace imualign::devices {

// How long the driver waits for the controller to confirm a state (station
// file keys of the same names under "table"; docs/rate-table.md).
struct TableWaits {
    int enable_timeout_ms = 5000;       // enabled / disabled / fault cleared
    int stop_timeout_ms = 30000;        // at rest after a stop
    int at_rate_timeout_ms = 30000;     // at the commanded rate (imualign table rate)
    int position_timeout_ms = 60000;    // in position after a move
    int poll_ms = 20;                   // state polls while waiting
    double rest_tolerance_dps = 0.1;    // at rest: |measured rate| at most this
    double rate_tolerance_dps = 0.1;    // at rate, when the map has no at_rate bit
    double position_tolerance_deg = 0.01;  // in position (also checks an in_position bit)
};

struct ModbusTableOptions {
    ModbusSettings link;
    RegisterMap map;
    TableLimits limits;
    TableWaits waits;
    int heartbeat_period_ms = 100;
    bool disable_on_stop = true;
};

// What a wait is for (awaitState()).
enum class Awaited { Enabled, Disabled, AtRest, AtRate, InPosition, FaultCleared };
const char *awaitedName(Awaited what);  // "enabled", "at rest", ...

class ModbusRateTable : public QObject, public RateTable {
    Q_OBJECT
public:
    explicit ModbusRateTable(ModbusTableOptions options, QObject *parent = nullptr);
    ~ModbusRateTable() override;

    Outcome<TableIdentity> connect() override;
    void disconnect() override;
    bool isConnected() const override { return connected_; }
    int axes() const override { return options_.map.axes; }

    Status enable(int axis) override;
    Status disable(int axis) override;
    Status commandRate(int axis, double rate_dps, double accel_dps2) override;
    Status moveTo(int axis, double position_deg, double move_rate_dps, double accel_dps2) override;
    Status stop(int axis) override;
    Status emergencyStop() override;
    Status resetFault(int axis) override;
    Outcome<TableState> readState(int axis) override;
    Status setRunActive(bool active) override;
    Status keepAlive() override;
    Status stopAll() override;

    // Polls axis until `what` holds (or an alarm makes it impossible: e-stop,
    // fault, door while awaiting motion or enable), at most timeout_ms, or
    // until cancel() returns true (then the last state is returned as is).
    Outcome<TableState> awaitState(int axis, Awaited what, int timeout_ms, const std::function<bool()> &cancel = {});
    bool has(const std::string &action) const { return options_.map.action(action) != nullptr; }

    // Longest a facade call waits for the worker: every request of the call
    // exhausting its retries, plus a margin.
    std::chrono::milliseconds callDeadline() const;
    const ModbusTableOptions &options() const { return options_; }
    LinkCounters linkCounters() const;

signals:
    void connectedChanged(bool connected);
    void deviceError(const imualign::devices::DeviceError &error);

private:
    class Worker;
    template <class R>
    R call(std::function<R(Worker &)> fn);
    Status checkAxis(int axis) const;
    Status checkAction(const std::string &action) const;
    Status stopAxes(int first, int last);

    const ModbusTableOptions options_;
    QThread thread_;
    Worker *worker_ = nullptr;
    std::atomic<bool> connected_{false};
    std::atomic<bool> motion_commanded_{false};
};

}  // namespace imualign::devices
