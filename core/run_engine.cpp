// The run engine's sequence: RunEngine::run() and its phases, from Connect to
// Done (the phases' building blocks are in run_engine_steps.cpp).
#include "run_engine_private.h"
#include "imualign/core/numbering.h"

#include "imualign/core/errors.h"
#include "imualign/core/run_completeness.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace imualign {

namespace {

std::string upperAxis(const std::string &axis)
{
    std::string s = axis;
    if (s.size() == 2)
        s[1] = char(std::toupper(static_cast<unsigned char>(s[1])));
    return s;
}

}  // namespace

RunReport RunEngine::run(const RunSetup &setup)
{
    prepare(setup);
    RunState final_state = RunState::Done;
    try {
        connect();
        preflight();
        if (thermal_) {
            runThermal();  // per set point: soak, static capture, sizing, windows (run_engine_thermal.cpp)
        } else {
            staticCapture();
            sizeAveraging();
            for (std::size_t i = 0; i < plan_.size(); ++i)
                runWindow(i);
            finishMotion();
        }
        judge();
    } catch (const Fault &f) {
        final_state = RunState::Faulted;
        fail(RunStatus::Aborted, f.code, f.message);
    } catch (const Aborted &a) {
        final_state = RunState::Aborted;
        fail(a.code == FailureCode::UnitFailed ? RunStatus::Failed : RunStatus::Aborted, a.code, a.message);
    } catch (const std::exception &e) {
        // The store or a precondition inside the run: a fault like any other.
        final_state = RunState::Faulted;
        fail(RunStatus::Aborted, FailureCode::Internal, e.what());
    }
    // Every way out stops the table first (and sends a thermal run's chamber
    // to its safe state), then records.
    safeStop();
    if (thermal_)
        chamberSafe();
    store(final_state);
    report_.final_state = final_state;
    enter(final_state);
    setup_ = nullptr;
    return report_;
}

std::optional<double> analysisLatitudeDeg(const RunSetup &setup)
{
    // A two-axis table turns some windows about a horizontal axis, across
    // which the whole Earth rate lies: the full Omega_E bounds that term.
    return setup.geometry ? std::nullopt : setup.station.latitude_deg;
}

// Validates the profile (throws PreconditionError naming every problem, before
// anything moves) and resets the per-run state.
void RunEngine::prepare(const RunSetup &setup)
{
    if (const auto problems = validateProfile(setup.profile, setup.station); !problems.empty()) {
        std::string all;
        for (const std::string &p : problems)
            all += (all.empty() ? "" : "; ") + p;
        throw PreconditionError("profile '" + setup.profile.name + "': " + all);
    }
    validateThermalRun(setup, chamber_ != nullptr);
    setup_ = &setup;
    report_ = RunReport{};
    const std::size_t n = setup.units.size();
    report_.data.resize(n);
    for (std::size_t u = 0; u < n; ++u) {
        report_.data[u].slot = setup.units[u].slot;
        report_.data[u].serial = setup.units[u].serial;
        report_.data[u].fixture_R_unit = setup.units[u].fixture_R_unit;
        report_.data[u].latitude_deg = analysisLatitudeDeg(setup);
    }
    static_samples_.assign(n, {});
    window_acc_.assign(n, std::nullopt);
    last_sample_ns_.assign(n, 0);
    collecting_static_.assign(n, false);
    clocks_.assign(n, SampleClock{});
    baseline_.assign(n, UnitHealth{});
    plan_ = expandProfile(setup.profile);
    mounted_.clear();  // the first prompt always comes: nobody knows how the fixture sits
    pose_.reset();     // the first window always positions
    poses_.clear();
    if (setup.geometry)
        planPoses();
    table_t0_ns_ = 0;
    static_end_ns_ = 0;
    commanded_rate_ = 0;
    sink_begun_ = false;
    prepareThermal();
}

void RunEngine::fail(RunStatus status, FailureCode code, const std::string &message)
{
    report_.status = status;
    // Each code once: a store that fails twice is one "database" failure.
    if (std::find(report_.failure_codes.begin(), report_.failure_codes.end(), code) == report_.failure_codes.end())
        report_.failure_codes.push_back(code);
    report_.message = message;
    notify(EngineEvent::Kind::Fault, message, -1, code);
}

