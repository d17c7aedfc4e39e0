#include "imualign/db/run_sink.h"

#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>

namespace imualign::db {

StoreRunSink::StoreRunSink(ResultsStore &store, RunHeader header, std::function<std::vector<RawDataRef>()> raw_data)
    : store_(store), header_(std::move(header)), raw_data_(std::move(raw_data))
{
}

std::string StoreRunSink::begin(const RunSetup &setup)
{
    header_.units.clear();
    for (const UnitSetup &u : setup.units) {
        header_.units.push_back(RunUnit{u.slot, QString::fromStdString(u.serial),
                                        QString::fromStdString(setup.profile.product_part_number),
                                        QString::fromStdString(setup.profile.product_model)});
        slots_.push_back(u.slot);
        unit_R_fixture_.push_back(u.fixture_R_unit.transpose());
    }
    header_.profile_name = QString::fromStdString(setup.profile.name);
    header_.profile_version = QString::fromStdString(setup.profile.version);
    header_.profile_sha256 = QString::fromStdString(setup.profile.sha256);
    header_.limits_version = QString::fromStdString(setup.profile.limits.version);
    seq_stride_ = static_cast<int>(expandProfile(setup.profile).size()) + 1;
    thermal_ = setup.profile.thermal.has_value();
    uuid_ = store_.beginRun(header_);
    return uuid_.toStdString();
}

void StoreRunSink::windowDone(const std::vector<std::pair<int, WindowStats>> &per_slot)
{
    std::vector<StepRecord> steps;
    for (const auto &[slot, w] : per_slot) {
        if (t0_ns_ == 0)
            t0_ns_ = w.t_start_ns;
        const auto it = std::find(slots_.begin(), slots_.end(), slot);
        const Eigen::Matrix3d unit_R_fixture =
            it == slots_.end() ? Eigen::Matrix3d::Identity() : unit_R_fixture_[std::size_t(it - slots_.begin())];
        StepRecord s;
        s.slot = slot;
        s.seq = w.window + 1 + std::max(0, w.thermal_step) * seq_stride_;  // 0: the (first) static capture
        s.kind = w.window < 0 ? StepKind::Static
                 : w.phase == StepPhase::Calibration ? StepKind::Rotation
                                                     : StepKind::Verification;
        // A direction that is no fixture axis (a two-axis table's skewed one) is
        // "skew"; its vector is axis_unit.
        s.unit_axis = w.window < 0 || fixtureAxisVector(w.axis) ? QString::fromStdString(w.axis) : QStringLiteral("skew");
        s.axis_unit = w.window < 0 ? Eigen::Vector3d::Zero().eval() : (unit_R_fixture * w.axis_fixture).eval();
        s.commanded_rate_dps = w.commanded_rate_dps;
        s.measured_rate_dps = w.table_rate_dps;
        s.window_start_s = double(w.t_start_ns - t0_ns_) * 1e-9;
        s.window_s = w.windowS();
        s.sample_count = w.samples;
        s.dropped_frames = std::max<std::int64_t>(0, w.sequence_span - w.samples);
        s.saturated_samples = w.saturated;
        s.gyro_mean_dps = w.mean_dps;
        s.gyro_std_dps = w.std_dps;
        if (w.samples > 0)
            s.temperature_c = w.temperature_c;
        if (w.thermal_step >= 0)
            s.thermal_step = w.thermal_step;
        steps.push_back(s);
    }
    if (!steps.empty())
        store_.addSteps(uuid_, steps);
}

void StoreRunSink::event(const std::string &kind, const std::string &message)
{
    store_.addEvent(uuid_, QString::fromStdString(kind), QStringLiteral("engine"), QString::fromStdString(message));
}

QString rawDataAnnouncement(int slot, const QString &path)
{
    return QString::fromUtf8(QJsonDocument(QJsonObject{{"slot", slot}, {"path", path}}).toJson(QJsonDocument::Compact));
}

void StoreRunSink::announceRecording(int slot, const QString &path)
{
    store_.addEvent(uuid_, QStringLiteral("raw-data"), QStringLiteral("station"), rawDataAnnouncement(slot, path));
}

UnitResult toUnitResult(const UnitAnalysis &a, const UnitRunData &d)
{
    UnitResult r;
    r.slot = a.slot;
    r.verdict = a.pass ? Verdict::Pass : Verdict::Fail;
    r.failure_reason = QString::fromStdString(a.reasonText());
    r.has_matrix = a.has_matrix;
    if (a.has_matrix) {
        r.M = a.fit.M;
        r.M_inv = a.alignment.A;
        r.M_u = a.fit.M_u;
        r.bias_dps = a.fit.bias_dps;
        r.phi_deg = a.decomposition.phi_deg;
        r.scale_error_ppm = a.decomposition.scale_error_ppm;
    }
    for (const LimitCheck &c : a.checks)
        r.checks.push_back(LimitCheckRecord{QString::fromStdString(c.id), c.value, c.u, c.limit, QString::fromStdString(c.unit), c.passed});
    r.residual_misalignment_deg = a.residual_misalignment_deg;
    r.residual_scale_error_ppm = a.residual_scale_error_ppm;
    if (d.noise) {
        // The worst gyro's noise, as the certificate quotes it.
        double arw = 0, bi = 0;
        for (const NoiseTerms &t : d.noise->terms) {
            arw = std::max(arw, t.arw_deg_per_rt_h.value);
            bi = std::max(bi, t.bias_instability_dph.value);
        }
        r.arw_deg_per_rt_h = arw;
        r.bias_instability_dph = bi;
    }
    r.thermal = a.thermal;  // a thermal run's record, as the engine made it (thermal_result.h)
    for (const WindowStats &w : d.windows) {
        if (w.phase == StepPhase::Calibration) {
            r.averaging_time_s = w.windowS();
            break;
        }
    }
    return r;
}

void StoreRunSink::finish(const RunReport &report)
{
    RunOutcome o;
    o.status = report.status == imualign::RunStatus::Passed   ? db::RunStatus::Passed
               : report.status == imualign::RunStatus::Failed ? db::RunStatus::Failed
                                                    : db::RunStatus::Aborted;
    for (const FailureCode c : report.failure_codes)
        o.failure_codes << QString::fromStdString(toString(c));  // the stored ids (failure_code.h)
    o.failure_message = QString::fromStdString(report.message);
    if (report.units.size() == report.data.size()) {
        for (std::size_t k = 0; k < report.units.size(); ++k)
            o.units.push_back(toUnitResult(report.units[k], report.data[k]));
    } else {
        // Aborted before the judgement: each unit's outcome is an error with the run's reason.
        for (const UnitRunData &d : report.data) {
            UnitResult r;
            r.slot = d.slot;
            r.verdict = Verdict::Error;
            r.failure_reason = QString::fromStdString(d.failure.empty() ? report.message : d.failure);
            r.has_matrix = false;
            o.units.push_back(r);
        }
    }
    o.thermal_steps = report.thermal_steps;
    if (thermal_)
        o.chamber = ChamberTotals{report.chamber_time_s, report.soak_time_s, report.chamber_safe};
    if (raw_data_)
        o.raw_data = raw_data_();
    // The rate table's identity as read at Connect (model, firmware, map), for
    // certificates: the schema has no column for it, so it is an event of the run
    // (outside the chain hash). Losing it must not lose the run's outcome.
    if (!report.table.identity.empty()) {
        try {
            store_.addEvent(uuid_, QStringLiteral("table-identity"), QStringLiteral("station"),
                            QString::fromStdString(report.table.identity));
        } catch (const StoreError &) {
        }
    }
    store_.finishRun(uuid_, o);
}

}  // namespace imualign::db
