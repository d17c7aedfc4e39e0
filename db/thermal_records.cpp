// The thermal run's records in the store (schema 5 / central 3): checked,
// written with the run's finish, read back by both backends.
#include "thermal_records.h"

#include "imualign/db/sqlite_store.h"
#include "sqlite_impl.h"

#include "imualign/core/numbering.h"

#include <QSqlRecord>

#include <cmath>
#include <set>

namespace imualign::db::detail {
namespace {

constexpr int kMaxProblemChars = 65536;
const char *kAxes = "xyz";

QVariant nullReal() { return QVariant(QMetaType(QMetaType::Double)); }
QVariant nullInt() { return QVariant(QMetaType(QMetaType::Int)); }
QVariant flag(bool b) { return b ? 1 : 0; }

// Column names of one point's M, M sigma, bias and bias sigma, in table order.
QStringList pointValueColumns()
{
    QStringList c;
    for (const char *prefix : {"m", "m_sigma"})
        for (int i = 1; i <= 3; ++i)
            for (int j = 1; j <= 3; ++j)
                c << QStringLiteral("%1%2%3").arg(QLatin1String(prefix)).arg(i).arg(j);
    for (const char *prefix : {"bias", "bias_sigma"})
        for (int i = 0; i < 3; ++i)
            c << QStringLiteral("%1_%2_dps").arg(QLatin1String(prefix)).arg(QChar(kAxes[i]));
    return c;
}

QString covColumn(int i, int j) { return QStringLiteral("cov_%1%2").arg(i).arg(j); }

void insertRow(QSqlDatabase &db, const QString &what, const QString &table, const QStringList &columns, const QVariantList &values)
{
    run(db, what,
        QStringLiteral("INSERT INTO %1 (%2) VALUES (%3)")
            .arg(table, columns.join(QStringLiteral(", ")), QStringList(columns.size(), QStringLiteral("?")).join(QStringLiteral(", "))),
        values);
}

[[noreturn]] void refuse(const QString &what, const QString &where, const QString &why)
{
    throw StoreError(QStringLiteral("%1: %2: %3").arg(what, where, why));
}

void finite(const QString &what, const QString &where, const QString &field, double v)
{
    if (!std::isfinite(v))
        refuse(what, where, QStringLiteral("%1 is not finite").arg(field));
}

void checkPoint(const UnitThermalPoint &p, const QString &what, const QString &where)
{
    if (p.problem.size() > std::size_t(kMaxProblemChars))
        refuse(what, where, QStringLiteral("problem text is longer than %1 characters").arg(kMaxProblemChars));
    finite(what, where, QStringLiteral("temperature_c"), p.point.temperature_c);
    finite(what, where, QStringLiteral("chamber_c"), p.chamber_c);
    if (!p.has_estimate)
        return;
    for (int q = 0; q < kThermalQuantities; ++q) {
        finite(what, where, thermalQuantityName(q), thermalValue(p.point, q));
        finite(what, where, QStringLiteral("sigma of ") + thermalQuantityName(q), thermalSigma(p.point, q));
    }
}

void checkModel(const ThermalModel &m, const QString &what, const QString &where)
{
    if (m.order < 0 || m.order > kMaxThermalOrder)
        refuse(what, where, QStringLiteral("model order %1 is outside 0..3").arg(m.order));
    for (const auto &[name, v] : {std::pair{"t_ref_c", m.t_ref_c}, std::pair{"t_scale_c", m.t_scale_c}, std::pair{"t_min_c", m.t_min_c}, std::pair{"t_max_c", m.t_max_c}})
        finite(what, where, QLatin1String(name), v);
    if (!(m.t_scale_c > 0))
        refuse(what, where, QStringLiteral("t_scale_c %1 is not > 0").arg(m.t_scale_c));
    const int k = m.order + 1;
    for (int q = 0; q < kThermalQuantities; ++q) {
        const QuantityFit &f = m.fits[std::size_t(q)];
        const QString name = thermalQuantityName(q);
        if (f.coef.size() != k || f.cov.rows() != k || f.cov.cols() != k)
            refuse(what, where, QStringLiteral("%1 has %2 coefficients and a %3x%4 covariance; order %5 needs %6")
                                    .arg(name).arg(f.coef.size()).arg(f.cov.rows()).arg(f.cov.cols()).arg(m.order).arg(k));
        if (!f.coef.allFinite() || !f.cov.allFinite() || !std::isfinite(f.chi2))
            refuse(what, where, QStringLiteral("%1 has a coefficient, covariance or chi2 that is not finite").arg(name));
    }
}

void checkUnit(const UnitThermal &t, const std::set<int> &steps, const QString &what, const QString &unit)
{
    std::set<int> seen;
    for (const UnitThermalPoint &p : t.points) {
        const QString where = QStringLiteral("%1 set point %2").arg(unit).arg(p.step);
        if (!steps.count(p.step))
            refuse(what, where, QStringLiteral("the run has no such set point (%1 stored)").arg(steps.size()));
        if (!seen.insert(p.step).second)
            refuse(what, where, QStringLiteral("given twice"));
        checkPoint(p, what, where);
    }
    if (t.model_problem.size() > std::size_t(kMaxProblemChars))
        refuse(what, unit, QStringLiteral("model problem text is longer than %1 characters").arg(kMaxProblemChars));
    if (t.model)
        checkModel(*t.model, what, unit + QStringLiteral(" model"));
    if (t.held_out && !t.model)
        refuse(what, unit, QStringLiteral("a held-out check without a model"));
    if (t.held_out) {
        finite(what, unit, QStringLiteral("held-out temperature_c"), t.held_out->temperature_c);
        finite(what, unit, QStringLiteral("held-out max_abs_normalized"), t.held_out->max_abs_normalized);
        for (int q = 0; q < kThermalQuantities; ++q) {
            finite(what, unit, QStringLiteral("held-out difference of ") + thermalQuantityName(q), t.held_out->difference[std::size_t(q)]);
            finite(what, unit, QStringLiteral("held-out sigma of ") + thermalQuantityName(q), t.held_out->sigma[std::size_t(q)]);
        }
    }
    for (const auto &[name, v] : {std::pair{"held_out_residual_deg", &t.held_out_residual_deg}, std::pair{"held_out_residual_u_deg", &t.held_out_residual_u_deg}})
        if (*v)
            finite(what, unit, QLatin1String(name), **v);
}

QVariant optionalReal(const std::optional<double> &v) { return v ? QVariant(*v) : nullReal(); }

void insertPoint(QSqlDatabase &db, qint64 run_id, int slot, const UnitThermalPoint &p, const QString &what)
{
    QStringList cols = {"run_id", "slot", "step_index", "held_out", "has_estimate", "problem", "temperature_c", "chamber_c", "sensor_flagged"};
    QVariantList v = {run_id, slot, p.step, flag(p.held_out), flag(p.has_estimate), QString::fromStdString(p.problem),
                      p.point.temperature_c, p.chamber_c, flag(p.sensor_flagged)};
    cols << pointValueColumns();
    // Table order: M, M sigma (quantities 0..8), then bias, bias sigma (9..11).
    for (const auto &[first, last] : {std::pair{0, 9}, std::pair{9, 12}})
        for (const bool sigma : {false, true})
            for (int q = first; q < last; ++q)
                v << (!p.has_estimate ? nullReal()
                                      : QVariant(sigma ? thermalSigma(p.point, q) : thermalValue(p.point, q)));
    insertRow(db, what, QStringLiteral("thermal_points"), cols, v);
}

void insertModel(QSqlDatabase &db, qint64 run_id, int slot, const UnitThermal &t, const QString &what)
{
    const ThermalModel *m = t.model ? &*t.model : nullptr;
    const HeldOutCheck *h = t.held_out ? &*t.held_out : nullptr;
    insertRow(db, what, QStringLiteral("thermal_models"),
              {"run_id", "slot", "model_order", "t_ref_c", "t_scale_c", "t_min_c", "t_max_c", "model_problem",
               "held_out_temperature_c", "held_out_max_abs_normalized", "held_out_extrapolated", "held_out_residual_deg",
               "held_out_residual_u_deg"},
              {run_id, slot, m ? QVariant(m->order) : nullInt(), m ? QVariant(m->t_ref_c) : nullReal(),
               m ? QVariant(m->t_scale_c) : nullReal(), m ? QVariant(m->t_min_c) : nullReal(), m ? QVariant(m->t_max_c) : nullReal(),
               QString::fromStdString(t.model_problem), h ? QVariant(h->temperature_c) : nullReal(),
               h ? QVariant(h->max_abs_normalized) : nullReal(), h ? QVariant(flag(h->extrapolated)) : nullInt(),
               optionalReal(t.held_out_residual_deg), optionalReal(t.held_out_residual_u_deg)});
    if (!m)
        return;
    for (int q = 0; q < kThermalQuantities; ++q) {
        const QuantityFit &f = m->fits[std::size_t(q)];
        QStringList cols = {"run_id", "slot", "quantity", "chi2", "dof", "held_out_difference", "held_out_sigma"};
        QVariantList v = {run_id, slot, q, f.chi2, f.dof, h ? QVariant(h->difference[std::size_t(q)]) : nullReal(),
                          h ? QVariant(h->sigma[std::size_t(q)]) : nullReal()};
        for (int i = 0; i <= m->order; ++i) {
            cols << QStringLiteral("coef_%1").arg(i);
            v << f.coef(i);
            for (int j = 0; j <= m->order; ++j) {
                cols << covColumn(i, j);
                v << f.cov(i, j);
            }
        }
        insertRow(db, what, QStringLiteral("thermal_fits"), cols, v);
    }
}

double real(const QSqlRecord &r, const QString &name) { return r.value(name).toDouble(); }

UnitThermalPoint readPoint(const QSqlRecord &r)
{
    UnitThermalPoint p;
    p.step = r.value(QStringLiteral("step_index")).toInt();
    p.held_out = r.value(QStringLiteral("held_out")).toInt() == 1;
    p.has_estimate = r.value(QStringLiteral("has_estimate")).toInt() == 1;
    p.problem = r.value(QStringLiteral("problem")).toString().toStdString();
    p.point.temperature_c = real(r, QStringLiteral("temperature_c"));
    p.chamber_c = real(r, QStringLiteral("chamber_c"));
    p.sensor_flagged = r.value(QStringLiteral("sensor_flagged")).toInt() == 1;
    if (!p.has_estimate)
        return p;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            p.point.M(i, j) = real(r, QStringLiteral("m%1%2").arg(i + 1).arg(j + 1));
            p.point.M_sigma(i, j) = real(r, QStringLiteral("m_sigma%1%2").arg(i + 1).arg(j + 1));
        }
        p.point.bias_dps(i) = real(r, QStringLiteral("bias_%1_dps").arg(QChar(kAxes[i])));
        p.point.bias_sigma_dps(i) = real(r, QStringLiteral("bias_sigma_%1_dps").arg(QChar(kAxes[i])));
    }
    return p;
}

