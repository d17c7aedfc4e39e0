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

#include <cmath>

namespace imualign::ui {
namespace {

constexpr const char *kAxes = "XYZ";

// The CLI's names of the terms (cmd_requirement.cpp), so the two read alike.
QString termName(int i, int j)
{
    return i == j ? QCoreApplication::translate("imualign::ui::RequirementForm", "Psi_%1").arg(QChar(kAxes[i]))
                  : QCoreApplication::translate("imualign::ui::RequirementForm", "phi_%1%2").arg(QChar(kAxes[i])).arg(QChar(kAxes[j]));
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

    buildManeuver(f.inputs);
    buildAllowedErrors(f.inputs);
    buildUnitCheck(f.inputs);
    f.inputs->addStretch(1);
    buildResult(f.results);
    connectInputs();
    loadExample();
}

void RequirementForm::buildManeuver(QVBoxLayout *inputs)
{
    QVBoxLayout *m_body = nullptr;
    inputs->addWidget(enginePanel(tr("Maneuver"), m_body, this));
    auto *mgrid = addFieldGrid(m_body);
    for (int j = 0; j < 3; ++j)
        maneuver_.push_back(std::make_unique<NumberField>(
            mgrid, j, tr("Rotation about global %1, \u03b8%1\u03c9").arg(QChar(kAxes[j])), tr("deg"), NumberDomain::Any,
            QStringLiteral("maneuver-%1-deg").arg(QChar(kAxes[j]).toLower()), QString(), this));
    mgrid->setColumnStretch(0, 1);
}

void RequirementForm::buildAllowedErrors(QVBoxLayout *inputs)
{
    QVBoxLayout *e_body = nullptr;
    inputs->addWidget(enginePanel(tr("Allowed angle error"), e_body, this));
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
    auto *egrid = addFieldGrid(e_body);
    for (int i = 0; i < 3; ++i)
        max_error_.push_back(std::make_unique<NumberField>(
            egrid, i, tr("Allowed error of gyro %1, e%1").arg(QChar(kAxes[i])), tr("deg"), NumberDomain::Positive,
            QStringLiteral("max-error-%1-deg").arg(QChar(kAxes[i]).toLower()), QString(), this));
    egrid->setColumnStretch(0, 1);
}

void RequirementForm::buildUnitCheck(QVBoxLayout *inputs)
{
    QVBoxLayout *c_body = nullptr;
    inputs->addWidget(enginePanel(tr("Check a unit"), c_body, this));
    check_ = new QCheckBox(tr("Predict the angle error of these misalignment angles (eq. 16, 31)"), this);
    check_->setObjectName(QStringLiteral("checkAngles"));
    c_body->addWidget(check_);
    auto *agrid = new QGridLayout;
    agrid->setHorizontalSpacing(8);
    agrid->setVerticalSpacing(4);
    for (int j = 0; j < 3; ++j) {
        auto *h = new QLabel(tr("toward %1").arg(QChar(kAxes[j])), this);
        h->setObjectName(QStringLiteral("unit"));
        h->setAlignment(Qt::AlignCenter);
        agrid->addWidget(h, 0, j + 1);
    }
    for (int i = 0; i < 3; ++i) {
        auto *l = new QLabel(tr("gyro %1").arg(QChar(kAxes[i])), this);
        l->setObjectName(QStringLiteral("fieldLabel"));
        agrid->addWidget(l, i + 1, 0);
        for (int j = 0; j < 3; ++j) {
            angles_[i][j] = new QLineEdit(QStringLiteral("0"), this);
            angles_[i][j]->setObjectName(QStringLiteral("angle-%1%2").arg(QChar(kAxes[i]).toLower()).arg(QChar(kAxes[j]).toLower()));
            angles_[i][j]->setToolTip(termName(i, j));
            angles_[i][j]->setPlaceholderText(termName(i, j));
            angles_[i][j]->setMaximumWidth(110);
            agrid->addWidget(angles_[i][j], i + 1, j + 1);
        }
    }
    auto *deg = new QLabel(tr("deg"), this);
    deg->setObjectName(QStringLiteral("unit"));
    agrid->addWidget(deg, 2, 4);
    agrid->setColumnStretch(5, 1);
    c_body->addLayout(agrid);
    angles_error_ = new QLabel(this);
    angles_error_->setObjectName(QStringLiteral("anglesError"));
    angles_error_->setWordWrap(true);
    angles_error_->hide();
    c_body->addWidget(angles_error_);
    auto *c_note = new QLabel(tr("Diagonal: on-axis \u03a8_i; off it: \u03c6_ij, gyro i toward axis j."), this);
    c_note->setObjectName(QStringLiteral("note"));
    c_body->addWidget(c_note);
}

void RequirementForm::buildResult(QVBoxLayout *results)
{
    QVBoxLayout *out = nullptr;
    results->addWidget(enginePanel(tr("Result"), out, this), 1);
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
    auto *caption = new QLabel(tr("Largest angle of each term alone, in deg: \u03a8_i on-axis, \u03c6_ij gyro i toward "
                                  "axis j; \"all at once\": every term of the gyro together, worst-case signs."),
                               this);
    caption->setObjectName(QStringLiteral("note"));
    caption->setWordWrap(true);
    out->addWidget(caption);
    limits_ = new QTableWidget(3, 5, this);
    limits_->setObjectName(QStringLiteral("limits"));
    limits_->setHorizontalHeaderLabels({tr("max error"), tr("about X"), tr("about Y"), tr("about Z"), tr("all at once")});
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

    predicted_box_ = new QWidget(this);
    auto *pbox = new QVBoxLayout(predicted_box_);
    pbox->setContentsMargins(0, 10, 0, 0);
    auto *ptitle = new QLabel(tr("PREDICTED ANGLE ERROR \u03b8G \u2212 \u03b8\u03c9 (EQ. 31)"), predicted_box_);
    ptitle->setObjectName(QStringLiteral("panelTitle"));
    pbox->addWidget(ptitle);
    for (int i = 0; i < 3; ++i) {
        predicted_[i] = new QLabel(predicted_box_);
        predicted_[i]->setObjectName(QStringLiteral("predicted%1").arg(QChar(kAxes[i]).toLower()));
        predicted_[i]->setProperty("role", QStringLiteral("result"));
        pbox->addWidget(predicted_[i]);
    }
    out->addWidget(predicted_box_);
    out->addStretch(1);
}

void RequirementForm::connectInputs()
{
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
    connect(check_, &QCheckBox::toggled, this, changed);
    for (auto &row : angles_)
        for (QLineEdit *e : row)
            connect(e, &QLineEdit::textChanged, this, changed);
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
    limits_->clearSpans();
    for (int i = 0; i < 3; ++i)
        for (int c = 0; c < 5; ++c)
            limits_->item(i, c)->setText(QStringLiteral("\u2014"));
    headline_->setText(tr("Requirement \u2014"));
    governing_->setText(QStringLiteral("\u2014"));
    within_.reset();
    for (QLabel *l : predicted_)
        l->setText(QStringLiteral("\u2014"));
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
            limits_->setSpan(i, 0, 1, 5);
            limits_->item(i, 0)->setText(tr("(no requirement)"));
            for (int c = 1; c < 5; ++c)
                limits_->item(i, c)->setText(QString());
            continue;
        }
        if (limits_->columnSpan(i, 0) > 1)
            limits_->setSpan(i, 0, 1, 1);
        limits_->item(i, 0)->setText(QString::number(max_error[i], 'f', 3));
        for (int j = 0; j < 3; ++j) {
            limits_->item(i, j + 1)->setText(limitText(a.term_limit_deg[std::size_t(i)][std::size_t(j)]));
            limits_->item(i, j + 1)->setToolTip(termName(i, j));
        }
        limits_->item(i, 4)->setText(limitText(a.joint_limit_deg[std::size_t(i)]));
    }
    has_result_ = true;
    within_.reset();
    predicted_box_->setVisible(check_->isChecked());
    for (auto &row : angles_)
        for (QLineEdit *e : row)
            e->setEnabled(check_->isChecked());
    angles_error_->hide();
    if (check_->isChecked()) {
        // As `requirement --angles-deg`: any finite angle; the first bad cell is named.
        Eigen::Matrix3d angles;
        QString problem;
        for (int i = 0; i < 3 && problem.isEmpty(); ++i)
            for (int j = 0; j < 3 && problem.isEmpty(); ++j) {
                const ParsedNumber pn = parseTypedNumber(angles_[i][j]->text(), NumberDomain::Any);
                if (!pn.value)
                    problem = tr("Angle %1 (gyro %2 %3): %4")
                                  .arg(termName(i, j), QChar(kAxes[i]),
                                       i == j ? tr("on-axis") : tr("toward %1").arg(QChar(kAxes[j])), pn.problem);
                else
                    angles(i, j) = *pn.value;
            }
        if (!problem.isEmpty()) {
            angles_error_->setText(problem);
            angles_error_->show();
            for (QLabel *l : predicted_)
                l->setText(QStringLiteral("\u2014"));
        } else {
            const Eigen::Vector3d e = predictedAngleErrorDeg(responseFromAngles(angles), maneuver);
            bool within = true;
            for (int i = 0; i < 3; ++i) {
                const bool over = used[std::size_t(i)] && std::abs(e[i]) > max_error[i];
                within = within && !over;
                predicted_[i]->setText(tr("gyro %1 %2 deg  %3")
                                           .arg(QChar(kAxes[i]))
                                           .arg(QString::number(e[i], 'f', 4), 10)
                                           .arg(!used[std::size_t(i)] ? QString()
                                                : over ? tr("EXCEEDS the allowed %1 deg").arg(QString::number(max_error[i], 'f', 3))
                                                       : tr("within the allowed %1 deg").arg(QString::number(max_error[i], 'f', 3))));
                predicted_[i]->setStyleSheet(over ? QStringLiteral("color: #c62828;") : QString());
            }
            within_ = within;
        }
    }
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
