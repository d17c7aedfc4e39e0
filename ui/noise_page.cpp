#include "imualign/ui/noise_page.h"
#include "imualign/core/numbering.h"

#include "calc_field.h"

#include "imualign/core/allan_io.h"
#include "imualign/core/errors.h"
#include "imualign/core/run_engine.h"
#include "imualign/devices/recording.h"
#include "imualign/devices/run_manifest.h"
#include "imualign/ui/allan_plot.h"

#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFrame>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace imualign::ui {
namespace {

QTableWidget *makeTable(int rows, const QStringList &columns, const QString &key, QWidget *parent)
{
    auto *t = new QTableWidget(rows, int(columns.size()), parent);
    t->setObjectName(key);
    t->setHorizontalHeaderLabels(columns);
    t->setEditTriggers(QAbstractItemView::NoEditTriggers);
    t->setSelectionMode(QAbstractItemView::NoSelection);
    t->setFocusPolicy(Qt::NoFocus);
    t->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    t->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    t->verticalHeader()->setDefaultSectionSize(30);
    return t;
}

void setCell(QTableWidget *t, int row, int col, const QString &text, const QString &tip = QString())
{
    auto *item = t->item(row, col);
    if (!item) {
        item = new QTableWidgetItem;
        item->setTextAlignment(Qt::AlignCenter);
        t->setItem(row, col, item);
    }
    item->setText(text);
    item->setToolTip(tip);
}

// A term read off where the curve does not have the term's slope is an upper
// bound (the line touches the curve from below), so it is shown as one.
QString readOffText(const TermReadOff &t, int decimals)
{
    const QString v = QString::number(t.value, 'f', decimals);
    return t.on_slope ? v : QStringLiteral("\u2264 ") + v;
}

QString captureText(const StaticNoise &n)
{
    const double span = n.sample_rate_hz > 0 ? double(n.samples - 1) / n.sample_rate_hz : 0;
    return QCoreApplication::translate("imualign::ui::NoisePage", "%1 samples at %2 Hz (%3 s)")
        .arg(n.samples)
        .arg(n.sample_rate_hz, 0, 'f', 1)
        .arg(span, 0, 'f', 1);
}

}  // namespace

