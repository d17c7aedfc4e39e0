#include "imualign/ui/operator_view.h"
#include "imualign/ui/input_text.h"

#include "imualign/ui/device_panel.h"
#include "imualign/ui/instruction_band.h"
#include "imualign/ui/live_plot.h"
#include "imualign/ui/operator_text.h"
#include "imualign/ui/operator_style.h"
#include "imualign/ui/outbox_monitor.h"
#include "imualign/ui/result_tile.h"
#include "imualign/ui/serial_fields.h"
#include "imualign/ui/soak_view.h"
#include "imualign/ui/step_list.h"

#include <QCheckBox>
#include <QDateTime>
#include <QTime>
#include <QElapsedTimer>
#include <QKeyEvent>
#include <QFrame>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>

namespace imualign::ui {
namespace {

// The view's default clock: monotonic, in ms.
qint64 monotonicMs()
{
    static QElapsedTimer t = [] {
        QElapsedTimer e;
        e.start();
        return e;
    }();
    return t.elapsed();
}

}  // namespace

OperatorView::OperatorView(OperatorViewOptions options, QWidget *parent) : QWidget(parent), options_(std::move(options))
{
    setObjectName(QStringLiteral("operatorView"));
    setAttribute(Qt::WA_StyledBackground);
    setStyleSheet(operatorViewStyleSheet());
    loadStation();
    buildUi();
    controller_.setParent(this);  // findable (tests/ui/tst_gui_languages feeds it events); a member, so never deleted twice
    controller_.setObjectName(QStringLiteral("runController"));
    connect(&controller_, &RunController::engineEvent, this, &OperatorView::onEvent);
    connect(&controller_, &RunController::finished, this, &OperatorView::onFinished);
    device_timer_ = new QTimer(this);
    device_timer_->setInterval(500);
    connect(device_timer_, &QTimer::timeout, this, &OperatorView::refreshDevices);
    band_timer_ = new QTimer(this);
    band_timer_->setInterval(250);  // the wait at a prompt and the time left count on the band
    connect(band_timer_, &QTimer::timeout, this, &OperatorView::updateBand);
    setBatch(Batch::Load);
    // The replication backlog of the station's database, read on its own thread.
    outbox_ = new OutboxMonitor(this);
    connect(outbox_, &OutboxMonitor::reading, devices_, &DevicePanel::showBacklog);
    if (station_) {
        outbox_->watch(station::resolveDatabasePath(options_.db_path, station_->config), options_.backlog_poll_ms);
    }
}

OperatorView::~OperatorView() = default;

bool OperatorView::running() const { return controller_.running(); }

qint64 OperatorView::nowMs() const { return options_.clock_ms ? options_.clock_ms() : monotonicMs(); }

bool OperatorView::isBuiltinStation(const QString &path) { return path.isEmpty() || path == station::kBuiltinStation; }

bool OperatorView::simulateAllowed() const { return isBuiltinStation(options_.station_path) || engineer_; }

void OperatorView::setEngineer(bool engineer)
{
    engineer_ = engineer;
    updateSimulate();
}

void OperatorView::updateSimulate()
{
    const bool allowed = simulateAllowed();
    if (!allowed)
        simulate_->setChecked(false);
    simulate_->setEnabled(allowed && batch_ != Batch::Running);
    simulate_->setText(allowed ? tr("Simulate") : tr("Simulate: engineer only"));
    simulate_->setToolTip(allowed ? tr("Run against imualign-sim (simulated table and IMUs) instead of the station's devices")
                                  : tr("This station file drives real devices: only a signed-in engineer may run it simulated"));
}

void OperatorView::loadStation()
{
    try {
        station_ = station::loadStation(options_.station_path);
        profile_ = station::loadProfileArg(options_.profile).first;
    } catch (const std::exception &e) {
        load_error_ = refusalText(e);
    }
}

void OperatorView::updateSubtitle()
{
    if (station_ && profile_)
        subtitle_->setText(tr("Station %1  ·  fixture %2 (%n slots)  ·  profile %3 %4", nullptr, int(station_->config.fixture_slots.size()))
                               .arg(station_->config.station_id.isEmpty() ? QString::fromStdString(station_->config.name) : station_->config.station_id,
                                    station_->config.fixture_id)
                               .arg(QString::fromStdString(profile_->name), QString::fromStdString(profile_->version)));
}

QString OperatorView::setProfile(const QString &profile)
{
    if (controller_.running())
        return tr("a run is in progress: the profile changes after it");
    try {
        profile_ = station::loadProfileArg(profile).first;
    } catch (const std::exception &e) {
        return QString::fromUtf8(e.what());
    }
    options_.profile = profile;
    updateSubtitle();
    updateChamberStation();
    resetSteps();
    setBatch(batch_);
    return {};
}

QString OperatorView::setStationPath(const QString &path)
{
    if (controller_.running())
        return tr("a run is in progress: the station changes after it");
    try {
        station_ = station::loadStation(path);
    } catch (const std::exception &e) {
        return QString::fromUtf8(e.what());
    }
    options_.station_path = path;
    updateSubtitle();
    updateChamberStation();
    simulate_->setChecked(isBuiltinStation(path));
    setBatch(batch_);
    return {};
}

void OperatorView::resetSteps()
{
    steps_->reset(profile_ ? &*profile_ : nullptr);
    progress_->setRange(0, std::max(1, steps_->count()));
    progress_->setValue(0);
    progress_->setFormat(tr("%v of %m steps"));
    time_left_->clear();
    state_->clear();
}

bool OperatorView::checkSlot(int k)
{
    const QString s = serials_->serial(k);
    QString why;
    if (!s.isEmpty() && station_) {
        QStringList upto;  // the slots before this one, as the run will see them
        for (int j = 0; j <= k; ++j)
            upto << serials_->serial(j);
        // checkSerial compares without case: "imu0009" is IMU0009.
        why = serialRefusal(station::checkSerial(upto, k, station_->serial_pattern));  // input_text.h
    }
    serials_->setRefusal(k, why);
    return why.isEmpty();
}

void OperatorView::onReturn(int k)
{
    if (batch_ == Batch::Result)
        return;  // the last batch's serial: nothing to start (a new scan begins the next batch)
    if (!checkSlot(k)) {
        serials_->field(k)->selectAll();
        return;
    }
    if (k + 1 < serials_->count())
        serials_->field(k + 1)->setFocus(Qt::TabFocusReason);
    else
        start_->setFocus(Qt::TabFocusReason);  // with its focus ring: Enter starts
    updateBand();
}

void OperatorView::onEdited(int k)
{
    if (batch_ == Batch::Result)
        nextBatch(k);  // a scan over the result: that batch is over
    updateBand();
}

void OperatorView::nextBatch(int keep)
{
    serials_->clear(keep);
    band_->clearBanners();
    if (keep < 0) {
        while (QLayoutItem *it = tiles_->takeAt(0)) {
            delete it->widget();
            delete it;
        }
        results_->hide();
        resetSteps();
    } else {
        for (ResultTile *t : results_->findChildren<ResultTile *>())
            t->setStale(true);
        summary_->setText(tr("Previous batch: no longer on the fixture"));
    }
    setBatch(Batch::Load);
    if (keep < 0)
        serials_->focusFirst();
}

void OperatorView::onStart()
{
    if (controller_.running() || batch_ != Batch::Load || !station_ || !profile_)
        return;
    QStringList serials;
    bool ok = true;
    bool gap = false;
    for (int k = 0; k < serials_->count(); ++k) {
        ok = checkSlot(k) && ok;
        const QString s = serials_->serial(k);
        if (s.isEmpty()) {
            gap = true;
        } else if (gap) {
            serials_->setRefusal(k, tr("Refused: fill the slots in order (slot %1 is empty)").arg(serials.size() + 1));
            ok = false;
        } else {
            serials << s;
        }
    }
    if (serials.isEmpty() && serials_->count() > 0) {
        serials_->setRefusal(0, tr("Scan the serial number of each unit on the fixture first"));
        serials_->focusFirst();
        ok = false;
    }
    if (!ok)
        return;
    station::RunRequest rq;
    rq.station_path = options_.station_path;
    rq.profile = options_.profile;
    rq.serials = serials;
    rq.db_path = options_.db_path;
    rq.recordings_parent = options_.recordings_parent;
    station::PreparedRun prepared;
    try {
        prepared = station::prepareRun(rq);
    } catch (const std::exception &e) {
        band_->showFault(tr("CANNOT START"), refusalText(e));
        return;
    }
    station::SimulationOptions sim;
    sim.enabled = simulate_->isChecked() && simulateAllowed();
    sim.seed = options_.sim_seed;
    sim.extra_args = options_.sim_args;
    sim.executable = options_.sim_executable;
    station::Provenance prov{options_.operator_name.isEmpty() ? qEnvironmentVariable("USER", QStringLiteral("operator")) : options_.operator_name,
                             options_.software_version, options_.source_revision};
    simulated_run_ = sim.enabled;
    resetSteps();
    band_->clearBanners();
    band_->setToolTip(QString());
    while (QLayoutItem *it = tiles_->takeAt(0)) {  // the last batch's tiles go for good
        delete it->widget();
        delete it;
    }
    results_->hide();
    run_units_ = int(serials.size());
    run_serials_ = serials;
    prompt_since_ms_ = time_left_at_ms_ = -1;
    state_now_ = RunState::Connect;
    pose_.reset();
    band_->clearPose();
    live_->setTrace(nullptr, serials);
    live_attached_ = false;
    live_frame_->show();
    QStringList names;
    for (qsizetype k = 0; k < serials.size(); ++k)
        names << tr("Slot %1 · %2").arg(k + 1).arg(serials[k]);
    soak_->startRun(names);
    soak_->hide();
    devices_->startRun(run_units_);
    state_->setText(tr("Starting…"));
    controller_.start(std::move(prepared), sim, prov);
    setBatch(Batch::Running);
}

void OperatorView::setBatch(Batch batch)
{
    batch_ = batch;
    const bool running = batch == Batch::Running;
    const bool ready = station_.has_value() && profile_.has_value();
    setProperty("batch", batch == Batch::Load ? QStringLiteral("load") : running ? QStringLiteral("running") : QStringLiteral("result"));
    serials_->setFieldsEnabled(!running && ready);
    start_->setVisible(batch != Batch::Result);
    start_->setEnabled(batch == Batch::Load && ready);
    next_batch_->setVisible(batch == Batch::Result);
    abort_->setVisible(batch != Batch::Result);  // the whole row is the next batch's
    abort_->setEnabled(running);
    updateSimulate();
    if (running) {
        device_timer_->start();
        band_timer_->start();
    } else {
        device_timer_->stop();
        band_timer_->stop();
    }
    updateBand();
}

QString OperatorView::loadInstruction() const
{
    if (!station_ || !profile_)
        return tr("The station is not ready: call the engineer");
    int filled = 0;
    for (const QString &s : serials_->serials())
        filled += !s.isEmpty();
    return OperatorText::loadInstruction(filled, serials_->count());
}

// The band's instruction for the batch's phase; while running, the hands-off
// state with the time left and, at a prompt, the wait so far.
void OperatorView::updateBand()
{
    const qint64 now = nowMs();
    if (batch_ == Batch::Load) {
        band_->setInstruction(loadInstruction(), serials_->count() > 0 ? tr("Slot 1 first; a scan replaces the field's text.") : QString());
        return;
    }
    if (batch_ == Batch::Result) {
        band_->setInstruction(result_instruction_, tr("Then press “Unload – scan next batch”, or scan the next batch's slot 1."));
        return;
    }
    if (prompt_since_ms_ >= 0) {
        const QString wait = OperatorText::minutesSeconds(double(now - prompt_since_ms_) / 1000.0);
        band_->setPromptNote(simulated_run_ ? tr("Simulation: the simulated operator remounts the fixture and continues.")
                                            : tr("Remount the fixture, then press Continue  ·  waiting for operator %1").arg(wait));
    }
    const double left = time_left_at_ms_ < 0 ? -1 : std::max(0.0, time_left_s_ - double(now - time_left_at_ms_) / 1000.0);
    const QString text = OperatorText::handsOffText(state_now_, left, pose_.has_value());
    band_->setInstruction(text, tr("ABORT stops the table at once."));
}

void OperatorView::onEvent(const EngineEvent &e)
{
    switch (e.kind) {
    case EngineEvent::Kind::State: onStateEvent(e); break;
    case EngineEvent::Kind::Progress:
        if (band_->promptUp())
            band_->clearBanners();  // answered (also by the simulated operator)
        prompt_since_ms_ = -1;
        steps_->apply(e);
        time_left_s_ = e.time_left_s;
        time_left_at_ms_ = nowMs();
        time_left_->setText(tr("About %L1 s left").arg(std::lround(e.time_left_s)));
        if (e.pose)
            showPose(*e.pose);
        if (e.chamber)
            devices_->showChamber(*e.chamber);
        updateBand();
        break;
    case EngineEvent::Kind::Prompt: onPrompt(e); break;
    case EngineEvent::Kind::Fault:
        // The code's words; the engine's sentence stays for the engineer in the tooltip.
        band_->showFault(tr("RUN STOPPED"), e.code ? OperatorText::failureCodeText(*e.code) : QString::fromStdString(e.text));
        band_->setToolTip(QString::fromStdString(e.text));
        if (e.code && (*e.code == FailureCode::ChamberAlarm || *e.code == FailureCode::ChamberComms || *e.code == FailureCode::SoakTimeout))
            devices_->chamberFault(OperatorText::failureCodeText(*e.code));
        refreshDevices();  // a table that stopped answering shows now, not at the next tick
        break;
    case EngineEvent::Kind::Soak: onSoak(e); break;
    case EngineEvent::Kind::UnitFailed:  // its tile says why; the stream's health shows in the devices panel
        if (e.slot >= 0)
            soak_->unitFailed(e.slot);  // it leaves the soak rule
        break;
    case EngineEvent::Kind::Info:
    case EngineEvent::Kind::Warning: break;
    }
}

// A thermal run's soak: in the time line, on the soak panel (in the live
// plots' place while soaking) and the chamber's state in the devices panel.
void OperatorView::onSoak(const EngineEvent &e)
{
    time_left_at_ms_ = -1;
    soak_->showSoak(e);
    time_left_->setText(tr("Soaking: %1 left").arg(OperatorText::minutesSeconds(e.time_left_s)));  // the whole soak on its panel; a summary in the tooltip
    time_left_->setToolTip(OperatorText::soakText(e));
    showSoakPanel(true);
    if (e.chamber)
        devices_->showChamber(*e.chamber);
    updateBand();
}

void OperatorView::showSoakPanel(bool soaking)
{
    if (soak_->isVisible() == soaking)
        return;
    soak_->setVisible(soaking);
    live_frame_->setVisible(!soaking);
    if (!soaking)
        time_left_->setToolTip(QString());
}

void OperatorView::updateChamberStation()
{
    const devices::ChamberStation *c = station_ && station_->config.chamber ? &*station_->config.chamber : nullptr;
    if (!c) {
        devices_->setChamberStation({}, {}, false);
        return;
    }
    devices_->setChamberStation(QString::fromStdString(c->chamber.link.describe()), QString::fromStdString(c->chamber.map.name),
                                profile_ && profile_->thermal.has_value());
}

void OperatorView::onStateEvent(const EngineEvent &e)
{
    state_now_ = e.state;
    if (e.state == RunState::StaticCapture)
        showSoakPanel(false);  // the soak is over: the live plots again
    state_->setText(OperatorText::stateText(e.state, pose_.has_value()));
    if (pose_ && (e.state == RunState::ComputeM || e.state == RunState::SafeStop)) {
        band_->clearPose();  // the windows are over: no pose to show
        pose_.reset();
    }
    state_->setProperty("state", QString::fromStdString(toString(e.state)));
    // The prompt goes once the answer moved the run on (in simulation too).
    if (band_->promptUp() && e.state != RunState::Orient && e.state != RunState::Connect && e.state != RunState::Preflight) {
        band_->clearBanners();
        prompt_since_ms_ = -1;
    }
    steps_->apply(e);
    switch (e.state) {
    case RunState::Preflight: devices_->setTableText(tr("<span style='color:#1b873f'>●</span> Rate table: connected")); break;
    case RunState::ComputeM: time_left_->setText(tr("Computing…")); break;
    case RunState::SafeStop: devices_->setTableText(tr("<span style='color:#ffb020'>●</span> Rate table: stopping")); break;
    default: break;
    }
    updateBand();
}

void OperatorView::onPrompt(const EngineEvent &e)
{
    const QString text = OperatorText::promptText(e);
    band_->showPrompt(text, OperatorText::orientationPicture(e.fixture_axis_up), !simulated_run_);
    prompt_since_ms_ = nowMs();
    time_left_at_ms_ = -1;  // the table time left resumes at the next window
    state_->setText(tr("Waiting for the operator"));
    updateBand();
    emit promptShown(text);
}

// A two-axis table's pose for the window, drawn when it changes (keyed on the
// engine's pose, not on its words).
void OperatorView::showPose(const PoseView &view)
{
    if (pose_ && pose_->pose == view.pose)
        return;
    pose_ = view;
    band_->showPose(drawing::posePicture(view, OperatorText::poseLabels(view)), OperatorText::poseText(view));
}

void OperatorView::onFinished(const RunOutcome &o)
{
    prompt_since_ms_ = -1;
    band_->clearBanners();
    band_->clearPose();
    pose_.reset();
    const RunReport &r = o.report;
    if (!o.opened) {
        band_->showFault(tr("STATION FAULT"), o.error);
        devices_->finishRun(false, false, false, {});
        devices_->finishChamber(false, false, {});
    } else {
        // The run's last table poll failed: the table is lost, say so (the live trace outlives the session).
        const std::shared_ptr<const devices::LiveTrace> trace = live_->trace();
        const devices::LiveTableLink link = trace ? trace->tableLink() : devices::LiveTableLink{};
        const bool lost = link.last_failed_ns > link.last_ok_ns;
        devices_->finishRun(true, r.table_stopped, lost, QString::fromStdString(r.stop_error));
        devices_->finishChamber(profile_ && profile_->thermal.has_value(), r.chamber_safe, QString::fromStdString(r.chamber_error));
        if (r.status == RunStatus::Aborted) {
            band_->showFault(OperatorText::faultHeadline(r.failure_codes), OperatorText::stopText(r.failure_codes, r.table_stopped));
            band_->setToolTip(QString::fromStdString(r.message));  // the engine's own words, for the engineer
        }
        steps_->finish(r.table_stopped);  // the stop step: the table stopped, the outcome recorded
    }
    time_left_->clear();
    soak_->hide();  // the tiles take the place (showTiles)
    state_->setText(OperatorText::runHeadline(r, o.opened));  // one wording: the state agrees with the header
    state_->setProperty("state", QString::fromStdString(toString(r.final_state)));
    showTiles(o);
    setBatch(Batch::Result);
    serials_->focusFirst();  // a scan goes to slot 1 and replaces its serial: the next batch
    emit runFinished(o);
}

void OperatorView::showTiles(const RunOutcome &o)
{
    while (QLayoutItem *it = tiles_->takeAt(0)) {
        delete it->widget();
        delete it;
    }
    const RunReport &r = o.report;
    const QString finished = OperatorText::clockTime(QTime::currentTime());
    int passed = 0;
    QStringList rejects, retests;
    QList<int> reject_slots;
    for (qsizetype k = 0; k < o.serials.size(); ++k) {
        const UnitAnalysis *a = nullptr;
        for (const UnitAnalysis &u : r.units)
            if (u.slot == int(k))
                a = &u;
        const UnitRunData *d = std::size_t(k) < r.data.size() ? &r.data[std::size_t(k)] : nullptr;
        passed += a && a->pass;
        if (!a)
            retests << o.serials[k];
        else if (!a->pass) {
            rejects << o.serials[k];
            reject_slots << int(k);
        }
        tiles_->addWidget(new ResultTile(int(k), o.serials[k], a, OperatorText::unitReasons(a, d, r, o.opened), tr("Finished %1").arg(finished), results_), 1);
    }
    const QString headline = OperatorText::runHeadline(r, o.opened);
    summary_->setText(QStringLiteral("%1  ·  %2  ·  %3").arg(headline, tr("%1 of %n units passed", nullptr, int(o.serials.size())).arg(passed), tr("finished %1").arg(finished)) +
                      QStringLiteral("<br><span style='font-size:11pt; font-weight:400; color:#52606d'>%1</span>")
                          .arg(o.opened && !r.run_id.empty() ? tr("run %1, recorded in %2").arg(QString::fromStdString(r.run_id), o.db_path).toHtmlEscaped()
                                                             : tr("not recorded")));
    result_instruction_ = OperatorText::resultInstruction(rejects, reject_slots, retests, passed);
    live_frame_->hide();  // the tiles take its place; the next start shows it again
    results_->show();
}

void OperatorView::refreshDevices()
{
    std::shared_ptr<const devices::LiveTrace> trace = controller_.running() ? controller_.liveTrace() : nullptr;
    if (!live_attached_ && trace) {
        live_->setTrace(trace, run_serials_);
        live_attached_ = true;
    }
    devices_->refresh(controller_.running(), controller_.unitStatus(), trace.get());
}

bool OperatorView::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == start_ && event->type() == QEvent::KeyPress) {
        const int key = static_cast<QKeyEvent *>(event)->key();
        if (key == Qt::Key_Return || key == Qt::Key_Enter) {
            start_->click();
            return true;
        }
    }
    return QWidget::eventFilter(watched, event);
}

}  // namespace imualign::ui
