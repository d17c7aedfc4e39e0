// The misalignment budget form: `imualign budget` (app/cli/cmd_budget.cpp)
// with fields instead of options; the same core call, rules and precision.
#include "imualign/ui/calculators_page.h"

#include "calc_field.h"

#include "imualign/core/budget.h"
#include "imualign/core/errors.h"

#include <QFrame>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPainter>
#include <QPushButton>
#include <QVBoxLayout>

namespace imualign::ui {
namespace {

enum Field { kImu, kHeight, kWidth, kLength, kLedge, kHole, kScrew, kSpacingA, kSpacingB, kFieldCount };
enum Row { kPsiX, kPsiY, kRadius, kPsiZ, kSys, kImuRow, kTotal, kRowCount };

QString num(double v) { return QString::number(v); }

// The budget's terms as horizontal bars on one scale: which one governs the
// system's part, and how it combines with the IMU's own (eq. 1).
class BudgetBars : public QWidget {
public:
    struct Bar {
        QString label;
        double value_deg = 0;
        QColor color;
    };
    explicit BudgetBars(QWidget *parent) : QWidget(parent)
    {
        setObjectName(QStringLiteral("budgetBars"));
        setMinimumHeight(180);
    }
    void setBars(std::vector<Bar> bars)
    {
        bars_ = std::move(bars);
        update();
    }

protected:
    void paintEvent(QPaintEvent *) override
    {
        QPainter p(this);
        p.setRenderHint(QPainter::Antialiasing);
        QFont f = font();
        f.setPixelSize(14);
        p.setFont(f);
        if (bars_.empty()) {
            p.setPen(QColor(0x9f, 0xb3, 0xc8));
            p.drawText(rect(), Qt::AlignCenter, QCoreApplication::translate("imualign::ui::BudgetForm", "No result"));
            return;
        }
        double top = 0;
        for (const Bar &b : bars_)
            top = std::max(top, b.value_deg);
        const double label_w = 70, value_w = 100;
        const double row_h = std::min(34.0, height() / double(bars_.size()));
        const double bar_w = std::max(10.0, width() - label_w - value_w - 10);
        for (std::size_t i = 0; i < bars_.size(); ++i) {
            const Bar &b = bars_[i];
            const double y = i * row_h;
            p.setPen(QColor(0x33, 0x4e, 0x68));
            p.drawText(QRectF(0, y, label_w - 8, row_h), Qt::AlignRight | Qt::AlignVCenter, b.label);
            p.setPen(Qt::NoPen);
            p.setBrush(QColor(0xf0, 0xf4, 0xf8));
            p.drawRoundedRect(QRectF(label_w, y + row_h * 0.2, bar_w, row_h * 0.6), 4, 4);
            p.setBrush(b.color);
            const double w = top > 0 ? bar_w * b.value_deg / top : 0;
            if (w > 0.5)
                p.drawRoundedRect(QRectF(label_w, y + row_h * 0.2, w, row_h * 0.6), 4, 4);
            p.setPen(QColor(0x10, 0x2a, 0x43));
            p.drawText(QRectF(label_w + bar_w + 10, y, value_w, row_h), Qt::AlignLeft | Qt::AlignVCenter,
                       QCoreApplication::translate("imualign::ui::BudgetForm", "%1 deg").arg(QString::number(b.value_deg, 'f', 4)));
        }
    }

private:
    std::vector<Bar> bars_;
};
QString fixedText(double v, int decimals) { return QString::number(v, 'f', decimals); }

}  // namespace

BudgetForm::BudgetForm(QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("budgetForm"));
    setAttribute(Qt::WA_StyledBackground);
    FormLayout f = makeFormLayout(this, tr("Misalignment budget"),
                                  tr("Article eq. 1-4, Example 1: an ADIS16485 on 6 mm \u00d7 6 mm ledges, 2 mm screws "
                                     "through 2.85 mm holes, 0.2 mm ledge height tolerance."),
                                  tr("Load Example 1"), QStringLiteral("loadExample1"));
    connect(f.example, &QPushButton::clicked, this, &BudgetForm::loadExample);

