#pragma once
// Private to app/report: a thermal unit's certificate pages (issue 21): bias,
// scale error and misalignment against temperature with the fitted curves,
// the per-set-point estimates with their error bars and the held-out point
// marked, the table of estimates and the held-out check; and the lines the
// thermal record adds to the certificate's canonical text.

#include "report_layout.h"

#include "imualign/report/report_data.h"

#include <functional>

namespace imualign::report::thermal {

// Whether the certificate's unit has a thermal record (the section appears only then).
bool hasThermal(const CertificateData &c);

// Section `number`: "Calibration over temperature".
void thermalSection(PageLayout &l, const CertificateData &c, int number);

// The thermal record's key/value pairs for the canonical text, in a fixed
// order (set points, estimates, model, held-out check); none without a record.
void thermalCanonical(const CertificateData &c, const std::function<void(const QString &, const QString &)> &line);

}  // namespace imualign::report::thermal
