#pragma once
// The drawing program of the orientation pictures (QPainter only, no
// widgets): the palette, the isometric view, the table, arrows and labels the
// mount pictures are made of (resources/orientation/*.png, drawn by
// tests/ui/render_orientation_pictures with these functions), and the picture
// of the fixture on a two-axis table for a window's pose, drawn live from the
// pose the engine reports (EngineEvent::pose): any pose a station's geometry
// and a profile's axis vectors give, not only the built-in profile's.

#include "imualign/core/table_geometry.h"

#include <QColor>
#include <QImage>
#include <QPointF>
#include <QString>

#include <cmath>

class QPainter;

namespace imualign::ui::drawing {

// Screen directions of the world axes: L (front left), R (front right), U (up).
// L x R = U is right-handed in this view (from the front, above the table).
inline const QPointF kL(-std::cos(M_PI / 6), std::sin(M_PI / 6));
inline const QPointF kR(std::cos(M_PI / 6), std::sin(M_PI / 6));
inline const QPointF kU(0, -1);
inline const QColor kInk(0x10, 0x2a, 0x43);    // captions
inline const QColor kSpin(0x33, 0x4e, 0x68);   // the rotation axis and its spin arrow

// The fixture axes' colours: x red, y green, z blue (index 0, 1, 2).
QColor axisColor(int axis);
// A base-frame vector (picture units) on the screen: x along L, y along R, z along U.
QPointF project(const Eigen::Vector3d &v);

// An arrow from `from` to `to`, its head filled.
void arrow(QPainter &p, QPointF from, QPointF to, const QColor &c, double width);
// Bold text centred at `at` on a white rounded plate.
void label(QPainter &p, QPointF at, const QString &text, const QColor &c, int px);
// The white rounded card every picture is drawn on.
void card(QPainter &p, int width, int height);
// The rate table's top: an isometric disc of radius rx centred at c, with its edge.
void tableDisc(QPainter &p, QPointF c, double rx);

// The words a pose picture shows (the caller translates them): the caption
// (what the fixture turns about, e.g. "about +X"), and the two axes' names
// with their state ("outer axis", "inner axis held at 315°").
struct PoseLabels {
    QString caption;
    QString outer;
    QString inner;
};

// The fixture block on the two-axis table as the pose has it (PoseView:
// the held axis at its position, the turning one at 0 deg), its axes
// labelled, the turning axis with its spin arrow; 440 x 360 (shown at half size).
QImage posePicture(const PoseView &view, const PoseLabels &labels);

}  // namespace imualign::ui::drawing
