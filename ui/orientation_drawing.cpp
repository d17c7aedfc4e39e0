#include "imualign/ui/orientation_drawing.h"

#include <Eigen/Geometry>

#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>
#include <QPolygonF>

#include <algorithm>

namespace imualign::ui::drawing {
namespace {

const QColor kAxisColor[3] = {QColor(0xd6, 0x45, 0x45), QColor(0x1b, 0x87, 0x3f), QColor(0x26, 0x80, 0xc2)};
const QColor kSteel(0x7b, 0x87, 0x94);
const Eigen::Vector3d kView = Eigen::Vector3d(1, 1, 1).normalized();  // toward the viewer: L, R, U all foreshortened alike

double depth(const Eigen::Vector3d &v) { return v.dot(kView); }

// A circle (or an arc from t0 to t1 deg) of radius r about the unit axis a,
// centred at c (picture units, base frame), on the screen about origin o;
// increasing t turns positively about a.
QPolygonF circle(QPointF o, const Eigen::Vector3d &c, const Eigen::Vector3d &a, double r, double t0_deg = 0, double t1_deg = 360)
{
    const Eigen::Vector3d u = a.unitOrthogonal();
    const Eigen::Vector3d v = a.cross(u);
    QPolygonF poly;
    const int n = 72;
    for (int k = 0; k <= n; ++k) {
        const double t = (t0_deg + (t1_deg - t0_deg) * k / n) * M_PI / 180;
        poly << o + project(c + r * (std::cos(t) * u + std::sin(t) * v));
    }
    return poly;
}

// The table's top for any outer axis: the disc (a projected circle) with its edge below it and a ring on it.
void disc(QPainter &p, QPointF o, const Eigen::Vector3d &centre, const Eigen::Vector3d &a, double r)
{
    const QPolygonF top = circle(o, centre, a, r), bottom = circle(o, centre - a * 16, a, r);
    const auto [lo, hi] = std::minmax_element(top.begin(), top.end(), [](QPointF x, QPointF y) { return x.x() < y.x(); });
    const QPointF down = project(-a * 16);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(0x9a, 0xa5, 0xb1));
    p.drawPolygon(bottom);
    p.drawPolygon(QPolygonF{*lo, *hi, *hi + down, *lo + down});
    p.setBrush(QColor(0xcb, 0xd2, 0xd9));
    p.drawPolygon(top);
    p.setPen(QPen(kSteel, 2));
    p.setBrush(Qt::NoBrush);
    p.drawPolygon(circle(o, centre, a, r * 0.92));
}

// The spin arrow about the unit axis a around the point c, and ω beside it.
void spin(QPainter &p, QPointF o, const Eigen::Vector3d &c, const Eigen::Vector3d &a, double r)
{
    const QPolygonF arc = circle(o, c, a, r, 200, 480);
    p.setPen(QPen(kSpin, 4, Qt::SolidLine, Qt::RoundCap));
    p.setBrush(Qt::NoBrush);
    p.drawPolyline(arc);
    const QPointF tip = arc.back(), before = arc[arc.size() - 5];
    arrow(p, before, tip + (tip - before) * 0.8, kSpin, 4);
    QFont f(QStringLiteral("DejaVu Sans"));
    f.setPixelSize(22);
    p.setFont(f);
    p.setPen(kSpin);
    const QRectF box = arc.boundingRect();
    p.drawText(QPointF(box.right() + 8, box.center().y() + 8), QStringLiteral("ω"));
}

// A label whose plate stays on the card, below the caption (top 64 px).
void labelInside(QPainter &p, QPointF at, const QString &text, const QColor &c, int px, int width, int height)
{
    QFont f(QStringLiteral("DejaVu Sans"));
    f.setPixelSize(px);
    f.setBold(true);
    const double half = QFontMetricsF(f).horizontalAdvance(text) / 2 + 10;
    const double x = half * 2 >= width ? width / 2.0 : std::clamp(at.x(), half, width - half);
    label(p, QPointF(x, std::clamp(at.y(), 64.0 + px / 2.0, height - px / 2.0 - 6)), text, c, px);
}

// The caption, top left on a white plate, its size brought down until it fits.
void caption(QPainter &p, const QString &text, int width)
{
    QFont f(QStringLiteral("DejaVu Sans"));
    f.setBold(true);
    int px = 30;
    for (; px > 16; px -= 2) {
        f.setPixelSize(px);
        if (QFontMetricsF(f).horizontalAdvance(text) <= width - 44)
            break;
    }
    f.setPixelSize(px);
    p.setFont(f);
    const QRectF r(16, 12, QFontMetricsF(f).horizontalAdvance(text) + 12, 44);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(255, 255, 255, 230));
    p.drawRoundedRect(r, 6, 6);
    p.setPen(kInk);
    p.drawText(r, Qt::AlignCenter, text);
}

