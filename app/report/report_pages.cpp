#include "report_pages.h"

#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>

namespace imualign::report::pages {

using namespace palette;

QString f6(double v) { return QString::number(v, 'f', 6); }
QString fx(double v, int d) { return QString::number(v, 'f', d); }
QString shortHash(const QString &h) { return h.isEmpty() ? QStringLiteral("-") : h.left(16) + QStringLiteral("..."); }
QString orDash(const QString &s) { return s.isEmpty() ? QStringLiteral("-") : s; }

QString versionText(const db::RunHeader &h)
{
    return QStringLiteral("imualign %1 (source %2)").arg(h.software_version, h.source_revision);
}

int render(QIODevice &out, PaperSize paper, const QString &title, const PageLayout::Decorate &header,
           const PageLayout::Decorate &footer, const std::function<void(PageLayout &)> &body)
{
    QPdfWriter w(&out);
    w.setPageSize(QPageSize(paper == PaperSize::A4 ? QPageSize::A4 : QPageSize::Letter));
    w.setPageMargins(QMarginsF(0, 0, 0, 0));
    w.setResolution(1200);
    w.setTitle(title);
    w.setCreator(QStringLiteral("imualign " IMUALIGN_VERSION));
    int pages = 0;
    {
        PageLayout dry(w, nullptr, 0, header, footer);
        body(dry);
        dry.finish();
        pages = dry.page();
    }
    QPainter p;
    if (!p.begin(&w))
        return 0;
    p.setRenderHint(QPainter::Antialiasing);
    PageLayout l(w, &p, pages, header, footer);
    body(l);
    l.finish();
    return p.end() ? pages : 0;
}

// The band at the top of every page.
void pageHeader(PageLayout &l, const QString &kind, const QString &reference)
{
    const QFont brand = l.font(10, true);
    const QFont small = l.font(7, false);
    const QFont kindf = l.font(12, true);
    l.fill(QRectF(0, 0, l.pageWidth(), 5), kBrand);
    const double y = l.y;
    l.text(QRectF(l.left(), y, 200, 14), Qt::AlignLeft | Qt::AlignVCenter, QStringLiteral("imualign"), brand, kBrand);
    l.text(QRectF(l.left(), y + 13, 260, 10), Qt::AlignLeft | Qt::AlignVCenter,
           QStringLiteral("MEMS IMU gyroscope alignment test station"), small, kMuted);
    l.text(QRectF(l.right() - 300, y, 300, 16), Qt::AlignRight | Qt::AlignVCenter, kind, kindf, kBrand);
    l.text(QRectF(l.right() - 300, y + 14, 300, 10), Qt::AlignRight | Qt::AlignVCenter, reference, small, kMuted);
    l.y = y + 28;
    l.line(QPointF(l.left(), l.y), QPointF(l.right(), l.y), 0.6, kRule);
    l.y += 10;
}

void pageFooter(PageLayout &l, int page, int pages, const QString &left_text, const QString &second_line)
{
    const QFont small = l.font(6.5, false);
    const QFont mono = l.font(6, false, true);
    const double y = l.bottom() + 10;
    l.line(QPointF(l.left(), y), QPointF(l.right(), y), 0.4, kRule);
    l.text(QRectF(l.left(), y + 3, l.width() - 110, 9), Qt::AlignLeft | Qt::AlignTop, left_text, small, kMuted);
    l.text(QRectF(l.left(), y + 12, l.width() - 110, 9), Qt::AlignLeft | Qt::AlignTop, second_line, mono, kMuted);
    l.text(QRectF(l.right() - 100, y + 3, 100, 10), Qt::AlignRight | Qt::AlignTop,
           pages > 0 ? QStringLiteral("Page %1 of %2").arg(page).arg(pages) : QStringLiteral("Page %1").arg(page), l.font(7, true), kMuted);
}

// A coloured verdict box at (x, y).
void badge(PageLayout &l, const QRectF &r, const QString &word, const QColor &c, const QString &caption)
{
    l.fill(r, c);
    l.text(QRectF(r.left(), r.top() + 3, r.width(), r.height() * 0.62), Qt::AlignCenter, word, l.font(17, true), Qt::white);
    l.text(QRectF(r.left(), r.top() + r.height() * 0.62, r.width(), r.height() * 0.3), Qt::AlignCenter, caption, l.font(6.5, false),
           Qt::white);
}

QColor verdictColor(db::Verdict v) { return v == db::Verdict::Pass ? kPass : v == db::Verdict::Pending ? kWarn : kFail; }
QColor statusColor(db::RunStatus s) { return s == db::RunStatus::Passed ? kPass : s == db::RunStatus::Running ? kWarn : kFail; }

}  // namespace imualign::report::pages
