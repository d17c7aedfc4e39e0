#pragma once
// The operator view's look: large type, PASS green, FAIL and faults red,
// prompts amber. One style sheet, applied to the view and its children.

#include <QString>

namespace imualign::ui {

QString operatorViewStyleSheet();

}  // namespace imualign::ui