    QVBoxLayout *in_body = nullptr;
    f.inputs->addWidget(enginePanel(tr("Mounting"), in_body, this));
    auto *grid = addFieldGrid(in_body);
    auto add = [&](int row, const QString &name, const QString &unit, NumberDomain d, const QString &key) {
        fields_.push_back(std::make_unique<NumberField>(grid, row, name, unit, d, key, QString(), this));
    };
    add(kImu, tr("IMU misalignment \u03a8_IMU"), tr("deg"), NumberDomain::NonNegative, QStringLiteral("imu-misalignment-deg"));
    add(kHeight, tr("Ledge height variation H2 \u2212 H1"), tr("mm"), NumberDomain::NonNegative, QStringLiteral("ledge-height-tol-mm"));
    add(kWidth, tr("Package width W"), tr("mm"), NumberDomain::Positive, QStringLiteral("package-width-mm"));
    add(kLength, tr("Package length L"), tr("mm"), NumberDomain::Positive, QStringLiteral("package-length-mm"));
    add(kLedge, tr("Ledge width W1"), tr("mm"), NumberDomain::NonNegative, QStringLiteral("ledge-width-mm"));
    add(kHole, tr("Hole diameter D_H"), tr("mm"), NumberDomain::Positive, QStringLiteral("hole-diameter-mm"));
    add(kScrew, tr("Screw diameter D_M"), tr("mm"), NumberDomain::Positive, QStringLiteral("screw-diameter-mm"));
    add(kSpacingA, tr("Hole spacing, side a"), tr("mm"), NumberDomain::Positive, QStringLiteral("hole-spacing-a-mm"));
    add(kSpacingB, tr("Hole spacing, side b"), tr("mm"), NumberDomain::Positive, QStringLiteral("hole-spacing-b-mm"));
    fields_[kLength]->optional = true;
    fields_[kLength]->edit->setPlaceholderText(tr("= W"));
    grid->setColumnStretch(0, 1);
    auto *hint = new QLabel(tr("L empty: the package is square (L = W). R_S = \u221a(a\u00b2 + b\u00b2) / 2."), this);
    hint->setObjectName(QStringLiteral("note"));
    hint->setWordWrap(true);
    in_body->addWidget(hint);
    f.inputs->addStretch(1);

    QVBoxLayout *out_body = nullptr;
    f.results->addWidget(enginePanel(tr("Result"), out_body, this));
    headline_ = new QLabel(this);
    headline_->setObjectName(QStringLiteral("headline"));
    headline_->setProperty("role", QStringLiteral("headline"));
    out_body->addWidget(headline_);
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("status"));
    status_->setWordWrap(true);
    out_body->addWidget(status_);
    auto *rgrid = new QGridLayout;
    rgrid->setHorizontalSpacing(18);
    rgrid->setVerticalSpacing(10);
    out_body->addLayout(rgrid);
    auto row = [&](int r, const QString &label, const QString &key) {
        rows_.push_back(std::make_unique<ResultRow>(rgrid, r, label, QString(), key, this));
    };
    row(kPsiX, tr("x-axis skew \u03c8x (eq. 2)"), QStringLiteral("psi_x_deg"));
    row(kPsiY, tr("y-axis skew \u03c8y (eq. 3)"), QStringLiteral("psi_y_deg"));
    row(kRadius, tr("screw radius R_S"), QStringLiteral("screw_radius_mm"));
    row(kPsiZ, tr("z-axis skew \u03c8z (eq. 4)"), QStringLiteral("psi_z_deg"));
    row(kSys, tr("system \u03a8_SYS"), QStringLiteral("psi_sys_deg"));
    row(kImuRow, tr("IMU \u03a8_IMU"), QStringLiteral("psi_imu_deg"));
    row(kTotal, tr("total \u03a8_T (eq. 1)"), QStringLiteral("psi_total_deg"));
    rgrid->setColumnStretch(1, 1);
    auto *note = new QLabel(tr("Eq. 4 uses the radial clearance (D_H \u2212 D_M)/2, as the article's own worked example "
                               "does (its typeset form gives 3.64 deg). The article rounds \u03c8z to 0.8 deg and "
                               "prints 1.28 deg; unrounded the total is 1.30 deg."),
                            this);
    note->setObjectName(QStringLiteral("note"));
    note->setWordWrap(true);
    out_body->addSpacing(8);
    out_body->addWidget(note);
    out_body->addStretch(1);

    QVBoxLayout *bars_body = nullptr;
    f.results->addWidget(enginePanel(tr("Contributions"), bars_body, this));
    bars_ = new BudgetBars(this);
    bars_body->addWidget(bars_);

    for (const auto &fld : fields_)
        connect(fld->edit, &QLineEdit::textChanged, this, [this] {
            if (!loading_)
                recompute();
        });
    loadExample();
}