NoisePage::NoisePage(QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("noisePage"));
    setAttribute(Qt::WA_StyledBackground);
    setStyleSheet(engineeringPageStyleSheet());
    auto *root = new QVBoxLayout(this);
    root->setContentsMargins(18, 14, 18, 14);
    root->setSpacing(10);

    auto *header = new QHBoxLayout;
    auto *titles = new QVBoxLayout;
    titles->setSpacing(2);
    auto *title = new QLabel(tr("Static capture noise"), this);
    title->setObjectName(QStringLiteral("pageTitle"));
    source_ = new QLabel(this);
    source_->setObjectName(QStringLiteral("pageSubtitle"));
    source_->setWordWrap(true);
    titles->addWidget(title);
    titles->addWidget(source_);
    header->addLayout(titles, 1);
    auto *unit_label = new QLabel(tr("Unit"), this);
    unit_label->setObjectName(QStringLiteral("fieldLabel"));
    unit_ = new QComboBox(this);
    unit_->setObjectName(QStringLiteral("unit"));
    unit_->setMinimumWidth(220);
    unit_label->setBuddy(unit_);
    auto *open = new QPushButton(tr("Open recording\u2026"), this);
    open->setObjectName(QStringLiteral("openRecording"));
    header->addWidget(unit_label, 0, Qt::AlignVCenter);
    header->addWidget(unit_, 0, Qt::AlignVCenter);
    header->addSpacing(8);
    header->addWidget(open, 0, Qt::AlignVCenter);
    root->addLayout(header);
    error_ = new QLabel(this);
    error_->setObjectName(QStringLiteral("recordingError"));
    error_->setWordWrap(true);
    error_->hide();
    root->addWidget(error_);

    plot_ = new AllanPlot(this);
    root->addWidget(plot_, 1);

    auto *bottom = new QHBoxLayout;
    bottom->setSpacing(14);
    QVBoxLayout *t_body = nullptr;
    bottom->addWidget(enginePanel(tr("Noise terms (IEEE 952 read-offs)"), t_body, this), 1);
    terms_ = makeTable(3, {tr("ARW (deg/\u221ah)"), tr("BI (deg/h)"), tr("BI at \u03c4 (s)"), tr("RRW (deg/h/\u221ah)")},
                       QStringLiteral("noiseTerms"), this);
    terms_->horizontalHeaderItem(0)->setToolTip(tr("angle random walk: the slope -1/2 line at tau = 1 s"));
    terms_->horizontalHeaderItem(1)->setToolTip(tr("bias instability: the curve's minimum / 0.664"));
    terms_->horizontalHeaderItem(3)->setToolTip(tr("rate random walk: the slope +1/2 line at tau = 3 s"));
    terms_->setVerticalHeaderLabels({tr("gyro x"), tr("gyro y"), tr("gyro z")});
    terms_->setFixedHeight(30 * 3 + 34);
    t_body->addWidget(terms_);
    auto *t_note = new QLabel(tr("\u2264: the curve does not have the term's slope there; the read-off bounds the term."), this);
    t_note->setObjectName(QStringLiteral("note"));
    t_note->setWordWrap(true);
    t_body->addWidget(t_note);
    QVBoxLayout *a_body = nullptr;
    bottom->addWidget(enginePanel(tr("Averaging decision"), a_body, this), 1);
    averaging_ = makeTable(0, {tr("rate (deg/s)"), tr("time (s)"), tr("basis")}, QStringLiteral("averaging"), this);
    averaging_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    averaging_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    averaging_->verticalHeader()->hide();
    averaging_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    averaging_->setWordWrap(true);
    averaging_->setFixedHeight(150);
    a_body->addWidget(averaging_);
    averaging_note_ = new QLabel(this);
    averaging_note_->setObjectName(QStringLiteral("averagingNote"));
    averaging_note_->setWordWrap(true);
    a_body->addWidget(averaging_note_);
    root->addLayout(bottom);

    connect(unit_, &QComboBox::currentIndexChanged, this, [this] { refresh(); });
    connect(open, &QPushButton::clicked, this, &NoisePage::openRecording);
    showEntries({}, std::nullopt);
}

void NoisePage::showRun(const RunReport &report)
{
    std::vector<Entry> entries;
    const QString run = report.run_id.empty() ? tr("this run") : tr("run %1").arg(QString::fromStdString(report.run_id));
    for (std::size_t k = 0; k < report.data.size(); ++k) {
        const UnitRunData &d = report.data[k];
        Entry e;
        e.label = tr("slot %1 \u00b7 %2").arg(slotNumber(d.slot)).arg(QString::fromStdString(d.serial));
        e.noise = d.noise;
        if (d.noise)
            e.source = tr("Static capture of %1, slot %2 (%3): %4")
                           .arg(run)
                           .arg(slotNumber(d.slot))
                           .arg(QString::fromStdString(d.serial), captureText(*d.noise));
        else
            e.missing = d.failure.empty() ? tr("No static capture for %1 in %2").arg(QString::fromStdString(d.serial), run)
                                          : tr("No static capture for %1: %2")
                                                .arg(QString::fromStdString(d.serial), QString::fromStdString(d.failure));
        e.averaging_failure = QString::fromStdString(d.averaging_failure);
        if (e.averaging_failure.isEmpty() && k < report.averaging.unit_failure.size())
            e.averaging_failure = QString::fromStdString(report.averaging.unit_failure[k]);
        entries.push_back(std::move(e));
    }
    error_->hide();
    showEntries(std::move(entries), report.averaging.rates_dps.empty() ? std::nullopt
                                                                       : std::optional<AveragingDecision>(report.averaging));
}

