// The unit's calibration certificate: identification, M and M^-1 with
// expanded uncertainty, angles and scale errors, verification and acceptance
// criteria, the verdict, a thermal unit's models over temperature
// (report_thermal.cpp), the static capture's Allan plot, the record's hashes.
#include "report_pages.h"
#include "report_thermal.h"

#include <algorithm>
#include <cmath>

namespace imualign::report {
namespace {

using namespace palette;
using namespace pages;

const char *kAxes = "xyz";

// A 3x3 matrix with its expanded uncertainty, one row per gyro.
void matrixTable(PageLayout &l, const Eigen::Matrix3d &m, const Eigen::Matrix3d &u, const QString &row_prefix, const QString &col_prefix)
{
    std::vector<TableColumn> cols = {{QString(), 52, Qt::AlignLeft}};
    for (int j = 0; j < 3; ++j) {
        cols.push_back({QStringLiteral("%1%2").arg(col_prefix).arg(QChar(kAxes[j])), 0, Qt::AlignRight});
        cols.push_back({QStringLiteral("U (k = 2)"), 0, Qt::AlignRight});
    }
    std::vector<TableRow> rows;
    for (int i = 0; i < 3; ++i) {
        TableRow r{{QStringLiteral("%1%2").arg(row_prefix).arg(QChar(kAxes[i])), kMuted, false}};
        for (int j = 0; j < 3; ++j) {
            r.push_back({f6(m(i, j)), kInk, i == j});
            r.push_back({f6(kCoverageFactor * u(i, j)), kMuted, false});
        }
        rows.push_back(r);
    }
    l.table(cols, rows, 8.5);
}

QString passText(bool ok) { return ok ? QStringLiteral("PASS") : QStringLiteral("FAIL"); }

// How the numbers were made; the profile's own steps when it is available.
QString methodText(const CertificateData &c)
{
    QString t = QStringLiteral("Method: the unit, in its fixture slot on the rate table, is first held at rest (static capture, "
                               "for its noise), then turned at +\u03c9 and \u2212\u03c9 about each of its three axes. M and the bias b "
                               "are fitted by least squares over these windows; each window's uncertainty combines its white "
                               "noise with the static capture's Allan noise model. Separate \u00b1\u03c9 verification rotations, "
                               "corrected with M\u207b\u00b9, give the residuals.");
    if (const auto &p = c.profile.profile) {
        QStringList cal, ver;
        for (const ProfileStep &s : p->steps) {
            QStringList rates;
            for (double w : s.rates_dps)
                rates << QString::number(w);
            const QString item = QStringLiteral("%1 at %2 deg/s (%3)")
                                     .arg(QString::fromStdString(s.axis), rates.join(QLatin1Char('/')),
                                          s.order == RateOrder::PlusMinusMinusPlus ? QStringLiteral("+\u2212\u2212+")
                                                                                   : QStringLiteral("+\u2212"));
            (s.phase == StepPhase::Calibration ? cal : ver) << item;
        }
        const AveragingSpec &a = p->averaging;
        const QString avg = a.mode == AveragingSpec::Mode::Fixed
                                ? QStringLiteral("fixed %1 s").arg(a.time_s)
                                : QStringLiteral("from the Allan deviation for %1 deg with k = %2").arg(a.accuracy_deg).arg(a.noise_ratio);
        t += QStringLiteral(" This profile: static capture %1 s; calibration %2; verification %3; averaging %4%5.")
                 .arg(p->static_capture_s)
                 .arg(cal.join(QStringLiteral(", ")), ver.isEmpty() ? QStringLiteral("none") : ver.join(QStringLiteral(", ")), avg,
                      a.whole_revolutions ? QStringLiteral(", rounded up to whole table revolutions") : QString());
    }
    return t;
}

// The title, the summary band (serial, model, date, verdict badge) and the simulation notice.
void titleAndSummary(PageLayout &l, const CertificateData &c)
{
    [[maybe_unused]] const db::RunHeader &h = c.run.header;
    [[maybe_unused]] const db::UnitResult &r = c.result;
    [[maybe_unused]] const QFont body = l.font(8.5);
    [[maybe_unused]] const QFont note = l.font(7.5);
    // ---- title and summary ----
    l.text(QRectF(l.left(), l.y, l.width(), 24), Qt::AlignLeft | Qt::AlignVCenter, QStringLiteral("Certificate of Calibration"),
           l.font(19, true), kInk);
    l.y += 24;
    l.text(QRectF(l.left(), l.y, l.width(), 12), Qt::AlignLeft | Qt::AlignVCenter,
           QStringLiteral("Gyroscope response and alignment matrix of a MEMS inertial measurement unit"), l.font(9), kMuted);
    l.y += 18;
    const QRectF sum(l.left(), l.y, l.width(), 46);
    l.fill(sum, kShade);
    const double bw = 112;
    const double cw = (sum.width() - bw - 12) / 3;
    auto cell = [&](int k, const QString &cap, const QString &value, double size) {
        const double x = sum.left() + 10 + k * cw;
        l.text(QRectF(x, sum.top() + 7, cw - 8, 10), Qt::AlignLeft | Qt::AlignVCenter, cap, l.font(7), kMuted);
        l.text(QRectF(x, sum.top() + 18, cw - 8, 22), Qt::AlignLeft | Qt::AlignVCenter, value, l.font(size, true), kInk);
    };
    cell(0, QStringLiteral("Serial number"), c.unit.serial, 13);
    cell(1, QStringLiteral("Model / part number"),
         c.unit.model.isEmpty() && c.unit.part_number.isEmpty()
             ? QStringLiteral("not recorded")
             : QStringLiteral("%1 / %2").arg(orDash(c.unit.model), orDash(c.unit.part_number)),
         9.5);
    cell(2, QStringLiteral("Date of calibration"), h.started_utc.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm 'UTC'")), 9.5);
    badge(l, QRectF(sum.right() - bw, sum.top(), bw, sum.height()), db::toString(r.verdict).toUpper(), verdictColor(r.verdict),
          QStringLiteral("verdict against limits %1").arg(h.limits_version));
    l.y += sum.height() + 4;
    if (h.sim_seed)
        l.paragraph(QStringLiteral("SIMULATED STATION: this record comes from the simulator (seed %1); it is not a calibration of "
                                   "physical hardware.")
                        .arg(*h.sim_seed),
                    l.font(7.5, true), kWarn);
}

// 1: identification, conditions and method.
void identificationSection(PageLayout &l, const CertificateData &c)
{
    [[maybe_unused]] const db::RunHeader &h = c.run.header;
    [[maybe_unused]] const db::UnitResult &r = c.result;
    [[maybe_unused]] const QFont body = l.font(8.5);
    [[maybe_unused]] const QFont note = l.font(7.5);
    // ---- 1 identification ----
    l.heading(QStringLiteral("1  Identification and conditions"));
    const QString ended = c.run.ended_utc.isValid() ? utcText(c.run.ended_utc) : QStringLiteral("(run not finished)");
    l.keyValues({{QStringLiteral("Serial number"), c.unit.serial},
                 {QStringLiteral("Part number"), c.unit.part_number.isEmpty() ? QStringLiteral("not recorded") : c.unit.part_number},
                 {QStringLiteral("Model"), c.unit.model.isEmpty() ? QStringLiteral("not recorded") : c.unit.model},
                 {QStringLiteral("Station"), h.station_id},
                 {QStringLiteral("Fixture, slot"), QStringLiteral("%1, slot %2 of %3").arg(h.fixture_id).arg(c.unit.slot + 1).arg(h.fixture_slots)},
                 {QStringLiteral("Rate table"), c.table_identity.isEmpty() ? QStringLiteral("not recorded for this run") : c.table_identity},
                 {QStringLiteral("Operator"), h.operator_name},
                 {QStringLiteral("Run"), h.uuid},
                 {QStringLiteral("Started"), utcText(h.started_utc)},
                 {QStringLiteral("Ended"), ended},
                 {QStringLiteral("Unit verdict"), db::toString(r.verdict).toUpper()},
                 {QStringLiteral("Software"), versionText(h)},
                 {QStringLiteral("Profile"), QStringLiteral("%1, version %2").arg(h.profile_name, h.profile_version)},
                 {QStringLiteral("Limits"), QStringLiteral("version %1").arg(h.limits_version)}},
                2, 62);
    l.y += 2;
    l.paragraph(methodText(c), note, kMuted);
}

// 2 to 4: M, M^-1 and the angles, scale errors and bias (or why there is no matrix).
void matrixSections(PageLayout &l, const CertificateData &c)
{
    [[maybe_unused]] const db::RunHeader &h = c.run.header;
    [[maybe_unused]] const db::UnitResult &r = c.result;
    [[maybe_unused]] const QFont body = l.font(8.5);
    [[maybe_unused]] const QFont note = l.font(7.5);
    if (!r.has_matrix) {
        l.heading(QStringLiteral("2  Result"));
        l.paragraph(QStringLiteral("No response matrix was determined for this unit. Reason: %1").arg(orDash(r.failure_reason)), body, kFail);
    } else {
        // ---- 2 M ----
        l.heading(QStringLiteral("2  Measured response matrix M"));
        l.paragraph(QStringLiteral("G = M \u03c9 + b: the gyro outputs G (unit frame, deg/s) for a table rate \u03c9 (reference frame). "
                                   "U is the expanded uncertainty U = k u with coverage factor k = 2 (about 95 % coverage for a "
                                   "normal distribution); the database holds the standard uncertainties u."),
                    note, kMuted);
        matrixTable(l, r.M, r.M_u, QStringLiteral("gyro "), QStringLiteral("\u03c9"));

        // ---- 3 M^-1 ----
        l.heading(QStringLiteral("3  Alignment matrix M\u207b\u00b9 (applied in the unit: \u03c9 = M\u207b\u00b9 (G \u2212 b))"));
        matrixTable(l, r.M_inv, c.alignment.A_u, QStringLiteral("\u03c9"), QStringLiteral("gyro "));
        l.paragraph(QStringLiteral("U of M\u207b\u00b9 propagated to first order from the uncertainties of M (dA = \u2212A dM A)."), note, kMuted);

        // ---- 4 angles and scale ----
        l.heading(QStringLiteral("4  Misalignment angles, scale errors and bias (before correction)"));
        const MisalignmentDecomposition &d = c.decomposition;
        std::vector<TableRow> angles, scales;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                if (i != j)
                    angles.push_back({{QStringLiteral("phi_%1%2").arg(QChar(kAxes[i])).arg(QChar(kAxes[j]))},
                                      {QStringLiteral("gyro %1 toward %2").arg(QChar(kAxes[i])).arg(QChar(kAxes[j])), kMuted},
                                      {fx(r.phi_deg(i, j), 4)},
                                      {fx(kCoverageFactor * d.phi_u_deg(i, j), 4), kMuted}});
        for (int i = 0; i < 3; ++i)
            scales.push_back({{QStringLiteral("gyro %1").arg(QChar(kAxes[i]))},
                              {fx(r.scale_error_ppm[i], 1)},
                              {fx(kCoverageFactor * d.scale_error_u_ppm[i], 1), kMuted}});
        for (int i = 0; i < 3; ++i)
            scales.push_back({{QStringLiteral("bias %1 (deg/s)").arg(QChar(kAxes[i])), kMuted}, {f6(r.bias_dps[i])}, {QString()}});
        l.ensure(6 * 15 + 30);
        const double gap = 18;
        const double wl = l.width() * 0.56;
        const double y0 = l.y;
        l.table({{QStringLiteral("Angle"), 40, Qt::AlignLeft},
                 {QString(), 0, Qt::AlignLeft},
                 {QStringLiteral("Value (deg)"), 62, Qt::AlignRight},
                 {QStringLiteral("U (k = 2)"), 56, Qt::AlignRight}},
                angles, 8.5, l.left(), wl);
        const double y_left = l.y;
        l.y = y0;
        l.table({{QStringLiteral("Scale error"), 0, Qt::AlignLeft},
                 {QStringLiteral("Value (ppm)"), 62, Qt::AlignRight},
                 {QStringLiteral("U (k = 2)"), 52, Qt::AlignRight}},
                scales, 8.5, l.left() + wl + gap, l.width() - wl - gap);
        l.y = std::max(l.y, y_left);
    }
}

// 5: verification with M^-1 applied, the acceptance criteria and the verdict with its reasons.
void criteriaSection(PageLayout &l, const CertificateData &c)
{
    [[maybe_unused]] const db::RunHeader &h = c.run.header;
    [[maybe_unused]] const db::UnitResult &r = c.result;
    [[maybe_unused]] const QFont body = l.font(8.5);
    [[maybe_unused]] const QFont note = l.font(7.5);
    // ---- 5 verification and criteria ----
    // Section 5 on one page: the verification and the criteria read together.
    l.ensure(40 + 15.0 * double(c.verification.size() + 1) + 15 * 6 + 70);
    l.heading(QStringLiteral("5  Verification with M\u207b\u00b9 applied, and acceptance criteria"));
    const std::optional<Profile> &prof = c.profile.profile;
    if (r.has_matrix) {
        std::vector<TableRow> rows;
        for (const VerificationRow &v : c.verification) {
            const bool ok = !prof || (v.misalignment_deg <= prof->limits.max_residual_misalignment_deg &&
                                      std::abs(v.scale_error_ppm) <= prof->limits.max_residual_scale_error_ppm);
            rows.push_back({{QStringLiteral("about %1").arg(v.axis)},
                            {fx(v.rate_dps, 1)},
                            {fx(v.misalignment_deg, 4)},
                            {prof ? fx(prof->limits.max_residual_misalignment_deg, 4) : QStringLiteral("n/a"), kMuted},
                            {fx(v.scale_error_ppm, 1)},
                            {prof ? fx(prof->limits.max_residual_scale_error_ppm, 1) : QStringLiteral("n/a"), kMuted},
                            {prof ? passText(ok) : QStringLiteral("-"), prof ? (ok ? kPass : kFail) : kMuted, true}});
        }
        if (!rows.empty())
            l.table({{QStringLiteral("Verification rotation"), 0, Qt::AlignLeft},
                     {QStringLiteral("Rate (deg/s)"), 64, Qt::AlignRight},
                     {QStringLiteral("Residual misalignment (deg)"), 78, Qt::AlignRight},
                     {QStringLiteral("Limit (deg)"), 52, Qt::AlignRight},
                     {QStringLiteral("Residual scale error (ppm)"), 78, Qt::AlignRight},
                     {QStringLiteral("Limit (ppm)"), 52, Qt::AlignRight},
                     {QStringLiteral("Result"), 44, Qt::AlignCenter}},
                    rows, 8);
        else
            l.paragraph(QStringLiteral("No verification windows are stored for this unit."), body, kMuted);

        // The criteria of the verdict, as the profile states them.
        std::vector<TableRow> crit;
        auto add = [&](const QString &what, double value, int dec, std::optional<double> limit, bool abs_compare, const QString &unit) {
            const bool ok = !limit || (abs_compare ? std::abs(value) <= *limit : value <= *limit);
            crit.push_back({{what},
                            {fx(value, dec)},
                            {limit ? fx(*limit, dec) : QStringLiteral("n/a"), kMuted},
                            {unit, kMuted},
                            {limit ? passText(ok) : QStringLiteral("-"), limit ? (ok ? kPass : kFail) : kMuted, true}});
        };
        auto lim = [&](double ProfileLimits::*m) { return prof ? std::optional<double>(prof->limits.*m) : std::nullopt; };
        if (r.residual_misalignment_deg)
            add(QStringLiteral("Residual misalignment after correction, largest (stored)"), *r.residual_misalignment_deg, 4,
                lim(&ProfileLimits::max_residual_misalignment_deg), false, QStringLiteral("deg"));
        if (r.residual_scale_error_ppm)
            add(QStringLiteral("Residual scale error after correction, largest |.| (stored)"), *r.residual_scale_error_ppm, 1,
                lim(&ProfileLimits::max_residual_scale_error_ppm), true, QStringLiteral("ppm"));
        add(QStringLiteral("Standard uncertainty of a misalignment angle, largest"), c.decomposition.phi_u_deg.maxCoeff(), 4,
            lim(&ProfileLimits::max_uncertainty_deg), false, QStringLiteral("deg"));
        add(QStringLiteral("Misalignment before correction, largest |phi|"), r.phi_deg.cwiseAbs().maxCoeff(), 4,
            lim(&ProfileLimits::max_misalignment_deg), false, QStringLiteral("deg"));
        add(QStringLiteral("Scale error before correction, largest |.|"), r.scale_error_ppm.cwiseAbs().maxCoeff(), 1,
            lim(&ProfileLimits::max_scale_error_ppm), false, QStringLiteral("ppm"));
        l.table({{QStringLiteral("Criterion"), 0, Qt::AlignLeft},
                 {QStringLiteral("Value"), 70, Qt::AlignRight},
                 {QStringLiteral("Limit"), 70, Qt::AlignRight},
                 {QStringLiteral("Unit"), 36, Qt::AlignLeft},
                 {QStringLiteral("Result"), 44, Qt::AlignCenter}},
                crit, 8);
    }
    l.paragraph(QStringLiteral("Limits: %1.").arg(c.profile.note), note, c.profile.profile ? kMuted : kWarn);
    if (r.verdict == db::Verdict::Pass) {
        l.paragraph(QStringLiteral("Verdict: PASS. Every criterion of limits version %1 is met.").arg(h.limits_version), l.font(9, true),
                    kPass);
    } else {
        l.paragraph(QStringLiteral("Verdict: %1. Reasons:").arg(db::toString(r.verdict).toUpper()), l.font(9, true), verdictColor(r.verdict));
        const QStringList reasons = r.failure_reason.split(QStringLiteral("; "), Qt::SkipEmptyParts);
        for (const QString &reason : reasons.isEmpty() ? QStringList{QStringLiteral("(none recorded)")} : reasons)
            l.paragraph(QStringLiteral("\u2022  ") + reason, l.font(8.5), verdictColor(r.verdict), 10);
    }
}

// 6: the static capture's Allan deviation and the stored noise summary.
void allanSection(PageLayout &l, const CertificateData &c)
{
    [[maybe_unused]] const db::RunHeader &h = c.run.header;
    [[maybe_unused]] const db::UnitResult &r = c.result;
    [[maybe_unused]] const QFont body = l.font(8.5);
    [[maybe_unused]] const QFont note = l.font(7.5);
    // ---- 6 Allan ----
    l.heading(QStringLiteral("%1  Noise of the static capture (overlapping Allan deviation)").arg(thermal::hasThermal(c) ? 7 : 6));
    if (c.allan.noise) {
        l.allanPlot(*c.allan.noise, r.averaging_time_s, 190);
        QString s = QStringLiteral("Recomputed from the unit's raw recording: %1 samples at %2 Hz").arg(c.allan.samples)
                        .arg(c.allan.noise->sample_rate_hz, 0, 'f', 1);
        // A rebuilt capture whose count differs from the stored static step is
        // an engineering matter: the run report says so, the customer's page does not.
        if (c.allan.samples_db == c.allan.samples)
            s += QStringLiteral(" (as stored for the static step)");
        s += QStringLiteral("; %1; %2").arg(c.allan.note, c.raw.text());
        l.paragraph(s, note, kMuted);
    } else {
        l.paragraph(c.allan.note, l.font(8.5, true), kWarn);
    }
    QString stored = QStringLiteral("Stored noise summary (worst gyro): ARW %1 deg/sqrt(h), bias instability %2 deg/h; averaging time %3 s.")
                         .arg(r.arw_deg_per_rt_h ? fx(*r.arw_deg_per_rt_h, 4) : QStringLiteral("-"),
                              r.bias_instability_dph ? fx(*r.bias_instability_dph, 3) : QStringLiteral("-"),
                              r.averaging_time_s ? QString::number(*r.averaging_time_s, 'g', 6) : QStringLiteral("-"));
    l.paragraph(stored, note, kInk);
}

// "Calibrated by: alice (operator)"; the name once when it is the role itself.
QString calibratedBy(const QString &name)
{
    const QString role = QStringLiteral("operator");
    if (name.trimmed().isEmpty())
        return QStringLiteral("Calibrated by: (not recorded)");
    return name.trimmed().compare(role, Qt::CaseInsensitive) == 0 ? QStringLiteral("Calibrated by: %1").arg(name.trimmed())
                                                                 : QStringLiteral("Calibrated by: %1 (%2)").arg(name, role);
}

// 7: the record's hashes and the signature lines.
void recordSection(PageLayout &l, const CertificateData &c)
{
    [[maybe_unused]] const db::RunHeader &h = c.run.header;
    [[maybe_unused]] const db::UnitResult &r = c.result;
    [[maybe_unused]] const QFont body = l.font(8.5);
    [[maybe_unused]] const QFont note = l.font(7.5);
    // ---- 7 record ----
    l.heading(QStringLiteral("%1  Record and traceability").arg(thermal::hasThermal(c) ? 8 : 7));
    const QFont mono = l.font(7, false, true);
    l.keyValues({{QStringLiteral("Content SHA-256"), c.content_sha256},
                 {QStringLiteral("Run chain hash"), orDash(c.run.chain_hash)},
                 {QStringLiteral("Profile SHA-256"), h.profile_sha256},
                 {QStringLiteral("Station config"), h.station_config_sha256},
                 {QStringLiteral("Raw recording"), c.raw.path.isEmpty() ? QStringLiteral("none") : c.raw.path},
                 {QStringLiteral("Raw SHA-256"), orDash(c.raw.sha256_db)}},
                1, 80);
    l.paragraph(QStringLiteral("The content SHA-256 is the hash of the canonical text of this record (imualign-certificate-v2: the "
                               "stored fields shown here, each a JSON string, numbers to 17 significant digits); `imualign report unit %1 --run %2 --json` "
                               "prints it and the text, so the page can be matched to the database. The run chain hash is checked by "
                               "`imualign db check`.")
                    .arg(c.unit.serial, h.uuid),
                note, kMuted);
    (void)mono;
    l.ensure(40);
    l.y += 16;
    const double half = l.width() / 2 - 10;
    l.line(QPointF(l.left(), l.y + 12), QPointF(l.left() + half, l.y + 12), 0.5, kInk);
    l.line(QPointF(l.left() + half + 20, l.y + 12), QPointF(l.right(), l.y + 12), 0.5, kInk);
    l.text(QRectF(l.left(), l.y + 14, half, 10), Qt::AlignLeft, calibratedBy(h.operator_name), note, kMuted);
    l.text(QRectF(l.left() + half + 20, l.y + 14, half, 10), Qt::AlignLeft, QStringLiteral("Reviewed / approved (name, date)"), note, kMuted);
    l.y += 28;
}

void certificateBody(PageLayout &l, const CertificateData &c)
{
    titleAndSummary(l, c);
    identificationSection(l, c);
    matrixSections(l, c);
    criteriaSection(l, c);
    if (thermal::hasThermal(c))
        thermal::thermalSection(l, c, 6);  // the thermal run's models, before the noise and the record
    allanSection(l, c);
    recordSection(l, c);
}

}  // namespace

int writeCertificatePdf(QIODevice &out, const CertificateData &c, PaperSize paper)
{
    const QString number = QStringLiteral("No. %1-S%2").arg(c.run.header.uuid.left(8).toUpper()).arg(c.unit.slot + 1);
    const QString footer_left = QStringLiteral("Certificate %1, serial %2").arg(number, c.unit.serial);
    const QString footer_mid = QStringLiteral("content SHA-256 %1").arg(c.content_sha256);  // full: the page matches the record
    return render(
        out, paper, QStringLiteral("Calibration certificate %1").arg(c.unit.serial),
        [&](PageLayout &l, int, int) { pageHeader(l, QStringLiteral("CALIBRATION CERTIFICATE"), QStringLiteral("Certificate %1").arg(number)); },
        [&](PageLayout &l, int page, int pages) { pageFooter(l, page, pages, footer_left, footer_mid); },
        [&](PageLayout &l) { certificateBody(l, c); });
}

}  // namespace imualign::report
