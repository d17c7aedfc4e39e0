// Robust averaging-time sizing (core/averaging_sizing.h): across 20 seeds of
// the same simulated noise the sized time is stable and never below what the
// accuracy goal needs at the truth's angle random walk; the white-noise bound
// covers the truth at least as often as its stated confidence; the model
// solves its own equation; a floor above the limit is refused.
#include "imualign/core/allan.h"
#include "imualign/core/averaging_sizing.h"
#include "imualign/core/planner.h"
#include "imualign/core/profile.h"
#include "imualign/core/run_analysis.h"
#include "imualign/core/sim_physics.h"

#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace imualign;

namespace {

// A static capture of one simulated unit: s seconds at rest at 25 degC.
std::vector<ImuSample> staticCapture(const ImuTruth &truth, double s)
{
    ImuModel imu(truth);
    const auto n = std::size_t(s * truth.sample_rate_hz);
    std::vector<ImuSample> out(n);
    for (std::size_t k = 0; k < n; ++k) {
        imu.next(Eigen::Vector3d::Zero(), truth.reference_temperature_c);
        out[k].device_sequence = k;
        out[k].device_time_s = double(k) / truth.sample_rate_hz;
        out[k].host_time_ns = std::int64_t(out[k].device_time_s * 1e9);
        out[k].gyro_dps = imu.lastOutputDps();
    }
    return out;
}

// The former rule (one point of each curve: the log-log crossing of the limit),
// the longest over every unit's gyros.
double onePointNeedS(const std::vector<StaticNoise> &units, double rate, const AveragingSpec &a)
{
    double need = 0;
    for (const StaticNoise &u : units)
        for (const DevCurve &c : u.curves) {
            const AveragingPlan p = planFromAdevCurve(toAdevPoints(c), rate, a.accuracy_deg, a.noise_ratio);
            need = std::max(need, p.averaging_time_s.value_or(0));
        }
    return need;
}

double spread(const std::vector<double> &v)
{
    return *std::max_element(v.begin(), v.end()) / *std::min_element(v.begin(), v.end());
}

}  // namespace

class TstAveragingSizing : public QObject {
    Q_OBJECT
private slots:
    void twentySeeds_sizedTimeStableAndNeverBelowTruthNeed()
    {
        const Profile profile = loadProfile(std::string(IMUALIGN_PROFILE_DIR) + "/default.json");
        const std::vector<PlannedWindow> plan = expandProfile(profile);
        const AveragingSpec &a = profile.averaging;
        QVERIFY(a.mode == AveragingSpec::Mode::Auto);
        std::vector<std::vector<double>> robust, old;  // per rate, per seed
        int covered = 0, gyros = 0;
        double n_ratio_sum = 0;
        double truth_arw = 0;
        for (std::uint64_t seed = 1; seed <= 20; ++seed) {
            std::vector<StaticNoise> units;
            for (int k = 0; k < 4; ++k) {
                SimUnitSpec spec;
                spec.farm_seed = 500 + seed;
                spec.unit = k;
                const ImuTruth truth = simulatedUnitTruth(spec);
                truth_arw = truth.noise.arw_deg_per_rt_h;
                units.push_back(characteriseStatic(staticCapture(truth, profile.static_capture_s)));
                const double n_true = units::arwDegPerRtHourToDpsPerRtHz(truth_arw);
                for (int g = 0; g < 3; ++g) {
                    const auto m = fitSizingModel(units.back().curves[std::size_t(g)], *units.back().terms[std::size_t(g)].fit, 0.84);
                    QVERIFY(m.has_value());
                    QVERIFY(m->n_edf > 100);  // 20 s at 2460 Hz: thousands of dof
                    covered += m->n_upper_dps_per_rt_hz >= n_true ? 1 : 0;
                    n_ratio_sum += m->n_dps_per_rt_hz / n_true;
                    ++gyros;
                }
            }
            std::vector<const StaticNoise *> ptrs;
            for (const StaticNoise &u : units)
                ptrs.push_back(&u);
            const AveragingDecision d = decideAveraging(profile, plan, ptrs);
            QCOMPARE(d.need_s.size(), d.rates_dps.size());
            robust.resize(d.rates_dps.size());
            old.resize(d.rates_dps.size());
            for (std::size_t r = 0; r < d.rates_dps.size(); ++r) {
                for (const std::string &f : d.unit_failure)
                    QVERIFY2(f.empty(), f.c_str());
                QVERIFY2(d.basis[r].find("upper bound") != std::string::npos, d.basis[r].c_str());  // the inputs are recorded
                robust[r].push_back(d.need_s[r]);
                old[r].push_back(onePointNeedS(units, d.rates_dps[r], a));
                // What the goal needs at the truth's white noise alone (the
                // simulated bias instability only adds to it).
                const double truth_need = averagingTimeFromArwS(truth_arw, noiseLimitDps(d.rates_dps[r], a.accuracy_deg, a.noise_ratio));
                QVERIFY2(d.need_s[r] >= truth_need,
                         qPrintable(QStringLiteral("seed %1 rate %2: sized %3 s below the truth's %4 s").arg(seed).arg(d.rates_dps[r]).arg(d.need_s[r]).arg(truth_need)));
            }
        }
        const double coverage = double(covered) / gyros;
        qInfo("white-noise bound (84 %% stated) covers the truth for %d of %d gyros (%.3f); mean N / N_true %.4f", covered,
              gyros, coverage, n_ratio_sum / gyros);
        QVERIFY2(coverage >= 0.80, "the 84 % bound covers the truth too rarely: its dof are overstated");
        QVERIFY(std::abs(n_ratio_sum / gyros - 1) < 0.01);
        for (std::size_t r = 0; r < robust.size(); ++r) {
            qInfo("rate %zu: robust need %.4f .. %.4f s (max/min %.4f); one-point rule %.4f .. %.4f s (max/min %.4f)", r,
                  *std::min_element(robust[r].begin(), robust[r].end()), *std::max_element(robust[r].begin(), robust[r].end()),
                  spread(robust[r]), *std::min_element(old[r].begin(), old[r].end()),
                  *std::max_element(old[r].begin(), old[r].end()), spread(old[r]));
            QVERIFY2(spread(robust[r]) <= 1.05, "the sized time swings with the seed");
            QVERIFY(spread(robust[r]) < spread(old[r]));
        }
    }

    void pureWhiteModel_solvesItsEquation()
    {
        SizingModel m;
        m.n_dps_per_rt_hz = m.n_upper_dps_per_rt_hz = 0.005;
        const SizingResult r = sizeFromModel(m, 0.0063);
        QVERIFY(r.time_s.has_value());
        QCOMPARE(*r.time_s, std::pow(0.005 / 0.0063, 2));  // (N / limit)^2, the white-noise rule
        m.b_dps = 0.002;  // a flicker floor of 0.664 B = 0.00133 deg/s
        const SizingResult rb = sizeFromModel(m, 0.0063);
        QVERIFY(*rb.time_s > *r.time_s);
        QVERIFY(std::abs(std::sqrt(sizingVariance(m, *rb.time_s)) - 0.0063) < 1e-9);
    }

    void floorAboveLimit_noTime()
    {
        SizingModel m;
        m.n_dps_per_rt_hz = m.n_upper_dps_per_rt_hz = 0.005;
        m.b_dps = 0.01;  // floor 0.0066 deg/s
        const SizingResult r = sizeFromModel(m, 0.005);
        QVERIFY(!r.time_s.has_value());
        QVERIFY(r.floor_dps > 0.005);
    }
};

QTEST_APPLESS_MAIN(TstAveragingSizing)
#include "tst_averaging_sizing.moc"