QString NoisePage::loadRecording(const QString &path, double text_rate_hz)
{
    auto fail = [&](const QString &why) {
        error_->setText(why);
        error_->show();
        return why;
    };
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return fail(tr("%1: cannot open: %2").arg(path, f.errorString()));
    const QByteArray magic = f.read(6);
    f.close();
    std::vector<ImuSample> samples;
    QString source, note;
    try {
        if (magic == QByteArrayLiteral("IMUREC")) {
            QString error;
            const auto rec = devices::readRecording(path, &error);
            if (!rec)
                return fail(error);
            if (!rec->damage.isEmpty())
                note = tr(" (read up to the damage: %1)").arg(rec->damage);
            // As `imualign analyze`: every sample at its measurement time, and
            // with the run's manifest beside it only the static capture window.
            std::vector<ImuSample> all = rec->samples;
            SampleClock clock;
            clock.correct(all);
            const QString manifest_path = QFileInfo(path).dir().filePath(QStringLiteral("run.json"));
            std::optional<devices::RunManifest> manifest;
            if (QFileInfo::exists(manifest_path)) {
                manifest = devices::readManifest(manifest_path, &error);
                if (!manifest)
                    note += tr(" (run.json beside it unreadable: %1)").arg(error);
            }
            if (manifest && manifest->static_end_ns > manifest->static_start_ns) {
                for (const ImuSample &s : all)
                    if (s.host_time_ns >= manifest->static_start_ns && s.host_time_ns < manifest->static_end_ns)
                        samples.push_back(s);
                source = tr("static capture window of run %1").arg(manifest->run_uuid);
            } else {
                samples = std::move(all);
                source = tr("whole recording");
            }
        } else {
            if (!(text_rate_hz > 0) || !std::isfinite(text_rate_hz))
                return fail(tr("%1: the sample rate must be > 0 Hz").arg(path));
            // Text lines gx,gy,gz[,ax,ay,az[,temp]] (docs/formats.md, "IMU stream, text lines"),
            // parsed as `imualign adev` does: errors name path:line.
            SampleColumns c = readSampleColumns(path.toStdString(), {1, 2, 3});
            samples.resize(std::size_t(c.rows));
            for (std::size_t k = 0; k < samples.size(); ++k) {
                samples[k].device_sequence = k;
                samples[k].device_time_s = double(k) / text_rate_hz;
                samples[k].host_time_ns = std::int64_t(std::llround(double(k) * 1e9 / text_rate_hz));
                samples[k].gyro_dps = Eigen::Vector3d(c.columns[0][k], c.columns[1][k], c.columns[2][k]);
            }
            source = tr("text lines at %1 Hz").arg(text_rate_hz);
        }
        if (samples.size() < 64)
            return fail(tr("%1: only %2 samples in the static capture (at least 64 needed)").arg(path).arg(samples.size()));
        Entry e;
        e.label = QFileInfo(path).fileName();
        e.noise = characteriseStatic(samples);
        e.source = tr("%1, %2: %3%4").arg(QFileInfo(path).fileName(), source, captureText(*e.noise), note);
        std::vector<Entry> entries;
        entries.push_back(std::move(e));
        error_->hide();
        showEntries(std::move(entries), std::nullopt);
        return QString();
    } catch (const PreconditionError &e) {
        // readSampleColumns names "<path>:<line>"; characteriseStatic names the rule.
        const QString what = QString::fromUtf8(e.what());
        return fail(what.startsWith(path) ? what : tr("%1: %2").arg(path, what));
    }
}

void NoisePage::openRecording()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Open a raw recording"), QString(),
                                                      tr("Recordings (*.imr *.csv *.txt);;All files (*)"));
    if (path.isEmpty())
        return;
    double rate = 2460.0;
    QFile f(path);
    if (f.open(QIODevice::ReadOnly) && f.read(6) != QByteArrayLiteral("IMUREC")) {
        bool ok = false;
        rate = QInputDialog::getDouble(this, tr("Sample rate"), tr("Sample rate of the text lines (Hz):"), 2460.0, 0.001,
                                       1e7, 3, &ok);
        if (!ok)
            return;
    }
    loadRecording(path, rate);
}

