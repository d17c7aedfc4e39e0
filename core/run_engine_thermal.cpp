// The run engine's thermal phase (issue 21, docs/chamber.md "The thermal
// phase"): for each set point of the profile's thermal plan the chamber is
// commanded and the units soak (ThermalSoak fed by the chamber and the units'
// own sensors, the table at rest), then the profile's rate steps run as on a
// run without a chamber and the set point is analysed; at the end each unit's
// M(T) and bias(T) are fitted across the set points, checked at the held-out
// one, and the reference set point's answer becomes the unit's headline.
// Every way out sends the chamber to its safe state (chamberSafe, after the
// table's stop).
#include "run_engine_private.h"

#include "imualign/core/errors.h"
#include "imualign/core/numbering.h"
#include "imualign/core/thermal_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace imualign {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string celsius(double c) { return formatFixed(c, 1) + " C"; }

// (The wording is core/profile's validateProfile's, which checks the same against the station.)
void checkRamp(const ThermalPlan &plan, const StationCapabilities::Chamber &c, std::vector<std::string> &problems)
{
    const double ramp = plan.ramp_c_per_min;
    if (!(ramp >= 0))
        problems.push_back("ramp_c_per_min: " + formatNumber(ramp) + " C/min must be >= 0");
    else if (ramp > 0 && c.max_ramp_c_per_min <= 0)
        problems.push_back("ramp_c_per_min: " + formatNumber(ramp) + " C/min: this station's chamber takes no ramp rate (0: step)");
    else if (ramp > c.max_ramp_c_per_min)
        problems.push_back("ramp_c_per_min: " + formatNumber(ramp) + " C/min is beyond the chamber's " + formatNumber(c.max_ramp_c_per_min) + " C/min");
}

void checkSetPoints(const ThermalPlan &plan, const StationCapabilities &station, std::vector<std::string> &problems)
{
    int held_out = 0;
    for (std::size_t k = 0; k < plan.set_points.size(); ++k) {
        const ThermalSetPoint &sp = plan.set_points[k];
        const std::string where = "set_points[" + std::to_string(k) + "]";
        held_out += sp.held_out ? 1 : 0;
        auto c = [](double v) { return formatNumber(v) + " C"; };
        if (station.chamber && !(sp.set_point_c >= station.chamber->min_set_point_c && sp.set_point_c <= station.chamber->max_set_point_c))
            problems.push_back(where + ".set_point_c: " + c(sp.set_point_c) + " is outside the chamber's set-point range " +
                               c(station.chamber->min_set_point_c) + " .. " + c(station.chamber->max_set_point_c));
        try {
            validateSoakRule(sp.soak.value_or(plan.soak));
        } catch (const std::exception &e) {
            problems.push_back(where + ": " + e.what());
        }
    }
    if (held_out > 1)
        problems.push_back(std::to_string(held_out) + " held-out set points (at most one)");
    const int fitted = int(plan.set_points.size()) - held_out;
    if (plan.model_order < 0 || plan.model_order > kMaxThermalOrder)
        problems.push_back("model_order " + std::to_string(plan.model_order) + " must be 0..3");
    else if (fitted < plan.model_order + 1)
        problems.push_back(std::to_string(fitted) + " fitted set points cannot determine a model of order " +
                           std::to_string(plan.model_order) + " (at least " + std::to_string(plan.model_order + 1) + ")");
    const int ref = plan.reference_index;
    if (ref < -1 || ref >= int(plan.set_points.size()))
        problems.push_back("reference_index " + std::to_string(ref) + " names no set point");
    else if (ref >= 0 && plan.set_points[std::size_t(ref)].held_out)
        problems.push_back("reference_index " + std::to_string(ref) + " names the held-out set point");
}

}  // namespace

void validateThermalRun(const RunSetup &setup, bool has_chamber)
{
    if (!setup.profile.thermal)
        return;
    const ThermalPlan &plan = *setup.profile.thermal;
    std::vector<std::string> problems;
    if (!has_chamber)
        problems.push_back("the station has no chamber connected to the run (RunEngine::setChamber)");
    if (!setup.station.chamber)
        problems.push_back("a thermal profile needs a temperature chamber, and this station has none (its station file has no \"chamber\" section)");
    if (plan.set_points.empty())
        problems.push_back("no set points");
    checkSetPoints(plan, setup.station, problems);
    if (setup.station.chamber)
        checkRamp(plan, *setup.station.chamber, problems);
    if (problems.empty())
        return;
    std::string all;
    for (const std::string &p : problems)
        all += (all.empty() ? "" : "; ") + p;
    throw PreconditionError("profile '" + setup.profile.name + "': thermal: " + all);
}

