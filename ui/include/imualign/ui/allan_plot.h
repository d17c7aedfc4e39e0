#pragma once
// Log-log Allan deviation plot (QPainter, no QtCharts): curves with their
// confidence bars, the fitted noise-term lines (angle random walk, bias
// instability, rate random walk, dashed, and their sum, dotted, as the
// `imualign adev --plot` PNG), decade grid and labels, a legend, vertical
// markers for chosen averaging times and horizontal levels (a noise limit).
// Deviations in deg/s, tau in seconds (the units of `imualign adev`).
//
// Without a curve it shows its empty message ("No static capture yet").
// The mapping from (tau, deviation) to pixels is public so a test can check
// where a marker is drawn.

#include "imualign/core/allan_noise.h"
#include "imualign/core/allan_types.h"

#include <QColor>
#include <QFont>
#include <QRectF>
#include <QString>
#include <QWidget>

#include <optional>
#include <vector>

class QPainter;

namespace imualign {
struct StaticNoise;
}

namespace imualign::ui {

struct AllanSeries {
    QString label;                      // "gyro x"
    QString detail;                     // second legend line, e.g. "ARW 0.300 deg/sqrt(h)"
    QColor color;
    std::vector<DevPoint> points;       // dev, ci_lo, ci_hi in deg/s; points with n < 2 or dev <= 0 are skipped
    std::optional<NoiseTerms> terms;    // its fitted model lines are drawn when terms->fit is set
    bool line_only = false;             // a model line: no dots, no bars
};

struct AllanMarker {
    double tau_s = 0;
    QString label;                      // "2.000 s at 180 deg/s"
};

struct AllanLevel {
    double dev_dps = 0;
    QString label;                      // "limit 62.83 deg/h"
};

class AllanPlot : public QWidget {
    Q_OBJECT
public:
    explicit AllanPlot(QWidget *parent = nullptr);

    // The three gyros of a static capture, coloured x/y/z, with their fits.
    void setStaticNoise(const StaticNoise &noise);
    void setSeries(std::vector<AllanSeries> series);
    void setMarkers(std::vector<AllanMarker> markers);
    void setLevels(std::vector<AllanLevel> levels);
    void setTitle(const QString &title);
    // Drops the curves, markers and levels and shows `message`.
    void clear(const QString &message = QString());

    bool hasData() const;
    QString emptyMessage() const { return empty_message_; }
    const std::vector<AllanSeries> &series() const { return series_; }
    const std::vector<AllanMarker> &markers() const { return markers_; }
    const std::vector<AllanLevel> &levels() const { return levels_; }

    // Geometry at the widget's current size: the plot area, the decade range
    // shown (log10 of tau and of the deviation) and the mapping.
    QRectF plotRect() const;
    double log10TauMin() const { return axes().lx0; }
    double log10TauMax() const { return axes().lx1; }
    double xForTau(double tau_s) const;
    double yForDev(double dev_dps) const;
    // Where each marker's line is drawn, in widget pixels (markers() order).
    std::vector<double> markerXs() const;

    static QColor gyroColor(int gyro);
    static QColor markerColor();

    QSize sizeHint() const override { return {900, 480}; }
    QSize minimumSizeHint() const override { return {360, 240}; }

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    struct Axes {
        double lx0 = -3, lx1 = 2, ly0 = -4, ly1 = -1;
        bool valid = false;
    };
    Axes axes() const;
    // The axes and the plot's rectangle: where a tau and a deviation land.
    struct Frame {
        Axes a;
        QRectF plot;
        double x(double tau_s) const;
        double y(double dev) const;
    };
    void paintGrid(QPainter &p, const Frame &f) const;
    void paintModels(QPainter &p, const Frame &f) const;
    void paintSeries(QPainter &p, const Frame &f) const;
    void paintMarkers(QPainter &p, const Frame &f) const;
    void paintLegend(QPainter &p, const QRectF &plot, const QFont &base) const;
    QRectF plotRectFor(const QSizeF &size) const;

    std::vector<AllanSeries> series_;
    std::vector<AllanMarker> markers_;
    std::vector<AllanLevel> levels_;
    QString title_;
    QString empty_message_;
};

}  // namespace imualign::ui