void NoisePage::selectUnit(int index) { unit_->setCurrentIndex(index); }

void NoisePage::showEntries(std::vector<Entry> entries, std::optional<AveragingDecision> decision)
{
    entries_ = std::move(entries);
    decision_ = std::move(decision);
    const QSignalBlocker block(unit_);
    unit_->clear();
    for (const Entry &e : entries_)
        unit_->addItem(e.label);
    unit_->setEnabled(entries_.size() > 1);
    // The first unit that has a capture.
    int first = 0;
    for (std::size_t k = 0; k < entries_.size(); ++k)
        if (entries_[k].noise) {
            first = int(k);
            break;
        }
    unit_->setCurrentIndex(entries_.empty() ? -1 : first);

    averaging_->setRowCount(0);
    if (decision_) {
        averaging_->setRowCount(int(decision_->rates_dps.size()));
        for (std::size_t i = 0; i < decision_->rates_dps.size(); ++i) {
            setCell(averaging_, int(i), 0, QString::number(decision_->rates_dps[i], 'f', 1));
            setCell(averaging_, int(i), 1, i < decision_->time_s.size() ? QString::number(decision_->time_s[i], 'f', 3) : QString());
            const QString basis = i < decision_->basis.size() ? QString::fromStdString(decision_->basis[i]) : QString();
            setCell(averaging_, int(i), 2, basis, basis);
            averaging_->item(int(i), 2)->setTextAlignment(Qt::AlignLeft | Qt::AlignVCenter);
        }
    }
    refresh();
}

void NoisePage::refresh()
{
    const int k = unit_->currentIndex();
    const Entry *e = (k >= 0 && k < int(entries_.size())) ? &entries_[std::size_t(k)] : nullptr;
    for (int g = 0; g < 3; ++g)
        for (int c = 0; c < 4; ++c)
            setCell(terms_, g, c, QStringLiteral("\u2014"));
    if (!e || !e->noise) {
        plot_->clear(e ? e->missing : tr("No static capture yet"));
        source_->setText(e ? e->missing : tr("Run a calibration, or open a raw recording."));
    } else {
        const StaticNoise &n = *e->noise;
        plot_->setStaticNoise(n);
        source_->setText(e->source);
        for (int g = 0; g < 3; ++g) {
            const NoiseTerms &t = n.terms[std::size_t(g)];
            setCell(terms_, g, 0, readOffText(t.arw_deg_per_rt_h, 4), QString::fromStdString(t.arw_deg_per_rt_h.part));
            setCell(terms_, g, 1, readOffText(t.bias_instability_dph, 2), QString::fromStdString(t.bias_instability_dph.part));
            setCell(terms_, g, 2, QString::number(t.bias_instability_dph.tau_s, 'g', 4));
            setCell(terms_, g, 3, readOffText(t.rrw_dph_per_rt_h, 2), QString::fromStdString(t.rrw_dph_per_rt_h.part));
        }
    }
    std::vector<AllanMarker> markers;
    if (decision_ && e && e->noise)
        for (std::size_t i = 0; i < decision_->rates_dps.size() && i < decision_->time_s.size(); ++i)
            markers.push_back({decision_->time_s[i], tr("%1 s at %2 deg/s")
                                                         .arg(QString::number(decision_->time_s[i], 'f', 3))
                                                         .arg(QString::number(decision_->rates_dps[i], 'g', 6))});
    plot_->setMarkers(std::move(markers));
    if (!decision_)
        averaging_note_->setText(tr("No averaging decision: it comes with a finished run (a recording opened from disk has none)."));
    else if (e && !e->averaging_failure.isEmpty())
        averaging_note_->setText(tr("This unit cannot meet the goal: %1").arg(e->averaging_failure));
    else
        averaging_note_->setText(tr("Marked on the plot as dashed lines."));
}

}  // namespace imualign::ui