BudgetForm::~BudgetForm() = default;

void BudgetForm::loadExample()
{
    loading_ = true;
    const char *values[kFieldCount] = {"1", "0.2", "44", "", "6", "2.85", "2", "39.6", "42.6"};
    for (int i = 0; i < kFieldCount; ++i)
        fields_[std::size_t(i)]->setText(QString::fromLatin1(values[i]));
    loading_ = false;
    recompute();
}

void BudgetForm::recompute()
{
    std::optional<double> v[kFieldCount];
    bool ok = true;
    for (int i = 0; i < kFieldCount; ++i) {
        v[i] = fields_[std::size_t(i)]->read();
        ok = ok && (v[i] || i == kLength);
    }
    ok = ok && (v[kLength] || fields_[kLength]->edit->text().trimmed().isEmpty());
    // The CLI's cross-field rules, reported on the field the CLI names.
    if (v[kHole] && v[kScrew] && !(*v[kHole] > *v[kScrew])) {
        fields_[kHole]->refuse(tr("%1 mm must exceed the screw diameter D_M %2 mm (the clearance must be > 0)")
                                   .arg(num(*v[kHole]), num(*v[kScrew])));
        ok = false;
    }
    if (v[kWidth] && v[kLedge] && !(*v[kWidth] > *v[kLedge])) {
        fields_[kWidth]->refuse(tr("%1 mm must exceed the ledge width W1 %2 mm").arg(num(*v[kWidth]), num(*v[kLedge])));
        ok = false;
    }
    if (v[kLength] && v[kLedge] && !(*v[kLength] > *v[kLedge])) {
        fields_[kLength]->refuse(tr("%1 mm must exceed the ledge width W1 %2 mm").arg(num(*v[kLength]), num(*v[kLedge])));
        ok = false;
    }
    auto invalid = [&](const QString &why) {
        has_result_ = false;
        // The formulas go back to symbols: no number of the last valid input stays on screen.
        const QString symbolic[kRowCount] = {tr("atan(dH / (W \u2212 W1))"), tr("atan(dH / (L \u2212 W1))"),
                                             tr("\u221a(a\u00b2 + b\u00b2) / 2"), tr("2 atan(((D_H \u2212 D_M)/2) / (2 R_S))"),
                                             tr("largest of the three"), tr("data sheet"),
                                             tr("\u221a(\u03a8_IMU\u00b2 + \u03a8_SYS\u00b2)")};
        for (int r = 0; r < kRowCount; ++r) {
            rows_[std::size_t(r)]->clear();
            rows_[std::size_t(r)]->formula->setText(symbolic[r]);
        }
        headline_->setText(tr("\u03a8_T = \u2014"));
        static_cast<BudgetBars *>(bars_)->setBars({});
        setInvalid(headline_, status_, true, why);
    };
    if (!ok) {
        invalid(tr("No result: correct the field marked in red."));
        return;
    }
    MountingGeometry g;
    g.imu_misalignment_deg = *v[kImu];
    g.ledge_height_tol_mm = *v[kHeight];
    g.package_width_mm = *v[kWidth];
    g.package_length_mm = v[kLength];
    g.ledge_width_mm = *v[kLedge];
    g.hole_diameter_mm = *v[kHole];
    g.screw_diameter_mm = *v[kScrew];
    g.hole_spacing_a_mm = *v[kSpacingA];
    g.hole_spacing_b_mm = *v[kSpacingB];
    MisalignmentBudget b;
    try {
        b = misalignmentBudget(g);
    } catch (const PreconditionError &e) {
        invalid(tr("No result: %1").arg(QString::fromUtf8(e.what())));
        return;
    }
    const QString h = num(g.ledge_height_tol_mm), w = num(g.package_width_mm), w1 = num(g.ledge_width_mm);
    const QString l = num(b.length_used_mm);
    const QString axis = QString(QChar(axisName(b.governing_axis)));
    auto set = [&](int r, const QString &formula, const QString &value) {
        rows_[std::size_t(r)]->formula->setText(formula);
        rows_[std::size_t(r)]->show(value);
    };
    const QString deg = tr("deg");
    set(kPsiX, tr("atan(%1 / (%2 \u2212 %3))").arg(h, w, w1), fixedText(b.psi_x_deg, 4) + QLatin1Char(' ') + deg);
    set(kPsiY, tr("atan(%1 / (%2 \u2212 %3))%4").arg(h, l, w1, g.package_length_mm ? QString() : tr("  [L = W]")),
        fixedText(b.psi_y_deg, 4) + QLatin1Char(' ') + deg);
    set(kRadius, tr("\u221a(%1\u00b2 + %2\u00b2) / 2").arg(num(g.hole_spacing_a_mm), num(g.hole_spacing_b_mm)),
        fixedText(b.screw_radius_mm, 2) + QLatin1Char(' ') + tr("mm"));
    set(kPsiZ, tr("2 atan(((%1 \u2212 %2)/2) / (2 R_S))").arg(num(g.hole_diameter_mm), num(g.screw_diameter_mm)),
        fixedText(b.psi_z_deg, 4) + QLatin1Char(' ') + deg);
    set(kSys, tr("largest of the three (%1)").arg(axis), fixedText(b.psi_sys_deg, 4) + QLatin1Char(' ') + deg);
    set(kImuRow, tr("data sheet"), fixedText(b.psi_imu_deg, 4) + QLatin1Char(' ') + deg);
    set(kTotal, tr("\u221a(\u03a8_IMU\u00b2 + \u03a8_SYS\u00b2)"), fixedText(b.psi_total_deg, 4) + QLatin1Char(' ') + deg);
    headline_->setText(tr("\u03a8_T = %1 deg").arg(fixedText(b.psi_total_deg, 4)));
    const QColor sys(0x26, 0x80, 0xc2), other(0x9f, 0xb3, 0xc8);
    const int gov = int(b.governing_axis);
    static_cast<BudgetBars *>(bars_)->setBars({{tr("\u03c8x"), b.psi_x_deg, gov == 0 ? sys : other},
                                               {tr("\u03c8y"), b.psi_y_deg, gov == 1 ? sys : other},
                                               {tr("\u03c8z"), b.psi_z_deg, gov == 2 ? sys : other},
                                               {tr("\u03a8_IMU"), b.psi_imu_deg, QColor(0x48, 0x65, 0x81)},
                                               {tr("\u03a8_T"), b.psi_total_deg, QColor(0x1b, 0x87, 0x3f)}});
    has_result_ = true;
    setInvalid(headline_, status_, false,
               tr("Total misalignment after installation; the system's part is governed by the %1 axis.").arg(axis));
}

}  // namespace imualign::ui
