#pragma once
// The operator view's soak panel (a thermal run, docs/chamber.md): while the
// chamber goes to a set point and the units soak, a plot of the chamber air
// and each unit's own temperature over the soak against the rule's band (set
// point +- chamber tolerance, shaded; the set point dashed), the time left to
// the soak's timeout, and what holds the step: the air outside the band, or
// the units whose temperature still changes faster than the rule allows
// (they lag the chamber). Fed only by the engine's Soak events (the view
// passes them on); it computes nothing of the rule itself.

#include "imualign/core/run_engine.h"

#include <QFrame>
#include <QPointF>
#include <QStringList>
#include <QVector>
#include <QWidget>

#include <vector>

class QLabel;
class QPainter;

namespace imualign::ui {

// The plot: x the soak's time (s from its start), y deg C.
class SoakPlot : public QWidget {
    Q_OBJECT
public:
    explicit SoakPlot(QWidget *parent = nullptr);

    // A new soak (set point): the traces start again; names label the units' traces (slot order).
    void reset(const QStringList &unit_names);
    // One Soak event: a point on the chamber's trace and on each unit's
    // (a NaN reading leaves a gap), the band and set point from the event.
    void add(const EngineEvent &soak);
    // The run's failed units (UnitFailed events): they left the rule and hold nothing.
    void setFailed(const QVector<int> &failed);

    double setPointC() const { return set_point_c_; }
    double bandLowC() const { return set_point_c_ - tolerance_c_; }
    double bandHighC() const { return set_point_c_ + tolerance_c_; }
    // (elapsed s, deg C); a NaN y is a gap. At most kMaxPoints each (older halves thinned).
    const QVector<QPointF> &chamberTrace() const { return chamber_; }
    int unitTraces() const { return int(units_.size()); }
    const QVector<QPointF> &unitTrace(int slot) const { return units_.at(std::size_t(slot)); }
    // The slots holding the step at the last event: not failed and not stable (also without a reading).
    const QVector<int> &holding() const { return holding_; }
    QRectF plotRect() const;
    // Where (soak time s, deg C) is drawn now, in widget pixels.
    QPointF toPixel(double t_s, double c) const;
    static constexpr int kMaxPoints = 2000;

protected:
    void paintEvent(QPaintEvent *) override;

private:
    struct Range {
        double x0, x1, y0, y1;
    };
    Range range() const;
    void drawTrace(QPainter &p, const QVector<QPointF> &trace, const Range &r, const QColor &c, double width) const;

    QStringList names_;
    double set_point_c_ = 0, tolerance_c_ = 0, stable_for_s_ = 0;
    QVector<QPointF> chamber_;
    std::vector<QVector<QPointF>> units_;
    QVector<int> holding_;
    QVector<int> failed_;
};

// The panel: headline, plot, time left and what holds the step.
class SoakPanel : public QFrame {
    Q_OBJECT
public:
    explicit SoakPanel(QWidget *parent = nullptr);

    // A thermal run starts: the units' names ("Slot 1 · SN") for the traces.
    void startRun(const QStringList &unit_names);
    void showSoak(const EngineEvent &soak);
    void unitFailed(int slot);  // a UnitFailed event

    SoakPlot *plot() const { return plot_; }
    QString headline() const;
    QString timeText() const;     // "12:30 left of 2:00:00 (the soak's timeout)"
    QString holdingText() const;  // "Holding the step: Slot 2 · SN … changes 0.35 °C/min (limit 0.10)"

private:
    QStringList names_;
    QVector<int> failed_;
    int step_ = -1;
    QLabel *headline_ = nullptr;
    SoakPlot *plot_ = nullptr;
    QLabel *time_ = nullptr;
    QLabel *holding_ = nullptr;
};

}  // namespace imualign::ui
