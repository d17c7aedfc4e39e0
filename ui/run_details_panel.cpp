#include "imualign/ui/run_details_panel.h"

#include "imualign/ui/run_list_model.h"
#include "imualign/ui/step_text.h"
#include "imualign/core/numbering.h"

#include "imualign/report/report_data.h"

#include <QButtonGroup>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QStackedWidget>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace imualign::ui {
namespace {

QTableWidget *grid(int rows, const QStringList &columns, const QStringList &row_titles, QWidget *parent)
{
    auto *t = new QTableWidget(rows, int(columns.size()), parent);
    t->setHorizontalHeaderLabels(columns);
    if (row_titles.isEmpty())
        t->verticalHeader()->hide();
    else
        t->setVerticalHeaderLabels(row_titles);
    t->setEditTriggers(QAbstractItemView::NoEditTriggers);
    t->setSelectionMode(QAbstractItemView::NoSelection);
    t->setFocusPolicy(Qt::NoFocus);
    t->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    t->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    t->verticalHeader()->setDefaultSectionSize(26);
    t->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    t->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    return t;
}

// Every column at least as wide as its header wants (no "esidual (deg"),
// and the table asks for that room. `even`: the columns stay equal
// (stretched, each as wide as the widest header); otherwise each fits its
// own header and cells, the last one takes what is left.
void fitColumns(QTableWidget *t, bool even)
{
    QHeaderView *h = t->horizontalHeader();
    h->ensurePolished();
    int widest = 0, sum = 0;
    for (int c = 0; c < t->columnCount(); ++c) {
        widest = std::max(widest, h->sectionSizeHint(c));
        sum += h->sectionSizeHint(c);
    }
    if (even) {
        h->setMinimumSectionSize(std::max(widest, 20));
    } else {
        h->setSectionResizeMode(QHeaderView::ResizeToContents);
        h->setStretchLastSection(true);
    }
    const int rows = t->verticalHeader()->isHidden() ? 0 : t->verticalHeader()->sizeHint().width();
    t->setMinimumWidth((even ? widest * t->columnCount() : sum) + rows + 2 * t->frameWidth() + 2);
}

// A grid of a fixed number of rows shows them all without scrolling.
void fitRows(QTableWidget *t)
{
    int h = t->horizontalHeader()->isHidden() ? 0 : t->horizontalHeader()->sizeHint().height();
    h += t->verticalHeader()->defaultSectionSize() * t->rowCount() + 2 * t->frameWidth() + 2;
    t->setFixedHeight(h);
}

void setCell(QTableWidget *t, int row, int col, const QString &text, Qt::Alignment align = Qt::AlignRight | Qt::AlignVCenter,
             const QColor &color = {}, bool bold = false)
{
    auto *item = new QTableWidgetItem(text);
    item->setTextAlignment(align);
    if (color.isValid())
        item->setForeground(color);
    if (bold) {
        QFont f = item->font();
        f.setBold(true);
        item->setFont(f);
    }
    t->setItem(row, col, item);
}

QLabel *sectionTitle(const QString &text, QWidget *parent)
{
    auto *l = new QLabel(text.toUpper(), parent);
    l->setObjectName(QStringLiteral("sectionTitle"));
    return l;
}

QString timelineStepName(const report::TimelineRow &r)
{
    switch (r.kind) {
    case db::StepKind::Static: return staticStepName();
    case db::StepKind::Rotation: return stepName(true, r.axis, r.commanded_rate_dps);
    case db::StepKind::Verification: return stepName(false, r.axis, r.commanded_rate_dps);
    }
    return {};
}

}  // namespace

QString RunDetailsPanel::matrixText(double v) { return QString::number(v, 'f', 6); }

