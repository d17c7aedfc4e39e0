// The run report: header and outcome, every unit's verdict and key figures,
// the step timeline, frames per unit, faults and operator events.
#include "report_pages.h"

#include <algorithm>
#include <cmath>

namespace imualign::report {
namespace {

using namespace palette;
using namespace pages;

// The title, the run's status badge and its provenance.
void runHeader(PageLayout &l, const RunReportData &d)
{
    const db::RunDetails &run = d.run;
    const db::RunHeader &h = run.header;
    l.text(QRectF(l.left(), l.y, l.width() - 130, 22), Qt::AlignLeft | Qt::AlignVCenter, QStringLiteral("Calibration run report"),
           l.font(17, true), kInk);
    l.text(QRectF(l.left(), l.y + 22, l.width() - 130, 12), Qt::AlignLeft | Qt::AlignVCenter,
           QStringLiteral("Run %1 on station %2").arg(h.uuid, h.station_id), l.font(8.5), kMuted);
    int passed = 0;
    for (const db::UnitResult &u : run.units)
        passed += u.verdict == db::Verdict::Pass ? 1 : 0;
    badge(l, QRectF(l.right() - 120, l.y, 120, 40), db::toString(run.status).toUpper(), statusColor(run.status),
          QStringLiteral("%1 of %2 units passed").arg(passed).arg(run.units.size()));
    l.y += 46;
    if (h.sim_seed)
        l.paragraph(QStringLiteral("SIMULATED STATION (seed %1): every unit of this run comes from the simulator; it is not a "
                                   "calibration of physical hardware.")
                        .arg(*h.sim_seed),
                    l.font(7.5, true), kWarn);

    l.heading(QStringLiteral("Run"));
    const qint64 duration_s = run.ended_utc.isValid() ? h.started_utc.secsTo(run.ended_utc) : -1;
    l.keyValues({{QStringLiteral("Station"), h.station_id},
                 {QStringLiteral("Fixture"), QStringLiteral("%1 (%2 slots)").arg(h.fixture_id).arg(h.fixture_slots)},
                 {QStringLiteral("Operator"), h.operator_name},
                 {QStringLiteral("Rate table"), d.table_identity.isEmpty() ? QStringLiteral("not recorded for this run") : d.table_identity},
                 {QStringLiteral("Started"), utcText(h.started_utc)},
                 {QStringLiteral("Ended"), run.ended_utc.isValid() ? utcText(run.ended_utc) : QStringLiteral("(not finished)")},
                 {QStringLiteral("Duration"), duration_s >= 0 ? QStringLiteral("%1 s").arg(duration_s) : QStringLiteral("-")},
                 {QStringLiteral("Software"), versionText(h)},
                 {QStringLiteral("Profile"), QStringLiteral("%1, version %2 (SHA-256 %3)").arg(h.profile_name, h.profile_version, shortHash(h.profile_sha256))},
                 {QStringLiteral("Limits"), QStringLiteral("version %1").arg(h.limits_version)},
                 {QStringLiteral("Failure codes"), run.failure_codes.isEmpty() ? QStringLiteral("none") : run.failure_codes.join(QStringLiteral(", "))},
                 {QStringLiteral("Message"), orDash(run.failure_message)},
                 {QStringLiteral("Chain hash"), orDash(run.chain_hash)}},
                2, 58);
}

// Every unit's verdict and key figures, and the reasons of those that did not pass.
void unitsSection(PageLayout &l, const RunReportData &d)
{
    const db::RunDetails &run = d.run;
    const db::RunHeader &h = run.header;
    const QFont note = l.font(7.5);
    l.heading(QStringLiteral("Units"));
    std::vector<TableRow> rows;
    for (std::size_t k = 0; k < run.units.size(); ++k) {
        const db::UnitResult &u = run.units[k];
        const db::RunUnit &ru = h.units[k];
        const UnitFrames &f = d.frames[k];
        auto opt = [](const std::optional<double> &v, int dec) { return v ? fx(*v, dec) : QStringLiteral("-"); };
        rows.push_back({{QString::number(u.slot + 1)},
                        {ru.serial, kInk, true},
                        {db::toString(u.verdict).toUpper(), verdictColor(u.verdict), true},
                        {u.has_matrix ? fx(u.phi_deg.cwiseAbs().maxCoeff(), 4) : QStringLiteral("-")},
                        {u.has_matrix ? fx(u.scale_error_ppm.cwiseAbs().maxCoeff(), 0) : QStringLiteral("-")},
                        {opt(u.residual_misalignment_deg, 4)},
                        {opt(u.residual_scale_error_ppm, 0)},
                        {opt(u.arw_deg_per_rt_h, 3)},
                        {u.averaging_time_s ? QString::number(*u.averaging_time_s, 'g', 4) : QStringLiteral("-")},
                        {QStringLiteral("%1 / %2").arg(f.run_dropped ? qint64(*f.run_dropped) : f.dropped).arg(f.run_corrupt ? qint64(*f.run_corrupt) : f.corrupt)}});
    }
    l.table({{QStringLiteral("Slot"), 26, Qt::AlignRight},
             {QStringLiteral("Serial"), 70, Qt::AlignLeft},
             {QStringLiteral("Verdict"), 44, Qt::AlignLeft},
             {QStringLiteral("max |phi| (deg)"), 48, Qt::AlignRight},
             {QStringLiteral("max |scale err.| (ppm)"), 54, Qt::AlignRight},
             {QStringLiteral("residual misalign. (deg)"), 56, Qt::AlignRight},
             {QStringLiteral("residual scale err. (ppm)"), 54, Qt::AlignRight},
             {QStringLiteral("ARW (deg/ sqrt(h))"), 44, Qt::AlignRight},
             {QStringLiteral("averaging time (s)"), 46, Qt::AlignRight},
             {QStringLiteral("dropped / corrupt"), 0, Qt::AlignRight}},
            rows, 7.5);
    for (std::size_t k = 0; k < run.units.size(); ++k)
        if (!run.units[k].failure_reason.isEmpty())
            l.paragraph(QStringLiteral("Slot %1 (%2), %3: %4")
                            .arg(run.units[k].slot + 1)
                            .arg(h.units[k].serial, db::toString(run.units[k].verdict), run.units[k].failure_reason),
                        note, verdictColor(run.units[k].verdict));
}

// The steps in order, with the gaps between windows.
void timelineSection(PageLayout &l, const RunReportData &d)
{
    const QFont note = l.font(7.5);
    std::vector<TableRow> rows;
    l.heading(QStringLiteral("Step timeline"));
    if (d.profile.profile) {
        const Profile &p = *d.profile.profile;
        l.paragraph(QStringLiteral("Profile settle criterion: within %1 deg/s for %2 s (timeout %3 s, %4 retries); static capture %5 s; "
                                   "gap = time from the previous window's end (remount, ramp and settle).")
                        .arg(p.settle.tolerance_dps).arg(p.settle.time_s).arg(p.settle.timeout_s).arg(p.settle.retries)
                        .arg(p.static_capture_s),
                    note, kMuted);
    } else {
        l.paragraph(QStringLiteral("gap = time from the previous window's end (remount, ramp and settle). Profile settings: %1.").arg(d.profile.note),
                    note, kMuted);
    }
    for (const TimelineRow &t : d.timeline)
        rows.push_back({{QString::number(t.seq + 1)},
                        {db::toString(t.kind)},
                        {t.kind == db::StepKind::Static ? QStringLiteral("-") : t.axis},
                        {fx(t.commanded_rate_dps, 1)},
                        {fx(t.measured_rate_dps, 4)},
                        {fx(t.start_s, 3)},
                        {t.seq == d.timeline.front().seq ? QStringLiteral("-") : fx(t.gap_s, 3)},
                        {fx(t.window_s, 3)},
                        {QString::number(t.samples)},
                        {QString::number(t.dropped), t.dropped ? kFail : kInk},
                        {QString::number(t.corrupt), t.corrupt ? kFail : kInk},
                        {QString::number(t.saturated), t.saturated ? kFail : kInk}});
    l.table({{QStringLiteral("Step"), 22, Qt::AlignRight},
             {QStringLiteral("Kind"), 0, Qt::AlignLeft},
             {QStringLiteral("Axis"), 26, Qt::AlignLeft},
             {QStringLiteral("Commanded (deg/s)"), 56, Qt::AlignRight},
             {QStringLiteral("Measured (deg/s)"), 54, Qt::AlignRight},
             {QStringLiteral("Start (s)"), 38, Qt::AlignRight},
             {QStringLiteral("Gap (s)"), 34, Qt::AlignRight},
             {QStringLiteral("Window (s)"), 40, Qt::AlignRight},
             {QStringLiteral("Samples (all units)"), 48, Qt::AlignRight},
             {QStringLiteral("Dropped"), 42, Qt::AlignRight},
             {QStringLiteral("Corrupt"), 40, Qt::AlignRight},
             {QStringLiteral("Saturated"), 48, Qt::AlignRight}},
            rows, 7.5);
}

// Frames per unit, in the windows and over the run.
void framesSection(PageLayout &l, const RunReportData &d)
{
    const db::RunDetails &run = d.run;
    const db::RunHeader &h = run.header;
    const QFont note = l.font(7.5);
    std::vector<TableRow> rows;
    l.heading(QStringLiteral("Frames per unit"));
    for (std::size_t k = 0; k < d.frames.size(); ++k) {
        const UnitFrames &f = d.frames[k];
        auto o = [](const std::optional<quint64> &v) { return v ? QString::number(*v) : QStringLiteral("-"); };
        QString fraction = QStringLiteral("-");
        if (f.run_frames_ok && f.run_dropped && f.run_corrupt) {
            const double all = double(*f.run_frames_ok + *f.run_dropped + *f.run_corrupt);
            fraction = all > 0 ? QString::number(double(*f.run_dropped + *f.run_corrupt) / all, 'g', 3) : QStringLiteral("0");
        }
        rows.push_back({{QString::number(f.slot + 1)}, {h.units[k].serial, kInk, true}, {QString::number(f.samples)},
                        {QString::number(f.dropped), f.dropped ? kFail : kInk}, {QString::number(f.corrupt), f.corrupt ? kFail : kInk},
                        {o(f.run_frames_ok)}, {o(f.run_dropped)}, {o(f.run_corrupt)}, {fraction}});
    }
    l.table({{QStringLiteral("Slot"), 26, Qt::AlignRight},
             {QStringLiteral("Serial"), 0, Qt::AlignLeft},
             {QStringLiteral("Samples in windows"), 58, Qt::AlignRight},
             {QStringLiteral("Dropped in windows"), 54, Qt::AlignRight},
             {QStringLiteral("Corrupt in windows"), 54, Qt::AlignRight},
             {QStringLiteral("Frames over the run"), 58, Qt::AlignRight},
             {QStringLiteral("Dropped over the run"), 54, Qt::AlignRight},
             {QStringLiteral("Corrupt over the run"), 54, Qt::AlignRight},
             {QStringLiteral("Dropped fraction"), 50, Qt::AlignRight}},
            rows, 7.5);
    l.paragraph(QStringLiteral("Windows: from the database steps. Over the run: from the run manifest (%1).")
                    .arg(d.profile.note.contains(QLatin1String("run.json")) ? QStringLiteral("run.json beside the recordings")
                                                                            : QStringLiteral("not available")),
                note, kMuted);
    // The certificate's Allan plot rebuilds the static capture from the raw
    // recording; a count that differs from the stored step is said here, for
    // the engineer, and not on the customer's certificate.
    for (std::size_t k = 0; k < d.frames.size(); ++k) {
        const UnitFrames &f = d.frames[k];
        if (f.static_samples_raw >= 0 && f.static_samples_db >= 0 && f.static_samples_raw != f.static_samples_db)
            l.paragraph(QStringLiteral("Slot %1 (%2): the static capture rebuilt from the raw recording has %3 samples, the stored "
                                       "static step %4; the certificate's Allan plot uses the rebuilt capture.")
                            .arg(f.slot + 1).arg(h.units[k].serial).arg(f.static_samples_raw).arg(f.static_samples_db),
                        note, kWarn);
    }
}

// Faults and operator events.
void eventsSection(PageLayout &l, const RunReportData &d)
{
    const db::RunDetails &run = d.run;
    std::vector<TableRow> rows;
    l.heading(QStringLiteral("Faults and operator events"));
    static const QStringList kFaultKinds = {QStringLiteral("fault"), QStringLiteral("unit_failed"), QStringLiteral("settle_retry"),
                                            QStringLiteral("recovered")};
    for (const db::RunEvent &e : run.events) {
        const bool fault = kFaultKinds.contains(e.kind) ||
                           (e.kind == QLatin1String("run-end") && !e.message.startsWith(QLatin1String("passed")));
        rows.push_back({{e.time_utc.toUTC().toString(QStringLiteral("HH:mm:ss.zzz"))},
                        {e.kind, fault ? kFail : kInk, fault},
                        {e.actor, kMuted},
                        {e.message, fault ? kFail : kInk}});
    }
    l.table({{QStringLiteral("Time (UTC)"), 58, Qt::AlignLeft},
             {QStringLiteral("Event"), 70, Qt::AlignLeft},
             {QStringLiteral("Actor"), 48, Qt::AlignLeft},
             {QStringLiteral("Message"), 0, Qt::AlignLeft}},
            rows, 7.5);
}

void runBody(PageLayout &l, const RunReportData &d)
{
    runHeader(l, d);
    unitsSection(l, d);
    timelineSection(l, d);
    framesSection(l, d);
    eventsSection(l, d);
}

}  // namespace

int writeRunReportPdf(QIODevice &out, const RunReportData &d, PaperSize paper)
{
    const QString ref = QStringLiteral("Run %1").arg(d.run.header.uuid);
    return render(
        out, paper, QStringLiteral("Run report %1").arg(d.run.header.uuid),
        [&](PageLayout &l, int, int) { pageHeader(l, QStringLiteral("RUN REPORT"), ref); },
        [&](PageLayout &l, int page, int pages) {
            pageFooter(l, page, pages, QStringLiteral("%1, station %2").arg(ref, d.run.header.station_id),
                       QStringLiteral("run chain hash %1").arg(orDash(d.run.chain_hash)));
        },
        [&](PageLayout &l) { runBody(l, d); });
}


}  // namespace imualign::report
