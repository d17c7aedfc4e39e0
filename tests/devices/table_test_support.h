#pragma once
// Shared by the rate-table tests: a fast simulator (high tick rate, short
// watchdog) on a real transport, and driver options that reach it.

#include "imualign/devices/modbus_rate_table.h"
#include "imualign/devices/sim_controller.h"

#include <QString>
#include <QTest>
#include <QTemporaryDir>

#include <algorithm>
#include <chrono>
#include <memory>

// A device call that returns Outcome/Status must succeed; the message names why not.
#define QVERIFY_OK(expr)                                                             \
    do {                                                                             \
        const auto r_ = (expr);                                                      \
        QVERIFY2(r_.ok(), r_.ok() ? "" : r_.error().message().c_str());              \
    } while (0)

// Starts a Bench's simulator and connects its driver; the message names why not.
#define START(b)                                                                     \
    do {                                                                             \
        const imualign::devices::Status s_ = (b).start();                            \
        QVERIFY2(s_.ok(), s_.ok() ? "" : s_.error().message().c_str());              \
        const auto id_ = (b).table->connect();                                       \
        QVERIFY2(id_.ok(), id_.ok() ? "" : id_.error().message().c_str());           \
    } while (0)

namespace imualign::test {

// Data rows for a test that runs over both transports.
inline void addTransportRows()
{
    QTest::addColumn<bool>("rtu");
    QTest::newRow("tcp") << false;
    QTest::newRow("rtu") << true;
}


using namespace std::chrono_literals;
using devices::ModbusTableOptions;
using devices::SimController;
using devices::SimOptions;

inline SimOptions fastSimOptions(SimOptions::Transport transport, const QString &rtu_link)
{
    SimOptions o;
    o.transport = transport;
    o.rtu_link = rtu_link.toStdString();
    o.tick_hz = 1000;
    o.model.watchdog_timeout_s = 0.6;  // 12 heartbeat periods: no false trips on a loaded machine
    o.model.axis.settle_time_s = 0.05;
    o.model.axis.max_accel_dps2 = 2000;
    o.model.axis.overspeed_dps = 400;
    return o;
}

inline ModbusTableOptions tableOptionsFor(const SimController &sim, SimOptions::Transport transport,
                                          const QString &rtu_link)
{
    ModbusTableOptions t;
    if (transport == SimOptions::Transport::Tcp) {
        t.link.transport = devices::ModbusSettings::Transport::Tcp;
        t.link.host = "127.0.0.1";
        t.link.port = sim.port();
    } else {
        t.link.transport = devices::ModbusSettings::Transport::Rtu;
        t.link.path = rtu_link.toStdString();
        t.link.baud = 115200;
    }
    t.link.unit_id = 1;
    // A pty hands data over through a kernel work queue: on a loaded machine
    // (2 cores, three engineers) we measured RTU transactions stalling for
    // hundreds of ms without any loss. RTU tests get wider timeouts.
    const bool rtu = transport == SimOptions::Transport::Rtu;
    t.link.response_timeout_ms = rtu ? 250 : 100;
    t.link.byte_timeout_ms = rtu ? 80 : 20;
    t.link.retries = 1;
    t.link.retry_backoff_ms = 10;
    t.map = devices::defaultRegisterMap();
    t.limits = {300, 1000, 450};
    t.heartbeat_period_ms = 50;
    t.disable_on_stop = true;
    return t;
}

// One simulator + one driver on a transport, for a test slot.
struct Bench {
    QTemporaryDir dir;
    SimOptions::Transport transport;
    QString link;
    std::unique_ptr<SimController> sim;
    std::unique_ptr<devices::ModbusRateTable> table;
    std::chrono::milliseconds watchdog{0};
    int response_timeout_ms = 100;

    explicit Bench(bool rtu, SimOptions options)
        : transport(rtu ? SimOptions::Transport::Rtu : SimOptions::Transport::Tcp), link(dir.filePath(QStringLiteral("ttyTable")))
    {
        options.transport = transport;
        options.rtu_link = link.toStdString();
        if (rtu && options.model.watchdog_timeout_s > 0)  // see tableOptionsFor
            options.model.watchdog_timeout_s = std::max(options.model.watchdog_timeout_s, 1.5);
        watchdog = std::chrono::milliseconds(int(options.model.watchdog_timeout_s * 1000));
        response_timeout_ms = rtu ? 250 : 100;
        sim = std::make_unique<SimController>(options);
    }
    explicit Bench(bool rtu) : Bench(rtu, fastSimOptions(SimOptions::Transport::Tcp, {})) {}

    devices::Status start()
    {
        if (devices::Status s = sim->start(); !s)
            return s;
        table = std::make_unique<devices::ModbusRateTable>(tableOptionsFor(*sim, transport, link));
        return devices::ok();
    }
    bool stopped(std::chrono::milliseconds within = 2000ms) const
    {
        return sim->waitUntil([](const TableModel &m) {
            for (int a = 0; a < m.axes(); ++a)
                if (m.axis(a).rate_dps != 0.0 || m.axis(a).mode != AxisMode::Idle)
                    return false;
            return true;
        }, within);
    }
};

}  // namespace imualign::test
