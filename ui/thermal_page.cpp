#include "imualign/ui/thermal_page.h"

#include "calc_field.h"

#include "imualign/core/numbering.h"
#include "imualign/core/run_engine.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace imualign::ui {
namespace {

// The drawing's lengths are the certificate's points times this (its fonts 6.5 pt -> 9.75 pt).
constexpr double kScale = 1.5;

QString fixed(double v, int decimals) { return QString::number(v, 'f', decimals); }

}  // namespace

ThermalModelPlot::ThermalModelPlot(const QString &title, QWidget *parent) : QWidget(parent), title_(title)
{
    setMinimumHeight(120);  // three of them on the page: the window keeps its smallest size
    setAttribute(Qt::WA_OpaquePaintEvent);
}

void ThermalModelPlot::setSeries(std::vector<report::ThermalSeries> series, const QString &empty_text)
{
    series_ = std::move(series);
    empty_ = empty_text;
    axes_.reset();
    update();
}

void ThermalModelPlot::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), Qt::white);
    p.setRenderHint(QPainter::Antialiasing);
    QFont f = font();
    f.setPointSizeF(10);
    f.setBold(true);
    p.setFont(f);
    p.setPen(QColor(0x1f, 0x3a, 0x5f));
    p.drawText(QRectF(8, 4, width() - 16, 20), Qt::AlignLeft | Qt::AlignVCenter, title_);
    const bool any = std::any_of(series_.begin(), series_.end(), [](const report::ThermalSeries &s) { return !s.points.empty() || !s.curve.empty(); });
    if (!any) {
        f.setBold(false);
        p.setFont(f);
        p.setPen(QColor(0x52, 0x60, 0x6d));
        p.drawText(rect(), Qt::AlignCenter, empty_);
        return;
    }
    report::PainterCanvas canvas(p, font());
    axes_ = report::drawThermalPlot(canvas, QRectF(8, 26, width() - 16, height() - 30), series_,
                                    {tr("temperature (°C)"), tr("line: model; filled: fitted; open: held out; bars: U (k = 2)")}, kScale);
}

ThermalPage::ThermalPage(QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("thermalPage"));
    setAttribute(Qt::WA_StyledBackground);
    setStyleSheet(engineeringPageStyleSheet());
    auto *root = new QVBoxLayout(this);
    root->setContentsMargins(18, 14, 18, 14);
    root->setSpacing(8);
    auto *header = new QHBoxLayout;
    auto *titles = new QVBoxLayout;
    titles->setSpacing(2);
    auto *title = new QLabel(tr("Calibration over temperature"), this);
    title->setObjectName(QStringLiteral("pageTitle"));
    summary_ = new QLabel(this);
    summary_->setObjectName(QStringLiteral("pageSubtitle"));
    summary_->setWordWrap(true);
    titles->addWidget(title);
    titles->addWidget(summary_);
    header->addLayout(titles, 1);
    auto *unit_label = new QLabel(tr("Unit"), this);
    unit_label->setObjectName(QStringLiteral("fieldLabel"));
    unit_ = new QComboBox(this);
    unit_->setObjectName(QStringLiteral("thermalUnit"));
    unit_->setMinimumWidth(220);
    unit_label->setBuddy(unit_);
    header->addWidget(unit_label, 0, Qt::AlignTop);
    header->addWidget(unit_, 0, Qt::AlignTop);
    root->addLayout(header);
    const QString titles_of[3] = {tr("Bias against temperature (deg/s)"), tr("Scale error against temperature (ppm)"),
                                  tr("Misalignment against temperature (deg)")};
    const char *names[3] = {"thermalBiasPlot", "thermalScalePlot", "thermalAnglePlot"};
    for (int k = 0; k < 3; ++k) {
        plots_[k] = new ThermalModelPlot(titles_of[k], this);
        plots_[k]->setObjectName(QLatin1String(names[k]));
        root->addWidget(plots_[k], 1);
    }
    connect(unit_, &QComboBox::currentIndexChanged, this, [this](int) { refresh(); });
    refresh();
}

void ThermalPage::showRun(const RunReport &report)
{
    std::vector<Entry> entries;
    for (const UnitAnalysis &a : report.units)
        if (a.thermal)
            entries.push_back({tr("slot %1 · %2").arg(slotNumber(a.slot)).arg(QString::fromStdString(a.serial)), *a.thermal});
    if (entries.empty())
        return;
    entries_ = std::move(entries);
    const QSignalBlocker block(unit_);
    unit_->clear();
    for (const Entry &e : entries_)
        unit_->addItem(e.label);
    unit_->setCurrentIndex(0);
    refresh();
}

void ThermalPage::selectUnit(int index) { unit_->setCurrentIndex(index); }

QString ThermalPage::summaryText() const { return summary_->text(); }

// The selected unit's plots and the line on its model and held-out check.
void ThermalPage::refresh()
{
    const int k = unit_->currentIndex();
    if (k < 0 || k >= int(entries_.size())) {
        summary_->setText(tr("No thermal run yet: the models of a run with a chamber show here when it ends."));
        for (ThermalModelPlot *p : plots_)
            p->setSeries({}, tr("No thermal run yet"));
        return;
    }
    const UnitThermal &t = entries_[std::size_t(k)].thermal;
    const report::ThermalQuantity q[3] = {report::ThermalQuantity::Bias, report::ThermalQuantity::Scale, report::ThermalQuantity::Angle};
    for (int i = 0; i < 3; ++i) {
        std::vector<report::ThermalSeries> s = report::thermalSeries(t, q[i]);
        for (std::size_t c = 0; c < s.size() && i < 2; ++c)  // "bias x", "gyro x" in the GUI's language; phi_xy is a symbol
            s[c].name = (i == 0 ? tr("bias %1") : tr("gyro %1")).arg(QChar("xyz"[c]));
        plots_[i]->setSeries(std::move(s), tr("No estimate at any set point"));
    }
    QStringList parts;
    if (t.model)
        parts << tr("Model: order %1, fitted over %2 to %3 °C").arg(t.model->order).arg(fixed(t.model->t_min_c, 1), fixed(t.model->t_max_c, 1));
    else
        parts << tr("No model: %1").arg(QString::fromStdString(t.model_problem));
    if (t.held_out)
        parts << tr("held out at %1 °C: largest |estimate − model| / u %2").arg(fixed(t.held_out->temperature_c, 1), fixed(t.held_out->max_abs_normalized, 2));
    if (t.held_out_residual_deg)
        parts << tr("residual misalignment after compensation %1 deg").arg(fixed(*t.held_out_residual_deg, 5));
    int flagged = 0;
    for (const UnitThermalPoint &p : t.points)
        flagged += p.sensor_flagged ? 1 : 0;
    if (flagged)
        parts << tr("sensor disagrees with the chamber at %n set point(s)", nullptr, flagged);
    summary_->setText(parts.join(QStringLiteral("  ·  ")));
}

}  // namespace imualign::ui
