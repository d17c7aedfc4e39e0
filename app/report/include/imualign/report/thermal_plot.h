#pragma once
// A thermal unit's models drawn against temperature (issue 21): for bias,
// scale error or misalignment, one series per component with the model's
// curve and the per-set-point estimates (standard uncertainty u; bars of
// U = kCoverageFactor u), the held-out point marked open. The certificate
// (report_thermal.cpp, on a PDF page in points) and the GUI's engineering
// view (ui/thermal_page.cpp, on a widget in pixels) draw the same plot
// through a PlotCanvas. QtGui only.
//
// Units: temperature deg C; bias deg/s; scale error ppm; angles deg (of M,
// before correction, as decomposeResponse gives them).

#include "imualign/core/thermal_result.h"

#include <QColor>
#include <QFont>
#include <QPointF>
#include <QRectF>
#include <QString>

#include <vector>

class QPainter;

namespace imualign::report {

enum class ThermalQuantity { Bias, Scale, Angle };

struct ThermalMarker {
    double t_c = 0, value = 0, u = 0;  // temperature, value, standard uncertainty
    bool held_out = false;
};

struct ThermalSeries {
    QString name;                      // "bias x", "gyro x" (scale error), "phi_xy"
    QColor color;
    std::vector<QPointF> curve;        // (temperature, value) on the model; empty without a model
    std::vector<ThermalMarker> points; // the set points with an estimate, in step order
};

// Bias: 3 series (x y z); Scale: 3 (gyro x y z); Angle: 6 (phi_xy xz yx yz zx zy).
// The curve spans the estimates' and the model's fitted range in 49 points.
std::vector<ThermalSeries> thermalSeries(const UnitThermal &thermal, ThermalQuantity quantity);

// Where the plot draws: lengths in the canvas's units (PDF points, widget pixels).
class PlotCanvas {
public:
    virtual ~PlotCanvas() = default;
    virtual QFont font(double size) const = 0;
    virtual void text(const QRectF &r, int flags, const QString &s, const QFont &f, const QColor &c) = 0;
    virtual void line(const QPointF &a, const QPointF &b, double width, const QColor &c) = 0;
    virtual void polyline(const std::vector<QPointF> &points, double width, const QColor &c) = 0;
    virtual void fill(const QRectF &r, const QColor &c) = 0;
    virtual void frame(const QRectF &r, double width, const QColor &c) = 0;
};

// A canvas over a QPainter in its own coordinates (a widget's pixels); fonts
// are `base` at the given point size.
class PainterCanvas final : public PlotCanvas {
public:
    PainterCanvas(QPainter &painter, const QFont &base) : p_(painter), base_(base) {}
    QFont font(double size) const override;
    void text(const QRectF &r, int flags, const QString &s, const QFont &f, const QColor &c) override;
    void line(const QPointF &a, const QPointF &b, double width, const QColor &c) override;
    void polyline(const std::vector<QPointF> &points, double width, const QColor &c) override;
    void fill(const QRectF &r, const QColor &c) override;
    void frame(const QRectF &r, double width, const QColor &c) override;

private:
    QPainter &p_;
    QFont base_;
};

// The mapping of a drawn plot: data ranges (rounded to ticks) onto `plot`.
struct ThermalAxes {
    QRectF plot;
    double x0 = 0, x1 = 1, y0 = 0, y1 = 1, xs = 1, ys = 1;  // ranges and tick steps
    double X(double t_c) const { return plot.left() + (t_c - x0) / (x1 - x0) * plot.width(); }
    double Y(double v) const { return plot.bottom() - (v - y0) / (y1 - y0) * plot.height(); }
};

struct ThermalPlotText {
    QString x_label;   // "temperature (deg C)"
    QString note;      // under the legend: what line, filled, open and bars mean
};

// Grid with tick labels, each series' curve, estimates with bars (filled:
// fitted, open: held out) and the legend on the right, in `box`. scale
// multiplies every length and font size (1: the certificate's points).
ThermalAxes drawThermalPlot(PlotCanvas &canvas, const QRectF &box, const std::vector<ThermalSeries> &series,
                            const ThermalPlotText &text, double scale = 1);

}  // namespace imualign::report
