#pragma once
// A verdict only for what was measured: which windows of the profile's plan
// a run recorded. A run cut short (a SIGKILL, a lost port) has fewer windows
// than its plan; its units get no PASS, whatever the windows it has say.
// `imualign analyze` and the live run's judgement both ask this.

#include "imualign/core/profile.h"
#include "imualign/core/run_analysis.h"

#include <span>
#include <string>
#include <vector>

namespace imualign {

struct RunCompleteness {
    bool static_capture = true;          // the static capture was recorded
    std::size_t planned = 0;             // windows in the plan
    std::vector<std::string> missing;    // "window 14 (verification about +y at -50 deg/s)", plan order
    bool complete() const { return static_capture && missing.empty(); }
    // "" when complete; else "incomplete run: no static capture; 5 of 18
    // windows missing: window 13 (...), ..." (the first ten named).
    std::string text() const;
};

// Compares the recorded windows with the plan (expandProfile): each planned
// window i must be recorded once with window == i, the plan's step, axis and
// commanded rate, and a positive length. Extra or mismatched windows count
// as the planned one missing.
RunCompleteness checkCompleteness(const std::vector<PlannedWindow> &plan, std::span<const WindowStats> recorded,
                                  bool static_recorded);

// A unit of an incomplete run does not pass: `a` is turned into a FAIL with
// the completeness text as a reason (a unit that already failed keeps its
// reasons and gets this one too). Nothing changes for a complete run.
void requireComplete(UnitAnalysis &a, const RunCompleteness &completeness);

}  // namespace imualign
