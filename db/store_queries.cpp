// Read side of the results store, shared by both backends: the SQL here runs
// unchanged on SQLite and PostgreSQL (same schema, portable expressions).
#include "store_queries.h"
#include "thermal_records.h"
#include "unit_checks.h"

#include <QSqlRecord>

#include <cmath>

namespace imualign::db::detail {

std::optional<ChamberTotals> chamberTotals(const QVariant &chamber_time_s, const QVariant &soak_time_s, const QVariant &chamber_safe)
{
    if (chamber_time_s.isNull() || soak_time_s.isNull() || chamber_safe.isNull())
        return std::nullopt;
    return ChamberTotals{chamber_time_s.toDouble(), soak_time_s.toDouble(), chamber_safe.toInt() != 0};
}

std::vector<HistoryRow> unitHistory(const QSqlDatabase &db, const QString &serial)
{
    QSqlQuery q = run(db, QStringLiteral("unit history of '%1'").arg(serial.left(80)),
                      QStringLiteral("SELECT r.uuid, r.station_id, r.fixture_id, u.slot, r.operator, r.profile_name, "
                                     "r.profile_version, r.started_utc, r.ended_utc, r.status, u.verdict, u.failure_reason, "
                                     "r.chamber_time_s, r.soak_time_s, r.chamber_safe "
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
        h.chamber = chamberTotals(q.value(12), q.value(13), q.value(14));
        rows.push_back(h);
    }
    return rows;
}

std::optional<UnitAlignment> latestPassingAlignment(const QSqlDatabase &db, const QString &serial, Dialect dialect)
{
    QSqlQuery q = run(db, QStringLiteral("latest alignment of '%1'").arg(serial.left(80)),
                      QStringLiteral("SELECT r.uuid, r.station_id, r.ended_utc, r.software_version, r.source_revision, "
                                     "r.profile_name, r.profile_version, r.limits_version, r.chain_hash, r.sim_seed, "
                                     "r.chamber_time_s, r.soak_time_s, r.chamber_safe, res.* "
                                     "FROM run_units u JOIN runs r ON r.id = u.run_id "
                                     "JOIN results res ON res.run_id = u.run_id AND res.slot = u.slot "
                                     "WHERE u.serial = ? AND u.verdict = 'pass' AND r.status <> 'running' "
                                     "ORDER BY %1 LIMIT 1")
                          .arg(dialect == Dialect::Sqlite ? QStringLiteral("r.chain_seq DESC")
                                                          : QStringLiteral("r.ended_utc DESC, r.uuid DESC")),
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
    if (!q.value(9).isNull())
        a.sim_seed = q.value(9).toLongLong();
    a.chamber = chamberTotals(q.value(10), q.value(11), q.value(12));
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
    const qint64 run_id = rec.value(QStringLiteral("run_id")).toLongLong();
    const int slot = rec.value(QStringLiteral("slot")).toInt();
    q.finish();
    a.checks = readUnitChecks(db, run_id, slot);
    a.thermal = readUnitThermal(db, run_id, slot);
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
    return parts.isEmpty() ? QStringLiteral("1 = 1") : parts.join(QStringLiteral(" AND "));
}

std::vector<YieldRow> yieldRows(QSqlQuery &q)
{
    std::vector<YieldRow> rows;
    while (q.next())
        rows.push_back({q.value(0).toString(), q.value(1).toLongLong(), q.value(2).toLongLong()});
    return rows;
}

}  // namespace

std::vector<YieldRow> yield(const QSqlDatabase &db, const StatsFilter &f, YieldGroup group)
{
    // From the daily aggregate.
    QVariantList binds;
    const QString where = periodClause(f, QStringLiteral("day"), QStringLiteral("station_id"), binds, true);
    const QString key = group == YieldGroup::Day       ? QStringLiteral("day")
                        : group == YieldGroup::Station ? QStringLiteral("station_id")
                                                       : QStringLiteral("fixture_id || '/' || slot");
    QSqlQuery q = run(db, QStringLiteral("yield"),
                      QStringLiteral("SELECT %1 AS g, SUM(tested), SUM(passed) FROM yield_daily WHERE %2 GROUP BY g ORDER BY g")
                          .arg(key, where),
                      binds);
    return yieldRows(q);
}

std::vector<Distribution> distributions(const QSqlDatabase &db, const StatsFilter &f)
{
    QVariantList binds;
    const QString where = periodClause(f, QStringLiteral("r.started_utc"), QStringLiteral("r.station_id"), binds);
    const QStringList quantities = {"phi_xy_deg", "phi_xz_deg", "phi_yx_deg", "phi_yz_deg", "phi_zx_deg",
                                    "phi_zy_deg", "scale_error_x_ppm", "scale_error_y_ppm", "scale_error_z_ppm"};
    QStringList cols;
    for (const QString &c : quantities)
        cols << QStringLiteral("COUNT(res.%1), AVG(res.%1), AVG(res.%1 * res.%1), MIN(res.%1), MAX(res.%1)").arg(c);
    QSqlQuery d = run(db, QStringLiteral("distributions"),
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

std::vector<Distribution> thermalDistributions(const QSqlDatabase &db, const StatsFilter &f)
{
    QVariantList binds;
    const QString where = periodClause(f, QStringLiteral("r.started_utc"), QStringLiteral("r.station_id"), binds);
    // d/dT at t_ref_c of each quantity: the x^1 coefficient over t_scale_c (NULL for order 0, not counted).
    const QString v = QStringLiteral("(f.coef_1 / m.t_scale_c)");
    QSqlQuery d = run(db, QStringLiteral("thermal distributions"),
                      QStringLiteral("SELECT f.quantity, COUNT(%1), AVG(%1), AVG(%1 * %1), MIN(%1), MAX(%1) FROM thermal_fits f "
                                     "JOIN thermal_models m ON m.run_id = f.run_id AND m.slot = f.slot "
                                     "JOIN run_units u ON u.run_id = f.run_id AND u.slot = f.slot JOIN runs r ON r.id = f.run_id "
                                     "WHERE u.verdict = 'pass' AND %2 GROUP BY f.quantity ORDER BY f.quantity")
                          .arg(v, where),
                      binds);
    std::array<Distribution, kThermalQuantities> by_q;
    while (d.next()) {
        const int q = d.value(0).toInt();
        if (q < 0 || q >= kThermalQuantities)
            continue;
        Distribution &dist = by_q[std::size_t(q)];
        dist.count = d.value(1).toLongLong();
        if (dist.count == 0)
            continue;
        dist.mean = d.value(2).toDouble();
        const double n = double(dist.count);
        dist.std_dev = dist.count > 1 ? std::sqrt(std::max(0.0, (d.value(3).toDouble() - dist.mean * dist.mean) * n / (n - 1))) : 0.0;
        dist.min = d.value(4).toDouble();
        dist.max = d.value(5).toDouble();
    }
    // Bias x, y, z, then the scale errors (the diagonal of M, ppm), then the six angles (off-diagonal, deg; small angles).
    static const char *kAxes = "xyz";
    std::vector<Distribution> out;
    auto add = [&](int q, const QString &name, double factor) {
        Distribution dist = by_q[std::size_t(q)];
        dist.quantity = name;
        dist.mean *= factor, dist.std_dev *= factor, dist.min *= factor, dist.max *= factor;
        out.push_back(dist);
    };
    for (int i = 0; i < 3; ++i)
        add(9 + i, QStringLiteral("bias_%1_dps_per_c").arg(QChar(kAxes[i])), 1.0);
    for (int i = 0; i < 3; ++i)
        add(4 * i, QStringLiteral("scale_error_%1_ppm_per_c").arg(QChar(kAxes[i])), 1e6);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (i != j)
                add(3 * i + j, QStringLiteral("phi_%1%2_deg_per_c").arg(QChar(kAxes[i])).arg(QChar(kAxes[j])), 180.0 / M_PI);
    return out;
}

std::pair<qint64, qint64> retests(const QSqlDatabase &db, const StatsFilter &f)
{
    QVariantList binds;
    const QString where = periodClause(f, QStringLiteral("r.started_utc"), QStringLiteral("r.station_id"), binds);
    QSqlQuery rt = run(db, QStringLiteral("retest rate"),
                       QStringLiteral("SELECT COUNT(*), COALESCE(SUM(CASE WHEN n > 1 THEN 1 ELSE 0 END), 0) FROM (SELECT u.serial, COUNT(*) AS n "
                                      "FROM run_units u JOIN runs r ON r.id = u.run_id WHERE r.status <> 'running' AND %1 "
                                      "GROUP BY u.serial) per_serial")
                           .arg(where),
                       binds);
    if (!rt.next())
        return {0, 0};
    return {rt.value(0).toLongLong(), rt.value(1).toLongLong()};
}

}  // namespace imualign::db::detail