// Resets the thermal run's working state (prepare(), after validateThermalRun).
void RunEngine::prepareThermal()
{
    thermal_ = setup_->profile.thermal.has_value();
    chamber_watch_ = false;
    thermal_step_ = -1;
    chamber_read_ns_ = chamber_t0_ns_ = 0;
    chamber_sum_c_ = 0;
    chamber_reads_ = 0;
    thermal_table_s_ = thermal_minimum_s_ = 0;
    thermal_done_ = false;
    const std::size_t n = setup_->units.size(), steps = thermal_ ? setup_->profile.thermal->set_points.size() : 0;
    last_unit_c_.assign(n, kNaN);
    last_chamber_.reset();
    flagged_.assign(steps, std::vector<bool>(n, false));
    point_analysis_.assign(steps, {});
    point_data_.assign(steps, {});
    point_noise_.assign(steps, std::vector<std::optional<StaticNoise>>(n));
    thermal_ref_ = thermal_ ? thermalReferenceIndex(*setup_->profile.thermal) : 0;
}

// Every set point in order: soak, then the profile's rate steps, then its analysis.
void RunEngine::runThermal()
{
    const ThermalPlan &plan = *setup_->profile.thermal;
    for (std::size_t u = 0; u < report_.data.size(); ++u)
        baseline_[u] = imus_.health(int(u));  // the frame counters and overflows count from the first soak
    chamber_t0_ns_ = clock_.nowNs();
    for (std::size_t k = 0; k < plan.set_points.size(); ++k) {
        ThermalStepRecord rec;
        rec.index = int(k);
        rec.set_point_c = plan.set_points[k].set_point_c;
        rec.held_out = plan.set_points[k].held_out;
        soak(k, rec);
        measureSetPoint(k, rec);
        rec.chamber_mean_c = chamber_reads_ ? chamber_sum_c_ / chamber_reads_ : kNaN;
        for (std::size_t u = 0; u < report_.data.size(); ++u)
            if (flagged_[k][u])
                rec.soak_flagged_slots.push_back(report_.data[u].slot);
        report_.thermal_steps.push_back(rec);
        record([&] {
            sink_.event("thermal_step", "set point " + celsius(rec.set_point_c) + ": soak " + formatFixed(rec.soak_s, 0) +
                                            " s, measured " + formatFixed(rec.measure_s, 1) + " s");
            sink_.thermalStepDone(rec);
        });
        analyzeSetPoint(k);
    }
    report_.table_time_s = thermal_table_s_;
    report_.physical_minimum_s = thermal_minimum_s_;
    report_.chamber_time_s = double(clock_.nowNs() - chamber_t0_ns_) * 1e-9;
    thermal_done_ = true;
}

// The chamber to set point k; waits with the table at rest (read every poll,
// its heartbeat kept by the adapter) until the soak rule settles, draining
// the units' samples. A timeout or a chamber problem faults the run.
void RunEngine::soak(std::size_t k, ThermalStepRecord &rec)
{
    enter(RunState::Soak);
    const ThermalPlan &plan = *setup_->profile.thermal;
    const SoakRule rule = plan.set_points[k].soak.value_or(plan.soak);
    if (PortStatus s = chamber_->commandSetPoint(rec.set_point_c, plan.ramp_c_per_min); !s)
        throw Fault{FailureCode::ChamberComms, "chamber: " + s.error};
    if (PortStatus s = chamber_->setRunning(true); !s)
        throw Fault{FailureCode::ChamberComms, "chamber: " + s.error};
    chamber_watch_ = true;
    const std::string what = "chamber to " + celsius(rec.set_point_c) + " (set point " + std::to_string(k + 1) + " of " +
                             std::to_string(plan.set_points.size()) + "); soaking";
    notify(EngineEvent::Kind::Info, what);
    record([&] { sink_.event("soak", what); });
    command(0, setup_->profile.accel_dps2);  // at rest while soaking
    const std::int64_t t0 = clock_.nowNs();
    // At least 10 readings per rate window (a simulated chamber's rules shrink with its time scale).
    const auto poll_ns = std::int64_t(std::min(setup_->soak_poll_s, rule.rate_window_s / 10) * 1e9);
    std::vector<std::size_t> live;
    std::optional<ThermalSoak> soak;
    for (;;) {
        checkAbort();
        const std::int64_t now = clock_.nowNs();
        if (!soak || live.size() != aliveUnits()) {
            // Over the units alive (one that failed meanwhile leaves the rule, which starts again).
            live.clear();
            for (std::size_t u = 0; u < report_.data.size(); ++u)
                if (report_.data[u].failure.empty())
                    live.push_back(u);
            SoakRule r = rule;
            r.timeout_s = std::max(rule.timeout_s - double(now - t0) * 1e-9, rule.stable_for_s + setup_->soak_poll_s);
            soak.emplace(r, rec.set_point_c, int(live.size()));
        }
        SoakSample sample;
        sample.t_s = double(now - t0) * 1e-9;
        sample.chamber = readChamber();
        for (std::size_t u : live) {
            sample.unit_c.push_back(last_unit_c_[u]);
            last_unit_c_[u] = kNaN;  // a unit without a reading by the next poll gives none
        }
        readTable();  // a table alarm while soaking faults the run as anywhere
        const SoakState st = soak->update(sample);
        reportSoak(k, *soak, rule.timeout_s);
        if (st == SoakState::Settled) {
            rec.chamber_c = sample.chamber.process_c;
            for (int i : soak->flaggedUnits())
                flagged_[k][live[std::size_t(i)]] = true;
            break;
        }
        if (st == SoakState::TimedOut)
            throw Fault{FailureCode::SoakTimeout, "chamber: " + soak->fault()};
        if (st == SoakState::Fault)
            throw Fault{FailureCode::ChamberAlarm, "chamber: " + soak->fault()};
        clock_.sleepUntilNs(now + poll_ns);
        pump();
    }
    rec.soak_s = double(clock_.nowNs() - t0) * 1e-9;
    report_.soak_time_s += rec.soak_s;
    notify(EngineEvent::Kind::Info, "soak at " + celsius(rec.set_point_c) + " settled after " + formatFixed(rec.soak_s, 0) + " s");
}