RunDetailsPanel::RunDetailsPanel(QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("runDetails"));
    auto *outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    stack_ = new QStackedWidget(this);
    outer->addWidget(stack_);

    placeholder_ = new QLabel(this);
    placeholder_->setObjectName(QStringLiteral("detailsPlaceholder"));
    placeholder_->setAlignment(Qt::AlignCenter);
    placeholder_->setWordWrap(true);
    stack_->addWidget(placeholder_);

    auto *page = new QWidget(this);
    auto *v = new QVBoxLayout(page);
    v->setContentsMargins(0, 0, 0, 0);
    v->setSpacing(8);
    auto *head = new QHBoxLayout;
    title_ = new QLabel(page);
    title_->setObjectName(QStringLiteral("runTitle"));
    title_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    status_ = new QLabel(page);
    status_->setObjectName(QStringLiteral("statusPill"));
    head->addWidget(title_);
    head->addStretch(1);
    head->addWidget(status_);
    v->addLayout(head);
    meta_ = new QLabel(page);
    meta_->setObjectName(QStringLiteral("runMeta"));
    meta_->setTextFormat(Qt::RichText);
    meta_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    v->addWidget(meta_);
    run_failure_ = new QLabel(page);
    run_failure_->setObjectName(QStringLiteral("runFailure"));
    run_failure_->setWordWrap(true);
    v->addWidget(run_failure_);
    simulated_ = new QLabel(page);
    simulated_->setObjectName(QStringLiteral("simulatedRun"));
    simulated_->setWordWrap(true);
    simulated_->setStyleSheet(QStringLiteral("color: #b44d00; font-weight: 700;"));
    v->addWidget(simulated_);
    chips_ = new QHBoxLayout;
    chips_->setSpacing(8);
    v->addLayout(chips_);
    chip_group_ = new QButtonGroup(this);
    chip_group_->setExclusive(true);
    connect(chip_group_, &QButtonGroup::idClicked, this, [this](int slot) { showUnit(slot); });

    tabs_ = new QTabWidget(page);
    tabs_->setObjectName(QStringLiteral("detailTabs"));
    tabs_->setDocumentMode(true);
    v->addWidget(tabs_, 1);

    // ---- the unit ----
    auto *scroll = unit_scroll_ = new QScrollArea(tabs_);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto *unit = new QWidget(scroll);
    unit->setObjectName(QStringLiteral("unitPage"));
    auto *u = new QVBoxLayout(unit);
    u->setContentsMargins(4, 10, 8, 8);
    u->setSpacing(6);
    auto *uh = new QHBoxLayout;
    unit_title_ = new QLabel(unit);
    unit_title_->setObjectName(QStringLiteral("unitTitle"));
    verdict_ = new QLabel(unit);
    verdict_->setObjectName(QStringLiteral("verdictBadge"));
    verdict_->setAlignment(Qt::AlignCenter);
    uh->addWidget(unit_title_);
    uh->addStretch(1);
    uh->addWidget(verdict_);
    u->addLayout(uh);
    reason_ = new QLabel(unit);
    reason_->setObjectName(QStringLiteral("unitReason"));
    reason_->setWordWrap(true);
    u->addWidget(reason_);
    no_matrix_ = new QLabel(tr("No alignment was computed for this unit: the run stopped before its matrix existed."), unit);
    no_matrix_->setObjectName(QStringLiteral("noMatrix"));
    no_matrix_->setWordWrap(true);
    u->addWidget(no_matrix_);

    matrices_ = new QWidget(unit);
    auto *mg = new QGridLayout(matrices_);
    mg->setContentsMargins(0, 0, 0, 0);
    mg->setHorizontalSpacing(16);
    mg->setVerticalSpacing(4);
    const QStringList xyz{QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")};
    mg->addWidget(sectionTitle(tr("M  (± standard uncertainty)"), matrices_), 0, 0);
    mg->addWidget(sectionTitle(tr("M⁻¹  (applied by the host)"), matrices_), 0, 1);
    m_ = grid(3, xyz, xyz, matrices_);
    m_->setObjectName(QStringLiteral("matrixM"));
    m_inv_ = grid(3, xyz, xyz, matrices_);
    m_inv_->setObjectName(QStringLiteral("matrixMinv"));
    m_->verticalHeader()->setDefaultSectionSize(42);  // the value, and under it its uncertainty
    m_inv_->verticalHeader()->setDefaultSectionSize(42);
    fitRows(m_);
    fitRows(m_inv_);
    mg->addWidget(m_, 1, 0);
    mg->addWidget(m_inv_, 1, 1);
    mg->setColumnStretch(0, 1);
    mg->setColumnStretch(1, 1);
    mg->addWidget(sectionTitle(tr("Misalignment (deg, gyro toward axis) and scale error"), matrices_), 2, 0, 1, 2);
    angles_ = grid(3, {tr("toward x"), tr("toward y"), tr("toward z"), tr("scale (ppm)")},
                   {tr("gyro x"), tr("gyro y"), tr("gyro z")}, matrices_);
    angles_->setObjectName(QStringLiteral("angles"));
    fitRows(angles_);
    mg->addWidget(angles_, 3, 0, 1, 2);
    mg->addWidget(sectionTitle(tr("Verification with M⁻¹ applied"), matrices_), 4, 0, 1, 2);
    // Two-line headers: the seven columns fit the panel whole (fitColumns).
    verification_ = grid(0, {tr("Rotation"), tr("Rate\n(deg/s)"), tr("Residual\n(deg)"), tr("Limit\n(deg)"), tr("Scale\n(ppm)"),
                             tr("Limit\n(ppm)"), tr("Result")},
                         {}, matrices_);
    verification_->setObjectName(QStringLiteral("verification"));
    mg->addWidget(verification_, 5, 0, 1, 2);
    verification_note_ = new QLabel(matrices_);
    verification_note_->setObjectName(QStringLiteral("note"));
    verification_note_->setWordWrap(true);
    mg->addWidget(verification_note_, 6, 0, 1, 2);
    u->addWidget(matrices_);
    u->addStretch(1);
    scroll->setWidget(unit);
    tabs_->addTab(scroll, tr("Unit"));

    // ---- the steps ----
    steps_ = new QTableWidget(0, 7, tabs_);
    steps_->setObjectName(QStringLiteral("steps"));
    steps_->setHorizontalHeaderLabels({tr("#"), tr("Step"), tr("State"), tr("Start (s)"), tr("Settle (s)"), tr("Averaging (s)"), tr("Samples")});
    steps_->verticalHeader()->hide();
    steps_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    steps_->setSelectionMode(QAbstractItemView::NoSelection);
    steps_->setAlternatingRowColors(true);
    steps_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    steps_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
    tabs_->addTab(steps_, tr("Steps"));

    stack_->addWidget(page);
    clear(tr("Select a run to see its units, matrices and steps."));
}

