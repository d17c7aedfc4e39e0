// The run engine's building blocks: events, abort, table reads and commands,
// the sample pump, the waits (streams, rest, window end), ramping and
// settling, and the physical minimum of a plan.
#include "run_engine_private.h"
#include "imualign/core/numbering.h"

#include "imualign/core/errors.h"

#include <algorithm>
#include <cmath>
#include <deque>

namespace imualign {

std::string TableReading::alarm() const
{
    if (estop)
        return "emergency stop active";
    if (door_open)
        return "door open (interlock)";
    if (fault)
        return "drive fault code " + std::to_string(fault_code);
    if (watchdog)
        return "the controller's watchdog stopped the table";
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
    case RunState::Soak: return "soak";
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

void RunEngine::notify(EngineEvent::Kind kind, const std::string &text, int slot, std::optional<FailureCode> code)
{
    EngineEvent e;
    e.kind = kind;
    e.state = state_.load();
    e.text = text;
    e.slot = slot;
    e.code = code;
    if (observer_)
        observer_->onEvent(e);
}

void RunEngine::checkAbort()
{
    if (!abort_.load())
        return;
    std::lock_guard lock(abort_mutex_);
    throw Aborted{FailureCode::OperatorAbort, "aborted: " + abort_reason_};
}

TableReading RunEngine::readTable()
{
    if (setup_ && setup_->geometry)
        return readBothAxes();
    TableReading r;
    if (PortStatus s = table_.read(r); !s)
        throw Fault{FailureCode::TableComms, "table: " + s.error};
    if (const std::string alarm = r.alarm(); !alarm.empty()) {
        const FailureCode code = r.estop       ? FailureCode::Estop
                                 : r.door_open ? FailureCode::Interlock
                                 : r.watchdog  ? FailureCode::Watchdog
                                               : FailureCode::TableFault;
        throw Fault{code, "table: " + alarm};
    }
    return r;
}

void RunEngine::command(double rate_dps, double accel_dps2)
{
    // A two-axis table: the pose's turning axis, in the pose's sense.
    const PortStatus s = pose_ ? table_.commandAxisRate(pose_->turning, pose_->rate_sign * rate_dps, accel_dps2)
                               : table_.commandRate(rate_dps, accel_dps2);
    if (!s)
        throw Fault{FailureCode::TableComms, "table: " + s.error};
}

std::size_t RunEngine::aliveUnits() const
{
    std::size_t n = 0;
    for (const UnitRunData &d : report_.data)
        n += d.failure.empty() ? 1 : 0;
    return n;
}

void RunEngine::failUnit(std::size_t u, UnitProblem problem, const std::string &why)
{
    UnitRunData &d = report_.data[u];
    if (!d.failure.empty())
        return;
    d.failure = why;
    d.problem = std::move(problem);
    window_acc_[u].reset();
    collecting_static_[u] = false;
    notify(EngineEvent::Kind::UnitFailed, slotText(d.slot) + " (" + d.serial + "): " + why, d.slot);
    if (sink_begun_)
        record([&] { sink_.event("unit_failed", slotText(d.slot) + " (" + d.serial + "): " + why); });
    if (aliveUnits() == 0)
        throw Aborted{FailureCode::UnitFailed, "no unit left: every unit on the fixture failed"};
}

namespace {
double meanTemperatureC(const std::vector<ImuSample> &batch)
{
    double sum = 0;
    for (const ImuSample &x : batch)
        sum += x.temperature_c;
    return sum / double(batch.size());
}
}  // namespace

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
        if (!batch.empty()) {
            last_sample_ns_[u] = std::max(last_sample_ns_[u], batch.back().host_time_ns);
            if (thermal_)
                last_unit_c_[u] = meanTemperatureC(batch);
        }
        if (collecting_static_[u])
            static_samples_[u].insert(static_samples_[u].end(), batch.begin(), batch.end());
        if (window_acc_[u])
            window_acc_[u]->add(batch);
        const UnitHealth h = imus_.health(int(u));
        const std::string detail = h.error.empty() ? std::string() : ": " + h.error;
        const double silent_s = double(now - last_sample_ns_[u]) * 1e-9;
        using K = UnitProblem::Kind;
        if (h.vanished)
            failUnit(u, {K::Vanished, 0, -1, -1, 0, 0, 0, h.error}, "the unit vanished" + detail);
        else if (!h.open)
            failUnit(u, {K::PortClosed, 0, -1, -1, 0, 0, 0, h.error}, "the port is not open" + detail);
        else if (h.overflowed > baseline_[u].overflowed)
            failUnit(u, {K::SamplesLost, double(h.overflowed - baseline_[u].overflowed)},
                     std::to_string(h.overflowed - baseline_[u].overflowed) + " samples lost: the station read too slowly");
        else if (silent_s > setup_->unit_silence_s)
            failUnit(u, {K::Silent, silent_s}, "no samples for " + formatFixed(silent_s, 2) + " s");
    }
    if (chamber_watch_)
        watchChamber(false);  // a thermal run: the chamber's alarms, limits and door, soaking or turning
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

// Every unit streaming: samples arriving within the stream timeout; what was
// queued before is discarded. A broken port or a silent unit faults the run.
void RunEngine::waitForStreams()
{
    const std::size_t n = report_.data.size();
    const std::int64_t deadline = clock_.nowNs() + std::int64_t(setup_->stream_timeout_s * 1e9);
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
                throw Fault{FailureCode::UnitPort, slotText(setup_->units[u].slot) + ": " +
                                                       (h.error.empty() ? std::string("the port is not open") : h.error)};
            if (!batch.empty()) {
                streaming[u] = true;
                last_sample_ns_[u] = batch.back().host_time_ns;
            }
            all = all && streaming[u];
        }
        if (all)
            return;
        const std::int64_t now = clock_.nowNs();
        if (now >= deadline) {
            std::string silent;
            for (std::size_t u = 0; u < n; ++u)
                if (!streaming[u])
                    silent += (silent.empty() ? "" : ", ") + std::to_string(slotNumber(setup_->units[u].slot));
            throw Fault{FailureCode::UnitPort, "no samples within " + formatFixed(setup_->stream_timeout_s, 1) + " s from slot(s) " + silent};
        }
        clock_.sleepUntilNs(now + std::int64_t(setup_->table_poll_s * 1e9));
    }
}