void readFits(const QSqlDatabase &db, qint64 run_id, int slot, UnitThermal &t)
{
    QSqlQuery q = run(db, QStringLiteral("thermal coefficients of run %1 slot %2").arg(run_id).arg(slot),
                      QStringLiteral("SELECT * FROM thermal_fits WHERE run_id = ? AND slot = ? ORDER BY quantity"), {run_id, slot});
    ThermalModel &m = *t.model;
    const int k = m.order + 1;
    std::array<double, kThermalQuantities> diff{}, sigma{};
    bool held_out = false;
    int quantities = 0;
    while (q.next()) {
        const QSqlRecord r = q.record();
        const int qi = r.value(QStringLiteral("quantity")).toInt();
        if (qi < 0 || qi >= kThermalQuantities)
            continue;
        ++quantities;
        QuantityFit &f = m.fits[std::size_t(qi)];
        f.coef.resize(k);
        f.cov.resize(k, k);
        for (int i = 0; i < k; ++i) {
            f.coef(i) = real(r, QStringLiteral("coef_%1").arg(i));
            for (int j = 0; j < k; ++j)
                f.cov(i, j) = real(r, covColumn(i, j));
        }
        f.chi2 = real(r, QStringLiteral("chi2"));
        f.dof = r.value(QStringLiteral("dof")).toInt();
        held_out = !r.value(QStringLiteral("held_out_difference")).isNull();
        diff[std::size_t(qi)] = real(r, QStringLiteral("held_out_difference"));
        sigma[std::size_t(qi)] = real(r, QStringLiteral("held_out_sigma"));
    }
    if (quantities != kThermalQuantities)
        throw StoreError(QStringLiteral("thermal record of run %1 slot %2: %3 of the model's 12 quantities are stored")
                             .arg(run_id).arg(slot).arg(quantities));
    if (t.held_out && held_out) {
        t.held_out->difference = diff;
        t.held_out->sigma = sigma;
    }
}

