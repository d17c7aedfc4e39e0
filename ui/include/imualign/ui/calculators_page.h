#pragma once
// The engineering view's design calculators: the article's three design-stage
// computations as forms over the same core functions the CLI verbs call
// (`imualign budget`, `requirement`, `plan`); the page adds no math.
//
// Each form opens with its article example filled in ("Load Example N" puts
// it back) and recomputes on every edit. Numbers are parsed with '.' as the
// decimal point whatever the locale; a value a rule refuses shows a red line
// under its field naming the field and the rule, and the result area shows
// no number until every field is valid again. Results carry the CLI's units
// and precision.

#include "imualign/core/planner.h"

#include <QWidget>

#include <memory>
#include <optional>
#include <vector>

class QButtonGroup;
class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QRadioButton;
class QTabWidget;
class QTableWidget;
class QVBoxLayout;

namespace imualign::ui {

class AllanPlot;
class NumberField;
struct ResultRow;

// Misalignment budget of an IMU on ledges with screws through holes
// (Example 1, eq. 1-4; eq. 4 with the radial clearance, docs/math.md, "Article corrections").
class BudgetForm : public QWidget {
    Q_OBJECT
public:
    explicit BudgetForm(QWidget *parent = nullptr);
    ~BudgetForm() override;
    bool hasResult() const { return has_result_; }
public slots:
    void loadExample();  // Example 1
private:
    void recompute();
    std::vector<std::unique_ptr<NumberField>> fields_;
    std::vector<std::unique_ptr<ResultRow>> rows_;
    QLabel *status_ = nullptr;
    QLabel *headline_ = nullptr;
    QWidget *bars_ = nullptr;
    bool has_result_ = false;
    bool loading_ = false;
};

// Allowable misalignment for a maneuver (Example 2, eq. 5-13): each term's
// limit alone, all of a gyro's terms at once, and the governing requirement.
class RequirementForm : public QWidget {
    Q_OBJECT
public:
    explicit RequirementForm(QWidget *parent = nullptr);
    ~RequirementForm() override;
    bool hasResult() const { return has_result_; }
    // Whether the unit's angles were checked and every constrained gyro stays within its error.
    std::optional<bool> withinLimits() const { return within_; }
public slots:
    void loadExample();  // Example 2
private:
    void buildManeuver(QVBoxLayout *inputs);
    void buildAllowedErrors(QVBoxLayout *inputs);
    void buildUnitCheck(QVBoxLayout *inputs);
    void buildResult(QVBoxLayout *results);
    void connectInputs();
    void recompute();
    void clearResult(const QString &why);
    std::vector<std::unique_ptr<NumberField>> maneuver_;   // X, Y, Z
    std::vector<std::unique_ptr<NumberField>> max_error_;  // per gyro
    QCheckBox *constrained_[3] = {};
    QLabel *gyros_error_ = nullptr;
    // The forward direction (`requirement --angles-deg`): a unit's angles
    // (Psi_i on the diagonal, phi_ij off it) and the angle error they cause.
    QCheckBox *check_ = nullptr;
    QLineEdit *angles_[3][3] = {};
    QLabel *angles_error_ = nullptr;
    QWidget *predicted_box_ = nullptr;
    QLabel *predicted_[3] = {};
    QTableWidget *limits_ = nullptr;
    QLabel *status_ = nullptr;
    QLabel *headline_ = nullptr;
    QLabel *governing_ = nullptr;
    bool has_result_ = false;
    std::optional<bool> within_;
    bool loading_ = false;
};

// Averaging time (Example 3): the noise limit w sin(Psi_T) / k, met by white
// noise of an angle random walk or read off an Allan deviation curve (a
// built-in model curve or a file in the `plan --adev-csv` format).
class PlanForm : public QWidget {
    Q_OBJECT
public:
    explicit PlanForm(QWidget *parent = nullptr);
    ~PlanForm() override;
    bool hasResult() const { return has_result_; }
    AllanPlot *plot() const { return plot_; }
public slots:
    void loadExample();  // Example 3 (ARW 0.3 deg/sqrt(h))
private:
    void recompute();
    void clearResult(const QString &why);
    void browse();
    // The selected curve, or why there is none (file and line).
    std::optional<std::vector<AdevPoint>> curve(QString *problem);
    std::vector<std::unique_ptr<NumberField>> fields_;  // rate, accuracy, k, arw
    std::vector<std::unique_ptr<ResultRow>> rows_;
    QRadioButton *use_arw_ = nullptr;
    QRadioButton *use_curve_ = nullptr;
    QComboBox *curve_choice_ = nullptr;
    QLineEdit *curve_path_ = nullptr;
    QLabel *curve_error_ = nullptr;
    QLabel *status_ = nullptr;
    QLabel *headline_ = nullptr;
    AllanPlot *plot_ = nullptr;
    bool has_result_ = false;
    bool loading_ = false;
};

class CalculatorsPage : public QWidget {
    Q_OBJECT
public:
    enum class Form { Budget = 0, Requirement = 1, Plan = 2 };
    explicit CalculatorsPage(QWidget *parent = nullptr);
    void showForm(Form form);
    BudgetForm *budget() const { return budget_; }
    RequirementForm *requirement() const { return requirement_; }
    PlanForm *plan() const { return plan_; }

private:
    QTabWidget *tabs_ = nullptr;
    BudgetForm *budget_ = nullptr;
    RequirementForm *requirement_ = nullptr;
    PlanForm *plan_ = nullptr;
};

}  // namespace imualign::ui
