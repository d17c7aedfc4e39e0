// imualign run: the station's main job, headless. The station session
// (app/station) checks the station and the profile, opens the results store,
// the table and every unit's port (or starts imualign-sim with real
// transports), runs the engine and records everything (database, raw
// recordings, run manifest); this verb adds the console: progress lines or
// JSON events, prompts on stdin, SIGINT/SIGTERM, the per-unit table.
#include "cli_common.h"
#include "imualign/core/numbering.h"
#include "commands.h"
#include "unit_table.h"

#include "imualign/core/id_text.h"
#include "imualign/core/run_engine.h"
#include "imualign/db/sqlite_store.h"
#include "imualign/station/station_session.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <functional>
#include <cstdio>
#include <memory>
#include <mutex>
#include <thread>

#include <poll.h>
#include <unistd.h>

namespace imualign::cli {
namespace {

// The option a run input was given with, for the station's InputError.
QString runInputOption(station::RunInput input)
{
    switch (input) {
    case station::RunInput::Station: return QStringLiteral("--station");
    case station::RunInput::Profile: return QStringLiteral("--profile");
    case station::RunInput::Units: break;
    }
    return QStringLiteral("--units");
}


int g_pipe[2] = {-1, -1};
void onSignal(int sig)
{
    const char b = char(sig);
    [[maybe_unused]] const auto n = ::write(g_pipe[1], &b, 1);
}

// A mount prompt for a driver: the axis to point up and where in the profile
// it is. "step" counts from 1 for people; "step_index" is the 0-based index
// into the profile's steps that the data uses (each window's "step"); "window"
// counts from 1 like the progress events.
QJsonObject promptJson(const EngineEvent &e)
{
    QJsonObject o{{"event", "prompt"}, {"text", QString::fromStdString(e.text)}};
    if (!e.fixture_axis_up.empty())
        o["fixture_axis_up"] = QString::fromStdString(e.fixture_axis_up);
    if (e.step >= 0) {
        o["step"] = e.step + 1;
        o["step_index"] = e.step;
    }
    if (e.window >= 0) {
        o["window"] = e.window + 1;
        o["windows"] = e.windows;
    }
    return o;
}

// A thermal run's soak (every poll): the set point (counting from 1), the
// chamber air and each unit's own temperature (null: no reading), how long
// the soak rule has held and the time to its timeout.
QJsonObject soakJson(const EngineEvent &e)
{
    QJsonArray units;
    for (double c : e.unit_c)
        units.append(std::isfinite(c) ? QJsonValue(c) : QJsonValue());
    return {{"event", "soak"}, {"set_point", e.thermal_step + 1}, {"set_points", e.thermal_steps}, {"set_point_c", e.set_point_c},
            {"chamber_c", e.chamber_c}, {"unit_c", units}, {"stable_s", e.stable_s}, {"stable_for_s", e.stable_for_s},
            {"time_left_s", e.time_left_s}, {"state", QString::fromStdString(e.soak_state)}};
}

// Every unit of the run: the judged ones in full; when the run ended before
// judging, each unit with its reason (its own failure, or why the run ended).
QJsonArray unitsJson(const RunReport &report, const ProfileLimits &limits)
{
    QJsonArray units;
    for (const UnitRunData &d : report.data) {
        const auto judged = std::find_if(report.units.begin(), report.units.end(), [&](const UnitAnalysis &a) { return a.slot == d.slot; });
        if (judged != report.units.end()) {
            units.append(unitToJson(*judged, limits));
            continue;
        }
        const std::string why = !d.failure.empty() ? d.failure : "the run ended before this unit was judged: " + report.message;
        units.append(QJsonObject{{"slot", d.slot},
                                 {"serial", QString::fromStdString(d.serial)},
                                 {"verdict", d.failure.empty() ? "not_judged" : "fail"},
                                 {"reasons", QJsonArray{QString::fromStdString(why)}},
                                 {"has_matrix", false}});
    }
    return units;
}

// What each unit's stream delivered and what was dropped on purpose: samples
// that arrived while the run waited at a prompt, and those the station lost
// because it read too slowly (its buffer overflowed; 0 on a healthy station).
QJsonArray streamsJson(const std::vector<devices::ReaderStatus> &status)
{
    QJsonArray out;
    for (std::size_t k = 0; k < status.size(); ++k) {
        const devices::ReaderStatus &s = status[k];
        QJsonObject o{{"slot", int(k)},
                      {"frames_ok", double(s.counters.frames_ok)},
                      {"dropped_frames", double(s.counters.dropped_frames)},
                      {"samples_drained_in_prompts", double(s.drained)},
                      {"samples_lost", double(s.overflowed)}};
        if (s.measured_rate_hz > 0)
            o["measured_rate_hz"] = s.measured_rate_hz;
        out.append(o);
    }
    return out;
}

// The text output's tail: each unit's reason when the run ended before judging
// them, and every stream's accounting.
QString unitsAndStreamsText(const RunReport &report, const ProfileLimits &limits, const std::vector<devices::ReaderStatus> &status)
{
    QString t;
    if (report.units.size() < report.data.size())
        for (const QJsonValue &u : unitsJson(report, limits))
            if (!u[QStringLiteral("has_matrix")].toBool())
                t += QStringLiteral("slot %1 (%2): %3\n").arg(slotNumber(u[QStringLiteral("slot")].toInt())).arg(u[QStringLiteral("serial")].toString(),
                                                                  u[QStringLiteral("reasons")][0].toString());
    for (const QJsonValue &st : streamsJson(status))
        t += QStringLiteral("stream slot %1: %2 frames, %3 samples drained during prompts, %4 lost\n")
                 .arg(slotNumber(st[QStringLiteral("slot")].toInt()))
                 .arg(qint64(st[QStringLiteral("frames_ok")].toDouble()))
                 .arg(qint64(st[QStringLiteral("samples_drained_in_prompts")].toDouble()))
                 .arg(qint64(st[QStringLiteral("samples_lost")].toDouble()));
    return t;
}

// Prints the engine's events: progress lines, or a JSON event stream.
class ConsoleObserver final : public RunObserver {
public:
    explicit ConsoleObserver(bool json) : json_(json) {}
    void onEvent(const EngineEvent &e) override
    {
        std::lock_guard lock(mutex_);
        if (json_) {
            QJsonObject o;
            switch (e.kind) {
            case EngineEvent::Kind::State: o = {{"event", "state"}, {"state", QString::fromStdString(e.text)}}; break;
            case EngineEvent::Kind::Progress:
                o = {{"event", "progress"}, {"window", e.window + 1}, {"windows", e.windows}, {"time_left_s", e.time_left_s},
                     {"text", QString::fromStdString(e.text)}};
                break;
            case EngineEvent::Kind::Info: o = {{"event", "info"}, {"text", QString::fromStdString(e.text)}}; break;
            case EngineEvent::Kind::Warning: o = {{"event", "warning"}, {"text", QString::fromStdString(e.text)}}; break;
            case EngineEvent::Kind::UnitFailed:
                o = {{"event", "unit_failed"}, {"slot", e.slot}, {"text", QString::fromStdString(e.text)}};
                break;
            case EngineEvent::Kind::Fault: o = {{"event", "fault"}, {"text", QString::fromStdString(e.text)}}; break;
            case EngineEvent::Kind::Prompt: o = promptJson(e); break;
            case EngineEvent::Kind::Soak: o = soakJson(e); break;
            }
            o["t_s"] = t0_ns_ ? double(devices::monotonicNs() - t0_ns_) * 1e-9 : 0.0;
            line(o);
            return;
        }
        switch (e.kind) {
        case EngineEvent::Kind::State: break;  // the progress lines say enough
        case EngineEvent::Kind::Progress:
            std::printf("[%3d/%d] %s (table time left %.0f s)\n", e.window + 1, e.windows, e.text.c_str(), e.time_left_s);
            break;
        case EngineEvent::Kind::Info: std::printf("        %s\n", e.text.c_str()); break;
        case EngineEvent::Kind::Warning: std::printf("warning: %s\n", e.text.c_str()); break;
        case EngineEvent::Kind::UnitFailed: std::printf("unit failed: %s\n", e.text.c_str()); break;
        case EngineEvent::Kind::Fault: std::printf("FAULT: %s\n", e.text.c_str()); break;
        case EngineEvent::Kind::Prompt: std::printf(">>> %s\n", e.text.c_str()); break;
        case EngineEvent::Kind::Soak:
            // A line every 30 s of the soak, and when it ends (the events come every poll).
            if (e.soak_state != "waiting" || e.time_left_s <= last_soak_left_s_ - 30 || e.thermal_step != last_soak_step_) {
                std::printf("[soak %d/%d] %s\n", e.thermal_step + 1, e.thermal_steps, e.text.c_str());
                last_soak_left_s_ = e.time_left_s;
                last_soak_step_ = e.thermal_step;
            }
            break;
        }
        std::fflush(stdout);
    }
    void line(const QJsonObject &o)
    {
        std::fputs(QJsonDocument(o).toJson(QJsonDocument::Compact).constData(), stdout);
        std::fputc('\n', stdout);
        std::fflush(stdout);
    }
    void start() { t0_ns_ = devices::monotonicNs(); }

private:
    bool json_;
    std::mutex mutex_;
    std::int64_t t0_ns_ = 0;
    double last_soak_left_s_ = 0;  // text mode: the soak line's throttle
    int last_soak_step_ = -1;
};

// Asks the person at the station: Enter continues, "abort" aborts. Gives up
// (abort) when the run's abort flag is raised while waiting.
class ConsoleOperator final : public OperatorPort {
public:
    explicit ConsoleOperator(std::atomic<bool> &aborting) : aborting_(aborting) {}
    bool prompt(const OperatorPrompt &p) override
    {
        std::fprintf(stderr, "%s\n[Enter] continue, 'abort' [Enter] abort: ", p.text.c_str());
        std::fflush(stderr);
        std::string line;
        while (!aborting_.load()) {
            pollfd fd{STDIN_FILENO, POLLIN, 0};
            const int r = ::poll(&fd, 1, 100);
            if (r < 0 && errno != EINTR)
                return false;
            if (r <= 0)
                continue;
            char c = 0;
            const ssize_t n = ::read(STDIN_FILENO, &c, 1);
            if (n <= 0)
                return false;  // no console: nobody can confirm the mount
            if (c == '\n')
                return line.find("abort") == std::string::npos;
            line += c;
        }
        return false;
    }

private:
    std::atomic<bool> &aborting_;
};

// SIGINT/SIGTERM abort the run (the engine stops the table on its way out).
// The handlers are installed when the verb starts, so a signal that comes
// while the files are checked or the simulator starts is kept in the pipe
// and aborts the run as soon as the session exists (exit 3, not 143).
class SignalWatcher {
public:
    SignalWatcher()
    {
        if (g_pipe[0] < 0 && ::pipe(g_pipe) != 0)
            throw UsageError(QStringLiteral("cannot set up signal handling"));
        std::signal(SIGINT, onSignal);
        std::signal(SIGTERM, onSignal);
    }
    ~SignalWatcher()
    {
        stop();
        std::signal(SIGINT, SIG_DFL);
        std::signal(SIGTERM, SIG_DFL);
    }
    void stop()
    {
        done_ = true;
        if (thread_.joinable())
            thread_.join();
    }
    void watch(std::function<void(int)> on_signal)
    {
        thread_ = std::thread([this, f = std::move(on_signal)] {
            while (!done_.load()) {
                pollfd fd{g_pipe[0], POLLIN, 0};
                char sig = 0;
                if (::poll(&fd, 1, 100) > 0 && ::read(g_pipe[0], &sig, 1) == 1)
                    f(sig);
            }
        });
    }

private:
    std::atomic<bool> done_{false};
    std::thread thread_;
};

// The run's answer for --json: the result line (the units and streams with it).
QJsonObject resultJson(const RunReport &report, const Profile &profile, const QString &status, const QString &db_path,
                       station::StationSession &session)
{
    const QJsonArray units = unitsJson(report, profile.limits);
    QJsonArray codes;
    for (const FailureCode c : report.failure_codes)
        codes.append(QString::fromStdString(toString(c)));
    QJsonObject result{{"event", "result"},
                       {"run_uuid", QString::fromStdString(report.run_id)},
                       {"status", status},
                       {"failure_codes", codes},
                       {"message", QString::fromStdString(report.message)},
                       {"table_stopped", report.table_stopped},
                       {"table_time_s", report.table_time_s},
                       {"physical_minimum_s", report.physical_minimum_s},
                       {"database", db_path},
                       {"recordings", session.recordingsDir()},
                       {"units", units},
                       {"streams", streamsJson(session.unitStatus())}};
    if (profile.thermal) {  // the chamber's safe end, as table_stopped is the table's
        result[QStringLiteral("chamber_safe")] = report.chamber_safe;
        result[QStringLiteral("chamber_error")] = QString::fromStdString(report.chamber_error);
    }
    return result;
}

}  // namespace

int runCommand(const QStringList &args)
{
    SignalWatcher signal_watcher;
    VerbParser p(QStringLiteral("run"),
                 QStringLiteral("Calibrate the units on the fixture: static capture, the profile's rotation and\n"
                                "verification steps, M and M^-1 per unit with uncertainty, verdicts, all stored.\n"
                                "Exit codes: 0 every unit passed, 1 a unit failed, 2 bad usage or files,\n"
                                "3 a station fault (table, ports, database) or the run was aborted."));
    p.addValueOption(QStringLiteral("station"), QStringLiteral("Station configuration (default: the built-in simulated station)."), QStringLiteral("file"));
    p.addValueOption(QStringLiteral("profile"), QStringLiteral("Profile file, or a built-in profile name: default, short, two-axis, thermal (default: default)."), QStringLiteral("file|name"));
    p.addValueOption(QStringLiteral("units"), QStringLiteral("Serial numbers of the units in slot order, comma-separated."), QStringLiteral("SN1,SN2,..."));
    p.addValueOption(QStringLiteral("operator"), QStringLiteral("Operator name for the record (default: $USER)."), QStringLiteral("name"));
    p.addValueOption(QStringLiteral("db"), QStringLiteral("Results database (default: the station's, else %1).").arg(db::defaultDatabasePath()), QStringLiteral("file"));
    p.addValueOption(QStringLiteral("recordings"), QStringLiteral("Parent directory of the raw recordings (default: 'recordings' beside the database)."), QStringLiteral("dir"));
    p.addFlag(QStringLiteral("simulate"), QStringLiteral("Start imualign-sim (Modbus TCP on loopback, one pty per unit) and run against it."));
    p.addValueOption(QStringLiteral("seed"), QStringLiteral("Simulation seed (default 1)."), QStringLiteral("n"));
    p.addValueOption(QStringLiteral("sim-truth"), QStringLiteral("With --simulate: write the simulator's ground truth (serial, M_true per unit) here."), QStringLiteral("file"));
    p.addValueOption(QStringLiteral("sim-arg"), QStringLiteral("With --simulate: pass this option to imualign-sim (repeatable), e.g. --sim-arg=--imu-unplug=1:20."), QStringLiteral("option"));
    if (!p.parse(args))
        return kExitOk;
    const bool simulate = p.isSet(QStringLiteral("simulate"));
    if (!simulate && (p.isSet(QStringLiteral("seed")) || p.isSet(QStringLiteral("sim-truth")) || p.isSet(QStringLiteral("sim-arg"))))
        throw UsageError(QStringLiteral("--seed, --sim-truth and --sim-arg need --simulate"));
    if (!p.isSet(QStringLiteral("units")))
        throw UsageError(QStringLiteral("--units: give the serial numbers of the units on the fixture, e.g. --units SN1,SN2"));

    // ---- ids and files: everything is checked before anything is opened ----
    const QString operator_name =
        p.isSet(QStringLiteral("operator")) ? p.text(QStringLiteral("operator")) : qEnvironmentVariable("USER", QStringLiteral("operator"));
    if (const std::string why = idProblem(operator_name.toStdString(), p.isSet(QStringLiteral("operator")) ? "--operator" : "$USER (the operator)");
        !why.empty())
        throw UsageError(QString::fromStdString(why));
    station::RunRequest request;
    request.station_path = p.isSet(QStringLiteral("station")) ? p.text(QStringLiteral("station")) : QString();
    request.profile = p.isSet(QStringLiteral("profile")) ? p.text(QStringLiteral("profile")) : QStringLiteral("default");
    request.serials = p.text(QStringLiteral("units")).split(QLatin1Char(','));
    request.db_path = p.isSet(QStringLiteral("db")) ? p.text(QStringLiteral("db")) : QString();
    request.recordings_parent = p.isSet(QStringLiteral("recordings")) ? p.text(QStringLiteral("recordings")) : QString();
    station::PreparedRun prepared;
    try {
        prepared = station::prepareRun(request);
    } catch (const station::InputError &e) {
        throw UsageError(QStringLiteral("%1: %2").arg(runInputOption(e.input()), QString::fromUtf8(e.what())));
    }
    station::SimulationOptions sim;
    sim.enabled = simulate;
    if (p.isSet(QStringLiteral("seed"))) {
        bool okv = false;
        sim.seed = p.text(QStringLiteral("seed")).toULongLong(&okv);
        if (!okv)
            throw UsageError(QStringLiteral("--seed: '%1' is not a whole number >= 0").arg(p.text(QStringLiteral("seed"))));
    }
    if (p.isSet(QStringLiteral("sim-truth")))
        sim.truth_path = p.text(QStringLiteral("sim-truth"));
    sim.extra_args = p.parser().values(QStringLiteral("sim-arg"));
    // imualign-sim takes each option once: refuse a repeat here, before anything opens.
    QStringList sim_names;
    for (const QString &a : sim.extra_args)
        if (a.startsWith(QLatin1String("--")))
            sim_names << a.section(QLatin1Char('='), 0, 0);
    for (const QString &name : sim_names)
        if (sim_names.count(name) > 1)
            throw UsageError(QStringLiteral("--sim-arg: %1 is given %2 times; the simulator takes each option once").arg(name).arg(sim_names.count(name)));
    const quint64 seed = sim.seed;
    const Profile profile = prepared.profile;
    const QString db_path = prepared.db_path;
    const qsizetype n_units = prepared.serials.size();
    ConsoleObserver observer(p.json());

    // ---- station: database, simulator, table, ports, engine ----
    station::Provenance provenance;
    provenance.operator_name = operator_name;
    provenance.software_version = QStringLiteral(IMUALIGN_VERSION);
    provenance.source_revision = QStringLiteral(IMUALIGN_SOURCE_REVISION);
    station::StationSession session(std::move(prepared), sim, provenance);
    std::atomic<bool> aborting{false};
    ConsoleOperator console(aborting);
    // Stopped before the session goes, on every way out.
    const std::unique_ptr<SignalWatcher, void (*)(SignalWatcher *)> stop_watching(&signal_watcher, [](SignalWatcher *w) { w->stop(); });
    signal_watcher.watch([&](int sig) {
        aborting = true;
        session.requestAbort(sig == SIGINT ? "interrupted (SIGINT)" : "terminated (SIGTERM)");
    });
    try {
        session.open(&observer, &console);  // a StoreError -> exit 3 (main)
    } catch (const station::StationError &e) {
        std::fprintf(stderr, "imualign run: %s\n", e.what());
        return kExitStation;
    }
    observer.start();
    const QString chamber = session.chamberIdentity().isEmpty()
                                ? QString()
                                : QStringLiteral(", chamber '%1'%2").arg(session.chamberIdentity(),
                                                                        simulate ? QStringLiteral(" on 127.0.0.1:%1").arg(session.simChamberPort()) : QString());
    if (!p.json())
        std::printf("imualign run: %lld units, profile '%s' %s, station '%s', database %s%s%s\n", static_cast<long long>(n_units),
                    profile.name.c_str(), profile.version.c_str(), qPrintable(session.stationId()), qPrintable(db_path),
                    simulate ? qPrintable(QStringLiteral(", simulated (seed %1, table on 127.0.0.1:%2)").arg(seed).arg(session.simModbusPort())) : "",
                    qPrintable(chamber));
    std::fflush(stdout);  // the banner says the station is open: a supervisor waits for it
    const RunReport report = session.run();  // stops the readers

    // ---- the answer ----
    const QString status = report.status == RunStatus::Passed ? QStringLiteral("passed")
                           : report.status == RunStatus::Failed ? QStringLiteral("failed")
                                                                : QStringLiteral("aborted");
    if (p.json()) {
        observer.line(resultJson(report, profile, status, db_path, session));
    } else {
        QString t = QStringLiteral("\nRun %1: %2").arg(QString::fromStdString(report.run_id).isEmpty() ? QStringLiteral("(not recorded)") : QString::fromStdString(report.run_id), status.toUpper());
        if (!report.message.empty())
            t += QStringLiteral(" (%1)").arg(QString::fromStdString(report.message));
        t += QStringLiteral("\nprofile %1 %2, limits %3; table time %4 s, physical minimum %5 s")
                 .arg(QString::fromStdString(profile.name), QString::fromStdString(profile.version), QString::fromStdString(profile.limits.version))
                 .arg(fixed(report.table_time_s, 1), fixed(report.physical_minimum_s, 1));
        t += QStringLiteral("\ndatabase %1; recordings %2\n\n").arg(db_path, session.recordingsDir());
        for (const UnitAnalysis &a : report.units)
            t += unitTable(a, profile.limits) + QLatin1Char('\n');
        printText(t + unitsAndStreamsText(report, profile.limits, session.unitStatus()));
    }
    if (!report.table_stopped) {
        std::fprintf(stderr, "imualign run: the table did not confirm the stop: %s\n", report.stop_error.c_str());
        return kExitStation;
    }
    if (profile.thermal && !report.chamber_safe) {
        std::fprintf(stderr, "imualign run: the chamber did not take its safe set point: %s\n", report.chamber_error.c_str());
        return kExitStation;
    }
    if (report.status == RunStatus::Aborted) {
        std::fprintf(stderr, "imualign run: %s\n", report.message.c_str());
        return kExitStation;
    }
    return report.status == RunStatus::Passed ? kExitOk : kExitNotMet;
}

}  // namespace imualign::cli
