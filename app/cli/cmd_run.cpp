// imualign run: the station's main job, headless. Loads the station and the
// profile, opens the results store, the table and every unit's port (or starts
// imualign-sim with real transports), runs the engine, records everything
// (database, raw recordings, run manifest) and prints the per-unit table.
#include "cli_common.h"
#include "commands.h"
#include "run_table.h"
#include "sim_child.h"

#include "imualign/core/run_engine.h"
#include "imualign/db/run_sink.h"
#include "imualign/db/sqlite_store.h"
#include "imualign/devices/imu_reader.h"
#include "imualign/devices/modbus_rate_table.h"
#include "imualign/devices/recording.h"
#include "imualign/devices/run_manifest.h"
#include "imualign/devices/run_ports.h"
#include "imualign/devices/station_config.h"

#include <QCryptographicHash>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QRegularExpression>
#include <QSaveFile>
#include <QUuid>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <mutex>
#include <thread>

#include <poll.h>
#include <unistd.h>

namespace imualign::cli {
namespace {

using namespace imualign::devices;

int g_pipe[2] = {-1, -1};
void onSignal(int sig)
{
    const char b = char(sig);
    [[maybe_unused]] const auto n = ::write(g_pipe[1], &b, 1);
}

QByteArray readAllOf(const QString &path, const char *option)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        throw UsageError(QStringLiteral("--%1: cannot read '%2': %3").arg(QLatin1String(option), path, f.errorString()));
    return f.readAll();
}

// --profile FILE, or the name of a built-in profile ("default", "short").
std::pair<Profile, QString> loadProfileArg(const QString &arg)
{
    QString path = arg;
    if (!QFileInfo::exists(path) && !arg.contains(QLatin1Char('/')))
        path = QStringLiteral(":/imualign/profiles/%1.json").arg(arg);
    if (!QFileInfo::exists(path))
        throw UsageError(QStringLiteral("--profile: '%1' is neither a file nor a built-in profile (default, short)").arg(arg));
    const QByteArray bytes = readAllOf(path, "profile");
    return {parseProfile(bytes.toStdString(), arg.toStdString()), QString::fromUtf8(bytes)};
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
            case EngineEvent::Kind::Prompt: o = {{"event", "prompt"}, {"text", QString::fromStdString(e.text)}}; break;
            }
            o["t_s"] = t0_ns_ ? double(monotonicNs() - t0_ns_) * 1e-9 : 0.0;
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
        }
        std::fflush(stdout);
    }
    void line(const QJsonObject &o)
    {
        std::fputs(QJsonDocument(o).toJson(QJsonDocument::Compact).constData(), stdout);
        std::fputc('\n', stdout);
        std::fflush(stdout);
    }
    void start() { t0_ns_ = monotonicNs(); }

private:
    bool json_;
    std::mutex mutex_;
    std::int64_t t0_ns_ = 0;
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

