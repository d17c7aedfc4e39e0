// The run engine's building blocks: events, abort, table reads, the sample
// pump, waiting, ramping and settling, and the physical minimum of a plan.
#include "run_engine_private.h"

#include "imualign/core/errors.h"

#include <algorithm>
#include <cmath>

namespace imualign {

std::string TableReading::alarm() const
{
    if (estop)
        return "emergency stop pressed";
    if (door_open)
        return "door open (interlock)";
    if (watchdog)
        return "the controller's watchdog stopped the table";
    if (fault)
        return "table fault (code " + std::to_string(fault_code) + ")";
    return {};
}

std::string toString(RunState s)
{
    switch (s) {
    case RunState::Idle: return "idle";
    case RunState::Connect: return "connect";
    case RunState::Preflight: return "preflight";
    case RunState::StaticCapture: return "static capture";
    case RunState::SizeAveraging: return "size averaging";
    case RunState::Orient: return "orient";
    case RunState::Accelerate: return "accelerate";
    case RunState::Settle: return "settle";
    case RunState::Average: return "average";
    case RunState::ComputeM: return "compute M";
    case RunState::Verify: return "verify";
    case RunState::Judge: return "judge";
    case RunState::Store: return "store";
    case RunState::SafeStop: return "safe stop";
    case RunState::Done: return "done";
    case RunState::Aborted: return "aborted";
    case RunState::Faulted: return "faulted";
    }
    return "?";
}


RunEngine::RunEngine(TablePort &table, SamplePort &imus, ClockPort &clock, OperatorPort &op, RunSink &sink,
                     RunObserver *observer)
    : table_(table), imus_(imus), clock_(clock), op_(op), sink_(sink), observer_(observer)
{
}

void RunEngine::requestAbort(const std::string &why)
{
    {
        std::lock_guard lock(abort_mutex_);
        if (abort_reason_.empty())
            abort_reason_ = why;
    }
    abort_.store(true);
}

void RunEngine::enter(RunState s)
{
    state_.store(s);
    EngineEvent e;
    e.kind = EngineEvent::Kind::State;
    e.state = s;
    e.text = toString(s);
    if (observer_)
        observer_->onEvent(e);
}

void RunEngine::notify(EngineEvent::Kind kind, const std::string &text, int slot)
{
    EngineEvent e;
    e.kind = kind;
    e.state = state_.load();
    e.text = text;
    e.slot = slot;
    if (observer_)
        observer_->onEvent(e);
}

void RunEngine::checkAbort()
{
    if (!abort_.load())
        return;
    std::lock_guard lock(abort_mutex_);
    throw Aborted{"operator_abort", "aborted: " + abort_reason_};
}

TableReading RunEngine::readTable()
{
    TableReading r;
    if (PortStatus s = table_.read(r); !s)
        throw Fault{"table_comms", "table: " + s.error};
    if (const std::string alarm = r.alarm(); !alarm.empty()) {
        const std::string code = r.estop ? "estop" : r.door_open ? "interlock" : r.watchdog ? "watchdog" : "table_fault";
        throw Fault{code, "table: " + alarm};
    }
    return r;
}

std::size_t RunEngine::aliveUnits() const
{
    std::size_t n = 0;
    for (const UnitRunData &d : report_.data)
        n += d.failure.empty() ? 1 : 0;
    return n;
}

void RunEngine::failUnit(std::size_t u, const std::string &why)
{
    UnitRunData &d = report_.data[u];
    if (!d.failure.empty())
        return;
    d.failure = why;
    window_acc_[u].reset();
    collecting_static_[u] = false;
    notify(EngineEvent::Kind::UnitFailed, "slot " + std::to_string(d.slot) + " (" + d.serial + "): " + why, d.slot);
    if (sink_begun_)
        record([&] { sink_.event("unit_failed", "slot " + std::to_string(d.slot) + " (" + d.serial + "): " + why); });
    if (aliveUnits() == 0)
        throw Aborted{"unit_failed", "no unit left: every unit on the fixture failed"};
}

// Moves every unit's new samples into the open window or static capture, and
// fails the units whose stream broke.
void RunEngine::pump()
{
    const std::int64_t now = clock_.nowNs();
    std::vector<ImuSample> batch;
    for (std::size_t u = 0; u < report_.data.size(); ++u) {
        if (!report_.data[u].failure.empty())
            continue;
        batch.clear();
        imus_.take(int(u), batch);
        clocks_[u].correct(batch);
        if (!batch.empty())
            last_sample_ns_[u] = std::max(last_sample_ns_[u], batch.back().host_time_ns);
        if (collecting_static_[u])
            static_samples_[u].insert(static_samples_[u].end(), batch.begin(), batch.end());
        if (window_acc_[u])
            window_acc_[u]->add(batch);
        const UnitHealth h = imus_.health(int(u));
        if (h.vanished)
            failUnit(u, "the unit vanished" + (h.error.empty() ? std::string() : ": " + h.error));
        else if (!h.open)
            failUnit(u, "the port is not open" + (h.error.empty() ? std::string() : ": " + h.error));
        else if (h.overflowed > baseline_[u].overflowed)
            failUnit(u, std::to_string(h.overflowed - baseline_[u].overflowed) + " samples lost: the station read too slowly");
        else if (double(now - last_sample_ns_[u]) * 1e-9 > setup_->unit_silence_s)
            failUnit(u, "no samples for " + formatFixed(double(now - last_sample_ns_[u]) * 1e-9, 2) + " s");
    }
}

// Sleeps in poll-sized slices until t_ns, pumping samples, reading the table
// (and summing its measured rate when asked), watching for an abort.
void RunEngine::waitUntilNs(std::int64_t t_ns, bool read_table, double *rate_sum, int *reads)
{
    const auto poll_ns = std::int64_t(setup_->table_poll_s * 1e9);
    for (;;) {
        checkAbort();
        const std::int64_t now = clock_.nowNs();
        if (now >= t_ns)
            return;
        clock_.sleepUntilNs(std::min(t_ns, now + poll_ns));
        pump();
        if (read_table) {
            const TableReading r = readTable();
            if (rate_sum) {
                *rate_sum += r.measured_rate_dps;
                ++*reads;
            }
        }
    }
}

// Commands a rate and waits until it is settled: the measured rate within the
// tolerance continuously for the settle time. A timeout re-commands the rate
// up to settle.retries times, then faults the run.
void RunEngine::rampTo(double rate_dps, double accel_dps2, const SettleCriteria &settle, bool settle_needed)
{
    const auto poll_ns = std::int64_t(setup_->table_poll_s * 1e9);
    for (int attempt = 0;; ++attempt) {
        enter(RunState::Accelerate);
        if (PortStatus s = table_.commandRate(rate_dps, accel_dps2); !s)
            throw Fault{"table_comms", "table: " + s.error};
        commanded_rate_ = rate_dps;
        if (!settle_needed)
            return;
        enter(RunState::Settle);
        const std::int64_t deadline = clock_.nowNs() + std::int64_t(settle.timeout_s * 1e9);
        std::int64_t inside_since = -1;
        double last_rate = 0;
        for (;;) {
            checkAbort();
            const std::int64_t now = clock_.nowNs();
            const TableReading r = readTable();
            last_rate = r.measured_rate_dps;
            if (std::abs(r.measured_rate_dps - rate_dps) <= settle.tolerance_dps) {
                if (inside_since < 0)
                    inside_since = now;
                if (double(now - inside_since) * 1e-9 >= settle.time_s)
                    return;
            } else {
                inside_since = -1;
            }
            if (now >= deadline)
                break;
            clock_.sleepUntilNs(std::min(deadline, now + poll_ns));
            pump();
        }
        const std::string why = "the table did not settle at " + formatFixed(rate_dps, 3) + " deg/s within " +
                                formatFixed(settle.timeout_s, 2) + " s (measured " + formatFixed(last_rate, 4) + " deg/s, tolerance " +
                                formatFixed(settle.tolerance_dps, 4) + ")";
        if (attempt >= settle.retries)
            throw Fault{"settle_timeout", "table: " + why + " after " + std::to_string(attempt) + " retries"};
        notify(EngineEvent::Kind::Warning, why + "; commanding it again");
        record([&] { sink_.event("settle_retry", why); });
    }
}

double RunEngine::physicalMinimumS(const Profile &profile, const std::vector<PlannedWindow> &plan,
                                   const AveragingDecision &decision)
{
    double t = profile.static_capture_s;
    double rate = 0;
    std::string mounted = plan.empty() ? std::string() : plan.front().axis;
    for (const PlannedWindow &w : plan) {
        if (w.axis != mounted) {
            t += std::abs(rate) / w.accel_dps2;  // to rest for the remount
            rate = 0;
            mounted = w.axis;
        }
        if (w.rate_dps != rate) {
            t += std::abs(w.rate_dps - rate) / w.accel_dps2 + w.settle.time_s;
            rate = w.rate_dps;
        }
        t += windowAveragingS(w, decision);
    }
    if (!plan.empty())
        t += std::abs(rate) / plan.back().accel_dps2;
    return t;
}
}  // namespace imualign