// The profile's rate steps at set point k (static capture and averaging sized anew).
void RunEngine::measureSetPoint(std::size_t k, ThermalStepRecord &rec)
{
    thermal_step_ = int(k);
    table_t0_ns_ = 0;  // set by the static capture
    chamber_sum_c_ = 0;
    chamber_reads_ = 0;
    for (UnitRunData &d : report_.data) {
        d.averaging_failure.clear();  // this set point's sizing decides
        d.averaging_problem = {};
    }
    staticCapture();
    sizeAveraging();
    thermal_minimum_s_ += report_.physical_minimum_s;
    for (std::size_t i = 0; i < plan_.size(); ++i)
        runWindow(i);
    finishMotion();
    watchChamber(true);  // at least one reading of the air over the set point
    rec.measure_s = report_.table_time_s;
    thermal_table_s_ += rec.measure_s;
    thermal_step_ = -1;
    for (std::size_t u = 0; u < report_.data.size(); ++u)
        point_noise_[k][u] = report_.data[u].noise;
}

// Each unit's answer at set point k from that set point's windows alone.
void RunEngine::analyzeSetPoint(std::size_t k)
{
    const ThermalStepRecord &rec = report_.thermal_steps.back();
    for (std::size_t u = 0; u < report_.data.size(); ++u) {
        UnitRunData d = report_.data[u];
        std::erase_if(d.windows, [&](const WindowStats &w) { return w.thermal_step != int(k); });
        d.noise = point_noise_[k][u];
        SetPointAnswer r = analyzeThermalSetPoint(setup_->profile, plan_, k, d, rec.chamber_mean_c, flagged_[k][u]);
        point_analysis_[k].push_back(std::move(r.analysis));
        point_data_[k].push_back(r.point);
    }
}

// ComputeM, Verify, Judge of a thermal run: per unit the model across the
// set points, the held-out checks, and the reference set point's answer as
// the headline with the thermal checks added (judgeThermalUnit gives the verdict).
void RunEngine::judgeThermal()
{
    const ThermalPlan &plan = *setup_->profile.thermal;
    const int held_k = heldOutIndex(plan);
    bool all_pass = true;
    for (std::size_t u = 0; u < report_.data.size(); ++u) {
        std::vector<UnitThermalPoint> points;
        for (const auto &step : point_data_)
            points.push_back(step.at(u));
        UnitRunData held_data = report_.data[u];
        std::erase_if(held_data.windows, [&](const WindowStats &w) { return w.thermal_step != held_k; });
        if (held_k >= 0)
            held_data.noise = point_noise_[std::size_t(held_k)][u];
        UnitAnalysis a = judgeThermalUnit(plan, thermal_ref_, point_analysis_.at(thermal_ref_).at(u), points, held_data);
        // The raw material keeps every set point's windows; its noise is the reference set point's.
        report_.data[u].noise = point_noise_[thermal_ref_][u];
        all_pass = all_pass && a.pass;
        if (!a.pass)
            notify(EngineEvent::Kind::UnitFailed, slotText(a.slot) + " (" + a.serial + ") FAIL: " + a.reasonText(), a.slot);
        report_.units.push_back(std::move(a));
    }
    report_.status = all_pass ? RunStatus::Passed : RunStatus::Failed;
    if (!all_pass) {
        report_.failure_codes.push_back(FailureCode::UnitFailed);
        report_.message = "one or more units failed";
    }
}

