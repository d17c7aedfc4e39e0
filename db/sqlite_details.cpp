// Read side of the SQLite store: one run with everything under it, for the
// certificates and run reports. Plain SELECTs over the schema-1 tables (and
// the thermal tables of schema 5, thermal_records.cpp), so a later schema
// that only adds tables reads the same.
#include "imualign/db/sqlite_store.h"

#include "sqlite_impl.h"
#include "store_queries.h"
#include "thermal_records.h"
#include "unit_checks.h"

#include <QSqlRecord>

namespace imualign::db {

using detail::fromIsoUtc;
using detail::run;

namespace {

double real(const QSqlRecord &rec, const QString &name) { return rec.value(name).toDouble(); }

std::optional<double> optionalReal(const QSqlRecord &rec, const QString &name)
{
    const QVariant v = rec.value(name);
    return v.isNull() ? std::nullopt : std::optional<double>(v.toDouble());
}

void readResult(const QSqlRecord &rec, UnitResult &u)
{
    static const char *kAxes = "xyz";
    u.has_matrix = true;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const QString ij = QString::number(i + 1) + QString::number(j + 1);
            u.M(i, j) = real(rec, QStringLiteral("m") + ij);
            u.M_inv(i, j) = real(rec, QStringLiteral("minv") + ij);
            u.M_u(i, j) = real(rec, QStringLiteral("m_u") + ij);
        }
    for (int i = 0; i < 3; ++i) {
        u.bias_dps[i] = real(rec, QStringLiteral("bias_%1_dps").arg(QChar(kAxes[i])));
        u.scale_error_ppm[i] = real(rec, QStringLiteral("scale_error_%1_ppm").arg(QChar(kAxes[i])));
        for (int j = 0; j < 3; ++j)
            if (i != j)
                u.phi_deg(i, j) = real(rec, QStringLiteral("phi_%1%2_deg").arg(QChar(kAxes[i])).arg(QChar(kAxes[j])));
    }
    u.residual_misalignment_deg = optionalReal(rec, QStringLiteral("residual_misalignment_deg"));
    u.residual_scale_error_ppm = optionalReal(rec, QStringLiteral("residual_scale_error_ppm"));
    u.arw_deg_per_rt_h = optionalReal(rec, QStringLiteral("arw_deg_per_rt_h"));
    u.bias_instability_dph = optionalReal(rec, QStringLiteral("bias_instability_dph"));
    u.averaging_time_s = optionalReal(rec, QStringLiteral("averaging_time_s"));
}

}  // namespace

