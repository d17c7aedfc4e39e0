#include "imualign/devices/sim_controller.h"

#include "sim_controller_impl.h"

#include "imualign/devices/register_codec.h"
#include "imualign/devices/sim_registers.h"

#include <modbus.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <time.h>
#include <pty.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <mutex>
#include <thread>
#include <vector>

namespace imualign::devices {

SimOptions::SimOptions() : map(defaultRegisterMap()) {}

namespace {

using Clock = SimClock;

DeviceError sysError(const std::string &what)
{
    return DeviceError{DeviceError::Code::Connection, what, std::strerror(errno)};
}

}  // namespace

Status SimController::Impl::setup()
{
    // Size each table to cover every function of every axis (and the fault block).
    int n[4] = {0, 0, 0, 0};
    for (const auto &[name, s] : opt.map.functions) {
        const int axes = s.per_axis ? opt.map.axes : 1;
        const int end = opt.map.address(s, axes - 1) + s.words();
        int &slot = n[int(s.kind)];
        slot = std::max(slot, end);
    }
    n[int(RegisterKind::Holding)] = std::max(n[int(RegisterKind::Holding)], int(sim::kFaultEnd));
    mapping = modbus_mapping_new(n[int(RegisterKind::Coil)], n[int(RegisterKind::Discrete)],
                                 n[int(RegisterKind::Holding)], n[int(RegisterKind::Input)]);
    if (!mapping)
        return DeviceError{DeviceError::Code::Internal, "modbus_mapping_new failed", modbus_strerror(errno)};

    if (opt.model.axes != opt.map.axes)
        return DeviceError{DeviceError::Code::Config,
                           "simulator has " + std::to_string(opt.model.axes) + " axes but the map has " +
                               std::to_string(opt.map.axes),
                           {}};
    if (pipe2(wake, O_CLOEXEC | O_NONBLOCK) != 0)
        return sysError("pipe");

    if (opt.transport == SimOptions::Transport::Tcp) {
        ctx = modbus_new_tcp(opt.host.c_str(), opt.port);
        if (!ctx)
            return DeviceError{DeviceError::Code::Config, "modbus_new_tcp failed", modbus_strerror(errno)};
        listen_fd = modbus_tcp_listen(ctx, 8);
        if (listen_fd < 0)
            return DeviceError{DeviceError::Code::Connection,
                               "cannot listen on " + opt.host + ":" + std::to_string(opt.port), modbus_strerror(errno)};
        sockaddr_in addr{};
        socklen_t len = sizeof addr;
        getsockname(listen_fd, reinterpret_cast<sockaddr *>(&addr), &len);
        bound_port = ntohs(addr.sin_port);
    } else {
        char name[256] = {};
        if (openpty(&pty_master, &pty_slave, name, nullptr, nullptr) != 0)
            return sysError("openpty");
        pty_name = name;
        termios t{};
        tcgetattr(pty_slave, &t);
        cfmakeraw(&t);
        tcsetattr(pty_slave, TCSANOW, &t);
        // We keep pty_slave open: when the client closes its side the master
        // would otherwise report EIO/HUP until someone reopens it.
        fcntl(pty_master, F_SETFD, FD_CLOEXEC);
        fcntl(pty_slave, F_SETFD, FD_CLOEXEC);
        if (!opt.rtu_link.empty()) {
            struct stat st {};
            if (lstat(opt.rtu_link.c_str(), &st) == 0) {
                if (!S_ISLNK(st.st_mode))
                    return DeviceError{DeviceError::Code::Config,
                                       "--modbus-rtu " + opt.rtu_link + " exists and is not a symlink", {}};
                unlink(opt.rtu_link.c_str());
            }
            if (symlink(name, opt.rtu_link.c_str()) != 0)
                return sysError("symlink " + opt.rtu_link + " -> " + pty_name);
        }
        ctx = modbus_new_rtu("/dev/null", 115200, 'N', 8, 1);
        if (!ctx)
            return DeviceError{DeviceError::Code::Config, "modbus_new_rtu failed", modbus_strerror(errno)};
        modbus_set_slave(ctx, opt.slave_id);
        modbus_set_socket(ctx, pty_master);
    }
    modbus_set_byte_timeout(ctx, 0, 100000);
    modbus_set_response_timeout(ctx, 0, 500000);

    reply_delay_ms = opt.reply_delay_ms;
    drop_count = opt.drop_all_replies ? 65535 : 0;
    exception_code = opt.exception_code;
    exception_count = opt.exception_code ? 65535 : 0;
    if (opt.estop)
        model.emergencyStop();
    model.setDoorOpen(opt.door_open);
    if (opt.stall_axis >= 0)
        model.setStall(opt.stall_axis, true);
    publish();
    return ok();
}

bool SimController::Impl::serveOne(int fd)
{
    std::uint8_t query[MODBUS_TCP_MAX_ADU_LENGTH];
    modbus_set_socket(ctx, fd);
    const int rc = modbus_receive(ctx, query);
    if (rc <= 0) {
        if (rc < 0 && opt.transport == SimOptions::Transport::Tcp) {
            close(fd);
            return false;
        }
        if (rc < 0)
            modbus_flush(ctx);
        return true;
    }
    const int h = modbus_get_header_length(ctx);
    const int function = query[h];
    const int address = (query[h + 1] << 8) | query[h + 2];
    int count = 1;
    if (function == 0x0F || function == 0x10 || function <= 0x04)
        count = (query[h + 3] << 8) | query[h + 4];
    const bool write = function == 0x05 || function == 0x06 || function == 0x0F || function == 0x10;
    const bool fault_block = !(function == 0x05 || function == 0x0F || function == 0x01 || function == 0x02) &&
                             address < sim::kFaultEnd && address + count > sim::kFaultBase;

    int delay_ms = 0;
    {
        std::lock_guard lock(mutex);
        ++request_count;
        if (!fault_block) {
            if (drop_count > 0) {
                if (drop_count != 65535)
                    --drop_count;
                return true;  // no reply at all
            }
            if (exception_count > 0 && exception_code > 0) {
                if (exception_count != 65535)
                    --exception_count;
                modbus_reply_exception(ctx, query, unsigned(exception_code));
                return true;
            }
        }
        delay_ms = fault_block ? 0 : reply_delay_ms;
    }
    if (delay_ms > 0)
        std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));  // a slow device, on purpose

    std::lock_guard lock(mutex);
    if (!write) {
        modbus_reply(ctx, query, rc, mapping);
        return true;
    }
    // Apply the write ourselves first so a refused command can answer with an
    // exception, as a real drive does. Out-of-range writes go to modbus_reply,
    // which answers "illegal data address".
    const bool bits = function == 0x05 || function == 0x0F;
    const int size = bits ? mapping->nb_bits : mapping->nb_registers;
    if (address + count > size) {
        modbus_reply(ctx, query, rc, mapping);
        return true;
    }
    std::vector<std::uint16_t> old(static_cast<size_t>(count));
    for (int i = 0; i < count; ++i)
        old[size_t(i)] = bits ? mapping->tab_bits[address + i] : mapping->tab_registers[address + i];
    if (function == 0x05)
        mapping->tab_bits[address] = query[h + 3] == 0xFF;
    else if (function == 0x06)
        mapping->tab_registers[address] = std::uint16_t((query[h + 3] << 8) | query[h + 4]);
    else if (function == 0x0F)
        for (int i = 0; i < count; ++i)
            mapping->tab_bits[address + i] = (query[h + 6 + i / 8] >> (i % 8)) & 1;
    else
        for (int i = 0; i < count; ++i)
            mapping->tab_registers[address + i] = std::uint16_t((query[h + 6 + 2 * i] << 8) | query[h + 7 + 2 * i]);
    const int exception = onWrite(bits, address, count);
    if (exception) {
        // The command register keeps its old value: the command did not happen.
        for (int i = 0; i < count; ++i) {
            if (bits)
                mapping->tab_bits[address + i] = std::uint8_t(old[size_t(i)]);
            else
                mapping->tab_registers[address + i] = old[size_t(i)];
        }
        publish();
        modbus_reply_exception(ctx, query, unsigned(exception));
        return true;
    }
    modbus_reply(ctx, query, rc, mapping);
    ticked.notify_all();
    return true;
}

