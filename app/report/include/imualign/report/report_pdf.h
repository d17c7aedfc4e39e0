#pragma once
// The unit's calibration certificate and the run report as PDF (QPdfWriter +
// QPainter, vector text and plots; QtGui only, offscreen). Text needs a
// QGuiApplication (main() creates one for `report`).

#include "imualign/report/report_data.h"

#include <QIODevice>

namespace imualign::report {

enum class PaperSize { A4, Letter };

// Both write a complete PDF into `out` (open for writing) and return the
// number of pages, or 0 when the device failed.
int writeCertificatePdf(QIODevice &out, const CertificateData &c, PaperSize paper);
int writeRunReportPdf(QIODevice &out, const RunReportData &r, PaperSize paper);

}  // namespace imualign::report
