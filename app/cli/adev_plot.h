#pragma once
// Log-log PNG plot of deviation curves with confidence bars and the fitted
// noise-term lines. QtGui only (QImage + QPainter), no widgets; text needs a
// QGuiApplication (main() makes one, offscreen, when a verb asks for a plot).

#include "imualign/core/allan_noise.h"
#include "imualign/core/allan_types.h"

#include <QString>

#include <optional>
#include <vector>

namespace imualign::cli {

struct PlotChannel {
    QString label;  // e.g. "column 2"
    const DevCurve *curve = nullptr;
    std::optional<NoiseTerms> terms;  // draws the fitted lines when present
};

// Writes a 1200x800 PNG. Returns false when the file cannot be written.
bool writeDeviationPlot(const QString &path, const std::vector<PlotChannel> &channels, const QString &title,
                        const QString &unit);

}  // namespace imualign::cli
