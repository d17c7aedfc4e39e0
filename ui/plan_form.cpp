// The averaging-time form: `imualign plan` (app/cli/cmd_plan.cpp) with
// fields, from an angle random walk or an Allan deviation curve; the same core
// calls and precision, plus the curve and the limit drawn.
#include "imualign/ui/calculators_page.h"

#include "calc_field.h"

#include "imualign/core/errors.h"
#include "imualign/core/planner.h"
#include "imualign/core/units.h"
#include "imualign/ui/allan_plot.h"

#include <QButtonGroup>
#include <QComboBox>
#include <QDateTime>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFrame>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QVBoxLayout>

#include <cmath>
#include <sstream>

namespace imualign::ui {
namespace {

enum Field { kRate, kAccuracy, kRatio, kArw, kFieldCount };
enum Row { kLimit, kDensity, kCurve, kTau, kWhole, kRateNeeded, kRowCount };

QString fixedText(double v, int decimals) { return QString::number(v, 'f', decimals); }

struct BuiltinCurve {
    const char *title;
    const char *resource;
};
// resources/examples/, compiled into ui (ui/CMakeLists.txt).
const BuiltinCurve kBuiltin[] = {
    {QT_TRANSLATE_NOOP("imualign::ui::PlanForm", "ADIS16485 model (data sheet: ARW 0.3 deg/\u221ah, BI 6 deg/h)"),
     ":/imualign/examples/adis16485-model-adev.csv"},
    {QT_TRANSLATE_NOOP("imualign::ui::PlanForm", "Poor gyro model (BI 150 deg/h: floor above Example 3's limit)"),
     ":/imualign/examples/poor-gyro-model-adev.csv"},
};
constexpr int kFileChoice = 2;

}  // namespace

PlanForm::PlanForm(QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("planForm"));
    setAttribute(Qt::WA_StyledBackground);
    FormLayout f = makeFormLayout(this, tr("Averaging time"),
                                  tr("Article Example 3: 100 deg/s on the table, a 0.1 deg alignment goal, noise 10 "
                                     "times below it; how long to average the ADIS16485's outputs."),
                                  tr("Load Example 3"), QStringLiteral("loadExample3"));
    connect(f.example, &QPushButton::clicked, this, &PlanForm::loadExample);

    QVBoxLayout *g_body = nullptr;
    f.inputs->addWidget(enginePanel(tr("Goal"), g_body, this));
    auto *grid = addFieldGrid(g_body);
    fields_.push_back(std::make_unique<NumberField>(grid, 0, tr("Table rate \u03c9_TR"), tr("deg/s"), NumberDomain::Positive,
                                                    QStringLiteral("rate-dps"), QString(), this));
    fields_.push_back(std::make_unique<NumberField>(grid, 1, tr("Alignment accuracy goal \u03a8_T"), tr("deg"),
                                                    NumberDomain::Positive, QStringLiteral("accuracy-deg"), QString(), this));
    fields_.push_back(std::make_unique<NumberField>(grid, 2, tr("Noise ratio k"), tr("\u00d7 below the goal"),
                                                    NumberDomain::Positive, QStringLiteral("noise-ratio"), QString(), this));
    grid->setColumnStretch(0, 1);

