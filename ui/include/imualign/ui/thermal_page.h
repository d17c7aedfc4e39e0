#pragma once
// The engineering view's thermal page (issue 21): a thermal run's models per
// unit, as the certificate draws them (report/thermal_plot.h, the same
// drawing): bias, scale error and misalignment against temperature, the
// fitted curves, the per-set-point estimates with their U = 2u bars and the
// held-out point open; under the unit selector the model's order and range
// and the held-out check. Fed by showRun() at the end of a run (the main
// window connects it to the operator view's run-finished signal). The page
// computes nothing but the drawing's series.

#include "imualign/core/thermal_result.h"
#include "imualign/report/thermal_plot.h"

#include <QString>
#include <QWidget>

#include <optional>
#include <vector>

class QComboBox;
class QLabel;

namespace imualign {
struct RunReport;
}

namespace imualign::ui {

// One quantity's plot (QPainter over the shared drawing).
class ThermalModelPlot : public QWidget {
    Q_OBJECT
public:
    explicit ThermalModelPlot(const QString &title, QWidget *parent = nullptr);

    // Empty series: the plot shows `empty_text` instead.
    void setSeries(std::vector<report::ThermalSeries> series, const QString &empty_text = QString());
    const std::vector<report::ThermalSeries> &series() const { return series_; }
    QString title() const { return title_; }
    // The mapping of the last paint (widget pixels); empty before it.
    const std::optional<report::ThermalAxes> &axes() const { return axes_; }

protected:
    void paintEvent(QPaintEvent *) override;

private:
    QString title_;
    QString empty_;
    std::vector<report::ThermalSeries> series_;
    std::optional<report::ThermalAxes> axes_;
};

class ThermalPage : public QWidget {
    Q_OBJECT
public:
    explicit ThermalPage(QWidget *parent = nullptr);

    int unitCount() const { return int(entries_.size()); }
    void selectUnit(int index);
    ThermalModelPlot *biasPlot() const { return plots_[0]; }
    ThermalModelPlot *scalePlot() const { return plots_[1]; }
    ThermalModelPlot *anglePlot() const { return plots_[2]; }
    QString summaryText() const;

public slots:
    // The units of a finished run with a thermal record (UnitAnalysis::thermal);
    // a run without one leaves the page as it was.
    void showRun(const imualign::RunReport &report);

private:
    struct Entry {
        QString label;   // "Slot 1 · SN"
        UnitThermal thermal;
    };
    void refresh();

    std::vector<Entry> entries_;
    QComboBox *unit_ = nullptr;
    QLabel *summary_ = nullptr;
    ThermalModelPlot *plots_[3] = {nullptr, nullptr, nullptr};
};

}  // namespace imualign::ui
