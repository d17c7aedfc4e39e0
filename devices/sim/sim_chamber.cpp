#include "imualign/devices/sim_chamber.h"

#include "imualign/devices/register_codec.h"
#include "imualign/devices/sim_chamber_registers.h"

#include <modbus.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <mutex>
#include <thread>
#include <vector>

namespace imualign::devices {

SimChamberOptions::SimChamberOptions() : map(defaultChamberMap()) {}

struct SimChamber::Impl {
    explicit Impl(SimChamberOptions o) : opt(std::move(o)), model(opt.model) {}

    SimChamberOptions opt;
    mutable std::mutex mutex;  // guards model, mapping, faults
    ChamberModel model;
    modbus_t *ctx = nullptr;
    modbus_mapping_t *mapping = nullptr;
    int listen_fd = -1;
    int bound_port = 0;
    int wake[2] = {-1, -1};
    std::thread thread;
    std::atomic<bool> running{false};
    int reply_delay_ms = 0;
    int drop_count = 0;
    double since_set_point_s = -1;  // chamber seconds since the first set-point write; < 0: none yet
    bool alarm_fired = false;       // alarm_at_s raised its alarm

    void advance(double dt_s);

    Status setup();
    void loop();
    bool serveOne(int fd);  // false: the client went away
    void publish();
    void put(const RegisterSpec &s, double value);
    double get(const RegisterSpec &s) const;
    void onWrite(bool bits, int address, int count);
    bool touches(const char *function, bool bits, int address, int count) const;
    void teardown();
};

namespace {

bool isBitKind(RegisterKind k) { return k == RegisterKind::Coil || k == RegisterKind::Discrete; }

}  // namespace

void SimChamber::Impl::put(const RegisterSpec &s, double value)
{
    if (isBitKind(s.kind)) {
        std::uint8_t *tab = s.kind == RegisterKind::Coil ? mapping->tab_bits : mapping->tab_input_bits;
        tab[s.address] = value != 0;
        return;
    }
    Outcome<std::vector<std::uint16_t>> w = encodeValue(s, value);
    if (!w)
        return;  // beyond the register's range: keeps the last value, as a saturated display would
    std::uint16_t *tab = s.kind == RegisterKind::Holding ? mapping->tab_registers : mapping->tab_input_registers;
    for (std::size_t i = 0; i < w.value().size(); ++i)
        tab[s.address + int(i)] = w.value()[i];
}

double SimChamber::Impl::get(const RegisterSpec &s) const
{
    if (isBitKind(s.kind))
        return (s.kind == RegisterKind::Coil ? mapping->tab_bits : mapping->tab_input_bits)[s.address];
    const std::uint16_t *tab = s.kind == RegisterKind::Holding ? mapping->tab_registers : mapping->tab_input_registers;
    return decodeValue(s, std::vector<std::uint16_t>(tab + s.address, tab + s.address + s.words()));
}

// Model -> registers (every tick and after every write).
void SimChamber::Impl::publish()
{
    const ChamberMap &m = opt.map;
    auto set = [&](const char *name, double v) {
        if (const RegisterSpec *s = m.find(name))
            put(*s, v);
    };
    set(chamber_fn::kModelId, sim::kChamberModelId);
    set(chamber_fn::kProcessValue, std::round(model.airC() * 100) / 100);
    set(chamber_fn::kSetPoint, model.commandedSetPointC());
    set(chamber_fn::kRampRate, model.rampCPerMin());
    set(chamber_fn::kRun, model.running());
    set(chamber_fn::kAlarmCode, model.alarmCode());
    if (const RegisterSpec *s = m.find(chamber_fn::kStatus)) {
        std::uint32_t raw = 0;
        auto bit = [&](const char *name, bool on) {
            if (const auto it = s->bits.find(name); it != s->bits.end() && on)
                raw |= 1u << it->second;
        };
        bit("running", model.running());
        bit("alarm", model.alarmCode() != kChamberAlarmNone);
        bit("high_limit", model.highLimit());
        bit("low_limit", model.lowLimit());
        bit("door_open", model.doorOpen());
        const std::vector<std::uint16_t> w = encodeRaw(*s, raw);
        std::uint16_t *tab = s->kind == RegisterKind::Holding ? mapping->tab_registers : mapping->tab_input_registers;
        std::copy(w.begin(), w.end(), tab + s->address);
    }
    for (const auto &[name, raw] : m.expect) {
        const RegisterSpec &s = m.functions.at(name);
        if (isBitKind(s.kind))
            put(s, raw);
        else
            (s.kind == RegisterKind::Holding ? mapping->tab_registers : mapping->tab_input_registers)[s.address] = std::uint16_t(raw);
    }
    for (int k = 0; k < model.units() && k < sim::kChamberMaxUnits; ++k)
        mapping->tab_input_registers[sim::kChamberUnitBase + k] =
            std::uint16_t(std::int16_t(std::lround(model.unitC(k) / sim::kChamberUnitScale)));
}

bool SimChamber::Impl::touches(const char *function, bool bits, int address, int count) const
{
    const RegisterSpec *s = opt.map.find(function);
    if (!s || !s->writable() || isBitKind(s->kind) != bits)
        return false;
    return address < s->address + s->words() && s->address < address + count;
}

// Registers -> model, after a client's write.
void SimChamber::Impl::onWrite(bool bits, int address, int count)
{
    const ChamberMap &m = opt.map;
    if (touches(chamber_fn::kSetPoint, bits, address, count)) {
        model.commandSetPoint(get(m.functions.at(chamber_fn::kSetPoint)));
        since_set_point_s = std::max(since_set_point_s, 0.0);
    }
    if (touches(chamber_fn::kRampRate, bits, address, count))
        model.setRamp(get(m.functions.at(chamber_fn::kRampRate)));
    if (touches(chamber_fn::kRun, bits, address, count))
        model.setRunning(get(m.functions.at(chamber_fn::kRun)) != 0);
    if (!bits && address <= sim::kChamberFaultAlarm && sim::kChamberFaultAlarm < address + count) {
        if (mapping->tab_registers[sim::kChamberFaultAlarm])
            model.injectAlarm();
        else
            model.resetAlarm();
    }
    if (!bits && address <= sim::kFaultDoorOpen && sim::kFaultDoorOpen < address + count)
        model.setDoorOpen(mapping->tab_registers[sim::kFaultDoorOpen] != 0);
    if (!bits && address <= sim::kFaultReplyDelayMs && sim::kFaultReplyDelayMs < address + count)
        reply_delay_ms = mapping->tab_registers[sim::kFaultReplyDelayMs];
    if (!bits && address <= sim::kFaultDropReplies && sim::kFaultDropReplies < address + count)
        drop_count = mapping->tab_registers[sim::kFaultDropReplies];
    publish();
}

Status SimChamber::Impl::setup()
{
    if (!(opt.time_scale > 0) || !(opt.tick_hz > 0))
        return DeviceError{DeviceError::Code::Config, "simulated chamber: time scale and tick rate must be > 0", {}};
    if (model.units() > sim::kChamberMaxUnits)
        return DeviceError{DeviceError::Code::Config, "simulated chamber: at most 16 units", {}};
    int n[4] = {0, 0, 0, 0};  // by RegisterKind
    n[int(RegisterKind::Holding)] = sim::kChamberFaultEnd;
    n[int(RegisterKind::Input)] = sim::kChamberUnitBase + sim::kChamberMaxUnits;
    for (const auto &[name, s] : opt.map.functions)
        n[int(s.kind)] = std::max(n[int(s.kind)], s.address + s.words());
    for (const auto &[name, s] : opt.map.functions) {
        const bool faults = s.kind == RegisterKind::Holding && s.address < sim::kChamberFaultEnd && s.address + s.words() > sim::kFaultBase;
        const bool units = s.kind == RegisterKind::Input && s.address < sim::kChamberUnitBase + sim::kChamberMaxUnits &&
                           s.address + s.words() > sim::kChamberUnitBase;
        if (faults || units)
            return DeviceError{DeviceError::Code::Config,
                               "simulated chamber: map function '" + name + "' overlaps the simulator's own registers (" +
                                   (faults ? "holding 900-910" : "input 200-215") + ")",
                               {}};
    }
    mapping = modbus_mapping_new(n[int(RegisterKind::Coil)], n[int(RegisterKind::Discrete)], n[int(RegisterKind::Holding)],
                                 n[int(RegisterKind::Input)]);
    if (!mapping)
        return DeviceError{DeviceError::Code::Internal, "modbus_mapping_new failed", modbus_strerror(errno)};
    if (pipe2(wake, O_CLOEXEC | O_NONBLOCK) != 0)
        return DeviceError{DeviceError::Code::Connection, "pipe", std::strerror(errno)};
    ctx = modbus_new_tcp(opt.host.c_str(), opt.port);
    if (!ctx)
        return DeviceError{DeviceError::Code::Config, "modbus_new_tcp failed", modbus_strerror(errno)};
    listen_fd = modbus_tcp_listen(ctx, 4);
    if (listen_fd < 0)
        return DeviceError{DeviceError::Code::Connection, "cannot listen on " + opt.host + ":" + std::to_string(opt.port),
                           modbus_strerror(errno)};
    sockaddr_in addr{};
    socklen_t len = sizeof addr;
    getsockname(listen_fd, reinterpret_cast<sockaddr *>(&addr), &len);
    bound_port = ntohs(addr.sin_port);
    reply_delay_ms = opt.reply_delay_ms;
    drop_count = opt.no_reply ? 65535 : 0;
    publish();
    return ok();
}

// The physics by dt_s chamber seconds, the scheduled alarm, the registers (under the mutex).
void SimChamber::Impl::advance(double dt_s)
{
    model.step(dt_s);
    if (since_set_point_s >= 0) {
        since_set_point_s += dt_s;
        if (opt.alarm_at_s >= 0 && !alarm_fired && since_set_point_s >= opt.alarm_at_s) {
            model.injectAlarm();
            alarm_fired = true;
        }
    }
    publish();
}

bool SimChamber::Impl::serveOne(int fd)
{
    std::uint8_t query[MODBUS_TCP_MAX_ADU_LENGTH];
    modbus_set_socket(ctx, fd);
    const int rc = modbus_receive(ctx, query);
    if (rc < 0) {
        close(fd);
        return false;
    }
    if (rc == 0)
        return true;
    const int h = modbus_get_header_length(ctx);
    const int function = query[h];
    const int address = (query[h + 1] << 8) | query[h + 2];
    const bool bits = function == 0x05 || function == 0x0F;
    const bool write = bits || function == 0x06 || function == 0x10;
    const int count = function == 0x0F || function == 0x10 ? (query[h + 3] << 8) | query[h + 4] : 1;
    const bool fault_block = !bits && address < sim::kChamberFaultEnd && address + count > sim::kFaultBase;
    int delay_ms = 0;
    {
        std::lock_guard lock(mutex);
        if (!fault_block && drop_count > 0) {
            if (drop_count != 65535)
                --drop_count;
            return true;  // no reply at all
        }
        delay_ms = fault_block ? 0 : reply_delay_ms;
    }
    if (delay_ms > 0)
        std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));  // a slow controller, on purpose
    std::lock_guard lock(mutex);
    modbus_reply(ctx, query, rc, mapping);  // applies a write to the mapping (or answers "illegal address")
    if (write)
        onWrite(bits, address, count);
    return true;
}