    QVBoxLayout *n_body = nullptr;
    f.inputs->addWidget(enginePanel(tr("Gyro noise"), n_body, this));
    auto *group = new QButtonGroup(this);
    use_arw_ = new QRadioButton(tr("White noise of an angle random walk"), this);
    use_arw_->setObjectName(QStringLiteral("useArw"));
    use_curve_ = new QRadioButton(tr("An Allan deviation curve"), this);
    use_curve_->setObjectName(QStringLiteral("useCurve"));
    group->addButton(use_arw_);
    group->addButton(use_curve_);
    n_body->addWidget(use_arw_);
    auto *agrid = addFieldGrid(n_body);
    agrid->setContentsMargins(24, 0, 0, 0);
    fields_.push_back(std::make_unique<NumberField>(agrid, 0, tr("Angle random walk N"), tr("deg/\u221ah"),
                                                    NumberDomain::Positive, QStringLiteral("arw-deg-per-rt-h"), QString(), this));
    agrid->setColumnStretch(0, 1);
    n_body->addWidget(use_curve_);
    auto *cbox = new QVBoxLayout;
    cbox->setContentsMargins(24, 0, 0, 0);
    curve_choice_ = new QComboBox(this);
    curve_choice_->setObjectName(QStringLiteral("curveChoice"));
    for (const BuiltinCurve &b : kBuiltin)
        curve_choice_->addItem(tr(b.title), QString::fromLatin1(b.resource));
    curve_choice_->addItem(tr("A file (tau_s,dev rows in deg/s, e.g. imualign adev --csv)"));
    cbox->addWidget(curve_choice_);
    auto *path_row = new QHBoxLayout;
    curve_path_ = new QLineEdit(this);
    curve_path_->setObjectName(QStringLiteral("adev-csv"));
    curve_path_->setPlaceholderText(tr("curve file"));
    auto *browse = new QPushButton(tr("Browse\u2026"), this);
    browse->setObjectName(QStringLiteral("browse"));
    path_row->addWidget(curve_path_, 1);
    path_row->addWidget(browse);
    cbox->addLayout(path_row);
    curve_error_ = new QLabel(this);
    curve_error_->setObjectName(QStringLiteral("adev-csvError"));
    curve_error_->setWordWrap(true);
    curve_error_->hide();
    cbox->addWidget(curve_error_);
    n_body->addLayout(cbox);
    f.inputs->addStretch(1);
    connect(browse, &QPushButton::clicked, this, &PlanForm::browse);

    QVBoxLayout *out = nullptr;
    f.results->addWidget(enginePanel(tr("Result"), out, this), 1);
    headline_ = new QLabel(this);
    headline_->setObjectName(QStringLiteral("headline"));
    headline_->setProperty("role", QStringLiteral("headline"));
    out->addWidget(headline_);
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("status"));
    status_->setWordWrap(true);
    out->addWidget(status_);
    auto *rgrid = new QGridLayout;
    rgrid->setHorizontalSpacing(14);
    rgrid->setVerticalSpacing(8);
    out->addLayout(rgrid);
    auto row = [&](int r, const QString &label, const QString &formula, const QString &key) {
        rows_.push_back(std::make_unique<ResultRow>(rgrid, r, label, formula, key, this));
    };
    row(kLimit, tr("noise limit"), tr("\u03c9 sin(\u03a8_T) / k"), QStringLiteral("noise_limit"));
    row(kDensity, tr("white noise density"), tr("N / 60"), QStringLiteral("noise_density"));
    row(kCurve, tr("Allan curve"), QString(), QStringLiteral("curve"));
    row(kTau, tr("averaging time"), QString(), QStringLiteral("averaging_time"));
    row(kWhole, tr("whole revolutions"), tr("rounded up"), QStringLiteral("whole_revolutions"));
    row(kRateNeeded, tr("rate at which the floor meets it"), tr("k floor / sin(\u03a8_T)"), QStringLiteral("rate_needed"));
    rgrid->setColumnStretch(1, 1);
    plot_ = new AllanPlot(this);
    plot_->setObjectName(QStringLiteral("planPlot"));
    plot_->setMinimumHeight(250);
    out->addWidget(plot_, 1);

    auto changed = [this] {
        if (!loading_)
            recompute();
    };
    for (const auto &fld : fields_)
        connect(fld->edit, &QLineEdit::textChanged, this, changed);
    connect(use_arw_, &QRadioButton::toggled, this, changed);
    connect(curve_choice_, &QComboBox::currentIndexChanged, this, changed);
    connect(curve_path_, &QLineEdit::textChanged, this, changed);
    loadExample();
}

PlanForm::~PlanForm() = default;

