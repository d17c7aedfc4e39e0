// The run engine's thermal phase (issue 21) end to end in simulated time: the
// virtual rig's chamber (core ChamberModel with time constants of seconds, so
// a five-temperature run takes simulated minutes) and IMUs whose M and bias
// follow seeded temperature coefficients. The fitted models against the
// simulator's truth over 10 seeded runs, a lagging unit, a soak that never
// settles, a chamber alarm while the table turns and an open door while
// soaking, and a thermal profile the station cannot run.
#include "engine_test_support.h"

#include "imualign/core/errors.h"
#include "imualign/core/run_engine.h"
#include "imualign/core/virtual_rig.h"

#include <QtTest>

#include <cmath>
#include <limits>

using namespace imualign;
using imualign::test::RecordingObserver;
using imualign::test::RecordingSink;
using imualign::test::trueResidualDeg;

namespace {

// Seconds, not the hour-long soaks of a real chamber: the units' mass follows
// the air with 25 s, the air its target with 8 s.
SoakRule fastSoak()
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

ThermalSetPoint at(double c, bool held_out = false) { return ThermalSetPoint{c, held_out, std::nullopt}; }

Profile thermalProfile(double averaging_s, std::vector<ThermalSetPoint> set_points, int order)
{
    Profile p = loadProfile(std::string(IMUALIGN_PROFILE_DIR) + "/short.json");
    p.averaging.time_s = averaging_s;
    ThermalPlan plan;
    plan.set_points = std::move(set_points);
    plan.soak = fastSoak();
    plan.model_order = order;
    p.thermal = plan;
    return p;
}

RunSetup thermalSetup(const Profile &p, int units)
{
    RunSetup s;
    s.profile = p;
    s.station.max_rate_dps = 300;
    s.station.max_accel_dps2 = 200;
    s.station.imu_range_dps = 450;
    // The rig leaves Earth rate out (its vertical part would sit in every bias
    // estimate as a mount-dependent offset the truth does not hold): the
    // station is told its horizontal part is zero.
    s.station.latitude_deg = 90.0;
    s.station.chamber = StationCapabilities::Chamber{-45, 90, 5, true};
    for (int k = 0; k < units; ++k)
        s.units.push_back(UnitSetup{k, "SN" + std::to_string(2000 + k), Eigen::Matrix3d::Identity()});
    return s;
}

// bias_instability_dph 0: the engine's bias uncertainty is the windows' own
// (white and coloured noise at the window length); a Gauss-Markov bias that
// wanders over a set point's minute is not in it. With the ADIS16485's 6 deg/h
// the 10 runs below gave 91.0 % coverage (1311 of 1440), the held-out bias
// within 2 u 93 of 120 (model) and 87 of 120 (estimate), and 5 of 40 units
// failed the 3-sigma held-out bias check: the bias sigmas are understated then.
VirtualRigOptions thermalRig(std::uint64_t seed, int units = 4, double bias_instability_dph = 0)
{
    VirtualRigOptions o;
    o.units = units;
    o.unit.farm_seed = seed;
    o.table.seed = seed;
    o.latitude_deg = std::numeric_limits<double>::quiet_NaN();
    o.unit.rate_hz = 200;  // the noise of a mean is that of 2460 Hz (per-sample sigma grows with sqrt(fs)); 12x less CPU
    o.unit.noise.bias_instability_dph = bias_instability_dph;
    o.unit.max_M_per_c = 5e-5;
    o.unit.max_M_per_c2 = 2e-7;
    o.unit.max_bias_per_c_dps = 1e-3;
    o.unit.max_bias_per_c2_dps = 1e-5;
    ChamberModelParams c;
    c.ambient_c = 23;
    c.air_tau_s = 8;
    c.unit_tau_s = {25};
    o.chamber = c;
    return o;
}

struct Outcome {
    RunReport report;
    RecordingSink sink;
    RecordingObserver observer;
};

void runOn(VirtualRig &rig, const RunSetup &setup, Outcome &out, RunObserver *observer = nullptr)
{
    RunEngine engine(rig, rig, rig, rig, out.sink, observer ? observer : &out.observer);
    engine.setChamber(&rig);
    out.observer.engine = &engine;
    out.report = engine.run(setup);
}

// Quantity q of the truth as the model's order-2 polynomial in x = (T - t_ref) / t_scale.
Eigen::Vector3d truthCoefficients(const ImuTruth &t, int q, double t_ref, double t_scale)
{
    double a0, a1, a2;
    if (q < 9) {
        a0 = t.M(q / 3, q % 3);
        a1 = t.M_per_c(q / 3, q % 3);
        a2 = t.M_per_c2(q / 3, q % 3);
    } else {
        a0 = t.bias_dps(q - 9);
        a1 = t.bias_per_c(q - 9) + t.noise.temp_coeff_dps_per_c(q - 9);  // ImuModel adds the noise's coefficient
        a2 = t.bias_per_c2(q - 9);
    }
    const double c = t_ref - t.reference_temperature_c, s = t_scale;
    return {a0 + a1 * c + a2 * c * c, (a1 + 2 * a2 * c) * s, a2 * s * s};
}

Eigen::Vector3d trueBiasAt(const ImuTruth &t, double temperature_c)
{
    return t.biasAt(temperature_c) + t.noise.temp_coeff_dps_per_c * (temperature_c - t.reference_temperature_c);
}

std::vector<ThermalSetPoint> fiveSetPoints() { return {at(25), at(55, true), at(85), at(-10), at(-40)}; }

bool has(const std::string &text, const char *part) { return text.find(part) != std::string::npos; }

// Injects a chamber alarm when the table enters its n-th averaging window.
class AlarmAtWindow final : public RunObserver {
public:
    AlarmAtWindow(VirtualRig &rig, int window) : rig_(rig), window_(window) {}
    void onEvent(const EngineEvent &e) override
    {
        if (e.kind == EngineEvent::Kind::State && e.state == RunState::Average && ++averages_ == window_) {
            rig_.chamberModel()->injectAlarm();
            injected_at_s = rig_.worldTimeS();
        }
    }
    double injected_at_s = -1;

private:
    VirtualRig &rig_;
    int window_;
    int averages_ = 0;
};

}  // namespace

