#include "imualign/ui/history_view.h"

#include "imualign/ui/history_style.h"
#include "imualign/ui/run_details_panel.h"
#include "imualign/ui/run_list_loader.h"
#include "imualign/ui/run_list_model.h"

#include "imualign/db/results_store.h"
#include "imualign/station/station_session.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QFileInfo>
#include <QFrame>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSplitter>
#include <QStyle>
#include <QTableView>
#include <QTimeZone>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <memory>

namespace imualign::ui {
namespace {

// Reads open the file read-only for as long as they take: no lock held
// between refreshes, and a missing file is a message rather than a new database.
std::unique_ptr<db::ResultsStore> openReadOnly(const QString &path)
{
    return db::openStationStore(path, /*read_only=*/true);
}

QFrame *panel(QWidget *parent)
{
    auto *f = new QFrame(parent);
    f->setObjectName(QStringLiteral("panel"));
    return f;
}

}  // namespace

HistoryView::HistoryView(HistoryViewOptions options, QWidget *parent)
    : QWidget(parent), options_(std::move(options)), limit_(std::max(1, options_.page_size))
{
    setObjectName(QStringLiteral("historyView"));
    setAttribute(Qt::WA_StyledBackground);
    setStyleSheet(historyViewStyleSheet());
    try {
        db_path_ = options_.db_path.isEmpty()
                       ? station::resolveDatabasePath({}, station::loadStation(options_.station_path).config)
                       : options_.db_path;
    } catch (const std::exception &e) {
        db_problem_ = QString::fromUtf8(e.what());
    }
    buildUi();
    loader_ = new RunListLoader;  // no parent: it lives on thread_
    loader_->moveToThread(&thread_);
    connect(&thread_, &QThread::finished, loader_, &QObject::deleteLater);
    connect(loader_, &RunListLoader::loaded, this, &HistoryView::onLoaded, Qt::QueuedConnection);
    thread_.setObjectName(QStringLiteral("history-queries"));
    thread_.start();
    refresh();
}

HistoryView::~HistoryView()
{
    thread_.quit();  // a query in progress finishes first; its answer is dropped
    thread_.wait();
}

void HistoryView::buildUi()
{
    auto *root = new QVBoxLayout(this);
    root->setContentsMargins(20, 14, 20, 16);
    root->setSpacing(10);
    root->addLayout(buildHeader());
    root->addWidget(buildFilters());
    root->addWidget(buildBanner());

    // ---- the runs | the selected run ----
    auto *split = new QSplitter(Qt::Horizontal, this);
    split->setObjectName(QStringLiteral("historySplit"));
    split->setChildrenCollapsible(false);
    QWidget *left = buildRunList(split);
    QWidget *right = buildRunPanel(split);
    split->addWidget(left);
    split->addWidget(right);
    split->setStretchFactor(0, 1);
    split->setStretchFactor(1, 1);
    split->setSizes({672, 568});
    root->addWidget(split, 1);

    connectUi();
}

QLayout *HistoryView::buildHeader()
{
    auto *header = new QHBoxLayout;
    header->setSpacing(14);
    auto *title = new QLabel(tr("Run history"), this);
    title->setObjectName(QStringLiteral("title"));
    db_label_ = new QLabel(db_path_.isEmpty() ? tr("no results database") : tr("results database %1").arg(db_path_), this);
    db_label_->setObjectName(QStringLiteral("subtitle"));
    db_label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    db_label_->setWordWrap(true);  // a long path must not widen the window
    header->addWidget(title, 0, Qt::AlignBaseline);
    header->addWidget(db_label_, 1, Qt::AlignBaseline);
    refresh_ = new QPushButton(tr("Refresh"), this);
    refresh_->setObjectName(QStringLiteral("refresh"));
    refresh_->setShortcut(QKeySequence::Refresh);
    header->addWidget(refresh_);
    return header;

}

QWidget *HistoryView::buildFilters()
{
    auto *filters = panel(this);
    auto *fl = new QHBoxLayout(filters);
    fl->setContentsMargins(14, 10, 14, 10);
    fl->setSpacing(8);
    auto label = [&](const QString &text) {
        auto *l = new QLabel(text, filters);
        l->setObjectName(QStringLiteral("filterLabel"));
        fl->addWidget(l);
    };
    label(tr("Serial"));
    serial_ = new QLineEdit(filters);
    serial_->setObjectName(QStringLiteral("serialFilter"));
    serial_->setPlaceholderText(tr("part of a serial"));
    serial_->setClearButtonEnabled(true);
    serial_->setMinimumWidth(130);
    serial_->setMaximumWidth(260);
    fl->addWidget(serial_, 1);
    dates_ = new QCheckBox(tr("Started"), filters);
    dates_->setToolTip(tr("Only runs started on these UTC dates (both days included)"));
    dates_->setObjectName(QStringLiteral("dateFilter"));
    fl->addWidget(dates_);
    const QDate today = QDateTime::currentDateTimeUtc().date();
    from_ = new QDateEdit(today.addDays(-30), filters);
    from_->setObjectName(QStringLiteral("fromDate"));
    to_ = new QDateEdit(today, filters);
    to_->setObjectName(QStringLiteral("toDate"));
    for (QDateEdit *d : {from_, to_}) {
        d->setCalendarPopup(true);
        d->setDisplayFormat(QStringLiteral("yyyy-MM-dd"));
        d->setEnabled(false);
        d->setToolTip(tr("UTC dates, both days included"));
    }
    fl->addWidget(from_);
    label(tr("to"));
    fl->addWidget(to_);
    label(tr("Verdict"));
    verdict_ = new QComboBox(filters);
    verdict_->setObjectName(QStringLiteral("verdictFilter"));
    verdict_->addItem(tr("Any"), QString());
    verdict_->addItem(tr("Pass"), QStringLiteral("pass"));
    verdict_->addItem(tr("Fail"), QStringLiteral("fail"));
    verdict_->addItem(tr("Error"), QStringLiteral("error"));
    verdict_->addItem(tr("Aborted"), QStringLiteral("aborted"));
    verdict_->setToolTip(tr("Pass, Fail, Error: runs with a unit of that verdict (the unit of the serial, when one is given). "
                            "Aborted: runs that were aborted."));
    fl->addWidget(verdict_);
    label(tr("Station"));
    station_ = new QComboBox(filters);
    station_->setObjectName(QStringLiteral("stationFilter"));
    station_->addItem(tr("All stations"), QString());
    station_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    fl->addWidget(station_);
    fl->addStretch(1);
    return filters;

}

QWidget *HistoryView::buildBanner()
{
    banner_ = new QFrame(this);
    banner_->setObjectName(QStringLiteral("banner"));
    auto *bl = new QHBoxLayout(banner_);
    bl->setContentsMargins(14, 8, 8, 8);
    banner_text_ = new QLabel(banner_);
    banner_text_->setObjectName(QStringLiteral("bannerText"));
    banner_text_->setWordWrap(true);
    banner_text_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    bl->addWidget(banner_text_, 1);
    auto *dismiss = new QPushButton(tr("Dismiss"), banner_);
    dismiss->setObjectName(QStringLiteral("bannerDismiss"));
    connect(dismiss, &QPushButton::clicked, this, [this] { showMessage({}, false); });
    bl->addWidget(dismiss, 0, Qt::AlignTop);
    banner_->hide();
    return banner_;

}

QWidget *HistoryView::buildRunList(QWidget *parent)
{
    auto *left = panel(parent);
    auto *ll = new QVBoxLayout(left);
    ll->setContentsMargins(0, 0, 0, 8);
    ll->setSpacing(6);
    model_ = new RunListModel(this);
    table_ = new QTableView(left);
    table_->setObjectName(QStringLiteral("runTable"));
    table_->setModel(model_);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setAlternatingRowColors(true);
    table_->setShowGrid(false);
    table_->setWordWrap(false);
    table_->verticalHeader()->hide();
    table_->verticalHeader()->setDefaultSectionSize(28);
    table_->horizontalHeader()->setHighlightSections(false);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setSectionResizeMode(RunListModel::Status, QHeaderView::Stretch);
    table_->horizontalHeader()->setMinimumSectionSize(40);
    table_->setHorizontalScrollMode(QAbstractItemView::ScrollPerPixel);
    ll->addWidget(table_, 1);
    auto *foot = new QHBoxLayout;
    foot->setContentsMargins(12, 0, 12, 0);
    showing_ = new QLabel(left);
    showing_->setObjectName(QStringLiteral("showing"));
    more_ = new QPushButton(tr("Show more"), left);
    more_->setObjectName(QStringLiteral("showMore"));
    foot->addWidget(showing_, 1);
    foot->addWidget(more_);
    ll->addLayout(foot);
    return left;
}

QWidget *HistoryView::buildRunPanel(QWidget *parent)
{
    auto *right = panel(parent);
    auto *rl = new QVBoxLayout(right);
    rl->setContentsMargins(12, 12, 12, 12);
    rl->setSpacing(8);
    details_ = new RunDetailsPanel(right);
    rl->addWidget(details_, 1);
    auto *actions = new QHBoxLayout;
    actions->setSpacing(8);
    export_ = new QPushButton(tr("Export matrix…"), right);
    export_->setObjectName(QStringLiteral("exportMatrix"));
    export_->setToolTip(tr("The selected unit's M⁻¹ as JSON, CSV or a C header, as `imualign db export` writes it"));
    certificate_ = new QPushButton(tr("Certificate PDF…"), right);
    certificate_->setObjectName(QStringLiteral("certificate"));
    certificate_->setToolTip(tr("The selected unit's calibration certificate, as `imualign report unit` writes it"));
    run_report_ = new QPushButton(tr("Run report PDF…"), right);
    run_report_->setObjectName(QStringLiteral("runReport"));
    run_report_->setToolTip(tr("The run's report, as `imualign report run` writes it"));
    actions->addStretch(1);
    actions->addWidget(export_);
    actions->addWidget(certificate_);
    actions->addWidget(run_report_);
    rl->addLayout(actions);
    return right;
}

void HistoryView::connectUi()
{
    filter_timer_ = new QTimer(this);
    filter_timer_->setSingleShot(true);
    filter_timer_->setInterval(250);  // typing a serial: one query when the typing pauses
    connect(filter_timer_, &QTimer::timeout, this, &HistoryView::refresh);
    connect(serial_, &QLineEdit::textChanged, this, &HistoryView::scheduleRefresh);
    connect(serial_, &QLineEdit::returnPressed, this, &HistoryView::refresh);
    connect(dates_, &QCheckBox::toggled, this, [this](bool on) {
        from_->setEnabled(on);
        to_->setEnabled(on);
        scheduleRefresh();
    });
    connect(from_, &QDateEdit::dateChanged, this, [this](QDate d) {
        to_->setMinimumDate(d);  // an empty range is a typing slip, not a question
        scheduleRefresh();
    });
    connect(to_, &QDateEdit::dateChanged, this, &HistoryView::scheduleRefresh);
    connect(verdict_, &QComboBox::currentIndexChanged, this, &HistoryView::scheduleRefresh);
    connect(station_, &QComboBox::currentIndexChanged, this, &HistoryView::scheduleRefresh);
    connect(refresh_, &QPushButton::clicked, this, &HistoryView::refresh);
    connect(more_, &QPushButton::clicked, this, &HistoryView::showMore);
    connect(table_->selectionModel(), &QItemSelectionModel::selectionChanged, this, &HistoryView::onSelectionChanged);
    connect(details_, &RunDetailsPanel::unitSelected, this, &HistoryView::updateActions);
    connect(export_, &QPushButton::clicked, this, &HistoryView::onExportClicked);
    connect(certificate_, &QPushButton::clicked, this, &HistoryView::onCertificateClicked);
    connect(run_report_, &QPushButton::clicked, this, &HistoryView::onRunReportClicked);
}

void HistoryView::scheduleRefresh()
{
    limit_ = std::max(1, options_.page_size);  // new filters: back to the first page
    filter_timer_->start();
}

void HistoryView::showMore()
{
    limit_ += std::max(1, options_.page_size);
    refresh();
}

db::RunFilter HistoryView::filter() const
{
    db::RunFilter f;
    f.serial_contains = serial_->text().trimmed();
    const QString verdict = verdict_->currentData().toString();
    if (verdict == QLatin1String("aborted"))
        f.status = db::RunStatus::Aborted;
    else if (!verdict.isEmpty())
        f.unit_verdict = db::verdictFromString(verdict);
    if (dates_->isChecked()) {
        f.since_utc = QDateTime(from_->date(), QTime(0, 0), QTimeZone::utc());
        f.until_utc = QDateTime(to_->date().addDays(1), QTime(0, 0), QTimeZone::utc());  // the end day included
    }
    f.station_id = station_->currentData().toString();
    return f;
}

void HistoryView::refresh()
{
    filter_timer_->stop();
    ++generation_;  // an answer still on its way is stale now
    auto empty = [this](const QString &placeholder) {
        loading_ = false;
        model_->setRuns({});
        total_ = 0;
        selected_uuid_.clear();
        details_->clear(placeholder);
        more_->hide();
        updateActions();
    };
    if (db_path_.isEmpty()) {
        empty(tr("No runs to show."));
        showing_->setText(QString());
        showMessage(tr("Cannot find the results database: %1").arg(db_problem_), true);
        emit refreshed();
        return;
    }
    if (!QFileInfo::exists(db_path_) && seen_db_) {
        empty(tr("No runs to show."));
        showing_->setText(QString());
        showMessage(tr("The results database %1 is gone: it was there at the last refresh (moved, renamed or removed?)").arg(db_path_), true);
        emit refreshed();
        return;
    }
    if (!QFileInfo::exists(db_path_)) {
        // A new station: the first run creates the file. Not an error, but the
        // view says where it looks.
        empty(tr("No runs yet.\nThe results database %1 does not exist: the first run creates it.").arg(db_path_));
        showing_->setText(tr("No runs"));
        if (message_error_)
            showMessage({}, false);
        emit refreshed();
        return;
    }
    loading_ = true;
    showing_->setText(tr("Loading…"));
    const quint64 generation = generation_;
    const QString path = db_path_;
    const db::RunFilter f = filter();
    const int limit = limit_;
    RunListLoader *loader = loader_;
    QMetaObject::invokeMethod(loader_, [loader, generation, path, f, limit] { loader->load(generation, path, f, limit); },
                              Qt::QueuedConnection);
}

void HistoryView::onLoaded(quint64 generation, const db::RunPage &loaded, const QStringList &stations, const QString &error)
{
    if (generation != generation_)
        return;  // a newer request is on its way
    loading_ = false;
    const QString keep = selected_uuid_;
    const int keep_slot = details_->selectedSlot();
    if (!error.isEmpty()) {
        model_->setRuns({});
        total_ = 0;
        selected_uuid_.clear();
        details_->clear(tr("No runs to show."));
        showing_->setText(QString());
        more_->hide();
        showMessage(tr("Cannot read the results database: %1").arg(error), true);
        updateActions();
        emit refreshed();
        return;
    }
    db::RunPage page = loaded;
    // The station list follows the database; the choice is kept while it exists.
    const QString chosen = station_->currentData().toString();
    QStringList have;
    for (int i = 1; i < station_->count(); ++i)
        have << station_->itemData(i).toString();
    if (have != stations) {
        const QSignalBlocker block(station_);
        station_->clear();
        station_->addItem(tr("All stations"), QString());
        for (const QString &st : stations)
            station_->addItem(st, st);
        station_->setCurrentIndex(std::max(0, station_->findData(chosen)));
    }
    seen_db_ = true;
    total_ = page.total;
    const qint64 shown = qint64(page.runs.size());
    {
        const QSignalBlocker block(table_->selectionModel());
        model_->setUnitFilter(serial_->text());
        model_->setRuns(std::move(page.runs));
    }
    showing_->setText(shown == total_ ? tr("%n run(s)", nullptr, int(total_)) : tr("Showing %1 of %2 runs").arg(shown).arg(total_));
    more_->setVisible(shown < total_);
    if (message_error_)
        showMessage({}, false);  // the database reads again
    const int row = model_->rowOf(keep);
    if (row >= 0) {
        // The details are read again: a running run may have finished.
        const QSignalBlocker block(table_->selectionModel());
        table_->selectRow(row);
        selected_uuid_ = keep;
        if (const auto run = loadRun(keep, tr("Show run")))
            details_->showRun(*run, keep_slot);
    } else {
        selected_uuid_.clear();
        details_->clear(model_->rowCount() ? tr("Select a run to see its units, matrices and steps.")
                                           : tr("No run matches the filters."));
    }
    updateActions();
    emit refreshed();
}

void HistoryView::onSelectionChanged()
{
    const QModelIndexList rows = table_->selectionModel()->selectedRows();
    if (rows.isEmpty()) {
        selected_uuid_.clear();
        details_->clear(tr("Select a run to see its units, matrices and steps."));
        updateActions();
        return;
    }
    const QString uuid = rows.front().data(RunListModel::RunUuidRole).toString();
    if (uuid == selected_uuid_)
        return;
    selected_uuid_ = uuid;
    if (const auto run = loadRun(uuid, tr("Show run")))
        details_->showRun(*run, filteredSlot(*run));
    else
        details_->clear(tr("The run could not be read."));
    updateActions();
}

bool HistoryView::selectRun(const QString &uuid)
{
    const int row = model_->rowOf(uuid);
    if (row < 0)
        return false;
    table_->selectRow(row);
    table_->scrollTo(model_->index(row, 0));
    return selected_uuid_ == uuid && details_->hasRun();
}

bool HistoryView::selectUnit(int slot) { return details_->selectUnit(slot); }

int HistoryView::selectedSlot() const { return details_->selectedSlot(); }

// The slot of the run's first unit the serial filter names (-1: none, or no filter).
int HistoryView::filteredSlot(const db::RunDetails &run) const
{
    QStringList serials;
    for (const db::RunUnit &u : run.header.units)
        serials << u.serial;
    const int k = RunListModel::filteredSlot(serials, serial_->text());
    return k < 0 ? -1 : run.header.units[std::size_t(k)].slot;
}

void HistoryView::updateActions()
{
    const bool run = !selected_uuid_.isEmpty() && details_->hasRun();
    const bool unit = run && details_->selectedSlot() >= 0;
    // As `imualign db export`: only a passing unit's M⁻¹ goes to a host, so
    // the button says why before any file dialog, not after.
    QString refusal;
    if (unit) {
        const db::RunDetails &r = *details_->run();
        const int slot = details_->selectedSlot();
        const auto ru = std::find_if(r.header.units.begin(), r.header.units.end(), [&](const db::RunUnit &u) { return u.slot == slot; });
        const auto res = std::find_if(r.units.begin(), r.units.end(), [&](const db::UnitResult &u) { return u.slot == slot; });
        const db::Verdict v = res == r.units.end() ? db::Verdict::Pending : res->verdict;
        const QString serial = ru == r.header.units.end() ? QString() : ru->serial;
        if (v != db::Verdict::Pass)
            refusal = tr("%1 did not pass (%2): only a passing unit's M⁻¹ is exported.").arg(serial, verdictText(v)) +
                      (res != r.units.end() && !res->failure_reason.isEmpty() ? tr(" Reason: %1").arg(res->failure_reason) : QString());
        else if (!res->has_matrix)
            refusal = tr("%1 has no matrix in this run.").arg(serial);
    }
    export_->setEnabled(unit && refusal.isEmpty());
    export_->setToolTip(refusal.isEmpty() ? tr("The selected unit's M⁻¹ as JSON, CSV or a C header, as `imualign db export` writes it")
                                          : refusal);
    certificate_->setEnabled(unit);
    run_report_->setEnabled(run);
}

QString HistoryView::message() const { return banner_->isHidden() ? QString() : banner_text_->text(); }

void HistoryView::showMessage(const QString &text, bool error)
{
    message_error_ = error && !text.isEmpty();
    banner_text_->setText(text);
    banner_->setProperty("kind", error ? QStringLiteral("error") : QStringLiteral("info"));
    banner_->style()->unpolish(banner_);
    banner_->style()->polish(banner_);
    banner_->setVisible(!text.isEmpty());
}

std::optional<db::RunDetails> HistoryView::loadRun(const QString &uuid, const QString &action)
{
    try {
        if (db_path_.isEmpty())
            throw db::StoreError(tr("no results database: %1").arg(db_problem_));
        const auto store = openReadOnly(db_path_);
        auto run = store->runDetails(uuid);
        if (!run)
            throw db::StoreError(tr("run %1 is no longer in %2").arg(uuid, db_path_));
        return run;
    } catch (const std::exception &e) {
        showMessage(tr("%1: %2").arg(action, QString::fromUtf8(e.what())), true);
        return std::nullopt;
    }
}

}  // namespace imualign::ui
