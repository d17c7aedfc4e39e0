#pragma once
// Live plots of a run: per unit the gyro rates (x, y, z) and the rate
// table's measured rate over the last seconds, from a devices::LiveTrace
// (decimated on the engine's side). LivePlotPanel pulls one snapshot per
// tick of its timer (at most 25 Hz, only while shown) and repaints only when
// the trace changed: never a signal or a repaint per sample. A click on a
// plot shows that unit alone, another click the grid again.

#include "imualign/devices/live_trace.h"

#include <QPixmap>
#include <QStringList>
#include <QWidget>

#include <memory>
#include <vector>

class QGridLayout;
class QLabel;
class QTimer;

namespace imualign::ui {

// One unit's plot: paints the series it was given, nothing else.
class LivePlot : public QWidget {
    Q_OBJECT
public:
    explicit LivePlot(int slot, QWidget *parent = nullptr);
    void setTitle(const QString &title);
    // unit may be null (no data yet); times relative to end_ns, in seconds.
    void setData(const devices::LiveSeries *unit, const devices::LiveSeries *table, double bucket_s, std::int64_t end_ns,
                 double span_s);
    int slot() const { return slot_; }
    int paintCount() const { return paints_; }
    QSize minimumSizeHint() const override { return {160, 110}; }

signals:
    void clicked(int slot);

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;

private:
    int slot_;
    QString title_;
    devices::LiveSeries unit_;
    devices::LiveSeries table_;
    double bucket_s_ = 0.02;
    std::int64_t end_ns_ = 0;
    double span_s_ = 30;
    int paints_ = 0;
    // The cached frame and what it was drawn for.
    void drawFrame(double scale, bool small);
    QPixmap frame_;
    QSize frame_size_;
    double frame_scale_ = 0;
    double frame_span_s_ = 0;
    QString frame_title_;
    QRectF area_;
};

class LivePlotPanel : public QWidget {
    Q_OBJECT
public:
    explicit LivePlotPanel(QWidget *parent = nullptr);

    // A new run's trace and its units' serials (slot order); null clears.
    void setTrace(std::shared_ptr<const devices::LiveTrace> trace, const QStringList &serials);
    // Stops pulling (the bench's "plots off"); the panel stays as it is.
    void setLive(bool live);
    void setRefreshIntervalMs(int ms);
    std::shared_ptr<const devices::LiveTrace> trace() const { return trace_; }
    void setSpanS(double span_s);

    // For tests and the bench.
    int redrawCount() const { return redraws_; }               // refreshes that repainted the plots
    const devices::LiveSnapshot &lastSnapshot() const { return snapshot_; }
    std::vector<LivePlot *> plots() const { return plots_; }
    bool refreshNow();                                          // one tick now; true when it repainted

private:
    void rebuild(const QStringList &serials);
    void tick();
    void select(int slot);

    std::shared_ptr<const devices::LiveTrace> trace_;
    devices::LiveSnapshot snapshot_;
    std::uint64_t shown_version_ = 0;
    double span_s_ = 30;
    bool live_ = true;
    int redraws_ = 0;
    int selected_ = -1;
    QTimer *timer_ = nullptr;
    QGridLayout *grid_ = nullptr;
    QLabel *table_rate_ = nullptr;
    QLabel *legend_ = nullptr;
    std::vector<LivePlot *> plots_;
};

}  // namespace imualign::ui
