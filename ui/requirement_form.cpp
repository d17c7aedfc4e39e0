// The allowable-misalignment form: `imualign requirement`
// (app/cli/cmd_requirement.cpp) with fields; the same core call and precision.
#include "imualign/ui/calculators_page.h"

#include "calc_field.h"

#include "imualign/core/errors.h"
#include "imualign/core/maneuver.h"

#include <QCheckBox>
#include <QFrame>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace imualign::ui {
namespace {

constexpr const char *kAxes = "XYZ";

// The CLI's names of the terms (cmd_requirement.cpp), so the two read alike.
QString termName(int i, int j)
{
    return i == j ? QStringLiteral("Psi_%1").arg(QChar(kAxes[i]))
                  : QStringLiteral("phi_%1%2").arg(QChar(kAxes[i])).arg(QChar(kAxes[j]));
}

QString limitText(const std::optional<double> &v)
{
    return v ? QString::number(*v, 'f', 3) : QCoreApplication::translate("imualign::ui::RequirementForm", "no limit");
}

}  // namespace

RequirementForm::RequirementForm(QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("requirementForm"));
    setAttribute(Qt::WA_StyledBackground);
    FormLayout f = makeFormLayout(this, tr("Allowable misalignment for a maneuver"),
                                  tr("Article eq. 5-13, Example 2: an antenna platform turns 30 deg in heading; the "
                                     "y and z gyros must keep their angle errors within 1 deg."),
                                  tr("Load Example 2"), QStringLiteral("loadExample2"));
    connect(f.example, &QPushButton::clicked, this, &RequirementForm::loadExample);

    QVBoxLayout *m_body = nullptr;
    f.inputs->addWidget(enginePanel(tr("Maneuver"), m_body, this));
    auto *mgrid = new QGridLayout;
    mgrid->setHorizontalSpacing(10);
    mgrid->setVerticalSpacing(2);
    m_body->addLayout(mgrid);
    for (int j = 0; j < 3; ++j)
        maneuver_.push_back(std::make_unique<NumberField>(
            mgrid, j, tr("Rotation about global %1, \u03b8%1\u03c9").arg(QChar(kAxes[j])), tr("deg"), NumberDomain::Any,
            QStringLiteral("maneuver-%1-deg").arg(QChar(kAxes[j]).toLower()), QString(), this));
    mgrid->setColumnStretch(0, 1);

    QVBoxLayout *e_body = nullptr;
    f.inputs->addWidget(enginePanel(tr("Allowed angle error"), e_body, this));
    auto *checks = new QHBoxLayout;
    checks->addWidget(new QLabel(tr("Gyros with a requirement:"), this));
    for (int i = 0; i < 3; ++i) {
        constrained_[i] = new QCheckBox(tr("gyro %1").arg(QChar(kAxes[i])), this);
        constrained_[i]->setObjectName(QStringLiteral("gyro%1").arg(QChar(kAxes[i]).toLower()));
        checks->addWidget(constrained_[i]);
    }
    checks->addStretch(1);
    e_body->addLayout(checks);
    gyros_error_ = new QLabel(this);
    gyros_error_->setObjectName(QStringLiteral("gyrosError"));
    gyros_error_->hide();
    e_body->addWidget(gyros_error_);
    auto *egrid = new QGridLayout;
    egrid->setHorizontalSpacing(10);
    egrid->setVerticalSpacing(2);
    e_body->addLayout(egrid);
    for (int i = 0; i < 3; ++i)
        max_error_.push_back(std::make_unique<NumberField>(
            egrid, i, tr("Allowed error of gyro %1, e%1").arg(QChar(kAxes[i])), tr("deg"), NumberDomain::Positive,
            QStringLiteral("max-error-%1-deg").arg(QChar(kAxes[i]).toLower()), QString(), this));
    egrid->setColumnStretch(0, 1);
    f.inputs->addStretch(1);

    QVBoxLayout *out = nullptr;
    f.results->addWidget(enginePanel(tr("Result"), out, this), 1);
    headline_ = new QLabel(this);
    headline_->setObjectName(QStringLiteral("headline"));
    headline_->setProperty("role", QStringLiteral("headline"));
    out->addWidget(headline_);
    governing_ = new QLabel(this);
    governing_->setObjectName(QStringLiteral("governing"));
    governing_->setProperty("role", QStringLiteral("result"));
    governing_->setWordWrap(true);
    out->addWidget(governing_);
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("status"));
    status_->setWordWrap(true);
    out->addWidget(status_);
    auto *caption = new QLabel(tr("Largest angle of each term alone (deg): \u03a8_i on-axis, \u03c6_ij gyro i toward "
                                  "axis j; \"all at once\": every term of the gyro together, worst-case signs."),
                               this);
    caption->setObjectName(QStringLiteral("note"));
    caption->setWordWrap(true);
    out->addWidget(caption);
    limits_ = new QTableWidget(3, 5, this);
    limits_->setObjectName(QStringLiteral("limits"));
    limits_->setHorizontalHeaderLabels({tr("max error (deg)"), tr("about X"), tr("about Y"), tr("about Z"), tr("all at once")});
    limits_->setVerticalHeaderLabels({tr("gyro X"), tr("gyro Y"), tr("gyro Z")});
    limits_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    limits_->setSelectionMode(QAbstractItemView::NoSelection);
    limits_->setFocusPolicy(Qt::NoFocus);
    limits_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    limits_->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    limits_->verticalHeader()->setDefaultSectionSize(34);
    limits_->setFixedHeight(34 * 3 + 34);
    for (int i = 0; i < 3; ++i)
        for (int c = 0; c < 5; ++c) {
            auto *item = new QTableWidgetItem;
            item->setTextAlignment(Qt::AlignCenter);
            limits_->setItem(i, c, item);
        }
    out->addWidget(limits_);
    auto *note = new QLabel(tr("\"no limit\": the maneuver cannot push that term's error past the allowed error "
                               "(no rotation about that axis, or an allowed error larger than the rotation)."),
                            this);
    note->setObjectName(QStringLiteral("note"));
    note->setWordWrap(true);
    out->addWidget(note);
    out->addStretch(1);

    auto changed = [this] {
        if (!loading_)
            recompute();
    };
    for (const auto &fld : maneuver_)
        connect(fld->edit, &QLineEdit::textChanged, this, changed);
    for (const auto &fld : max_error_)
        connect(fld->edit, &QLineEdit::textChanged, this, changed);
    for (QCheckBox *c : constrained_)
        connect(c, &QCheckBox::toggled, this, changed);
    loadExample();
}

