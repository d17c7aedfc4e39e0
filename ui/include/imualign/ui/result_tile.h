#pragma once
// One unit's verdict at the end of a run, readable from across the room:
// slot and serial (a long serial elided in the middle, whole in its tooltip
// and in the reasons list), PASS / FAIL (or NO RESULT) in large type on green
// / red (grey), the first reason in the operator's words with the full list
// one click away, what to do with the unit (the reject bin, a retest), the
// run's finish time, and the six misalignment angles in degrees. A tile of a
// batch that is being replaced is greyed at once (setStale).

#include "imualign/core/run_analysis.h"

#include <QFrame>
#include <QStringList>

class QLabel;
class QPushButton;

namespace imualign::ui {

class ResultTile : public QFrame {
    Q_OBJECT
public:
    // unit: the engine's analysis, nullptr when the unit was not judged.
    // reasons: OperatorText::unitReasons. Properties for tests: "slot",
    // "verdict" (pass, fail, none), "stale".
    ResultTile(int slot, const QString &serial, const UnitAnalysis *unit, const QStringList &reasons, const QString &finished_at,
               QWidget *parent = nullptr);
    void setStale(bool stale);
    QStringList reasons() const { return reasons_; }
    // Opens the list of every reason (the tile's "All N reasons" button), window-modal, not blocking.
    void showAllReasons();

    // The tile takes the room the view gives it, whatever its wrapped texts
    // would like (with QSizePolicy::Ignored): the window never grows for it.
    bool hasHeightForWidth() const override { return false; }

protected:
    void resizeEvent(QResizeEvent *event) override;

private:
    int slot_;
    QString serial_;
    QStringList reasons_;
    QLabel *title_ = nullptr;
    QLabel *angles_ = nullptr;
};

}  // namespace imualign::ui