// Polls the table until it stands still (measured rate within the rest
// tolerance, not in motion), pumping samples and watching for an abort;
// faults the run after timeout_s.
void RunEngine::waitForRest(double timeout_s)
{
    const std::int64_t deadline = clock_.nowNs() + std::int64_t(timeout_s * 1e9);
    for (;;) {
        checkAbort();
        const TableReading r = readTable();
        if (std::abs(r.measured_rate_dps) <= setup_->rest_tolerance_dps && !r.in_motion)
            return;
        if (clock_.nowNs() >= deadline)
            throw Fault{FailureCode::SettleTimeout, "table: not at rest within " + formatFixed(timeout_s, 1) + " s"};
        clock_.sleepUntilNs(clock_.nowNs() + std::int64_t(setup_->table_poll_s * 1e9));
        pump();
    }
}

// The samples of window i, [t0, t1_ns), are in once a later one arrived from
// each unit; a unit with none within the silence time fails.
void RunEngine::waitForWindowEnd(std::size_t i, std::int64_t t1_ns)
{
    const std::size_t n = report_.data.size();
    const std::int64_t late = t1_ns + std::int64_t(setup_->unit_silence_s * 1e9);
    for (;;) {
        bool all = true;
        for (std::size_t u = 0; u < n; ++u)
            all = all && (!window_acc_[u] || window_acc_[u]->complete());
        if (all)
            return;
        if (clock_.nowNs() >= late) {
            for (std::size_t u = 0; u < n; ++u)
                if (window_acc_[u] && !window_acc_[u]->complete())
                    failUnit(u, {UnitProblem::Kind::NoSamplesAfterWindow, 0, int(i)}, "no samples after the end of window " + std::to_string(i + 1));
            return;
        }
        checkAbort();
        clock_.sleepUntilNs(clock_.nowNs() + 2'000'000);
        pump();
    }
}

// Window i starts: its description and the time left (this window onwards at
// the physical minimum).
void RunEngine::reportProgress(std::size_t i, const PlannedWindow &w, double averaging_s)
{
    Profile none = setup_->profile;
    none.static_capture_s = 0;
    EngineEvent e;
    e.kind = EngineEvent::Kind::Progress;
    e.state = state_.load();
    e.window = int(i);
    e.windows = int(plan_.size());
    e.time_left_s = positionedMinimumS(none, i);
    if (setup_->geometry)
        e.pose = poseView(*setup_->geometry, poses_[i]);
    if (thermal_)
        e.chamber = last_chamber_;  // the operator view's devices panel
    e.text = toString(w.phase) + " about " + w.axis + " at " + formatFixed(w.rate_dps, 1) + " deg/s for " + formatFixed(averaging_s, 2) + " s";
    if (observer_)
        observer_->onEvent(e);
}