// ThermalModel::residuals from the fitted points (with an estimate, not held out), in step order.
void recomputeResiduals(UnitThermal &t)
{
    ThermalModel &m = *t.model;
    for (const UnitThermalPoint &p : t.points) {
        if (!p.has_estimate || p.held_out)
            continue;
        const ThermalEvaluation e = m.evaluate(p.point.temperature_c);
        ThermalResidual r;
        r.temperature_c = p.point.temperature_c;
        for (int q = 0; q < kThermalQuantities; ++q) {
            const double model = q < 9 ? e.M(q / 3, q % 3) : e.bias_dps(q - 9);
            r.residual[std::size_t(q)] = thermalValue(p.point, q) - model;
            r.normalized[std::size_t(q)] = r.residual[std::size_t(q)] / thermalSigma(p.point, q);
        }
        m.residuals.push_back(r);
    }
}

}  // namespace

QString thermalQuantityName(int q)
{
    if (q >= 9)
        return QStringLiteral("bias_%1_dps").arg(QChar(kAxes[q - 9]));
    return QStringLiteral("m%1%2").arg(q / 3 + 1).arg(q % 3 + 1);
}

void checkThermalOutcome(const RunOutcome &o, const QString &what)
{
    std::set<int> steps;
    for (const ThermalStepRecord &s : o.thermal_steps) {
        const QString where = QStringLiteral("thermal set point %1").arg(s.index);
        if (!steps.insert(s.index).second)
            refuse(what, where, QStringLiteral("given twice"));
        for (const auto &[name, v] : {std::pair{"set_point_c", s.set_point_c}, std::pair{"soak_s", s.soak_s}, std::pair{"chamber_c", s.chamber_c}, std::pair{"measure_s", s.measure_s}})
            finite(what, where, QLatin1String(name), v);
    }
    for (const UnitResult &u : o.units)
        if (u.thermal)
            checkUnit(*u.thermal, steps, what, QStringLiteral("slot %1").arg(slotNumber(u.slot)));
}

