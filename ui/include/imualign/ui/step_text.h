#pragma once
// One vocabulary for a run's steps in every view a person reads (the
// operator's step list, History's steps tab): "Static capture",
// "Calibrate about +Z at 10 °/s", "Verify about +Z at 10 °/s". Step numbers
// are 1-based (core/numbering.h); the axis is written as the profile names
// it, upper case ("+z" -> "+Z").

#include <QString>

namespace imualign::ui {

QString staticStepName();
// A table window: calibration or verification about `axis` at `rate_dps`
// (signed, as commanded; shortest exact form: "10", "-10", "2.5").
QString stepName(bool calibration, const QString &axis, double rate_dps);

}  // namespace imualign::ui
