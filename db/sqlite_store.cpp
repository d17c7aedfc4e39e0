#include "imualign/db/sqlite_store.h"
#include "imualign/core/numbering.h"

#include "sqlite_impl.h"
#include "thermal_records.h"
#include "unit_checks.h"

#include "imualign/core/id_text.h"

#include <QAtomicInteger>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSqlRecord>
#include <QStandardPaths>
#include <QSysInfo>
#include <QUuid>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <cmath>
#include <optional>
#include <set>

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

// Q_INIT_RESOURCE declares a function in the current namespace, so it must be
// used at global scope; static libraries need it called once before use.
static void initMigrationResources() { Q_INIT_RESOURCE(db_migrations); }

namespace imualign::db {

using detail::isoUtc;
using detail::run;
using detail::Transaction;
using detail::addEventRow;
using detail::sealRun;

namespace {

constexpr int kMaxIdChars = int(imualign::kMaxIdChars);  // ids, names, versions, serials
constexpr int kMaxMessageChars = 65536;  // messages and reasons

// The columns of results in the order finishRun binds them (schema 0001).
const QLatin1String kResultColumns(
    "run_id, slot, m11, m12, m13, m21, m22, m23, m31, m32, m33, "
    "minv11, minv12, minv13, minv21, minv22, minv23, minv31, minv32, minv33, "
    "m_u11, m_u12, m_u13, m_u21, m_u22, m_u23, m_u31, m_u32, m_u33, "
    "bias_x_dps, bias_y_dps, bias_z_dps, phi_xy_deg, phi_xz_deg, phi_yx_deg, phi_yz_deg, phi_zx_deg, phi_zy_deg, "
    "scale_error_x_ppm, scale_error_y_ppm, scale_error_z_ppm, residual_misalignment_deg, residual_scale_error_ppm, "
    "arw_deg_per_rt_h, bias_instability_dph, averaging_time_s");

QAtomicInteger<quint64> g_connection_counter;

QString cleanMarkerPath(const QString &path) { return path + QStringLiteral(".clean"); }

// Size and modification time (ns) of the database file; empty if it is missing.
std::optional<std::pair<qint64, qint64>> fileStamp(const QString &path)
{
    struct stat st {};
    if (::stat(QFile::encodeName(path).constData(), &st) != 0)
        return std::nullopt;
    return std::pair<qint64, qint64>{qint64(st.st_size), qint64(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec};
}

void writeCleanMarker(const QString &path, const QDateTime &last_full_check)
{
    const auto stamp = fileStamp(path);
    if (!stamp || QFileInfo(path + QStringLiteral("-wal")).size() > 0)
        return;  // not a clean close: the next open scans
    QSaveFile f(cleanMarkerPath(path));
    const QByteArray json = QJsonDocument(QJsonObject{{"size", stamp->first},
                                                      {"mtime_ns", QString::number(stamp->second)},
                                                      {"last_full_check_utc", last_full_check.toUTC().toString(Qt::ISODateWithMs)}})
                                .toJson(QJsonDocument::Compact);
    if (f.open(QIODevice::WriteOnly) && f.write(json) == json.size())
        f.commit();
}

// The time of the last full scan when the marker proves a clean close of this
// very file within the interval; invalid otherwise.
QDateTime trustedCleanClose(const QString &path, int interval_days)
{
    QFile f(cleanMarkerPath(path));
    if (!f.open(QIODevice::ReadOnly))
        return {};
    const QJsonObject o = QJsonDocument::fromJson(f.readAll()).object();
    const auto stamp = fileStamp(path);
    const QDateTime checked = QDateTime::fromString(o.value(QLatin1String("last_full_check_utc")).toString(), Qt::ISODateWithMs);
    if (!stamp || o.value(QLatin1String("size")).toInteger(-1) != stamp->first ||
        o.value(QLatin1String("mtime_ns")).toString() != QString::number(stamp->second) || !checked.isValid() ||
        checked.addDays(interval_days) < QDateTime::currentDateTimeUtc() || QFileInfo(path + QStringLiteral("-wal")).size() > 0)
        return {};
    return checked;
}

void checkText(const QString &field, const QString &value, int max_chars, bool required)
{
    if (required && value.trimmed().isEmpty())
        throw StoreError(QStringLiteral("%1 is empty").arg(field));
    if (value.size() > max_chars)
        throw StoreError(QStringLiteral("%1 is %2 characters long (limit %3)").arg(field).arg(value.size()).arg(max_chars));
}

void checkFinite(const QString &field, double v)
{
    if (!std::isfinite(v))
        throw StoreError(QStringLiteral("%1 is not finite").arg(field));
}

QVariant optionalValue(const std::optional<double> &v) { return v ? QVariant(*v) : QVariant(QMetaType(QMetaType::Double)); }

qint64 runIdOf(const QSqlDatabase &db, const QString &uuid, const QString &what, QString *status = nullptr)
{
    QSqlQuery q = run(db, what, QStringLiteral("SELECT id, status FROM runs WHERE uuid = ?"), {uuid});
    if (!q.next())
        throw StoreError(QStringLiteral("%1: no run with uuid '%2' in %3").arg(what, uuid, db.databaseName()));
    if (status)
        *status = q.value(1).toString();
    return q.value(0).toLongLong();
}

}  // namespace

namespace detail {

void addEventRow(const QSqlDatabase &db, std::optional<qint64> run_id, const QString &kind, const QString &actor,
                 const QString &message)
{
    run(db, QStringLiteral("log event"),
        QStringLiteral("INSERT INTO events (run_id, time_utc, kind, actor, message) VALUES (?, ?, ?, ?, ?)"),
        {run_id ? QVariant(*run_id) : QVariant(QMetaType(QMetaType::LongLong)), isoUtc(QDateTime::currentDateTimeUtc()),
         kind, actor, message});
}

// Sets the final status and the chain hash of a running run: the one way a run
// becomes finished (finishRun and crash recovery both end here). The hash is
// computed over the run as it will read after this update, and status and
// chain are written in one statement: once the status is final the
// immutability trigger refuses any further update.
void sealRun(const QSqlDatabase &db, qint64 run_id, RunStatus status, const QString &codes, const QString &message,
             const QDateTime &ended)
{
    const QString what = QStringLiteral("finish run");
    QSqlQuery last = run(db, what, QStringLiteral("SELECT chain_seq, chain_hash FROM runs WHERE chain_seq IS NOT NULL "
                                                  "ORDER BY chain_seq DESC LIMIT 1"));
    qint64 seq = 1;
    QString previous = detail::kChainGenesis;
    if (last.next()) {
        seq = last.value(0).toLongLong() + 1;
        previous = last.value(1).toString();
    }
    last.finish();
    const QString ended_text = isoUtc(ended);
    const detail::RunOverrides final_values = {{QStringLiteral("status"), toString(status)},
                                               {QStringLiteral("failure_codes"), codes},
                                               {QStringLiteral("failure_message"), message},
                                               {QStringLiteral("ended_utc"), ended_text}};
    const QString hash = detail::chainHash(previous, detail::canonicalRunText(db, run_id, final_values));
    run(db, what,
        QStringLiteral("UPDATE runs SET status = ?, failure_codes = ?, failure_message = ?, ended_utc = ?, "
                       "chain_seq = ?, chain_hash = ? WHERE id = ? AND status = 'running'"),
        {toString(status), codes, message, ended_text, seq, hash, run_id});
    // Keep the daily yield aggregate in step (same transaction).
    run(db, what,
        QStringLiteral("INSERT INTO yield_daily (day, station_id, fixture_id, slot, tested, passed) "
                       "SELECT substr(r.started_utc, 1, 10), r.station_id, r.fixture_id, u.slot, 1, u.verdict = 'pass' "
                       "FROM run_units u JOIN runs r ON r.id = u.run_id WHERE u.run_id = ? AND u.verdict <> 'pending' "
                       "ON CONFLICT (day, station_id, fixture_id, slot) DO UPDATE SET "
                       "tested = tested + excluded.tested, passed = passed + excluded.passed"),
        {run_id});
}

}  // namespace detail

QString defaultDatabasePath()
{
    const QString base = QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation);
    return QDir(base).filePath(QStringLiteral("imualign/results.sqlite"));
}

QString migrationSql(int version)
{
    initMigrationResources();
    // Files are named NNNN_what.sql.
    const QDir dir(QStringLiteral(":/imualign/db/sqlite"));
    const QStringList matches =
        dir.entryList({QStringLiteral("%1_*.sql").arg(version, 4, 10, QLatin1Char('0'))}, QDir::Files);
    if (matches.size() != 1)
        return {};
    QFile f(dir.filePath(matches.front()));
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QString::fromUtf8(f.readAll());
}

QStringList migrationStatements(int version)
{
    // QSqlQuery runs one statement at a time: split on the terminator,
    // keeping trigger bodies (BEGIN ... END;) whole.
    QStringList statements;
    QString statement;
    for (const QString &line : migrationSql(version).split(QLatin1Char('\n'))) {
        const QString t = line.trimmed();
        if (t.startsWith(QLatin1String("--")) || t.isEmpty())
            continue;
        statement += line + QLatin1Char('\n');
        const bool in_trigger = statement.contains(QLatin1String("CREATE TRIGGER"));
        if (t.endsWith(QLatin1Char(';')) && (!in_trigger || t.endsWith(QLatin1String("END;")))) {
            statements << statement;
            statement.clear();
        }
    }
    return statements;
}

SqliteStore::SqliteStore(const SqliteOptions &options) : impl_(std::make_unique<Impl>()), options_(options)
{
    initMigrationResources();
    const QString path = options_.path;
    if (path.isEmpty())
        throw StoreError(QStringLiteral("no database path given"));
    const QFileInfo info(path);
    if (info.exists() && info.size() > 0) {
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly))
            throw StoreError(QStringLiteral("cannot read database '%1': %2").arg(path, f.errorString()));
        if (f.read(16) != QByteArray("SQLite format 3\0", 16))
            throw StoreError(QStringLiteral("'%1' is not an SQLite database (wrong file header); refusing to use it").arg(path));
    } else if (options_.read_only) {
        throw StoreError(QStringLiteral("database '%1' does not exist").arg(path));
    } else if (!QDir().mkpath(info.absolutePath())) {
        throw StoreError(QStringLiteral("cannot create the directory of database '%1'").arg(path));
    }

    impl_->connection = QStringLiteral("imualign-sqlite-%1").arg(g_connection_counter.fetchAndAddRelaxed(1));
    impl_->db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), impl_->connection);
    if (!impl_->db.isValid())
        throw StoreError(QStringLiteral("the Qt SQLite driver (QSQLITE) is not available; install libqt6sql6-sqlite"));
    impl_->db.setDatabaseName(path);
    impl_->db.setConnectOptions(QStringLiteral("QSQLITE_BUSY_TIMEOUT=%1%2")
                                    .arg(options_.busy_timeout_ms)
                                    .arg(options_.read_only ? QStringLiteral(";QSQLITE_OPEN_READONLY") : QString()));
    if (!impl_->db.open())
        throw StoreError(QStringLiteral("cannot open database '%1': %2").arg(path, impl_->db.lastError().text()));

    QSqlDatabase &db = impl_->db;
    const QString what = QStringLiteral("open");
    if (options_.read_only) {
        const int version = schemaVersion();
        if (version != kSchemaVersion)
            throw StoreError(QStringLiteral("database '%1' has schema version %2, this build reads %3%4")
                                 .arg(path).arg(version).arg(kSchemaVersion)
                                 .arg(version < kSchemaVersion ? QStringLiteral(" (open it once for writing to migrate)")
                                                               : QStringLiteral(" (use a newer imualign)")));
        return;
    }
    // A clean close by the last writer (and nothing touched since) lets the
    // full scan wait until its interval is up; the marker goes now, so a crash
    // from here on means a scan at the next open.
    last_full_check_ = trustedCleanClose(path, options_.full_check_interval_days);
    QFile::remove(cleanMarkerPath(path));
    scanned_ = !last_full_check_.isValid();
    if (scanned_) {
        QSqlQuery qc = run(db, what, QStringLiteral("PRAGMA quick_check"));
        QStringList problems;
        while (qc.next())
            problems << qc.value(0).toString();
        qc.finish();
        if (problems != QStringList{QStringLiteral("ok")})
            throw StoreError(QStringLiteral("database '%1' fails its integrity check (%2); refusing to write into it")
                                 .arg(path, problems.mid(0, 3).join(QStringLiteral("; "))));
        last_full_check_ = QDateTime::currentDateTimeUtc();
    }
    QSqlQuery wal = run(db, what, QStringLiteral("PRAGMA journal_mode = WAL"));
    if (!wal.next() || wal.value(0).toString().toLower() != QLatin1String("wal"))
        throw StoreError(QStringLiteral("database '%1': cannot switch to WAL journal mode").arg(path));
    wal.finish();
    run(db, what, options_.synchronous_full ? QStringLiteral("PRAGMA synchronous = FULL") : QStringLiteral("PRAGMA synchronous = OFF"));
    run(db, what, QStringLiteral("PRAGMA foreign_keys = ON"));
    // Check each b-tree cell as pages are read, so damage that appears after
    // the open-time scan is reported instead of misread.
    run(db, what, QStringLiteral("PRAGMA cell_size_check = ON"));

    const int version = schemaVersion();
    if (version > kSchemaVersion)
        throw StoreError(QStringLiteral("database '%1' has schema version %2, newer than this build's %3; "
                                        "use a newer imualign")
                             .arg(path).arg(version).arg(kSchemaVersion));
    for (int v = version + 1; v <= kSchemaVersion; ++v) {
        const QStringList statements = migrationStatements(v);
        if (statements.isEmpty())
            throw StoreError(QStringLiteral("migration %1 is missing from this build").arg(v));
        Transaction t(db, QStringLiteral("migrate to schema %1").arg(v));
        for (const QString &statement : statements)
            run(db, QStringLiteral("migrate to schema %1").arg(v), statement);
        run(db, QStringLiteral("migrate"), QStringLiteral("PRAGMA user_version = %1").arg(v));
        t.commit();
    }

    // Crash recovery: a run still 'running' whose writer is gone was interrupted.
    recovered_ = detail::recoverInterruptedRuns(db);
}

