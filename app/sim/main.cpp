// imualign-sim: the simulated station hardware. Serves the simulated rate-table
// controller over Modbus TCP or RTU (a pty). The server logic lives in devices/.
#include "imualign/devices/register_map.h"
#include "imualign/devices/sim_controller.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QSocketNotifier>

#include <csignal>
#include <cstdio>
#include <unistd.h>

using namespace imualign::devices;

namespace {

int g_signal_pipe[2] = {-1, -1};

void onSignal(int)
{
    const char b = 1;
    [[maybe_unused]] auto n = write(g_signal_pipe[1], &b, 1);
}

int usage(const QString &message)
{
    std::fprintf(stderr, "imualign-sim: %s (imualign-sim --help lists the options)\n", qPrintable(message));
    return 2;
}

}  // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("imualign-sim"));
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Simulated rate-table controller of the imualign station, a Modbus server.\n"
        "Give exactly one of --modbus-tcp and --modbus-rtu. Prints 'listening on ...' once ready.\n"
        "Stops on SIGINT/SIGTERM. Fault-injection registers: holding 900-907 (docs/rate-table.md)."));
    p.addHelpOption();
    auto opt = [&](const char *name, const char *help, const char *value = nullptr) {
        if (value)
            p.addOption(QCommandLineOption(QString::fromLatin1(name), QString::fromLatin1(help), QString::fromLatin1(value)));
        else
            p.addOption(QCommandLineOption(QString::fromLatin1(name), QString::fromLatin1(help)));
    };
    opt("modbus-tcp", "Serve Modbus TCP on HOST:PORT (PORT 0: any free port, printed).", "host:port");
    opt("modbus-rtu", "Serve Modbus RTU on a new pty; PATH becomes a symlink to it.", "path");
    opt("slave-id", "RTU slave address (default 1).", "id");
    opt("map", "Register map JSON to serve (default: the built-in resources/maps/imualign-sim.json).", "file");
    opt("axes", "Number of axes, 1-3 (default: the map's).", "n");
    opt("tick-hz", "Model step rate (default 1000).", "hz");
    opt("watchdog-ms", "Heartbeat timeout that brings the table to a controlled stop; 0 = off (default 500).", "ms");
    opt("max-accel-dps2", "Drive acceleration limit (default 500).", "deg/s^2");
    opt("overspeed-dps", "Rate that trips the overspeed fault (default 1000).", "deg/s");
    opt("settle-s", "Time within the settle band before 'at rate' (default 0.1).", "s");
    opt("settle-band-dps", "Settle band (default 0.05).", "deg/s");
    opt("ripple-dps", "Encoder ripple amplitude on the measured rate (default 0).", "deg/s");
    opt("ripple-per-rev", "Ripple cycles per revolution (default 1).", "n");
    opt("noise-dps", "White noise (1 sigma) on the measured rate (default 0).", "deg/s");
    opt("seed", "Noise seed (default 1).", "n");
    opt("reply-delay-ms", "Fault: delay every reply (slow device).", "ms");
    opt("no-reply", "Fault: never reply (until register 901 is cleared).");
    opt("exception", "Fault: answer every request with this Modbus exception code (until 903 is cleared).", "code");
    opt("estop", "Fault: start with the e-stop pressed.");
    opt("door-open", "Fault: start with the door open (interlock).");
    opt("stall", "Fault: this axis is mechanically blocked (following-error fault).", "axis");
    opt("drive-fault-after-s", "Fault: drive fault on axis 0 this long after the first motion command.", "s");
    p.process(app);

    SimOptions o;
    auto number = [&](const char *name, double fallback, double lo, double hi, bool *bad) {
        if (!p.isSet(QString::fromLatin1(name)))
            return fallback;
        bool okv = false;
        const double v = p.value(QString::fromLatin1(name)).toDouble(&okv);
        if (!okv || v < lo || v > hi) {
            usage(QStringLiteral("--%1: '%2' must be a number in [%3, %4]")
                      .arg(QLatin1String(name), p.value(QString::fromLatin1(name))).arg(lo).arg(hi));
            *bad = true;
        }
        return v;
    };
    bool bad = false;
    const bool tcp = p.isSet(QStringLiteral("modbus-tcp")), rtu = p.isSet(QStringLiteral("modbus-rtu"));
    if (tcp == rtu)
        return usage(QStringLiteral("give exactly one of --modbus-tcp and --modbus-rtu"));
    if (tcp) {
        const QString hp = p.value(QStringLiteral("modbus-tcp"));
        const qsizetype colon = hp.lastIndexOf(QLatin1Char(':'));
        bool okp = false;
        const int port = colon > 0 ? hp.mid(colon + 1).toInt(&okp) : -1;
        if (!okp || port < 0 || port > 65535)
            return usage(QStringLiteral("--modbus-tcp: '%1' is not HOST:PORT").arg(hp));
        o.transport = SimOptions::Transport::Tcp;
        o.host = hp.left(colon).toStdString();
        o.port = port;
    } else {
        o.transport = SimOptions::Transport::Rtu;
        o.rtu_link = p.value(QStringLiteral("modbus-rtu")).toStdString();
        o.slave_id = int(number("slave-id", 1, 1, 247, &bad));
    }
    if (p.isSet(QStringLiteral("map"))) {
        Outcome<RegisterMap> m = loadRegisterMap(p.value(QStringLiteral("map")));
        if (!m)
            return usage(QString::fromStdString(m.error().message()));
        o.map = m.value();
    }
    o.map.axes = int(number("axes", o.map.axes, 1, 3, &bad));
    if (o.map.axes > 1 && o.map.axis_stride == 0)
        return usage(QStringLiteral("--axes: the map has no axis_stride"));
    o.model.axes = o.map.axes;
    o.tick_hz = number("tick-hz", 1000, 1, 100000, &bad);
    o.model.watchdog_timeout_s = number("watchdog-ms", 500, 0, 600000, &bad) / 1000.0;
    o.model.axis.max_accel_dps2 = number("max-accel-dps2", o.model.axis.max_accel_dps2, 1e-6, 1e9, &bad);
    o.model.axis.overspeed_dps = number("overspeed-dps", o.model.axis.overspeed_dps, 1e-6, 1e9, &bad);
    o.model.axis.settle_time_s = number("settle-s", o.model.axis.settle_time_s, 0, 1e6, &bad);
    o.model.axis.settle_band_dps = number("settle-band-dps", o.model.axis.settle_band_dps, 0, 1e6, &bad);
    o.model.axis.ripple_dps = number("ripple-dps", 0, 0, 1e6, &bad);
    o.model.axis.ripple_cycles_per_rev = number("ripple-per-rev", 1, 0, 1e6, &bad);
    o.model.axis.noise_dps = number("noise-dps", 0, 0, 1e6, &bad);
    o.model.seed = std::uint64_t(number("seed", 1, 0, 1e15, &bad));
    o.reply_delay_ms = int(number("reply-delay-ms", 0, 0, 600000, &bad));
    o.drop_all_replies = p.isSet(QStringLiteral("no-reply"));
    o.exception_code = int(number("exception", 0, 0, 255, &bad));
    o.estop = p.isSet(QStringLiteral("estop"));
    o.door_open = p.isSet(QStringLiteral("door-open"));
    o.stall_axis = int(number("stall", -1, 0, o.map.axes - 1, &bad));
    o.drive_fault_after_s = number("drive-fault-after-s", -1, 0, 1e9, &bad);
    if (bad)
        return 2;

    SimController sim(o);
    if (Status s = sim.start(); !s) {
        std::fprintf(stderr, "imualign-sim: %s\n", s.error().message().c_str());
        return 3;
    }
    if (tcp)
        std::printf("listening on %s:%d\n", o.host.c_str(), sim.port());
    else
        std::printf("listening on %s -> %s (slave %d)\n", o.rtu_link.c_str(), sim.ptyName().c_str(), o.slave_id);
    std::fflush(stdout);

    if (pipe(g_signal_pipe) != 0)
        return 3;
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    QSocketNotifier notifier(g_signal_pipe[0], QSocketNotifier::Read);
    QObject::connect(&notifier, &QSocketNotifier::activated, &app, [&] { app.quit(); });
    const int rc = app.exec();
    sim.stop();
    return rc;
}
