#pragma once
// The history view's look: the operator view's palette (operator_style.cpp)
// at the size of a desk screen: white panels on the grey background, verdicts
// in the tiles' green, red and grey, problems in a red banner.

#include <QString>

namespace imualign::ui {

QString historyViewStyleSheet();

}  // namespace imualign::ui