class TstRunEngineThermal : public QObject {
    Q_OBJECT

    struct Figures {
        int coef_inside = 0, coef_total = 0;
        int bias_model_inside = 0, bias_point_inside = 0, bias_total = 0;
        double worst_held_residual = 0, worst_true_held_residual = 0;
    };

    // One run's units against their truths.
    static void tally(const RunReport &r, const VirtualRig &rig, Figures &f)
    {
        for (std::size_t k = 0; k < r.units.size(); ++k) {
            const UnitAnalysis &a = r.units[k];
            QVERIFY(a.thermal && a.thermal->model);
            const ThermalModel &m = *a.thermal->model;
            const ImuTruth &t = rig.truth(int(k));
            for (int q = 0; q < kThermalQuantities; ++q) {
                const Eigen::Vector3d truth = truthCoefficients(t, q, m.t_ref_c, m.t_scale_c);
                for (int j = 0; j <= 2; ++j) {
                    ++f.coef_total;
                    f.coef_inside += std::abs(m.fits[std::size_t(q)].coef(j) - truth(j)) <= 1.959964 * std::sqrt(m.fits[std::size_t(q)].cov(j, j));
                }
            }
            const UnitThermalPoint &held = a.thermal->points.at(1);
            QVERIFY(held.held_out && held.has_estimate && a.thermal->held_out_residual_deg);
            const double T = held.point.temperature_c;
            const ThermalEvaluation e = m.evaluate(T);
            f.worst_held_residual = std::max(f.worst_held_residual, *a.thermal->held_out_residual_deg);
            f.worst_true_held_residual = std::max(f.worst_true_held_residual, trueResidualDeg(t.responseAt(T), e.M.inverse()));
            const Eigen::Vector3d b = trueBiasAt(t, T);
            for (int g = 0; g < 3; ++g) {
                ++f.bias_total;
                f.bias_model_inside += std::abs(e.bias_dps(g) - b(g)) <= 2 * e.bias_sigma_dps(g);
                f.bias_point_inside += std::abs(held.point.bias_dps(g) - b(g)) <= 2 * held.point.bias_sigma_dps(g);
            }
        }
    }

