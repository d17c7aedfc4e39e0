#pragma once
// The engineering view's noise page: the Allan deviation of a unit's static
// capture (AllanPlot, three gyros), its noise terms and the run's averaging
// decision marked on the plot. Fed by showRun() at the end of a run (the
// lead connects it to the operator view's run-finished signal), or by a raw
// recording opened from disk, characterised with core characteriseStatic as
// `imualign analyze` does. The page computes nothing itself.

#include "imualign/core/run_analysis.h"

#include <QString>
#include <QWidget>

#include <optional>
#include <vector>

class QComboBox;
class QLabel;
class QTableWidget;

namespace imualign {
struct RunReport;
}

namespace imualign::ui {

class AllanPlot;

class NoisePage : public QWidget {
    Q_OBJECT
public:
    explicit NoisePage(QWidget *parent = nullptr);

    // Characterises a raw recording and shows it as the only unit: a station
    // recording (.imr, `imualign record` or a run's slotK.imr; with the run's
    // run.json beside it, only the static capture window), or text lines
    // "gx,gy,gz[,...]" in deg/s at text_rate_hz. Returns an empty string, or
    // why not, naming the file (and the line or byte); then the page keeps
    // what it showed before and shows the message.
    QString loadRecording(const QString &path, double text_rate_hz = 2460.0);

    AllanPlot *plot() const { return plot_; }
    int unitCount() const { return int(entries_.size()); }
    void selectUnit(int index);
    // The decision shown (empty for a recording opened from disk).
    const std::optional<AveragingDecision> &decision() const { return decision_; }

public slots:
    // The static captures of a finished run (RunReport.data[i].noise) and its
    // averaging decision (RunReport.averaging).
    void showRun(const imualign::RunReport &report);
    // "Open recording...": a file dialog, then loadRecording().
    void openRecording();

private:
    struct Entry {
        QString label;                  // "slot 1 - SIM-0001", or the file name
        QString source;                 // one line: where the capture comes from
        std::optional<StaticNoise> noise;
        QString missing;                // why there is no capture
        QString averaging_failure;
    };
    void refresh();
    void showEntries(std::vector<Entry> entries, std::optional<AveragingDecision> decision);

    std::vector<Entry> entries_;
    std::optional<AveragingDecision> decision_;
    AllanPlot *plot_ = nullptr;
    QComboBox *unit_ = nullptr;
    QLabel *source_ = nullptr;
    QLabel *error_ = nullptr;
    QTableWidget *terms_ = nullptr;
    QTableWidget *averaging_ = nullptr;
    QLabel *averaging_note_ = nullptr;
};

}  // namespace imualign::ui
