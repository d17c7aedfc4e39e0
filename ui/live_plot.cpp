#include "imualign/ui/live_plot.h"

#include "imualign/devices/imu_reader.h"

#include "plot_ticks.h"

#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace imualign::ui {
namespace {

const QColor kAxisColor[3] = {QColor(0xd6, 0x45, 0x45), QColor(0x1b, 0x87, 0x3f), QColor(0x26, 0x80, 0xc2)};
const QColor kTableColor(0x9f, 0xb3, 0xc8);  // a wide grey band under the gyro lines
const QColor kGridColor(0xe4, 0xe9, 0xf0);
const QColor kTextColor(0x52, 0x60, 0x6d);

QString fmtRate(double v)
{
    return std::abs(v) >= 10 || v == std::round(v) ? QString::number(v, 'f', 0) : QString::number(v, 'g', 2);
}

}  // namespace

LivePlot::LivePlot(int slot, QWidget *parent) : QWidget(parent), slot_(slot)
{
    setObjectName(QStringLiteral("livePlot%1").arg(slot));
    setAttribute(Qt::WA_OpaquePaintEvent);
    setCursor(Qt::PointingHandCursor);
    setToolTip(tr("Click: this unit alone / all units"));
}

void LivePlot::setTitle(const QString &title)
{
    title_ = title;
    update();
}

void LivePlot::setData(const devices::LiveSeries *unit, const devices::LiveSeries *table, double bucket_s, std::int64_t end_ns,
                       double span_s)
{
    if (unit)
        unit_ = *unit;
    else
        unit_.buckets.clear();
    if (table)
        table_ = *table;
    else
        table_.buckets.clear();
    bucket_s_ = bucket_s;
    end_ns_ = end_ns;
    span_s_ = span_s;
    update();
}

void LivePlot::mousePressEvent(QMouseEvent *event)
{
    if (event->button() == Qt::LeftButton)
        emit clicked(slot_);
    QWidget::mousePressEvent(event);
}

// The frame (background, title, grid, tick labels) depends only on the
// size and the scale: drawn once into a pixmap, reused by every repaint,
// which then draws only the data (text is the dear part of a paint).
void LivePlot::paintEvent(QPaintEvent *)
{
    ++paints_;
    // Symmetric scale over what is shown (table included), at least +-1 deg/s.
    double peak = 0;
    for (const devices::LiveBucket &b : unit_.buckets)
        for (int c = 0; c < 3; ++c)
            peak = std::max({peak, std::abs(double(b.min[c])), std::abs(double(b.max[c]))});
    for (const devices::LiveBucket &b : table_.buckets)
        peak = std::max({peak, std::abs(double(b.min[0])), std::abs(double(b.max[0]))});
    const double scale = detail::niceCeil(std::max(1.0, peak * 1.05));
    const bool small = height() < 170 || width() < 260;

    if (frame_.isNull() || frame_size_ != size() || frame_scale_ != scale || frame_span_s_ != span_s_ || frame_title_ != title_)
        drawFrame(scale, small);
    QPainter p(this);
    p.drawPixmap(0, 0, frame_);

    const QRectF area = area_;
    const auto yOf = [&](double v) { return area.center().y() - v / scale * area.height() / 2; };
    const double end_s = double(end_ns_) * 1e-9;
    const auto xOf = [&](double t_s) { return area.right() - (end_s - t_s) / span_s_ * area.width(); };
    p.setClipRect(area.adjusted(1, 1, -1, -1));
    // Min and max of each bucket as a zigzag: the band the samples covered.
    // Aliased lines: at one bucket per pixel column antialiasing buys little
    // and costs most of the paint.
    QPolygonF line;
    const auto band = [&](const devices::LiveSeries &s, int c) -> const QPolygonF & {
        line.resize(qsizetype(2 * s.buckets.size()));
        qsizetype i = 0;
        for (const devices::LiveBucket &b : s.buckets) {
            const double x = xOf((double(b.index) + 0.5) * bucket_s_);
            line[i++] = QPointF(x, yOf(b.min[c]));
            line[i++] = QPointF(x, yOf(b.max[c]));
        }
        return line;
    };
    if (!table_.buckets.empty()) {
        p.setPen(QPen(kTableColor, small ? 5 : 7, Qt::SolidLine, Qt::FlatCap, Qt::BevelJoin));
        p.drawPolyline(band(table_, 0));
    }
    for (int c = 0; c < 3 && !unit_.buckets.empty(); ++c) {
        p.setPen(QPen(kAxisColor[c], small ? 1 : 2));
        p.drawPolyline(band(unit_, c));
    }
    p.setClipping(false);
    if (unit_.buckets.empty()) {
        p.setPen(kTextColor);
        p.drawText(area, Qt::AlignCenter, tr("no data yet"));
    }
}

