#include "imualign/ui/device_panel.h"

#include <QLabel>
#include <QVBoxLayout>

#include <cmath>

namespace imualign::ui {

QFrame *operatorPanel(const QString &title, QVBoxLayout *&body, QWidget *parent)
{
    auto *f = new QFrame(parent);
    f->setObjectName(QStringLiteral("panel"));
    body = new QVBoxLayout(f);
    body->setContentsMargins(16, 12, 16, 14);
    body->setSpacing(8);
    auto *t = new QLabel(title.toUpper(), f);
    t->setObjectName(QStringLiteral("panelTitle"));
    body->addWidget(t);
    return f;
}

DevicePanel::DevicePanel(int slot_count, double backlog_warn_age_s, QWidget *parent)
    : QFrame(parent), backlog_warn_age_s_(backlog_warn_age_s)
{
    setObjectName(QStringLiteral("panel"));
    auto *body = new QVBoxLayout(this);
    body->setContentsMargins(16, 12, 16, 14);
    body->setSpacing(8);
    auto *title = new QLabel(tr("Devices").toUpper(), this);
    title->setObjectName(QStringLiteral("panelTitle"));
    body->addWidget(title);
    table_status_ = new QLabel(this);
    table_status_->setObjectName(QStringLiteral("device"));
    table_status_->setWordWrap(true);
    body->addWidget(table_status_);
    chamber_status_ = new QLabel(this);
    chamber_status_->setObjectName(QStringLiteral("chamberStatus"));
    chamber_status_->setWordWrap(true);
    chamber_status_->hide();
    body->addWidget(chamber_status_);
    for (int k = 0; k < slot_count; ++k) {
        auto *l = new QLabel(this);
        l->setObjectName(QStringLiteral("device"));
        l->setWordWrap(false);  // one line per unit; a long error is cut here and whole in the tooltip
        l->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
        l->setMinimumHeight(l->sizeHint().height());
        body->addWidget(l);
        unit_status_.push_back(l);
    }
    body->addStretch(1);
    backlog_status_ = new QLabel(this);
    backlog_status_->setObjectName(QStringLiteral("backlog"));
    backlog_status_->setWordWrap(true);
    backlog_status_->setText(tr("<span style='color:#9fb3c8'>●</span> Central database: checking…"));
    body->addWidget(backlog_status_);
}

void DevicePanel::startRun(int run_units)
{
    run_units_ = run_units;
    last_frames_.assign(unit_status_.size(), 0);
    for (QLabel *l : unit_status_)
        l->clear();
    table_failing_ = false;
    streams_seen_ = false;
    clock_.start();
    last_ms_ = 0;
    table_status_->setText(tr("<span style='color:#9fb3c8'>●</span> Rate table: connecting…"));
    chamber_fault_ = false;
    setChamberLine(chamber_used_ ? tr("<span style='color:#9fb3c8'>●</span> Chamber: connecting…")
                                 : tr("<span style='color:#9fb3c8'>●</span> Chamber: not used by this profile"));
}

void DevicePanel::setChamberStation(const QString &link, const QString &map, bool used)
{
    chamber_link_ = link.isEmpty() ? QString() : tr("%1 · map %2").arg(link, map);
    chamber_used_ = used;
    chamber_status_->setVisible(!chamber_link_.isEmpty());
    if (!chamber_link_.isEmpty())
        setChamberLine(tr("<span style='color:#9fb3c8'>●</span> Chamber: idle"));
}

void DevicePanel::setChamberLine(const QString &html)
{
    if (chamber_link_.isEmpty())
        return;
    const QString text = html + QStringLiteral("<br><span style='font-size:11pt; color:#52606d'>%1</span>").arg(chamber_link_.toHtmlEscaped());
    if (chamber_status_->text() != text)
        chamber_status_->setText(text);
    chamber_status_->setProperty("fault", chamber_fault_);
}

QString DevicePanel::chamberText() const { return chamber_link_.isEmpty() ? QString() : chamber_status_->text(); }

void DevicePanel::showChamber(const ChamberReading &r)
{
    if (chamber_fault_)
        return;  // the fault stays in view until the next run
    QStringList problems;
    if (r.door_open)
        problems << tr("DOOR OPEN");
    if (r.high_limit)
        problems << tr("OVER-TEMPERATURE LIMIT");
    if (r.low_limit)
        problems << tr("UNDER-TEMPERATURE LIMIT");
    if (r.alarm)
        problems << (r.alarm_code ? tr("ALARM %1").arg(r.alarm_code) : tr("ALARM"));
    const QString state = tr("%1 °C, set point %2 °C, %3, %4")
                              .arg(QString::number(r.process_c, 'f', 1), QString::number(r.set_point_c, 'f', 1),
                                   r.ramp_c_per_min > 0 ? tr("ramp %1 °C/min").arg(QString::number(r.ramp_c_per_min, 'f', 1)) : tr("no ramp"),
                                   r.running ? tr("running") : tr("stopped"));
    if (problems.isEmpty())
        setChamberLine(tr("<span style='color:#1b873f'>●</span> Chamber: %1, door closed").arg(state));
    else
        setChamberLine(tr("<span style='color:#c62828'>●</span> Chamber: <b>%1</b> — %2").arg(problems.join(QStringLiteral(", ")), state));
}

void DevicePanel::chamberFault(const QString &text)
{
    chamber_fault_ = true;
    setChamberLine(tr("<span style='color:#c62828'>●</span> Chamber: <b>FAULT</b> — %1").arg(text.toHtmlEscaped()));
}

void DevicePanel::finishChamber(bool opened, bool safe, const QString &error)
{
    if (!opened) {
        if (!chamber_fault_)
            setChamberLine(tr("<span style='color:#9fb3c8'>●</span> Chamber: idle"));
        return;
    }
    const QString fault = chamber_fault_ ? chamber_status_->text().section(QStringLiteral("<br>"), 0, 0) + QStringLiteral("<br>") : QString();
    setChamberLine(fault + (safe ? tr("<span style='color:#1b873f'>●</span> Chamber: sent to its safe set point")
                                 : tr("<span style='color:#c62828'>●</span> Chamber: <b>SAFE STATE FAILED</b> — %1").arg(error.toHtmlEscaped())));
}

void DevicePanel::setTableText(const QString &html) { table_status_->setText(html); }

void DevicePanel::refresh(bool running, const std::vector<devices::ReaderStatus> &st, const devices::LiveTrace *trace)
{
    // A table that stopped answering shows here at once (the engine's retries
    // and its fault come later); the window never waits on it.
    if (running && trace) {
        const devices::LiveTableLink link = trace->tableLink();
        const bool failing = link.last_failed_ns > link.last_ok_ns;
        if (failing && !table_failing_)
            table_text_before_failure_ = table_status_->text();
        if (failing)
            table_status_->setText(tr("<span style='color:#c62828'>●</span> Rate table: NOT ANSWERING — %1")
                                       .arg(QString::fromStdString(link.last_error).toHtmlEscaped()));
        else if (table_failing_)
            table_status_->setText(table_text_before_failure_);
        table_failing_ = failing;
    }
    streams_seen_ = streams_seen_ || !st.empty();
    const qint64 now_ms = clock_.isValid() ? clock_.elapsed() : 0;
    const double dt_s = double(now_ms - last_ms_) * 1e-3;
    for (std::size_t k = 0; k < unit_status_.size(); ++k) {
        QString text;
        if (k >= st.size()) {
            if (running && streams_seen_)
                continue;  // the session is closing: keep the last status for finishRun()
            if (running)
                text = int(k) < run_units_ ? tr("<span style='color:#9fb3c8'>●</span> Slot %1: opening the port…").arg(k + 1)
                                           : tr("<span style='color:#9fb3c8'>●</span> Slot %1: not in use").arg(k + 1);
            else if (unit_status_[k]->text().isEmpty())
                text = tr("<span style='color:#9fb3c8'>●</span> Slot %1: idle").arg(k + 1);
            else
                continue;  // the last run's status stays until the next start
        } else {
            const devices::ReaderStatus &s = st[k];
            const std::uint64_t frames = s.counters.frames_ok;
            const double hz = dt_s > 0.2 && k < last_frames_.size() ? double(frames - std::min(frames, last_frames_[k])) / dt_s : 0;
            if (k < last_frames_.size())
                last_frames_[k] = frames;
            const bool streaming = s.open && !s.silent && !s.vanished;
            text = streaming ? tr("<span style='color:#1b873f'>●</span> Slot %1: streaming %L2/s, %L3 dropped").arg(k + 1).arg(std::lround(hz)).arg(s.counters.dropped_frames)
                             : tr("<span style='color:#c62828'>●</span> Slot %1: %2").arg(k + 1).arg(s.vanished ? tr("port vanished") : s.silent ? tr("silent") : s.error.isEmpty() ? tr("not open") : s.error.toHtmlEscaped());
        }
        unit_status_[k]->setText(text);
        unit_status_[k]->setToolTip(text);
    }
    if (dt_s > 0.2)
        last_ms_ = now_ms;
    if (!running && table_status_->text().isEmpty())
        table_status_->setText(tr("<span style='color:#9fb3c8'>●</span> Rate table: idle"));
}

void DevicePanel::finishRun(bool opened, bool table_stopped, bool table_lost, const QString &stop_error)
{
    // The session closed the ports with the run: say so, keep the drop counts.
    for (std::size_t k = 0; k < unit_status_.size(); ++k) {
        QString t = unit_status_[k]->text();
        if (int(k) >= run_units_)
            t.clear();
        else if (t.contains(QLatin1String("streaming")))
            t = tr("<span style='color:#9fb3c8'>●</span> Slot %1: closed after the run, %2").arg(k + 1).arg(t.section(QLatin1String(", "), -1));
        unit_status_[k]->setText(t.isEmpty() ? tr("<span style='color:#9fb3c8'>●</span> Slot %1: idle").arg(k + 1) : t);
    }
    if (!opened)
        table_status_->setText(tr("<span style='color:#c62828'>●</span> Rate table: not connected"));
    else
        table_status_->setText(table_stopped ? tr("<span style='color:#1b873f'>●</span> Rate table: stopped")
                               : table_lost ? tr("<span style='color:#c62828'>●</span> Rate table: NOT ANSWERING — the stop was not confirmed: %1").arg(stop_error.toHtmlEscaped())
                                            : tr("<span style='color:#c62828'>●</span> Rate table: DID NOT CONFIRM THE STOP — %1").arg(stop_error.toHtmlEscaped()));
}

void DevicePanel::showBacklog(const BacklogReading &r)
{
    QString text;
    bool warning = false;
    if (!r.central_configured) {
        text = tr("<span style='color:#9fb3c8'>●</span> Central database: not configured");
    } else if (!r.available) {
        text = tr("<span style='color:#9fb3c8'>●</span> Central database: %1").arg(r.problem.toHtmlEscaped());
    } else if (r.backlog.pending == 0) {
        text = tr("<span style='color:#9fb3c8'>●</span> Central database: all runs sent");
    } else {
        const double age_s = r.backlog.oldestAgeS(r.read_utc);
        warning = age_s > backlog_warn_age_s_;
        const QString colour = warning ? QStringLiteral("#c77700") : QStringLiteral("#2680c2");
        text = tr("<span style='color:%1'>●</span> Central database: <b>%2</b>").arg(colour, describeBacklog(r.backlog, r.read_utc).toHtmlEscaped());
        if (!r.backlog.last_error.isEmpty())
            text += tr("<br><span style='font-size:11pt; color:#52606d'>last error: %1</span>").arg(r.backlog.last_error.left(160).toHtmlEscaped());
    }
    backlog_status_->setProperty("pending", qlonglong(r.available ? r.backlog.pending : -1));
    backlog_status_->setProperty("warning", warning);
    if (backlog_status_->text() != text)
        backlog_status_->setText(text);
}

}  // namespace imualign::ui