SqliteStore::~SqliteStore()
{
    const QString name = impl_->connection;
    const bool writer = impl_->db.isOpen() && !options_.read_only && last_full_check_.isValid();
    impl_->db.close();  // the last connection checkpoints and removes the WAL
    impl_->db = QSqlDatabase();
    QSqlDatabase::removeDatabase(name);
    if (writer)
        writeCleanMarker(options_.path, last_full_check_);
}

int SqliteStore::schemaVersion() const
{
    QSqlQuery q = run(impl_->db, QStringLiteral("read schema version"), QStringLiteral("PRAGMA user_version"));
    return q.next() ? q.value(0).toInt() : 0;
}

QString SqliteStore::beginRun(const RunHeader &h)
{
    const QString what = QStringLiteral("begin run");
    // The id rule (core/id_text.h), whatever the caller checked.
    for (const auto &[field, value] : {std::pair{"station id", h.station_id}, std::pair{"fixture id", h.fixture_id},
                                       std::pair{"operator", h.operator_name}})
        if (const std::string why = idProblem(value.toStdString(), field); !why.empty())
            throw StoreError(QString::fromStdString(why));
    for (const auto &[field, value] : {std::pair{QStringLiteral("software version"), h.software_version},
                                       std::pair{QStringLiteral("source revision"), h.source_revision},
                                       std::pair{QStringLiteral("profile name"), h.profile_name},
                                       std::pair{QStringLiteral("profile version"), h.profile_version},
                                       std::pair{QStringLiteral("profile sha256"), h.profile_sha256},
                                       std::pair{QStringLiteral("limits version"), h.limits_version},
                                       std::pair{QStringLiteral("station config sha256"), h.station_config_sha256}})
        checkText(field, value, kMaxIdChars, true);
    if (h.fixture_slots < 1 || h.fixture_slots > 16)
        throw StoreError(QStringLiteral("fixture slots %1 out of range 1..16").arg(h.fixture_slots));
    if (h.units.empty())
        throw StoreError(QStringLiteral("a run needs at least one unit"));
    const QRegularExpression serial_re(QRegularExpression::anchoredPattern(options_.serial_pattern));
    std::set<int> used_slots;
    std::set<QString> serials;
    for (const RunUnit &u : h.units) {
        if (const std::string why = idProblem(u.serial.toStdString(), "serial"); !why.empty())
            throw StoreError(QString::fromStdString(why) + QStringLiteral(" (slot %1)").arg(slotNumber(u.slot)));
        if (!serial_re.match(u.serial).hasMatch())
            throw StoreError(QStringLiteral("serial '%1' (slot %2) does not match the pattern %3")
                                 .arg(u.serial.left(80)).arg(slotNumber(u.slot)).arg(options_.serial_pattern));
        if (u.slot < 0 || u.slot >= h.fixture_slots)
            throw StoreError(QStringLiteral("slot %1 of serial '%2' outside the fixture's slots 1..%3")
                                 .arg(slotNumber(u.slot)).arg(u.serial).arg(h.fixture_slots));
        if (!used_slots.insert(u.slot).second)
            throw StoreError(QStringLiteral("slot %1 given twice").arg(slotNumber(u.slot)));
        if (!serials.insert(u.serial).second)
            throw StoreError(QStringLiteral("serial '%1' given twice in one run").arg(u.serial));
        checkText(QStringLiteral("part number of %1").arg(u.serial), u.part_number, kMaxIdChars, false);
        checkText(QStringLiteral("model of %1").arg(u.serial), u.model, kMaxIdChars, false);
    }
    const QString uuid = h.uuid.isEmpty() ? QUuid::createUuid().toString(QUuid::WithoutBraces) : h.uuid;
    checkText(QStringLiteral("run uuid"), uuid, kMaxIdChars, true);
    const QDateTime started = h.started_utc.isValid() ? h.started_utc : QDateTime::currentDateTimeUtc();
    const QString now = isoUtc(QDateTime::currentDateTimeUtc());

    QSqlDatabase &db = impl_->db;
    Transaction t(db, what);
    run(db, what, QStringLiteral("INSERT OR IGNORE INTO stations (id, first_seen_utc) VALUES (?, ?)"), {h.station_id, now});
    run(db, what, QStringLiteral("INSERT OR IGNORE INTO fixtures (id, station_id, slots) VALUES (?, ?, ?)"),
        {h.fixture_id, h.station_id, h.fixture_slots});
    for (const RunUnit &u : h.units)
        run(db, what,
            QStringLiteral("INSERT OR IGNORE INTO units (serial, part_number, model, first_seen_utc) VALUES (?, ?, ?, ?)"),
            {u.serial, u.part_number, u.model, now});
    static const qint64 start_ticks = detail::processStartTicks(::getpid()).value_or(0);
    QSqlQuery ins = run(db, what,
                        QStringLiteral("INSERT INTO runs (uuid, station_id, fixture_id, operator, software_version, "
                                       "source_revision, profile_name, profile_version, profile_sha256, limits_version, "
                                       "station_config_sha256, sim_seed, started_utc, status, writer_host, writer_pid, "
                                       "writer_start_ticks) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, 'running', ?, ?, ?)"),
                        {uuid, h.station_id, h.fixture_id, h.operator_name, h.software_version, h.source_revision,
                         h.profile_name, h.profile_version, h.profile_sha256, h.limits_version, h.station_config_sha256,
                         h.sim_seed ? QVariant(*h.sim_seed) : QVariant(QMetaType(QMetaType::LongLong)), isoUtc(started),
                         QSysInfo::machineHostName(), qint64(::getpid()), start_ticks});
    const qint64 run_id = ins.lastInsertId().toLongLong();
    for (const RunUnit &u : h.units)
        run(db, what, QStringLiteral("INSERT INTO run_units (run_id, slot, serial) VALUES (?, ?, ?)"),
            {run_id, u.slot, u.serial});
    addEventRow(db, run_id, QStringLiteral("run-start"), h.operator_name,
                QStringLiteral("profile %1 %2, %3 unit(s)").arg(h.profile_name, h.profile_version).arg(h.units.size()));
    t.commit();
    return uuid;
}

