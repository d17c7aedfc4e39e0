// imualign-sim's options (sim_options.h). Table and IMU options are declared
// and parsed by separate functions.
#include "sim_options.h"

#include "imualign/core/imu_frame.h"
#include "imualign/devices/register_map.h"

#include <QFileInfo>

#include <limits>

namespace imualign::sim_app {

using namespace imualign::devices;

namespace {

void opt(QCommandLineParser &p, const char *name, const char *help, const char *value = nullptr)
{
    if (value)
        p.addOption(QCommandLineOption(QString::fromLatin1(name), QString::fromLatin1(help), QString::fromLatin1(value)));
    else
        p.addOption(QCommandLineOption(QString::fromLatin1(name), QString::fromLatin1(help)));
}

// Reads numeric options; the first bad one is kept as the usage error.
struct Numbers {
    const QCommandLineParser &p;
    std::optional<QString> error;
    double operator()(const char *name, double fallback, double lo, double hi)
    {
        if (!p.isSet(QString::fromLatin1(name)))
            return fallback;
        bool okv = false;
        const double v = p.value(QString::fromLatin1(name)).toDouble(&okv);
        if ((!okv || v < lo || v > hi) && !error)
            error = QStringLiteral("--%1: '%2' must be a number in [%3, %4]")
                        .arg(QLatin1String(name), p.value(QString::fromLatin1(name)))
                        .arg(lo)
                        .arg(hi);
        return v;
    }
};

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

void declareTableOptions(QCommandLineParser &p)
{
    opt(p, "modbus-tcp", "Serve Modbus TCP on HOST:PORT (PORT 0: any free port, printed).", "host:port");
    opt(p, "modbus-rtu", "Serve Modbus RTU on a new pty; PATH becomes a symlink to it.", "path");
    opt(p, "slave-id", "RTU slave address (default 1).", "id");
    opt(p, "map", "Register map JSON to serve, any layout (default: the built-in resources/maps/imualign-sim.json).", "file");
    opt(p, "axes", "Number of axes, 1-3 (default: the map's).", "n");
    opt(p, "non-orthogonality-arcsec",
        "With --axes 2: the inner axis tilted this much toward the outer axis (the table's true non-orthogonality; default 0).", "arcsec");
    opt(p, "tick-hz", "Model step rate (default 1000).", "hz");
    opt(p, "watchdog-ms", "Heartbeat timeout that brings the table to a controlled stop; 0 = off (default 500).", "ms");
    opt(p, "max-accel-dps2", "Drive acceleration limit (default 500).", "deg/s^2");
    opt(p, "overspeed-dps", "Rate that trips the overspeed fault (default 1000).", "deg/s");
    opt(p, "settle-s", "Time within the settle band before 'at rate' (default 0.1).", "s");
    opt(p, "settle-band-dps", "Settle band (default 0.05).", "deg/s");
    opt(p, "ripple-dps", "Encoder ripple amplitude on the measured rate (default 0).", "deg/s");
    opt(p, "ripple-per-rev", "Ripple cycles per revolution (default 1).", "n");
    opt(p, "noise-dps", "White noise (1 sigma) on the measured rate (default 0).", "deg/s");
    opt(p, "seed", "Noise seed (default 1).", "n");
    opt(p, "enable-delay-ms", "Personality: the drive reports enabled (and accepts motion) only this long after the enable (default 0).", "ms");
    opt(p, "keep-setpoint", "Personality: a velocity-mode drive that keeps its rate set point across a stop and follows it whenever enabled.");
    opt(p, "reply-delay-ms", "Fault: delay every reply (slow device).", "ms");
    opt(p, "no-reply", "Fault: never reply (until register 901 is cleared).");
    opt(p, "exception", "Fault: answer every request with this Modbus exception code (until 903 is cleared).", "code");
    opt(p, "estop", "Fault: start with the e-stop pressed.");
    opt(p, "door-open", "Fault: start with the door open (interlock).");
    opt(p, "stall", "Fault: this axis is mechanically blocked (following-error fault).", "axis");
    opt(p, "drive-fault-after-s", "Fault: drive fault on axis 0 this long after the first motion command.", "s");
    opt(p, "estop-after-s", "Fault: the e-stop is pressed this long after the first motion command.", "s");
}

std::optional<QString> parseTableOptions(const QCommandLineParser &p, AppOptions &a)
{
    SimOptions &o = a.table;
    Numbers number{p, {}};
    a.tcp = p.isSet(QStringLiteral("modbus-tcp"));
    a.rtu = p.isSet(QStringLiteral("modbus-rtu"));
    if (a.tcp && a.rtu)
        return QStringLiteral("give at most one of --modbus-tcp and --modbus-rtu");
    if (a.tcp) {
        const QString hp = p.value(QStringLiteral("modbus-tcp"));
        const qsizetype colon = hp.lastIndexOf(QLatin1Char(':'));
        bool okp = false;
        const int port = colon > 0 ? hp.mid(colon + 1).toInt(&okp) : -1;
        if (!okp || port < 0 || port > 65535)
            return QStringLiteral("--modbus-tcp: '%1' is not HOST:PORT").arg(hp);
        o.transport = SimOptions::Transport::Tcp;
        o.host = hp.left(colon).toStdString();
        o.port = port;
    } else if (a.rtu) {
        o.transport = SimOptions::Transport::Rtu;
        o.rtu_link = p.value(QStringLiteral("modbus-rtu")).toStdString();
        o.slave_id = int(number("slave-id", 1, 1, 247));
    }
    if (p.isSet(QStringLiteral("map"))) {
        Outcome<RegisterMap> m = loadRegisterMap(p.value(QStringLiteral("map")));
        if (!m)
            return QString::fromStdString(m.error().message());
        o.map = m.value();
    }
    o.map.axes = int(number("axes", o.map.axes, 1, 3));
    if (o.map.axes > 1 && o.map.axis_stride == 0)
        return QStringLiteral("--axes: the map has no axis_stride");
    o.model.axes = o.map.axes;
    a.non_orthogonality_arcsec = number("non-orthogonality-arcsec", 0, -3600, 3600);
    if (p.isSet(QStringLiteral("non-orthogonality-arcsec")) && o.map.axes != 2)
        return QStringLiteral("--non-orthogonality-arcsec needs --axes 2");
    o.tick_hz = number("tick-hz", 1000, 1, 100000);
    o.model.watchdog_timeout_s = number("watchdog-ms", 500, 0, 600000) / 1000.0;
    o.model.axis.max_accel_dps2 = number("max-accel-dps2", o.model.axis.max_accel_dps2, 1e-6, 1e9);
    o.model.axis.overspeed_dps = number("overspeed-dps", o.model.axis.overspeed_dps, 1e-6, 1e9);
    o.model.axis.settle_time_s = number("settle-s", o.model.axis.settle_time_s, 0, 1e6);
    o.model.axis.settle_band_dps = number("settle-band-dps", o.model.axis.settle_band_dps, 0, 1e6);
    o.model.axis.ripple_dps = number("ripple-dps", 0, 0, 1e6);
    o.model.axis.ripple_cycles_per_rev = number("ripple-per-rev", 1, 0, 1e6);
    o.model.axis.noise_dps = number("noise-dps", 0, 0, 1e6);
    o.model.seed = std::uint64_t(number("seed", 1, 0, 1e15));
    o.enable_delay_ms = int(number("enable-delay-ms", 0, 0, 600000));
    o.keep_setpoint = p.isSet(QStringLiteral("keep-setpoint"));
    o.reply_delay_ms = int(number("reply-delay-ms", 0, 0, 600000));
    o.drop_all_replies = p.isSet(QStringLiteral("no-reply"));
    o.exception_code = int(number("exception", 0, 0, 255));
    o.estop = p.isSet(QStringLiteral("estop"));
    o.door_open = p.isSet(QStringLiteral("door-open"));
    o.stall_axis = int(number("stall", -1, 0, o.map.axes - 1));
    o.drive_fault_after_s = number("drive-fault-after-s", -1, 0, 1e9);
    o.estop_after_s = number("estop-after-s", -1, 0, 1e9);
    return number.error;
}

void declareImuOptions(QCommandLineParser &p)
{
    opt(p, "imu-ports", "Simulated IMUs: create their ptys as DIR/imu0, DIR/imu1, ...", "dir");
    opt(p, "units", "Number of simulated IMUs on the fixture, 1-16 (default 1).", "n");
    opt(p, "imu-rate-hz", "IMU output data rate (default 2460).", "hz");
    opt(p, "imu-seed", "Seed of the IMUs' true response, bias and noise (default 1).", "n");
    opt(p, "truth", "Write the IMUs' ground truth (true M per unit, biases, noise, seed) as JSON to FILE.", "file");
    opt(p, "arw", "IMU angle random walk (default 0.3).", "deg/sqrt(h)");
    opt(p, "bias-instability", "IMU bias instability (default 6).", "deg/h");
    opt(p, "latitude-deg", "Latitude for Earth rate (default 45; 'none' to leave it out).", "deg");
    opt(p, "mount", "Fixture axis along the table axis: +x, -x, +y, -y, +z, -z (default +z).", "axis");
    opt(p, "temp-rise-c", "IMU self-heating after start: T0 + rise (1 - exp(-t/tau)) (default 5; 0 = constant).", "degC");
    opt(p, "temp-tau-s", "Time constant of the self-heating (default 600).", "s");
    opt(p, "temp-coeff-dps-per-c", "Largest bias temperature coefficient per gyro, seeded (default 0.001; with --chamber-tcp 0).", "deg/s/degC");
    opt(p, "imu-m-per-c", "Largest first-order temperature coefficient of each element of M, seeded in +/- this (default 0; with --chamber-tcp 5e-5).", "1/degC");
    opt(p, "imu-m-per-c2", "Largest second-order temperature coefficient of each element of M (default 0; with --chamber-tcp 2e-7).", "1/degC^2");
    opt(p, "imu-bias-per-c", "Largest first-order temperature coefficient of each gyro's bias (default 0; with --chamber-tcp 1e-3).", "deg/s/degC");
    opt(p, "imu-bias-per-c2", "Largest second-order temperature coefficient of each gyro's bias (default 0; with --chamber-tcp 1e-5).", "deg/s/degC^2");
    opt(p, "imu-drop-rate", "Fault: probability that an IMU frame is not sent (default 0).", "p");
    opt(p, "imu-corrupt-rate", "Fault: probability that an IMU frame has a flipped byte (default 0).", "p");
    opt(p, "imu-stop", "Fault: IMU UNIT stops streaming after S seconds.", "unit:s");
    opt(p, "imu-unplug", "Fault: IMU UNIT is unplugged (pty closed) after S seconds.", "unit:s");
    opt(p, "imu-misalign", "IMU UNIT's misalignments are drawn up to DEG instead of 1 deg (an out-of-spec unit).", "unit:deg");
    addImuStreamOptions(p);
}

std::optional<QString> parseImuOptions(const QCommandLineParser &p, AppOptions &a)
{
    a.imus = p.isSet(QStringLiteral("imu-ports"));
    if (!a.imus)
        return std::nullopt;
    SimImuOptions &io = a.imu;
    Numbers number{p, {}};
    io.dir = p.value(QStringLiteral("imu-ports")).toStdString();
    if (!QFileInfo(QString::fromStdString(io.dir)).isDir())
        return QStringLiteral("--imu-ports: '%1' is not a directory").arg(QString::fromStdString(io.dir));
    io.units = int(number("units", 1, 1, 16));
    io.rate_hz = number("imu-rate-hz", 2460, 1, 100000);
    if (const QString e = readImuStreamOptions(p, io); !e.isEmpty())
        return e;
    io.seed = std::uint64_t(number("imu-seed", 1, 0, 1e15));
    io.noise.arw_deg_per_rt_h = number("arw", io.noise.arw_deg_per_rt_h, 0, 1e3);
    io.noise.bias_instability_dph = number("bias-instability", io.noise.bias_instability_dph, 0, 1e5);
    if (p.value(QStringLiteral("latitude-deg")) == QLatin1String("none"))
        io.latitude_deg = std::numeric_limits<double>::quiet_NaN();
    else
        io.latitude_deg = number("latitude-deg", 45, -90, 90);
    // With a simulated chamber the units take their temperature from its unit
    // masses (main.cpp), and their thermal behaviour is the truth's
    // coefficients: realistic MEMS spreads unless given (docs/chamber.md).
    const bool chamber = p.isSet(QStringLiteral("chamber-tcp"));
    for (const char *self_heating : {"temp-rise-c", "temp-tau-s"})
        if (chamber && p.isSet(QString::fromLatin1(self_heating)))
            return QStringLiteral("--%1: with --chamber-tcp the IMUs take the chamber's unit temperatures, not a self-heating curve")
                .arg(QLatin1String(self_heating));
    io.temperature_rise_c = number("temp-rise-c", io.temperature_rise_c, -50, 100);
    io.temperature_tau_s = number("temp-tau-s", io.temperature_tau_s, 1e-3, 1e7);
    io.max_temp_coeff_dps_per_c = number("temp-coeff-dps-per-c", chamber ? 0 : io.max_temp_coeff_dps_per_c, 0, 10);
    io.max_M_per_c = number("imu-m-per-c", chamber ? 5e-5 : 0, 0, 1e-2);
    io.max_M_per_c2 = number("imu-m-per-c2", chamber ? 2e-7 : 0, 0, 1e-4);
    io.max_bias_per_c_dps = number("imu-bias-per-c", chamber ? 1e-3 : 0, 0, 1);
    io.max_bias_per_c2_dps = number("imu-bias-per-c2", chamber ? 1e-5 : 0, 0, 1e-2);
    io.drop_frame_rate = number("imu-drop-rate", 0, 0, 1);
    io.corrupt_frame_rate = number("imu-corrupt-rate", 0, 0, 1);
    if (number.error)
        return number.error;
    if (p.isSet(QStringLiteral("mount"))) {
        const auto r = mountRotation(p.value(QStringLiteral("mount")).toStdString());
        if (!r)
            return QStringLiteral("--mount: '%1' is not +x, -x, +y, -y, +z or -z").arg(p.value(QStringLiteral("mount")));
        a.mount = *r;
    }
    auto unitAt = [&](const char *name, int *unit, double *after) -> std::optional<QString> {
        if (!p.isSet(QString::fromLatin1(name)))
            return std::nullopt;
        const QStringList parts = p.value(QString::fromLatin1(name)).split(QLatin1Char(':'));
        bool ok1 = false, ok2 = false;
        if (parts.size() == 2) {
            *unit = parts[0].toInt(&ok1);
            *after = parts[1].toDouble(&ok2);
        }
        if (!ok1 || !ok2 || *unit < 0 || *unit >= io.units || *after < 0)
            return QStringLiteral("--%1: '%2' is not UNIT:SECONDS with UNIT in 0..%3")
                .arg(QLatin1String(name), p.value(QString::fromLatin1(name)))
                .arg(io.units - 1);
        return std::nullopt;
    };
    if (auto e = unitAt("imu-stop", &io.stop_unit, &io.stop_after_s))
        return e;
    if (auto e = unitAt("imu-unplug", &io.unplug_unit, &io.unplug_after_s))
        return e;
    if (auto e = unitAt("imu-misalign", &io.misalign_unit, &io.misalign_unit_deg))
        return e;
    if (io.misalign_unit >= 0 && io.misalign_unit_deg > 45)
        return QStringLiteral("--imu-misalign: %1 deg is more than 45").arg(io.misalign_unit_deg);
    a.truth_path = p.value(QStringLiteral("truth"));
    return std::nullopt;
}

}  // namespace imualign::sim_app