void RunDetailsPanel::clear(const QString &placeholder)
{
    run_.reset();
    slot_ = -1;
    placeholder_->setText(placeholder);
    stack_->setCurrentIndex(0);
}

void RunDetailsPanel::showRun(const db::RunDetails &run, int slot)
{
    run_ = run;
    const db::RunHeader &h = run.header;
    title_->setText(tr("Run %1").arg(h.uuid.left(8)));
    title_->setToolTip(h.uuid);
    status_->setText(statusText(run.status).toUpper());
    status_->setStyleSheet(QStringLiteral("background: %1;").arg(statusColor(run.status).name()));
    auto row = [](const QString &k, const QString &v) {
        return QStringLiteral("<td style='color:#627d98; padding-right:6px'>%1</td><td style='padding-right:18px'>%2</td>")
            .arg(k.toHtmlEscaped(), v.toHtmlEscaped());
    };
    meta_->setText(QStringLiteral("<table>"
                                  "<tr>%1%2</tr><tr>%3%4</tr><tr>%5%6</tr><tr>%7%8</tr></table>")
                       .arg(row(tr("Started"), utcText(h.started_utc) + tr(" UTC")), row(tr("Station"), h.station_id),
                            row(tr("Ended"), run.ended_utc.isValid() ? utcText(run.ended_utc) + tr(" UTC") : tr("still running")),
                            row(tr("Fixture"), h.fixture_id), row(tr("Operator"), h.operator_name),
                            row(tr("Profile"), QStringLiteral("%1 %2").arg(h.profile_name, h.profile_version)),
                            row(tr("Uuid"), h.uuid), row(tr("Software"), QStringLiteral("%1 (%2)").arg(h.software_version, h.source_revision))));
    const QString failure = run.failure_message.isEmpty() ? run.failure_codes.join(QStringLiteral(", ")) : run.failure_message;
    run_failure_->setText(failure);
    run_failure_->setVisible(!failure.isEmpty());
    simulated_->setText(h.sim_seed ? tr("SIMULATED STATION (seed %1): this run comes from the simulator; it is not a calibration "
                                        "of physical hardware.")
                                         .arg(*h.sim_seed)
                                   : QString());
    simulated_->setVisible(h.sim_seed.has_value());
    for (QTableWidget *t : {m_, m_inv_, angles_})
        fitColumns(t, true);
    fitColumns(verification_, false);

    const report::ProfileSource profile = report::profileAsRun(run);
    limits_known_ = profile.profile.has_value();
    if (limits_known_) {
        limit_residual_deg_ = profile.profile->limits.max_residual_misalignment_deg;
        limit_residual_ppm_ = profile.profile->limits.max_residual_scale_error_ppm;
    }
    profile_note_ = profile.note;

    for (QAbstractButton *b : chip_group_->buttons()) {
        chip_group_->removeButton(b);
        delete b;
    }
    for (const db::RunUnit &ru : h.units) {
        const auto r = std::find_if(run.units.begin(), run.units.end(), [&](const db::UnitResult &x) { return x.slot == ru.slot; });
        const db::Verdict verdict = r == run.units.end() ? db::Verdict::Pending : r->verdict;
        auto *chip = new QPushButton(QStringLiteral("%1\n%2").arg(ru.serial, verdictText(verdict)), this);
        chip->setObjectName(QStringLiteral("unitChip"));
        chip->setCheckable(true);
        chip->setProperty("slot", ru.slot);
        chip->setStyleSheet(QStringLiteral("QPushButton#unitChip { border-left: 6px solid %1; }"
                                           "QPushButton#unitChip:checked { background: %1; color: white; }")
                                .arg(verdictColor(verdict).name()));
        chip_group_->addButton(chip, ru.slot);
        chips_->addWidget(chip);
    }
    fillSteps();
    stack_->setCurrentIndex(1);
    const bool has = std::any_of(h.units.begin(), h.units.end(), [&](const db::RunUnit &x) { return x.slot == slot; });
    if (has)
        showUnit(slot);
    else if (!h.units.empty())
        showUnit(h.units.front().slot);
}