// The run's record: the results store, plus the raw recordings (one .imr per
// unit, attached when the run is recorded) and the run manifest beside them.
class StationSink final : public RunSink {
public:
    StationSink(db::StoreRunSink &store, ReaderSamplePort &samples, QString run_dir, RunManifest manifest,
                QJsonObject recording_meta)
        : store_(store), samples_(samples), dir_(std::move(run_dir)), manifest_(std::move(manifest)),
          meta_(std::move(recording_meta))
    {
    }
    std::string begin(const RunSetup &setup) override
    {
        const std::string uuid = store_.begin(setup);
        if (!QDir().mkpath(dir_))
            throw std::runtime_error(("cannot create the recording directory " + dir_).toStdString());
        for (std::size_t k = 0; k < setup.units.size(); ++k) {
            QJsonObject meta = meta_;
            meta["slot"] = setup.units[k].slot;
            meta["serial"] = QString::fromStdString(setup.units[k].serial);
            meta["run_uuid"] = QString::fromStdString(uuid);
            const QString path = QDir(dir_).filePath(manifest_.units[k].recording);
            writers_.push_back(std::make_unique<RecordingWriter>(path, meta));
            if (!writers_.back()->ok())
                throw std::runtime_error(writers_.back()->error().toStdString());
            samples_.record(int(k), writers_.back().get());
        }
        writeManifest();
        return uuid;
    }
    void windowDone(const std::vector<std::pair<int, WindowStats>> &per_slot) override
    {
        store_.windowDone(per_slot);
        if (per_slot.empty())
            return;
        const WindowStats &w = per_slot.front().second;
        if (w.window < 0) {
            manifest_.static_start_ns = w.t_start_ns;
            manifest_.static_end_ns = w.t_end_ns;
        } else {
            manifest_.windows.push_back(w);
        }
        writeManifest();
    }
    void event(const std::string &kind, const std::string &message) override { store_.event(kind, message); }
    void finish(const RunReport &report) override
    {
        std::vector<db::RawDataRef> refs;
        for (std::size_t k = 0; k < writers_.size(); ++k) {
            samples_.record(int(k), nullptr);
            const qint64 bytes = writers_[k]->bytesWritten();
            const QString sha = writers_[k]->close();
            refs.push_back(db::RawDataRef{manifest_.units[k].slot, QDir(dir_).filePath(manifest_.units[k].recording), sha, bytes});
        }
        manifest_.status = report.status == RunStatus::Passed ? QStringLiteral("passed")
                           : report.status == RunStatus::Failed ? QStringLiteral("failed")
                                                                : QStringLiteral("aborted");
        manifest_.message = QString::fromStdString(report.message);
        for (const std::string &c : report.failure_codes)
            manifest_.failure_codes << QString::fromStdString(c);
        for (std::size_t k = 0; k < report.data.size() && k < manifest_.units.size(); ++k) {
            manifest_.units[k].failure = QString::fromStdString(report.data[k].failure);
            manifest_.units[k].frames_ok = report.data[k].frames_ok;
            manifest_.units[k].dropped_frames = report.data[k].dropped_frames;
            manifest_.units[k].corrupt_frames = report.data[k].corrupt_frames;
        }
        writeManifest();
        raw_ = refs;
        store_.finish(report);
    }
    std::vector<db::RawDataRef> rawData() const { return raw_; }
    const QString &dir() const { return dir_; }

private:
    void writeManifest()
    {
        QString error;
        if (!imualign::devices::writeManifest(QDir(dir_).filePath(QStringLiteral("run.json")), manifest_, &error))
            throw std::runtime_error(error.toStdString());
    }
    db::StoreRunSink &store_;
    ReaderSamplePort &samples_;
    QString dir_;
    RunManifest manifest_;
    QJsonObject meta_;
    std::vector<std::unique_ptr<RecordingWriter>> writers_;
    std::vector<db::RawDataRef> raw_;
};

QString sha256Of(const QByteArray &bytes)
{
    return QString::fromLatin1(QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex());
}

}  // namespace