void LivePlot::drawFrame(double scale, bool small)
{
    const qreal dpr = devicePixelRatioF();
    frame_ = QPixmap(size() * dpr);
    frame_.setDevicePixelRatio(dpr);
    frame_size_ = size();
    frame_scale_ = scale;
    frame_span_s_ = span_s_;
    frame_title_ = title_;
    QPainter p(&frame_);
    p.fillRect(rect(), Qt::white);
    QFont f = font();
    f.setPixelSize(small ? 12 : 14);
    const QFontMetrics fm(f);
    QFont tf = f;
    tf.setBold(true);
    tf.setPixelSize(small ? 13 : 17);
    p.setFont(tf);
    p.setPen(QColor(0x10, 0x2a, 0x43));
    const int title_h = QFontMetrics(tf).height();
    p.drawText(QRect(4, 0, width() - 8, title_h), Qt::AlignLeft | Qt::AlignVCenter, title_);
    p.setFont(f);

    const int left = fm.horizontalAdvance(QStringLiteral("-500")) + 8;
    const int bottom = fm.height() + 4;
    area_ = QRectF(left, title_h + 4, std::max(10, width() - left - 8), std::max(10, height() - title_h - 4 - bottom));
    const QRectF area = area_;
    const auto yOf = [&](double v) { return area.center().y() - v / scale * area.height() / 2; };

    // Grid: 0, +-scale/2, +-scale; time every 10 s (5 s for short spans).
    const int divisions = area.height() > 120 ? 4 : 2;
    for (int i = 0; i <= divisions; ++i) {
        const double v = scale - 2 * scale * i / divisions;
        const double y = yOf(v);
        p.setPen(QPen(i == divisions / 2 ? QColor(0xbc, 0xcc, 0xdc) : kGridColor, 1));
        p.drawLine(QPointF(area.left(), y), QPointF(area.right(), y));
        p.setPen(kTextColor);
        p.drawText(QRectF(0, y - fm.height() / 2.0, left - 4, fm.height()), Qt::AlignRight | Qt::AlignVCenter, fmtRate(v));
    }
    const double step_s = span_s_ > 20 ? 10 : 5;
    for (double ago = 0; ago <= span_s_ + 1e-9; ago += step_s) {
        const double x = area.right() - ago / span_s_ * area.width();
        p.setPen(QPen(kGridColor, 1));
        p.drawLine(QPointF(x, area.top()), QPointF(x, area.bottom()));
        p.setPen(kTextColor);
        const QString label = ago == 0 ? tr("now") : tr("−%1 s").arg(ago, 0, 'f', 0);
        const int w = fm.horizontalAdvance(label);
        p.drawText(QPointF(std::max(area.left(), std::min(x - w / 2.0, area.right() - w)), area.bottom() + fm.ascent() + 2), label);
    }
    p.setPen(QPen(QColor(0xbc, 0xcc, 0xdc), 1));
    p.drawRect(area);
}

