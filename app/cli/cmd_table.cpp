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
#include <map>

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
T check(const Outcome<T> &o)
{
    if (!o)
        throw StationFault(o.error());
    return o.value();
}

QString flags(const TableState &s) { return QString::fromStdString(stateFlags(s)); }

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
    if (const std::string why = s.alarm(); !why.empty())
        return QString::fromStdString(why);
    return std::nullopt;
}

const QStringList kActions = {QStringLiteral("status"), QStringLiteral("enable"),   QStringLiteral("disable"),
                              QStringLiteral("rate"),   QStringLiteral("position"), QStringLiteral("stop"),
                              QStringLiteral("estop"),  QStringLiteral("reset")};
const QStringList kValueOptions = {QStringLiteral("--station"), QStringLiteral("--axis"), QStringLiteral("--tcp"),
                                   QStringLiteral("--rtu"), QStringLiteral("--accel-dps2"), QStringLiteral("--move-rate-dps"),
                                   QStringLiteral("--duration-s"), QStringLiteral("--timeout-s")};

// The command line of one `imualign table` call, checked.
struct Verb {
    QString action, value;
    double target = 0;
    int axis = 0;
    double accel = 0, move_rate = 30;
    std::optional<double> duration;
    bool enable_first = false;  // --enable: rate/position may enable the servo first
    bool json = false;
};

// One verb against a connected table.
class Session {
public:
    Session(ModbusRateTable &table, const Verb &verb, const StopSignals &stop_signals) : table_(table), v_(verb), signals_(stop_signals) {}

    void print(const TableState &s) const
    {
        if (v_.json)
            printJson(stateJson(v_.axis, s));
        else
            printText(stateLine(v_.axis, s));
    }
    TableState state() const { return check(table_.readState(v_.axis)); }
    void status() const { print(state()); }
    void enable() const
    {
        check(table_.enable(v_.axis));  // returns once the table reports it enabled
        print(state());
    }
    void disable() const
    {
        check(table_.disable(v_.axis));
        print(state());
    }
    void reset() const
    {
        check(table_.resetFault(v_.axis));  // returns once the fault is gone
        print(state());
    }
    void estop() const
    {
        check(table_.emergencyStop());  // returns once at rest
        print(state());
    }
    void stop() const
    {
        check(table_.stopAll());  // zero set point, stop, confirmed by the measured rate
        print(state());
    }
    void rate() const;
    void position() const;

private:
    // Motion needs an enabled servo: refused (exit 2) unless --enable.
    void requireEnabled() const
    {
        if (state().enabled)
            return;
        if (!v_.enable_first)
            throw UsageError(QStringLiteral("the servo on axis %1 is disabled: run 'imualign table enable' first, or give --enable")
                                 .arg(v_.axis));
        check(table_.enable(v_.axis));
    }
    void stopAndReport(SafeStop &guard) const
    {
        check(guard.stopNow());  // confirmed at rest (by the measured rate) before it returns
        print(state());
    }

    ModbusRateTable &table_;
    const Verb &v_;
    const StopSignals &signals_;
};

void Session::rate() const
{
    requireEnabled();
    SafeStop guard(table_);  // every way out of this scope stops the table
    QElapsedTimer t;
    t.start();
    check(table_.commandRate(v_.axis, v_.target, v_.accel));
    if (!v_.json)
        printText(QStringLiteral("rate %1 on axis %2; SIGINT/SIGTERM stops\n").arg(v_.value).arg(v_.axis));
    const int at_rate_timeout_ms = table_.options().waits.at_rate_timeout_ms;
    qint64 last_print = -1000;
    bool at_rate = false;
    for (;;) {
        const TableState s = state();
        if (const auto why = abnormal(s))
            throw StationFault(DeviceError{DeviceError::Code::DeviceFault, why->toStdString(), {}});
        if (s.at_rate && !at_rate && !v_.json)
            printText(QStringLiteral("at rate after %1 ms\n").arg(t.elapsed()));
        at_rate = at_rate || s.at_rate;
        if (!at_rate && t.elapsed() > at_rate_timeout_ms)
            throw StationFault(DeviceError{DeviceError::Code::Timeout,
                                           "the table did not reach " + v_.value.toStdString() + " deg/s within " +
                                               std::to_string(at_rate_timeout_ms) + " ms (at_rate_timeout_ms)",
                                           "last read: " + describeState(s)});
        if (v_.duration && t.elapsed() >= *v_.duration * 1000)
            break;
        if (!v_.json && t.elapsed() - last_print >= 500) {
            printText(stateLine(v_.axis, s));
            last_print = t.elapsed();
        }
        if (signals_.wait(50)) {
            if (!v_.json)
                printText(QStringLiteral("signal %1: stopping the table\n").arg(int(g_signal)));
            break;
        }
    }
    stopAndReport(guard);
}

