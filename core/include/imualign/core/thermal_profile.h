#pragma once
// A thermal profile (issue 21, docs/chamber.md): the chamber set points a run
// visits, the soak rule before measuring at each, and how the per-temperature
// estimates become a model. At every set point the profile's rate steps run
// as on a run without a chamber (static capture and averaging sizing anew:
// noise changes with temperature). The JSON syntax (the profile's optional
// `thermal` section) is parsed strictly and documented in docs/chamber.md.
// Temperatures deg C, times s, ramps C/min.

#include "imualign/core/thermal_soak.h"

#include <optional>
#include <vector>

namespace imualign {

struct ThermalSetPoint {
    double set_point_c = 25;
    bool held_out = false;          // measured and verified, not fitted
    std::optional<SoakRule> soak;   // empty: the plan's rule
};

struct ThermalPlan {
    std::vector<ThermalSetPoint> set_points;  // in run order
    SoakRule soak;                            // the default soak rule
    double ramp_c_per_min = 0;                // chamber ramp to each set point; 0 = step
    int model_order = 2;                      // polynomial order (0..3) of M(T) and bias(T)
    // The set point whose M and M^-1 are the unit's headline answer (its
    // UnitAnalysis fields, verdict and single-temperature exports); -1: the
    // fitted set point nearest 25 C.
    int reference_index = -1;
    // Limits at the held-out set point, after compensation with the model.
    double max_held_out_residual_deg = 0.01;
    double max_held_out_bias_sigma = 3.0;     // |bias - model| / combined sigma
};

}  // namespace imualign