void SimController::Impl::loop()
{
    std::vector<int> clients;
    auto last = Clock::now();
    const auto period = std::chrono::duration<double>(1.0 / opt.tick_hz);
    while (running) {
        std::vector<pollfd> fds;
        fds.push_back({wake[0], POLLIN, 0});
        if (listen_fd >= 0)
            fds.push_back({listen_fd, POLLIN, 0});
        if (pty_master >= 0)
            fds.push_back({pty_master, POLLIN, 0});
        for (int c : clients)
            fds.push_back({c, POLLIN, 0});
        const auto next = last + std::chrono::duration_cast<Clock::duration>(period);
        // ppoll: the tick period is often below a millisecond; poll()'s ms
        // timeout would round it to 0 and spin.
        const auto wait_ns = std::max<long long>(
            0, std::chrono::duration_cast<std::chrono::nanoseconds>(next - Clock::now()).count());
        const timespec ts{time_t(wait_ns / 1000000000), long(wait_ns % 1000000000)};
        ppoll(fds.data(), nfds_t(fds.size()), &ts, nullptr);

        const auto now = Clock::now();
        if (now >= next) {
            std::lock_guard lock(mutex);
            tick(std::chrono::duration<double>(now - last).count());
            last = now;
            ticked.notify_all();
        }
        for (const pollfd &p : fds) {
            if (!p.revents)
                continue;
            if (p.fd == wake[0]) {
                char b[16];
                while (read(wake[0], b, sizeof b) > 0) {
                }
            } else if (p.fd == listen_fd) {
                const int c = accept4(listen_fd, nullptr, nullptr, SOCK_CLOEXEC);
                if (c >= 0)
                    clients.push_back(c);
            } else {
                if (!serveOne(p.fd))
                    clients.erase(std::remove(clients.begin(), clients.end(), p.fd), clients.end());
            }
        }
    }
    for (int c : clients)
        close(c);
}

