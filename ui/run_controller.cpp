#include "imualign/ui/run_controller.h"
#include "imualign/ui/input_text.h"

#include <condition_variable>

namespace imualign::ui {

// Answers the engine's prompts from the GUI: prompt() waits (on the worker
// thread) until the operator presses Continue or Abort, or the run aborts.
class GuiOperatorPort final : public OperatorPort {
public:
    bool prompt(const OperatorPrompt &) override
    {
        // The answer may come before this call: the view shows the prompt from
        // the engine's event, raised just before the engine asks.
        std::unique_lock lock(mutex_);
        cv_.wait(lock, [this] { return answer_.has_value() || cancelled_; });
        const bool go_on = answer_.value_or(false) && !cancelled_;
        answer_.reset();
        return go_on;
    }
    void answer(bool go_on)
    {
        {
            std::lock_guard lock(mutex_);
            answer_ = go_on;
        }
        cv_.notify_all();
    }
    void cancel()
    {
        {
            std::lock_guard lock(mutex_);
            cancelled_ = true;
        }
        cv_.notify_all();
    }
    void reset()
    {
        std::lock_guard lock(mutex_);
        cancelled_ = false;
        answer_.reset();
    }

private:
    std::mutex mutex_;
    std::condition_variable cv_;
    std::optional<bool> answer_;
    bool cancelled_ = false;
};

class RunWorker final : public QObject, public RunObserver {
    Q_OBJECT
public:
    void onEvent(const EngineEvent &e) override { emit engineEvent(e); }

    // On the worker thread; blocks it for the whole run. The session is made,
    // used and destroyed here: its QtSql connection and QProcess belong here.
    void execute(station::PreparedRun run, station::SimulationOptions sim, station::Provenance provenance)
    {
        RunOutcome out;
        out.serials = run.serials;
        out.db_path = run.db_path;
        try {
            station::StationSession session(std::move(run), std::move(sim), std::move(provenance));
            struct Publish {  // unpublished before the session goes, also on an exception
                RunWorker *w;
                ~Publish()
                {
                    std::lock_guard lock(w->mutex_);
                    w->session_ = nullptr;
                }
            } publish{this};
            {
                std::lock_guard lock(mutex_);
                session_ = &session;
                if (!pending_abort_.isEmpty())
                    session.requestAbort(pending_abort_.toStdString());
            }
            session.open(this, &operator_);  // throws what could not be opened
            out.opened = true;
            out.report = session.run();
            out.recordings_dir = session.recordingsDir();
        } catch (const std::exception &e) {
            out.error = refusalText(e);  // input_text.h: the station's codes worded for the operator
        }
        emit finished(out);
    }

    // Before a run is queued (GUI thread, no run in progress).
    void reset()
    {
        std::lock_guard lock(mutex_);
        pending_abort_.clear();
        operator_.reset();
    }

    void abort(const QString &why)
    {
        std::lock_guard lock(mutex_);
        if (session_)
            session_->requestAbort(why.toStdString());
        else
            pending_abort_ = why;
        operator_.cancel();
    }
    void answer(bool go_on) { operator_.answer(go_on); }
    std::vector<devices::ReaderStatus> unitStatus() const
    {
        std::lock_guard lock(mutex_);
        return session_ ? session_->unitStatus() : std::vector<devices::ReaderStatus>{};
    }
    std::shared_ptr<const devices::LiveTrace> liveTrace() const
    {
        std::lock_guard lock(mutex_);
        return session_ ? session_->liveTrace() : nullptr;
    }

signals:
    void engineEvent(const imualign::EngineEvent &event);
    void finished(const imualign::ui::RunOutcome &outcome);

private:
    mutable std::mutex mutex_;
    station::StationSession *session_ = nullptr;
    QString pending_abort_;
    GuiOperatorPort operator_;
};

RunController::RunController(QObject *parent) : QObject(parent)
{
    qRegisterMetaType<imualign::EngineEvent>();
    qRegisterMetaType<imualign::ui::RunOutcome>();
    worker_ = new RunWorker;
    worker_->moveToThread(&thread_);
    connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
    connect(worker_, &RunWorker::engineEvent, this, &RunController::engineEvent, Qt::QueuedConnection);
    connect(worker_, &RunWorker::finished, this, [this](const RunOutcome &o) {
        running_ = false;
        emit finished(o);
    }, Qt::QueuedConnection);
    thread_.setObjectName(QStringLiteral("imualign-run"));
    thread_.start();
}

RunController::~RunController()
{
    worker_->abort(QStringLiteral("the operator view closed"));
    thread_.quit();
    thread_.wait();
}

bool RunController::start(station::PreparedRun run, station::SimulationOptions sim, station::Provenance provenance)
{
    if (running_)
        return false;
    running_ = true;
    worker_->reset();
    QMetaObject::invokeMethod(
        worker_, [w = worker_, run = std::move(run), sim = std::move(sim), provenance = std::move(provenance)]() mutable {
            w->execute(std::move(run), std::move(sim), std::move(provenance));
        },
        Qt::QueuedConnection);
    return true;
}

void RunController::abort(const QString &why)
{
    if (running_)
        worker_->abort(why);
}

void RunController::answerPrompt(bool go_on) { worker_->answer(go_on); }

std::vector<devices::ReaderStatus> RunController::unitStatus() const { return worker_->unitStatus(); }

std::shared_ptr<const devices::LiveTrace> RunController::liveTrace() const { return worker_->liveTrace(); }

}  // namespace imualign::ui

#include "run_controller.moc"