void RunEngine::connect()
{
    const std::size_t n = setup_->units.size();
    if (n == 0 || int(n) > imus_.units())
        throw Fault{FailureCode::Config, "the run names " + std::to_string(n) + " units but the fixture streams " +
                                             std::to_string(imus_.units())};
    enter(RunState::Connect);
    if (PortStatus s = table_.connect(report_.table); !s)
        throw Fault{FailureCode::TableComms, "table: " + s.error};
    notify(EngineEvent::Kind::Info, "table: " + report_.table.identity);
    if (thermal_) {
        if (PortStatus s = chamber_->connect(report_.chamber); !s)
            throw Fault{FailureCode::ChamberComms, "chamber: " + s.error};
        notify(EngineEvent::Kind::Info, "chamber: " + report_.chamber.identity);
    }
}

void RunEngine::preflight()
{
    enter(RunState::Preflight);
    std::set<std::string> seen;
    for (const UnitSetup &u : setup_->units) {
        if (u.serial.empty())
            throw Fault{FailureCode::Config, slotText(u.slot) + " has no serial number"};
        if (!seen.insert(u.serial).second)
            throw Fault{FailureCode::Config, "serial '" + u.serial + "' is entered twice"};
    }
    table_.setRunActive(true);
    readTable();  // throws on an alarm: nothing moves while one is active
    if (thermal_)
        watchChamber(true);  // the same for the chamber's alarms, limits and door
    if (PortStatus s = table_.enable(); !s)
        throw Fault{FailureCode::TableComms, "table: " + s.error};
    if (setup_->geometry)
        if (PortStatus s = table_.enableAxis(1); !s)
            throw Fault{FailureCode::TableComms, "table: inner axis: " + s.error};
    if (!readTable().enabled)
        throw Fault{FailureCode::TableFault, "table: the servo did not enable"};
    waitForStreams();
    record([&] { report_.run_id = sink_.begin(*setup_); });
    sink_begun_ = true;
    report_.started_ns = clock_.nowNs();
}

void RunEngine::staticCapture()
{
    enter(RunState::StaticCapture);
    command(0, setup_->profile.accel_dps2);
    table_t0_ns_ = clock_.nowNs();
    std::vector<ImuSample> batch;
    for (std::size_t u = 0; u < report_.data.size(); ++u) {
        if (!thermal_)  // a thermal run counts from its first soak (runThermal)
            baseline_[u] = imus_.health(int(u));
        batch.clear();
        imus_.take(int(u), batch);  // start clean at t0
        clocks_[u].correct(batch);  // (the recording holds these: analyze replays the same clock)
        last_sample_ns_[u] = table_t0_ns_;
        collecting_static_[u] = true;
    }
    static_end_ns_ = table_t0_ns_ + std::int64_t(setup_->profile.static_capture_s * 1e9);
    waitUntilNs(static_end_ns_, true, nullptr, nullptr);
    for (std::size_t u = 0; u < report_.data.size(); ++u) {
        if (!report_.data[u].failure.empty())
            continue;
        collecting_static_[u] = false;
        auto &s = static_samples_[u];
        s.erase(std::remove_if(s.begin(), s.end(), [&](const ImuSample &x) { return x.host_time_ns >= static_end_ns_; }), s.end());
    }
}

void RunEngine::sizeAveraging()
{
    enter(RunState::SizeAveraging);
    const std::size_t n = report_.data.size();
    std::vector<std::pair<int, WindowStats>> static_windows;
    std::vector<const StaticNoise *> noises(n, nullptr);
    for (std::size_t u = 0; u < n; ++u) {
        UnitRunData &d = report_.data[u];
        if (!d.failure.empty())
            continue;
        if (static_samples_[u].size() < 64) {
            failUnit(u, {UnitProblem::Kind::StaticTooShort, double(static_samples_[u].size())},
                     "static capture: only " + std::to_string(static_samples_[u].size()) + " samples");
            continue;
        }
        d.noise = characteriseStatic(static_samples_[u]);
        noises[u] = &*d.noise;
        WindowAccumulator acc(table_t0_ns_, static_end_ns_);
        acc.add(static_samples_[u]);
        WindowStats w;
        w.window = -1;
        w.thermal_step = thermal_step_;
        w.axis = "none";
        acc.finish(w);
        static_windows.emplace_back(d.slot, w);
        static_samples_[u] = {};
        static_samples_[u].shrink_to_fit();
    }
    record([&] { sink_.windowDone(static_windows); });
    report_.averaging = decideAveraging(setup_->profile, plan_, noises);
    for (std::size_t u = 0; u < n; ++u) {
        if (!report_.averaging.unit_failure[u].empty() && report_.data[u].failure.empty()) {
            report_.data[u].averaging_failure = report_.averaging.unit_failure[u];
            report_.data[u].averaging_problem = report_.averaging.unit_problem[u];
            notify(EngineEvent::Kind::Warning, slotText(report_.data[u].slot) + ": " +
                                                 report_.averaging.unit_failure[u], report_.data[u].slot);
        }
    }
    for (const std::string &b : report_.averaging.basis) {
        notify(EngineEvent::Kind::Info, "averaging time: " + b);
        record([&] { sink_.event("averaging", b); });
    }
    report_.physical_minimum_s = positionedMinimumS(setup_->profile, 0);
}