bool RunDetailsPanel::selectUnit(int slot)
{
    if (!run_ || !chip_group_->button(slot))
        return false;
    showUnit(slot);
    return true;
}

void RunDetailsPanel::showUnit(int slot)
{
    if (!run_)
        return;
    const db::RunDetails &run = *run_;
    const auto ru = std::find_if(run.header.units.begin(), run.header.units.end(), [&](const db::RunUnit &x) { return x.slot == slot; });
    const auto r = std::find_if(run.units.begin(), run.units.end(), [&](const db::UnitResult &x) { return x.slot == slot; });
    if (ru == run.header.units.end())
        return;
    slot_ = slot;
    if (QAbstractButton *b = chip_group_->button(slot))
        b->setChecked(true);
    const db::UnitResult result = r == run.units.end() ? db::UnitResult{} : *r;
    unit_scroll_->verticalScrollBar()->setValue(0);  // another unit: its verdict first, at the top
    unit_title_->setText(tr("%1  ·  slot %2").arg(ru->serial).arg(slot + 1));
    verdict_->setText(verdictText(result.verdict));
    verdict_->setStyleSheet(QStringLiteral("background: %1;").arg(verdictColor(result.verdict).name()));
    reason_->setText(result.failure_reason.isEmpty() ? (result.verdict == db::Verdict::Pass ? tr("Within every limit of the profile.") : QString())
                                                     : result.failure_reason);
    reason_->setVisible(!reason_->text().isEmpty());
    const bool matrix = r != run.units.end() && result.has_matrix;
    no_matrix_->setVisible(!matrix);
    if (!matrix && result.verdict == db::Verdict::Pending)
        no_matrix_->setText(run.status == db::RunStatus::Running ? tr("The run is still running: this unit has no result yet.")
                                                                 : tr("The run ended before this unit had a result."));
    else if (!matrix)
        no_matrix_->setText(tr("No alignment was computed for this unit: the run stopped before its matrix existed."));
    matrices_->setVisible(matrix);
    emit unitSelected(slot);
    if (!matrix)
        return;

    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            setCell(m_, i, j, QStringLiteral("%1\n±%2").arg(matrixText(result.M(i, j)), matrixText(result.M_u(i, j))));
            setCell(m_inv_, i, j, matrixText(result.M_inv(i, j)));
            if (i == j)
                setCell(angles_, i, j, QStringLiteral("—"), Qt::AlignCenter, QColor(0x9a, 0xa5, 0xb1));
            else
                setCell(angles_, i, j, QString::number(result.phi_deg(i, j), 'f', 4));
        }
    for (int i = 0; i < 3; ++i)
        setCell(angles_, i, 3, QString::number(result.scale_error_ppm[i], 'f', 1));

    const std::vector<report::VerificationRow> rows = report::verificationRows(run, slot);
    verification_->setRowCount(int(rows.size()));
    for (int k = 0; k < int(rows.size()); ++k) {
        const report::VerificationRow &v = rows[std::size_t(k)];
        const bool ok = v.misalignment_deg <= limit_residual_deg_ && std::abs(v.scale_error_ppm) <= limit_residual_ppm_;
        setCell(verification_, k, 0, tr("about %1").arg(v.axis), Qt::AlignLeft | Qt::AlignVCenter);
        setCell(verification_, k, 1, QString::number(v.rate_dps, 'f', 1));
        setCell(verification_, k, 2, QString::number(v.misalignment_deg, 'f', 4));
        setCell(verification_, k, 3, limits_known_ ? QString::number(limit_residual_deg_, 'f', 4) : tr("n/a"), Qt::AlignRight | Qt::AlignVCenter,
                QColor(0x62, 0x7d, 0x98));
        setCell(verification_, k, 4, QString::number(v.scale_error_ppm, 'f', 1));
        setCell(verification_, k, 5, limits_known_ ? QString::number(limit_residual_ppm_, 'f', 1) : tr("n/a"), Qt::AlignRight | Qt::AlignVCenter,
                QColor(0x62, 0x7d, 0x98));
        if (limits_known_)
            setCell(verification_, k, 6, ok ? tr("PASS") : tr("FAIL"), Qt::AlignCenter,
                    verdictColor(ok ? db::Verdict::Pass : db::Verdict::Fail), true);
        else
            setCell(verification_, k, 6, QStringLiteral("—"), Qt::AlignCenter);
    }
    fitRows(verification_);
    verification_->setVisible(!rows.empty());
    QString note;
    if (rows.empty())
        note = tr("No verification windows are stored for this unit.");
    else if (!limits_known_)
        note = tr("Limits not available: %1.").arg(profile_note_.value_or(QString()));
    else
        note = tr("Limits of profile %1 %2 (limits version %3).").arg(run.header.profile_name, run.header.profile_version, run.header.limits_version);
    if (result.residual_misalignment_deg)
        note += QLatin1Char(' ') + tr("Stored worst residual: %1 deg, %2 ppm.")
                                       .arg(*result.residual_misalignment_deg, 0, 'f', 4)
                                       .arg(result.residual_scale_error_ppm.value_or(0), 0, 'f', 1);
    verification_note_->setText(note);
}