void SimChamber::Impl::loop()
{
    using Clock = std::chrono::steady_clock;
    std::vector<int> clients;
    auto last = Clock::now();
    const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / opt.tick_hz));
    while (running) {
        std::vector<pollfd> fds{{wake[0], POLLIN, 0}, {listen_fd, POLLIN, 0}};
        for (int c : clients)
            fds.push_back({c, POLLIN, 0});
        const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(last + period - Clock::now()).count();
        poll(fds.data(), nfds_t(fds.size()), int(std::max<long long>(0, wait)));
        if (const auto now = Clock::now(); now >= last + period) {
            std::lock_guard lock(mutex);
            advance(std::chrono::duration<double>(now - last).count() * opt.time_scale);
            last = now;
        }
        for (const pollfd &p : fds) {
            if (!p.revents)
                continue;
            if (p.fd == wake[0]) {
                char b[16];
                while (read(wake[0], b, sizeof b) > 0) {
                }
            } else if (p.fd == listen_fd) {
                if (const int c = accept4(listen_fd, nullptr, nullptr, SOCK_CLOEXEC); c >= 0)
                    clients.push_back(c);
            } else if (!serveOne(p.fd)) {
                clients.erase(std::remove(clients.begin(), clients.end(), p.fd), clients.end());
            }
        }
    }
    for (int c : clients)
        close(c);
}