// One window of the plan: orient (when the fixture axis changes), accelerate
// and settle (when the rate changes), average.
void RunEngine::runWindow(std::size_t i)
{
    const PlannedWindow &w = plan_[i];
    const double averaging_s = windowAveragingS(w, report_.averaging);
    reportProgress(i, w, averaging_s);
    if (setup_->geometry) {
        if (!pose_ || !(*pose_ == poses_[i]))
            position(i, w);
    } else if (w.axis != mounted_) {
        orient(i, w);
    }
    if (w.rate_dps != commanded_rate_ || settle_pending_)
        rampTo(w.rate_dps, w.accel_dps2, w.settle, settle_pending_ && w.rate_dps == commanded_rate_);
    settle_pending_ = false;
    average(i, w, averaging_s);
}

// Overlap (issue 22): once window i's samples are taken, the next move (the
// next window's rate in this mount, or rest before a remount and at the end)
// is commanded at once; the window is analysed and recorded while the table ramps.
void RunEngine::commandNextMove(std::size_t i)
{
    const bool same_mount = i + 1 < plan_.size() && plan_[i + 1].axis == plan_[i].axis;
    const double next = same_mount ? plan_[i + 1].rate_dps : 0.0;
    if (next == commanded_rate_)
        return;
    if (next == 0) {
        command(0, plan_[i].accel_dps2);
        commanded_rate_ = 0;
        return;
    }
    accelerate(next, plan_[i + 1].accel_dps2);
    settle_pending_ = true;
}

void RunEngine::orient(std::size_t i, const PlannedWindow &w)
{
    enter(RunState::Orient);
    if (commanded_rate_ != 0) {
        command(0, w.accel_dps2);
        commanded_rate_ = 0;
    }
    waitForRest(w.settle.timeout_s);  // at rest before anyone touches the fixture
    promptMount(i, w);
}

// The operator mounts the fixture with w.axis up; the samples that arrived
// meanwhile are dropped.
void RunEngine::promptMount(std::size_t i, const PlannedWindow &w)
{
    OperatorPrompt p;
    p.id = "mount";
    p.fixture_axis_up = w.axis;
    p.text = "Mount the fixture with " + upperAxis(w.axis) + " along the table axis (pointing up), then continue";
    {
        EngineEvent e;
        e.kind = EngineEvent::Kind::Prompt;
        e.state = state_.load();
        e.text = p.text;
        e.fixture_axis_up = p.fixture_axis_up;
        e.window = int(i);
        e.windows = int(plan_.size());
        e.step = w.step;
        if (observer_)
            observer_->onEvent(e);
    }
    record([&] { sink_.event("prompt", p.text); });
    table_.setRunActive(true);
    if (!promptDraining(op_, imus_, p))  // the readers drop what arrives meanwhile
        throw Aborted{FailureCode::OperatorAbort, "aborted by the operator at the prompt: " + p.text};
    checkAbort();
    // The prompt may have lasted long: drop what arrived while the fixture was handled.
    std::vector<ImuSample> batch;
    for (std::size_t u = 0; u < report_.data.size(); ++u) {
        batch.clear();
        if (report_.data[u].failure.empty()) {
            imus_.take(int(u), batch);
            clocks_[u].correct(batch);
        }
        last_sample_ns_[u] = clock_.nowNs();
    }
    pump();
    readTable();
    record([&] { sink_.event("mounted", w.axis + " up"); });
    mounted_ = w.axis;
}

