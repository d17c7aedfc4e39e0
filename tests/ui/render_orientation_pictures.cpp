// Not a test: draws the six mount pictures of the operator's prompt banner
// (resources/orientation/{plus,minus}-{x,y,z}.png, compiled into the ui
// library): an isometric fixture block on the rate table with the named
// fixture axis pointing up along the table's rotation axis, the other two
// axes labelled, the rotation marked. QPainter only (no QtSvg here), with the
// drawing program the operator view draws a two-axis table's poses with
// (ui/orientation_drawing.h: palette, view, table, arrows, labels).
//   render_orientation_pictures OUT_DIR [--poses]
// (--poses also writes the two-axis pose pictures the operator view draws
// live, pose-*.png, to look at: not resources.)
// Regenerate: cmake --build build --target render_orientation_pictures &&
//   build/tests/render_orientation_pictures resources/orientation
#include "imualign/ui/operator_text.h"
#include "imualign/ui/orientation_drawing.h"

#include <QDir>
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QPainterPath>

#include <cmath>
#include <cstdio>

using namespace imualign::ui::drawing;

namespace {

struct Mount {
    const char *file;
    const char *up, *left, *right;  // fixture axes along U, L, R (a right-handed frame)
};
const Mount kMounts[] = {
    {"plus-x", "+X", "+Y", "+Z"}, {"minus-x", "-X", "+Z", "+Y"}, {"plus-y", "+Y", "+Z", "+X"},
    {"minus-y", "-Y", "+X", "+Z"}, {"plus-z", "+Z", "+X", "+Y"}, {"minus-z", "-Z", "+Y", "+X"},
};

QColor colorOf(const char *axis) { return axisColor(axis[1] - 'X'); }

QImage draw(const Mount &m)
{
    const int W = 440, H = 360;  // drawn at 2x: shown at 220 x 180 on the banner
    QImage img(W, H, QImage::Format_ARGB32_Premultiplied);
    img.fill(Qt::transparent);
    QPainter p(&img);
    card(p, W, H);

    const QPointF c(W * 0.58, H * 0.77);  // centre of the table top
    // The table: an isometric disc with its edge, and the base below it.
    tableDisc(p, c, 130);

    // The rotation axis: dash-dot through the table's centre, with the spin arrow.
    p.setPen(QPen(kSpin, 3, Qt::DashDotLine));
    p.drawLine(c + QPointF(0, 30), c + QPointF(0, -(c.y() - 18)));
    const QPointF top(c.x(), 44);
    QPainterPath spin;
    const QRectF er(top.x() - 46, top.y() - 13, 92, 26);
    spin.arcMoveTo(er, 200);
    spin.arcTo(er, 200, 280);
    p.setPen(QPen(kSpin, 4));
    p.drawPath(spin);
    {
        QPointF tip = spin.pointAtPercent(1.0), before = spin.pointAtPercent(0.93);
        arrow(p, before, tip + (tip - before) * 0.8, kSpin, 4);
    }
    QFont f(QStringLiteral("DejaVu Sans"));
    f.setPixelSize(22);
    p.setFont(f);
    p.setPen(kSpin);
    p.drawText(QPointF(top.x() + 56, top.y() + 8), QStringLiteral("ω"));

    // The fixture block: a cube standing on the table, faces shaded.
    const double s = 44;  // half edge, screen units
    const QPointF b = c;  // bottom centre
    const auto P = [&](double l, double r, double u) { return b + kL * l + kR * r + kU * u; };
    QPolygonF topf{P(-s, -s, 2 * s), P(s, -s, 2 * s), P(s, s, 2 * s), P(-s, s, 2 * s)};
    QPolygonF leftf{P(s, -s, 0), P(s, s, 0), P(s, s, 2 * s), P(s, -s, 2 * s)};
    QPolygonF rightf{P(-s, s, 0), P(s, s, 0), P(s, s, 2 * s), P(-s, s, 2 * s)};
    p.setPen(QPen(QColor(0x24, 0x3b, 0x53), 2.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.setBrush(QColor(0xe8, 0xee, 0xf4));
    p.drawPolygon(topf);
    p.setBrush(QColor(0xb8, 0xc6, 0xd4));
    p.drawPolygon(leftf);
    p.setBrush(QColor(0x93, 0xa6, 0xb9));
    p.drawPolygon(rightf);

    // The fixture's axes from the block's centre through its visible faces.
    const QPointF mid = P(0, 0, s);
    const QPointF up_end = P(0, 0, 2 * s) + kU * 112;
    const QPointF left_end = P(s, 0, s) + kL * 85;
    const QPointF right_end = P(0, s, s) + kR * 85;
    arrow(p, P(s, 0, s), left_end, colorOf(m.left), 6);
    arrow(p, P(0, s, s), right_end, colorOf(m.right), 6);
    arrow(p, P(0, 0, 2 * s), up_end, colorOf(m.up), 9);
    Q_UNUSED(mid);
    label(p, left_end + kL * 30, QString::fromLatin1(m.left), colorOf(m.left), 28);
    label(p, right_end + kR * 30, QString::fromLatin1(m.right), colorOf(m.right), 28);
    label(p, up_end + QPointF(-52, 22), QString::fromLatin1(m.up), colorOf(m.up), 34);

    // Caption, top left: the axis that points up.
    QFont cf(QStringLiteral("DejaVu Sans"));
    cf.setPixelSize(40);
    cf.setBold(true);
    p.setFont(cf);
    p.setPen(kInk);
    p.drawText(QPointF(22, 52), QStringLiteral("%1 up").arg(QString::fromLatin1(m.up)));
    p.end();
    return img;
}

// --poses: the pictures the operator view draws live on the simulated
// two-axis station (nominalTwoAxisGeometry) for the built-in two-axis
// profile's four poses, pose-{plus-z,plus-x,plus-y,skew}.png, to look at.
int writePoses(const QDir &out)
{
    const imualign::TableGeometry g = imualign::nominalTwoAxisGeometry();
    const std::pair<const char *, Eigen::Vector3d> poses[] = {{"plus-z", Eigen::Vector3d::UnitZ()},
                                                              {"plus-x", Eigen::Vector3d::UnitX()},
                                                              {"plus-y", Eigen::Vector3d::UnitY()},
                                                              {"skew", Eigen::Vector3d(1, 1, 0).normalized()}};
    for (const auto &[name, axis] : poses) {
        const imualign::PoseView view = imualign::poseView(g, *imualign::poseFor(g, axis));
        const QString path = out.filePath(QStringLiteral("pose-%1.png").arg(QLatin1String(name)));
        if (!posePicture(view, imualign::ui::OperatorText::poseLabels(view)).save(path)) {
            std::fprintf(stderr, "cannot write %s\n", qPrintable(path));
            return 1;
        }
    }
    std::printf("wrote %s/pose-{plus-z,plus-x,plus-y,skew}.png\n", qPrintable(out.path()));
    return 0;
}

}  // namespace

int main(int argc, char **argv)
{
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);
    if (argc < 2) {
        std::fprintf(stderr, "usage: render_orientation_pictures OUT_DIR\n");
        return 2;
    }
    const QDir out(QString::fromLocal8Bit(argv[1]));
    QDir().mkpath(out.path());
    for (const Mount &m : kMounts) {
        const QString path = out.filePath(QStringLiteral("%1.png").arg(QLatin1String(m.file)));
        if (!draw(m).save(path)) {
            std::fprintf(stderr, "cannot write %s\n", qPrintable(path));
            return 1;
        }
    }
    std::printf("wrote %s/{plus,minus}-{x,y,z}.png\n", qPrintable(out.path()));
    if (argc > 2 && QLatin1String(argv[2]) == QLatin1String("--poses"))
        return writePoses(out);
    return 0;
}