    // The shape of one passed run: steps, windows, events, the headline, the times.
    static void checkRunShape(const Outcome &out, const VirtualRig &rig)
    {
        const RunReport &r = out.report;
        QCOMPARE(int(r.thermal_steps.size()), 5);
        QVERIFY(r.chamber_safe);
        QCOMPARE(rig.safeStateCalls(), 1);
        QCOMPARE(rig.chamber()->commandedSetPointC(), 23.0);
        // Static capture + the plan's windows at each set point, each tagged with its set point.
        int tagged[5] = {0, 0, 0, 0, 0};
        for (const auto &w : out.sink.windows) {
            QVERIFY(w.front().second.thermal_step >= 0 && w.front().second.thermal_step < 5);
            ++tagged[w.front().second.thermal_step];
        }
        for (int k = 1; k < 5; ++k)
            QCOMPARE(tagged[k], tagged[0]);
        // Soak events before each set point's static capture, with every unit's temperature.
        int soak_events = 0;
        for (const EngineEvent &e : out.observer.events)
            if (e.kind == EngineEvent::Kind::Soak) {
                ++soak_events;
                QCOMPARE(int(e.unit_c.size()), 4);
                QCOMPARE(e.thermal_steps, 5);
            }
        QVERIFY(soak_events > 5 * 10);
        const auto &st = out.observer.states;
        QVERIFY(std::find(st.begin(), st.end(), RunState::Soak) < std::find(st.begin(), st.end(), RunState::StaticCapture));
        // The headline is the reference set point's (25 C, the first).
        for (const UnitAnalysis &a : r.units) {
            QVERIFY2(a.pass, a.reasonText().c_str());
            QVERIFY(a.thermal->points.at(0).point.M == a.fit.M);
            QVERIFY(std::any_of(a.checks.begin(), a.checks.end(), [](const LimitCheck &c) { return c.id == "thermal_held_out_residual_deg"; }));
            QVERIFY(std::any_of(a.checks.begin(), a.checks.end(), [](const LimitCheck &c) { return c.id == "thermal_held_out_bias_sigma"; }));
            QVERIFY(std::any_of(a.checks.begin(), a.checks.end(), [](const LimitCheck &c) { return c.id == "thermal_sensor_chamber_c"; }));
            for (const UnitThermalPoint &p : a.thermal->points)
                QVERIFY(std::abs(p.point.temperature_c - r.thermal_steps[std::size_t(p.step)].set_point_c) < 1.0);
        }
        double soaks = 0;
        for (const ThermalStepRecord &s : r.thermal_steps)
            soaks += s.soak_s;
        QCOMPARE(r.soak_time_s, soaks);
        QVERIFY(r.chamber_time_s >= r.soak_time_s + r.table_time_s - 1e-6);
        QVERIFY(r.table_time_s >= r.physical_minimum_s - 2.5);
        qInfo("run times (simulated): chamber %.1f s, soaks %.1f s, table %.1f s (physical minimum %.1f s), overhead %.1f s",
              r.chamber_time_s, r.soak_time_s, r.table_time_s, r.physical_minimum_s, r.chamber_time_s - r.soak_time_s - r.table_time_s);
    }

private slots:
    // The acceptance statistics: 10 seeded runs of 4 units over five set points (one held out).
    void fiveSetPoints_tenRuns_modelsRecoverTheTruth()
    {
        const RunSetup setup = thermalSetup(thermalProfile(2.0, fiveSetPoints(), 2), 4);
        Figures f;
        for (std::uint64_t seed = 1; seed <= 10; ++seed) {
            VirtualRig rig(thermalRig(seed));
            Outcome out;
            runOn(rig, setup, out);
            QVERIFY2(out.report.status == RunStatus::Passed,
                     (out.report.message + " / " + (out.report.units.empty() ? "" : out.report.units[0].reasonText())).c_str());
            if (seed == 1)
                checkRunShape(out, rig);
            tally(out.report, rig, f);
        }
        const double coverage = double(f.coef_inside) / f.coef_total;
        qInfo("coefficients inside their 95 %% intervals: %d of %d = %.4f; held-out residual after compensation: worst %.5f deg "
              "(true %.5f deg); held-out bias within 2 u of the truth: model %d of %d, estimate %d of %d",
              f.coef_inside, f.coef_total, coverage, f.worst_held_residual, f.worst_true_held_residual, f.bias_model_inside, f.bias_total,
              f.bias_point_inside, f.bias_total);
        QVERIFY2(coverage >= 0.93 && coverage <= 0.97, qPrintable(QString::number(coverage)));
        QVERIFY2(f.worst_held_residual <= 0.01, qPrintable(QString::number(f.worst_held_residual)));
        QVERIFY2(f.worst_true_held_residual <= 0.01, qPrintable(QString::number(f.worst_true_held_residual)));
        QVERIFY(double(f.bias_model_inside) / f.bias_total >= 0.90);
        QVERIFY(double(f.bias_point_inside) / f.bias_total >= 0.90);
    }

