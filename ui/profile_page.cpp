#include "imualign/ui/profile_page.h"

#include "engineering_widgets.h"

#include "imualign/station/station_session.h"
#include "imualign/ui/engineer_session.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QDir>
#include <QSettings>
#include <QTableWidget>

#include <set>

namespace imualign::ui {

using detail::panel;

namespace {

const QStringList kBuiltinProfiles = {QStringLiteral("default"), QStringLiteral("short")};

QString describeSource(const QString &profile)
{
    return kBuiltinProfiles.contains(profile) ? QObject::tr("built-in profile “%1”").arg(profile) : QDir::toNativeSeparators(profile);
}

// Fixed-point without trailing zeros: 0.050 -> 0.05, 200 -> 200.
QString num(double v, int decimals = 3)
{
    QString t = QString::number(v, 'f', decimals);
    if (t.contains(QLatin1Char('.'))) {
        while (t.endsWith(QLatin1Char('0')))
            t.chop(1);
        if (t.endsWith(QLatin1Char('.')))
            t.chop(1);
    }
    return t;
}

QLabel *valueLabel(const QString &text, QWidget *parent)
{
    auto *l = new QLabel(text, parent);
    l->setObjectName(QStringLiteral("fieldValue"));
    l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    return l;
}

void clearForm(QFormLayout *f)
{
    while (f->rowCount() > 0)
        f->removeRow(0);
}

void addRow(QFormLayout *f, const QString &label, const QString &value)
{
    QWidget *parent = f->parentWidget();
    auto *l = new QLabel(label, parent);
    l->setObjectName(QStringLiteral("fieldLabel"));
    f->addRow(l, valueLabel(value, parent));
}

}  // namespace

ProfilePage::ProfilePage(EngineerSession *session, const QString &profile_in_use, const QString &station_path, QWidget *parent)
    : QWidget(parent), session_(session), in_use_(profile_in_use), station_path_(station_path)
{
    setObjectName(QStringLiteral("profilePage"));
    auto *root = new QVBoxLayout(this);
    root->setContentsMargins(4, 0, 4, 0);
    root->setSpacing(12);

    auto *top = new QHBoxLayout;
    top->addLayout(detail::pageHeader(this, tr("Calibration profile"), &subtitle_), 1);
    source_ = new QComboBox(this);
    source_->setObjectName(QStringLiteral("profileSource"));
    source_->setMinimumWidth(220);
    for (const QString &b : kBuiltinProfiles)
        source_->addItem(tr("Built-in: %1").arg(b), b);
    auto *open = new QPushButton(tr("Open file…"), this);
    open->setObjectName(QStringLiteral("profileOpen"));
    top->addWidget(source_, 0, Qt::AlignTop);
    top->addWidget(open, 0, Qt::AlignTop);
    root->addLayout(top);
    description_ = new QLabel(this);
    description_->setObjectName(QStringLiteral("description"));
    description_->setWordWrap(true);
    root->addWidget(description_);

    banner_ = new QFrame(this);
    banner_->setObjectName(QStringLiteral("okBanner"));
    {
        auto *l = new QVBoxLayout(banner_);
        l->setContentsMargins(14, 8, 14, 10);
        l->setSpacing(2);
        banner_headline_ = new QLabel(banner_);
        banner_headline_->setObjectName(QStringLiteral("bannerHeadline"));
        banner_text_ = new QLabel(banner_);
        banner_text_->setObjectName(QStringLiteral("profileErrors"));
        banner_text_->setWordWrap(true);
        banner_text_->setTextInteractionFlags(Qt::TextSelectableByMouse);
        l->addWidget(banner_headline_);
        l->addWidget(banner_text_);
    }
    root->addWidget(banner_);

    auto *middle = new QHBoxLayout;
    middle->setSpacing(12);
    QVBoxLayout *plan_body = nullptr;
    QFrame *plan_panel = panel(tr("Plan: what the run does, in order"), plan_body, this);
    plan_ = new QTableWidget(0, 7, plan_panel);
    plan_->setObjectName(QStringLiteral("profileSteps"));
    plan_->setHorizontalHeaderLabels({tr("#"), tr("Phase"), tr("Axis"), tr("Rate °/s"), tr("Accel °/s²"), tr("Settle"), tr("Averaging")});
    plan_->horizontalHeaderItem(5)->setToolTip(tr("Settle criteria: ± tolerance, time within it, timeout from the rate command"));
    plan_->verticalHeader()->hide();
    plan_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    plan_->setSelectionMode(QAbstractItemView::NoSelection);
    plan_->setFocusPolicy(Qt::NoFocus);
    plan_->setShowGrid(false);
    plan_->setAlternatingRowColors(true);
    plan_->setWordWrap(false);
    plan_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    // Fixed widths: the remount prompt rows span the table and must not widen "#".
    plan_->horizontalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    plan_->horizontalHeader()->setSectionResizeMode(5, QHeaderView::Stretch);
    for (const auto &[column, width] : {std::pair{0, 32}, {1, 80}, {2, 46}, {3, 72}, {4, 84}, {6, 82}})
        plan_->setColumnWidth(column, width);
    plan_->verticalHeader()->setDefaultSectionSize(26);
    plan_->horizontalHeader()->setDefaultAlignment(Qt::AlignLeft | Qt::AlignVCenter);
    plan_body->addWidget(plan_, 1);
    middle->addWidget(plan_panel, 5);

    auto *right = new QVBoxLayout;
    right->setSpacing(12);
    QVBoxLayout *avg_body = nullptr;
    QFrame *avg_panel = panel(tr("Capture and averaging"), avg_body, this);
    averaging_ = new QFormLayout;
    averaging_->setHorizontalSpacing(14);
    averaging_->setVerticalSpacing(3);
    avg_body->addLayout(averaging_);
    right->addWidget(avg_panel);
    QVBoxLayout *lim_body = nullptr;
    QFrame *lim_panel = panel(tr("Limits a unit is judged against"), lim_body, this);
    lim_panel->setObjectName(QStringLiteral("panel"));
    limits_ = new QFormLayout;
    limits_->setHorizontalSpacing(14);
    limits_->setVerticalSpacing(3);
    lim_body->addLayout(limits_);
    right->addWidget(lim_panel);
    right->addStretch(1);
    middle->addLayout(right, 3);
    root->addLayout(middle, 1);

    auto *bottom = new QHBoxLayout;
    use_note_ = new QLabel(this);
    use_note_->setObjectName(QStringLiteral("profileInUse"));
    use_note_->setWordWrap(true);
    use_ = new QPushButton(tr("Use for runs"), this);
    use_->setObjectName(QStringLiteral("useProfile"));
    use_->setProperty("primary", true);
    use_->setMinimumWidth(170);
    bottom->addWidget(use_note_, 1);
    bottom->addWidget(use_);
    root->addLayout(bottom);

    connect(source_, &QComboBox::activated, this, [this](int i) { showProfile(source_->itemData(i).toString()); });
    connect(open, &QPushButton::clicked, this, [this] {
        const QString f = QFileDialog::getOpenFileName(this, tr("Open a calibration profile"), QString(), tr("Profiles (*.json);;All files (*)"));
        if (!f.isEmpty())
            showProfile(QFileInfo(f).absoluteFilePath());
    });
    connect(use_, &QPushButton::clicked, this, [this] {
        if (const QString why = useForRuns(); !why.isEmpty()) {
            use_note_->setText(why);
            use_note_->setStyleSheet(QStringLiteral("color: #c62828; font-weight: 600;"));
        }
    });
    connect(session_, &EngineerSession::changed, this, &ProfilePage::updateUseButton);
    showProfile(in_use_);
}

void ProfilePage::showProfile(const QString &profile)
{
    shown_ = profile;
    int index = source_->findData(profile);
    if (index < 0) {
        // One file entry at a time, after the built-ins.
        while (source_->count() > kBuiltinProfiles.size())
            source_->removeItem(source_->count() - 1);
        source_->addItem(tr("File: %1").arg(QFileInfo(profile).fileName()), profile);
        source_->setItemData(source_->count() - 1, profile, Qt::ToolTipRole);
        index = source_->count() - 1;
    }
    source_->setCurrentIndex(index);
    refresh();
}

void ProfilePage::setStation(const QString &station_path)
{
    station_path_ = station_path;
    refresh();
}

void ProfilePage::refresh()
{
    profile_.reset();
    problems_.clear();
    QString station_name;
    try {
        profile_ = station::loadProfileArg(shown_).first;
    } catch (const std::exception &e) {
        problems_ << QString::fromUtf8(e.what());
    }
    if (profile_) {
        try {
            const station::StationFile st = station::loadStation(station_path_);
            station_name = st.config.station_id.isEmpty() ? QString::fromStdString(st.config.name) : st.config.station_id;
            for (const std::string &p : validateProfile(*profile_, station::capabilitiesOf(st.config)))
                problems_ << QString::fromStdString(p);
        } catch (const std::exception &e) {
            problems_ << tr("the station file cannot be read: %1").arg(QString::fromUtf8(e.what()));
        }
    }

    if (profile_)
        subtitle_->setText(tr("%1  ·  “%2” version %3  ·  SHA-256 %4…")
                               .arg(describeSource(shown_), QString::fromStdString(profile_->name), QString::fromStdString(profile_->version),
                                    QString::fromStdString(profile_->sha256).left(12)));
    else
        subtitle_->setText(describeSource(shown_));
    if (profile_ && (!profile_->product_model.empty() || !profile_->product_part_number.empty())) {
        const auto orDash = [](const std::string &s) { return s.empty() ? QStringLiteral("—") : QString::fromStdString(s); };
        subtitle_->setText(subtitle_->text() + tr("  ·  product %1, part number %2")
                                                   .arg(orDash(profile_->product_model), orDash(profile_->product_part_number)));
    }
    // The profile's own words, quoted as such (the quotation marks are the locale's).
    description_->setText(profile_ ? tr("“%1”").arg(QString::fromStdString(profile_->description)) : QString());
    description_->setVisible(profile_ && !profile_->description.empty());

    const bool ok = problems_.isEmpty();
    banner_->setObjectName(ok ? QStringLiteral("okBanner") : QStringLiteral("errorBanner"));
    banner_->style()->unpolish(banner_);
    banner_->style()->polish(banner_);
    for (QLabel *l : {banner_headline_, banner_text_}) {
        l->style()->unpolish(l);
        l->style()->polish(l);
    }
    if (ok) {
        banner_headline_->setText(tr("✓  Valid for station %1").arg(station_name));
        banner_text_->setText(tr("Every rate is within the table's and the IMU's range, every acceleration within the table's, "
                                 "every axis can be mounted and every settle timeout covers its ramp."));
    } else if (!profile_) {
        banner_headline_->setText(tr("✗  The profile cannot be read"));
        banner_text_->setText(problems_.join(QLatin1Char('\n')));
    } else {
        banner_headline_->setText(tr("✗  Cannot run on station %1: %n problem(s)", nullptr, int(problems_.size())).arg(station_name));
        banner_text_->setText(problems_.join(QLatin1Char('\n')));
    }
    banner_text_->setProperty("problems", problems_);

    plan_->setRowCount(0);
    clearForm(averaging_);
    clearForm(limits_);
    if (profile_) {
        fillPlan(*profile_);
        fillDetails(*profile_);
    }
    updateUseButton();
}

void ProfilePage::fillPlan(const Profile &p)
{
    auto addRowItems = [this](const QStringList &cells, const QColor &fg, bool prompt) {
        const int r = plan_->rowCount();
        plan_->insertRow(r);
        if (prompt) {
            auto *it = new QTableWidgetItem(cells.front());
            it->setForeground(fg);
            it->setBackground(QColor(0xff, 0xf4, 0xdb));
            QFont f = it->font();
            f.setBold(true);
            it->setFont(f);
            plan_->setItem(r, 0, it);
            plan_->setSpan(r, 0, 1, plan_->columnCount());
            return;
        }
        for (int c = 0; c < cells.size(); ++c) {
            auto *it = new QTableWidgetItem(cells[c]);
            it->setForeground(fg);
            if (c >= 3 && c <= 4)
                it->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            plan_->setItem(r, c, it);
        }
    };
    const QColor text(0x24, 0x3b, 0x53), verify(0x48, 0x65, 0x81), prompt(0x8d, 0x5b, 0x00);
    addRowItems({QString(), tr("static"), tr("—"), QStringLiteral("0"), tr("—"), tr("at rest"),
                 tr("%1 s").arg(num(p.static_capture_s))},
                text, false);
    // Steps a problem names ("steps[2].rates_dps[0]: ...") are marked in their windows.
    std::set<int> flagged;
    static const QRegularExpression step_key(QStringLiteral("^steps\\[(\\d+)\\]"));
    for (const QString &problem : problems_)
        if (const auto m = step_key.match(problem); m.hasMatch())
            flagged.insert(m.captured(1).toInt());
    const QColor bad(0xc6, 0x28, 0x28);
    std::string mounted;
    int n = 0;
    for (const PlannedWindow &w : expandProfile(p)) {
        if (w.axis != mounted) {
            addRowItems({tr("⟳  Operator prompt: mount the fixture with %1 up, along the table axis")
                             .arg(QString::fromStdString(w.axis).toUpper())},
                        prompt, true);
            mounted = w.axis;
        }
        const QString settle = tr("±%1 °/s, %2 s, %3 s").arg(num(w.settle.tolerance_dps), num(w.settle.time_s), num(w.settle.timeout_s));
        const QString avg = w.fixed_averaging_s ? tr("%1 s").arg(num(*w.fixed_averaging_s)) : tr("auto");
        addRowItems({QString::number(++n), w.phase == StepPhase::Calibration ? tr("calibrate") : tr("verify"),
                     QString::fromStdString(w.axis).toUpper(), (w.rate_dps > 0 ? QStringLiteral("+") : QString()) + num(w.rate_dps, 1),
                     num(w.accel_dps2, 0), settle, avg},
                    flagged.count(w.step) ? bad : w.phase == StepPhase::Calibration ? text : verify, false);
    }
}

void ProfilePage::fillDetails(const Profile &p)
{
    const AveragingSpec &a = p.averaging;
    addRow(averaging_, tr("Static capture"), tr("%1 s").arg(num(p.static_capture_s)));
    addRow(averaging_, tr("Windows"), QString::number(expandProfile(p).size()));
    if (a.mode == AveragingSpec::Mode::Fixed) {
        addRow(averaging_, tr("Averaging"), tr("fixed, %1 s per window").arg(num(a.time_s)));
    } else {
        addRow(averaging_, tr("Averaging"), tr("auto, from the Allan deviation"));
        addRow(averaging_, tr("Accuracy goal Ψ_T"), tr("%1°").arg(num(a.accuracy_deg, 4)));
        addRow(averaging_, tr("Noise ratio k"), num(a.noise_ratio));
        addRow(averaging_, tr("Window bounds"), tr("%1 s … %2 s").arg(num(a.min_s), num(a.max_s)));
    }
    addRow(averaging_, tr("Whole revolutions"), a.whole_revolutions ? tr("yes") : tr("no"));
    addRow(averaging_, tr("Motion default"), tr("%1 °/s², ±%2 °/s for %3 s").arg(num(p.accel_dps2, 0), num(p.settle.tolerance_dps), num(p.settle.time_s)));

    const ProfileLimits &l = p.limits;
    addRow(limits_, tr("Limits version"), tr("“%1”").arg(QString::fromStdString(l.version)));
    addRow(limits_, tr("Residual misalignment"), tr("≤ %1°").arg(num(l.max_residual_misalignment_deg, 4)));
    addRow(limits_, tr("Residual scale error"), tr("≤ %1 ppm").arg(num(l.max_residual_scale_error_ppm, 0)));
    addRow(limits_, tr("Angle uncertainty (1σ)"), tr("≤ %1°").arg(num(l.max_uncertainty_deg, 4)));
    addRow(limits_, tr("Dropped frames"), tr("≤ %1 %").arg(num(100 * l.max_dropped_fraction, 3)));
    addRow(limits_, tr("Raw misalignment"), tr("≤ %1°").arg(num(l.max_misalignment_deg, 3)));
    addRow(limits_, tr("Raw scale error"), tr("≤ %1 ppm").arg(num(l.max_scale_error_ppm, 0)));
}

void ProfilePage::updateUseButton()
{
    const bool current = shown_ == in_use_;
    use_->setEnabled(problems_.isEmpty() && !current && session_->signedIn());
    use_note_->setStyleSheet(QString());
    if (current)
        use_note_->setText(problems_.isEmpty() ? tr("This profile is used for runs.")
                                               : tr("This profile is set for runs but cannot run on this station: the operator's START will refuse it."));
    else if (!problems_.isEmpty())
        use_note_->setText(tr("Fix the problems above to use this profile for runs (now: %1).").arg(describeSource(in_use_)));
    else
        use_note_->setText(tr("Runs use %1.").arg(describeSource(in_use_)));
}

QString ProfilePage::useForRuns()
{
    if (!problems_.isEmpty())
        return tr("Refused: %1").arg(problems_.front());
    if (shown_ == in_use_)
        return {};
    const QString before = in_use_, after = shown_;
    const QString message = QStringLiteral("profile for runs: %1 -> %2 (%3 %4, sha256 %5)")
                                .arg(before, after, QString::fromStdString(profile_->name), QString::fromStdString(profile_->version),
                                     QString::fromStdString(profile_->sha256).left(16));
    bool written = false;
    const QString error = session_->recordChange(db::audit::kRunProfile, message, [&] {
        QSettings s;
        written = true;
        s.setValue(kSettingProfile, after);
        s.sync();
        if (s.status() != QSettings::NoError)
            throw std::runtime_error("cannot write the settings file " + s.fileName().toStdString());
    });
    if (!error.isEmpty()) {
        if (written)  // the event did not commit: nothing changed
            QSettings().setValue(kSettingProfile, before);
        return tr("Not changed: %1").arg(error);
    }
    in_use_ = after;
    updateUseButton();
    emit profileUsed(after);
    return {};
}

}  // namespace imualign::ui
