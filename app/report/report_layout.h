#pragma once
// A small page-layout helper over QPainter on a QPdfWriter: coordinates in
// points (1/72 in) from the page's top-left, a running cursor, page breaks
// with a header and footer on every page, wrapped text, tables that repeat
// their header after a break, and a vector log-log Allan plot. QtGui only.
//
// A document is laid out twice: a dry pass without a painter counts the
// pages (so footers can say "page N of M"), then the drawing pass. Both use
// the same font metrics (the writer's), so they break pages identically.

#include "imualign/core/run_analysis.h"

#include <QColor>
#include <QFont>
#include <QPdfWriter>
#include <QRectF>
#include <QString>
#include <QStringList>

#include <functional>
#include <optional>
#include <vector>

class QPainter;

namespace imualign::report {

namespace palette {
inline const QColor kInk(0x1a, 0x1a, 0x1a);
inline const QColor kMuted(0x5f, 0x66, 0x70);
inline const QColor kBrand(0x1f, 0x3a, 0x5f);
inline const QColor kRule(0xc8, 0xcf, 0xd8);
inline const QColor kShade(0xf1, 0xf4, 0xf8);
inline const QColor kPass(0x1e, 0x7b, 0x34);
inline const QColor kFail(0xb0, 0x00, 0x20);
inline const QColor kWarn(0xa8, 0x5d, 0x00);
}  // namespace palette

struct TableColumn {
    QString title;
    double width_pt = 0;             // 0: share what is left
    Qt::Alignment align = Qt::AlignLeft;
};

struct TableCell {
    QString text;
    QColor color = palette::kInk;
    bool bold = false;
};
using TableRow = std::vector<TableCell>;

class PageLayout {
public:
    // Header and footer painters get the page number and the total (0 in the dry pass).
    using Decorate = std::function<void(PageLayout &, int page, int pages)>;

    PageLayout(QPdfWriter &writer, QPainter *painter, int total_pages, Decorate header, Decorate footer);

    // The content area, in points.
    double left() const { return margin_l_; }
    double right() const { return page_w_ - margin_r_; }
    double width() const { return right() - left(); }
    double top() const { return content_top_; }
    double bottom() const { return page_h_ - margin_b_; }
    double pageWidth() const { return page_w_; }
    double pageHeight() const { return page_h_; }
    double y = 0;                    // the cursor
    int page() const { return page_; }

    // Starts the next page when fewer than h points are left.
    void ensure(double h);
    void newPage();
    void finish();                   // paints the last page's footer

    QFont font(double size_pt, bool bold = false, bool mono = false) const;
    double textWidth(const QString &s, const QFont &f) const;
    double textHeight(const QString &s, const QFont &f, double width_pt, int wrap = Qt::TextWordWrap) const;
    // Word wrap, or wrap anywhere for a long token without spaces (hashes, paths).
    int wrapFlags(const QString &s, const QFont &f, double width_pt) const;
    double lineHeight(const QFont &f) const;

    // Drawing (no-ops in the dry pass). Rectangles in points.
    void text(const QRectF &r, int flags, const QString &s, const QFont &f, const QColor &c = palette::kInk);
    void line(const QPointF &a, const QPointF &b, double width_pt, const QColor &c, Qt::PenStyle style = Qt::SolidLine);
    // A connected line through the points (a plotted curve).
    void polyline(const std::vector<QPointF> &points, double width_pt, const QColor &c, Qt::PenStyle style = Qt::SolidLine);
    void fill(const QRectF &r, const QColor &c);
    void frame(const QRectF &r, double width_pt, const QColor &c);

    // Flowing content at the cursor.
    void heading(const QString &title);                         // section title with a rule
    void paragraph(const QString &s, const QFont &f, const QColor &c = palette::kInk, double indent_pt = 0);
    // Key/value pairs in `columns` columns (values wrap within their column).
    void keyValues(const std::vector<std::pair<QString, QString>> &pairs, int columns, double key_width_pt);
    // x_pt/width_pt < 0: the full content width.
    void table(const std::vector<TableColumn> &columns, const std::vector<TableRow> &rows, double font_pt = 8,
               double x_pt = -1, double width_pt = -1);
    // The Allan plot of a static capture's three gyros in a box of the given
    // height at the cursor, with a vertical marker at tau_mark_s when set.
    void allanPlot(const StaticNoise &noise, std::optional<double> tau_mark_s, double height_pt);

    QPainter *painter() const { return p_; }

private:
    QRectF dev(const QRectF &r) const;
    QPointF dev(const QPointF &q) const;

    QPdfWriter &writer_;
    QPainter *p_;
    int total_;
    Decorate header_, footer_;
    double u_ = 1;                   // device units per point
    double page_w_ = 0, page_h_ = 0;
    double margin_l_ = 48, margin_r_ = 48, margin_t_ = 36, margin_b_ = 44;
    double content_top_ = 0;
    int page_ = 1;
};

}  // namespace imualign::report