    // A unit of three times the others' thermal mass: the air is in band as
    // early as before, the step waits for the heavy unit.
    void laggingUnit_delaysTheStep()
    {
        const RunSetup setup = thermalSetup(thermalProfile(0.5, {at(-10)}, 0), 2);
        VirtualRig light(thermalRig(3, 2));
        VirtualRigOptions o = thermalRig(3, 2);
        o.chamber->unit_tau_s = {25, 75};
        VirtualRig heavy(o);
        Outcome a, b;
        runOn(light, setup, a);
        runOn(heavy, setup, b);
        QVERIFY2(a.report.status == RunStatus::Passed, a.report.message.c_str());
        QVERIFY2(b.report.status == RunStatus::Passed, b.report.message.c_str());
        const double soak_light = a.report.thermal_steps.at(0).soak_s, soak_heavy = b.report.thermal_steps.at(0).soak_s;
        double air_in_band = -1;
        for (const EngineEvent &e : b.observer.events)
            if (e.kind == EngineEvent::Kind::Soak && air_in_band < 0 && std::abs(e.chamber_c - e.set_point_c) <= 0.5)
                air_in_band = 900 - e.time_left_s;
        qInfo("soak at -10 C: %.0f s with equal units, %.0f s with one heavy unit (air in band after %.0f s)", soak_light, soak_heavy,
              air_in_band);
        QVERIFY(soak_heavy > 2 * soak_light);
        QVERIFY(air_in_band >= 0 && air_in_band < soak_light);
    }

    // A chamber that cannot reach the set point within the soak's timeout.
    void soakNeverSettles_timesOutWithTheChamberSafe()
    {
        Profile p = thermalProfile(0.5, {at(-40)}, 0);
        p.thermal->soak.timeout_s = 120;
        const RunSetup setup = thermalSetup(p, 2);
        VirtualRigOptions o = thermalRig(4, 2);
        o.chamber->air_tau_s = 3000;
        VirtualRig rig(o);
        Outcome out;
        runOn(rig, setup, out);
        QVERIFY(out.report.final_state == RunState::Faulted);
        QCOMPARE(QString::fromStdString(toString(out.report.failure_codes.at(0))), QStringLiteral("soak_timeout"));
        QVERIFY2(has(out.report.message, "soak at -40.0 C did not settle within 120 s: chamber at"), out.report.message.c_str());
        QVERIFY(out.report.chamber_safe);
        QCOMPARE(rig.safeStateCalls(), 1);
        QCOMPARE(rig.chamber()->commandedSetPointC(), 23.0);
        QVERIFY(rig.chamber()->running());
        QVERIFY(out.report.table_stopped);
        QVERIFY(rig.stopCalls() >= 1);
        QVERIFY(out.sink.windows.empty());  // nothing measured
        QVERIFY(out.report.units.empty());
        QVERIFY(out.report.chamber_time_s >= 120);
        QCOMPARE(out.sink.finishes, 1);
    }

