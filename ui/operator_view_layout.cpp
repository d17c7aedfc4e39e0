// OperatorView's widgets and their layout (buildUi and its panels); the
// view's behaviour is in operator_view.cpp.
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

void OperatorView::buildUi()
{
    auto *root = new QVBoxLayout(this);
    root->setContentsMargins(20, 12, 20, 12);
    root->setSpacing(10);
    root->addLayout(buildHeader());
    band_ = new InstructionBand(this);
    connect(band_, &InstructionBand::continueClicked, this, [this] { controller_.answerPrompt(true); });
    connect(band_, &InstructionBand::abortClicked, this, [this] {
        controller_.answerPrompt(false);
        controller_.abort(tr("aborted by the operator"));
    });
    root->addWidget(band_);

    // ---- units | steps | devices ----
    auto *row = new QWidget(this);
    auto *middle = new QHBoxLayout(row);
    middle->setContentsMargins(0, 0, 0, 0);
    middle->setSpacing(12);
    const int n_slots = station_ ? int(station_->config.fixture_slots.size()) : 0;
    devices_ = new DevicePanel(n_slots, options_.backlog_warn_age_s, this);
    // Widths by the stretch factors alone: no panel widens when its texts change.
    QFrame *units = buildUnitsPanel(n_slots);
    for (auto [panel, stretch] : {std::pair<QWidget *, int>{units, 4}, {buildStepsPanel(), 5}, {devices_, 4}}) {
        panel->setSizePolicy(QSizePolicy::Ignored, panel->sizePolicy().verticalPolicy());
        middle->addWidget(panel, stretch);
    }
    // The row never gives way to the results or the plots below it (an
    // explicit minimum: the layout's height-for-width would squeeze it).
    units->ensurePolished();
    row->setMinimumHeight(units->sizeHint().height());
    root->addWidget(row, 0);  // its natural height while the live plots show; all the room otherwise
    buildLiveAndResults(root);

    resetSteps();
    updateChamberStation();
    refreshDevices();
    if (!load_error_.isEmpty())
        band_->showFault(tr("STATION NOT READY"), load_error_);
    serials_->focusFirst();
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
    simulate_->setChecked(isBuiltinStation(options_.station_path));
    header->addWidget(simulate_, 0, Qt::AlignTop);
    updateSimulate();
    return header;
}

QFrame *OperatorView::buildUnitsPanel(int n_slots)
{
    QVBoxLayout *units_body = nullptr;
    QFrame *units = operatorPanel(tr("Units on the fixture"), units_body, this);
    serials_ = new SerialFields(n_slots, units);
    connect(serials_, &SerialFields::returnPressed, this, &OperatorView::onReturn);
    connect(serials_, &SerialFields::edited, this, &OperatorView::onEdited);
    units_body->addWidget(serials_);
    units_body->addStretch(1);
    auto *buttons = new QHBoxLayout;
    start_ = new QPushButton(tr("START"), units);
    start_->setObjectName(QStringLiteral("start"));
    start_->installEventFilter(this);  // Enter starts, as Space does
    next_batch_ = new QPushButton(tr("Unload –\nscan next batch"), units);
    next_batch_->setObjectName(QStringLiteral("nextBatch"));
    abort_ = new QPushButton(tr("ABORT"), units);
    abort_->setObjectName(QStringLiteral("abort"));
    buttons->addWidget(start_, 3);
    buttons->addWidget(next_batch_, 3);
    buttons->addWidget(abort_, 2);
    units_body->addLayout(buttons);
    connect(start_, &QPushButton::clicked, this, &OperatorView::onStart);
    connect(next_batch_, &QPushButton::clicked, this, [this] { nextBatch(-1); });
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
    soak_ = new SoakPanel(this);
    soak_->setObjectName(QStringLiteral("soakPanel"));
    soak_->hide();
    root->addWidget(soak_, 1);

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
    rl->addLayout(tiles_, 1);
    results_->hide();
    root->addWidget(results_, 1);
}

}  // namespace imualign::ui
