#pragma once
// The operator view's devices panel: the rate table's link, the temperature
// chamber's state and link (a station with one), each fixture
// slot's stream (frames/s, drops; silent, vanished), and the station's
// replication backlog. It shows what it is given (the readers' status, the
// live trace's table link, the outbox monitor's reading) and never waits on
// a device: the view feeds it from its timers.

#include "imualign/core/run_ports.h"
#include "imualign/devices/imu_reader.h"
#include "imualign/devices/live_trace.h"
#include "imualign/ui/outbox_monitor.h"

#include <QElapsedTimer>
#include <QFrame>

#include <cstdint>
#include <vector>

class QLabel;
class QVBoxLayout;

namespace imualign::ui {

// A titled panel of the operator view (the style sheet's "panel").
QFrame *operatorPanel(const QString &title, QVBoxLayout *&body, QWidget *parent);

class DevicePanel : public QFrame {
    Q_OBJECT
public:
    // backlog_warn_age_s: the oldest unsent run older than this is a warning.
    DevicePanel(int slot_count, double backlog_warn_age_s, QWidget *parent = nullptr);

    // A run starts on the first `run_units` slots: counters reset, the table connecting.
    void startRun(int run_units);
    // The table's line as the run's state says it (connected, stopping, ...).
    void setTableText(const QString &html);
    // One refresh while a run is open (or after it): the readers' status in
    // slot order (empty while the session opens or closes) and the run's
    // live trace, whose table link shows a table that stopped answering at once.
    void refresh(bool running, const std::vector<devices::ReaderStatus> &status, const devices::LiveTrace *trace);
    // The run ended: the ports are closed, the drop counts stay. The table's
    // line from the outcome: opened (the session ran), the stop confirmed, the
    // live trace's last table poll failed, the stop's error.
    void finishRun(bool opened, bool table_stopped, bool table_lost, const QString &stop_error);

    // The station's temperature chamber (a station file with a "chamber"
    // section): its link and map, shown under its state; empty hides the
    // chamber's line (a station without one). used: the profile of the next
    // run is thermal (else the chamber stays idle through the run).
    void setChamberStation(const QString &link, const QString &map, bool used);
    // The chamber as the run last read it (a thermal run's Soak and Progress
    // events): air, set point held, ramp, run/stop; an alarm, a tripped limit
    // or an open door in red. Ignored after chamberFault() until the next run.
    void showChamber(const ChamberReading &reading);
    // The run faulted on the chamber (alarm, door, no answer, soak timeout):
    // red with the operator's words, until the next run.
    void chamberFault(const QString &text);
    // The run ended: the chamber sent to its safe set point, or why not
    // (opened: the session ran and the profile used the chamber).
    void finishChamber(bool opened, bool safe, const QString &error);
    // The chamber's line (state and link) as shown, and whether it shows a fault.
    QString chamberText() const;
    bool chamberFaulted() const { return chamber_fault_; }

public slots:
    void showBacklog(const imualign::ui::BacklogReading &reading);

private:
    double backlog_warn_age_s_;
    void setChamberLine(const QString &html);
    QLabel *table_status_ = nullptr;
    QLabel *chamber_status_ = nullptr;
    QString chamber_link_;                         // "tcp 127.0.0.1:1503 unit 1 · map NAME"; empty: no chamber
    bool chamber_used_ = false;
    bool chamber_fault_ = false;
    std::vector<QLabel *> unit_status_;
    QLabel *backlog_status_ = nullptr;
    int run_units_ = 0;
    bool table_failing_ = false;
    bool streams_seen_ = false;                    // this run's readers have reported
    QString table_text_before_failure_;
    std::vector<std::uint64_t> last_frames_;
    QElapsedTimer clock_;
    qint64 last_ms_ = 0;
};

}  // namespace imualign::ui