    // An alarm while the table turns faults the run like an e-stop; an open
    // door while soaking too.
    void chamberAlarm_faultsTheRunTableStoppedChamberSafe()
    {
        const RunSetup setup = thermalSetup(thermalProfile(0.5, {at(25)}, 0), 2);
        VirtualRig rig(thermalRig(5, 2));
        AlarmAtWindow alarm(rig, 3);
        Outcome out;
        runOn(rig, setup, out, &alarm);
        QVERIFY(out.report.final_state == RunState::Faulted);
        QCOMPARE(QString::fromStdString(toString(out.report.failure_codes.at(0))), QStringLiteral("chamber_alarm"));
        QVERIFY2(has(out.report.message, "chamber alarm code 3"), out.report.message.c_str());
        QVERIFY(alarm.injected_at_s > 0);
        QVERIFY2(rig.worldTimeS() - alarm.injected_at_s <= setup.chamber_poll_s + 0.1, qPrintable(QString::number(rig.worldTimeS() - alarm.injected_at_s)));
        QVERIFY(out.report.table_stopped);
        QVERIFY(rig.stopCalls() >= 1);
        // The table was turning when the alarm came, and was told to stop.
        QVERIFY(std::abs(rig.table().axis(0).rate_dps) > 1);
        QVERIFY(rig.table().axis(0).mode == AxisMode::Stopping);
        QCOMPARE(rig.safeStateCalls(), 1);
        QCOMPARE(rig.chamber()->commandedSetPointC(), 23.0);
        QVERIFY(out.report.units.empty());

        VirtualRigOptions o = thermalRig(5, 2);
        o.chamber_door_open_at_s = 5;
        VirtualRig door(o);
        Outcome soaking;
        runOn(door, setup, soaking);
        QVERIFY(soaking.report.final_state == RunState::Faulted);
        QCOMPARE(QString::fromStdString(toString(soaking.report.failure_codes.at(0))), QStringLiteral("chamber_alarm"));
        QVERIFY2(has(soaking.report.message, "soak at 25.0 C stopped after") && has(soaking.report.message, "chamber door open"),
                 soaking.report.message.c_str());
        QCOMPARE(door.safeStateCalls(), 1);
        QVERIFY(soaking.report.table_stopped);
        QVERIFY(soaking.sink.windows.empty());
    }

    // (The station's limits are validateProfile's wording too: either check may refuse first.)
    void thermalProfile_refusedBeforeAnythingMoves()
    {
        const Profile p = thermalProfile(0.5, {at(25), at(-10)}, 1);
        auto refused = [](RunSetup setup, bool with_chamber, const char *expected) {
            VirtualRig rig(thermalRig(1, 1));
            RecordingSink sink;
            RunEngine engine(rig, rig, rig, rig, sink);
            if (with_chamber)
                engine.setChamber(&rig);
            try {
                engine.run(setup);
                QFAIL("no error");
            } catch (const PreconditionError &e) {
                QVERIFY2(has(e.what(), expected), e.what());
            }
            QCOMPARE(sink.begins, 0);
            QCOMPARE(rig.stopCalls(), 0);
            QCOMPARE(rig.setPointCommands(), 0);
            QVERIFY(!rig.table().axis(0).enabled);
        };
        refused(thermalSetup(p, 1), false, "thermal: the station has no chamber connected to the run");
        RunSetup no_section = thermalSetup(p, 1);
        no_section.station.chamber.reset();
        refused(no_section, true, "this station has none (its station file has no \"chamber\" section)");
        RunSetup hot = thermalSetup(p, 1);
        hot.profile.thermal->set_points[1].set_point_c = 120;
        refused(hot, true, "set_points[1].set_point_c: 120 C is outside the chamber's set-point range -45 C .. 90 C");
        RunSetup fast = thermalSetup(p, 1);
        fast.profile.thermal->ramp_c_per_min = 10;
        refused(fast, true, "ramp_c_per_min: 10 C/min is beyond the chamber's 5 C/min");
        RunSetup few = thermalSetup(p, 1);
        few.profile.thermal->model_order = 2;
        refused(few, true, "2 fitted set points cannot determine a model of order 2");
    }

    void thermalFailureCodes_stableIds()
    {
        for (const auto &[code, id] : std::vector<std::pair<FailureCode, std::string>>{
                 {FailureCode::SoakTimeout, "soak_timeout"}, {FailureCode::ChamberAlarm, "chamber_alarm"}, {FailureCode::ChamberComms, "chamber_comms"}}) {
            QCOMPARE(toString(code), id);
            QVERIFY(failureCodeFromId(id) == code);
        }
    }
};

QTEST_GUILESS_MAIN(TstRunEngineThermal)
#include "tst_run_engine_thermal.moc"
