// bench_table: command-to-register latency and state-poll rate of the Modbus
// rate-table driver against the simulator, over TCP loopback and RTU on a pty.
// Not a CTest test: run build/bin/bench_table [seconds per measurement].
//
// Command-to-register latency = a facade call returning: the queued call to the
// worker thread, the Modbus request(s), the simulator storing the value, the
// reply. The simulator writes its register before it replies, so this bounds
// the time until the controller has the value.
#include "imualign/devices/modbus_rate_table.h"
#include "imualign/devices/sim_controller.h"

#include <QCoreApplication>
#include <QTemporaryDir>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

using namespace imualign;
using namespace imualign::devices;
using Clock = std::chrono::steady_clock;

namespace {

struct Stats {
    double median_us, p95_us, max_us;
};

Stats stats(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return {v[v.size() / 2], v[size_t(double(v.size()) * 0.95)], v.back()};
}

template <class F>
Stats time(F f, double seconds)
{
    std::vector<double> us;
    const auto end = Clock::now() + std::chrono::duration<double>(seconds);
    while (Clock::now() < end || us.size() < 20) {
        const auto t0 = Clock::now();
        f();
        us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    }
    return stats(us);
}

void runOne(bool rtu, double seconds)
{
    QTemporaryDir dir;
    SimOptions so;
    so.transport = rtu ? SimOptions::Transport::Rtu : SimOptions::Transport::Tcp;
    so.rtu_link = dir.filePath(QStringLiteral("ttyBench")).toStdString();
    so.model.watchdog_timeout_s = 0;
    SimController sim(so);
    if (Status s = sim.start(); !s) {
        std::fprintf(stderr, "sim: %s\n", s.error().message().c_str());
        return;
    }
    ModbusTableOptions o;
    if (rtu) {
        o.link.transport = ModbusSettings::Transport::Rtu;
        o.link.path = so.rtu_link;
        o.link.baud = 115200;
    } else {
        o.link.host = "127.0.0.1";
        o.link.port = sim.port();
    }
    o.map = defaultRegisterMap();
    o.limits = {300, 1000, 450};
    ModbusRateTable table(o);
    if (auto id = table.connect(); !id) {
        std::fprintf(stderr, "connect: %s\n", id.error().message().c_str());
        return;
    }
    table.enable(0);
    int i = 0;
    bool failed = false;
    const Stats cmd = time([&] { failed |= !table.commandRate(0, 10.0 + (i++ % 50), 500).ok(); }, seconds);
    const Stats hb = time([&] { failed |= !table.keepAlive().ok(); }, seconds);
    std::uint64_t polls = 0;
    const auto t0 = Clock::now();
    const Stats poll = time([&] {
        failed |= !table.readState(0).ok();
        ++polls;
    }, seconds);
    const double poll_s = std::chrono::duration<double>(Clock::now() - t0).count();
    table.stopAll();
    std::printf("%-4s commandRate (2 requests: set points + command): median %7.1f us  p95 %7.1f us  max %7.1f us\n",
                rtu ? "RTU" : "TCP", cmd.median_us, cmd.p95_us, cmd.max_us);
    std::printf("%-4s single register write (heartbeat):            median %7.1f us  p95 %7.1f us  max %7.1f us\n",
                rtu ? "RTU" : "TCP", hb.median_us, hb.p95_us, hb.max_us);
    std::printf("%-4s readState (1 request, 6 registers):           median %7.1f us  p95 %7.1f us  max %7.1f us  -> %.0f polls/s\n",
                rtu ? "RTU" : "TCP", poll.median_us, poll.p95_us, poll.max_us, double(polls) / poll_s);
    const LinkCounters c = table.linkCounters();
    std::printf("%-4s link: %llu requests, %llu retries, %llu timeouts, %llu reconnects\n", rtu ? "RTU" : "TCP",
                (unsigned long long)c.requests, (unsigned long long)c.retries, (unsigned long long)c.timeouts,
                (unsigned long long)c.reconnects);
    if (failed)
        std::printf("%-4s WARNING: some calls failed\n", rtu ? "RTU" : "TCP");
}

}  // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    const double seconds = argc > 1 ? std::atof(argv[1]) : 2.0;
    std::printf("bench_table: driver -> imualign-sim controller, %.1f s per measurement "
                "(a pty ignores the baud rate: RTU figures exclude line time)\n", seconds);
    runOne(false, seconds);
    runOne(true, seconds);
    return 0;
}