QColor mix(const QColor &a, const QColor &b, double f)
{
    f = std::clamp(f, 0.0, 1.0);
    return QColor::fromRgbF(float(a.redF() + (b.redF() - a.redF()) * f), float(a.greenF() + (b.greenF() - a.greenF()) * f),
                            float(a.blueF() + (b.blueF() - a.blueF()) * f));
}

// The fixture block, half edge s, attitude R, centred at o: its faces toward the viewer, shaded.
void block(QPainter &p, QPointF o, const Eigen::Matrix3d &R, double s)
{
    const Eigen::Vector3d light = Eigen::Vector3d(0.35, 0.1, 0.93).normalized();
    p.setPen(QPen(QColor(0x24, 0x3b, 0x53), 2.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    for (int i = 0; i < 3; ++i)
        for (double sign : {1.0, -1.0}) {
            const Eigen::Vector3d n = sign * R.col(i);
            if (depth(n) <= 1e-6)
                continue;
            const int j = (i + 1) % 3, k = (i + 2) % 3;
            QPolygonF face;
            static const double kCorners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};  // around the face
            for (const auto &[a, b] : kCorners) {
                Eigen::Vector3d corner;
                corner[i] = sign * s;
                corner[j] = a * s;
                corner[k] = b * s;
                face << o + project(R * corner);
            }
            p.setBrush(mix(QColor(0x93, 0xa6, 0xb9), QColor(0xe8, 0xee, 0xf4), (n.dot(light) - 0.1) / 0.83));
            p.drawPolygon(face);
        }
}

}  // namespace

QColor axisColor(int axis) { return kAxisColor[std::clamp(axis, 0, 2)]; }

QPointF project(const Eigen::Vector3d &v) { return kL * v.x() + kR * v.y() + kU * v.z(); }

void arrow(QPainter &p, QPointF from, QPointF to, const QColor &c, double width)
{
    const QPointF d = to - from;
    const double len = std::hypot(d.x(), d.y());
    if (len < 1e-9)
        return;  // seen end on: nothing to draw
    p.setPen(QPen(c, width, Qt::SolidLine, Qt::RoundCap));
    const QPointF u = d / len, n(-u.y(), u.x());
    const double head = 5 * width;
    p.drawLine(from, to - u * head * 0.6);
    QPainterPath h;
    h.moveTo(to);
    h.lineTo(to - u * head + n * head * 0.55);
    h.lineTo(to - u * head - n * head * 0.55);
    h.closeSubpath();
    p.setPen(Qt::NoPen);
    p.setBrush(c);
    p.drawPath(h);
}

void label(QPainter &p, QPointF at, const QString &text, const QColor &c, int px)
{
    QFont f(QStringLiteral("DejaVu Sans"));
    f.setPixelSize(px);
    f.setBold(true);
    p.setFont(f);
    const QFontMetricsF fm(f);
    const QRectF r(at.x() - fm.horizontalAdvance(text) / 2 - 6, at.y() - fm.height() / 2, fm.horizontalAdvance(text) + 12, fm.height());
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(255, 255, 255, 230));
    p.drawRoundedRect(r, 6, 6);
    p.setPen(c);
    p.drawText(r, Qt::AlignCenter, text);
}

void card(QPainter &p, int width, int height)
{
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(Qt::NoPen);
    p.setBrush(Qt::white);
    p.drawRoundedRect(QRectF(0, 0, width, height), 24, 24);
}

