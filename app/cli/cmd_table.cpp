// imualign table: manual control of the rate table for diagnostics and jogging.
#include "cli_common.h"
#include "commands.h"

#include "imualign/devices/modbus_rate_table.h"
#include "imualign/devices/safe_stop.h"
#include "imualign/devices/station_config.h"

#include <QElapsedTimer>
#include <QJsonObject>

#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>

namespace imualign::cli {

namespace {

using namespace imualign::devices;

// SIGINT/SIGTERM end a jog: the handler only writes to a pipe; the verb
// waits on it between state polls and then stops the table.
int g_stop_pipe[2] = {-1, -1};
volatile std::sig_atomic_t g_signal = 0;

void onStopSignal(int sig)
{
    g_signal = sig;
    const char b = 1;
    [[maybe_unused]] auto n = write(g_stop_pipe[1], &b, 1);
}

class StopSignals {
public:
    StopSignals()
    {
        if (pipe(g_stop_pipe) != 0)
            throw std::runtime_error("pipe failed");
        struct sigaction sa {};
        sa.sa_handler = onStopSignal;
        sigemptyset(&sa.sa_mask);
        sigaction(SIGINT, &sa, &old_int_);
        sigaction(SIGTERM, &sa, &old_term_);
    }
    ~StopSignals()
    {
        sigaction(SIGINT, &old_int_, nullptr);
        sigaction(SIGTERM, &old_term_, nullptr);
        ::close(g_stop_pipe[0]);
        ::close(g_stop_pipe[1]);
    }
    // Waits up to ms for a signal; true when one arrived.
    bool wait(int ms) const
    {
        pollfd p{g_stop_pipe[0], POLLIN, 0};
        int rc;
        do
            rc = poll(&p, 1, ms);
        while (rc < 0 && errno == EINTR && !g_signal);
        return g_signal != 0;
    }

private:
    struct sigaction old_int_ {};
    struct sigaction old_term_ {};
};

class StationFault : public std::runtime_error {
public:
    explicit StationFault(const DeviceError &e) : std::runtime_error(e.message()), error(e) {}
    DeviceError error;
};

template <class T>
T check(Outcome<T> o)
{
    if (!o)
        throw StationFault(o.error());
    return o.value();
}

QString flags(const TableState &s)
{
    QStringList f;
    if (s.enabled) f << QStringLiteral("enabled");
    if (s.in_motion) f << QStringLiteral("in-motion");
    if (s.at_rate) f << QStringLiteral("at-rate");
    if (s.in_position) f << QStringLiteral("in-position");
    if (s.fault) f << QStringLiteral("FAULT");
    if (s.estop) f << QStringLiteral("E-STOP");
    if (s.door_open) f << QStringLiteral("DOOR-OPEN");
    if (s.watchdog) f << QStringLiteral("WATCHDOG-STOP");
    if (f.isEmpty()) f << QStringLiteral("disabled");
    return f.join(QLatin1Char(' '));
}

QString stateLine(int axis, const TableState &s)
{
    return QStringLiteral("axis %1: rate %2 deg/s  position %3 deg  %4  fault code %5\n")
        .arg(axis)
        .arg(fixed(s.measured_rate_dps, 4))
        .arg(fixed(s.position_deg, 4))
        .arg(flags(s))
        .arg(s.fault_code);
}

QJsonObject stateJson(int axis, const TableState &s)
{
    return QJsonObject{{QStringLiteral("axis"), axis},
                       {QStringLiteral("measured_rate_dps"), s.measured_rate_dps},
                       {QStringLiteral("position_deg"), s.position_deg},
                       {QStringLiteral("enabled"), s.enabled},
                       {QStringLiteral("in_motion"), s.in_motion},
                       {QStringLiteral("at_rate"), s.at_rate},
                       {QStringLiteral("in_position"), s.in_position},
                       {QStringLiteral("fault"), s.fault},
                       {QStringLiteral("estop"), s.estop},
                       {QStringLiteral("door_open"), s.door_open},
                       {QStringLiteral("watchdog"), s.watchdog},
                       {QStringLiteral("fault_code"), s.fault_code}};
}

// Anything that ends a jog early: the controller stopped or refuses to move.
std::optional<QString> abnormal(const TableState &s)
{
    if (s.estop)
        return QStringLiteral("emergency stop active");
    if (s.door_open)
        return QStringLiteral("door open (interlock)");
    if (s.fault)
        return QStringLiteral("drive fault code %1").arg(s.fault_code);
    if (s.watchdog)
        return QStringLiteral("the controller's watchdog stopped the table");
    return std::nullopt;
}

const QStringList kActions = {QStringLiteral("status"), QStringLiteral("enable"),   QStringLiteral("disable"),
                              QStringLiteral("rate"),   QStringLiteral("position"), QStringLiteral("stop"),
                              QStringLiteral("estop"),  QStringLiteral("reset")};
const QStringList kValueOptions = {QStringLiteral("--station"), QStringLiteral("--axis"), QStringLiteral("--tcp"),
                                   QStringLiteral("--rtu"), QStringLiteral("--accel-dps2"), QStringLiteral("--move-rate-dps"),
                                   QStringLiteral("--duration-s"), QStringLiteral("--timeout-s")};

}  // namespace

int runTable(const QStringList &args)
{
    // The action and its value are positional; a value may be negative
    // ("rate -50"), which the option parser would take for an option.
    QStringList options{args.value(0)};
    QString action, value;
    bool want_value = false;
    for (qsizetype i = 1; i < args.size(); ++i) {
        const QString &a = args[i];
        if (want_value) {
            value = a;
            want_value = false;
        } else if (a.startsWith(QLatin1Char('-'))) {
            options << a;
            if (kValueOptions.contains(a) && i + 1 < args.size())
                options << args[++i];
        } else if (action.isEmpty()) {
            action = a;
            want_value = a == QLatin1String("rate") || a == QLatin1String("position");
        } else {
            options << a;  // the parser reports it
        }
    }

    VerbParser p(QStringLiteral("table"),
                 QStringLiteral("Manual control of the rate table: imualign table --station FILE ACTION\n"
                                "Actions: status | enable | disable | rate DPS | position DEG | stop | estop | reset\n"
                                "  rate DPS      holds the rate (heartbeat on) until --duration-s ends or SIGINT/SIGTERM,\n"
                                "                then stops (and disables if the station says so). Prints the state.\n"
                                "  position DEG  moves there and waits until in position (--timeout-s).\n"
                                "  stop          controlled stop of every axis (then disable if configured).\n"
                                "Exit codes: 0 ok, 2 usage / bad station file / command beyond the station limits,\n"
                                "3 station fault (no reply, refused by the controller, e-stop, fault, watchdog)."));
    p.addValueOption(QStringLiteral("station"), QStringLiteral("Station configuration JSON (required)."), QStringLiteral("file"));
    p.addValueOption(QStringLiteral("axis"), QStringLiteral("Table axis, 0-based (default 0)."), QStringLiteral("n"));
    p.addValueOption(QStringLiteral("tcp"), QStringLiteral("Override the station's connection: Modbus TCP HOST:PORT."), QStringLiteral("host:port"));
    p.addValueOption(QStringLiteral("rtu"), QStringLiteral("Override the station's connection: Modbus RTU on PATH (station's serial settings)."), QStringLiteral("path"));
    p.addValueOption(QStringLiteral("accel-dps2"), QStringLiteral("Acceleration limit (default: the station's max_accel_dps2)."), QStringLiteral("deg/s^2"));
    p.addValueOption(QStringLiteral("move-rate-dps"), QStringLiteral("Rate of a position move (default 30)."), QStringLiteral("deg/s"));
    p.addValueOption(QStringLiteral("duration-s"), QStringLiteral("rate: hold this long, then stop (default: until SIGINT/SIGTERM)."), QStringLiteral("s"));
    p.addValueOption(QStringLiteral("timeout-s"), QStringLiteral("position/stop: give up after this long (default 60)."), QStringLiteral("s"));
    if (!p.parse(options))
        return kExitOk;
    if (action.isEmpty())
        throw UsageError(QStringLiteral("missing action (status, enable, disable, rate DPS, position DEG, stop, estop, reset)"));
    if (!kActions.contains(action))
        throw UsageError(QStringLiteral("unknown action '%1'").arg(action));
    if (want_value || ((action == QLatin1String("rate") || action == QLatin1String("position")) && value.isEmpty()))
        throw UsageError(QStringLiteral("'%1' needs a value").arg(action));
    double target = 0;
    if (!value.isEmpty()) {
        bool okv = false;
        target = value.toDouble(&okv);
        if (!okv || !std::isfinite(target))
            throw UsageError(QStringLiteral("%1: '%2' is not a finite number").arg(action, value));
    }

    using D = VerbParser::Domain;
    Outcome<StationConfig> cfg = loadStationConfig(p.text(QStringLiteral("station")));
    if (!cfg)
        throw UsageError(QString::fromStdString(cfg.error().message()));
    ModbusTableOptions options_ = cfg.value().table;
    if (p.isSet(QStringLiteral("tcp"))) {
        const QString hp = p.text(QStringLiteral("tcp"));
        const qsizetype colon = hp.lastIndexOf(QLatin1Char(':'));
        bool okp = false;
        const int port = colon > 0 ? hp.mid(colon + 1).toInt(&okp) : 0;
        if (!okp || port < 1 || port > 65535)
            throw UsageError(QStringLiteral("--tcp: '%1' is not HOST:PORT").arg(hp));
        options_.link.transport = ModbusSettings::Transport::Tcp;
        options_.link.host = hp.left(colon).toStdString();
        options_.link.port = port;
    }
    if (p.isSet(QStringLiteral("rtu"))) {
        options_.link.transport = ModbusSettings::Transport::Rtu;
        options_.link.path = p.text(QStringLiteral("rtu")).toStdString();
    }
    const int axis = int(p.optionalNumber(QStringLiteral("axis"), D::NonNegative).value_or(0));
    const double accel = p.optionalNumber(QStringLiteral("accel-dps2"), D::Positive).value_or(options_.limits.max_accel_dps2);
    const double move_rate = p.optionalNumber(QStringLiteral("move-rate-dps"), D::Positive).value_or(30.0);
    const std::optional<double> duration = p.optionalNumber(QStringLiteral("duration-s"), D::NonNegative);
    const double timeout_s = p.optionalNumber(QStringLiteral("timeout-s"), D::Positive).value_or(60.0);
    if (axis >= options_.map.axes)
        throw UsageError(QStringLiteral("--axis: %1 does not exist (the table has %2)").arg(axis).arg(options_.map.axes));
    // Limits are checked before connecting: nothing is sent for a bad command.
    if (action == QLatin1String("rate"))
        if (Status s = checkRateCommand(options_.limits, target, accel); !s)
            throw UsageError(QString::fromStdString(s.error().message()));
    if (action == QLatin1String("position"))
        if (Status s = checkMoveCommand(options_.limits, target, move_rate, accel); !s)
            throw UsageError(QString::fromStdString(s.error().message()));

    StopSignals signals_;  // before connecting: a Ctrl-C at any point still stops the table
    ModbusRateTable table(options_);
    auto print = [&](const TableState &s) {
        if (p.json())
            printJson(stateJson(axis, s));
        else
            printText(stateLine(axis, s));
    };
    try {
        check(table.connect());
        if (action == QLatin1String("status")) {
            print(check(table.readState(axis)));
        } else if (action == QLatin1String("enable")) {
            check(table.enable(axis));
            print(check(table.readState(axis)));
        } else if (action == QLatin1String("disable")) {
            check(table.disable(axis));
            print(check(table.readState(axis)));
        } else if (action == QLatin1String("reset")) {
            check(table.resetFault(axis));
            print(check(table.readState(axis)));
        } else if (action == QLatin1String("estop")) {
            check(table.emergencyStop());
            print(check(table.readState(axis)));
        } else if (action == QLatin1String("stop")) {
            check(table.stopAll());
            QElapsedTimer t;
            t.start();
            TableState s = check(table.readState(axis));
            while (s.in_motion && t.elapsed() < timeout_s * 1000 && !signals_.wait(50))
                s = check(table.readState(axis));
            print(s);
            if (s.in_motion)
                throw StationFault(DeviceError{DeviceError::Code::Timeout, "the table is still turning after the stop", {}});
        } else {
            // rate / position: a run. Every way out of this scope stops the table.
            SafeStop guard(table);
            QElapsedTimer t;
            t.start();
            if (action == QLatin1String("rate"))
                check(table.commandRate(axis, target, accel));
            else
                check(table.moveTo(axis, target, move_rate, accel));
            if (!p.json())
                printText(QStringLiteral("%1 %2 on axis %3; %4\n")
                              .arg(action, value)
                              .arg(axis)
                              .arg(action == QLatin1String("rate") ? QStringLiteral("SIGINT/SIGTERM stops")
                                                                   : QStringLiteral("waiting until in position")));
            qint64 last_print = -1000;
            TableState s;
            for (;;) {
                s = check(table.readState(axis));
                if (const auto why = abnormal(s))
                    throw StationFault(DeviceError{DeviceError::Code::DeviceFault, why->toStdString(), {}});
                if (action == QLatin1String("position") && s.in_position)
                    break;
                if (action == QLatin1String("position") && t.elapsed() > timeout_s * 1000)
                    throw StationFault(DeviceError{DeviceError::Code::Timeout, "not in position within --timeout-s", {}});
                if (duration && t.elapsed() >= *duration * 1000)
                    break;
                if (!p.json() && t.elapsed() - last_print >= 500) {
                    printText(stateLine(axis, s));
                    last_print = t.elapsed();
                }
                if (signals_.wait(50)) {
                    if (!p.json())
                        printText(QStringLiteral("signal %1: stopping the table\n").arg(int(g_signal)));
                    break;
                }
            }
            check(guard.stopNow());
            // Report the table at rest, not halfway through its deceleration.
            QElapsedTimer braking;
            braking.start();
            s = check(table.readState(axis));
            while (s.in_motion && braking.elapsed() < timeout_s * 1000) {
                signals_.wait(50);
                s = check(table.readState(axis));
            }
            print(s);
            if (s.in_motion)
                throw StationFault(DeviceError{DeviceError::Code::Timeout, "the table is still turning after the stop", {}});
        }
    } catch (const StationFault &e) {
        // SafeStop (if any) has already commanded the stop on the way out.
        std::fprintf(stderr, "imualign table: %s\n", e.what());
        return kExitStation;
    }
    return kExitOk;
}

}  // namespace imualign::cli
