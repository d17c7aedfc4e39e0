// Read side of the SQLite store: history, latest matrix, statistics, the
// integrity and hash-chain check, and the helpers shared with the write side.
#include "imualign/db/sqlite_store.h"

#include "sqlite_impl.h"
#include "thermal_records.h"
#include "unit_checks.h"
#include "store_queries.h"

#include <QCryptographicHash>
#include <QSqlRecord>
#include <QTimeZone>

#include <cmath>

namespace imualign::db {
namespace detail {

QVariant bindable(const QVariant &v)
{
    if (v.metaType().id() == QMetaType::QString && v.toString().isNull())
        return QVariant(QStringLiteral(""));  // a null QString would bind as SQL NULL
    return v;
}

QSqlQuery run(const QSqlDatabase &db, const QString &what, const QString &sql, const QVariantList &values)
{
    QSqlQuery q(db);
    q.setForwardOnly(true);
    if (!q.prepare(sql))
        throw StoreError(QStringLiteral("%1 (%2): %3").arg(what, db.databaseName(), q.lastError().text()));
    for (const QVariant &v : values)
        q.addBindValue(bindable(v));
    if (!q.exec())
        throw StoreError(QStringLiteral("%1 (%2): %3").arg(what, db.databaseName(), q.lastError().text()));
    return q;
}

QString isoUtc(const QDateTime &t) { return t.toUTC().toString(Qt::ISODateWithMs); }

QDateTime fromIsoUtc(const QString &s)
{
    QDateTime t = QDateTime::fromString(s, Qt::ISODateWithMs);
    t = t.toUTC();
    return t;
}

namespace {

// name=<kind><len>:<text>; for every non-NULL column except the excluded ones.
// Length prefixes make the text unambiguous whatever the values contain;
// doubles are written with 17 significant digits (exact round trip).
void appendRecord(QString &out, const QSqlRecord &rec, const QStringList &exclude, const RunOverrides &overrides = {})
{
    for (int i = 0; i < rec.count(); ++i) {
        const QString name = rec.fieldName(i);
        if (exclude.contains(name))
            continue;
        const QVariant v = overrides.contains(name) ? bindable(overrides.value(name)) : rec.value(i);
        if (v.isNull())
            continue;
        QString text;
        char kind = 't';
        switch (v.metaType().id()) {
        case QMetaType::Double:
            text = QString::number(v.toDouble(), 'g', 17);
            kind = 'r';
            break;
        case QMetaType::LongLong:
        case QMetaType::Int:
        case QMetaType::ULongLong:
            text = QString::number(v.toLongLong());
            kind = 'i';
            break;
        default:
            text = v.toString();
            break;
        }
        out += name + QLatin1Char('=') + QLatin1Char(kind) + QString::number(text.size()) + QLatin1Char(':') + text +
               QLatin1Char(';');
    }
    out += QLatin1Char('\n');
}

void appendRows(QString &out, const QSqlDatabase &db, const QString &table, const QString &order, qint64 run_id)
{
    QSqlQuery q = run(db, QStringLiteral("hash run"),
                      QStringLiteral("SELECT * FROM %1 WHERE run_id = ? ORDER BY %2").arg(table, order), {run_id});
    out += table + QLatin1Char('\n');
    while (q.next())
        appendRecord(out, q.record(), {QStringLiteral("id"), QStringLiteral("run_id")});
}

}  // namespace

QString canonicalRunText(const QSqlDatabase &db, qint64 run_id, const RunOverrides &overrides,
                         const QStringList &extra_excluded)
{
    QString out;
    QSqlQuery r = run(db, QStringLiteral("hash run"), QStringLiteral("SELECT * FROM runs WHERE id = ?"), {run_id});
    if (!r.next())
        throw StoreError(QStringLiteral("hash run: no run with id %1").arg(run_id));
    out += QStringLiteral("imualign-run-v1\nruns\n");
    // Who wrote it and where it sits in the chain are not part of the result.
    appendRecord(out, r.record(),
                 QStringList{QStringLiteral("id"), QStringLiteral("writer_host"), QStringLiteral("writer_pid"),
                             QStringLiteral("writer_start_ticks"), QStringLiteral("chain_seq"), QStringLiteral("chain_hash")} +
                     extra_excluded,
                 overrides);
    appendRows(out, db, QStringLiteral("run_units"), QStringLiteral("slot"), run_id);
    appendRows(out, db, QStringLiteral("steps"), QStringLiteral("slot, seq"), run_id);
    appendRows(out, db, QStringLiteral("results"), QStringLiteral("slot"), run_id);
    appendRows(out, db, QStringLiteral("raw_data"), QStringLiteral("slot, path"), run_id);
    // Since schema 4; a run without checks (every older run) hashes as before.
    if (hasUnitChecks(db, run_id))
        appendRows(out, db, QStringLiteral("unit_checks"), QStringLiteral("slot, seq"), run_id);
    // Since schema 5; a run without thermal rows (every rate-only run) hashes as before.
    if (hasThermalRecords(db, run_id))
        for (const auto &[table, order] : thermalTables())
            appendRows(out, db, table, order, run_id);
    return out;
}

QString chainHash(const QString &previous_hash, const QString &canonical_text)
{
    QCryptographicHash h(QCryptographicHash::Sha256);
    h.addData(previous_hash.toUtf8());
    h.addData(canonical_text.toUtf8());
    return QString::fromLatin1(h.result().toHex());
}

}  // namespace detail

using detail::fromIsoUtc;
using detail::isoUtc;
using detail::run;

std::vector<HistoryRow> SqliteStore::unitHistory(const QString &serial) const
{
    std::vector<HistoryRow> rows = detail::unitHistory(impl_->db, serial);
    QStringList interrupted;
    for (const detail::InterruptedRun &r : detail::interruptedRuns(impl_->db))
        interrupted << r.uuid;
    for (HistoryRow &h : rows)
        h.interrupted = h.status == RunStatus::Running && interrupted.contains(h.run_uuid);
    return rows;
}

std::optional<UnitAlignment> SqliteStore::latestPassingAlignment(const QString &serial) const
{
    return detail::latestPassingAlignment(impl_->db, serial, detail::Dialect::Sqlite);
}

std::vector<YieldRow> SqliteStore::yield(const StatsFilter &f, YieldGroup group) const { return detail::yield(impl_->db, f, group); }

std::vector<Distribution> SqliteStore::distributions(const StatsFilter &f) const { return detail::distributions(impl_->db, f); }

std::vector<Distribution> SqliteStore::thermalDistributions(const StatsFilter &f) const
{
    return detail::thermalDistributions(impl_->db, f);
}

std::pair<qint64, qint64> SqliteStore::retests(const StatsFilter &f) const { return detail::retests(impl_->db, f); }

CheckReport SqliteStore::check() const
{
    const QSqlDatabase &db = impl_->db;
    const QString what = QStringLiteral("check");
    CheckReport c;
    QSqlQuery ic = run(db, what, QStringLiteral("PRAGMA integrity_check"));
    QStringList lines;
    while (ic.next())
        lines << ic.value(0).toString();
    c.integrity_ok = lines == QStringList{QStringLiteral("ok")};
    c.integrity_message = lines.mid(0, 5).join(QStringLiteral("; "));
    QSqlQuery fk = run(db, what, QStringLiteral("PRAGMA foreign_key_check"));
    while (fk.next())
        c.problems << QStringLiteral("foreign key violation in table %1 (rowid %2)").arg(fk.value(0).toString(), fk.value(1).toString());

    // The immutability triggers must all be there.
    static const QStringList kTriggers = {
        "runs_immutable_update", "runs_no_delete", "run_units_immutable_update", "run_units_no_delete",
        "run_units_insert_running", "steps_no_update", "steps_no_delete", "steps_insert_running", "results_no_update",
        "results_no_delete", "results_insert_running", "raw_data_no_update", "raw_data_no_delete", "events_no_update",
        "events_no_delete", "runs_enqueue_finished", "outbox_no_delete", "outbox_sent_final", "unit_checks_no_update",
        "unit_checks_no_delete", "unit_checks_insert_running", "thermal_steps_no_update", "thermal_steps_no_delete",
        "thermal_steps_insert_running", "thermal_points_no_update", "thermal_points_no_delete", "thermal_points_insert_running",
        "thermal_models_no_update", "thermal_models_no_delete", "thermal_models_insert_running", "thermal_fits_no_update",
        "thermal_fits_no_delete", "thermal_fits_insert_running"};
    QSqlQuery tr = run(db, what, QStringLiteral("SELECT name FROM sqlite_master WHERE type = 'trigger'"));
    QStringList present;
    while (tr.next())
        present << tr.value(0).toString();
    for (const QString &t : kTriggers)
        if (!present.contains(t))
            c.problems << QStringLiteral("trigger %1 is missing: the immutability guard was removed").arg(t);

    // A run whose writer is gone is not finished, nor running: say so until a writer recovers it.
    for (const detail::InterruptedRun &r : detail::interruptedRuns(db))
        c.problems << QStringLiteral("run %1: interrupted, not yet recovered (its station process, pid %2, is gone); "
                                     "the next run on this station marks it aborted and links its recordings")
                          .arg(r.uuid)
                          .arg(r.pid);

    // The hash chain, in finishing order.
    QSqlQuery runs = run(db, what,
                         QStringLiteral("SELECT id, uuid, chain_seq, chain_hash, status FROM runs WHERE status <> 'running' "
                                        "ORDER BY chain_seq IS NULL, chain_seq, id"));
    QString previous = detail::kChainGenesis;
    qint64 expected_seq = 1;
    struct Row {
        qint64 id;
        QString uuid;
        QVariant seq;
        QString hash;
    };
    std::vector<Row> rows;
    while (runs.next())
        rows.push_back({runs.value(0).toLongLong(), runs.value(1).toString(), runs.value(2), runs.value(3).toString()});
    runs.finish();
    for (const Row &r : rows) {
        ++c.finished_runs;
        if (r.seq.isNull() || r.seq.toLongLong() != expected_seq) {
            ++c.chain_breaks;
            c.problems << QStringLiteral("run %1: chain position %2, expected %3 (a run was removed or reordered)")
                              .arg(r.uuid, r.seq.isNull() ? QStringLiteral("none") : r.seq.toString())
                              .arg(expected_seq);
        }
        const QString recomputed = detail::chainHash(previous, detail::canonicalRunText(db, r.id));
        if (recomputed != r.hash) {
            ++c.chain_breaks;
            c.problems << QStringLiteral("run %1 (chain %2): stored hash %3 does not match its content (%4): "
                                         "the run or an earlier one was edited")
                              .arg(r.uuid, r.seq.toString(), r.hash.left(16), recomputed.left(16));
        }
        previous = r.hash;  // continue from the stored link so one edit is reported once
        expected_seq = (r.seq.isNull() ? expected_seq : r.seq.toLongLong()) + 1;
    }

    // Every finished run is in the outbox (queued by trigger when it finished).
    QSqlQuery unq = run(db, what,
                        QStringLiteral("SELECT COUNT(*) FROM runs r LEFT JOIN outbox o ON o.run_id = r.id "
                                       "WHERE r.status <> 'running' AND o.run_id IS NULL"));
    if (unq.next() && unq.value(0).toLongLong() > 0)
        c.problems << QStringLiteral("%1 finished run(s) missing from the outbox: they would never reach the central database")
                          .arg(unq.value(0).toLongLong());
    unq.finish();

    // The daily yield aggregate must agree with the verdicts it summarises.
    QSqlQuery ya = run(db, what,
                       QStringLiteral("SELECT COUNT(*) FROM (SELECT substr(r.started_utc, 1, 10) AS day, r.station_id, "
                                      "r.fixture_id, u.slot, COUNT(*) AS tested, SUM(u.verdict = 'pass') AS passed "
                                      "FROM run_units u JOIN runs r ON r.id = u.run_id WHERE r.status <> 'running' AND "
                                      "u.verdict <> 'pending' GROUP BY 1, 2, 3, 4) t FULL OUTER JOIN yield_daily y "
                                      "ON y.day = t.day AND y.station_id = t.station_id AND y.fixture_id = t.fixture_id "
                                      "AND y.slot = t.slot WHERE y.tested IS NOT t.tested OR y.passed IS NOT t.passed"));
    if (ya.next() && ya.value(0).toLongLong() > 0)
        c.problems << QStringLiteral("the daily yield table disagrees with the run verdicts in %1 group(s)")
                          .arg(ya.value(0).toLongLong());
    if (c.problems.size() > 50) {
        const qsizetype more = c.problems.size() - 50;
        c.problems = c.problems.mid(0, 50);
        c.problems << QStringLiteral("... and %1 more").arg(more);
    }
    return c;
}

}  // namespace imualign::db