void RunEngine::reportSoak(std::size_t k, const ThermalSoak &soak, double timeout_s)
{
    const ThermalPlan &plan = *setup_->profile.thermal;
    const SoakProgress &p = soak.progress();
    EngineEvent e;
    e.kind = EngineEvent::Kind::Soak;
    e.state = state_.load();
    e.thermal_step = int(k);
    e.thermal_steps = int(plan.set_points.size());
    e.set_point_c = plan.set_points[k].set_point_c;
    e.chamber_c = p.chamber_c;
    e.unit_c.assign(report_.data.size(), kNaN);
    e.unit_rate_c_per_min.assign(report_.data.size(), kNaN);
    e.unit_stable.assign(report_.data.size(), false);
    std::size_t i = 0;
    for (std::size_t u = 0; u < report_.data.size() && i < p.units.size(); ++u)
        if (report_.data[u].failure.empty()) {
            e.unit_rate_c_per_min[u] = p.units[i].rate_c_per_min;
            e.unit_stable[u] = p.units[i].stable;
            e.unit_c[u] = p.units[i++].temperature_c;
        }
    const SoakRule &rule = plan.set_points[k].soak.value_or(plan.soak);
    e.stable_s = p.stable_s;
    e.stable_for_s = rule.stable_for_s;
    e.chamber = last_chamber_;
    e.chamber_tolerance_c = rule.chamber_tolerance_c;
    e.unit_rate_limit_c_per_min = rule.unit_rate_limit_c_per_min;
    e.soak_timeout_s = timeout_s;
    e.chamber_in_band = p.chamber_in_band;
    e.time_left_s = p.time_left_s;
    e.soak_state = soakStateName(p.state);
    e.text = "soak at " + celsius(e.set_point_c) + ": chamber " + celsius(p.chamber_c) + ", stable " + formatFixed(p.stable_s, 0) +
             " s of " + formatFixed(e.stable_for_s, 0) + " s, " + formatFixed(p.time_left_s, 0) + " s to the timeout";
    if (observer_)
        observer_->onEvent(e);
}

ChamberReading RunEngine::readChamber()
{
    ChamberReading r;
    if (PortStatus s = chamber_->read(r); !s)
        throw Fault{FailureCode::ChamberComms, "chamber: " + s.error};
    chamber_read_ns_ = clock_.nowNs();
    last_chamber_ = r;
    return r;
}

// Reads the chamber (every chamber_poll_s, or now when forced): an alarm, a
// tripped limit or an open door faults the run like an e-stop; while a set
// point is measured, the air is averaged for its record.
void RunEngine::watchChamber(bool force)
{
    if (!force && (state_.load() == RunState::Soak || clock_.nowNs() - chamber_read_ns_ < std::int64_t(setup_->chamber_poll_s * 1e9)))
        return;  // (the soak reads the chamber at every poll and words a problem itself)
    const ChamberReading r = readChamber();
    if (const std::string why = r.problem(); !why.empty())
        throw Fault{FailureCode::ChamberAlarm, "chamber: " + why + " (in state " + toString(state_.load()) + ")"};
    if (thermal_step_ >= 0) {
        chamber_sum_c_ += r.process_c;
        ++chamber_reads_;
    }
}

// After the table's stop on every way out: the chamber to its safe state, and
// the time totals of a run that ended early.
void RunEngine::chamberSafe()
{
    chamber_watch_ = false;
    const PortStatus s = chamber_->safeState();
    report_.chamber_safe = s.ok;
    report_.chamber_error = s.error;
    if (!s)
        notify(EngineEvent::Kind::Fault, "chamber: the safe state failed: " + s.error, -1, FailureCode::ChamberComms);
    if (thermal_done_)
        return;
    const std::int64_t now = clock_.nowNs();
    report_.table_time_s = thermal_table_s_ + (thermal_step_ >= 0 && table_t0_ns_ ? double(now - table_t0_ns_) * 1e-9 : 0.0);
    report_.physical_minimum_s = thermal_minimum_s_;
    report_.chamber_time_s = chamber_t0_ns_ ? double(now - chamber_t0_ns_) * 1e-9 : 0.0;
}

}  // namespace imualign