void insertThermalRecords(QSqlDatabase &db, qint64 run_id, const RunOutcome &o, const QString &what)
{
    for (const ThermalStepRecord &s : o.thermal_steps)
        insertRow(db, what, QStringLiteral("thermal_steps"),
                  {"run_id", "step_index", "set_point_c", "held_out", "soak_s", "chamber_c", "measure_s"},
                  {run_id, s.index, s.set_point_c, flag(s.held_out), s.soak_s, s.chamber_c, s.measure_s});
    for (const UnitResult &u : o.units) {
        if (!u.thermal)
            continue;
        for (const UnitThermalPoint &p : u.thermal->points)
            insertPoint(db, run_id, u.slot, p, what);
        insertModel(db, run_id, u.slot, *u.thermal, what);
    }
}

std::vector<ThermalStepRecord> readThermalSteps(const QSqlDatabase &db, qint64 run_id)
{
    QSqlQuery q = run(db, QStringLiteral("thermal set points of run %1").arg(run_id),
                      QStringLiteral("SELECT step_index, set_point_c, held_out, soak_s, chamber_c, measure_s FROM thermal_steps "
                                     "WHERE run_id = ? ORDER BY step_index"),
                      {run_id});
    std::vector<ThermalStepRecord> out;
    while (q.next()) {
        ThermalStepRecord r;  // (chamber_mean_c and soak_flagged_slots live in the run manifest, not here)
        r.index = q.value(0).toInt();
        r.set_point_c = q.value(1).toDouble();
        r.held_out = q.value(2).toInt() == 1;
        r.soak_s = q.value(3).toDouble();
        r.chamber_c = q.value(4).toDouble();
        r.measure_s = q.value(5).toDouble();
        out.push_back(r);
    }
    return out;
}

