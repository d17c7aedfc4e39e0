#pragma once
// Private to devices/sim: the simulated controller's state, shared by the
// transport half (sim_controller.cpp: sockets, pty, the serve loop) and the
// register half (sim_controller_registers.cpp: map <-> model, fault registers).

#include "imualign/devices/sim_controller.h"

#include <modbus.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace imualign::devices {

using SimClock = std::chrono::steady_clock;

struct SimSetpoints {
    double rate_dps = 0;
    double accel_dps2 = 0;
    double position_deg = 0;
    double move_rate_dps = 0;
};

struct SimController::Impl {
    explicit Impl(SimOptions o)
        : opt(std::move(o)), model(opt.model), setpoints(size_t(opt.model.axes)), enable_at_s(size_t(opt.model.axes), -1)
    {
    }

    SimOptions opt;
    mutable std::mutex mutex;  // guards model, mapping, faults, counters
    mutable std::condition_variable ticked;
    TableModel model;
    std::vector<SimSetpoints> setpoints;
    std::vector<double> enable_at_s;  // a slow enable completes at this model time (-1: none pending)
    modbus_t *ctx = nullptr;
    modbus_mapping_t *mapping = nullptr;
    int listen_fd = -1;
    int pty_master = -1;
    int pty_slave = -1;
    std::string pty_name;
    int bound_port = 0;
    int wake[2] = {-1, -1};
    std::thread thread;
    std::atomic<bool> running{false};

    // Faults
    int reply_delay_ms = 0;
    int drop_count = 0;
    int exception_code = 0;
    int exception_count = 0;
    double drive_fault_at_s = -1;
    double estop_at_s = -1;
    std::uint64_t heartbeat_count = 0;
    std::uint64_t request_count = 0;

    Status setup();
    void loop();
    bool serveOne(int fd);  // false: the TCP client went away
    void tick(double dt_s);
    void publish();
    bool applyFaultRegister(int address, std::uint16_t value);
    int onWrite(bool bits, int address, int count);  // returns exception code or 0
    bool touched(const RegisterSpec &s, int axis, bool bits, int address, int count) const;
    void writeSetpoints(int axis, bool bits, int address, int count);
    int runActions(int axis, bool bits, int address, int count, bool *motion);
    CommandResult execute(int axis, const std::string &action);
    void completeEnable(int axis);
    std::vector<std::uint16_t> readWords(const RegisterSpec &s, int axis) const;
    void writeWords(const RegisterSpec &s, int axis, const std::vector<std::uint16_t> &w);
    void teardown();
};

}  // namespace imualign::devices