void SimController::Impl::teardown()
{
    if (ctx) {
        if (opt.transport == SimOptions::Transport::Rtu)
            modbus_set_socket(ctx, -1);  // we close the pty ourselves
        modbus_free(ctx);
        ctx = nullptr;
    }
    for (int *fd : {&listen_fd, &pty_master, &pty_slave, &wake[0], &wake[1]})
        if (*fd >= 0) {
            close(*fd);
            *fd = -1;
        }
    if (!opt.rtu_link.empty() && !pty_name.empty())
        unlink(opt.rtu_link.c_str());
    if (mapping) {
        modbus_mapping_free(mapping);
        mapping = nullptr;
    }
}

SimController::SimController(SimOptions options) : d_(std::make_unique<Impl>(std::move(options))) {}

SimController::~SimController() { stop(); }

Status SimController::start()
{
    if (d_->running)
        return ok();
    if (Status s = d_->setup(); !s) {
        d_->teardown();
        return s;
    }
    d_->running = true;
    d_->thread = std::thread([this] { d_->loop(); });
    return ok();
}

void SimController::stop()
{
    if (!d_->running) {
        d_->teardown();
        return;
    }
    d_->running = false;
    const char b = 1;
    [[maybe_unused]] auto n = write(d_->wake[1], &b, 1);
    d_->thread.join();
    d_->teardown();
}

int SimController::port() const { return d_->bound_port; }
std::string SimController::ptyName() const { return d_->pty_name; }

AxisState SimController::axis(int index) const
{
    std::lock_guard lock(d_->mutex);
    return d_->model.axis(index);
}

bool SimController::waitUntil(const std::function<bool(const TableModel &)> &pred, std::chrono::milliseconds timeout) const
{
    std::unique_lock lock(d_->mutex);
    return d_->ticked.wait_for(lock, timeout, [&] { return pred(d_->model); });
}

std::uint16_t SimController::holdingRegister(int address) const
{
    std::lock_guard lock(d_->mutex);
    return d_->mapping && address < d_->mapping->nb_registers ? d_->mapping->tab_registers[address] : 0;
}

std::uint64_t SimController::heartbeats() const
{
    std::lock_guard lock(d_->mutex);
    return d_->heartbeat_count;
}

std::uint64_t SimController::requests() const
{
    std::lock_guard lock(d_->mutex);
    return d_->request_count;
}

void SimController::setReplyDelayMs(int ms)
{
    std::lock_guard lock(d_->mutex);
    d_->reply_delay_ms = ms;
}

void SimController::dropReplies(int count)
{
    std::lock_guard lock(d_->mutex);
    d_->drop_count = count;
}

void SimController::setExceptionReplies(int code, int count)
{
    std::lock_guard lock(d_->mutex);
    d_->exception_code = code;
    d_->exception_count = count;
}

void SimController::setEStop(bool pressed)
{
    std::lock_guard lock(d_->mutex);
    d_->applyFaultRegister(sim::kFaultEStop, pressed);
}

void SimController::setDoorOpen(bool open)
{
    std::lock_guard lock(d_->mutex);
    d_->applyFaultRegister(sim::kFaultDoorOpen, open);
}

void SimController::setStall(int axis)
{
    std::lock_guard lock(d_->mutex);
    d_->applyFaultRegister(sim::kFaultStallAxis, std::uint16_t(axis + 1));
}

void SimController::injectDriveFault(int axis)
{
    std::lock_guard lock(d_->mutex);
    d_->applyFaultRegister(sim::kFaultDriveFault, std::uint16_t(axis + 1));
}

}  // namespace imualign::devices
