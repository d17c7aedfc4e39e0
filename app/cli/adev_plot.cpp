#include "adev_plot.h"

#include <QImage>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <limits>

namespace imualign::cli {

namespace {

const QColor kColors[] = {QColor(31, 119, 180), QColor(214, 39, 40), QColor(44, 160, 44), QColor(148, 103, 189)};

}  // namespace

bool writeDeviationPlot(const QString &path, const std::vector<PlotChannel> &channels, const QString &title,
                        const QString &unit)
{
    const int W = 1200, H = 800, left = 110, right = 30, top = 60, bottom = 80;
    QImage img(W, H, QImage::Format_RGB32);
    img.fill(Qt::white);
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);

    double tmin = std::numeric_limits<double>::infinity(), tmax = 0, dmin = tmin, dmax = 0;
    for (const auto &c : channels)
        for (const DevPoint &pt : c.curve->points) {
            if (!(pt.dev > 0))
                continue;
            tmin = std::min(tmin, pt.tau_s);
            tmax = std::max(tmax, pt.tau_s);
            dmin = std::min(dmin, std::max(pt.ci_lo, pt.dev * 1e-3));
            dmax = std::max(dmax, pt.ci_hi);
        }
    if (!(tmax > 0) || !(dmax > 0))
        return false;
    const double lx0 = std::floor(std::log10(tmin)), lx1 = std::ceil(std::log10(tmax) + 1e-12);
    const double ly0 = std::floor(std::log10(dmin)), ly1 = std::ceil(std::log10(dmax) + 1e-12);
    const double sx = (W - left - right) / std::max(lx1 - lx0, 1.0);
    const double sy = (H - top - bottom) / std::max(ly1 - ly0, 1.0);
    auto X = [&](double tau) { return left + (std::log10(tau) - lx0) * sx; };
    auto Y = [&](double dev) { return H - bottom - (std::log10(dev) - ly0) * sy; };
    const QRectF plot(left, top, W - left - right, H - top - bottom);

    // Grid and decade labels.
    p.setPen(QPen(QColor(225, 225, 225), 1));
    for (double e = lx0; e <= lx1; ++e)
        for (int k = 1; k < 10; ++k) {
            const double v = std::pow(10.0, e) * k;
            if (std::log10(v) > lx1)
                break;
            p.setPen(QPen(k == 1 ? QColor(190, 190, 190) : QColor(235, 235, 235), 1));
            p.drawLine(QPointF(X(v), top), QPointF(X(v), H - bottom));
        }
    for (double e = ly0; e <= ly1; ++e)
        for (int k = 1; k < 10; ++k) {
            const double v = std::pow(10.0, e) * k;
            if (std::log10(v) > ly1)
                break;
            p.setPen(QPen(k == 1 ? QColor(190, 190, 190) : QColor(235, 235, 235), 1));
            p.drawLine(QPointF(left, Y(v)), QPointF(W - right, Y(v)));
        }
    p.setPen(Qt::black);
    p.drawRect(plot);
    QFont f = p.font();
    f.setPixelSize(15);
    p.setFont(f);
    for (double e = lx0; e <= lx1; ++e)
        p.drawText(QRectF(X(std::pow(10.0, e)) - 40, H - bottom + 6, 80, 20), Qt::AlignCenter,
                   QStringLiteral("1e%1").arg(static_cast<int>(e)));
    for (double e = ly0; e <= ly1; ++e)
        p.drawText(QRectF(5, Y(std::pow(10.0, e)) - 10, left - 12, 20), Qt::AlignRight | Qt::AlignVCenter,
                   QStringLiteral("1e%1").arg(static_cast<int>(e)));
    p.drawText(QRectF(left, H - 40, W - left - right, 24), Qt::AlignCenter, QStringLiteral("tau (s)"));
    p.save();
    p.translate(22, top + (H - top - bottom) / 2.0);
    p.rotate(-90);
    p.drawText(QRectF(-200, -12, 400, 24), Qt::AlignCenter, QStringLiteral("deviation (%1)").arg(unit));
    p.restore();
    f.setPixelSize(18);
    p.setFont(f);
    p.drawText(QRectF(left, 15, W - left - right, 30), Qt::AlignCenter, title);
    f.setPixelSize(14);
    p.setFont(f);

