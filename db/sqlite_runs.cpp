// Read side of the SQLite store: the list of runs for the GUI's history. The
// page is ordered by the runs_started index and the counts per run are
// correlated subqueries over run_units' primary key, so only the rows of the
// page are expanded; the total is one COUNT over the same WHERE.
#include "imualign/db/sqlite_store.h"

#include "sqlite_impl.h"

namespace imualign::db {

using detail::fromIsoUtc;
using detail::isoUtc;
using detail::run;

namespace {

// LIKE treats % and _ as wildcards: a serial may contain '_' and must match literally.
QString likeContains(const QString &text)
{
    QString escaped = text;
    escaped.replace(QLatin1Char('\\'), QStringLiteral("\\\\"));
    escaped.replace(QLatin1Char('%'), QStringLiteral("\\%"));
    escaped.replace(QLatin1Char('_'), QStringLiteral("\\_"));
    return QLatin1Char('%') + escaped + QLatin1Char('%');
}

struct Where {
    QString sql;
    QVariantList values;
};

Where whereOf(const RunFilter &f)
{
    Where w;
    QStringList terms;
    if (!f.serial_contains.isEmpty() || f.unit_verdict) {
        // A serial substring cannot use an index: one scan of run_units,
        // materialized once (IN), beats a LIKE per run (EXISTS). A verdict
        // alone is the other way round: its IN list is long and must be
        // sorted by start time, while EXISTS walks the runs_started index
        // (bench_db, 100k runs: ~115 ms and ~110 ms for a page with its count).
        QString unit = f.serial_contains.isEmpty()
                           ? QStringLiteral("EXISTS (SELECT 1 FROM run_units u WHERE u.run_id = r.id")
                           : QStringLiteral("r.id IN (SELECT u.run_id FROM run_units u WHERE 1");
        if (!f.serial_contains.isEmpty()) {
            unit += QStringLiteral(" AND u.serial LIKE ? ESCAPE '\\'");
            w.values << likeContains(f.serial_contains);
        }
        if (f.unit_verdict) {
            unit += QStringLiteral(" AND u.verdict = ?");
            w.values << toString(*f.unit_verdict);
        }
        terms << unit + QLatin1Char(')');
    }
    if (f.status) {
        terms << QStringLiteral("r.status = ?");
        w.values << toString(*f.status);
    }
    if (f.since_utc.isValid()) {
        terms << QStringLiteral("r.started_utc >= ?");
        w.values << isoUtc(f.since_utc);
    }
    if (f.until_utc.isValid()) {
        terms << QStringLiteral("r.started_utc < ?");
        w.values << isoUtc(f.until_utc);
    }
    if (!f.station_id.isEmpty()) {
        terms << QStringLiteral("r.station_id = ?");
        w.values << f.station_id;
    }
    if (!terms.isEmpty())
        w.sql = QStringLiteral(" WHERE ") + terms.join(QStringLiteral(" AND "));
    return w;
}

}  // namespace

RunPage SqliteStore::listRuns(const RunFilter &filter, int limit, int offset) const
{
    const QSqlDatabase &db = impl_->db;
    const QString what = QStringLiteral("list runs");
    const Where w = whereOf(filter);
    RunPage page;
    {
        QSqlQuery q = run(db, what, QStringLiteral("SELECT COUNT(*) FROM runs r") + w.sql, w.values);
        if (q.next())
            page.total = q.value(0).toLongLong();
    }
    QVariantList values = w.values;
    values << qMax(0, limit) << qMax(0, offset);
    QSqlQuery q = run(db, what,
                      QStringLiteral("SELECT r.uuid, r.station_id, r.fixture_id, r.operator, r.profile_name, r.profile_version, "
                                     "r.started_utc, r.ended_utc, r.status, "
                                     "(SELECT COUNT(*) FROM run_units u WHERE u.run_id = r.id), "
                                     "(SELECT COUNT(*) FROM run_units u WHERE u.run_id = r.id AND u.verdict = 'pass'), "
                                     "(SELECT COUNT(*) FROM run_units u WHERE u.run_id = r.id AND u.verdict = 'fail'), "
                                     "(SELECT COUNT(*) FROM run_units u WHERE u.run_id = r.id AND u.verdict = 'error'), "
                                     "(SELECT COUNT(*) FROM run_units u WHERE u.run_id = r.id AND u.verdict = 'pending'), "
                                     "(SELECT group_concat(serial, char(10)) FROM "
                                     "  (SELECT serial FROM run_units u WHERE u.run_id = r.id ORDER BY slot)), "
                                     "(SELECT group_concat(verdict, char(10)) FROM "
                                     "  (SELECT verdict FROM run_units u WHERE u.run_id = r.id ORDER BY slot)), "
                                     "r.sim_seed "
                                     "FROM runs r") +
                          w.sql + QStringLiteral(" ORDER BY r.started_utc DESC, r.id DESC LIMIT ? OFFSET ?"),
                      values);
    while (q.next()) {
        RunSummary s;
        s.run_uuid = q.value(0).toString();
        s.station_id = q.value(1).toString();
        s.fixture_id = q.value(2).toString();
        s.operator_name = q.value(3).toString();
        s.profile_name = q.value(4).toString();
        s.profile_version = q.value(5).toString();
        s.started_utc = fromIsoUtc(q.value(6).toString());
        if (!q.value(7).isNull())
            s.ended_utc = fromIsoUtc(q.value(7).toString());
        s.status = runStatusFromString(q.value(8).toString()).value_or(RunStatus::Error);
        s.units = q.value(9).toInt();
        s.passed = q.value(10).toInt();
        s.failed = q.value(11).toInt();
        s.errors = q.value(12).toInt();
        s.pending = q.value(13).toInt();
        const QString serials = q.value(14).toString();
        if (!serials.isEmpty())
            s.serials = serials.split(QLatin1Char('\n'));
        const QString verdicts = q.value(15).toString();
        for (const QString &v : verdicts.isEmpty() ? QStringList{} : verdicts.split(QLatin1Char('\n')))
            s.verdicts.push_back(verdictFromString(v).value_or(Verdict::Pending));
        if (!q.value(16).isNull())
            s.sim_seed = q.value(16).toLongLong();
        page.runs.push_back(std::move(s));
    }
    return page;
}

QStringList SqliteStore::stationIds() const
{
    QSqlQuery q = run(impl_->db, QStringLiteral("list stations"),
                      QStringLiteral("SELECT id FROM stations ORDER BY id"));
    QStringList ids;
    while (q.next())
        ids << q.value(0).toString();
    return ids;
}

}  // namespace imualign::db
