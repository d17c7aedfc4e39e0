#pragma once
// A unit's typed measurements against the profile's limits (OpenHTF's
// measurements with validators): analyzeUnit yields one LimitCheck per
// quantity it judges, the verdict and the operator's reasons derive from that
// list, and the database stores and exports it per unit. The ids are stable
// (stored, exported, keyed on by reports): add new ids, never rename one.
//
//   id                              unit      passes when
//   dropped_fraction                fraction  value <= limit (max_dropped_fraction)
//   saturated_samples               samples   value <= 0
//   misalignment_<ij>_deg (ij: xy xz yx yz zx zy)
//                                   deg       |value| <= max_misalignment_deg (raw, phi_ij)
//   scale_error_<i>_ppm (i: x y z)  ppm       |value| <= max_scale_error_ppm (raw)
//   misalignment_uncertainty_deg    deg       value <= max_uncertainty_deg (largest u of a phi_ij)
//   residual_misalignment_deg       deg       value <= max_residual_misalignment_deg (worst verification axis)
//   residual_scale_error_ppm        ppm       |value| <= max_residual_scale_error_ppm (worst verification axis)
//   A thermal run (issue 21, docs/chamber.md):
//   thermal_held_out_residual_deg   deg       value <= ThermalPlan::max_held_out_residual_deg (the held-out
//                                             set point's worst verification axis after compensation with M(T)^-1)
//   thermal_held_out_bias_sigma     sigma     value <= ThermalPlan::max_held_out_bias_sigma (largest
//                                             |bias - model| / combined sigma of the three gyros)
//   thermal_sensor_chamber_c        deg C     no set point flagged the unit (SoakRule::unit_chamber_limit_c > 0;
//                                             value the largest |unit - chamber| over the set points)
//
// A comparison with NaN passes, as the verdict always did ("beyond the limit"
// is the test, not "within it").

#include <string>
#include <vector>

namespace imualign {

struct LimitCheck {
    std::string id;       // stable, see above
    double value = 0;     // measured, in `unit`
    double u = 0;         // its standard uncertainty; 0 where none is estimated
    double limit = 0;     // from the profile's limits
    std::string unit;     // "deg", "ppm", "fraction", "samples"
    bool passed = true;
};

// A check of `value` against `limit`: fails when value (|value| if `magnitude`) is above it.
LimitCheck limitCheck(std::string id, double value, double u, double limit, std::string unit, bool magnitude);

// The operator's sentence for a failed check ("verification: residual
// misalignment 0.0300 deg is above 0.02 deg"), from its id and numbers.
std::string failureText(const LimitCheck &check);

}  // namespace imualign
