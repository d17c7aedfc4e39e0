// The report files: QSaveFile around the PDF renderers, and the rule of what
// can be certified (shared by `imualign report unit` and the history view).
#include "imualign/report/report.h"

#include <QSaveFile>

#include <algorithm>
#include <functional>

namespace imualign::report {
namespace {

WriteResult writePdf(const QString &path, const std::function<int(QIODevice &)> &render)
{
    WriteResult r;
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly)) {
        r.error = QStringLiteral("cannot write '%1': %2").arg(path, f.errorString());
        return r;
    }
    const int pages = render(f);
    if (pages <= 0) {
        f.cancelWriting();
        r.error = QStringLiteral("cannot write '%1': the PDF could not be rendered").arg(path);
        return r;
    }
    if (!f.commit()) {
        r.error = QStringLiteral("cannot write '%1': %2").arg(path, f.errorString());
        return r;
    }
    r.pages = pages;
    return r;
}

}  // namespace

WriteResult writeCertificateFile(const QString &path, const CertificateData &c, PaperSize paper)
{
    return writePdf(path, [&](QIODevice &d) { return writeCertificatePdf(d, c, paper); });
}

WriteResult writeRunReportFile(const QString &path, const RunReportData &data, PaperSize paper)
{
    return writePdf(path, [&](QIODevice &d) { return writeRunReportPdf(d, data, paper); });
}

QString certificateRefusal(const db::RunDetails &run, int slot)
{
    const auto &units = run.header.units;
    if (std::none_of(units.begin(), units.end(), [&](const db::RunUnit &u) { return u.slot == slot; }) ||
        std::none_of(run.units.begin(), run.units.end(), [&](const db::UnitResult &u) { return u.slot == slot; }))
        return QStringLiteral("run %1 has no unit in slot %2").arg(run.header.uuid).arg(slot);
    // Same words as `imualign report unit`.
    if (run.status == db::RunStatus::Running)
        return QStringLiteral("run %1 is still running: it has no outcome to certify").arg(run.header.uuid);
    return {};
}

WriteResult writeUnitCertificate(const db::RunDetails &run, int slot, const QString &path, PaperSize paper)
{
    if (const QString why = certificateRefusal(run, slot); !why.isEmpty())
        return WriteResult{0, why};
    return writeCertificateFile(path, buildCertificate(run, slot), paper);
}

WriteResult writeRunReport(const db::RunDetails &run, const QString &path, PaperSize paper)
{
    return writeRunReportFile(path, buildRunReport(run), paper);
}

}  // namespace imualign::report
