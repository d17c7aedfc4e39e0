#pragma once
// What a thermal run (issue 21, docs/chamber.md) knows at its end: the set
// points it measured, and per unit the estimate at each of them, the model
// M(T), bias(T) fitted across them (thermal_model.h) and the check at the
// held-out temperature. The run engine fills these; the store, the exports,
// the certificate and the GUI read them. A run without a chamber leaves them
// empty (RunReport::thermal_steps) and absent (UnitAnalysis::thermal).
//
// Temperatures deg C, times s, rates deg/s, angles deg.

#include "imualign/core/thermal_model.h"

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace imualign {

// One set point of the run, for the whole station.
struct ThermalStepRecord {
    int index = 0;              // in the thermal profile's order
    double set_point_c = 0;
    bool held_out = false;      // measured but not fitted: the verification temperature
    double soak_s = 0;          // from the step's start until the soak rule settled
    double chamber_c = 0;       // chamber air when it settled
    double measure_s = 0;       // table time of the rate profile at this set point
    // What the set point's analysis takes beyond the units' samples (the run
    // manifest keeps them for `imualign analyze`; not in the results store,
    // whose points carry their outcome): the chamber air averaged over the
    // measurement (NaN: no reading) and the slots whose sensor the soak rule
    // flagged against the chamber.
    double chamber_mean_c = std::numeric_limits<double>::quiet_NaN();
    std::vector<int> soak_flagged_slots;
};

// One unit at one set point.
struct UnitThermalPoint {
    int step = 0;               // ThermalStepRecord::index
    bool held_out = false;
    bool has_estimate = false;  // false: no M at this set point (problem says why)
    std::string problem;
    ThermalPoint point;         // temperature: the unit's own sensor over the windows
    double chamber_c = 0;       // chamber air over the same windows
    bool sensor_flagged = false;  // |unit - chamber| beyond the soak rule's unit_chamber_limit_c
};

struct UnitThermal {
    std::vector<UnitThermalPoint> points;   // one per set point, in step order
    std::optional<ThermalModel> model;      // over the points with an estimate, not held out
    std::string model_problem;              // why there is no model
    std::optional<HeldOutCheck> held_out;   // the held-out point against the model
    // The held-out temperature's verification after compensation with the
    // model's M(T)^-1: the residual misalignment and its standard uncertainty.
    std::optional<double> held_out_residual_deg;
    std::optional<double> held_out_residual_u_deg;
};

}  // namespace imualign