std::optional<UnitThermal> readUnitThermal(const QSqlDatabase &db, qint64 run_id, int slot)
{
    const QString what = QStringLiteral("thermal record of run %1 slot %2").arg(run_id).arg(slot);
    QSqlQuery mq = run(db, what, QStringLiteral("SELECT * FROM thermal_models WHERE run_id = ? AND slot = ?"), {run_id, slot});
    if (!mq.next())
        return std::nullopt;
    const QSqlRecord mr = mq.record();
    mq.finish();
    UnitThermal t;
    t.model_problem = mr.value(QStringLiteral("model_problem")).toString().toStdString();
    QSqlQuery pq = run(db, what, QStringLiteral("SELECT * FROM thermal_points WHERE run_id = ? AND slot = ? ORDER BY step_index"),
                       {run_id, slot});
    while (pq.next())
        t.points.push_back(readPoint(pq.record()));
    pq.finish();
    auto opt = [&](const char *name) {
        const QVariant v = mr.value(QLatin1String(name));
        return v.isNull() ? std::nullopt : std::optional<double>(v.toDouble());
    };
    t.held_out_residual_deg = opt("held_out_residual_deg");
    t.held_out_residual_u_deg = opt("held_out_residual_u_deg");
    if (mr.value(QStringLiteral("model_order")).isNull())
        return t;
    ThermalModel &m = t.model.emplace();
    m.order = mr.value(QStringLiteral("model_order")).toInt();
    m.t_ref_c = real(mr, QStringLiteral("t_ref_c"));
    m.t_scale_c = real(mr, QStringLiteral("t_scale_c"));
    m.t_min_c = real(mr, QStringLiteral("t_min_c"));
    m.t_max_c = real(mr, QStringLiteral("t_max_c"));
    if (const auto ho = opt("held_out_temperature_c")) {
        HeldOutCheck &h = t.held_out.emplace();
        h.temperature_c = *ho;
        h.max_abs_normalized = real(mr, QStringLiteral("held_out_max_abs_normalized"));
        h.extrapolated = mr.value(QStringLiteral("held_out_extrapolated")).toInt() == 1;
    }
    readFits(db, run_id, slot, t);
    recomputeResiduals(t);
    return t;
}

bool hasThermalRecords(const QSqlDatabase &db, qint64 run_id)
{
    QSqlQuery q = run(db, QStringLiteral("hash run"),
                      QStringLiteral("SELECT 1 FROM thermal_steps WHERE run_id = ? UNION ALL "
                                     "SELECT 1 FROM thermal_models WHERE run_id = ?"),
                      {run_id, run_id});
    return q.next();
}

const std::vector<std::pair<QString, QString>> &thermalTables()
{
    static const std::vector<std::pair<QString, QString>> kTables = {{QStringLiteral("thermal_steps"), QStringLiteral("step_index")},
                                                                     {QStringLiteral("thermal_points"), QStringLiteral("slot, step_index")},
                                                                     {QStringLiteral("thermal_models"), QStringLiteral("slot")},
                                                                     {QStringLiteral("thermal_fits"), QStringLiteral("slot, quantity")}};
    return kTables;
}

}  // namespace imualign::db::detail
