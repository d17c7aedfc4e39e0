#pragma once
// Private to app/report: what the certificate and the run report share: the
// two-pass render onto a QPdfWriter, the page header and footer, the verdict
// badge, colours and number formats.

#include "report_layout.h"
#include "imualign/report/report_pdf.h"

#include "imualign/db/records.h"

#include <QIODevice>

#include <functional>

namespace imualign::report::pages {

QString f6(double v);                      // 6 decimals, as the tables print matrices
QString fx(double v, int decimals);
QString shortHash(const QString &hex);     // first 16 hex digits and "..."
QString orDash(const QString &s);
QString versionText(const db::RunHeader &h);
QColor verdictColor(db::Verdict v);
QColor statusColor(db::RunStatus s);

// Lays the document out twice (count the pages, then draw); returns the page count, 0 on failure.
int render(QIODevice &out, PaperSize paper, const QString &title, const PageLayout::Decorate &header,
           const PageLayout::Decorate &footer, const std::function<void(PageLayout &)> &body);
void pageHeader(PageLayout &l, const QString &kind, const QString &reference);
void pageFooter(PageLayout &l, int page, int pages, const QString &left_text, const QString &second_line);
// A coloured box with a big word (PASS, FAILED ...) and a caption.
void badge(PageLayout &l, const QRectF &r, const QString &word, const QColor &c, const QString &caption);

}  // namespace imualign::report::pages
