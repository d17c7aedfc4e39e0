#pragma once
// The analysis of a thermal run (issue 21, docs/chamber.md), as free
// functions over plain data: the run engine calls them at each set point and
// at the end of the run, and `imualign analyze` calls the same ones on a run
// recomputed from its recordings, so both give the same answer.
// Temperatures deg C.

#include "imualign/core/profile.h"
#include "imualign/core/run_analysis.h"
#include "imualign/core/thermal_result.h"

#include <cstddef>
#include <vector>

namespace imualign {

// The set point whose answer is the unit's headline: ThermalPlan::reference_index,
// or (-1) the fitted set point nearest 25 C (the first of equals).
std::size_t thermalReferenceIndex(const ThermalPlan &plan);

// The mean of the unit's own temperature over windows (weighted by samples); NaN without samples.
double windowsTemperatureC(const std::vector<WindowStats> &windows);

// One unit at set point k: `unit` holds that set point's windows only and its
// static capture's noise, and the unit's state then (failure, averaging
// failure). chamber_c: the chamber air averaged over the set point's
// measurement (NaN: not known); soak_flagged: the soak rule flagged the
// unit's sensor against the chamber. The analysis (completeness against the
// plan checked for a unit that had not failed) and the point it gives.
struct SetPointAnswer {
    UnitAnalysis analysis;
    UnitThermalPoint point;
};
SetPointAnswer analyzeThermalSetPoint(const Profile &profile, const std::vector<PlannedWindow> &plan, std::size_t k,
                                      const UnitRunData &unit, double chamber_c, bool soak_flagged);

// The unit's answer over the run: the reference set point's analysis as the
// headline, with the model M(T), bias(T) across the fitted points, the
// held-out check (held_out_data: the held-out set point's windows and noise)
// and the thermal limit checks added, then judged (judgeUnit).
UnitAnalysis judgeThermalUnit(const ThermalPlan &plan, std::size_t reference, const UnitAnalysis &reference_analysis,
                              const std::vector<UnitThermalPoint> &points, const UnitRunData &held_out_data);

// The held-out set point's index; -1 when the plan has none.
int heldOutIndex(const ThermalPlan &plan);

}  // namespace imualign
