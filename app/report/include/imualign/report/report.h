#pragma once
// imualign::report: a unit's calibration certificate and a run's report as
// PDF files, from the results store's record of a run (db::RunDetails). Used
// by `imualign report` and by the GUI's history view. QtGui only (QPdfWriter
// + QPainter, no widgets); text needs a QGuiApplication.
//
// A file is written through QSaveFile: it appears complete or is left as it
// was. Nothing here throws for a bad path or a refused run: the result says
// why, in one sentence that names the file or the run.

#include "imualign/report/report_data.h"
#include "imualign/report/report_pdf.h"

#include <QString>

namespace imualign::report {

struct WriteResult {
    int pages = 0;     // pages written; 0 when nothing was written
    QString error;     // empty on success, else why nothing was written
    bool ok() const { return error.isEmpty(); }
};

// The PDF of already gathered data into `path`. error: "cannot write 'PATH': why".
WriteResult writeCertificateFile(const QString &path, const CertificateData &certificate, PaperSize paper);
WriteResult writeRunReportFile(const QString &path, const RunReportData &data, PaperSize paper);

// Why the unit in `slot` of `run` cannot be certified (the run is still
// running, or has no unit in that slot); empty when it can.
QString certificateRefusal(const db::RunDetails &run, int slot);

// The certificate of the unit in `slot`: refused (nothing written) as
// certificateRefusal() says, else gathered and written as above.
WriteResult writeUnitCertificate(const db::RunDetails &run, int slot, const QString &path, PaperSize paper = PaperSize::A4);
// The run's report; a running run can be reported.
WriteResult writeRunReport(const db::RunDetails &run, const QString &path, PaperSize paper = PaperSize::A4);

}  // namespace imualign::report