void RunEngine::accelerate(double rate_dps, double accel_dps2)
{
    enter(RunState::Accelerate);
    command(rate_dps, accel_dps2);
    commanded_rate_ = rate_dps;
}

namespace {

// Noise-mode settle (SettleCriteria::Mode::Noise): the readings (t s, rate)
// of the last time_s show no trend beyond their own noise: the fitted slope
// within 2 standard errors of zero, or its change over time_s below a
// hundredth of the tolerance (a noise-free table).
bool noTrendBeyondNoise(const std::deque<std::pair<double, double>> &r, const SettleCriteria &c)
{
    const double n = double(r.size());
    if (r.size() < 4)
        return false;
    double mt = 0, mr = 0;
    for (const auto &[t, v] : r) {
        mt += t / n;
        mr += v / n;
    }
    double sxx = 0, sxy = 0;
    for (const auto &[t, v] : r) {
        sxx += (t - mt) * (t - mt);
        sxy += (t - mt) * (v - mr);
    }
    if (sxx <= 0)
        return false;
    const double b = sxy / sxx;
    double ss = 0;
    for (const auto &[t, v] : r)
        ss += std::pow(v - mr - b * (t - mt), 2);
    const double se_b = std::sqrt(ss / (n - 2) / sxx);
    return std::abs(b) <= 2 * se_b || std::abs(b) * c.time_s <= c.tolerance_dps / 100;
}

}  // namespace

// Waits until the measured rate stays within the tolerance for the settle
// time (true) or the timeout passes (false, last_rate_dps the last reading);
// in noise mode, until also the readings of the last settle time show no
// trend beyond their own noise.
bool RunEngine::settle(double rate_dps, const SettleCriteria &criteria, double &last_rate_dps)
{
    enter(RunState::Settle);
    const auto poll_ns = std::int64_t(setup_->table_poll_s * 1e9);
    const std::int64_t deadline = clock_.nowNs() + std::int64_t(criteria.timeout_s * 1e9);
    std::int64_t inside_since = -1;
    std::deque<std::pair<double, double>> recent;  // (s since inside_since, measured rate) of the last time_s
    for (;;) {
        checkAbort();
        const std::int64_t now = clock_.nowNs();
        const TableReading r = readTable();
        last_rate_dps = r.measured_rate_dps;
        if (std::abs(r.measured_rate_dps - rate_dps) <= criteria.tolerance_dps) {
            if (inside_since < 0)
                inside_since = now;
            const double t = double(now - inside_since) * 1e-9;
            recent.emplace_back(t, r.measured_rate_dps);
            while (recent.front().first < t - criteria.time_s)
                recent.pop_front();
            if (t >= criteria.time_s && (criteria.mode == SettleCriteria::Mode::Hold || noTrendBeyondNoise(recent, criteria)))
                return true;
        } else {
            inside_since = -1;
            recent.clear();
        }
        if (now >= deadline)
            return false;
        clock_.sleepUntilNs(std::min(deadline, now + poll_ns));
        pump();
    }
}

// Commands a rate and waits until it is settled. A timeout re-commands the
// rate up to criteria.retries times, then faults the run.
void RunEngine::rampTo(double rate_dps, double accel_dps2, const SettleCriteria &criteria, bool commanded)
{
    for (int attempt = 0;; ++attempt) {
        if (attempt > 0 || !commanded)  // commanded: already sent at the end of the last window
            accelerate(rate_dps, accel_dps2);
        double last_rate = 0;
        if (settle(rate_dps, criteria, last_rate))
            return;
        const std::string why = "the table did not settle at " + formatFixed(rate_dps, 3) + " deg/s within " +
                                formatFixed(criteria.timeout_s, 2) + " s (measured " + formatFixed(last_rate, 4) + " deg/s, tolerance " +
                                formatFixed(criteria.tolerance_dps, 4) + ")";
        if (attempt >= criteria.retries)
            throw Fault{FailureCode::SettleTimeout, "table: " + why + " after " + std::to_string(attempt) + " retries"};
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
