#pragma once
// One unit's verdict at the end of a run, readable from across the room:
// slot and serial, PASS / FAIL (or NO RESULT) in large type on green / red
// (grey), the first reason, and the six misalignment angles in degrees.

#include "imualign/core/run_analysis.h"

#include <QFrame>

namespace imualign::ui {

class ResultTile : public QFrame {
    Q_OBJECT
public:
    // unit: the engine's analysis, nullptr when the unit was not judged (then
    // `why_not` is shown). Properties for tests: "slot", "verdict" (pass, fail, none).
    ResultTile(int slot, const QString &serial, const UnitAnalysis *unit, const QString &why_not, QWidget *parent = nullptr);
};

}  // namespace imualign::ui