void Session::position() const
{
    requireEnabled();
    SafeStop guard(table_);
    check(table_.moveTo(v_.axis, v_.target, v_.move_rate, v_.accel));
    if (!v_.json)
        printText(QStringLiteral("position %1 on axis %2; waiting until in position\n").arg(v_.value).arg(v_.axis));
    const TableState s = check(table_.awaitState(v_.axis, Awaited::InPosition, table_.options().waits.position_timeout_ms,
                                                 [this] { return signals_.wait(0); }));
    if (!s.in_position && !v_.json)
        printText(QStringLiteral("signal %1: stopping the table\n").arg(int(g_signal)));
    stopAndReport(guard);
}

// Splits the action and its value (positional; a value may be negative,
// "rate -50", which the option parser would take for an option) from the options.
QStringList splitArgs(const QStringList &args, Verb &v, bool &want_value)
{
    QStringList options{args.value(0)};
    for (qsizetype i = 1; i < args.size(); ++i) {
        const QString &a = args[i];
        if (want_value) {
            v.value = a;
            want_value = false;
        } else if (a.startsWith(QLatin1Char('-'))) {
            options << a;
            if (kValueOptions.contains(a) && i + 1 < args.size())
                options << args[++i];
        } else if (v.action.isEmpty()) {
            v.action = a;
            want_value = a == QLatin1String("rate") || a == QLatin1String("position");
        } else {
            options << a;  // the parser reports it
        }
    }
    return options;
}

void declareOptions(VerbParser &p)
{
    p.addValueOption(QStringLiteral("station"), QStringLiteral("Station configuration JSON (required)."), QStringLiteral("file"));
    p.addValueOption(QStringLiteral("axis"), QStringLiteral("Table axis, 0-based (default 0)."), QStringLiteral("n"));
    p.addValueOption(QStringLiteral("tcp"), QStringLiteral("Override the station's connection: Modbus TCP HOST:PORT."), QStringLiteral("host:port"));
    p.addValueOption(QStringLiteral("rtu"), QStringLiteral("Override the station's connection: Modbus RTU on PATH (station's serial settings)."), QStringLiteral("path"));
    p.addValueOption(QStringLiteral("accel-dps2"), QStringLiteral("Acceleration limit (default: the station's max_accel_dps2)."), QStringLiteral("deg/s^2"));
    p.addValueOption(QStringLiteral("move-rate-dps"), QStringLiteral("Rate of a position move (default 30)."), QStringLiteral("deg/s"));
    p.addValueOption(QStringLiteral("duration-s"), QStringLiteral("rate: hold this long, then stop (default: until SIGINT/SIGTERM)."), QStringLiteral("s"));
    p.addValueOption(QStringLiteral("timeout-s"), QStringLiteral("position/stop: give up after this long (default: the station's position_timeout_ms / stop_timeout_ms)."), QStringLiteral("s"));
    p.addFlag(QStringLiteral("enable"), QStringLiteral("rate/position: enable the servo first if it is disabled (otherwise refused, exit 2)."));
}

// The station's table options with the command line's overrides.
ModbusTableOptions tableOptions(const VerbParser &p)
{
    Outcome<StationConfig> cfg = loadStationConfig(p.text(QStringLiteral("station")));
    if (!cfg)
        throw UsageError(QString::fromStdString(cfg.error().message()));
    ModbusTableOptions o = cfg.value().table;
    if (p.isSet(QStringLiteral("tcp"))) {
        const QString hp = p.text(QStringLiteral("tcp"));
        const qsizetype colon = hp.lastIndexOf(QLatin1Char(':'));
        bool okp = false;
        const int port = colon > 0 ? hp.mid(colon + 1).toInt(&okp) : 0;
        if (!okp || port < 1 || port > 65535)
            throw UsageError(QStringLiteral("--tcp: '%1' is not HOST:PORT").arg(hp));
        o.link.transport = ModbusSettings::Transport::Tcp;
        o.link.host = hp.left(colon).toStdString();
        o.link.port = port;
    }
    if (p.isSet(QStringLiteral("rtu"))) {
        o.link.transport = ModbusSettings::Transport::Rtu;
        o.link.path = p.text(QStringLiteral("rtu")).toStdString();
    }
    if (const auto t = p.optionalNumber(QStringLiteral("timeout-s"), VerbParser::Domain::Positive)) {
        o.waits.stop_timeout_ms = int(std::min(*t * 1000, 3.6e6));
        o.waits.position_timeout_ms = o.waits.stop_timeout_ms;
    }
    return o;
}

