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
// disable it when disable_on_stop) if any motion was commanded.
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

struct ModbusTableOptions {
    ModbusSettings link;
    RegisterMap map;
    TableLimits limits;
    int heartbeat_period_ms = 100;
    bool disable_on_stop = true;
};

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

    const ModbusTableOptions options_;
    QThread thread_;
    Worker *worker_ = nullptr;
    std::atomic<bool> connected_{false};
    std::atomic<bool> motion_commanded_{false};
};

}  // namespace imualign::devices
