// imualign-sim: the simulated station hardware. Serves the simulated rate-table
// controller over Modbus TCP or RTU (a pty) and the simulated IMUs on ptys,
// sensing that table. The server logic lives in devices/.
#include "imualign/devices/register_map.h"
#include "imualign/devices/sim_controller.h"
#include "imualign/devices/sim_imus.h"
#include "imualign/devices/sim_registers.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonDocument>
#include <QSaveFile>
#include <QSocketNotifier>
#include <QTimer>

#include <limits>
#include <memory>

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

// The IMU stream's shape, as a real IMU might send it: text lines or the
// binary frame, the gyro unit of text lines, the axes as they go out.
void addImuStreamOptions(QCommandLineParser &p)
{
    p.addOption(QCommandLineOption(QStringLiteral("imu-format"),
                                   QStringLiteral("What the IMUs send: binary (the station's frame, default) or text (lines gx,gy,gz,ax,ay,az,temp_c)."),
                                   QStringLiteral("binary|text")));
    p.addOption(QCommandLineOption(QStringLiteral("imu-gyro-unit"), QStringLiteral("Gyro unit of text lines: dps (default) or rad_s."),
                                   QStringLiteral("dps|rad_s")));
    p.addOption(QCommandLineOption(QStringLiteral("imu-axes"),
                                   QStringLiteral("Axes as sent, in the form of a station slot's \"axes\" (the unit's x, y, z in terms of the "
                                                  "sent columns, e.g. -y,x,z): a slot with the same string recovers the unit frame (default x,y,z)."),
                                   QStringLiteral("map")));
}