std::optional<RunDetails> SqliteStore::runDetails(const QString &uuid) const
{
    const QSqlDatabase &db = impl_->db;
    const QString what = QStringLiteral("run details of '%1'").arg(uuid.left(80));
    QSqlQuery r = run(db, what,
                      QStringLiteral("SELECT r.*, f.slots AS fixture_slots FROM runs r "
                                     "LEFT JOIN fixtures f ON f.id = r.fixture_id WHERE r.uuid = ?"),
                      {uuid});
    if (!r.next())
        return std::nullopt;
    const QSqlRecord run_rec = r.record();
    const qint64 run_id = run_rec.value(QStringLiteral("id")).toLongLong();
    RunDetails d;
    RunHeader &h = d.header;
    auto text = [&](const char *name) { return run_rec.value(QLatin1String(name)).toString(); };
    h.uuid = text("uuid");
    h.station_id = text("station_id");
    h.fixture_id = text("fixture_id");
    h.fixture_slots = run_rec.value(QStringLiteral("fixture_slots")).toInt();
    h.operator_name = text("operator");
    h.software_version = text("software_version");
    h.source_revision = text("source_revision");
    h.profile_name = text("profile_name");
    h.profile_version = text("profile_version");
    h.profile_sha256 = text("profile_sha256");
    h.limits_version = text("limits_version");
    h.station_config_sha256 = text("station_config_sha256");
    if (!run_rec.value(QStringLiteral("sim_seed")).isNull())
        h.sim_seed = run_rec.value(QStringLiteral("sim_seed")).toLongLong();
    h.started_utc = fromIsoUtc(text("started_utc"));
    if (!run_rec.value(QStringLiteral("ended_utc")).isNull())
        d.ended_utc = fromIsoUtc(text("ended_utc"));
    d.status = runStatusFromString(text("status")).value_or(RunStatus::Error);
    const QString codes = text("failure_codes");
    d.failure_codes = codes.isEmpty() ? QStringList() : codes.split(QLatin1Char(','));
    d.failure_message = text("failure_message");
    if (!run_rec.value(QStringLiteral("chain_seq")).isNull())
        d.chain_seq = run_rec.value(QStringLiteral("chain_seq")).toLongLong();
    d.chain_hash = text("chain_hash");
    d.chamber = detail::chamberTotals(run_rec.value(QStringLiteral("chamber_time_s")), run_rec.value(QStringLiteral("soak_time_s")),
                                      run_rec.value(QStringLiteral("chamber_safe")));
    r.finish();

    QSqlQuery u = run(db, what,
                      QStringLiteral("SELECT ru.slot, ru.serial, un.part_number, un.model, ru.verdict, ru.failure_reason, "
                                     "res.* FROM run_units ru JOIN units un ON un.serial = ru.serial "
                                     "LEFT JOIN results res ON res.run_id = ru.run_id AND res.slot = ru.slot "
                                     "WHERE ru.run_id = ? ORDER BY ru.slot"),
                      {run_id});
    while (u.next()) {
        const QSqlRecord rec = u.record();
        h.units.push_back(RunUnit{u.value(0).toInt(), u.value(1).toString(), u.value(2).toString(), u.value(3).toString()});
        UnitResult res;
        res.slot = u.value(0).toInt();
        res.verdict = verdictFromString(u.value(4).toString()).value_or(Verdict::Error);
        res.failure_reason = u.value(5).toString();
        res.has_matrix = false;
        if (!rec.value(QStringLiteral("m11")).isNull())
            readResult(rec, res);
        d.units.push_back(res);
    }
    u.finish();
    for (UnitResult &res : d.units) {
        res.checks = detail::readUnitChecks(db, run_id, res.slot);
        res.thermal = detail::readUnitThermal(db, run_id, res.slot);
    }
    d.thermal_steps = detail::readThermalSteps(db, run_id);

    QSqlQuery s = run(db, what, QStringLiteral("SELECT * FROM steps WHERE run_id = ? ORDER BY slot, seq"), {run_id});
    while (s.next()) {
        const QSqlRecord rec = s.record();
        StepRecord st;
        st.slot = rec.value(QStringLiteral("slot")).toInt();
        st.seq = rec.value(QStringLiteral("seq")).toInt();
        st.kind = stepKindFromString(rec.value(QStringLiteral("kind")).toString()).value_or(StepKind::Rotation);
        st.unit_axis = rec.value(QStringLiteral("unit_axis")).toString();
        st.axis_unit = {real(rec, QStringLiteral("axis_x")), real(rec, QStringLiteral("axis_y")), real(rec, QStringLiteral("axis_z"))};
        st.commanded_rate_dps = real(rec, QStringLiteral("commanded_rate_dps"));
        st.measured_rate_dps = real(rec, QStringLiteral("measured_rate_dps"));
        st.window_start_s = real(rec, QStringLiteral("window_start_s"));
        st.window_s = real(rec, QStringLiteral("window_s"));
        st.sample_count = rec.value(QStringLiteral("sample_count")).toLongLong();
        st.dropped_frames = rec.value(QStringLiteral("dropped_frames")).toLongLong();
        st.corrupt_frames = rec.value(QStringLiteral("corrupt_frames")).toLongLong();
        st.saturated_samples = rec.value(QStringLiteral("saturated_samples")).toLongLong();
        st.gyro_mean_dps = {real(rec, QStringLiteral("gyro_mean_x_dps")), real(rec, QStringLiteral("gyro_mean_y_dps")),
                            real(rec, QStringLiteral("gyro_mean_z_dps"))};
        st.gyro_std_dps = {real(rec, QStringLiteral("gyro_std_x_dps")), real(rec, QStringLiteral("gyro_std_y_dps")),
                           real(rec, QStringLiteral("gyro_std_z_dps"))};
        st.temperature_c = optionalReal(rec, QStringLiteral("temperature_c"));
        if (!rec.value(QStringLiteral("thermal_step")).isNull())
            st.thermal_step = rec.value(QStringLiteral("thermal_step")).toInt();
        d.steps.push_back(st);
    }
    s.finish();

    QSqlQuery e = run(db, what, QStringLiteral("SELECT time_utc, kind, actor, message FROM events WHERE run_id = ? ORDER BY id"),
                      {run_id});
    while (e.next())
        d.events.push_back(RunEvent{fromIsoUtc(e.value(0).toString()), e.value(1).toString(), e.value(2).toString(),
                                    e.value(3).toString()});
    e.finish();

    QSqlQuery raw = run(db, what, QStringLiteral("SELECT slot, path, sha256, bytes FROM raw_data WHERE run_id = ? ORDER BY slot, path"),
                        {run_id});
    while (raw.next())
        d.raw_data.push_back(RawDataRef{raw.value(0).toInt(), raw.value(1).toString(), raw.value(2).toString(),
                                        raw.value(3).toLongLong()});
    return d;
}

}  // namespace imualign::db
