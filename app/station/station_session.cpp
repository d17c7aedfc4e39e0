#include "imualign/station/station_session.h"
#include "imualign/core/numbering.h"

#include "imualign/core/data_dir.h"
#include "imualign/core/id_text.h"
#include "imualign/core/input_file.h"
#include "imualign/db/run_sink.h"
#include "imualign/db/sqlite_store.h"
#include "imualign/devices/modbus_chamber.h"
#include "imualign/devices/modbus_rate_table.h"
#include "imualign/devices/run_manifest.h"
#include "imualign/devices/port_adapters.h"
#include "imualign/station/sim_child.h"
#include "imualign/station/station_sink.h"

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

#include <algorithm>
#include <thread>
#include <tuple>

namespace imualign::station {

using namespace imualign::devices;

namespace {

// The strict, bounded reader (input_file.h): no FIFO, no device, a size cap.
QByteArray readAllOf(const QString &path, RunInput input)
{
    try {
        return QByteArray::fromStdString(readInputFile(path.toStdString()));
    } catch (const InputFileError &e) {
        throw InputError(input, QStringLiteral("'%1' %2").arg(path, QString::fromStdString(e.what())), InputError::Problem::FileUnreadable,
                         -1, path);
    }
}

QString sha256Of(const QByteArray &bytes)
{
    return QString::fromLatin1(QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex());
}

}  // namespace

StationFile loadStation(const QString &path_arg)
{
    StationFile f;
    f.path = path_arg.isEmpty() ? kBuiltinStation : path_arg;
    if (!QFileInfo::exists(f.path))
        throw InputError(RunInput::Station, QStringLiteral("cannot read '%1'").arg(f.path), InputError::Problem::FileUnreadable, -1, f.path);
    f.bytes = readAllOf(f.path, RunInput::Station);
    Outcome<StationConfig> cfg_or = parseStationConfig(f.bytes, f.path, QFileInfo(f.path).absolutePath());
    if (!cfg_or)
        throw InputError(RunInput::Station, QString::fromStdString(cfg_or.error().message()), InputError::Problem::StationInvalid);
    f.config = cfg_or.value();
    f.serial_pattern = f.config.serial_pattern.isEmpty() ? db::SqliteOptions().serial_pattern : f.config.serial_pattern;
    return f;
}

std::pair<Profile, QString> loadProfileArg(const QString &arg)
{
    QString path = arg;
    // A bare name: the installed profile (share/imualign/profiles), else the compiled-in one.
    if (!QFileInfo::exists(path) && !arg.contains(QLatin1Char('/')))
        path = QString::fromStdString(dataFile("profiles/" + arg.toStdString() + ".json"));
    if (!QFileInfo::exists(path))
        throw InputError(RunInput::Profile, QStringLiteral("'%1' is neither a file nor a built-in profile (default, short, two-axis, thermal)").arg(arg),
                         InputError::Problem::ProfileUnknown, -1, arg);
    const QByteArray bytes = readAllOf(path, RunInput::Profile);
    return {parseProfile(bytes.toStdString(), arg.toStdString()), QString::fromUtf8(bytes)};
}

StationCapabilities capabilitiesOf(const StationConfig &cfg)
{
    StationCapabilities caps;
    caps.max_rate_dps = cfg.table.limits.max_rate_dps;
    caps.max_accel_dps2 = cfg.table.limits.max_accel_dps2;
    caps.imu_range_dps = cfg.table.limits.imu_range_dps;
    caps.table_axes = cfg.geometry ? 2 : 1;  // the axes a run can use: a second one needs its geometry
    caps.latitude_deg = cfg.latitude_deg;
    if (cfg.chamber)
        caps.chamber = chamberCapabilities(*cfg.chamber);
    return caps;
}

SerialIssue checkSerial(const QStringList &serials, qsizetype i, const QString &pattern)
{
    // The id rule first: whatever the station's pattern allows, no control
    // character and no 10k-character serial reaches a record or a message.
    if (!idProblem(serials[i].toStdString(), "serial").empty())
        return {SerialIssue::Kind::NotAnId, -1};
    const QRegularExpression re(QRegularExpression::anchoredPattern(pattern));
    if (!re.match(serials[i]).hasMatch())
        return {SerialIssue::Kind::Pattern, -1};
    // One unit however its label was typed: "imu0009" is IMU0009.
    for (qsizetype j = 0; j < i; ++j)
        if (serials[j].compare(serials[i], Qt::CaseInsensitive) == 0)
            return {SerialIssue::Kind::Duplicate, j};
    return {};
}

QString serialProblem(const QStringList &serials, qsizetype i, const QString &pattern)
{
    const std::string serial = serials[i].toStdString();
    const QString shown = QString::fromStdString(quotedForMessage(serial));
    switch (checkSerial(serials, i, pattern).kind) {
    case SerialIssue::Kind::NotAnId:
        return QString::fromStdString(idProblem(serial, "serial")) + QStringLiteral(" (slot %1)").arg(slotNumber(int(i)));
    case SerialIssue::Kind::Pattern:
        return QStringLiteral("serial '%1' (slot %2) does not match the station's pattern %3").arg(shown).arg(slotNumber(int(i))).arg(pattern);
    case SerialIssue::Kind::Duplicate:
        return QStringLiteral("serial '%1' is given twice (slot %2 and slot %3; serials are compared without case)")
            .arg(shown)
            .arg(slotNumber(int(checkSerial(serials, i, pattern).earlier_slot)))
            .arg(slotNumber(int(i)));
    case SerialIssue::Kind::None:
        break;
    }
    return {};
}

QString resolveDatabasePath(const QString &requested, const StationConfig &cfg)
{
    return !requested.isEmpty() ? requested : !cfg.database_path.isEmpty() ? cfg.database_path : db::defaultDatabasePath();
}

PreparedRun prepareRun(const RunRequest &rq)
{
    PreparedRun r;
    r.station = loadStation(rq.station_path);
    const StationConfig &cfg = r.station.config;
    std::tie(r.profile, r.profile_text) = loadProfileArg(rq.profile);
    r.profile_source = rq.profile;
    r.caps = capabilitiesOf(cfg);
    std::vector<std::string> problems = validateProfile(r.profile, r.caps);
    if (cfg.geometry)
        for (const std::string &p : validateProfileOnTable(r.profile, *cfg.geometry))
            problems.push_back(p);
    if (!problems.empty())
        throw InputError(RunInput::Profile, QStringLiteral("'%1' cannot run on station '%2': %3")
                             .arg(QString::fromStdString(r.profile.name), QString::fromStdString(cfg.name),
                                  QString::fromStdString(problems.front())) +
                             (problems.size() > 1 ? QStringLiteral(" (and %1 more)").arg(problems.size() - 1) : QString()),
                         InputError::Problem::ProfileNotForStation, -1, QString::fromStdString(r.profile.name));
    for (const auto &[what, id] : {std::pair{"station_id", cfg.station_id}, std::pair{"fixture id", cfg.fixture_id}})
        if (!id.isEmpty())
            if (const std::string why = idProblem(id.toStdString(), what); !why.empty())
                throw InputError(RunInput::Station, QString::fromStdString(why), InputError::Problem::IdInvalid);
    r.serials = rq.serials;
    for (QString &s : r.serials)
        s = s.trimmed();
    for (qsizetype i = 0; i < r.serials.size(); ++i)
        if (const SerialIssue issue = checkSerial(r.serials, i, r.station.serial_pattern))
            throw InputError(RunInput::Units, serialProblem(r.serials, i, r.station.serial_pattern),
                             issue.kind == SerialIssue::Kind::NotAnId ? InputError::Problem::SerialNotAnId
                             : issue.kind == SerialIssue::Kind::Pattern ? InputError::Problem::SerialPattern
                                                                        : InputError::Problem::SerialDuplicate,
                             int(i), r.serials[i], int(issue.earlier_slot));
    if (cfg.fixture_slots.empty())
        throw InputError(RunInput::Station, QStringLiteral("'%1' has no fixture section: no ports to read").arg(r.station.path),
                         InputError::Problem::NoFixture);
    if (r.serials.size() > qsizetype(cfg.fixture_slots.size()))
        throw InputError(RunInput::Units, QStringLiteral("%1 serials but the fixture '%2' has %3 slots")
                             .arg(r.serials.size()).arg(cfg.fixture_id).arg(cfg.fixture_slots.size()),
                         InputError::Problem::TooManySerials, -1, QString::number(r.serials.size()), int(cfg.fixture_slots.size()));
    r.db_path = resolveDatabasePath(rq.db_path, cfg);
    r.recordings_parent = !rq.recordings_parent.isEmpty() ? rq.recordings_parent
                                                          : QFileInfo(r.db_path).absoluteDir().filePath(QStringLiteral("recordings"));
    return r;
}

// Declared in the order they are built; destroyed in reverse (engine first,
// store last), as the stack of the former cmd_run did.
struct StationSession::Parts {
    std::unique_ptr<db::SqliteStore> store;
    SimChild sim;
    std::unique_ptr<ModbusRateTable> table;
    std::unique_ptr<ModbusChamber> chamber;          // a thermal profile's only
    std::unique_ptr<ChamberPortAdapter> chamber_port;
    QString chamber_identity;
    std::vector<std::unique_ptr<ImuReader>> readers;
    RunSetup setup;
    QString station_id;
    std::vector<db::RawDataRef> raw_refs;
    std::unique_ptr<db::StoreRunSink> store_sink;
    std::shared_ptr<LiveTrace> live;
    std::unique_ptr<ReaderSamplePort> samples;
    std::unique_ptr<StationSink> sink;
    std::unique_ptr<TablePortAdapter> table_port;
    SteadyClock clock;
    std::unique_ptr<SimOperatorPort> sim_operator;
    std::unique_ptr<RunEngine> engine;
};

StationSession::StationSession(PreparedRun run, SimulationOptions sim, Provenance provenance)
    : run_(std::move(run)), sim_(std::move(sim)), provenance_(std::move(provenance))
{
}

StationSession::~StationSession()
{
    std::unique_ptr<Parts> parts;
    {
        std::lock_guard lock(mutex_);
        parts = std::move(parts_);
    }
}

namespace {

// The simulator's truth, keyed by the run's serials (slot order), from the
// child's temporary file to the file asked for. Throws StationError.
void writeSimTruth(const QString &from, const QString &to, const QStringList &serials)
{
    QFile tf(from);
    QJsonObject truth = tf.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(tf.readAll()).object() : QJsonObject();
    tf.close();
    QFile::remove(from);
    QJsonArray units = truth.value(QStringLiteral("units")).toArray();
    for (qsizetype k = 0; k < units.size() && k < serials.size(); ++k) {
        QJsonObject u = units[k].toObject();
        u[QStringLiteral("serial")] = serials[k];
        units[k] = u;
    }
    truth[QStringLiteral("units")] = units;
    QSaveFile out(to);
    const QByteArray bytes = QJsonDocument(truth).toJson();
    if (units.isEmpty() || !out.open(QIODevice::WriteOnly) || out.write(bytes) != bytes.size() || !out.commit())
        throw StationError(QStringLiteral("cannot write the simulator's truth file '%1'").arg(out.fileName()), StationError::Problem::TruthFile);
}

// A simulated chamber runs time_scale times faster than the engine's clock:
// the soak rules' times shrink and their rate limits grow by that factor, so
// the rule holds in the chamber's own time (docs/chamber.md, "sim-thermal").
// Set points, tolerances and the ramp (applied by the chamber in its time) stay.
void inChamberTime(ThermalPlan &plan, double time_scale)
{
    auto scale = [time_scale](SoakRule &r) {
        r.stable_for_s /= time_scale;
        r.rate_window_s /= time_scale;
        r.timeout_s /= time_scale;
        r.unit_rate_limit_c_per_min *= time_scale;
    };
    scale(plan.soak);
    for (ThermalSetPoint &sp : plan.set_points)
        if (sp.soak)
            scale(*sp.soak);
}

}  // namespace

void StationSession::open(RunObserver *observer, OperatorPort *manual_operator)
{
    auto p = std::make_unique<Parts>();
    StationConfig cfg = run_.station.config;
    openStore(*p);
    if (sim_.enabled)
        startSimulator(*p, cfg);
    p->table = std::make_unique<ModbusRateTable>(cfg.table);
    if (run_.profile.thermal)
        openChamber(*p, cfg);
    const std::vector<ImuReader *> reader_ptrs = openReaders(*p, cfg);
    buildRun(*p, cfg, reader_ptrs);
    p->sim_operator = std::make_unique<SimOperatorPort>(cfg.table.link);
    OperatorPort *op = sim_.enabled ? p->sim_operator.get() : manual_operator;
    if (!op)
        throw StationError(QStringLiteral("no operator to answer the prompts of a run on a real station"), StationError::Problem::NoOperator);
    p->engine = std::make_unique<RunEngine>(*p->table_port, *p->samples, p->clock, *op, *p->sink, observer);
    if (p->chamber_port)
        p->engine->setChamber(p->chamber_port.get());

    std::lock_guard lock(mutex_);
    parts_ = std::move(p);
    if (!pending_abort_.empty())
        parts_->engine->requestAbort(pending_abort_);
}

void StationSession::openStore(Parts &p)
{
    if (!QDir().mkpath(QFileInfo(run_.db_path).absolutePath()))
        throw StationError(QStringLiteral("cannot create the database directory '%1'").arg(QFileInfo(run_.db_path).absolutePath()),
                           StationError::Problem::DatabaseDirectory, -1, QFileInfo(run_.db_path).absolutePath());
    db::SqliteOptions so;
    so.path = run_.db_path;
    so.serial_pattern = run_.station.serial_pattern;
    p.store = std::make_unique<db::SqliteStore>(so);
}

// imualign-sim as a child; the table and every slot then point at it.
void StationSession::startSimulator(Parts &p, StationConfig &cfg)
{
    const QStringList &serials = run_.serials;
    SimChildOptions so2;
    so2.units = int(serials.size());
    so2.seed = sim_.seed;
    so2.extra_args = sim_.extra_args;
    if (cfg.geometry) {
        // The simulated two-axis table is the one the station declares, unless the
        // caller gives the simulator its own (an undeclared non-orthogonality).
        so2.extra_args << QStringLiteral("--axes") << QStringLiteral("2");
        if (!sim_.extra_args.contains(QStringLiteral("--non-orthogonality-arcsec")))
            so2.extra_args << QStringLiteral("--non-orthogonality-arcsec") << QString::number(cfg.geometry->non_orthogonality_arcsec, 'g', 12);
    }
    so2.executable = sim_.executable;
    so2.chamber = cfg.chamber.has_value();
    // The caller's --sim-arg=--chamber-time-scale=X wins; the session reads the scale back from the banner.
    const auto own_scale = [](const QString &a) { return a == QLatin1String("--chamber-time-scale") || a.startsWith(QLatin1String("--chamber-time-scale=")); };
    if (cfg.chamber && std::none_of(sim_.extra_args.begin(), sim_.extra_args.end(), own_scale))
        so2.extra_args << QStringLiteral("--chamber-time-scale") << QString::number(cfg.chamber->sim_time_scale, 'g', 12);
    const QString truth_tmp = QDir::temp().filePath(QStringLiteral("imualign-truth-%1.json").arg(QUuid::createUuid().toString(QUuid::Id128)));
    if (!sim_.truth_path.isEmpty())
        so2.truth_path = truth_tmp;
    if (const QString err = p.sim.start(so2); !err.isEmpty()) {
        QFile::remove(truth_tmp);
        throw StationError(err, StationError::Problem::Simulator, -1, err);
    }
    if (!sim_.truth_path.isEmpty())
        writeSimTruth(truth_tmp, sim_.truth_path, serials);
    cfg.table.link.transport = ModbusSettings::Transport::Tcp;
    cfg.table.link.host = "127.0.0.1";
    cfg.table.link.port = p.sim.modbusPort();
    if (cfg.chamber) {
        cfg.chamber->chamber.link.transport = ModbusSettings::Transport::Tcp;
        cfg.chamber->chamber.link.host = "127.0.0.1";
        cfg.chamber->chamber.link.port = p.sim.chamberPort();
        cfg.chamber->chamber.link.unit_id = 1;
    }
    for (qsizetype k = 0; k < serials.size(); ++k) {
        cfg.fixture_slots[std::size_t(k)].port = p.sim.imuPorts()[std::size_t(k)];
        cfg.fixture_slots[std::size_t(k)].decoder = QStringLiteral("binary");
        cfg.fixture_slots[std::size_t(k)].stream = SlotStream{};  // the simulator's binary frames
    }
}

// The chamber of a thermal profile (prepareRun checked the station has one),
// connected and identified before any reader opens, so an unreachable or
// misconfigured controller stops the run before anything moves. The engine
// connects it again in its own connect phase (a reconnect: harmless).
void StationSession::openChamber(Parts &p, const StationConfig &cfg)
{
    if (!cfg.chamber)
        throw StationError(QStringLiteral("the profile is thermal but the station has no chamber"));
    p.chamber = std::make_unique<ModbusChamber>(cfg.chamber->chamber);
    p.chamber_port = std::make_unique<ChamberPortAdapter>(*p.chamber);
    ChamberInfo info;
    if (PortStatus s = p.chamber_port->connect(info); !s)
        throw StationError(QStringLiteral("chamber: %1").arg(QString::fromStdString(s.error)), StationError::Problem::Other, -1,
                           QString::fromStdString(s.error));
    p.chamber_identity = QString::fromStdString(info.identity);
}

// Every slot's reader started; returns once all ports are open. Throws StationError.
std::vector<ImuReader *> StationSession::openReaders(Parts &p, const StationConfig &cfg)
{
    const QStringList &serials = run_.serials;
    std::vector<ImuReader *> reader_ptrs;
    for (qsizetype k = 0; k < serials.size(); ++k) {
        ImuPortSettings s;
        s.port_path = cfg.fixture_slots[std::size_t(k)].port;
        applySlotStream(cfg.fixture_slots[std::size_t(k)].stream, s);  // decoder, rate, units, axes
        s.baud = cfg.fixture_slots[std::size_t(k)].baud;
        p.readers.push_back(std::make_unique<ImuReader>(s));
        reader_ptrs.push_back(p.readers.back().get());
        p.readers.back()->start();
    }
    // Ports open (or fail) on their threads; wait for all of them.
    for (qsizetype k = 0; k < serials.size(); ++k) {
        const std::int64_t deadline = monotonicNs() + 5'000'000'000;
        for (;;) {
            const ReaderStatus st = p.readers[std::size_t(k)]->status();
            if (st.open)
                break;
            if (!st.error.isEmpty() || monotonicNs() > deadline) {
                const QString why = st.error.isEmpty()
                                        ? QStringLiteral("port '%1' did not open within 5 s").arg(cfg.fixture_slots[std::size_t(k)].port)
                                        : st.error;
                throw StationError(QStringLiteral("slot %1: %2").arg(slotNumber(int(k))).arg(why), StationError::Problem::PortNotOpened,
                                   int(k), why);
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
    }
    return reader_ptrs;
}

// The engine's setup, the run's record (store sink, manifest, recordings) and the ports.
void StationSession::buildRun(Parts &p, const StationConfig &cfg, const std::vector<ImuReader *> &reader_ptrs)
{
    const QStringList &serials = run_.serials;
    p.setup.profile = run_.profile;
    p.setup.station = run_.caps;
    if (sim_.enabled && p.setup.profile.thermal && p.setup.station.chamber && p.sim.chamberTimeScale() > 1) {
        inChamberTime(*p.setup.profile.thermal, p.sim.chamberTimeScale());
        p.setup.station.chamber->time_scale = p.sim.chamberTimeScale();
    }
    p.setup.geometry = cfg.geometry;
    p.setup.positioning = cfg.positioning;
    for (qsizetype k = 0; k < serials.size(); ++k)
        p.setup.units.push_back(UnitSetup{int(k), serials[k].toStdString(), cfg.fixture_slots[std::size_t(k)].fixture_R_unit});

    db::RunHeader header;
    header.uuid = QUuid::createUuid().toString(QUuid::WithoutBraces);
    header.station_id = cfg.station_id.isEmpty() ? QString::fromStdString(cfg.name) : cfg.station_id;
    header.fixture_id = cfg.fixture_id;
    header.fixture_slots = int(cfg.fixture_slots.size());
    header.operator_name = provenance_.operator_name;
    header.software_version = provenance_.software_version;
    header.source_revision = provenance_.source_revision;
    header.station_config_sha256 = sha256Of(run_.station.bytes);
    if (sim_.enabled)
        header.sim_seed = qint64(sim_.seed);
    p.station_id = header.station_id;
    // The raw recordings' references reach the store from the station sink,
    // which closes the recordings (SHA-256) just before the outcome commits.
    Parts *pp = &p;
    p.store_sink = std::make_unique<db::StoreRunSink>(*p.store, header, [pp] { return pp->raw_refs; });

    RunManifest manifest;
    manifest.run_uuid = header.uuid;
    manifest.station_id = header.station_id;
    manifest.started_utc = QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs);
    manifest.profile_source = run_.profile_source;
    manifest.profile_json = run_.profile_text;
    for (qsizetype k = 0; k < serials.size(); ++k)
        manifest.units.push_back(ManifestUnit{int(k), serials[k], cfg.fixture_slots[std::size_t(k)].fixture_R_unit,
                                              QStringLiteral("slot%1.imr").arg(k), {}, 0, 0, 0});
    const QJsonObject recording_meta{{"format", "imualign raw recording 1"},
                                     {"station", header.station_id},
                                     {"fixture_id", cfg.fixture_id},
                                     {"started_utc", manifest.started_utc},
                                     {"software", QStringLiteral("%1 (%2)").arg(provenance_.software_version, provenance_.source_revision)}};
    p.live = std::make_shared<LiveTrace>(int(serials.size()));
    p.samples = std::make_unique<ReaderSamplePort>(reader_ptrs, p.live.get());
    p.sink = std::make_unique<StationSink>(*p.store_sink, p.raw_refs, *p.samples, QDir(run_.recordings_parent).filePath(header.uuid),
                                            manifest, recording_meta);
    p.table_port = std::make_unique<TablePortAdapter>(*p.table, p.live.get());
}

RunReport StationSession::run()
{
    if (!parts_ || !parts_->engine)
        throw std::logic_error("StationSession::run() before a successful open()");
    RunReport report = parts_->engine->run(parts_->setup);
    for (auto &r : parts_->readers)
        r->stop();
    return report;
}

void StationSession::requestAbort(const std::string &why)
{
    std::lock_guard lock(mutex_);
    if (parts_ && parts_->engine)
        parts_->engine->requestAbort(why);
    else if (pending_abort_.empty())
        pending_abort_ = why;
}

std::vector<ReaderStatus> StationSession::unitStatus() const
{
    std::lock_guard lock(mutex_);
    std::vector<ReaderStatus> out;
    if (parts_)
        for (const auto &r : parts_->readers)
            out.push_back(r->status());
    return out;
}

std::shared_ptr<const LiveTrace> StationSession::liveTrace() const
{
    std::lock_guard lock(mutex_);
    return parts_ ? parts_->live : nullptr;
}

QString StationSession::stationId() const { return parts_ ? parts_->station_id : QString(); }
QString StationSession::recordingsDir() const { return parts_ ? parts_->sink->dir() : QString(); }
int StationSession::simModbusPort() const { return parts_ ? parts_->sim.modbusPort() : 0; }
int StationSession::simChamberPort() const { return parts_ ? parts_->sim.chamberPort() : 0; }
QString StationSession::chamberIdentity() const { return parts_ ? parts_->chamber_identity : QString(); }

}  // namespace imualign::station