void PlanForm::loadExample()
{
    loading_ = true;
    fields_[kRate]->setText(QStringLiteral("100"));
    fields_[kAccuracy]->setText(QStringLiteral("0.1"));
    fields_[kRatio]->setText(QStringLiteral("10"));
    fields_[kArw]->setText(QStringLiteral("0.3"));
    use_arw_->setChecked(true);
    curve_choice_->setCurrentIndex(0);
    loading_ = false;
    recompute();
}

void PlanForm::browse()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Allan deviation curve"), curve_path_->text(),
                                                      tr("Curves (*.csv *.txt);;All files (*)"));
    if (path.isEmpty())
        return;
    use_curve_->setChecked(true);
    curve_choice_->setCurrentIndex(kFileChoice);
    curve_path_->setText(path);
}

std::optional<std::vector<AdevPoint>> PlanForm::curve(QString *problem)
{
    const int choice = curve_choice_->currentIndex();
    QString path, shown;
    if (choice < kFileChoice) {
        path = curve_choice_->currentData().toString();
        shown = QFileInfo(path).fileName();
    } else {
        path = curve_path_->text().trimmed();
        shown = path;
        if (path.isEmpty()) {
            *problem = tr("Curve file: required (choose a file or a built-in curve)");
            return std::nullopt;
        }
    }
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        *problem = tr("Curve file: cannot open '%1'").arg(shown);
        return std::nullopt;
    }
    std::istringstream in(file.readAll().toStdString());
    try {
        // readAdevCsv names "<file>:<line>" in its messages, as `plan --adev-csv`.
        return readAdevCsv(in, shown.toStdString());
    } catch (const PreconditionError &e) {
        *problem = QString::fromUtf8(e.what());
        return std::nullopt;
    }
}

void PlanForm::clearResult(const QString &why)
{
    has_result_ = false;
    for (const auto &r : rows_)
        r->clear();
    headline_->setText(tr("Averaging time \u2014"));
    headline_->setProperty("notmet", false);
    plot_->clear(tr("No result"));
    setInvalid(headline_, status_, true, why);
}