void tableDisc(QPainter &p, QPointF c, double rx)
{
    const double ry = rx * std::tan(M_PI / 6) * 0.75;
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(0x9a, 0xa5, 0xb1));
    p.drawEllipse(c + QPointF(0, 16), rx, ry);
    p.drawRect(QRectF(c.x() - rx, c.y(), 2 * rx, 16));
    p.setBrush(QColor(0xcb, 0xd2, 0xd9));
    p.drawEllipse(c, rx, ry);
    p.setPen(QPen(kSteel, 2));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(c, rx * 0.92, ry * 0.92);
}

// The table as the pose stands: the outer axis' disc, the yoke carrying the
// inner axis' shaft through the block, the rotation axis dash-dotted with its
// spin arrow, the held axis dashed; the fixture's +X, +Y, +Z from the block.
QImage posePicture(const PoseView &view, const PoseLabels &labels)
{
    const int W = 440, H = 360;
    QImage img(W, H, QImage::Format_ARGB32_Premultiplied);
    img.fill(Qt::transparent);
    QPainter p(&img);
    card(p, W, H);
    const QPointF o(W * 0.56, H * 0.47);  // the block's centre on the screen
    const Eigen::Vector3d outer = view.outer_axis_base.normalized(), inner = view.inner_axis_base.normalized();
    const Eigen::Matrix3d &R = view.base_R_fixture;
    const double shaft = 90, drop = 80, s = 40;
    disc(p, o, -outer * drop, outer, 100);
    const bool outer_turns = view.pose.turning == 0;
    const Eigen::Vector3d turn = outer_turns ? outer : inner;
    const Eigen::Vector3d held = outer_turns ? inner : outer;
    // The axes' centre lines: the held one dashed, the turning one dash-dotted across the picture.
    p.setPen(QPen(kSteel, 2, Qt::DashLine));
    p.drawLine(o + project(-held * 150), o + project(held * 150));
    p.setPen(QPen(kSpin, 3, Qt::DashDotLine));
    p.drawLine(o + project(-turn * 150), o + project(turn * 132));
    // The yoke: two uprights from the disc to the shaft's ends, and the shaft.
    p.setPen(QPen(kSteel, 12, Qt::SolidLine, Qt::RoundCap));
    for (double end : {-1.0, 1.0})
        p.drawLine(o + project(inner * shaft * end), o + project(inner * shaft * end - outer * drop));
    p.setPen(QPen(QColor(0xa9, 0xb4, 0xbf), 9, Qt::SolidLine, Qt::RoundCap));
    p.drawLine(o + project(-inner * shaft), o + project(inner * shaft));

    // The fixture's axes: those pointing away drawn first, the block over them.
    const Eigen::Vector3d about = R * view.pose.axis_fixture;
    int along = -1;  // the fixture axis the table turns about, if it is one
    for (int i = 0; i < 3; ++i)
        if (std::abs(std::abs(view.pose.axis_fixture[i]) - 1) < 1e-3)
            along = i;
    const auto axisArrow = [&](int i) {
        arrow(p, o + project(R.col(i) * s), o + project(R.col(i) * (s + 70)), axisColor(i), i == along ? 9 : 6);
    };
    for (int i = 0; i < 3; ++i)
        if (depth(R.col(i)) < 0)
            axisArrow(i);
    block(p, o, R, s);
    for (int i = 0; i < 3; ++i)
        if (depth(R.col(i)) >= 0)
            axisArrow(i);
    spin(p, o, about * 104, about, 34);
    static const char *kNames[3] = {"+X", "+Y", "+Z"};
    for (int i = 0; i < 3; ++i)
        labelInside(p, o + project(R.col(i) * (s + 98)), QString::fromLatin1(kNames[i]), axisColor(i), i == along ? 30 : 24, W, H);
    labelInside(p, o + project(-outer * drop) + QPointF(0, 44), labels.outer, kInk, 18, W, H);
    labelInside(p, o + project(-inner * (shaft + 44)), labels.inner, kInk, 18, W, H);
    caption(p, labels.caption, W);
    p.end();
    return img;
}

}  // namespace imualign::ui::drawing
