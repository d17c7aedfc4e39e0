#include "imualign/report/report_data.h"

#include "report_thermal.h"

#include "imualign/db/export_text.h"
#include "imualign/devices/recording.h"
#include "imualign/devices/run_manifest.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <algorithm>
#include <cmath>

namespace imualign::report {
namespace {

const char *kAxes = "xyz";

QString num(double v) { return QString::number(v, 'g', 17); }

// The manifest of the run: run.json in the directory of its recordings.
std::optional<devices::RunManifest> findManifest(const db::RunDetails &run, QString *where)
{
    for (const db::RawDataRef &r : run.raw_data) {
        const QString path = QFileInfo(r.path).dir().filePath(QStringLiteral("run.json"));
        *where = path;
        if (!QFileInfo::exists(path))
            continue;
        QString error;
        auto m = devices::readManifest(path, &error);
        if (m && m->run_uuid == run.header.uuid)
            return m;
    }
    return std::nullopt;
}

ProfileSource profileOf(const db::RunDetails &run, const std::optional<devices::RunManifest> &manifest, const QString &where)
{
    ProfileSource p;
    if (!manifest) {
        p.note = run.raw_data.empty() ? QStringLiteral("no run manifest: the run has no recordings")
                                      : QStringLiteral("run manifest %1 not found").arg(where);
        return p;
    }
    try {
        Profile prof = parseProfile(manifest->profile_json.toStdString(), (where + QStringLiteral(": profile_json")).toStdString());
        if (QString::fromStdString(prof.sha256) != run.header.profile_sha256) {
            p.note = QStringLiteral("the profile text in %1 does not match the run's profile SHA-256").arg(where);
            return p;
        }
        p.profile = std::move(prof);
        p.note = QStringLiteral("profile text from %1 (SHA-256 matches the database)").arg(where);
    } catch (const std::exception &e) {
        p.note = QStringLiteral("the profile text in %1 does not parse: %2").arg(where, QString::fromUtf8(e.what()));
    }
    return p;
}

QString tableIdentityOf(const db::RunDetails &run)
{
    for (const db::RunEvent &e : run.events)
        if (e.kind == QLatin1String("table-identity"))
            return e.message;
    return {};
}

RawDataCheck checkRaw(const db::RunDetails &run, int slot)
{
    RawDataCheck c;
    const auto it = std::find_if(run.raw_data.begin(), run.raw_data.end(), [&](const db::RawDataRef &r) { return r.slot == slot; });
    if (it == run.raw_data.end())
        return c;
    c.path = it->path;
    c.sha256_db = it->sha256.toLower();
    c.bytes_db = it->bytes;
    QFile f(c.path);
    if (!f.exists()) {
        c.state = RawDataCheck::State::Missing;
        return c;
    }
    if (!f.open(QIODevice::ReadOnly)) {
        c.state = RawDataCheck::State::Unreadable;
        return c;
    }
    QCryptographicHash h(QCryptographicHash::Sha256);
    if (!h.addData(&f)) {
        c.state = RawDataCheck::State::Unreadable;
        return c;
    }
    c.sha256_file = QString::fromLatin1(h.result().toHex());
    c.state = c.sha256_file == c.sha256_db ? RawDataCheck::State::Verified : RawDataCheck::State::Mismatch;
    return c;
}

// The static capture rebuilt from the unit's verified raw recording (empty
// with the reason in `a.note` when it cannot be); sets a.samples_db and a.note.
std::vector<ImuSample> staticCapture(const db::RunDetails &run, int slot, const RawDataCheck &raw,
                                     const std::optional<devices::RunManifest> &manifest, StaticAllan &a)
{
    for (const db::StepRecord &s : run.steps)
        if (s.slot == slot && s.kind == db::StepKind::Static)
            a.samples_db = s.sample_count;
    if (raw.state != RawDataCheck::State::Verified) {
        a.note = QStringLiteral("No Allan deviation plot: ") + raw.text();
        return {};
    }
    QString error;
    const auto rec = devices::readRecording(raw.path, &error);
    if (!rec) {
        a.note = QStringLiteral("No Allan deviation plot: %1").arg(error);
        return {};
    }
    // As the live run and `imualign analyze`: every sample at its measurement
    // time (SampleClock over the whole recording, in order).
    std::vector<ImuSample> samples = rec->samples;
    SampleClock clock;
    clock.correct(samples);
    std::vector<ImuSample> capture;
    if (manifest && manifest->static_end_ns > manifest->static_start_ns) {
        for (const ImuSample &s : samples)
            if (s.host_time_ns >= manifest->static_start_ns && s.host_time_ns < manifest->static_end_ns)
                capture.push_back(s);
        a.note = QStringLiteral("static capture from the verified raw recording, window from the run manifest");
    } else {
        // Without the manifest: the recording starts with the static capture; take its stored length.
        double window_s = 0;
        for (const db::StepRecord &s : run.steps)
            if (s.slot == slot && s.kind == db::StepKind::Static)
                window_s = s.window_s;
        if (!samples.empty() && window_s > 0) {
            const std::int64_t t0 = samples.front().host_time_ns;
            for (const ImuSample &s : samples)
                if (double(s.host_time_ns - t0) * 1e-9 < window_s)
                    capture.push_back(s);
        }
        a.note = QStringLiteral("static capture: the first %1 s of the verified raw recording (no run manifest)").arg(window_s);
    }
    a.samples = qint64(capture.size());
    return capture;
}

StaticAllan staticAllan(const db::RunDetails &run, int slot, const RawDataCheck &raw,
                        const std::optional<devices::RunManifest> &manifest)
{
    StaticAllan a;
    const std::vector<ImuSample> capture = staticCapture(run, slot, raw, manifest, a);
    if (a.note.startsWith(QLatin1String("No Allan")))
        return a;
    if (capture.size() < 64) {
        a.note = QStringLiteral("No Allan deviation plot: only %1 samples in the static capture").arg(capture.size());
        return a;
    }
    try {
        a.noise = characteriseStatic(capture);
    } catch (const std::exception &e) {
        a.note = QStringLiteral("No Allan deviation plot: %1").arg(QString::fromUtf8(e.what()));
    }
    return a;
}

std::vector<VerificationRow> verificationOf(const db::RunDetails &run, int slot, const Eigen::Matrix3d &A)
{
    struct Group {
        QString axis;
        double rate = 0;
        Eigen::Vector3d axis_unit;
        Eigen::Vector3d pos = Eigen::Vector3d::Zero(), neg = Eigen::Vector3d::Zero();
        double pos_rate = 0, neg_rate = 0;
        int np = 0, nn = 0;
    };
    // By axis and rate magnitude, as the engine pairs them (it keys by profile
    // step, which the store does not keep; two verification steps about the
    // same axis at the same rate would be pooled here).
    std::vector<Group> groups;
    for (const db::StepRecord &s : run.steps) {
        if (s.slot != slot || s.kind != db::StepKind::Verification || s.sample_count == 0)
            continue;
        const double mag = std::abs(s.commanded_rate_dps);
        auto it = std::find_if(groups.begin(), groups.end(), [&](const Group &g) { return g.axis == s.unit_axis && g.rate == mag; });
        if (it == groups.end()) {
            groups.push_back(Group{s.unit_axis, mag, s.axis_unit});
            it = groups.end() - 1;
        }
        if (s.commanded_rate_dps > 0) {
            it->pos += s.gyro_mean_dps;
            it->pos_rate += s.measured_rate_dps;
            ++it->np;
        } else {
            it->neg += s.gyro_mean_dps;
            it->neg_rate += s.measured_rate_dps;
            ++it->nn;
        }
    }
    std::vector<VerificationPair> pairs;
    std::vector<const Group *> used;
    for (const Group &g : groups) {
        if (g.np == 0 || g.nn == 0 || g.axis_unit.norm() == 0)
            continue;
        VerificationPair p;
        p.axis = g.axis_unit;
        p.rate_dps = (g.pos_rate / g.np - g.neg_rate / g.nn) / 2;
        p.gyro_pos_dps = g.pos / g.np;
        p.gyro_neg_dps = g.neg / g.nn;
        if (!(p.rate_dps > 0))
            continue;
        pairs.push_back(p);
        used.push_back(&g);
    }
    std::vector<VerificationRow> rows;
    if (pairs.empty())
        return rows;
    const std::vector<VerificationResidual> res = verifyAlignment(A, pairs);
    for (std::size_t k = 0; k < res.size(); ++k) {
        // A skewed direction (a two-axis table) by its vector in the unit frame
        // (3 decimals: the certificate's column holds "about [0.707, 0.707, 0.000]").
        const Eigen::Vector3d v = used[k]->axis_unit.normalized();
        const auto c = [](double x) { return QString::number(std::abs(x) < 5e-4 ? 0.0 : x, 'f', 3); };
        const QString axis = used[k]->axis == QLatin1String("skew") ? QStringLiteral("[%1, %2, %3]").arg(c(v.x()), c(v.y()), c(v.z()))
                                                                    : used[k]->axis;
        rows.push_back(VerificationRow{axis, used[k]->rate, res[k].misalignment_deg, res[k].scale_error_ppm});
    }
    return rows;
}

}  // namespace

ProfileSource profileAsRun(const db::RunDetails &run)
{
    QString where;
    const auto manifest = findManifest(run, &where);
    return profileOf(run, manifest, where);
}

std::vector<VerificationRow> verificationRows(const db::RunDetails &run, int slot)
{
    const auto r = std::find_if(run.units.begin(), run.units.end(), [&](const db::UnitResult &x) { return x.slot == slot; });
    if (r == run.units.end() || !r->has_matrix)
        return {};
    return verificationOf(run, slot, r->M_inv);
}

QString sha256Hex(const QByteArray &bytes)
{
    return QString::fromLatin1(QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex());
}

QString utcText(const QDateTime &t)
{
    return t.isValid() ? t.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss")) + QStringLiteral(" UTC") : QStringLiteral("-");
}

QString RawDataCheck::text() const
{
    switch (state) {
    case State::NotRecorded: return QStringLiteral("the database holds no raw recording for this unit.");
    case State::Missing: return QStringLiteral("the raw recording %1 is missing.").arg(path);
    case State::Unreadable: return QStringLiteral("the raw recording %1 cannot be read.").arg(path);
    case State::Mismatch:
        return QStringLiteral("the raw recording %1 does NOT match the database (SHA-256 %2, database %3): not used.")
            .arg(path, sha256_file.left(16), sha256_db.left(16));
    case State::Verified: return QStringLiteral("raw recording %1 verified (SHA-256 matches the database).").arg(path);
    }
    return {};
}

CertificateData buildCertificate(const db::RunDetails &run, int slot)
{
    CertificateData c;
    c.run = run;
    const auto u = std::find_if(run.header.units.begin(), run.header.units.end(), [&](const db::RunUnit &x) { return x.slot == slot; });
    const auto r = std::find_if(run.units.begin(), run.units.end(), [&](const db::UnitResult &x) { return x.slot == slot; });
    if (u == run.header.units.end() || r == run.units.end())
        throw ReportError(QStringLiteral("run %1 has no unit in slot %2").arg(run.header.uuid).arg(slot));
    c.unit = *u;
    c.result = *r;
    if (c.result.has_matrix) {
        // A_u as the run computed it (first order from M and M_u; the run
        // refused an ill-conditioned M, so a stored matrix inverts). The page
        // shows the stored M^-1 itself.
        c.alignment = alignmentFromResponse(c.result.M, c.result.M_u, 1e12);
        c.alignment.A = c.result.M_inv;
        c.decomposition = decomposeResponse(c.result.M, c.result.M_u);
        c.verification = verificationOf(run, slot, c.result.M_inv);
    }
    c.table_identity = tableIdentityOf(run);
    QString where;
    const auto manifest = findManifest(run, &where);
    c.profile = profileOf(run, manifest, where);
    c.raw = checkRaw(run, slot);
    c.allan = staticAllan(run, slot, c.raw, manifest);
    c.canonical_text = canonicalCertificateText(c);
    c.content_sha256 = sha256Hex(c.canonical_text.toUtf8());
    return c;
}

QString canonicalCertificateText(const CertificateData &c)
{
    const db::RunHeader &h = c.run.header;
    QString t = QStringLiteral("imualign-certificate-v2\n");
    // Every value is a JSON string literal (db::canonicalValue): a newline or
    // "key=value" inside a serial or an operator stays inside its quotes.
    auto line = [&t](const QString &key, const QString &value) {
        t += key + QLatin1Char('=') + db::canonicalValue(value) + QLatin1Char('\n');
    };
    line(QStringLiteral("serial"), c.unit.serial);
    line(QStringLiteral("part_number"), c.unit.part_number);
    line(QStringLiteral("model"), c.unit.model);
    line(QStringLiteral("run_uuid"), h.uuid);
    line(QStringLiteral("station_id"), h.station_id);
    line(QStringLiteral("fixture_id"), h.fixture_id);
    line(QStringLiteral("slot"), QString::number(c.unit.slot));
    line(QStringLiteral("operator"), h.operator_name);
    line(QStringLiteral("started_utc"), h.started_utc.toUTC().toString(Qt::ISODateWithMs));
    line(QStringLiteral("ended_utc"), c.run.ended_utc.isValid() ? c.run.ended_utc.toUTC().toString(Qt::ISODateWithMs) : QString());
    line(QStringLiteral("software_version"), h.software_version);
    line(QStringLiteral("source_revision"), h.source_revision);
    line(QStringLiteral("profile_name"), h.profile_name);
    line(QStringLiteral("profile_version"), h.profile_version);
    line(QStringLiteral("profile_sha256"), h.profile_sha256);
    line(QStringLiteral("limits_version"), h.limits_version);
    line(QStringLiteral("station_config_sha256"), h.station_config_sha256);
    line(QStringLiteral("sim_seed"), h.sim_seed ? QString::number(*h.sim_seed) : QString());
    line(QStringLiteral("run_status"), db::toString(c.run.status));
    line(QStringLiteral("chain_hash"), c.run.chain_hash);
    line(QStringLiteral("table_identity"), c.table_identity);
    line(QStringLiteral("verdict"), db::toString(c.result.verdict));
    line(QStringLiteral("failure_reason"), c.result.failure_reason);
    line(QStringLiteral("coverage_factor"), num(kCoverageFactor));
    const db::UnitResult &r = c.result;
    if (r.has_matrix) {
        auto matrix = [&](const QString &name, const Eigen::Matrix3d &m) {
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j)
                    line(QStringLiteral("%1%2%3").arg(name).arg(i + 1).arg(j + 1), num(m(i, j)));
        };
        matrix(QStringLiteral("m"), r.M);
        matrix(QStringLiteral("m_u"), r.M_u);
        matrix(QStringLiteral("minv"), r.M_inv);
        for (int i = 0; i < 3; ++i)
            line(QStringLiteral("bias_%1_dps").arg(QChar(kAxes[i])), num(r.bias_dps[i]));
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                if (i != j)
                    line(QStringLiteral("phi_%1%2_deg").arg(QChar(kAxes[i])).arg(QChar(kAxes[j])), num(r.phi_deg(i, j)));
        for (int i = 0; i < 3; ++i)
            line(QStringLiteral("scale_error_%1_ppm").arg(QChar(kAxes[i])), num(r.scale_error_ppm[i]));
    }
    auto opt = [&](const QString &key, const std::optional<double> &v) { line(key, v ? num(*v) : QString()); };
    opt(QStringLiteral("residual_misalignment_deg"), r.residual_misalignment_deg);
    opt(QStringLiteral("residual_scale_error_ppm"), r.residual_scale_error_ppm);
    opt(QStringLiteral("arw_deg_per_rt_h"), r.arw_deg_per_rt_h);
    opt(QStringLiteral("bias_instability_dph"), r.bias_instability_dph);
    opt(QStringLiteral("averaging_time_s"), r.averaging_time_s);
    line(QStringLiteral("raw_path"), c.raw.path);
    line(QStringLiteral("raw_sha256"), c.raw.sha256_db);
    line(QStringLiteral("raw_bytes"), c.raw.state == RawDataCheck::State::NotRecorded ? QString() : QString::number(c.raw.bytes_db));
    // A thermal unit's record after all of those (none for a rate-only unit, whose text is unchanged).
    thermal::thermalCanonical(c, line);
    return t;
}

