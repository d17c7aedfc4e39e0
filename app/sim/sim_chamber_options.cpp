// imualign-sim's chamber options (sim_options.h, docs/chamber.md).
#include "sim_options.h"

#include "imualign/devices/chamber_map.h"

namespace imualign::sim_app {

using namespace imualign::devices;

void declareChamberOptions(QCommandLineParser &p)
{
    const auto add = [&p](const char *name, const char *help, const char *value) {
        p.addOption(QCommandLineOption(QString::fromLatin1(name), QString::fromLatin1(help), QString::fromLatin1(value)));
    };
    add("chamber-tcp", "Serve a simulated temperature chamber (Modbus TCP) on HOST:PORT, its own port (PORT 0: any free port, printed).",
        "host:port");
    add("chamber-map", "The chamber's register map (default: the built-in imualign-sim chamber map).", "file");
    add("chamber-time-scale", "Simulated chamber seconds per real second, 1 .. 100000 (default 1).", "x");
    add("chamber-air-tau-s", "Time constant of the chamber air, s (default 120).", "s");
    add("chamber-unit-tau-s", "Time constants of the units' masses, s, one per unit, comma-separated (default 600 for each of --units, "
                              "else 600,600,600,600); with --imu-ports IMU k takes unit mass k's temperature.",
        "list");
    add("chamber-ambient-c", "Room temperature, C: where air and units start (default 23).", "c");
    p.addOption(QCommandLineOption(QStringLiteral("chamber-no-reply"), QStringLiteral("Fault: the chamber never replies.")));
    add("chamber-alarm-at", "Fault: the controller raises its alarm (code 3) and stops S chamber seconds after a client first writes the "
                            "set point (a run's first command; at --chamber-time-scale X that is S/X s on the clock), once; 0 .. 1e7.",
        "s");
}

namespace {

// A number option in [lo, hi]; false (with the usage error) when it is not.
bool number(const QCommandLineParser &p, const char *name, double lo, double hi, double &out, std::optional<QString> &error)
{
    if (!p.isSet(QString::fromLatin1(name)))
        return true;
    bool okv = false;
    const double v = p.value(QString::fromLatin1(name)).toDouble(&okv);
    if (!okv || !(v >= lo && v <= hi)) {
        error = QStringLiteral("--%1: '%2' must be a number in [%3, %4]")
                    .arg(QLatin1String(name), p.value(QString::fromLatin1(name)))
                    .arg(lo)
                    .arg(hi);
        return false;
    }
    out = v;
    return true;
}

}  // namespace

std::optional<QString> parseChamberOptions(const QCommandLineParser &p, AppOptions &a)
{
    const QStringList chamber_only = {QStringLiteral("chamber-map"), QStringLiteral("chamber-time-scale"),
                                      QStringLiteral("chamber-air-tau-s"), QStringLiteral("chamber-unit-tau-s"),
                                      QStringLiteral("chamber-ambient-c"), QStringLiteral("chamber-no-reply"),
                                      QStringLiteral("chamber-alarm-at")};
    a.chamber = p.isSet(QStringLiteral("chamber-tcp"));
    for (const QString &name : chamber_only)
        if (!a.chamber && p.isSet(name))
            return QStringLiteral("--%1 needs --chamber-tcp").arg(name);
    if (!a.chamber)
        return std::nullopt;
    SimChamberOptions &o = a.chamber_sim;
    const QString hp = p.value(QStringLiteral("chamber-tcp"));
    const int colon = int(hp.lastIndexOf(QLatin1Char(':')));
    bool okp = false;
    const int port = colon > 0 ? hp.mid(colon + 1).toInt(&okp) : -1;
    if (!okp || port < 0 || port > 65535)
        return QStringLiteral("--chamber-tcp: '%1' is not HOST:PORT").arg(hp);
    o.host = hp.left(colon).toStdString();
    o.port = port;
    std::optional<QString> error;
    if (!number(p, "chamber-time-scale", 1, 100000, o.time_scale, error) ||
        !number(p, "chamber-air-tau-s", 1, 1e6, o.model.air_tau_s, error) ||
        !number(p, "chamber-ambient-c", -50, 60, o.model.ambient_c, error) ||
        !number(p, "chamber-alarm-at", 0, 1e7, o.alarm_at_s, error))
        return error;
    if (p.isSet(QStringLiteral("chamber-unit-tau-s"))) {
        o.model.unit_tau_s.clear();
        const QStringList parts = p.value(QStringLiteral("chamber-unit-tau-s")).split(QLatin1Char(','));
        for (const QString &part : parts) {
            bool okv = false;
            const double tau = part.trimmed().toDouble(&okv);
            if (!okv || !(tau >= 1 && tau <= 1e6) || parts.size() > 16)
                return QStringLiteral("--chamber-unit-tau-s: '%1' must be 1 to 16 numbers in [1, 1e6], comma-separated")
                    .arg(p.value(QStringLiteral("chamber-unit-tau-s")));
            o.model.unit_tau_s.push_back(tau);
        }
    } else {
        o.model.unit_tau_s.assign(a.imus ? std::size_t(a.imu.units) : 4, 600);  // one mass per simulated IMU
    }
    if (a.imus && int(o.model.unit_tau_s.size()) < a.imu.units)
        return QStringLiteral("--chamber-unit-tau-s gives %1 unit masses but --units is %2: give one per IMU")
            .arg(o.model.unit_tau_s.size())
            .arg(a.imu.units);
    if (p.isSet(QStringLiteral("chamber-map"))) {
        Outcome<ChamberMap> m = loadChamberMap(p.value(QStringLiteral("chamber-map")));
        if (!m)
            return QStringLiteral("--chamber-map: %1").arg(QString::fromStdString(m.error().message()));
        o.map = m.value();
    }
    o.no_reply = p.isSet(QStringLiteral("chamber-no-reply"));
    return std::nullopt;
}

}  // namespace imualign::sim_app