RequirementForm::~RequirementForm() = default;

void RequirementForm::loadExample()
{
    loading_ = true;
    const char *m[3] = {"0", "0", "30"};
    for (int j = 0; j < 3; ++j) {
        maneuver_[std::size_t(j)]->setText(QString::fromLatin1(m[j]));
        max_error_[std::size_t(j)]->setText(QStringLiteral("1"));
        constrained_[j]->setChecked(j != 0);  // Example 2: gyros y and z
    }
    loading_ = false;
    recompute();
}

void RequirementForm::clearResult(const QString &why)
{
    has_result_ = false;
    for (int i = 0; i < 3; ++i)
        for (int c = 0; c < 5; ++c)
            limits_->item(i, c)->setText(QStringLiteral("\u2014"));
    headline_->setText(tr("Requirement \u2014"));
    governing_->setText(QStringLiteral("\u2014"));
    setInvalid(headline_, status_, true, why);
}

void RequirementForm::recompute()
{
    bool ok = true;
    Eigen::Vector3d maneuver, max_error = Eigen::Vector3d::Ones();
    std::array<bool, 3> used{};
    for (int j = 0; j < 3; ++j) {
        const auto v = maneuver_[std::size_t(j)]->read();
        ok = ok && v.has_value();
        maneuver[j] = v.value_or(0);
    }
    bool any = false;
    for (int i = 0; i < 3; ++i) {
        used[std::size_t(i)] = constrained_[i]->isChecked();
        any = any || used[std::size_t(i)];
        max_error_[std::size_t(i)]->setEnabled(used[std::size_t(i)]);
        if (!used[std::size_t(i)]) {
            max_error_[std::size_t(i)]->clearError();
            continue;
        }
        const auto v = max_error_[std::size_t(i)]->read();
        ok = ok && v.has_value();
        max_error[i] = v.value_or(1);
    }
    if (!any) {
        gyros_error_->setText(tr("Gyros with a requirement: choose at least one gyro"));
        gyros_error_->show();
        ok = false;
    } else {
        gyros_error_->hide();
    }
    if (!ok) {
        clearResult(tr("No result: correct the field marked in red."));
        return;
    }
    AllowableMisalignment a;
    try {
        a = allowableMisalignment(maneuver, max_error, used);
    } catch (const PreconditionError &e) {
        clearResult(tr("No result: %1").arg(QString::fromUtf8(e.what())));
        return;
    }
    for (int i = 0; i < 3; ++i) {
        if (!used[std::size_t(i)]) {
            limits_->item(i, 0)->setText(tr("(no requirement)"));
            for (int c = 1; c < 5; ++c)
                limits_->item(i, c)->setText(QString());
            continue;
        }
        limits_->item(i, 0)->setText(QString::number(max_error[i], 'f', 3));
        for (int j = 0; j < 3; ++j) {
            limits_->item(i, j + 1)->setText(limitText(a.term_limit_deg[std::size_t(i)][std::size_t(j)]));
            limits_->item(i, j + 1)->setToolTip(termName(i, j));
        }
        limits_->item(i, 4)->setText(limitText(a.joint_limit_deg[std::size_t(i)]));
    }
    has_result_ = true;
    if (a.governing_deg) {
        QStringList names;
        for (const auto &t : a.governing_terms)
            names << termName(t.gyro, t.axis);
        headline_->setText(tr("Misalignment \u2264 %1 deg").arg(QString::number(*a.governing_deg, 'f', 3)));
        governing_->setText(tr("governing requirement: %1 deg (%2)")
                                .arg(QString::number(*a.governing_deg, 'f', 3), names.join(QStringLiteral(", "))));
        setInvalid(headline_, status_, false, tr("The smallest single-term limit over the gyros with a requirement."));
    } else {
        headline_->setText(tr("No limit"));
        governing_->setText(tr("governing requirement: none"));
        setInvalid(headline_, status_, false, tr("This maneuver cannot exceed the allowed errors."));
    }
}

}  // namespace imualign::ui