void RunDetailsPanel::fillSteps()
{
    const db::RunDetails &run = *run_;
    const report::RunReportData data = report::buildRunReport(run);
    const bool ended_early = run.status == db::RunStatus::Aborted || run.status == db::RunStatus::Error ||
                             run.status == db::RunStatus::Running;
    const int extra = ended_early ? 1 : 0;
    steps_->setRowCount(int(data.timeline.size()) + extra);
    const QColor muted(0x62, 0x7d, 0x98);
    for (int k = 0; k < int(data.timeline.size()); ++k) {
        const report::TimelineRow &t = data.timeline[std::size_t(k)];
        setCell(steps_, k, 0, QString::number(stepNumber(t.seq)));
        setCell(steps_, k, 1, timelineStepName(t), Qt::AlignLeft | Qt::AlignVCenter);
        setCell(steps_, k, 2, tr("done"), Qt::AlignLeft | Qt::AlignVCenter, verdictColor(db::Verdict::Pass));
        setCell(steps_, k, 3, QString::number(t.start_s, 'f', 1));
        setCell(steps_, k, 4, k == 0 ? QStringLiteral("—") : QString::number(t.gap_s, 'f', 1));
        setCell(steps_, k, 5, QString::number(t.window_s, 'f', 1));
        setCell(steps_, k, 6, QString::number(t.samples));
    }
    if (extra) {
        const int k = int(data.timeline.size());
        setCell(steps_, k, 0, QString());
        const QString what = run.status == db::RunStatus::Running ? tr("in progress")
                             : run.failure_message.isEmpty()      ? run.failure_codes.join(QStringLiteral(", "))
                                                                  : run.failure_message;
        setCell(steps_, k, 1, what, Qt::AlignLeft | Qt::AlignVCenter, muted);
        setCell(steps_, k, 2, statusText(run.status), Qt::AlignLeft | Qt::AlignVCenter, statusColor(run.status), true);
        for (int c = 3; c < 7; ++c)
            setCell(steps_, k, c, QString());
    }
}

}  // namespace imualign::ui