    p.setClipRect(plot);
    int ci = 0;
    int legend_y = top + 10;
    for (const auto &c : channels) {
        const QColor col = kColors[ci++ % 4];
        // Fitted noise-model lines (dashed), one per non-zero term, plus their sum.
        if (c.terms && c.terms->fit) {
            const NoiseModelFit &fit = *c.terms->fit;
            const double c2 = 2 * std::log(2.0) / M_PI;
            auto drawTerm = [&](auto fn, const QColor &lc, Qt::PenStyle style) {
                QPainterPath path;
                for (int i = 0; i <= 200; ++i) {
                    const double tau = std::pow(10.0, lx0 + (lx1 - lx0) * i / 200.0);
                    const double d = fn(tau);
                    if (!(d > 0))
                        continue;
                    const QPointF q(X(tau), Y(d));
                    if (path.elementCount() == 0)
                        path.moveTo(q);
                    else
                        path.lineTo(q);
                }
                p.setPen(QPen(lc, 1.5, style));
                p.drawPath(path);
            };
            const QColor light = col.lighter(150);
            if (fit.q_deg > 0)
                drawTerm([&](double t) { return std::sqrt(3.0) * fit.q_deg / t; }, light, Qt::DashLine);
            if (fit.n_dps_per_rt_hz > 0)
                drawTerm([&](double t) { return fit.n_dps_per_rt_hz / std::sqrt(t); }, light, Qt::DashLine);
            if (fit.b_dps > 0)
                drawTerm([&](double) { return std::sqrt(c2) * fit.b_dps; }, light, Qt::DashLine);
            if (fit.k_dps_per_rt_s > 0)
                drawTerm([&](double t) { return fit.k_dps_per_rt_s * std::sqrt(t / 3); }, light, Qt::DashLine);
            if (fit.r_dps_per_s > 0)
                drawTerm([&](double t) { return fit.r_dps_per_s * t / std::sqrt(2.0); }, light, Qt::DashLine);
            drawTerm([&](double t) {
                return std::sqrt(3 * fit.q_deg * fit.q_deg / (t * t) + fit.n_dps_per_rt_hz * fit.n_dps_per_rt_hz / t +
                                 c2 * fit.b_dps * fit.b_dps + fit.k_dps_per_rt_s * fit.k_dps_per_rt_s * t / 3 +
                                 fit.r_dps_per_s * fit.r_dps_per_s * t * t / 2);
            }, col.darker(120), Qt::DotLine);
        }
        // Points with confidence bars.
        p.setPen(QPen(col, 1.5));
        QPainterPath curve;
        for (const DevPoint &pt : c.curve->points) {
            if (!(pt.dev > 0))
                continue;
            const double x = X(pt.tau_s);
            if (pt.ci_hi > pt.ci_lo && pt.ci_lo > 0) {
                p.drawLine(QPointF(x, Y(pt.ci_lo)), QPointF(x, Y(pt.ci_hi)));
                p.drawLine(QPointF(x - 4, Y(pt.ci_lo)), QPointF(x + 4, Y(pt.ci_lo)));
                p.drawLine(QPointF(x - 4, Y(pt.ci_hi)), QPointF(x + 4, Y(pt.ci_hi)));
            }
            const QPointF q(x, Y(pt.dev));
            if (curve.elementCount() == 0)
                curve.moveTo(q);
            else
                curve.lineTo(q);
            p.setBrush(col);
            p.drawEllipse(q, 3.5, 3.5);
            p.setBrush(Qt::NoBrush);
        }
        p.drawPath(curve);
        p.setClipping(false);
        p.drawText(QPointF(W - right - 330, legend_y + 14), c.label);
        p.setPen(QPen(col, 3));
        p.drawLine(QPointF(W - right - 360, legend_y + 9), QPointF(W - right - 340, legend_y + 9));
        legend_y += 22;
        p.setClipRect(plot);
    }
    p.setClipping(false);
    p.setPen(Qt::darkGray);
    p.drawText(QRectF(left + 10, H - bottom - 26, 700, 20), Qt::AlignLeft,
               QStringLiteral("bars: confidence interval; dashed: fitted noise terms; dotted: their sum"));
    p.end();
    return img.save(path, "PNG");
}

}  // namespace imualign::cli
