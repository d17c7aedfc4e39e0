// Read side of the SQLite store: history, latest matrix, statistics, the
// integrity and hash-chain check, and the helpers shared with the write side.
#include "imualign/db/sqlite_store.h"

#include "sqlite_impl.h"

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

QString canonicalRunText(const QSqlDatabase &db, qint64 run_id, const RunOverrides &overrides)
{
    QString out;
    QSqlQuery r = run(db, QStringLiteral("hash run"), QStringLiteral("SELECT * FROM runs WHERE id = ?"), {run_id});
    if (!r.next())
        throw StoreError(QStringLiteral("hash run: no run with id %1").arg(run_id));
    out += QStringLiteral("imualign-run-v1\nruns\n");
    // Who wrote it and where it sits in the chain are not part of the result.
    appendRecord(out, r.record(),
                 {QStringLiteral("id"), QStringLiteral("writer_host"), QStringLiteral("writer_pid"),
                  QStringLiteral("writer_start_ticks"), QStringLiteral("chain_seq"), QStringLiteral("chain_hash")},
                 overrides);
    appendRows(out, db, QStringLiteral("run_units"), QStringLiteral("slot"), run_id);
    appendRows(out, db, QStringLiteral("steps"), QStringLiteral("slot, seq"), run_id);
    appendRows(out, db, QStringLiteral("results"), QStringLiteral("slot"), run_id);
    appendRows(out, db, QStringLiteral("raw_data"), QStringLiteral("slot, path"), run_id);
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
    QSqlQuery q = run(impl_->db, QStringLiteral("unit history of '%1'").arg(serial.left(80)),
                      QStringLiteral("SELECT r.uuid, r.station_id, r.fixture_id, u.slot, r.operator, r.profile_name, "
                                     "r.profile_version, r.started_utc, r.ended_utc, r.status, u.verdict, u.failure_reason "
                                     "FROM run_units u JOIN runs r ON r.id = u.run_id WHERE u.serial = ? "
                                     "ORDER BY r.started_utc, r.id"),
                      {serial});
    std::vector<HistoryRow> rows;
    while (q.next()) {
        HistoryRow h;
        h.run_uuid = q.value(0).toString();
        h.station_id = q.value(1).toString();
        h.fixture_id = q.value(2).toString();
        h.slot = q.value(3).toInt();
        h.operator_name = q.value(4).toString();
        h.profile_name = q.value(5).toString();
        h.profile_version = q.value(6).toString();
        h.started_utc = fromIsoUtc(q.value(7).toString());
        if (!q.value(8).isNull())
            h.ended_utc = fromIsoUtc(q.value(8).toString());
        h.status = runStatusFromString(q.value(9).toString()).value_or(RunStatus::Error);
        h.verdict = verdictFromString(q.value(10).toString()).value_or(Verdict::Error);
        h.failure_reason = q.value(11).toString();
        rows.push_back(h);
    }
    return rows;
}

std::optional<UnitAlignment> SqliteStore::latestPassingAlignment(const QString &serial) const
{
    QSqlQuery q = run(impl_->db, QStringLiteral("latest alignment of '%1'").arg(serial.left(80)),
                      QStringLiteral("SELECT r.uuid, r.station_id, r.ended_utc, r.software_version, r.source_revision, "
                                     "r.profile_name, r.profile_version, r.limits_version, r.chain_hash, res.* "
                                     "FROM run_units u JOIN runs r ON r.id = u.run_id "
                                     "JOIN results res ON res.run_id = u.run_id AND res.slot = u.slot "
                                     "WHERE u.serial = ? AND u.verdict = 'pass' AND r.status <> 'running' "
                                     "ORDER BY r.chain_seq DESC LIMIT 1"),
                      {serial});
    if (!q.next())
        return std::nullopt;
    UnitAlignment a;
    a.serial = serial;
    a.run_uuid = q.value(0).toString();
    a.station_id = q.value(1).toString();
    a.ended_utc = fromIsoUtc(q.value(2).toString());
    a.software_version = q.value(3).toString();
    a.source_revision = q.value(4).toString();
    a.profile_name = q.value(5).toString();
    a.profile_version = q.value(6).toString();
    a.limits_version = q.value(7).toString();
    a.chain_hash = q.value(8).toString();
    const QSqlRecord rec = q.record();
    auto val = [&](const QString &name) { return rec.value(name).toDouble(); };
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const QString ij = QString::number(i + 1) + QString::number(j + 1);
            a.M(i, j) = val(QStringLiteral("m") + ij);
            a.M_inv(i, j) = val(QStringLiteral("minv") + ij);
            a.M_u(i, j) = val(QStringLiteral("m_u") + ij);
        }
    const char *axes = "xyz";
    for (int i = 0; i < 3; ++i) {
        a.bias_dps[i] = val(QStringLiteral("bias_%1_dps").arg(QChar(axes[i])));
        a.scale_error_ppm[i] = val(QStringLiteral("scale_error_%1_ppm").arg(QChar(axes[i])));
        for (int j = 0; j < 3; ++j)
            if (i != j)
                a.phi_deg(i, j) = val(QStringLiteral("phi_%1%2_deg").arg(QChar(axes[i])).arg(QChar(axes[j])));
    }
    return a;
}

