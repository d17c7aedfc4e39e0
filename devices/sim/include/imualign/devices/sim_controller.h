#pragma once
// The simulated rate-table controller: a libmodbus server (TCP or RTU over a
// pty) that serves a register map (by default resources/maps/imualign-sim.json)
// in front of the core TableModel. It behaves like a real controller: the
// map's actions execute when a write sets an action's first step (a command
// value, a coil), a refused command answers with Modbus exception 4
// (server device failure) and leaves the status bits to explain why, status
// and measurements refresh every tick, the heartbeat register feeds the model's
// watchdog. Faults are injected through options (SimOptions) or the dedicated
// registers in sim_registers.h, which never themselves fail.
//
// Runs on its own thread; every public function is thread-safe.

#include "imualign/core/table_model.h"
#include "imualign/devices/device_error.h"
#include "imualign/devices/register_map.h"

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace imualign::devices {

struct SimOptions {
    enum class Transport { Tcp, Rtu };
    Transport transport = Transport::Tcp;
    std::string host = "127.0.0.1";
    int port = 0;                  // 0: the kernel picks a free port (see SimController::port())
    std::string rtu_link;          // RTU: symlink created to the pty's slave side
    int slave_id = 1;              // RTU address (TCP answers any unit id)
    double tick_hz = 1000.0;       // model step rate
    TableModelParams model;
    RegisterMap map;               // defaultRegisterMap() unless replaced
    // Faults active from the start (also settable at run time).
    int reply_delay_ms = 0;
    bool drop_all_replies = false;
    int exception_code = 0;        // answer every request with this exception (0 = off)
    bool estop = false;
    bool door_open = false;
    int stall_axis = -1;
    double drive_fault_after_s = -1;  // drive fault on axis 0 this long after the first motion command
    double estop_after_s = -1;        // the e-stop is pressed this long after the first motion command
    // Personalities of real drives.
    int enable_delay_ms = 0;       // the drive reports enabled (and accepts motion) only this long after the enable
    bool keep_setpoint = false;    // a velocity-mode drive: follows its stored rate set point whenever enabled,
                                   // and keeps it across a stop and a disable

    SimOptions();
};

class SimController {
public:
    explicit SimController(SimOptions options);
    ~SimController();
    SimController(const SimController &) = delete;
    SimController &operator=(const SimController &) = delete;

    // Binds (TCP) or creates the pty and its symlink (RTU), then serves on a
    // thread. Returns once the server accepts requests.
    Status start();
    void stop();

    int port() const;              // TCP port actually bound
    std::string ptyName() const;   // RTU: the pty slave device (/dev/pts/N)

    AxisState axis(int index) const;
    // Waits (no polling) until pred(model) holds or the timeout passes.
    bool waitUntil(const std::function<bool(const TableModel &)> &pred, std::chrono::milliseconds timeout) const;
    std::uint16_t holdingRegister(int address) const;
    std::uint64_t heartbeats() const;
    std::uint64_t requests() const;

    // Fault injection at run time (same effect as the fault registers).
    void setReplyDelayMs(int ms);
    void dropReplies(int count);                 // 65535 = all until cleared with 0
    void setExceptionReplies(int code, int count);
    void setEStop(bool pressed);
    void setDoorOpen(bool open);
    void setStall(int axis);                     // -1 = none
    void injectDriveFault(int axis);

private:
    struct Impl;
    std::unique_ptr<Impl> d_;
};

}  // namespace imualign::devices