int runRun(const QStringList &args)
{
    VerbParser p(QStringLiteral("run"),
                 QStringLiteral("Calibrate the units on the fixture: static capture, the profile's rotation and\n"
                                "verification steps, M and M^-1 per unit with uncertainty, verdicts, all stored.\n"
                                "Exit codes: 0 every unit passed, 1 a unit failed, 2 bad usage or files,\n"
                                "3 a station fault (table, ports, database) or the run was aborted."));
    p.addValueOption(QStringLiteral("station"), QStringLiteral("Station configuration (default: the built-in simulated station)."), QStringLiteral("file"));
    p.addValueOption(QStringLiteral("profile"), QStringLiteral("Profile file, or a built-in profile name: default, short (default: default)."), QStringLiteral("file|name"));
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

    // ---- files: everything is checked before anything is opened ----
    const QString station_path = p.isSet(QStringLiteral("station")) ? p.text(QStringLiteral("station")) : QStringLiteral(":/imualign/stations/sim.json");
    if (!QFileInfo::exists(station_path))
        throw UsageError(QStringLiteral("--station: cannot read '%1'").arg(station_path));
    const QByteArray station_bytes = readAllOf(station_path, "station");
    Outcome<StationConfig> cfg_or = loadStationConfig(station_path);
    if (!cfg_or)
        throw UsageError(QString::fromStdString(cfg_or.error().message()));
    StationConfig cfg = cfg_or.value();
    auto [profile, profile_text] = loadProfileArg(p.isSet(QStringLiteral("profile")) ? p.text(QStringLiteral("profile")) : QStringLiteral("default"));
    StationCapabilities caps;
    caps.max_rate_dps = cfg.table.limits.max_rate_dps;
    caps.max_accel_dps2 = cfg.table.limits.max_accel_dps2;
    caps.imu_range_dps = cfg.table.limits.imu_range_dps;
    caps.table_axes = cfg.table.map.axes;
    if (const auto problems = validateProfile(profile, caps); !problems.empty())
        throw UsageError(QStringLiteral("--profile: '%1' cannot run on station '%2': %3")
                             .arg(QString::fromStdString(profile.name), QString::fromStdString(cfg.name),
                                  QString::fromStdString(problems.front())) +
                         (problems.size() > 1 ? QStringLiteral(" (and %1 more)").arg(problems.size() - 1) : QString()));

    QStringList serials = p.text(QStringLiteral("units")).split(QLatin1Char(','));
    for (QString &s : serials)
        s = s.trimmed();
    const QString pattern = cfg.serial_pattern.isEmpty() ? db::SqliteOptions().serial_pattern : cfg.serial_pattern;
    const QRegularExpression re(QRegularExpression::anchoredPattern(pattern));
    for (qsizetype i = 0; i < serials.size(); ++i) {
        if (!re.match(serials[i]).hasMatch())
            throw UsageError(QStringLiteral("--units: serial '%1' (slot %2) does not match the station's pattern %3").arg(serials[i]).arg(i).arg(pattern));
        if (serials.indexOf(serials[i]) != i)
            throw UsageError(QStringLiteral("--units: serial '%1' is given twice").arg(serials[i]));
    }
    if (cfg.fixture_slots.empty())
        throw UsageError(QStringLiteral("--station: '%1' has no fixture section: no ports to read").arg(station_path));
    if (serials.size() > qsizetype(cfg.fixture_slots.size()))
        throw UsageError(QStringLiteral("--units: %1 serials but the fixture '%2' has %3 slots")
                             .arg(serials.size()).arg(cfg.fixture_id).arg(cfg.fixture_slots.size()));
    quint64 seed = 1;
    if (p.isSet(QStringLiteral("seed"))) {
        bool okv = false;
        seed = p.text(QStringLiteral("seed")).toULongLong(&okv);
        if (!okv)
            throw UsageError(QStringLiteral("--seed: '%1' is not a whole number >= 0").arg(p.text(QStringLiteral("seed"))));
    }
    const QString db_path = p.isSet(QStringLiteral("db")) ? p.text(QStringLiteral("db"))
                            : !cfg.database_path.isEmpty() ? cfg.database_path
                                                           : db::defaultDatabasePath();
    const QString recordings_parent = p.isSet(QStringLiteral("recordings"))
                                          ? p.text(QStringLiteral("recordings"))
                                          : QFileInfo(db_path).absoluteDir().filePath(QStringLiteral("recordings"));
    ConsoleObserver observer(p.json());

    // ---- station: database, simulator, table, ports ----
    if (!QDir().mkpath(QFileInfo(db_path).absolutePath())) {
        std::fprintf(stderr, "imualign run: cannot create the database directory '%s'\n", qPrintable(QFileInfo(db_path).absolutePath()));
        return kExitStation;
    }
    db::SqliteOptions so;
    so.path = db_path;
    so.serial_pattern = pattern;
    db::SqliteStore store(so);  // StoreError -> exit 3 (main)

    SimChild sim;
    if (simulate) {
        SimChildOptions so2;
        so2.units = int(serials.size());
        so2.seed = seed;
        so2.extra_args = p.parser().values(QStringLiteral("sim-arg"));
        const QString truth_tmp = QDir::temp().filePath(QStringLiteral("imualign-truth-%1.json").arg(QUuid::createUuid().toString(QUuid::Id128)));
        if (p.isSet(QStringLiteral("sim-truth")))
            so2.truth_path = truth_tmp;
        if (const QString err = sim.start(so2); !err.isEmpty()) {
            QFile::remove(truth_tmp);
            std::fprintf(stderr, "imualign run: %s\n", qPrintable(err));
            return kExitStation;
        }
        if (p.isSet(QStringLiteral("sim-truth"))) {
            // The simulator's truth, keyed by the run's serials (slot order).
            QFile tf(truth_tmp);
            QJsonObject truth = tf.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(tf.readAll()).object() : QJsonObject();
            tf.close();
            QFile::remove(truth_tmp);
            QJsonArray units = truth.value(QStringLiteral("units")).toArray();
            for (qsizetype k = 0; k < units.size() && k < serials.size(); ++k) {
                QJsonObject u = units[k].toObject();
                u[QStringLiteral("serial")] = serials[k];
                units[k] = u;
            }
            truth[QStringLiteral("units")] = units;
            QSaveFile out(p.text(QStringLiteral("sim-truth")));
            const QByteArray bytes = QJsonDocument(truth).toJson();
            if (units.isEmpty() || !out.open(QIODevice::WriteOnly) || out.write(bytes) != bytes.size() || !out.commit()) {
                std::fprintf(stderr, "imualign run: --sim-truth: cannot write '%s'\n", qPrintable(out.fileName()));
                return kExitStation;
            }
        }
        cfg.table.link.transport = ModbusSettings::Transport::Tcp;
        cfg.table.link.host = "127.0.0.1";
        cfg.table.link.port = sim.modbusPort();
        for (qsizetype k = 0; k < serials.size(); ++k) {
            cfg.fixture_slots[std::size_t(k)].port = sim.imuPorts()[std::size_t(k)];
            cfg.fixture_slots[std::size_t(k)].decoder = QStringLiteral("binary");
        }
    }
    ModbusRateTable table(cfg.table);
    std::vector<std::unique_ptr<ImuReader>> readers;
    std::vector<ImuReader *> reader_ptrs;
    for (qsizetype k = 0; k < serials.size(); ++k) {
        ImuPortSettings s;
        s.port_path = cfg.fixture_slots[std::size_t(k)].port;
        s.decoder = cfg.fixture_slots[std::size_t(k)].decoder;
        s.baud = cfg.fixture_slots[std::size_t(k)].baud;
        readers.push_back(std::make_unique<ImuReader>(s));
        reader_ptrs.push_back(readers.back().get());
        readers.back()->start();
    }
    // Ports open (or fail) on their threads; wait for all of them.
    for (qsizetype k = 0; k < serials.size(); ++k) {
        const std::int64_t deadline = monotonicNs() + 5'000'000'000;
        for (;;) {
            const ReaderStatus st = readers[std::size_t(k)]->status();
            if (st.open)
                break;
            if (!st.error.isEmpty() || monotonicNs() > deadline) {
                std::fprintf(stderr, "imualign run: slot %lld: %s\n", static_cast<long long>(k),
                             qPrintable(st.error.isEmpty() ? QStringLiteral("port '%1' did not open within 5 s").arg(cfg.fixture_slots[std::size_t(k)].port) : st.error));
                return kExitStation;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
    }

    // ---- the run ----
    RunSetup setup;
    setup.profile = profile;
    setup.station = caps;
    for (qsizetype k = 0; k < serials.size(); ++k)
        setup.units.push_back(UnitSetup{int(k), serials[k].toStdString(), cfg.fixture_slots[std::size_t(k)].fixture_R_unit});

    db::RunHeader header;
    header.uuid = QUuid::createUuid().toString(QUuid::WithoutBraces);
    header.station_id = cfg.station_id.isEmpty() ? QString::fromStdString(cfg.name) : cfg.station_id;
    header.fixture_id = cfg.fixture_id;
    header.fixture_slots = int(cfg.fixture_slots.size());
    header.operator_name = p.isSet(QStringLiteral("operator")) ? p.text(QStringLiteral("operator")) : qEnvironmentVariable("USER", QStringLiteral("operator"));
    header.software_version = QStringLiteral(IMUALIGN_VERSION);
    header.source_revision = QStringLiteral(IMUALIGN_SOURCE_REVISION);
    header.station_config_sha256 = sha256Of(station_bytes);
    if (simulate)
        header.sim_seed = qint64(seed);
    db::StoreRunSink store_sink(store, header);

    RunManifest manifest;
    manifest.run_uuid = header.uuid;
    manifest.station_id = header.station_id;
    manifest.started_utc = QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs);
    manifest.profile_source = p.isSet(QStringLiteral("profile")) ? p.text(QStringLiteral("profile")) : QStringLiteral("default");
    manifest.profile_json = profile_text;
    for (qsizetype k = 0; k < serials.size(); ++k)
        manifest.units.push_back(ManifestUnit{int(k), serials[k], cfg.fixture_slots[std::size_t(k)].fixture_R_unit,
                                              QStringLiteral("slot%1.imr").arg(k), {}, 0, 0, 0});
    const QJsonObject recording_meta{{"format", "imualign raw recording 1"},
                                     {"station", header.station_id},
                                     {"fixture_id", cfg.fixture_id},
                                     {"started_utc", manifest.started_utc},
                                     {"software", QStringLiteral(IMUALIGN_VERSION " (" IMUALIGN_SOURCE_REVISION ")")}};
    ReaderSamplePort samples(reader_ptrs);
    StationSink sink(store_sink, samples, QDir(recordings_parent).filePath(header.uuid), manifest, recording_meta);

    TablePortAdapter table_port(table);
    SteadyClock clock;
    std::atomic<bool> aborting{false};
    ConsoleOperator console(aborting);
    SimOperatorPort sim_operator(cfg.table.link);
    OperatorPort &op = simulate ? static_cast<OperatorPort &>(sim_operator) : static_cast<OperatorPort &>(console);
    RunEngine engine(table_port, samples, clock, op, sink, &observer);

    // SIGINT/SIGTERM abort the run (the engine stops the table on its way out).
    if (g_pipe[0] < 0 && ::pipe(g_pipe) != 0)
        throw UsageError(QStringLiteral("cannot set up signal handling"));
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    std::atomic<bool> done{false};
    std::thread watcher([&] {
        while (!done.load()) {
            pollfd fd{g_pipe[0], POLLIN, 0};
            if (::poll(&fd, 1, 100) > 0) {
                char sig = 0;
                if (::read(g_pipe[0], &sig, 1) == 1) {
                    aborting = true;
                    engine.requestAbort(sig == SIGINT ? "interrupted (SIGINT)" : "terminated (SIGTERM)");
                }
            }
        }
    });
    observer.start();
    if (!p.json())
        std::printf("imualign run: %lld units, profile '%s' %s, station '%s', database %s%s\n", static_cast<long long>(serials.size()),
                    profile.name.c_str(), profile.version.c_str(), qPrintable(header.station_id), qPrintable(db_path),
                    simulate ? qPrintable(QStringLiteral(", simulated (seed %1, table on 127.0.0.1:%2)").arg(seed).arg(sim.modbusPort())) : "");
    RunReport report;
    try {
        report = engine.run(setup);
    } catch (...) {
        done = true;
        watcher.join();
        throw;
    }
    done = true;
    watcher.join();
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    for (auto &r : readers)
        r->stop();

    // ---- the answer ----
    const QString status = report.status == RunStatus::Passed ? QStringLiteral("passed")
                           : report.status == RunStatus::Failed ? QStringLiteral("failed")
                                                                : QStringLiteral("aborted");
    if (p.json()) {
        QJsonArray units;
        for (const UnitAnalysis &a : report.units)
            units.append(unitToJson(a, profile.limits));
        QJsonArray codes;
        for (const std::string &c : report.failure_codes)
            codes.append(QString::fromStdString(c));
        observer.line(QJsonObject{{"event", "result"},
                                  {"run_uuid", QString::fromStdString(report.run_id)},
                                  {"status", status},
                                  {"failure_codes", codes},
                                  {"message", QString::fromStdString(report.message)},
                                  {"table_stopped", report.table_stopped},
                                  {"table_time_s", report.table_time_s},
                                  {"physical_minimum_s", report.physical_minimum_s},
                                  {"database", db_path},
                                  {"recordings", sink.dir()},
                                  {"units", units}});
    } else {
        QString t = QStringLiteral("\nRun %1: %2").arg(QString::fromStdString(report.run_id).isEmpty() ? QStringLiteral("(not recorded)") : QString::fromStdString(report.run_id), status.toUpper());
        if (!report.message.empty())
            t += QStringLiteral(" (%1)").arg(QString::fromStdString(report.message));
        t += QStringLiteral("\nprofile %1 %2, limits %3; table time %4 s, physical minimum %5 s")
                 .arg(QString::fromStdString(profile.name), QString::fromStdString(profile.version), QString::fromStdString(profile.limits.version))
                 .arg(fixed(report.table_time_s, 1), fixed(report.physical_minimum_s, 1));
        t += QStringLiteral("\ndatabase %1; recordings %2\n\n").arg(db_path, sink.dir());
        for (const UnitAnalysis &a : report.units)
            t += unitTable(a, profile.limits) + QLatin1Char('\n');
        printText(t);
    }
    if (!report.table_stopped) {
        std::fprintf(stderr, "imualign run: the table did not confirm the stop: %s\n", report.stop_error.c_str());
        return kExitStation;
    }
    if (report.status == RunStatus::Aborted) {
        std::fprintf(stderr, "imualign run: %s\n", report.message.c_str());
        return kExitStation;
    }
    return report.status == RunStatus::Passed ? kExitOk : kExitNotMet;
}

}  // namespace imualign::cli
