// imualign db: the results store from the command line (history, export,
// statistics, integrity and hash-chain check; the station's users in cmd_db_user.cpp).
#include "cli_common.h"
#include "imualign/core/numbering.h"
#include "cmd_db_central.h"
#include "cmd_db_user.h"
#include "commands.h"

#include "imualign/db/exports.h"
#include "imualign/db/outbox.h"
#include "imualign/db/postgres_store.h"
#include "imualign/db/sqlite_store.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>
#include <QSaveFile>

#include <algorithm>
#include <memory>

namespace imualign::cli {
namespace {

using namespace imualign::db;

void addDbOption(VerbParser &p)
{
    p.addValueOption(QStringLiteral("db"), QStringLiteral("The results database (default %1).").arg(defaultDatabasePath()),
                     QStringLiteral("file"));
}

// Read verbs never create a database: a mistyped path is an error, not an empty store.
std::unique_ptr<SqliteStore> openExisting(const VerbParser &p)
{
    const QString path = p.isSet(QStringLiteral("db")) ? p.text(QStringLiteral("db")) : defaultDatabasePath();
    if (!QFileInfo::exists(path))
        throw StoreError(QStringLiteral("database '%1' does not exist").arg(path));
    SqliteOptions options;
    options.path = path;
    options.read_only = true;
    return std::make_unique<SqliteStore>(options);
}

void addCentralOptions(VerbParser &p)
{
    p.addFlag(QStringLiteral("central"), QStringLiteral("Query the line's central database instead of --db."));
    addCentralConfigOption(p);
}

// The station's store, or the central one with --central.
std::unique_ptr<ResultsStore> openStore(const VerbParser &p, QString *where)
{
    if (p.isSet(QStringLiteral("central"))) {
        if (p.isSet(QStringLiteral("db")))
            throw UsageError(QStringLiteral("--central and --db contradict each other"));
        auto central = openCentral(p);
        *where = QStringLiteral("central ") + central->describe();
        return central;
    }
    auto local = openExisting(p);
    *where = local->path();
    return local;
}

QString timeText(const QDateTime &t) { return t.isValid() ? t.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss")) : QStringLiteral("-"); }

QDateTime parseDate(const VerbParser &p, const QString &name)
{
    const QString raw = p.text(name);
    QDateTime t = QDateTime::fromString(raw, Qt::ISODateWithMs);
    if (!t.isValid()) {
        const QDate d = QDate::fromString(raw, Qt::ISODate);
        if (d.isValid())
            t = QDateTime(d, QTime(0, 0), Qt::UTC);
    }
    if (!t.isValid())
        throw UsageError(QStringLiteral("--%1: '%2' is not a date (YYYY-MM-DD) or ISO 8601 time").arg(name, raw));
    return t.toUTC();
}

int runHistory(const QStringList &args)
{
    VerbParser p(QStringLiteral("db history"), QStringLiteral("Every run of a unit, oldest first. Exit code 1 when the serial has none."));
    p.addPositional(QStringLiteral("SERIAL"), QStringLiteral("The unit's serial number."));
    addDbOption(p);
    addCentralOptions(p);
    if (!p.parse(args))
        return kExitOk;
    const QString serial = p.positional(0);
    QString where;
    const auto store = openStore(p, &where);
    const auto rows = store->unitHistory(serial);
    if (p.json()) {
        QJsonArray runs;
        for (const HistoryRow &h : rows) {
            QJsonObject o{{"run_uuid", h.run_uuid}, {"station_id", h.station_id}, {"fixture_id", h.fixture_id},
                          {"slot", h.slot}, {"operator", h.operator_name}, {"profile", h.profile_name},
                          {"profile_version", h.profile_version},
                          {"started_utc", h.started_utc.toString(Qt::ISODateWithMs)},
                          {"ended_utc", h.ended_utc.isValid() ? QJsonValue(h.ended_utc.toString(Qt::ISODateWithMs)) : QJsonValue()},
                          {"status", toString(h.status)}, {"verdict", toString(h.verdict)},
                          {"interrupted", h.interrupted}, {"failure_reason", h.failure_reason}};
            if (h.chamber)  // a thermal run
                o["chamber"] = QJsonObject{{"chamber_time_s", h.chamber->chamber_time_s}, {"soak_time_s", h.chamber->soak_time_s},
                                           {"chamber_safe", h.chamber->chamber_safe}};
            runs.append(o);
        }
        printJson(QJsonObject{{"serial", serial}, {"runs", runs}});
    } else {
        QString out = QStringLiteral("Unit %1: %2 run(s)\n").arg(serial).arg(rows.size());
        if (!rows.empty())
            out += QStringLiteral("  %1 %2 %3 %4 %5 %6 %7\n")
                       .arg(QStringLiteral("started (UTC)"), -20).arg(QStringLiteral("run"), -37).arg(QStringLiteral("station"), -12)
                       .arg(QStringLiteral("slot"), 4).arg(QStringLiteral("status"), -8).arg(QStringLiteral("verdict"), -8)
                       .arg(QStringLiteral("profile"));
        for (const HistoryRow &h : rows)
            out += QStringLiteral("  %1 %2 %3 %4 %5 %6 %7%8%9\n")
                       .arg(timeText(h.started_utc), -20).arg(h.run_uuid, -37).arg(h.station_id, -12).arg(slotNumber(h.slot), 4)
                       .arg(toString(h.status), -8).arg(toString(h.verdict), -8)
                       .arg(h.profile_name + QLatin1Char(' ') + h.profile_version,
                            h.interrupted ? QStringLiteral("  (interrupted, not yet recovered)")
                            : h.failure_reason.isEmpty() ? QString() : QStringLiteral("  (%1)").arg(h.failure_reason),
                            h.chamber ? QStringLiteral("  [chamber %1 s, soaks %2 s, %3]")
                                            .arg(fixed(h.chamber->chamber_time_s, 1), fixed(h.chamber->soak_time_s, 1),
                                                 h.chamber->chamber_safe ? QStringLiteral("chamber left safe")
                                                                         : QStringLiteral("chamber safe state NOT confirmed"))
                                      : QString());
        printText(out);
    }
    return rows.empty() ? kExitNotMet : kExitOk;
}

int runExport(const QStringList &args)
{
    VerbParser p(QStringLiteral("db export"),
                 QStringLiteral("The latest passing alignment matrix of a unit, for the host or firmware.\n"
                                "Exit code 1 when the unit has no passing run."));
    p.addPositional(QStringLiteral("SERIAL"), QStringLiteral("The unit's serial number."));
    addDbOption(p);
    p.addValueOption(QStringLiteral("format"), QStringLiteral("json, csv or c-header (--json alone means json)."), QStringLiteral("format"));
    p.addValueOption(QStringLiteral("output"), QStringLiteral("Write to this file (atomically) instead of stdout."), QStringLiteral("file"));
    if (!p.parse(args))
        return kExitOk;
    if (p.json() && p.isSet(QStringLiteral("format")) && p.text(QStringLiteral("format")) != QLatin1String("json"))
        throw UsageError(QStringLiteral("--json and --format %1 contradict each other").arg(p.text(QStringLiteral("format"))));
    const QString format_text = p.json() && !p.isSet(QStringLiteral("format")) ? QStringLiteral("json") : p.text(QStringLiteral("format"));
    const auto format = exportFormatFromString(format_text);
    if (!format)
        throw UsageError(QStringLiteral("--format: '%1' is not json, csv or c-header").arg(format_text));
    const QString serial = p.positional(0);
    const auto store = openExisting(p);
    const auto alignment = store->latestPassingAlignment(serial);
    if (!alignment) {
        std::fprintf(stderr, "imualign db export: serial '%s' has no passing alignment in %s\n", qPrintable(serial),
                     qPrintable(store->path()));
        return kExitNotMet;
    }
    const QByteArray bytes = exportAlignment(*alignment, *format);
    if (p.isSet(QStringLiteral("output"))) {
        QSaveFile f(p.text(QStringLiteral("output")));
        if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit())
            throw UsageError(QStringLiteral("--output: cannot write '%1': %2").arg(f.fileName(), f.errorString()));
    } else {
        printText(QString::fromUtf8(bytes));
    }
    return kExitOk;
}

int runStats(const QStringList &args)
{
    VerbParser p(QStringLiteral("db stats"),
                 QStringLiteral("Yield per day, station and fixture slot; distributions of the misalignment angles\n"
                                "and scale errors of passing units (for SPC), and of the first-order temperature\n"
                                "coefficients of those with a temperature model; retest rate."));
    addDbOption(p);
    p.addValueOption(QStringLiteral("since"), QStringLiteral("From this UTC date or time (inclusive)."), QStringLiteral("date"));
    p.addValueOption(QStringLiteral("until"), QStringLiteral("Up to this UTC date or time (exclusive)."), QStringLiteral("date"));
    p.addValueOption(QStringLiteral("station"), QStringLiteral("Only this station."), QStringLiteral("id"));
    addCentralOptions(p);
    if (!p.parse(args))
        return kExitOk;
    StatsFilter f;
    if (p.isSet(QStringLiteral("since")))
        f.since_utc = parseDate(p, QStringLiteral("since"));
    if (p.isSet(QStringLiteral("until")))
        f.until_utc = parseDate(p, QStringLiteral("until"));
    if (p.isSet(QStringLiteral("station")))
        f.station_id = p.text(QStringLiteral("station"));
    QString where;
    const auto store = openStore(p, &where);
    const StatsReport r = store->stats(f);
    // The station's outbox: what the central database does not have yet.
    std::optional<OutboxBacklog> backlog;
    if (!p.isSet(QStringLiteral("central")))
        backlog = Outbox(where, /*read_only=*/true).backlog();
    const QDateTime now = QDateTime::currentDateTimeUtc();

    auto yieldJson = [](const std::vector<YieldRow> &rows) {
        QJsonArray a;
        for (const YieldRow &y : rows)
            a.append(QJsonObject{{"group", y.group}, {"tested", y.units_tested}, {"passed", y.units_passed}, {"yield", y.yield()}});
        return a;
    };
    auto distJson = [](const std::vector<Distribution> &list) {
        QJsonArray a;
        for (const Distribution &d : list)
            a.append(QJsonObject{{"quantity", d.quantity}, {"count", d.count}, {"mean", d.mean}, {"std_dev", d.std_dev},
                                 {"min", d.min}, {"max", d.max}});
        return a;
    };
    if (p.json()) {
        printJson(QJsonObject{{"yield_by_day", yieldJson(r.yield_by_day)},
                              {"yield_by_station", yieldJson(r.yield_by_station)},
                              {"yield_by_slot", yieldJson(r.yield_by_slot)},
                              {"distributions", distJson(r.distributions)},
                              {"thermal_distributions", distJson(r.thermal_distributions)},
                              {"serials_tested", r.serials_tested},
                              {"serials_retested", r.serials_retested},
                              {"retest_rate", r.retestRate()},
                              {"outbox", backlog ? QJsonValue(QJsonObject{
                                                       {"pending_runs", backlog->pending},
                                                       {"sent_runs", backlog->sent},
                                                       {"oldest_pending_utc", backlog->oldest_pending_utc.isValid()
                                                                                  ? QJsonValue(backlog->oldest_pending_utc.toString(Qt::ISODateWithMs))
                                                                                  : QJsonValue()},
                                                       {"oldest_pending_age_s", backlog->oldestAgeS(now)},
                                                       {"pending_events", backlog->pending_events},
                                                       {"failed_attempts", backlog->failed_attempts},
                                                       {"last_error", backlog->last_error}})
                                                 : QJsonValue()}});
        return kExitOk;
    }
    QString out;
    // A fixture slot's group is "FX-1/0" in the data (JSON), "FX-1 slot 1" for a person.
    auto groupText = [](const QString &group, bool by_slot) {
        const qsizetype cut = group.lastIndexOf(QLatin1Char('/'));
        bool ok = false;
        const int index = by_slot && cut >= 0 ? group.mid(cut + 1).toInt(&ok) : 0;
        return ok ? QStringLiteral("%1 slot %2").arg(group.left(cut)).arg(slotNumber(index)) : group;
    };
    auto yieldTable = [&](const QString &title, const std::vector<YieldRow> &rows, bool by_slot = false) {
        out += title + QLatin1Char('\n');
        for (const YieldRow &y : rows)
            out += QStringLiteral("  %1 %2 tested %3 passed %4 %\n")
                       .arg(groupText(y.group, by_slot), -20).arg(y.units_tested, 8).arg(y.units_passed, 8).arg(fixed(100 * y.yield(), 1), 6);
        if (rows.empty())
            out += QStringLiteral("  (no finished units)\n");
    };
    yieldTable(QStringLiteral("Yield by day"), r.yield_by_day);
    yieldTable(QStringLiteral("Yield by station"), r.yield_by_station);
    yieldTable(QStringLiteral("Yield by fixture slot"), r.yield_by_slot, true);
    auto distTable = [&](const std::vector<Distribution> &list) {
        for (const Distribution &d : list)
            out += QStringLiteral("  %1 n %2  mean %3  std %4  min %5  max %6\n")
                       .arg(d.quantity, -24).arg(d.count, 7).arg(d.mean, 11, 'g', 5).arg(d.std_dev, 11, 'g', 5)
                       .arg(d.min, 11, 'g', 5).arg(d.max, 11, 'g', 5);
    };
    out += QStringLiteral("Distributions over passing units\n");
    distTable(r.distributions);
    // Only when the period has a thermal unit: a rate-only line's report stays as it was.
    if (std::any_of(r.thermal_distributions.begin(), r.thermal_distributions.end(), [](const Distribution &d) { return d.count > 0; })) {
        out += QStringLiteral("Temperature coefficients over passing units with a model (d/dT at the model's reference temperature)\n");
        distTable(r.thermal_distributions);
    }
    out += QStringLiteral("Retest rate: %1 of %2 serials tested more than once (%3 %)\n")
               .arg(r.serials_retested).arg(r.serials_tested).arg(fixed(100 * r.retestRate(), 1));
    if (backlog) {
        out += QStringLiteral("Central outbox: %1 run(s) not yet sent").arg(backlog->pending);
        if (backlog->pending)
            out += QStringLiteral(", oldest queued %1 (%2 s ago)")
                       .arg(timeText(backlog->oldest_pending_utc)).arg(qint64(backlog->oldestAgeS(now)));
        out += QStringLiteral("; %1 sent; %2 event(s) pending\n").arg(backlog->sent).arg(backlog->pending_events);
        if (!backlog->last_error.isEmpty())
            out += QStringLiteral("  last failed send %1 (%2 failed attempt(s)): %3\n")
                       .arg(timeText(backlog->last_attempt_utc)).arg(backlog->failed_attempts).arg(backlog->last_error);
    } else {
        out += QStringLiteral("From %1\n").arg(where);
    }
    printText(out);
    return kExitOk;
}

int runCheck(const QStringList &args)
{
    VerbParser p(QStringLiteral("db check"),
                 QStringLiteral("Integrity check, immutability guards and the hash chain of finished runs.\n"
                                "Exit code 1 when a problem is found."));
    addDbOption(p);
    if (!p.parse(args))
        return kExitOk;
    const auto store = openExisting(p);
    const CheckReport c = store->check();
    if (p.json()) {
        printJson(QJsonObject{{"ok", c.ok()}, {"integrity_ok", c.integrity_ok}, {"integrity", c.integrity_message},
                              {"finished_runs", c.finished_runs}, {"chain_breaks", c.chain_breaks},
                              {"problems", QJsonArray::fromStringList(c.problems)}});
    } else {
        QString out = QStringLiteral("Database %1\n").arg(store->path());
        out += QStringLiteral("  integrity check: %1\n").arg(c.integrity_message);
        out += QStringLiteral("  finished runs: %1, hash chain breaks: %2\n").arg(c.finished_runs).arg(c.chain_breaks);
        for (const QString &problem : c.problems)
            out += QStringLiteral("  PROBLEM: %1\n").arg(problem);
        out += c.ok() ? QStringLiteral("  OK\n") : QStringLiteral("  FAILED\n");
        printText(out);
    }
    return c.ok() ? kExitOk : kExitNotMet;
}

}  // namespace

int dbCommand(const QStringList &args)
{
    static const QStringList kSub = {QStringLiteral("history"), QStringLiteral("export"), QStringLiteral("stats"),
                                     QStringLiteral("check"), QStringLiteral("sync"), QStringLiteral("user")};
    const QString sub = args.value(1);
    if (sub.isEmpty())
        throw UsageError(QStringLiteral("missing db command (history, export, stats, check, sync, user)"));
    if (sub == QLatin1String("--help") || sub == QLatin1String("-h")) {
        printText(QStringLiteral("Usage: imualign db <history|export|stats|check|sync|user> [options]   (imualign db <command> --help)\n"));
        return kExitOk;
    }
    if (!kSub.contains(sub))
        throw UsageError(QStringLiteral("unknown db command '%1' (history, export, stats, check, sync, user)").arg(sub));
    const QStringList rest = args.mid(1);  // rest[0] is the sub-verb
    if (sub == QLatin1String("history"))
        return runHistory(rest);
    if (sub == QLatin1String("export"))
        return runExport(rest);
    if (sub == QLatin1String("stats"))
        return runStats(rest);
    if (sub == QLatin1String("sync"))
        return runDbSync(rest);
    if (sub == QLatin1String("user"))
        return runDbUser(rest);
    return runCheck(rest);
}

}  // namespace imualign::cli
