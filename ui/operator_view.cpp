#include "imualign/ui/operator_view.h"
#include "imualign/ui/input_text.h"

#include "imualign/ui/device_panel.h"

#include "imualign/ui/live_plot.h"
#include "imualign/ui/operator_style.h"
#include "imualign/ui/outbox_monitor.h"
#include "imualign/ui/result_tile.h"
#include "imualign/ui/step_list.h"

#include <QCheckBox>
#include <QFrame>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPixmap>
#include <QProgressBar>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>

namespace imualign::ui {
namespace {

// The mount picture for a fixture axis ("+x" ... "-z"); empty when there is none.
QString orientationPicture(const std::string &axis)
{
    if (axis.size() != 2 || (axis[0] != '+' && axis[0] != '-') || axis[1] < 'x' || axis[1] > 'z')
        return {};
    return QStringLiteral(":/imualign/orientation/%1-%2.png").arg(axis[0] == '+' ? QLatin1String("plus") : QLatin1String("minus")).arg(QLatin1Char(axis[1]));
}

}  // namespace

OperatorView::OperatorView(OperatorViewOptions options, QWidget *parent) : QWidget(parent), options_(std::move(options))
{
    setObjectName(QStringLiteral("operatorView"));
    setAttribute(Qt::WA_StyledBackground);
    setStyleSheet(operatorViewStyleSheet());
    loadStation();
    buildUi();
    connect(&controller_, &RunController::engineEvent, this, &OperatorView::onEvent);
    connect(&controller_, &RunController::finished, this, &OperatorView::onFinished);
    device_timer_ = new QTimer(this);
    device_timer_->setInterval(500);
    connect(device_timer_, &QTimer::timeout, this, &OperatorView::refreshDevices);
    setRunning(false);
    // The replication backlog of the station's database, read on its own thread.
    outbox_ = new OutboxMonitor(this);
    connect(outbox_, &OutboxMonitor::reading, devices_, &DevicePanel::showBacklog);
    if (station_) {
        outbox_->watch(station::resolveDatabasePath(options_.db_path, station_->config), options_.backlog_poll_ms);
    }
}

OperatorView::~OperatorView() = default;

bool OperatorView::running() const { return controller_.running(); }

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
        subtitle_->setText(tr("Station %1  ·  fixture %2 (%3 slots)  ·  profile %4 %5")
                               .arg(station_->config.station_id.isEmpty() ? QString::fromStdString(station_->config.name) : station_->config.station_id,
                                    station_->config.fixture_id)
                               .arg(station_->config.fixture_slots.size())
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
    resetSteps();
    setRunning(false);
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
    setRunning(false);
    return {};
}

void OperatorView::buildUi()
{
    auto *root = new QVBoxLayout(this);
    root->setContentsMargins(20, 16, 20, 16);
    root->setSpacing(12);
    root->addLayout(buildHeader());
    buildBanners(root);

    // ---- units | steps | devices ----
    auto *middle = new QHBoxLayout;
    middle->setSpacing(12);
    const int n_slots = station_ ? int(station_->config.fixture_slots.size()) : 0;
    middle->addWidget(buildUnitsPanel(n_slots), 4);
    middle->addWidget(buildStepsPanel(), 5);
    devices_ = new DevicePanel(n_slots, options_.backlog_warn_age_s, this);
    middle->addWidget(devices_, 4);
    root->addLayout(middle, 0);  // its natural height while the live plots show; all the room otherwise
    buildLiveAndResults(root);

    resetSteps();
    refreshDevices();
    if (!load_error_.isEmpty())
        showFault(tr("STATION NOT READY"), load_error_);
    if (!serials_.empty())
        serials_.front()->setFocus();
}

QLayout *OperatorView::buildHeader()
{
    auto *header = new QHBoxLayout;
    auto *titles = new QVBoxLayout;
    auto *title = new QLabel(tr("IMU alignment test"), this);
    title->setObjectName(QStringLiteral("title"));
    subtitle_ = new QLabel(this);
    subtitle_->setObjectName(QStringLiteral("subtitle"));
    updateSubtitle();
    titles->addWidget(title);
    titles->addWidget(subtitle_);
    header->addLayout(titles, 1);
    simulate_ = new QCheckBox(tr("Simulate"), this);
    simulate_->setObjectName(QStringLiteral("simulate"));
    simulate_->setStyleSheet(QStringLiteral("QCheckBox { font-size: 15pt; font-weight: 600; spacing: 10px; } QCheckBox::indicator { width: 24px; height: 24px; }"));
    simulate_->setToolTip(tr("Run against imualign-sim (simulated table and IMUs) instead of the station's devices"));
    simulate_->setChecked(options_.station_path.isEmpty() || options_.station_path == station::kBuiltinStation);
    header->addWidget(simulate_, 0, Qt::AlignTop);
    return header;
}

void OperatorView::buildBanners(QVBoxLayout *root)
{
    prompt_banner_ = new QFrame(this);
    prompt_banner_->setObjectName(QStringLiteral("promptBanner"));
    {
        auto *l = new QHBoxLayout(prompt_banner_);
        l->setContentsMargins(12, 10, 18, 10);
        l->setSpacing(16);
        prompt_picture_ = new QLabel(prompt_banner_);
        prompt_picture_->setObjectName(QStringLiteral("promptPicture"));
        prompt_picture_->hide();
        l->addWidget(prompt_picture_);
        auto *texts = new QVBoxLayout;
        prompt_text_ = new QLabel(prompt_banner_);
        prompt_text_->setObjectName(QStringLiteral("promptText"));
        prompt_text_->setWordWrap(true);
        prompt_note_ = new QLabel(prompt_banner_);
        prompt_note_->setObjectName(QStringLiteral("promptNote"));
        texts->addWidget(prompt_text_);
        texts->addWidget(prompt_note_);
        l->addLayout(texts, 1);
        prompt_continue_ = new QPushButton(tr("Continue"), prompt_banner_);
        prompt_continue_->setObjectName(QStringLiteral("promptContinue"));
        prompt_abort_ = new QPushButton(tr("Abort"), prompt_banner_);
        prompt_abort_->setObjectName(QStringLiteral("promptAbort"));
        l->addWidget(prompt_continue_);
        l->addWidget(prompt_abort_);
        connect(prompt_continue_, &QPushButton::clicked, this, [this] {
            prompt_continue_->setEnabled(false);
            prompt_note_->setText(tr("Continuing…"));
            controller_.answerPrompt(true);
        });
        connect(prompt_abort_, &QPushButton::clicked, this, [this] {
            controller_.answerPrompt(false);
            controller_.abort(tr("aborted by the operator"));
        });
    }
    prompt_banner_->hide();
    root->addWidget(prompt_banner_);

    fault_banner_ = new QFrame(this);
    fault_banner_->setObjectName(QStringLiteral("faultBanner"));
    {
        auto *l = new QVBoxLayout(fault_banner_);
        l->setContentsMargins(18, 12, 18, 12);
        fault_headline_ = new QLabel(fault_banner_);
        fault_headline_->setObjectName(QStringLiteral("faultHeadline"));
        fault_text_ = new QLabel(fault_banner_);
        fault_text_->setObjectName(QStringLiteral("faultText"));
        fault_text_->setWordWrap(true);
        l->addWidget(fault_headline_);
        l->addWidget(fault_text_);
    }
    fault_banner_->hide();
    root->addWidget(fault_banner_);
}

QFrame *OperatorView::buildUnitsPanel(int n_slots)
{
    QVBoxLayout *units_body = nullptr;
    QFrame *units = operatorPanel(tr("Units on the fixture"), units_body, this);
    auto *grid = new QGridLayout;
    grid->setHorizontalSpacing(10);
    grid->setVerticalSpacing(2);
    for (int k = 0; k < n_slots; ++k) {
        auto *label = new QLabel(tr("Slot %1").arg(k + 1), units);
        label->setObjectName(QStringLiteral("slotLabel"));
        auto *edit = new QLineEdit(units);
        edit->setObjectName(QStringLiteral("serial%1").arg(k));
        edit->setPlaceholderText(tr("scan serial number"));
        edit->setMinimumWidth(260);
        auto *err = new QLabel(units);
        err->setObjectName(QStringLiteral("serialError%1").arg(k));
        err->setWordWrap(true);
        err->hide();
        grid->addWidget(label, 2 * k, 0);
        grid->addWidget(edit, 2 * k, 1);
        grid->addWidget(err, 2 * k + 1, 1);
        connect(edit, &QLineEdit::returnPressed, this, [this, k] { onReturn(k); });
        connect(edit, &QLineEdit::textEdited, this, [this, k] {
            serial_errors_[std::size_t(k)]->hide();
            serials_[std::size_t(k)]->setProperty("refused", false);
            serials_[std::size_t(k)]->style()->polish(serials_[std::size_t(k)]);
        });
        serials_.push_back(edit);
        serial_errors_.push_back(err);
    }
    units_body->addLayout(grid);
    units_body->addStretch(1);
    auto *buttons = new QHBoxLayout;
    start_ = new QPushButton(tr("START"), units);
    start_->setObjectName(QStringLiteral("start"));
    abort_ = new QPushButton(tr("ABORT"), units);
    abort_->setObjectName(QStringLiteral("abort"));
    buttons->addWidget(start_, 3);
    buttons->addWidget(abort_, 2);
    units_body->addLayout(buttons);
    connect(start_, &QPushButton::clicked, this, &OperatorView::onStart);
    connect(abort_, &QPushButton::clicked, this, [this] { controller_.abort(tr("aborted by the operator")); });
    return units;
}

QFrame *OperatorView::buildStepsPanel()
{
    QVBoxLayout *steps_body = nullptr;
    QFrame *steps = operatorPanel(tr("Steps"), steps_body, this);
    steps_ = new StepList(steps);
    steps_->setObjectName(QStringLiteral("steps"));
    steps_body->addWidget(steps_, 1);
    progress_ = new QProgressBar(steps);
    progress_->setObjectName(QStringLiteral("progress"));
    connect(steps_, &StepList::doneChanged, progress_, [this](int done, int) { progress_->setValue(done); });
    steps_body->addWidget(progress_);
    auto *below = new QHBoxLayout;
    time_left_ = new QLabel(steps);
    time_left_->setObjectName(QStringLiteral("timeLeft"));
    state_ = new QLabel(steps);
    state_->setObjectName(QStringLiteral("stateLabel"));
    below->addWidget(time_left_, 1);
    below->addWidget(state_);
    steps_body->addLayout(below);
    return steps;
}

void OperatorView::buildLiveAndResults(QVBoxLayout *root)
{
    // ---- live plots (during a run) ----
    live_frame_ = new QFrame(this);
    live_frame_->setObjectName(QStringLiteral("panel"));
    {
        auto *l = new QVBoxLayout(live_frame_);
        l->setContentsMargins(16, 10, 16, 12);
        live_ = new LivePlotPanel(live_frame_);
        l->addWidget(live_);
    }
    live_frame_->hide();
    root->addWidget(live_frame_, 1);

    // ---- results ----
    results_ = new QFrame(this);
    auto *rl = new QVBoxLayout(results_);
    rl->setContentsMargins(0, 0, 0, 0);
    summary_ = new QLabel(results_);
    summary_->setObjectName(QStringLiteral("summary"));
    summary_->setWordWrap(true);
    rl->addWidget(summary_);
    tiles_ = new QHBoxLayout;
    tiles_->setSpacing(12);
    rl->addLayout(tiles_);
    results_->hide();
    root->addWidget(results_);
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
    QLineEdit *e = serials_[std::size_t(k)];
    QLabel *err = serial_errors_[std::size_t(k)];
    const QString s = e->text().trimmed();
    QString why;
    if (!s.isEmpty() && station_) {
        QStringList upto;  // the slots before this one, as the run will see them
        for (int j = 0; j <= k; ++j)
            upto << serials_[std::size_t(j)]->text().trimmed();
        why = serialRefusal(station::checkSerial(upto, k, station_->serial_pattern));  // input_text.h
    }
    err->setText(why);
    err->setVisible(!why.isEmpty());
    e->setProperty("refused", !why.isEmpty());
    e->style()->polish(e);
    return why.isEmpty();
}

void OperatorView::onReturn(int k)
{
    if (!checkSlot(k)) {
        serials_[std::size_t(k)]->selectAll();
        return;
    }
    if (std::size_t(k + 1) < serials_.size())
        serials_[std::size_t(k + 1)]->setFocus();
    else
        start_->setFocus();
}

void OperatorView::onStart()
{
    if (controller_.running() || !station_ || !profile_)
        return;
    QStringList serials;
    bool ok = true;
    bool gap = false;
    for (std::size_t k = 0; k < serials_.size(); ++k) {
        ok = checkSlot(int(k)) && ok;
        const QString s = serials_[k]->text().trimmed();
        if (s.isEmpty()) {
            gap = true;
        } else if (gap) {
            serial_errors_[k]->setText(tr("Refused: fill the slots in order (slot %1 is empty)").arg(serials.size() + 1));
            serial_errors_[k]->show();
            ok = false;
        } else {
            serials << s;
        }
    }
    if (serials.isEmpty() && !serial_errors_.empty()) {
        serial_errors_.front()->setText(tr("Scan the serial number of each unit on the fixture first"));
        serial_errors_.front()->show();
        serials_.front()->setFocus();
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
        showFault(tr("CANNOT START"), refusalText(e));
        return;
    }
    station::SimulationOptions sim;
    sim.enabled = simulate_->isChecked();
    sim.seed = options_.sim_seed;
    sim.extra_args = options_.sim_args;
    sim.executable = options_.sim_executable;
    station::Provenance prov{options_.operator_name.isEmpty() ? qEnvironmentVariable("USER", QStringLiteral("operator")) : options_.operator_name,
                             options_.software_version, options_.source_revision};
    simulated_run_ = sim.enabled;
    resetSteps();
    fault_banner_->hide();
    prompt_banner_->hide();
    results_->hide();
    run_units_ = int(serials.size());
    live_->setTrace(nullptr, serials);
    live_attached_ = false;
    live_frame_->show();
    devices_->startRun(run_units_);
    state_->setText(tr("Starting…"));
    controller_.start(std::move(prepared), sim, prov);
    setRunning(true);
}

void OperatorView::setRunning(bool running)
{
    const bool ready = station_.has_value() && profile_.has_value();
    for (QLineEdit *e : serials_)
        e->setEnabled(!running && ready);
    start_->setEnabled(!running && ready);
    abort_->setEnabled(running);
    simulate_->setEnabled(!running);
    if (running)
        device_timer_->start();
    else
        device_timer_->stop();
}

void OperatorView::onEvent(const EngineEvent &e)
{
    switch (e.kind) {
    case EngineEvent::Kind::State:
        state_->setText(tr("State: %1").arg(QString::fromStdString(toString(e.state))));
        // Off simulation the banner goes once the answer moved the run on; a
        // simulated answer takes milliseconds, so there it stays up (with its
        // note) until the next window starts, for the person watching.
        if (!simulated_run_ && e.state != RunState::Orient && e.state != RunState::Connect && e.state != RunState::Preflight)
            prompt_banner_->hide();
        steps_->apply(e);
        switch (e.state) {
        case RunState::Preflight: devices_->setTableText(tr("<span style='color:#1b873f'>●</span> Rate table: connected")); break;
        case RunState::ComputeM: time_left_->setText(tr("Computing…")); break;
        case RunState::SafeStop: devices_->setTableText(tr("<span style='color:#ffb020'>●</span> Rate table: stopping")); break;
        default: break;
        }
        break;
    case EngineEvent::Kind::Progress:
        prompt_banner_->hide();
        steps_->apply(e);
        time_left_->setText(tr("About %1 s of table time left").arg(std::lround(e.time_left_s)));
        break;
    case EngineEvent::Kind::Prompt:
        prompt_text_->setText(QString::fromStdString(e.text));
        if (const QString picture = orientationPicture(e.fixture_axis_up); !picture.isEmpty()) {
            QPixmap pm(picture);
            pm.setDevicePixelRatio(pm.height() / 128.0);  // drawn large: 128 px high on the banner
            prompt_picture_->setPixmap(pm);
            prompt_picture_->setProperty("picture", picture);
            prompt_picture_->show();
        } else {
            prompt_picture_->setProperty("picture", QString());
            prompt_picture_->hide();
        }
        prompt_note_->setText(simulated_run_ ? tr("Simulation: the simulated operator remounted the fixture and continued.")
                                             : tr("Remount the fixture, then press Continue."));
        prompt_continue_->setEnabled(!simulated_run_);
        prompt_banner_->show();
        emit promptShown(prompt_text_->text());
        break;
    case EngineEvent::Kind::Fault:
        showFault(tr("RUN STOPPED"), QString::fromStdString(e.text));
        refreshDevices();  // a table that stopped answering shows now, not at the next tick
        break;
    case EngineEvent::Kind::UnitFailed:  // its tile says why; the stream's health shows in the devices panel
    case EngineEvent::Kind::Info:
    case EngineEvent::Kind::Warning: break;
    }
}

void OperatorView::showFault(const QString &headline, const QString &text)
{
    fault_headline_->setText(headline);
    fault_text_->setText(text);
    fault_banner_->show();
}

void OperatorView::onFinished(const RunOutcome &o)
{
    setRunning(false);
    prompt_banner_->hide();
    if (!o.opened) {
        showFault(tr("STATION FAULT"), o.error);
        devices_->finishRun(false, false, false, {});
        state_->clear();
    } else {
        const RunReport &r = o.report;
        // The run's last table poll failed: the table is lost, say so (the live trace outlives the session).
        const std::shared_ptr<const devices::LiveTrace> trace = live_->trace();
        const devices::LiveTableLink link = trace ? trace->tableLink() : devices::LiveTableLink{};
        const bool lost = link.last_failed_ns > link.last_ok_ns;
        devices_->finishRun(true, r.table_stopped, lost, QString::fromStdString(r.stop_error));
        if (r.status == RunStatus::Aborted) {
            const auto has = [&](FailureCode c) { return std::find(r.failure_codes.begin(), r.failure_codes.end(), c) != r.failure_codes.end(); };
            const QString headline = has(FailureCode::Estop)           ? tr("EMERGENCY STOP")
                                     : has(FailureCode::Interlock)     ? tr("INTERLOCK OPEN")
                                     : has(FailureCode::OperatorAbort) ? tr("RUN ABORTED")
                                                                       : tr("STATION FAULT");
            showFault(headline, QString::fromStdString(r.message) + (r.table_stopped ? tr("  —  the table is stopped.") : QString()));
        } else {
            fault_banner_->hide();
        }
        steps_->finish(r.table_stopped);  // the stop step: the table stopped, the outcome recorded
        time_left_->clear();
        state_->setText(tr("State: %1").arg(QString::fromStdString(toString(r.final_state))));
    }
    showTiles(o);
    emit runFinished(o);
}

void OperatorView::showTiles(const RunOutcome &o)
{
    while (QLayoutItem *it = tiles_->takeAt(0)) {
        delete it->widget();
        delete it;
    }
    const RunReport &r = o.report;
    const QString status = !o.opened ? tr("NOT RUN") : r.status == RunStatus::Passed ? tr("PASSED") : r.status == RunStatus::Failed ? tr("FAILED") : tr("ABORTED");
    const auto passed = std::count_if(r.units.begin(), r.units.end(), [](const UnitAnalysis &u) { return u.pass; });
    summary_->setText((r.units.empty() ? tr("Run %1  ·  no unit was judged").arg(status)
                                       : tr("Run %1  ·  %2 of %3 units passed").arg(status).arg(passed).arg(o.serials.size())) +
                      QStringLiteral("<br><span style='font-size:11pt; font-weight:400; color:#52606d'>%1</span>")
                          .arg(o.opened && !r.run_id.empty() ? tr("run %1, recorded in %2").arg(QString::fromStdString(r.run_id), o.db_path).toHtmlEscaped()
                                                             : tr("not recorded")));
    for (qsizetype k = 0; k < o.serials.size(); ++k) {
        const UnitAnalysis *a = nullptr;
        for (const UnitAnalysis &u : r.units)
            if (u.slot == int(k))
                a = &u;
        tiles_->addWidget(new ResultTile(int(k), o.serials[k], a, r.message.empty() ? o.error : QString::fromStdString(r.message), results_), 1);
    }
    live_frame_->hide();  // the tiles take its place; the next start shows it again
    results_->show();
}

void OperatorView::refreshDevices()
{
    std::shared_ptr<const devices::LiveTrace> trace = controller_.running() ? controller_.liveTrace() : nullptr;
    if (!live_attached_ && trace) {
        QStringList serials;
        for (int k = 0; k < run_units_; ++k)
            serials << serials_[std::size_t(k)]->text().trimmed();
        live_->setTrace(trace, serials);
        live_attached_ = true;
    }
    devices_->refresh(controller_.running(), controller_.unitStatus(), trace.get());
}

}  // namespace imualign::ui
