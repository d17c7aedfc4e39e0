#pragma once
// The engineering view's look: the operator view's palette (white panels on
// blue-grey, blue for actions, red for problems, green for ok) at desk size
// (this view is read from a chair, not across the room).

#include <QString>

namespace imualign::ui {

QString engineeringViewStyleSheet();

}  // namespace imualign::ui