// Averages every live unit over [t0, t0 + averaging_s) with the table's rate
// read alongside, and records the window.
void RunEngine::average(std::size_t i, const PlannedWindow &w, double averaging_s)
{
    enter(RunState::Average);
    const std::int64_t t0 = clock_.nowNs();
    const std::int64_t t1 = t0 + std::int64_t(averaging_s * 1e9);
    for (std::size_t u = 0; u < report_.data.size(); ++u)
        if (report_.data[u].failure.empty())
            window_acc_[u].emplace(t0, t1);
    double rate_sum = 0;
    int reads = 0;
    waitUntilNs(t1, true, &rate_sum, &reads);
    commandNextMove(i);
    waitForWindowEnd(i, t1);
    std::vector<std::pair<int, WindowStats>> done;
    for (std::size_t u = 0; u < report_.data.size(); ++u) {
        if (!window_acc_[u])
            continue;
        WindowStats ws;
        ws.window = int(i);
        ws.step = w.step;
        ws.thermal_step = thermal_step_;
        ws.phase = w.phase;
        ws.axis = w.axis;
        ws.axis_fixture = setup_->geometry ? windowAxisFixture(i) : w.axis_fixture;
        ws.commanded_rate_dps = w.rate_dps;
        ws.table_rate_dps = reads ? rate_sum / reads : w.rate_dps;
        ws.table_reads = reads;
        window_acc_[u]->finish(ws);
        window_acc_[u].reset();
        report_.data[u].windows.push_back(ws);
        done.emplace_back(report_.data[u].slot, ws);
    }
    record([&] { sink_.windowDone(done); });
}

// To rest after the last window (the table time ends when it stands still),
// then each unit's frame counters over the run.
void RunEngine::finishMotion()
{
    if (!plan_.empty()) {
        if (commanded_rate_ != 0) {
            command(0, plan_.back().accel_dps2);
            commanded_rate_ = 0;
        }
        waitForRest(plan_.back().settle.timeout_s);  // the spin-down may have been commanded at the last window's end
    }
    report_.table_time_s = double(clock_.nowNs() - table_t0_ns_) * 1e-9;
    for (std::size_t u = 0; u < report_.data.size(); ++u) {
        pump();
        const UnitHealth h = imus_.health(int(u));
        UnitRunData &d = report_.data[u];
        d.frames_ok = h.counters.frames_ok - baseline_[u].counters.frames_ok;
        d.dropped_frames = h.counters.dropped_frames - baseline_[u].counters.dropped_frames;
        d.corrupt_frames = h.counters.crc_errors - baseline_[u].counters.crc_errors;
    }
}

// ComputeM, Verify and Judge: analyzeUnit does all three per unit.
void RunEngine::judge()
{
    enter(RunState::ComputeM);
    enter(RunState::Verify);
    enter(RunState::Judge);
    if (thermal_) {
        judgeThermal();  // the models across the set points (run_engine_thermal.cpp)
        return;
    }
    bool all_pass = true;
    for (const UnitRunData &d : report_.data) {
        report_.units.push_back(analyzeUnit(d, setup_->profile.limits));
        if (d.failure.empty())  // a verdict only for what was measured (run_completeness.h)
            requireComplete(report_.units.back(), checkCompleteness(plan_, d.windows, d.noise.has_value()));
        const UnitAnalysis &a = report_.units.back();
        all_pass = all_pass && a.pass;
        if (!a.pass)
            notify(EngineEvent::Kind::UnitFailed, slotText(a.slot) + " (" + a.serial + ") FAIL: " + a.reasonText(), a.slot);
    }
    report_.status = all_pass ? RunStatus::Passed : RunStatus::Failed;
    if (!all_pass) {
        report_.failure_codes.push_back(FailureCode::UnitFailed);
        report_.message = "one or more units failed";
    }
}

void RunEngine::safeStop()
{
    enter(RunState::SafeStop);
    const PortStatus stopped = table_.stopAll();
    table_.setRunActive(false);
    report_.table_stopped = stopped.ok;
    report_.stop_error = stopped.error;
    if (!stopped)
        notify(EngineEvent::Kind::Fault, "table: the stop command failed: " + stopped.error, -1, FailureCode::TableComms);
    if (report_.table_time_s == 0 && table_t0_ns_ != 0)
        report_.table_time_s = double(clock_.nowNs() - table_t0_ns_) * 1e-9;
}

// The outcome to the sink (when the run was recorded); a failing store faults the run.
void RunEngine::store(RunState &final_state)
{
    if (report_.status != RunStatus::Aborted && final_state == RunState::Done)
        enter(RunState::Store);
    if (!sink_begun_)
        return;
    try {
        sink_.finish(report_);
    } catch (const std::exception &e) {
        final_state = RunState::Faulted;
        fail(RunStatus::Aborted, FailureCode::Database, std::string("results store: ") + e.what());
    }
}

}  // namespace imualign
