#pragma once
// Deterministic run content for the database tests (and the crash writer):
// run `index` always has the same header, steps and outcome.

#include "imualign/db/records.h"

#include <Eigen/LU>

#include <QDateTime>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>

#include <cmath>

namespace imualign::db::test {

inline constexpr int kUnitsPerRun = 4;
inline constexpr int kStepsPerUnit = 6;

inline QString serialFor(int index, int slot) { return QStringLiteral("SN%1-%2").arg(index % 7).arg(slot); }

inline RunHeader headerFor(int index, const QString &station = QStringLiteral("st-01"),
                           QDateTime started = QDateTime(QDate(2026, 12, 1), QTime(8, 0), Qt::UTC))
{
    RunHeader h;
    h.station_id = station;
    h.fixture_id = QStringLiteral("fx-4a");
    h.fixture_slots = kUnitsPerRun;
    h.operator_name = QStringLiteral("operator %1").arg(index % 3);
    h.software_version = QStringLiteral("0.1.0");
    h.source_revision = QStringLiteral("abcdef123456");
    h.profile_name = QStringLiteral("default");
    h.profile_version = QStringLiteral("1");
    h.profile_sha256 = QString(64, QLatin1Char('a'));
    h.limits_version = QStringLiteral("L1");
    h.station_config_sha256 = QString(64, QLatin1Char('b'));
    h.sim_seed = 1000 + index;
    h.started_utc = started.addSecs(600LL * index);
    for (int s = 0; s < kUnitsPerRun; ++s)
        h.units.push_back({s, serialFor(index, s), QStringLiteral("ADIS16485"), QStringLiteral("BMLZ")});
    return h;
}

inline StepRecord stepFor(int index, int slot, int seq)
{
    StepRecord s;
    s.slot = slot;
    s.seq = seq;
    s.kind = seq == 0 ? StepKind::Static : StepKind::Rotation;
    const int axis = (seq - 1) / 2 % 3;
    const double sign = seq % 2 ? 1.0 : -1.0;
    s.unit_axis = seq == 0 ? QStringLiteral("none") : QStringLiteral("%1%2").arg(sign > 0 ? '+' : '-').arg("xyz"[axis]);
    s.axis_unit = Eigen::Vector3d::Zero();
    s.axis_unit[axis] = 1;
    s.commanded_rate_dps = seq == 0 ? 0 : sign * 100;
    s.measured_rate_dps = s.commanded_rate_dps * (1 + 1e-6 * index);
    s.window_start_s = 10.0 * seq;
    s.window_s = 3.6;
    s.sample_count = 8856;
    s.dropped_frames = index % 2;
    s.corrupt_frames = 0;
    s.saturated_samples = 0;
    s.gyro_mean_dps = Eigen::Vector3d(0.1 + 1e-3 * slot, -0.2, 0.3) + s.axis_unit * s.commanded_rate_dps;
    s.gyro_std_dps = Eigen::Vector3d::Constant(0.25);
    s.temperature_c = 25.0 + 0.01 * seq;
    return s;
}

inline UnitResult resultFor(int index, int slot)
{
    UnitResult u;
    u.slot = slot;
    const bool pass = (index + slot) % 5 != 0;
    u.verdict = pass ? Verdict::Pass : Verdict::Fail;
    u.failure_reason = pass ? QString() : QStringLiteral("residual misalignment 0.02 deg > 0.01 deg");
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            u.M(i, j) = i == j ? 1.0 + 1e-4 * (index % 11) + 1e-5 * slot : std::sin(1e-3 * (i + 2 * j + index % 13));
    u.M_inv = u.M.inverse();
    u.M_u = Eigen::Matrix3d::Constant(3.5e-5);
    u.bias_dps = Eigen::Vector3d(0.1, -0.2, 0.3 + 1e-3 * index);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            u.phi_deg(i, j) = i == j ? 0.0 : std::asin(u.M(i, j) / u.M.row(i).norm()) * 180 / M_PI;
    u.scale_error_ppm = Eigen::Vector3d(u.M.row(0).norm() - 1, u.M.row(1).norm() - 1, u.M.row(2).norm() - 1) * 1e6;
    u.residual_misalignment_deg = pass ? 0.004 : 0.02;
    u.residual_scale_error_ppm = 50;
    u.arw_deg_per_rt_h = 0.3;
    u.bias_instability_dph = 6.0;
    u.averaging_time_s = 3.6;
    return u;
}

// Limit checks as the run sink stores them (core/limit_check.h ids), one NaN
// value among them (stored NULL, read back NaN).
inline std::vector<LimitCheckRecord> checksFor(const UnitResult &u)
{
    const bool pass = u.verdict == Verdict::Pass;
    return {{QStringLiteral("dropped_fraction"), 0.0, 0.0, 0.001, QStringLiteral("fraction"), true},
            {QStringLiteral("misalignment_uncertainty_deg"), std::nan(""), 0.0, 0.005, QStringLiteral("deg"), true},
            {QStringLiteral("residual_misalignment_deg"), u.residual_misalignment_deg.value_or(0), 0.0021, 0.01,
             QStringLiteral("deg"), pass},
            {QStringLiteral("residual_scale_error_ppm"), u.residual_scale_error_ppm.value_or(0) + 1.0 / 3, 84.5, 500,
             QStringLiteral("ppm"), true}};
}

inline RunOutcome outcomeFor(int index)
{
    RunOutcome o;
    bool any_fail = false;
    for (int s = 0; s < kUnitsPerRun; ++s) {
        o.units.push_back(resultFor(index, s));
        any_fail = any_fail || o.units.back().verdict != Verdict::Pass;
        o.raw_data.push_back({s, QStringLiteral("/var/lib/imualign/raw/run%1/unit%2.imr").arg(index).arg(s),
                              QString(64, QLatin1Char('c')), 1000000 + s});
    }
    o.status = any_fail ? RunStatus::Failed : RunStatus::Passed;
    if (any_fail)
        o.failure_codes = QStringList{QStringLiteral("verification")};
    o.ended_utc = headerFor(index).started_utc.addSecs(300);
    return o;
}

// A raw connection to the same file, bypassing the store (to play the tamperer).
class RawConnection {
public:
    explicit RawConnection(const QString &path) : name_(QStringLiteral("raw-%1").arg(quintptr(this)))
    {
        db_ = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name_);
        db_.setDatabaseName(path);
        db_.open();
    }
    ~RawConnection()
    {
        db_.close();
        db_ = QSqlDatabase();
        QSqlDatabase::removeDatabase(name_);
    }
    QSqlDatabase &db() { return db_; }
    bool exec(const QString &sql, QString *error = nullptr)
    {
        QSqlQuery q(db_);
        const bool ok = q.exec(sql);
        if (error)
            *error = q.lastError().text();
        return ok;
    }
    QVariant scalar(const QString &sql)
    {
        QSqlQuery q(db_);
        return q.exec(sql) && q.next() ? q.value(0) : QVariant();
    }

private:
    QString name_;
    QSqlDatabase db_;
};

}  // namespace imualign::db::test
