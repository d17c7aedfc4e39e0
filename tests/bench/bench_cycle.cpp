// bench_cycle (issue 22): the designed profile against the built-in default for
// the same units and accuracy goal, 20 seeds each, in the virtual rig
// (simulated time): median table time, spread (max/min) across seeds, the
// designed profile's table time against the designer's prediction, and the
// true residual and 95 % coverage of M of both. Not a test: prints figures.
// Usage: bench_cycle [--seeds 20] [--units 4]
#include "../core/engine_test_support.h"

#include "imualign/core/profile_design.h"
#include "imualign/core/run_engine.h"
#include "imualign/core/units.h"
#include "imualign/core/virtual_rig.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace imualign;
using imualign::test::trueResidualDeg;

namespace {

struct Figures {
    std::vector<double> table_s;
    double worst_residual_deg = 0;
    int inside = 0, elements = 0, passed = 0, units = 0;
};
void runOnce(const Profile &profile, const StationCapabilities &st, std::uint64_t seed, int units, Figures &f)
{
    RunSetup s;
    s.profile = profile;
    s.station = st;
    for (int k = 0; k < units; ++k)
        s.units.push_back(UnitSetup{k, "SN" + std::to_string(1000 + k), Eigen::Matrix3d::Identity()});
    VirtualRigOptions o;
    o.units = units;
    o.unit.farm_seed = seed;
    o.table.seed = seed;
    VirtualRig rig(o);
    test::RecordingSink sink;
    RunEngine engine(rig, rig, rig, rig, sink);
    const RunReport r = engine.run(s);
    f.table_s.push_back(r.table_time_s);
    for (int k = 0; k < int(r.units.size()); ++k) {
        const UnitAnalysis &a = r.units[std::size_t(k)];
        ++f.units;
        f.passed += a.pass ? 1 : 0;
        if (!a.fit_problem.empty())
            continue;
        const Eigen::Matrix3d M_true = rig.truth(k).M;
        f.worst_residual_deg = std::max(f.worst_residual_deg, trueResidualDeg(M_true, a.alignment.A));
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                ++f.elements;
                f.inside += std::abs(a.fit.M(i, j) - M_true(i, j)) <= 1.959964 * a.fit.M_u(i, j) ? 1 : 0;
            }
    }
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

void print(const char *name, const Figures &f)
{
    const auto [lo, hi] = std::minmax_element(f.table_s.begin(), f.table_s.end());
    std::printf("%-9s runs %zu  table time median %.2f s  min %.2f  max %.2f  spread max/min %.4f  worst true residual %.5f deg"
                "  95 %% coverage %d/%d = %.3f  units passed %d/%d\n",
                name, f.table_s.size(), median(f.table_s), *lo, *hi, *hi / *lo, f.worst_residual_deg, f.inside, f.elements,
                double(f.inside) / std::max(f.elements, 1), f.passed, f.units);
}

}  // namespace

int main(int argc, char **argv)
{
    int seeds = 20, units = 4;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--seeds"))
            seeds = std::max(1, std::atoi(argv[i + 1]));
        else if (!std::strcmp(argv[i], "--units"))
            units = std::max(1, std::atoi(argv[i + 1]));
    }
    StationCapabilities st;  // the simulated station (resources/stations/sim.json), latitude not given
    st.max_rate_dps = 300;
    st.max_accel_dps2 = 200;
    st.imu_range_dps = 450;
    const Profile def = loadProfile(std::string(IMUALIGN_PROFILE_DIR) + "/default.json");
    // The designer's noise model: the simulated units' data-sheet ARW (the run sizes again from its own capture).
    SizingModel noise;
    noise.n_dps_per_rt_hz = noise.n_upper_dps_per_rt_hz = units::arwDegPerRtHourToDpsPerRtHz(ImuNoiseParams{}.arw_deg_per_rt_h);
    DesignGoal goal;
    goal.accuracy_deg = def.averaging.accuracy_deg;
    goal.noise_ratio = def.averaging.noise_ratio;
    const DesignOutcome d = designProfile(st, noise, goal);
    if (!d.design) {
        std::fprintf(stderr, "bench_cycle: %s\n", d.refusal.c_str());
        return 1;
    }
    const Profile designed = parseProfile(profileToJson(d.design->profile), "designed.json");
    std::printf("designed: %g deg/s, %.3f s windows; predicted %.2f s (static %.2f, ramps %.2f, settles %.2f, averaging %.2f, prompts %d)\n",
                d.design->rate_dps, d.design->window_s, d.design->predicted.total_s(), d.design->predicted.static_s,
                d.design->predicted.ramps_s, d.design->predicted.settles_s, d.design->predicted.averaging_s,
                d.design->predicted.prompts);
    Figures fd, fdef;
    for (int s = 1; s <= seeds; ++s) {
        runOnce(designed, st, std::uint64_t(s), units, fd);
        runOnce(def, st, std::uint64_t(s), units, fdef);
    }
    print("default", fdef);
    print("designed", fd);
    const double md = median(fd.table_s), mdef = median(fdef.table_s);
    std::printf("designed vs default median table time: %.3f (%.1f %% shorter); designed median vs prediction: %.4f (worst %.4f)\n",
                md / mdef, 100 * (1 - md / mdef), md / d.design->predicted.total_s(),
                *std::max_element(fd.table_s.begin(), fd.table_s.end()) / d.design->predicted.total_s());
    return 0;
}