void PlanForm::recompute()
{
    const bool arw_mode = use_arw_->isChecked();
    fields_[kArw]->setEnabled(arw_mode);
    curve_choice_->setEnabled(!arw_mode);
    curve_path_->setEnabled(!arw_mode && curve_choice_->currentIndex() == kFileChoice);

    bool ok = true;
    std::optional<double> v[kFieldCount];
    for (int i = 0; i < kFieldCount; ++i) {
        v[i] = fields_[std::size_t(i)]->read();
        ok = ok && (v[i] || (i == kArw && !arw_mode));
    }
    if (v[kAccuracy] && !(*v[kAccuracy] < 90)) {
        fields_[kAccuracy]->refuse(tr("'%1' must be < 90").arg(fields_[kAccuracy]->edit->text().trimmed()));
        ok = false;
    }
    std::optional<std::vector<AdevPoint>> pts;
    curve_error_->hide();
    if (!arw_mode) {
        QString problem;
        pts = curve(&problem);
        if (!pts) {
            curve_error_->setText(problem);
            curve_error_->show();
            ok = false;
        }
    }
    if (!ok) {
        clearResult(tr("No result: correct the field marked in red."));
        return;
    }
    const double rate = *v[kRate], accuracy = *v[kAccuracy], ratio = *v[kRatio];
    double limit = 0;
    std::optional<double> tau;
    std::optional<AveragingPlan> plan;
    try {
        limit = noiseLimitDps(rate, accuracy, ratio);
        if (arw_mode)
            tau = averagingTimeFromArwS(*v[kArw], limit);
        else {
            plan = planFromAdevCurve(*pts, rate, accuracy, ratio);
            tau = plan->averaging_time_s;
        }
    } catch (const PreconditionError &e) {
        clearResult(tr("No result: %1").arg(QString::fromUtf8(e.what())));
        return;
    }
    for (const auto &r : rows_)
        r->clear();
    rows_[kDensity]->setVisible(arw_mode);
    rows_[kCurve]->setVisible(!arw_mode);
    rows_[kRateNeeded]->setVisible(!tau.has_value());
    rows_[kLimit]->show(tr("%1 deg/s = %2 deg/h").arg(fixedText(limit, 6), fixedText(units::dpsToDph(limit), 2)));
    std::vector<AllanSeries> series;
    if (arw_mode) {
        const double density = units::arwDegPerRtHourToDpsPerRtHz(*v[kArw]);
        rows_[kDensity]->show(tr("%1 deg/s/\u221aHz").arg(fixedText(density, 6)));
        rows_[kTau]->formula->setText(tr("((N/60) / limit)\u00b2"));
        // The white-noise model line sigma(tau) = (N/60) / sqrt(tau), around the answer.
        AllanSeries s;
        s.label = tr("white noise");
        s.detail = tr("N %1 deg/\u221ah").arg(QString::number(*v[kArw]));
        s.color = AllanPlot::gyroColor(0);
        s.line_only = true;
        const double lt = std::log10(*tau);
        for (int i = 0; i <= 40; ++i) {
            DevPoint p;
            p.tau_s = std::pow(10.0, std::floor(lt) - 1 + 3.0 * i / 40);
            p.dev = density / std::sqrt(p.tau_s);
            p.n = 2;
            s.points.push_back(p);
        }
        series.push_back(std::move(s));
    } else {
        rows_[kCurve]->formula->clear();
        rows_[kCurve]->show(tr("%1 points, floor %2 deg/s at %3 s")
                                .arg(pts->size())
                                .arg(fixedText(plan->floor_dps, 6))
                                .arg(plan->floor_tau_s));
        rows_[kTau]->formula->setText(plan->limit_met_at_first_point ? tr("curve already below the limit")
                                                                     : tr("log-log crossing"));
        AllanSeries s;
        s.label = curve_choice_->currentIndex() < kFileChoice ? tr("model curve") : tr("curve file");
        s.detail = curve_choice_->currentIndex() < kFileChoice ? QFileInfo(curve_choice_->currentData().toString()).fileName()
                                                               : QFileInfo(curve_path_->text()).fileName();
        s.color = AllanPlot::gyroColor(0);
        for (const AdevPoint &a : *pts) {
            DevPoint p;
            p.tau_s = a.tau_s;
            p.dev = a.adev_dps;
            p.n = 2;
            s.points.push_back(p);
        }
        series.push_back(std::move(s));
    }
    plot_->setSeries(std::move(series));
    plot_->setLevels({{limit, tr("limit %1 deg/h").arg(fixedText(units::dpsToDph(limit), 2))}});
    has_result_ = true;
    if (tau) {
        rows_[kTau]->show(tr("%1 s").arg(fixedText(*tau, 4)));
        const double whole = roundUpToWholeRevolutionsS(*tau, rate);
        rows_[kWhole]->show(tr("%1 s (%2 rev at %3 deg/s)")
                                .arg(fixedText(whole, 4))
                                .arg(std::lround(whole * rate / 360.0))
                                .arg(QString::number(rate)));
        plot_->setMarkers({{*tau, tr("%1 s").arg(fixedText(*tau, 4))}});
        headline_->setText(tr("Average %1 s").arg(fixedText(*tau, 4)));
        headline_->setProperty("notmet", false);
        setInvalid(headline_, status_, false,
                   tr("Noise below %1 deg/h after averaging %2 s (%3 s in whole table revolutions).")
                       .arg(fixedText(units::dpsToDph(limit), 2), fixedText(*tau, 4), fixedText(whole, 4)));
    } else {
        rows_[kTau]->show(tr("none"));
        rows_[kRateNeeded]->show(tr("%1 deg/s").arg(fixedText(*plan->rate_needed_dps, 1)));
        plot_->setMarkers({});
        headline_->setText(tr("No averaging time meets the limit"));
        headline_->setProperty("notmet", true);
        setInvalid(headline_, status_, false,
                   tr("no averaging time meets the limit: the curve's floor %1 deg/s is above %2 deg/s")
                       .arg(fixedText(plan->floor_dps, 6), fixedText(limit, 6)));
    }
}

}  // namespace imualign::ui