void SimChamber::Impl::teardown()
{
    if (ctx) {
        modbus_free(ctx);
        ctx = nullptr;
    }
    for (int *fd : {&listen_fd, &wake[0], &wake[1]})
        if (*fd >= 0) {
            close(*fd);
            *fd = -1;
        }
    if (mapping) {
        modbus_mapping_free(mapping);
        mapping = nullptr;
    }
}

SimChamber::SimChamber(SimChamberOptions options) : d_(std::make_unique<Impl>(std::move(options))) {}

SimChamber::~SimChamber() { stop(); }

Status SimChamber::start()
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

void SimChamber::stop()
{
    if (d_->running) {
        d_->running = false;
        const char b = 1;
        [[maybe_unused]] auto n = write(d_->wake[1], &b, 1);
        d_->thread.join();
    }
    d_->teardown();
}

int SimChamber::port() const { return d_->bound_port; }

ChamberModel SimChamber::model() const
{
    std::lock_guard lock(d_->mutex);
    return d_->model;
}

void SimChamber::setDoorOpen(bool open)
{
    std::lock_guard lock(d_->mutex);
    d_->model.setDoorOpen(open);
    d_->publish();
}

void SimChamber::injectAlarm()
{
    std::lock_guard lock(d_->mutex);
    d_->model.injectAlarm();
    d_->publish();
}

void SimChamber::dropReplies(int count)
{
    std::lock_guard lock(d_->mutex);
    d_->drop_count = count;
}

void SimChamber::setReplyDelayMs(int ms)
{
    std::lock_guard lock(d_->mutex);
    d_->reply_delay_ms = ms;
}

}  // namespace imualign::devices