namespace {

// WHERE clause for a period and station; `whole_days` compares YYYY-MM-DD
// dates (the daily aggregate) instead of ISO times.
QString periodClause(const StatsFilter &f, const QString &time_column, const QString &station_column, QVariantList &binds,
                     bool whole_days = false)
{
    auto bound = [whole_days](const QDateTime &t) {
        return whole_days ? t.toUTC().date().toString(Qt::ISODate) : isoUtc(t);
    };
    QStringList parts;
    if (f.since_utc.isValid()) {
        parts << time_column + QStringLiteral(" >= ?");
        binds << bound(f.since_utc);
    }
    if (f.until_utc.isValid()) {
        parts << time_column + QStringLiteral(" < ?");
        binds << bound(f.until_utc);
    }
    if (!f.station_id.isEmpty()) {
        parts << station_column + QStringLiteral(" = ?");
        binds << f.station_id;
    }
    return parts.isEmpty() ? QStringLiteral("1") : parts.join(QStringLiteral(" AND "));
}

std::vector<YieldRow> yieldRows(QSqlQuery &q)
{
    std::vector<YieldRow> rows;
    while (q.next())
        rows.push_back({q.value(0).toString(), q.value(1).toLongLong(), q.value(2).toLongLong()});
    return rows;
}

}  // namespace

std::vector<YieldRow> SqliteStore::yield(const StatsFilter &f, YieldGroup group) const
{
    // From the daily aggregate.
    QVariantList binds;
    const QString where = periodClause(f, QStringLiteral("day"), QStringLiteral("station_id"), binds, true);
    const QString key = group == YieldGroup::Day       ? QStringLiteral("day")
                        : group == YieldGroup::Station ? QStringLiteral("station_id")
                                                       : QStringLiteral("fixture_id || '/' || slot");
    QSqlQuery q = run(impl_->db, QStringLiteral("yield"),
                      QStringLiteral("SELECT %1 AS g, SUM(tested), SUM(passed) FROM yield_daily WHERE %2 GROUP BY g ORDER BY g")
                          .arg(key, where),
                      binds);
    return yieldRows(q);
}

std::vector<Distribution> SqliteStore::distributions(const StatsFilter &f) const
{
    QVariantList binds;
    const QString where = periodClause(f, QStringLiteral("r.started_utc"), QStringLiteral("r.station_id"), binds);
    const QStringList quantities = {"phi_xy_deg", "phi_xz_deg", "phi_yx_deg", "phi_yz_deg", "phi_zx_deg",
                                    "phi_zy_deg", "scale_error_x_ppm", "scale_error_y_ppm", "scale_error_z_ppm"};
    QStringList cols;
    for (const QString &c : quantities)
        cols << QStringLiteral("COUNT(res.%1), AVG(res.%1), AVG(res.%1 * res.%1), MIN(res.%1), MAX(res.%1)").arg(c);
    QSqlQuery d = run(impl_->db, QStringLiteral("distributions"),
                      QStringLiteral("SELECT %1 FROM results res JOIN run_units u ON u.run_id = res.run_id AND "
                                     "u.slot = res.slot JOIN runs r ON r.id = res.run_id WHERE u.verdict = 'pass' AND %2")
                          .arg(cols.join(QStringLiteral(", ")), where),
                      binds);
    std::vector<Distribution> out;
    if (!d.next())
        return out;
    for (int k = 0; k < quantities.size(); ++k) {
        Distribution dist;
        dist.quantity = quantities[k];
        dist.count = d.value(5 * k).toLongLong();
        if (dist.count > 0) {
            dist.mean = d.value(5 * k + 1).toDouble();
            const double mean_sq = d.value(5 * k + 2).toDouble();
            const double n = double(dist.count);
            dist.std_dev = dist.count > 1 ? std::sqrt(std::max(0.0, (mean_sq - dist.mean * dist.mean) * n / (n - 1))) : 0.0;
            dist.min = d.value(5 * k + 3).toDouble();
            dist.max = d.value(5 * k + 4).toDouble();
        }
        out.push_back(dist);
    }
    return out;
}

std::pair<qint64, qint64> SqliteStore::retests(const StatsFilter &f) const
{
    QVariantList binds;
    const QString where = periodClause(f, QStringLiteral("r.started_utc"), QStringLiteral("r.station_id"), binds);
    QSqlQuery rt = run(impl_->db, QStringLiteral("retest rate"),
                       QStringLiteral("SELECT COUNT(*), COALESCE(SUM(n > 1), 0) FROM (SELECT u.serial, COUNT(*) AS n "
                                      "FROM run_units u JOIN runs r ON r.id = u.run_id WHERE r.status <> 'running' AND %1 "
                                      "GROUP BY u.serial)")
                           .arg(where),
                       binds);
    if (!rt.next())
        return {0, 0};
    return {rt.value(0).toLongLong(), rt.value(1).toLongLong()};
}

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
        "events_no_delete"};
    QSqlQuery tr = run(db, what, QStringLiteral("SELECT name FROM sqlite_master WHERE type = 'trigger'"));
    QStringList present;
    while (tr.next())
        present << tr.value(0).toString();
    for (const QString &t : kTriggers)
        if (!present.contains(t))
            c.problems << QStringLiteral("trigger %1 is missing: the immutability guard was removed").arg(t);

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
