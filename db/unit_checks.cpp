#include "unit_checks.h"

#include "imualign/db/sqlite_store.h"
#include "sqlite_impl.h"

#include <QJsonObject>
#include <QRegularExpression>

#include <cmath>

namespace imualign::db::detail {
namespace {

QVariant realOrNull(double v) { return std::isfinite(v) ? QVariant(v) : QVariant(QMetaType(QMetaType::Double)); }

double realOrNan(const QVariant &v) { return v.isNull() ? std::nan("") : v.toDouble(); }

}  // namespace

void insertUnitChecks(QSqlDatabase &db, qint64 run_id, const UnitResult &u, const QString &what)
{
    // Ids become CSV column names and JSON keys: lower-case words only.
    static const QRegularExpression kId(QStringLiteral("^[a-z][a-z0-9_]{0,63}$"));
    for (std::size_t k = 0; k < u.checks.size(); ++k) {
        const LimitCheckRecord &c = u.checks[k];
        if (!kId.match(c.id).hasMatch() || c.unit.size() > 32)
            throw StoreError(QStringLiteral("%1: slot %2 check '%3' needs an id of lower-case letters, digits and _ "
                                            "and a unit of at most 32 characters")
                                 .arg(what).arg(u.slot).arg(c.id.left(80)));
        run(db, what,
            QStringLiteral("INSERT INTO unit_checks (run_id, slot, seq, check_id, value, u, limit_value, unit, passed) "
                           "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)"),
            {run_id, u.slot, qint64(k), c.id, realOrNull(c.value), realOrNull(c.u), realOrNull(c.limit), c.unit,
             c.passed ? 1 : 0});
    }
}

std::vector<LimitCheckRecord> readUnitChecks(const QSqlDatabase &db, qint64 run_id, int slot)
{
    QSqlQuery q = run(db, QStringLiteral("limit checks of run %1 slot %2").arg(run_id).arg(slot),
                      QStringLiteral("SELECT check_id, value, u, limit_value, unit, passed FROM unit_checks "
                                     "WHERE run_id = ? AND slot = ? ORDER BY seq"),
                      {run_id, slot});
    std::vector<LimitCheckRecord> checks;
    while (q.next())
        checks.push_back(LimitCheckRecord{q.value(0).toString(), realOrNan(q.value(1)), realOrNan(q.value(2)),
                                          realOrNan(q.value(3)), q.value(4).toString(), q.value(5).toInt() == 1});
    return checks;
}

bool hasUnitChecks(const QSqlDatabase &db, qint64 run_id)
{
    QSqlQuery q = run(db, QStringLiteral("hash run"), QStringLiteral("SELECT 1 FROM unit_checks WHERE run_id = ? LIMIT 1"), {run_id});
    return q.next();
}

QJsonArray checksJson(const std::vector<LimitCheckRecord> &checks)
{
    auto number = [](double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null); };
    QJsonArray a;
    for (const LimitCheckRecord &c : checks)
        a.append(QJsonObject{{"id", c.id}, {"value", number(c.value)}, {"u", number(c.u)}, {"limit", number(c.limit)},
                             {"unit", c.unit}, {"passed", c.passed}});
    return a;
}

void appendChecksCsv(const std::vector<LimitCheckRecord> &checks, QStringList &header, QStringList &row)
{
    auto number = [](double v) { return std::isfinite(v) ? QString::number(v, 'g', 17) : QString(); };
    for (const LimitCheckRecord &c : checks) {
        header << c.id << c.id + QStringLiteral("_u") << c.id + QStringLiteral("_limit") << c.id + QStringLiteral("_passed");
        row << number(c.value) << number(c.u) << number(c.limit) << (c.passed ? QStringLiteral("1") : QStringLiteral("0"));
    }
}

}  // namespace imualign::db::detail
