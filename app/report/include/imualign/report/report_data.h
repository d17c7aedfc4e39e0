#pragma once
// What a calibration certificate and a run report show, gathered from the
// results store's record of a run (RunDetails) and, for the Allan plot and
// the limits, from the run's files: the unit's raw recording (used only when
// its SHA-256 matches the database) and the run manifest beside it (its
// profile text used only when its SHA-256 matches the run's profile_sha256).
// No painting here: report_pdf.* lays these out.

#include "imualign/core/alignment.h"
#include "imualign/core/profile.h"
#include "imualign/core/run_analysis.h"
#include "imualign/db/records.h"

#include <QString>

#include <optional>
#include <stdexcept>
#include <vector>

namespace imualign::report {

// A broken precondition of the builders (e.g. a slot the run does not have).
class ReportError : public std::runtime_error {
public:
    explicit ReportError(const QString &message) : std::runtime_error(message.toStdString()) {}
};

// The expanded uncertainties on a certificate are U = k u.
inline constexpr double kCoverageFactor = 2.0;

// The unit's raw recording against its database reference.
struct RawDataCheck {
    enum class State { NotRecorded, Missing, Unreadable, Mismatch, Verified };
    State state = State::NotRecorded;
    QString path;
    QString sha256_db;
    QString sha256_file;   // empty unless the file was read
    qint64 bytes_db = 0;
    QString text() const;  // one sentence for the page
};

// The profile as run, from the run manifest (run.json beside the recordings).
struct ProfileSource {
    std::optional<Profile> profile;  // only when its SHA-256 is the run's profile_sha256
    QString note;                    // where it came from, or why it is not available
};

// The static capture's Allan deviation, recomputed from the verified recording.
struct StaticAllan {
    std::optional<StaticNoise> noise;
    qint64 samples = 0;       // samples of the rebuilt capture
    qint64 samples_db = -1;   // the static step's sample_count in the database (-1: none)
    QString note;             // how the capture was rebuilt, or why there is no plot
};

// One verification axis, recomputed from the stored steps with the stored M^-1.
struct VerificationRow {
    QString axis;             // fixture axis, or a skewed one as "[x, y, z]" (unit frame)
    double rate_dps = 0;      // commanded magnitude
    double misalignment_deg = 0;
    double scale_error_ppm = 0;
};

struct CertificateData {
    db::RunDetails run;
    db::RunUnit unit;
    db::UnitResult result;
    AlignmentMatrix alignment;                  // A_u from the stored M and M_u (first order)
    MisalignmentDecomposition decomposition;    // angle and scale uncertainties from M and M_u
    std::vector<VerificationRow> verification;
    QString table_identity;                     // empty: not recorded for this run
    RawDataCheck raw;
    ProfileSource profile;
    StaticAllan allan;
    QString canonical_text;                     // the record shown, see canonicalCertificateText
    QString content_sha256;
};

// The cheap parts of a certificate, for a screen (no raw recording is read):
// the profile as run, from the run manifest beside the recordings, and the
// verification rows of the unit in `slot` with its stored M^-1 (empty when
// the unit has no matrix or no verification windows).
ProfileSource profileAsRun(const db::RunDetails &run);
std::vector<VerificationRow> verificationRows(const db::RunDetails &run, int slot);

// Everything a certificate shows for the unit in `slot` of the run. Throws
// ReportError when the run has no such unit.
CertificateData buildCertificate(const db::RunDetails &run, int slot);

// The certificate's canonical text: "imualign-certificate-v2" and then one
// key="value" line per stored field the page shows, every value a JSON
// string literal (docs/records.md), so two different records never give the
// same text (the run's provenance and
// status, the unit's identification, verdict, M, M_u, M^-1, bias, angles,
// scale errors, residuals, noise summary, averaging time, the raw recording's
// reference and the table identity; for a unit of a thermal run then its
// thermal record: the set points, the estimates per set point, the model's
// coefficients and covariance, the held-out check); numbers with 17
// significant digits.
// A function of the database record alone, so anyone can recompute the hash.
QString canonicalCertificateText(const CertificateData &c);

// One table window of the run (all units' steps with the same seq).
struct TimelineRow {
    int seq = 0;
    db::StepKind kind = db::StepKind::Rotation;
    QString axis;
    double commanded_rate_dps = 0;
    double measured_rate_dps = 0;   // mean over the units' records of the window
    double start_s = 0;             // on the run's clock (0: static capture start)
    double window_s = 0;
    double gap_s = 0;               // since the previous window ended: remount, ramp and settle
    qint64 samples = 0;             // over all units
    qint64 dropped = 0;
    qint64 corrupt = 0;
    qint64 saturated = 0;
};

struct UnitFrames {
    int slot = 0;
    qint64 samples = 0;             // in the stored windows
    qint64 dropped = 0;
    qint64 corrupt = 0;
    std::optional<quint64> run_frames_ok;   // over the whole run, from the manifest when present
    std::optional<quint64> run_dropped;
    std::optional<quint64> run_corrupt;
    // The static capture rebuilt from the verified raw recording (as on the
    // certificate) and the stored static step's sample count; -1: not available.
    qint64 static_samples_raw = -1;
    qint64 static_samples_db = -1;
};

struct RunReportData {
    db::RunDetails run;
    std::vector<TimelineRow> timeline;
    std::vector<UnitFrames> frames;          // per unit, slot order
    QString table_identity;
    ProfileSource profile;
};

RunReportData buildRunReport(const db::RunDetails &run);

QString sha256Hex(const QByteArray &bytes);
// "2026-12-13 20:49:34 UTC"
QString utcText(const QDateTime &t);

}  // namespace imualign::report