LivePlotPanel::LivePlotPanel(QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("livePlots"));
    auto *root = new QVBoxLayout(this);
    root->setContentsMargins(0, 0, 0, 0);
    root->setSpacing(6);
    auto *head = new QHBoxLayout;
    auto *title = new QLabel(tr("LIVE RATES  <span style='font-weight:400; letter-spacing:0px'>°/s, last 30 s</span>"), this);
    title->setObjectName(QStringLiteral("panelTitle"));
    head->addWidget(title);
    head->addSpacing(16);
    legend_ = new QLabel(this);
    legend_->setObjectName(QStringLiteral("liveLegend"));
    legend_->setStyleSheet(QStringLiteral("font-size: 13pt; color: #334e68;"));
    legend_->setText(tr("<span style='color:%1'>━━</span> gyro x &nbsp; <span style='color:%2'>━━</span> gyro y &nbsp; "
                        "<span style='color:%3'>━━</span> gyro z &nbsp; <span style='color:%4; font-weight:900'>██</span> table")
                         .arg(kAxisColor[0].name(), kAxisColor[1].name(), kAxisColor[2].name(), kTableColor.name()));
    head->addWidget(legend_);
    head->addStretch(1);
    table_rate_ = new QLabel(this);
    table_rate_->setObjectName(QStringLiteral("liveTableRate"));
    table_rate_->setStyleSheet(QStringLiteral("font-size: 15pt; font-weight: 700; color: #243b53;"));
    head->addWidget(table_rate_);
    root->addLayout(head);
    grid_ = new QGridLayout;
    grid_->setSpacing(8);
    root->addLayout(grid_, 1);
    timer_ = new QTimer(this);
    timer_->setInterval(40);  // at most 25 refreshes a second
    connect(timer_, &QTimer::timeout, this, &LivePlotPanel::tick);
    timer_->start();
}

void LivePlotPanel::setLive(bool live)
{
    live_ = live;
    if (live)
        timer_->start();
    else
        timer_->stop();
}

void LivePlotPanel::setRefreshIntervalMs(int ms) { timer_->setInterval(std::max(40, ms)); }

void LivePlotPanel::setSpanS(double span_s) { span_s_ = std::clamp(span_s, 5.0, 60.0); }

void LivePlotPanel::setTrace(std::shared_ptr<const devices::LiveTrace> trace, const QStringList &serials)
{
    trace_ = std::move(trace);
    shown_version_ = 0;
    snapshot_ = devices::LiveSnapshot();
    rebuild(serials);
    table_rate_->setText(trace_ ? tr("Table —") : QString());
}

void LivePlotPanel::rebuild(const QStringList &serials)
{
    for (LivePlot *p : plots_)
        delete p;
    plots_.clear();
    selected_ = -1;
    const int n = int(serials.size());
    const int cols = n <= 4 ? std::max(1, n) : n <= 8 ? 4 : 8;
    for (int k = 0; k < n; ++k) {
        auto *plot = new LivePlot(k, this);
        plot->setTitle(tr("Slot %1 · %2").arg(k + 1).arg(serials[k]));
        connect(plot, &LivePlot::clicked, this, &LivePlotPanel::select);
        grid_->addWidget(plot, k / cols, k % cols);
        plots_.push_back(plot);
    }
}

void LivePlotPanel::select(int slot)
{
    selected_ = selected_ == slot ? -1 : slot;
    for (LivePlot *p : plots_)
        p->setVisible(selected_ < 0 || p->slot() == selected_);
}

void LivePlotPanel::tick()
{
    if (live_ && isVisible())
        refreshNow();
}

bool LivePlotPanel::refreshNow()
{
    if (!trace_ || trace_->version() == shown_version_)
        return false;
    int widest = 0;
    for (LivePlot *p : plots_)
        if (p->isVisible())
            widest = std::max(widest, p->width());
    snapshot_ = trace_->snapshot(devices::monotonicNs(), span_s_, std::clamp(widest, 60, 1200));
    shown_version_ = snapshot_.version;
    const devices::LiveSeries *table = snapshot_.table.buckets.empty() ? nullptr : &snapshot_.table;
    for (LivePlot *p : plots_) {
        const std::size_t k = std::size_t(p->slot());
        if (p->isVisible())
            p->setData(k < snapshot_.units.size() ? &snapshot_.units[k] : nullptr, table, snapshot_.bucket_s, snapshot_.end_ns, span_s_);
    }
    if (table) {
        const devices::LiveBucket &b = snapshot_.table.buckets.back();
        table_rate_->setText(tr("Table %1 °/s").arg(0.5 * (b.min[0] + b.max[0]), 0, 'f', 1));
    }
    ++redraws_;
    return true;
}

}  // namespace imualign::ui