// Everything that can be refused before connecting: nothing is sent for a bad command.
void checkVerb(const Verb &v, const ModbusTableOptions &o)
{
    if (v.axis >= o.map.axes)
        throw UsageError(QStringLiteral("--axis: %1 does not exist (the table has %2)").arg(v.axis).arg(o.map.axes));
    static const std::map<QString, const char *> needs = {{QStringLiteral("position"), act::kPosition},
                                                          {QStringLiteral("estop"), act::kEStop},
                                                          {QStringLiteral("reset"), act::kReset}};
    if (const auto it = needs.find(v.action); it != needs.end() && !o.map.action(it->second))
        throw UsageError(QString::fromStdString(o.map.missing(it->second)));
    if (v.action == QLatin1String("rate"))
        if (Status s = checkRateCommand(o.limits, v.target, v.accel); !s)
            throw UsageError(QString::fromStdString(s.error().message()));
    if (v.action == QLatin1String("position"))
        if (Status s = checkMoveCommand(o.limits, v.target, v.move_rate, v.accel); !s)
            throw UsageError(QString::fromStdString(s.error().message()));
}

void runVerb(const Session &s, const QString &action)
{
    if (action == QLatin1String("status"))
        s.status();
    else if (action == QLatin1String("enable"))
        s.enable();
    else if (action == QLatin1String("disable"))
        s.disable();
    else if (action == QLatin1String("reset"))
        s.reset();
    else if (action == QLatin1String("estop"))
        s.estop();
    else if (action == QLatin1String("stop"))
        s.stop();
    else if (action == QLatin1String("rate"))
        s.rate();
    else
        s.position();
}

}  // namespace

int tableCommand(const QStringList &args)
{
    Verb v;
    bool want_value = false;
    const QStringList options = splitArgs(args, v, want_value);
    VerbParser p(QStringLiteral("table"),
                 QStringLiteral("Manual control of the rate table: imualign table --station FILE ACTION\n"
                                "Actions: status | enable | disable | rate DPS | position DEG | stop | estop | reset\n"
                                "  enable/disable  returns once the table reports it (enable_timeout_ms).\n"
                                "  rate DPS      holds the rate (heartbeat on) until --duration-s ends or SIGINT/SIGTERM,\n"
                                "                then stops (and disables if the station says so). Needs an enabled servo\n"
                                "                (or --enable). Prints the state.\n"
                                "  position DEG  moves there and waits until in position (position_timeout_ms, --timeout-s).\n"
                                "  stop          zero set point and controlled stop of every axis, confirmed at rest.\n"
                                "Exit codes: 0 ok, 2 usage / bad station file / command beyond the station limits /\n"
                                "a verb the register map lacks / rate with the servo disabled,\n"
                                "3 station fault (no reply, refused, not confirmed in time, e-stop, fault, watchdog)."));
    declareOptions(p);
    if (!p.parse(options))
        return kExitOk;
    if (v.action.isEmpty())
        throw UsageError(QStringLiteral("missing action (status, enable, disable, rate DPS, position DEG, stop, estop, reset)"));
    if (!kActions.contains(v.action))
        throw UsageError(QStringLiteral("unknown action '%1'").arg(v.action));
    if (want_value || ((v.action == QLatin1String("rate") || v.action == QLatin1String("position")) && v.value.isEmpty()))
        throw UsageError(QStringLiteral("'%1' needs a value").arg(v.action));
    if (!v.value.isEmpty()) {
        bool okv = false;
        v.target = v.value.toDouble(&okv);
        if (!okv || !std::isfinite(v.target))
            throw UsageError(QStringLiteral("%1: '%2' is not a finite number").arg(v.action, v.value));
    }
    using D = VerbParser::Domain;
    const ModbusTableOptions table_options = tableOptions(p);
    v.axis = int(p.optionalNumber(QStringLiteral("axis"), D::NonNegative).value_or(0));
    v.accel = p.optionalNumber(QStringLiteral("accel-dps2"), D::Positive).value_or(table_options.limits.max_accel_dps2);
    v.move_rate = p.optionalNumber(QStringLiteral("move-rate-dps"), D::Positive).value_or(30.0);
    v.duration = p.optionalNumber(QStringLiteral("duration-s"), D::NonNegative);
    v.enable_first = p.isSet(QStringLiteral("enable"));
    v.json = p.json();
    checkVerb(v, table_options);

    StopSignals signals_;  // before connecting: a Ctrl-C at any point still stops the table
    ModbusRateTable table(table_options);
    try {
        check(table.connect());  // a connect failure is the message: nothing was commanded
        runVerb(Session(table, v, signals_), v.action);
    } catch (const StationFault &e) {
        // SafeStop (if any) has already commanded the stop on the way out.
        std::fprintf(stderr, "imualign table: %s\n", e.what());
        return kExitStation;
    }
    return kExitOk;
}

}  // namespace imualign::cli
