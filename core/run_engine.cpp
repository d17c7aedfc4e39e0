// The run engine's sequence: RunEngine::run() from Connect to Done (the
// states' building blocks are in run_engine_steps.cpp).
#include "run_engine_private.h"

#include "imualign/core/errors.h"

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
    if (const auto problems = validateProfile(setup.profile, setup.station); !problems.empty()) {
        std::string all;
        for (const std::string &p : problems)
            all += (all.empty() ? "" : "; ") + p;
        throw PreconditionError("profile '" + setup.profile.name + "': " + all);
    }
    setup_ = &setup;
    report_ = RunReport{};
    const std::size_t n = setup.units.size();
    report_.data.resize(n);
    for (std::size_t u = 0; u < n; ++u) {
        report_.data[u].slot = setup.units[u].slot;
        report_.data[u].serial = setup.units[u].serial;
        report_.data[u].fixture_R_unit = setup.units[u].fixture_R_unit;
    }
    static_samples_.assign(n, {});
    window_acc_.assign(n, std::nullopt);
    last_sample_ns_.assign(n, 0);
    collecting_static_.assign(n, false);
    clocks_.assign(n, SampleClock{});
    baseline_.assign(n, UnitHealth{});
    commanded_rate_ = 0;
    sink_begun_ = false;
    const std::vector<PlannedWindow> plan = expandProfile(setup.profile);
    std::int64_t table_t0 = 0;
    RunState final_state = RunState::Done;

    try {
        if (n == 0 || int(n) > imus_.units())
            throw Fault{"config", "the run names " + std::to_string(n) + " units but the fixture streams " +
                                      std::to_string(imus_.units())};
        enter(RunState::Connect);
        if (PortStatus s = table_.connect(report_.table); !s)
            throw Fault{"table_comms", "table: " + s.error};
        notify(EngineEvent::Kind::Info, "table: " + report_.table.identity);

        enter(RunState::Preflight);
        {
            std::set<std::string> seen;
            for (const UnitSetup &u : setup.units) {
                if (u.serial.empty())
                    throw Fault{"config", "slot " + std::to_string(u.slot) + " has no serial number"};
                if (!seen.insert(u.serial).second)
                    throw Fault{"config", "serial '" + u.serial + "' is entered twice"};
            }
        }
        table_.setRunActive(true);
        readTable();  // throws on an alarm: nothing moves while one is active
        if (PortStatus s = table_.enable(); !s)
            throw Fault{"table_comms", "table: " + s.error};
        if (!readTable().enabled)
            throw Fault{"table_fault", "table: the servo did not enable"};
        // Every unit streaming: samples arriving; what was queued before is discarded.
        const std::int64_t stream_deadline = clock_.nowNs() + std::int64_t(setup.stream_timeout_s * 1e9);
        std::vector<bool> streaming(n, false);
        std::vector<ImuSample> batch;
        for (;;) {
            checkAbort();
            bool all = true;
            for (std::size_t u = 0; u < n; ++u) {
                batch.clear();
                imus_.take(int(u), batch);
                const UnitHealth h = imus_.health(int(u));
                if (h.vanished || (!h.open && !h.error.empty()))
                    throw Fault{"unit_port", "slot " + std::to_string(setup.units[u].slot) + ": " +
                                                 (h.error.empty() ? std::string("the port is not open") : h.error)};
                if (!batch.empty()) {
                    streaming[u] = true;
                    last_sample_ns_[u] = batch.back().host_time_ns;
                }
                all = all && streaming[u];
            }
            if (all)
                break;
            const std::int64_t now = clock_.nowNs();
            if (now >= stream_deadline) {
                std::string silent;
                for (std::size_t u = 0; u < n; ++u)
                    if (!streaming[u])
                        silent += (silent.empty() ? "" : ", ") + std::to_string(setup.units[u].slot);
                throw Fault{"unit_port", "no samples within " + formatFixed(setup.stream_timeout_s, 1) + " s from slot(s) " + silent};
            }
            clock_.sleepUntilNs(now + std::int64_t(setup.table_poll_s * 1e9));
        }
        record([&] { report_.run_id = sink_.begin(setup); });
        sink_begun_ = true;
        report_.started_ns = clock_.nowNs();

        // ---- static capture ----
        enter(RunState::StaticCapture);
        if (PortStatus s = table_.commandRate(0, setup.profile.accel_dps2); !s)
            throw Fault{"table_comms", "table: " + s.error};
        table_t0 = clock_.nowNs();
        for (std::size_t u = 0; u < n; ++u) {
            baseline_[u] = imus_.health(int(u));
            batch.clear();
            imus_.take(int(u), batch);  // start clean at t0
            clocks_[u].correct(batch);  // (the recording holds these: analyze replays the same clock)
            last_sample_ns_[u] = table_t0;
            collecting_static_[u] = true;
        }
        const std::int64_t static_end = table_t0 + std::int64_t(setup.profile.static_capture_s * 1e9);
        waitUntilNs(static_end, true, nullptr, nullptr);
        for (std::size_t u = 0; u < n; ++u) {
            if (!report_.data[u].failure.empty())
                continue;
            collecting_static_[u] = false;
            auto &s = static_samples_[u];
            s.erase(std::remove_if(s.begin(), s.end(), [&](const ImuSample &x) { return x.host_time_ns >= static_end; }), s.end());
        }

        enter(RunState::SizeAveraging);
        std::vector<std::pair<int, WindowStats>> static_windows;
        std::vector<const StaticNoise *> noises(n, nullptr);
        for (std::size_t u = 0; u < n; ++u) {
            UnitRunData &d = report_.data[u];
            if (!d.failure.empty())
                continue;
            if (static_samples_[u].size() < 64) {
                failUnit(u, "static capture: only " + std::to_string(static_samples_[u].size()) + " samples");
                continue;
            }
            d.noise = characteriseStatic(static_samples_[u]);
            noises[u] = &*d.noise;
            WindowAccumulator acc(table_t0, static_end);
            acc.add(static_samples_[u]);
            WindowStats w;
            w.window = -1;
            w.axis = "none";
            acc.finish(w);
            static_windows.emplace_back(d.slot, w);
            static_samples_[u] = {};
            static_samples_[u].shrink_to_fit();
        }
        record([&] { sink_.windowDone(static_windows); });
        report_.averaging = decideAveraging(setup.profile, plan, noises);
        for (std::size_t u = 0; u < n; ++u) {
            if (!report_.averaging.unit_failure[u].empty() && report_.data[u].failure.empty()) {
                report_.data[u].averaging_failure = report_.averaging.unit_failure[u];
                notify(EngineEvent::Kind::Warning, "slot " + std::to_string(report_.data[u].slot) + ": " +
                                                     report_.averaging.unit_failure[u], report_.data[u].slot);
            }
        }
        for (const std::string &b : report_.averaging.basis) {
            notify(EngineEvent::Kind::Info, "averaging time: " + b);
            record([&] { sink_.event("averaging", b); });
        }
        report_.physical_minimum_s = physicalMinimumS(setup.profile, plan, report_.averaging);

        // ---- the windows ----
        std::string mounted;  // the first prompt always comes: nobody knows how the fixture sits
        for (std::size_t i = 0; i < plan.size(); ++i) {
            const PlannedWindow &w = plan[i];
            const double T = windowAveragingS(w, report_.averaging);
            {
                // Time left: this window onwards at the physical minimum.
                std::vector<PlannedWindow> rest(plan.begin() + std::ptrdiff_t(i), plan.end());
                Profile none = setup.profile;
                none.static_capture_s = 0;
                EngineEvent e;
                e.kind = EngineEvent::Kind::Progress;
                e.state = state_.load();
                e.window = int(i);
                e.windows = int(plan.size());
                e.time_left_s = physicalMinimumS(none, rest, report_.averaging);
                e.text = toString(w.phase) + " about " + w.axis + " at " + formatFixed(w.rate_dps, 1) + " deg/s for " + formatFixed(T, 2) + " s";
                if (observer_)
                    observer_->onEvent(e);
            }
            if (w.axis != mounted) {
                enter(RunState::Orient);
                if (commanded_rate_ != 0) {
                    if (PortStatus s = table_.commandRate(0, w.accel_dps2); !s)
                        throw Fault{"table_comms", "table: " + s.error};
                    commanded_rate_ = 0;
                }
                // At rest before anyone touches the fixture.
                const std::int64_t deadline = clock_.nowNs() + std::int64_t(w.settle.timeout_s * 1e9);
                for (;;) {
                    checkAbort();
                    const TableReading r = readTable();
                    if (std::abs(r.measured_rate_dps) <= setup.rest_tolerance_dps && !r.in_motion)
                        break;
                    if (clock_.nowNs() >= deadline)
                        throw Fault{"settle_timeout", "table: not at rest within " + formatFixed(w.settle.timeout_s, 1) + " s"};
                    clock_.sleepUntilNs(clock_.nowNs() + std::int64_t(setup.table_poll_s * 1e9));
                    pump();
                }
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
                    e.windows = int(plan.size());
                    e.step = w.step;
                    if (observer_)
                        observer_->onEvent(e);
                }
                record([&] { sink_.event("prompt", p.text); });
                table_.setRunActive(true);
                if (!promptDraining(op_, imus_, p))  // the readers drop what arrives meanwhile
                    throw Aborted{"operator_abort", "aborted by the operator at the prompt: " + p.text};
                checkAbort();
                // The prompt may have lasted long: drop what arrived while the fixture was handled.
                for (std::size_t u = 0; u < n; ++u) {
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
                mounted = w.axis;
            }
            if (w.rate_dps != commanded_rate_)
                rampTo(w.rate_dps, w.accel_dps2, w.settle, true);

            enter(RunState::Average);
            const std::int64_t t0 = clock_.nowNs();
            const std::int64_t t1 = t0 + std::int64_t(T * 1e9);
            for (std::size_t u = 0; u < n; ++u)
                if (report_.data[u].failure.empty())
                    window_acc_[u].emplace(t0, t1);
            double rate_sum = 0;
            int reads = 0;
            waitUntilNs(t1, true, &rate_sum, &reads);
            // The samples of [t0, t1) are in once a later one arrived from each unit.
            const std::int64_t late = t1 + std::int64_t(setup.unit_silence_s * 1e9);
            for (;;) {
                bool all = true;
                for (std::size_t u = 0; u < n; ++u)
                    all = all && (!window_acc_[u] || window_acc_[u]->complete());
                if (all)
                    break;
                if (clock_.nowNs() >= late) {
                    for (std::size_t u = 0; u < n; ++u)
                        if (window_acc_[u] && !window_acc_[u]->complete())
                            failUnit(u, "no samples after the end of window " + std::to_string(i + 1));
                    break;
                }
                checkAbort();
                clock_.sleepUntilNs(clock_.nowNs() + 2'000'000);
                pump();
            }
            std::vector<std::pair<int, WindowStats>> done;
            for (std::size_t u = 0; u < n; ++u) {
                if (!window_acc_[u])
                    continue;
                WindowStats ws;
                ws.window = int(i);
                ws.step = w.step;
                ws.phase = w.phase;
                ws.axis = w.axis;
                ws.axis_fixture = w.axis_fixture;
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
        // To rest: the table time ends when it stands still.
        if (commanded_rate_ != 0) {
            if (PortStatus s = table_.commandRate(0, plan.back().accel_dps2); !s)
                throw Fault{"table_comms", "table: " + s.error};
            commanded_rate_ = 0;
            const std::int64_t deadline = clock_.nowNs() + std::int64_t(plan.back().settle.timeout_s * 1e9);
            for (;;) {
                const TableReading r = readTable();
                if (std::abs(r.measured_rate_dps) <= setup.rest_tolerance_dps && !r.in_motion)
                    break;
                if (clock_.nowNs() >= deadline)
                    throw Fault{"settle_timeout", "table: not at rest within " + formatFixed(plan.back().settle.timeout_s, 1) + " s"};
                clock_.sleepUntilNs(clock_.nowNs() + std::int64_t(setup.table_poll_s * 1e9));
            }
        }
        report_.table_time_s = double(clock_.nowNs() - table_t0) * 1e-9;
        // Final counters: the frames each unit sent over the run.
        for (std::size_t u = 0; u < n; ++u) {
            pump();
            const UnitHealth h = imus_.health(int(u));
            UnitRunData &d = report_.data[u];
            d.frames_ok = h.counters.frames_ok - baseline_[u].counters.frames_ok;
            d.dropped_frames = h.counters.dropped_frames - baseline_[u].counters.dropped_frames;
            d.corrupt_frames = h.counters.crc_errors - baseline_[u].counters.crc_errors;
        }

        enter(RunState::ComputeM);
        enter(RunState::Verify);
        enter(RunState::Judge);
        bool all_pass = true;
        for (const UnitRunData &d : report_.data) {
            report_.units.push_back(analyzeUnit(d, setup.profile.limits));
            const UnitAnalysis &a = report_.units.back();
            all_pass = all_pass && a.pass;
            if (!a.pass)
                notify(EngineEvent::Kind::UnitFailed, "slot " + std::to_string(a.slot) + " (" + a.serial + ") FAIL: " + a.reasonText(), a.slot);
        }
        report_.status = all_pass ? RunStatus::Passed : RunStatus::Failed;
        if (!all_pass) {
            report_.failure_codes.push_back("unit_failed");
            report_.message = "one or more units failed";
        }
    } catch (const Fault &f) {
        final_state = RunState::Faulted;
        report_.status = RunStatus::Aborted;
        report_.failure_codes.push_back(f.code);
        report_.message = f.message;
        notify(EngineEvent::Kind::Fault, f.message);
    } catch (const Aborted &a) {
        final_state = RunState::Aborted;
        report_.status = a.code == "unit_failed" ? RunStatus::Failed : RunStatus::Aborted;
        report_.failure_codes.push_back(a.code);
        report_.message = a.message;
        notify(EngineEvent::Kind::Fault, a.message);
    } catch (const std::exception &e) {
        // The store or a precondition inside the run: a fault like any other.
        final_state = RunState::Faulted;
        report_.status = RunStatus::Aborted;
        report_.failure_codes.push_back("internal");
        report_.message = e.what();
        notify(EngineEvent::Kind::Fault, e.what());
    }

    // Every way out stops the table first, then records.
    enter(RunState::SafeStop);
    const PortStatus stopped = table_.stopAll();
    table_.setRunActive(false);
    report_.table_stopped = stopped.ok;
    report_.stop_error = stopped.error;
    if (!stopped)
        notify(EngineEvent::Kind::Fault, "table: the stop command failed: " + stopped.error);
    if (report_.table_time_s == 0 && table_t0 != 0)
        report_.table_time_s = double(clock_.nowNs() - table_t0) * 1e-9;
    if (report_.status != RunStatus::Aborted && final_state == RunState::Done)
        enter(RunState::Store);
    if (sink_begun_) {
        try {
            sink_.finish(report_);
        } catch (const std::exception &e) {
            final_state = RunState::Faulted;
            report_.status = RunStatus::Aborted;
            report_.failure_codes.push_back("database");
            report_.message = std::string("results store: ") + e.what();
            notify(EngineEvent::Kind::Fault, report_.message);
        }
    }
    report_.final_state = final_state;
    enter(final_state);
    setup_ = nullptr;
    return report_;
}

}  // namespace imualign
