#pragma once
// The history view's right side: one stored run (db::RunDetails) in full.
// The run's header and outcome, one chip per unit (coloured by verdict), and
// two tabs: the selected unit (verdict and reason, M with the standard
// uncertainty of each element, M^-1, the six misalignment angles and three
// scale errors, verification residuals against the profile's limits) and the
// run's steps (one row per table window). Shows what the store holds and
// computes nothing but the verification residuals, as the certificate does.

#include "imualign/db/records.h"

#include <QWidget>

#include <optional>
#include <vector>

class QButtonGroup;
class QHBoxLayout;
class QLabel;
class QScrollArea;
class QStackedWidget;
class QTabWidget;
class QTableWidget;

namespace imualign::ui {

class RunDetailsPanel : public QWidget {
    Q_OBJECT
public:
    explicit RunDetailsPanel(QWidget *parent = nullptr);

    // Shows the run and selects its first unit (or `slot` when the run has it).
    void showRun(const db::RunDetails &run, int slot = -1);
    // No run: the placeholder text instead.
    void clear(const QString &placeholder);
    bool hasRun() const { return run_.has_value(); }
    const std::optional<db::RunDetails> &run() const { return run_; }

    // false when the run has no unit in that slot.
    bool selectUnit(int slot);
    int selectedSlot() const { return slot_; }

    // How matrices are shown (6 decimals, as the certificate prints them).
    static QString matrixText(double v);

signals:
    void unitSelected(int slot);

private:
    void showUnit(int slot);
    void fillSteps();

    std::optional<db::RunDetails> run_;
    std::optional<QString> profile_note_;
    bool limits_known_ = false;
    double limit_residual_deg_ = 0;
    double limit_residual_ppm_ = 0;
    int slot_ = -1;

    QStackedWidget *stack_ = nullptr;
    QLabel *placeholder_ = nullptr;
    QLabel *title_ = nullptr;
    QLabel *status_ = nullptr;
    QLabel *meta_ = nullptr;
    QLabel *run_failure_ = nullptr;
    QLabel *simulated_ = nullptr;
    QScrollArea *unit_scroll_ = nullptr;
    QHBoxLayout *chips_ = nullptr;
    QButtonGroup *chip_group_ = nullptr;
    QTabWidget *tabs_ = nullptr;
    QLabel *unit_title_ = nullptr;
    QLabel *verdict_ = nullptr;
    QLabel *reason_ = nullptr;
    QLabel *no_matrix_ = nullptr;
    QWidget *matrices_ = nullptr;
    QTableWidget *m_ = nullptr;
    QTableWidget *m_inv_ = nullptr;
    QTableWidget *angles_ = nullptr;
    QTableWidget *verification_ = nullptr;
    QLabel *verification_note_ = nullptr;
    QTableWidget *steps_ = nullptr;
};

}  // namespace imualign::ui
