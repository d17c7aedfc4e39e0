#pragma once
// The operator view's link to the run: a StationSession on a worker QThread
// (store, simulator, table, readers and engine all live there), reached only
// through queued calls; engine events come back as queued signals. Off
// simulation the worker blocks on each operator prompt until answerPrompt().
// No widgets here: the view talks to this object through signals and calls.

#include "imualign/core/run_engine.h"
#include "imualign/devices/imu_reader.h"
#include "imualign/station/station_session.h"

#include <QObject>
#include <QString>
#include <QThread>

#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace imualign::ui {

struct RunOutcome {
    bool opened = false;     // the station opened and the engine ran
    QString error;           // why it did not (station, store), for a person
    RunReport report;
    QStringList serials;
    QString db_path;
    QString recordings_dir;
};

class RunWorker;

class RunController : public QObject {
    Q_OBJECT
public:
    explicit RunController(QObject *parent = nullptr);
    ~RunController() override;  // aborts a run in progress and joins the worker

    // Starts a run on the worker; false (and nothing happens) while one runs.
    bool start(station::PreparedRun run, station::SimulationOptions sim, station::Provenance provenance);
    bool running() const { return running_; }
    // Any time: the engine stops at its next poll and stops the table.
    void abort(const QString &why);
    // Answers the prompt the worker waits on (off simulation).
    void answerPrompt(bool go_on);
    // The readers' status in slot order; empty when no station is open.
    std::vector<devices::ReaderStatus> unitStatus() const;
    // The open session's live trace (null when none is open); keep it to show
    // the last run's data after the run.
    std::shared_ptr<const devices::LiveTrace> liveTrace() const;

signals:
    void engineEvent(const imualign::EngineEvent &event);
    void finished(const imualign::ui::RunOutcome &outcome);

private:
    QThread thread_;
    RunWorker *worker_ = nullptr;  // lives on thread_
    bool running_ = false;
};

}  // namespace imualign::ui

Q_DECLARE_METATYPE(imualign::EngineEvent)
Q_DECLARE_METATYPE(imualign::ui::RunOutcome)