// Empty, or what is wrong with the stream options.
QString readImuStreamOptions(const QCommandLineParser &p, SimImuOptions &io)
{
    const QString format = p.value(QStringLiteral("imu-format"));
    if (!format.isEmpty() && format != QLatin1String("binary") && format != QLatin1String("text"))
        return QStringLiteral("--imu-format: '%1' must be binary or text").arg(format);
    io.format = format == QLatin1String("text") ? SimImuOptions::Format::Text : SimImuOptions::Format::Binary;
    const QString unit = p.value(QStringLiteral("imu-gyro-unit"));
    if (!unit.isEmpty() && unit != QLatin1String("dps") && unit != QLatin1String("rad_s"))
        return QStringLiteral("--imu-gyro-unit: '%1' must be dps or rad_s").arg(unit);
    if (!unit.isEmpty() && io.format != SimImuOptions::Format::Text)
        return QStringLiteral("--imu-gyro-unit needs --imu-format text");
    io.text_rad_s = unit == QLatin1String("rad_s");
    if (p.isSet(QStringLiteral("imu-axes"))) {
        const auto m = imualign::parseAxisMap(p.value(QStringLiteral("imu-axes")).toStdString());
        if (!m)
            return QStringLiteral("--imu-axes: '%1' must name x, y and z once each, with optional signs, e.g. -y,x,z")
                .arg(p.value(QStringLiteral("imu-axes")));
        io.stream_axes = *m;
    }
    return {};
}

}  // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("imualign-sim"));
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Simulated station hardware: the rate-table controller (a Modbus server) and the IMUs\n"
        "on its fixture (one pty each, streaming the station's binary frame, sensing the table).\n"
        "Give at most one of --modbus-tcp and --modbus-rtu, and --imu-ports for IMUs.\n"
        "Prints 'listening on ...' and 'imu N on PATH' lines once ready.\n"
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
    opt("estop-after-s", "Fault: the e-stop is pressed this long after the first motion command.", "s");
    opt("imu-ports", "Simulated IMUs: create their ptys as DIR/imu0, DIR/imu1, ...", "dir");
    opt("units", "Number of simulated IMUs on the fixture, 1-16 (default 1).", "n");
    opt("imu-rate-hz", "IMU output data rate (default 2460).", "hz");
    opt("imu-seed", "Seed of the IMUs' true response, bias and noise (default 1).", "n");
    opt("truth", "Write the IMUs' ground truth (true M per unit, biases, noise, seed) as JSON to FILE.", "file");
    opt("arw", "IMU angle random walk (default 0.3).", "deg/sqrt(h)");
    opt("bias-instability", "IMU bias instability (default 6).", "deg/h");
    opt("latitude-deg", "Latitude for Earth rate (default 45; 'none' to leave it out).", "deg");
    opt("mount", "Fixture axis along the table axis: +x, -x, +y, -y, +z, -z (default +z).", "axis");
    opt("temp-rise-c", "IMU self-heating after start: T0 + rise (1 - exp(-t/tau)) (default 5; 0 = constant).", "degC");
    opt("temp-tau-s", "Time constant of the self-heating (default 600).", "s");
    opt("temp-coeff-dps-per-c", "Largest bias temperature coefficient per gyro, seeded (default 0.001).", "deg/s/degC");
    opt("imu-drop-rate", "Fault: probability that an IMU frame is not sent (default 0).", "p");
    opt("imu-corrupt-rate", "Fault: probability that an IMU frame has a flipped byte (default 0).", "p");
    opt("imu-stop", "Fault: IMU UNIT stops streaming after S seconds.", "unit:s");
    opt("imu-unplug", "Fault: IMU UNIT is unplugged (pty closed) after S seconds.", "unit:s");
    opt("imu-misalign", "IMU UNIT's misalignments are drawn up to DEG instead of 1 deg (an out-of-spec unit).", "unit:deg");
    addImuStreamOptions(p);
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
    const bool imus = p.isSet(QStringLiteral("imu-ports"));
    if (tcp && rtu)
        return usage(QStringLiteral("give at most one of --modbus-tcp and --modbus-rtu"));
    if (!tcp && !rtu && !imus)
        return usage(QStringLiteral("nothing to simulate: give --modbus-tcp, --modbus-rtu or --imu-ports"));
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
    } else if (rtu) {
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
    o.estop_after_s = number("estop-after-s", -1, 0, 1e9, &bad);
    SimImuOptions io;
    Eigen::Matrix3d mount = Eigen::Matrix3d::Identity();
    if (imus) {
        io.dir = p.value(QStringLiteral("imu-ports")).toStdString();
        if (!QFileInfo(QString::fromStdString(io.dir)).isDir())
            return usage(QStringLiteral("--imu-ports: '%1' is not a directory").arg(QString::fromStdString(io.dir)));
        io.units = int(number("units", 1, 1, 16, &bad));
        io.rate_hz = number("imu-rate-hz", 2460, 1, 100000, &bad);
        if (const QString e = readImuStreamOptions(p, io); !e.isEmpty())
            return usage(e);
        io.seed = std::uint64_t(number("imu-seed", 1, 0, 1e15, &bad));
        io.noise.arw_deg_per_rt_h = number("arw", io.noise.arw_deg_per_rt_h, 0, 1e3, &bad);
        io.noise.bias_instability_dph = number("bias-instability", io.noise.bias_instability_dph, 0, 1e5, &bad);
        if (p.value(QStringLiteral("latitude-deg")) == QLatin1String("none"))
            io.latitude_deg = std::numeric_limits<double>::quiet_NaN();
        else
            io.latitude_deg = number("latitude-deg", 45, -90, 90, &bad);
        io.temperature_rise_c = number("temp-rise-c", io.temperature_rise_c, -50, 100, &bad);
        io.temperature_tau_s = number("temp-tau-s", io.temperature_tau_s, 1e-3, 1e7, &bad);
        io.max_temp_coeff_dps_per_c = number("temp-coeff-dps-per-c", io.max_temp_coeff_dps_per_c, 0, 10, &bad);
        io.drop_frame_rate = number("imu-drop-rate", 0, 0, 1, &bad);
        io.corrupt_frame_rate = number("imu-corrupt-rate", 0, 0, 1, &bad);
        if (p.isSet(QStringLiteral("mount"))) {
            const auto r = mountRotation(p.value(QStringLiteral("mount")).toStdString());
            if (!r)
                return usage(QStringLiteral("--mount: '%1' is not +x, -x, +y, -y, +z or -z").arg(p.value(QStringLiteral("mount"))));
            mount = *r;
        }
        auto unitAt = [&](const char *name, int *unit, double *after) {
            if (!p.isSet(QString::fromLatin1(name)))
                return true;
            const QStringList parts = p.value(QString::fromLatin1(name)).split(QLatin1Char(':'));
            bool ok1 = false, ok2 = false;
            if (parts.size() == 2) {
                *unit = parts[0].toInt(&ok1);
                *after = parts[1].toDouble(&ok2);
            }
            if (!ok1 || !ok2 || *unit < 0 || *unit >= io.units || *after < 0) {
                usage(QStringLiteral("--%1: '%2' is not UNIT:SECONDS with UNIT in 0..%3")
                          .arg(QLatin1String(name), p.value(QString::fromLatin1(name))).arg(io.units - 1));
                return false;
            }
            return true;
        };
        if (!unitAt("imu-stop", &io.stop_unit, &io.stop_after_s) || !unitAt("imu-unplug", &io.unplug_unit, &io.unplug_after_s) ||
            !unitAt("imu-misalign", &io.misalign_unit, &io.misalign_unit_deg))
            return 2;
        if (io.misalign_unit >= 0 && io.misalign_unit_deg > 45)
            return usage(QStringLiteral("--imu-misalign: %1 deg is more than 45").arg(io.misalign_unit_deg));
    }
    if (bad)
        return 2;

    std::unique_ptr<SimController> sim;
    if (tcp || rtu) {
        sim = std::make_unique<SimController>(o);
        if (Status s = sim->start(); !s) {
            std::fprintf(stderr, "imualign-sim: %s\n", s.error().message().c_str());
            return 3;
        }
        if (tcp)
            std::printf("listening on %s:%d\n", o.host.c_str(), sim->port());
        else
            std::printf("listening on %s -> %s (slave %d)\n", o.rtu_link.c_str(), sim->ptyName().c_str(), o.slave_id);
    }
    std::unique_ptr<SimImuFarm> farm;
    if (imus) {
        // The IMUs sense the simulated table's axis 0 (a static fixture without a controller).
        SimController *table = sim.get();
        farm = std::make_unique<SimImuFarm>(io, [table] {
            if (!table)
                return TableMotion{};
            const imualign::AxisState a = table->axis(0);
            return TableMotion{a.rate_dps, a.position_deg};
        });
        farm->setMount(mount);
        if (Status s = farm->start(); !s) {
            std::fprintf(stderr, "imualign-sim: %s\n", s.error().message().c_str());
            return 3;
        }
        if (p.isSet(QStringLiteral("truth"))) {
            QSaveFile f(p.value(QStringLiteral("truth")));
            const QByteArray json = QJsonDocument(farm->truthJson()).toJson();
            if (!f.open(QIODevice::WriteOnly) || f.write(json) != json.size() || !f.commit()) {
                std::fprintf(stderr, "imualign-sim: --truth: cannot write '%s'\n", qPrintable(f.fileName()));
                return 3;
            }
        }
        const auto paths = farm->portPaths();
        for (std::size_t k = 0; k < paths.size(); ++k)
            std::printf("imu %zu on %s\n", k, paths[k].c_str());
    }
    std::fflush(stdout);

    // The simulated operator remounts the fixture by writing the mount register
    // (holding 908): the IMUs then sense the table about that fixture axis.
    QTimer mount_poll;
    std::uint16_t mount_code = 0;
    if (farm && sim) {
        QObject::connect(&mount_poll, &QTimer::timeout, &app, [&] {
            const std::uint16_t code = sim->holdingRegister(imualign::devices::sim::kSimMount);
            if (code == mount_code || code < 1 || code > 6)
                return;
            mount_code = code;
            farm->setMount(*mountRotation(imualign::devices::sim::kMountAxes[code - 1]));
            std::printf("mounted %s up\n", imualign::devices::sim::kMountAxes[code - 1]);
            std::fflush(stdout);
        });
        mount_poll.start(2);
    }

    if (pipe(g_signal_pipe) != 0)
        return 3;
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    QSocketNotifier notifier(g_signal_pipe[0], QSocketNotifier::Read);
    QObject::connect(&notifier, &QSocketNotifier::activated, &app, [&] { app.quit(); });
    const int rc = app.exec();
    if (farm)
        farm->stop();
    if (sim)
        sim->stop();
    return rc;
}
