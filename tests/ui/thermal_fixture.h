#pragma once
// A thermal run in simulated time for the GUI's thermal views (tst_thermal_views,
// render_thermal_screenshots): the run engine over core_sim's VirtualRig with
// a chamber whose air follows its target with 8 s and the units' mass with
// their own time constants (seconds, not a real chamber's hours), seeded.
// Every engine event is kept, in order, as the view would get them.

#include "engine_test_support.h"

#include "imualign/core/run_engine.h"
#include "imualign/core/virtual_rig.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace imualign::test {

struct ThermalRunOptions {
    std::vector<double> unit_tau_s = {25, 75};  // one per unit: the second lags the chamber
    std::vector<ThermalSetPoint> set_points = {{-10, false, std::nullopt}, {55, true, std::nullopt}, {25, false, std::nullopt}};
    int model_order = 1;
    double door_open_at_s = -1;                 // world time: the chamber door opens (a fault)
    std::uint64_t seed = 7;
};

struct ThermalRun {
    RunReport report;
    std::vector<EngineEvent> events;
    std::vector<std::string> serials;
};

inline SoakRule fastSoakRule()
{
    SoakRule r;
    r.chamber_tolerance_c = 0.5;
    r.unit_rate_limit_c_per_min = 0.3;
    r.rate_window_s = 10;
    r.stable_for_s = 10;
    r.timeout_s = 900;
    r.unit_chamber_limit_c = 1.0;
    return r;
}

// profile_dir: resources/profiles (the short profile's rate steps at every set point).
inline ThermalRun runThermal(const std::string &profile_dir, const ThermalRunOptions &o = {})
{
    Profile p = loadProfile(profile_dir + "/short.json");
    p.averaging.time_s = 2.0;  // (0.5 s windows leave the held-out residual near the 0.01 deg limit)
    ThermalPlan plan;
    plan.set_points = o.set_points;
    plan.soak = fastSoakRule();
    plan.model_order = o.model_order;
    p.thermal = plan;
    const int units = int(o.unit_tau_s.size());
    RunSetup s;
    s.profile = p;
    s.station.max_rate_dps = 300;
    s.station.max_accel_dps2 = 200;
    s.station.imu_range_dps = 450;
    s.station.latitude_deg = 90.0;  // the rig leaves Earth rate out (as tests/core/tst_run_engine_thermal)
    s.station.chamber = StationCapabilities::Chamber{-45, 90, 5, true};
    ThermalRun out;
    for (int k = 0; k < units; ++k) {
        out.serials.push_back("TH" + std::to_string(3000 + k));
        s.units.push_back(UnitSetup{k, out.serials.back(), Eigen::Matrix3d::Identity()});
    }
    VirtualRigOptions r;
    r.units = units;
    r.unit.farm_seed = o.seed;
    r.table.seed = o.seed;
    r.latitude_deg = std::numeric_limits<double>::quiet_NaN();
    r.unit.rate_hz = 200;
    r.unit.noise.bias_instability_dph = 0;
    r.unit.max_M_per_c = 5e-5;
    r.unit.max_bias_per_c_dps = 1e-3;
    // Linear in temperature unless the caller fits order 2 (a first-order model then holds the truth).
    r.unit.max_M_per_c2 = o.model_order >= 2 ? 2e-7 : 0;
    r.unit.max_bias_per_c2_dps = o.model_order >= 2 ? 1e-5 : 0;
    ChamberModelParams c;
    c.ambient_c = 23;
    c.air_tau_s = 8;
    c.unit_tau_s = o.unit_tau_s;
    r.chamber = c;
    r.chamber_door_open_at_s = o.door_open_at_s;
    VirtualRig rig(r);
    RecordingSink sink;
    RecordingObserver observer;
    RunEngine engine(rig, rig, rig, rig, sink, &observer);
    engine.setChamber(&rig);
    out.report = engine.run(s);
    out.events = std::move(observer.events);
    return out;
}

}  // namespace imualign::test