namespace {
void insertStep(QSqlDatabase &db, qint64 run_id, const StepRecord &s, const QString &what);
}

void SqliteStore::addStep(const QString &run_uuid, const StepRecord &s) { addSteps(run_uuid, std::span(&s, 1)); }

void SqliteStore::addSteps(const QString &run_uuid, std::span<const StepRecord> steps)
{
    if (steps.empty())
        return;
    QSqlDatabase &db = impl_->db;
    const QString what = QStringLiteral("add step %1 of run %2").arg(steps.front().seq).arg(run_uuid);
    Transaction t(db, what);
    QString status;
    const qint64 run_id = runIdOf(db, run_uuid, what, &status);
    if (status != QLatin1String("running"))
        throw StoreError(QStringLiteral("%1: the run is %2, not running").arg(what, status));
    for (const StepRecord &s : steps)
        insertStep(db, run_id, s, what);
    t.commit();
}

namespace {
void insertStep(QSqlDatabase &db, qint64 run_id, const StepRecord &s, const QString &what)
{
    checkText(QStringLiteral("unit axis"), s.unit_axis, 16, true);
    for (int i = 0; i < 3; ++i) {
        checkFinite(QStringLiteral("axis"), s.axis_unit[i]);
        checkFinite(QStringLiteral("gyro mean"), s.gyro_mean_dps[i]);
        checkFinite(QStringLiteral("gyro std"), s.gyro_std_dps[i]);
    }
    checkFinite(QStringLiteral("commanded rate"), s.commanded_rate_dps);
    checkFinite(QStringLiteral("measured rate"), s.measured_rate_dps);
    run(db, what,
        QStringLiteral("INSERT INTO steps (run_id, slot, seq, kind, unit_axis, axis_x, axis_y, axis_z, "
                       "commanded_rate_dps, measured_rate_dps, window_start_s, window_s, sample_count, dropped_frames, "
                       "corrupt_frames, saturated_samples, gyro_mean_x_dps, gyro_mean_y_dps, gyro_mean_z_dps, "
                       "gyro_std_x_dps, gyro_std_y_dps, gyro_std_z_dps, temperature_c, thermal_step) "
                       "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"),
        {run_id, s.slot, s.seq, toString(s.kind), s.unit_axis, s.axis_unit[0], s.axis_unit[1], s.axis_unit[2],
         s.commanded_rate_dps, s.measured_rate_dps, s.window_start_s, s.window_s, s.sample_count, s.dropped_frames,
         s.corrupt_frames, s.saturated_samples, s.gyro_mean_dps[0], s.gyro_mean_dps[1], s.gyro_mean_dps[2],
         s.gyro_std_dps[0], s.gyro_std_dps[1], s.gyro_std_dps[2], optionalValue(s.temperature_c),
         s.thermal_step ? QVariant(*s.thermal_step) : QVariant(QMetaType(QMetaType::Int))});
}
}  // namespace