RunReportData buildRunReport(const db::RunDetails &run)
{
    RunReportData d;
    d.run = run;
    d.table_identity = tableIdentityOf(run);
    QString where;
    const auto manifest = findManifest(run, &where);
    d.profile = profileOf(run, manifest, where);

    std::vector<int> seqs;
    for (const db::StepRecord &s : run.steps)
        if (std::find(seqs.begin(), seqs.end(), s.seq) == seqs.end())
            seqs.push_back(s.seq);
    std::sort(seqs.begin(), seqs.end());
    double prev_end = 0;
    bool first = true;
    for (int seq : seqs) {
        TimelineRow row;
        row.seq = seq;
        int n = 0;
        for (const db::StepRecord &s : run.steps) {
            if (s.seq != seq)
                continue;
            if (n == 0) {
                row.kind = s.kind;
                row.axis = s.unit_axis;
                row.commanded_rate_dps = s.commanded_rate_dps;
                row.start_s = s.window_start_s;
                row.window_s = s.window_s;
            }
            row.measured_rate_dps += s.measured_rate_dps;
            row.samples += s.sample_count;
            row.dropped += s.dropped_frames;
            row.corrupt += s.corrupt_frames;
            row.saturated += s.saturated_samples;
            ++n;
        }
        row.measured_rate_dps /= std::max(n, 1);
        row.gap_s = first ? 0 : row.start_s - prev_end;
        prev_end = row.start_s + row.window_s;
        first = false;
        d.timeline.push_back(row);
    }
    for (const db::RunUnit &u : run.header.units) {
        UnitFrames f;
        f.slot = u.slot;
        for (const db::StepRecord &s : run.steps)
            if (s.slot == u.slot) {
                f.samples += s.sample_count;
                f.dropped += s.dropped_frames;
                f.corrupt += s.corrupt_frames;
            }
        if (manifest)
            for (const devices::ManifestUnit &mu : manifest->units)
                if (mu.slot == u.slot) {
                    f.run_frames_ok = mu.frames_ok;
                    f.run_dropped = mu.dropped_frames;
                    f.run_corrupt = mu.corrupt_frames;
                }
        // The static capture as the certificate rebuilds it, against the stored step.
        StaticAllan a;
        if (!staticCapture(run, u.slot, checkRaw(run, u.slot), manifest, a).empty()) {
            f.static_samples_raw = a.samples;
            f.static_samples_db = a.samples_db;
        }
        d.frames.push_back(f);
    }
    return d;
}

}  // namespace imualign::report