void SqliteStore::addEvent(const QString &run_uuid, const QString &kind, const QString &actor, const QString &message)
{
    checkText(QStringLiteral("event kind"), kind, kMaxIdChars, true);
    checkText(QStringLiteral("event actor"), actor, kMaxIdChars, true);
    checkText(QStringLiteral("event message"), message, kMaxMessageChars, false);
    std::optional<qint64> run_id;
    if (!run_uuid.isEmpty())
        run_id = runIdOf(impl_->db, run_uuid, QStringLiteral("log event"));
    addEventRow(impl_->db, run_id, kind, actor, message);
}

void SqliteStore::finishRun(const QString &run_uuid, const RunOutcome &o)
{
    const QString what = QStringLiteral("finish run %1").arg(run_uuid);
    if (o.status == RunStatus::Running)
        throw StoreError(QStringLiteral("%1: a finished run cannot have status running").arg(what));
    checkText(QStringLiteral("failure message"), o.failure_message, kMaxMessageChars, false);
    for (const QString &c : o.failure_codes)
        if (c.contains(QLatin1Char(',')) || c.trimmed().isEmpty() || c.size() > 64)
            throw StoreError(QStringLiteral("%1: failure code '%2' must be 1..64 characters without commas").arg(what, c.left(80)));
    for (const UnitResult &u : o.units) {
        checkText(QStringLiteral("failure reason of slot %1").arg(slotNumber(u.slot)), u.failure_reason, kMaxMessageChars, false);
        if (u.verdict == Verdict::Pending)
            throw StoreError(QStringLiteral("%1: slot %2 has no verdict").arg(what).arg(slotNumber(u.slot)));
        if (u.has_matrix && !(u.M.allFinite() && u.M_inv.allFinite() && u.M_u.allFinite() && u.bias_dps.allFinite() &&
                              u.phi_deg.allFinite() && u.scale_error_ppm.allFinite()))
            throw StoreError(QStringLiteral("%1: slot %2 result has non-finite values").arg(what).arg(slotNumber(u.slot)));
    }
    detail::checkThermalOutcome(o, what);
    if (o.chamber && !(std::isfinite(o.chamber->chamber_time_s) && std::isfinite(o.chamber->soak_time_s)))
        throw StoreError(QStringLiteral("%1: the chamber times are not finite").arg(what));
    for (const RawDataRef &r : o.raw_data) {
        checkText(QStringLiteral("raw data path"), r.path, 4096, true);
        if (r.sha256.size() != 64)
            throw StoreError(QStringLiteral("%1: raw data '%2' needs a 64-hex-digit SHA-256").arg(what, r.path));
    }

    QSqlDatabase &db = impl_->db;
    Transaction t(db, what);
    QString status;
    const qint64 run_id = runIdOf(db, run_uuid, what, &status);
    if (status != QLatin1String("running"))
        throw StoreError(QStringLiteral("%1: the run is already %2").arg(what, status));
    for (const UnitResult &u : o.units) {
        QSqlQuery upd = run(db, what, QStringLiteral("UPDATE run_units SET verdict = ?, failure_reason = ? WHERE run_id = ? AND slot = ?"),
                            {toString(u.verdict), u.failure_reason, run_id, u.slot});
        if (upd.numRowsAffected() != 1)
            throw StoreError(QStringLiteral("%1: slot %2 is not a unit of this run").arg(what).arg(slotNumber(u.slot)));
        detail::insertUnitChecks(db, run_id, u, what);
        if (!u.has_matrix)
            continue;
        QVariantList v = {run_id, u.slot};
        for (const Eigen::Matrix3d *m : {&u.M, &u.M_inv, &u.M_u})
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j)
                    v << (*m)(i, j);
        v << u.bias_dps[0] << u.bias_dps[1] << u.bias_dps[2];
        v << u.phi_deg(0, 1) << u.phi_deg(0, 2) << u.phi_deg(1, 0) << u.phi_deg(1, 2) << u.phi_deg(2, 0) << u.phi_deg(2, 1);
        v << u.scale_error_ppm[0] << u.scale_error_ppm[1] << u.scale_error_ppm[2];
        v << optionalValue(u.residual_misalignment_deg) << optionalValue(u.residual_scale_error_ppm)
          << optionalValue(u.arw_deg_per_rt_h) << optionalValue(u.bias_instability_dph) << optionalValue(u.averaging_time_s);
        QString marks;
        for (int k = 0; k < v.size(); ++k)
            marks += k ? QStringLiteral(", ?") : QStringLiteral("?");
        QSqlQuery q(db);
        if (!q.prepare(QStringLiteral("INSERT INTO results (%1) VALUES (%2)").arg(kResultColumns, marks)))
            throw StoreError(QStringLiteral("%1: %2").arg(what, q.lastError().text()));
        for (const QVariant &x : v)
            q.addBindValue(x);
        if (!q.exec())
            throw StoreError(QStringLiteral("%1: storing slot %2 result: %3").arg(what).arg(slotNumber(u.slot)).arg(q.lastError().text()));
    }
    // After the units (each slot checked above); set points before the points that refer to them.
    detail::insertThermalRecords(db, run_id, o, what);
    for (const RawDataRef &r : o.raw_data)
        run(db, what, QStringLiteral("INSERT INTO raw_data (run_id, slot, path, sha256, bytes) VALUES (?, ?, ?, ?, ?)"),
            {run_id, r.slot, r.path, r.sha256.toLower(), r.bytes});
    // Before the seal: the chain hash covers them (schema 6).
    if (o.chamber)
        run(db, what, QStringLiteral("UPDATE runs SET chamber_time_s = ?, soak_time_s = ?, chamber_safe = ? WHERE id = ?"),
            {o.chamber->chamber_time_s, o.chamber->soak_time_s, o.chamber->chamber_safe ? 1 : 0, run_id});
    const QDateTime ended = o.ended_utc.isValid() ? o.ended_utc : QDateTime::currentDateTimeUtc();
    sealRun(db, run_id, o.status, o.failure_codes.join(QLatin1Char(',')), o.failure_message, ended);
    addEventRow(db, run_id, QStringLiteral("run-end"), QStringLiteral("station"),
                QStringLiteral("%1%2").arg(toString(o.status), o.failure_message.isEmpty() ? QString() : QStringLiteral(": ") + o.failure_message));
    t.commit();
}

std::unique_ptr<ResultsStore> openStationStore(const QString &path, bool read_only)
{
    SqliteOptions o;
    o.path = path;
    o.read_only = read_only;
    return std::make_unique<SqliteStore>(o);
}

}  // namespace imualign::db
