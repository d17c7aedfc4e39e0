#pragma once
// The calibration run: a fixed sequence of phases that drives the table and
// reads the fixture's IMUs through the ports of run_ports.h, and hands every
// result to a RunSink (the results database). No UI, no Qt, no devices: the
// CLI, the GUI and the tests run the same engine. Each phase is one private
// member of RunEngine; run() calls them in this order and reports each as a
// RunState (a state may be entered many times inside the window loop):
//   Connect        the table connects and identifies itself
//   Preflight      no alarm on the table, servo enabled, every unit streaming,
//                  serials entered and unique; then the run is recorded (Running)
//   StaticCapture  the table at rest; every unit's samples for the profile's duration
//   SizeAveraging  Allan deviation of each capture -> averaging time per rate
//   for each window of the expanded profile:
//     Orient       table to rest and an operator prompt when the fixture axis changes
//     Accelerate   rate command (skipped when the rate equals the previous window's)
//     Settle       measured rate within tolerance for the settle time (timeout, retries)
//     Average      samples by host timestamp over [t0, t0 + T), table rate read alongside
//   ComputeM, Verify, Judge
//                  per unit (analyzeUnit, one call): M, M^-1 and uncertainty from the
//                  calibration windows; the verification windows with M^-1 applied;
//                  the limit checks and the verdict. The three states are reported
//                  back to back.
//   SafeStop       the table commanded to stop (entered on every way out, also
//                  after a fault; before Store, so nothing slow runs first);
//                  a thermal run's chamber sent to its safe state as well
//
// A thermal profile (Profile::thermal, docs/chamber.md "The thermal phase")
// runs Connect and Preflight once (the chamber connected and read too), then
// for each set point in order: Soak (the chamber commanded, the table at rest,
// the soak rule fed until it settles; EngineEvent::Kind::Soak reports it),
// StaticCapture, SizeAveraging and the windows as above (each WindowStats
// carries thermal_step), the table to rest and the set point's analysis;
// after the last set point ComputeM/Verify/Judge assemble the thermal model
// per unit (run_engine_thermal.cpp). A chamber alarm, tripped limit or open
// door at any time (soaking or turning) faults the run like an e-stop.
//   Store          the outcome, results and raw-data references, in one commit
//   Done | Aborted | Faulted   final
//
// Faults: a table alarm (fault, e-stop, interlock, watchdog), a table that does
// not answer or does not settle after its retries, or a failing results store
// end the run (Faulted: the run is recorded Aborted with the reason). A unit
// that vanishes, falls silent or stops delivering samples fails that unit only;
// the run ends early (Failed) when no unit is left. An abort request (operator,
// signal) ends the run at the next poll (Aborted). In every case the table is
// commanded to stop before run() returns.
//
// Threads: run() blocks on the calling thread; requestAbort() and state() may be
// called from any other thread.

#include "imualign/core/failure_code.h"
#include "imualign/core/profile.h"
#include "imualign/core/run_analysis.h"
#include "imualign/core/run_ports.h"
#include "imualign/core/table_geometry.h"
#include "imualign/core/thermal_soak.h"

#include <atomic>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace imualign {

enum class RunState {
    Idle, Connect, Preflight, StaticCapture, SizeAveraging, Orient, Accelerate, Settle, Average,
    ComputeM, Verify, Judge, Store, SafeStop, Done, Aborted, Faulted,
    Soak,  // a thermal run: the chamber goes to a set point and the units soak (added last: the values above keep theirs)
};
std::string toString(RunState state);

struct EngineEvent {
    enum class Kind {
        State,      // entered `state`
        Progress,   // window `window` of `windows` started; time_left_s estimated
        Info,       // a line for the log (averaging decision, retries ...)
        Warning,
        UnitFailed, // `slot` failed; text says why
        Fault,      // the run cannot go on; text says why
        Prompt,     // an operator prompt was raised (text); the OperatorPort answers it
        Soak,       // a thermal run's soak at set point `thermal_step`: chamber_c, unit_c,
                    // stable_s, time_left_s (until the soak's timeout), soak_state
    };
    Kind kind = Kind::Info;
    RunState state = RunState::Idle;
    std::string text;
    int slot = -1;
    int window = -1;              // Progress, Prompt: 0-based index into the expanded plan
    int windows = 0;
    int step = -1;                // Prompt: 0-based index into Profile::steps (WindowStats::step)
    double time_left_s = 0;
    std::string fixture_axis_up;  // Prompt of a mount: the fixture axis to point up ("+x" ... "-z"), else empty
    std::optional<FailureCode> code;  // Fault: the run's code for it (text is the engine's sentence)
    // Progress on a two-axis table (RunSetup::geometry): how the table stands
    // for the window (table_geometry.h), which the operator view draws; else empty.
    std::optional<PoseView> pose;
    // Soak (a thermal run): the set point (0-based index into ThermalPlan::set_points, of
    // thermal_steps), the chamber air, each unit's own temperature in slot order (NaN: no
    // reading this time; a failed unit's NaN too), how long the soak rule has held
    // (stable_s, of the rule's stable_for_s) and what it says ("waiting", "settled" ...).
    int thermal_step = -1;
    int thermal_steps = 0;
    double set_point_c = 0;
    double chamber_c = 0;
    std::vector<double> unit_c;
    double stable_s = 0;
    double stable_for_s = 0;
    std::string soak_state;
    // Added for the operator view's soak panel and devices panel (issue 21's GUI);
    // Soak events, and a thermal run's Progress events for `chamber`:
    // the chamber's last reading (set point held, ramp, running, alarm, limits,
    // door); the soak rule's band (set point +- chamber_tolerance_c), the
    // units' rate limit and the timeout (s, from the soak's start; time_left_s
    // counts down to it); whether the air is in the band; per unit in slot
    // order its rate (C/min over the rule's window, NaN: none yet) and whether
    // it is stable. A unit alive and not stable is holding the step.
    std::optional<ChamberReading> chamber;
    double chamber_tolerance_c = 0;
    double unit_rate_limit_c_per_min = 0;
    double soak_timeout_s = 0;
    bool chamber_in_band = false;
    std::vector<double> unit_rate_c_per_min;
    std::vector<bool> unit_stable;
};

struct UnitSetup {
    int slot = 0;
    std::string serial;
    Eigen::Matrix3d fixture_R_unit = Eigen::Matrix3d::Identity();
};

struct RunSetup {
    Profile profile;
    std::vector<UnitSetup> units;          // one per fixture slot in use, in slot order
    StationCapabilities station;
    double table_poll_s = 0.02;            // table read period while settling and averaging
    double stream_timeout_s = 3.0;         // preflight: each unit must deliver samples within this
    double unit_silence_s = 1.0;           // a unit with no sample this long during a window fails
    double rest_tolerance_dps = 0.05;      // "at rest" before a mount prompt
    // A two-axis table: each window's pose is reached by positioning (no
    // mount prompt), both axes read and watched; empty: a single-axis table.
    std::optional<TableGeometry> geometry;
    PositioningSpec positioning;
    // A thermal run: the soak's poll period (chamber and units read, the soak
    // rule fed, a Soak event; at most a tenth of the rule's rate_window_s)
    // and the chamber's read period while the table
    // turns (an alarm, a tripped limit or an open door faults the run).
    double soak_poll_s = 0.5;
    double chamber_poll_s = 1.0;
};

// The latitude the run's analysis takes for the Earth-rate term of every
// unit (UnitRunData::latitude_deg): the station's, or none (the full Omega_E
// as a bound) on a two-axis table. The run manifest records it for `analyze`.
std::optional<double> analysisLatitudeDeg(const RunSetup &setup);

enum class RunStatus { Passed, Failed, Aborted };

struct RunReport {
    RunStatus status = RunStatus::Aborted;
    RunState final_state = RunState::Aborted;
    std::vector<FailureCode> failure_codes;  // why it did not pass (failure_code.h); empty when it passed
    std::string message;                     // why the run did not pass, for a person
    std::string run_id;                      // from the sink
    TableInfo table;
    AveragingDecision averaging;
    std::vector<UnitRunData> data;           // raw material per unit (what analyze recomputes from)
    std::vector<UnitAnalysis> units;         // answers per unit (empty when the run aborted before ComputeM)
    bool table_stopped = false;              // stopAll() succeeded on the way out
    std::string stop_error;
    double table_time_s = 0;                 // from the static capture's start to rest at the end
    double physical_minimum_s = 0;           // the profile's ramps, settles, averages and static capture
    std::int64_t started_ns = 0;
    std::vector<ThermalStepRecord> thermal_steps;  // a thermal run only (thermal_result.h)
    // A thermal run only (zero / false / empty otherwise). table_time_s is then
    // the sum of the set points' measure_s and physical_minimum_s the sum of
    // their physical minima; chamber_time_s runs from the first set point's
    // command to the table at rest after the last, soak_time_s is the sum of
    // the soaks (the overhead of the run is chamber_time_s - soak_time_s - table_time_s).
    ChamberInfo chamber;                     // identity from connect
    bool chamber_safe = false;               // safeState() succeeded on the way out
    std::string chamber_error;               // why it did not
    double chamber_time_s = 0;
    double soak_time_s = 0;
};

// The durable record of a run. Calls come from the engine's thread, in order:
// begin, then windows and events, then finish (also after a fault, when begin
// succeeded). A failure throws (std::exception) and faults the run.
class RunSink {
public:
    virtual ~RunSink() = default;
    virtual std::string begin(const RunSetup &setup) = 0;
    // One table window (or the static capture) for every unit that took part.
    virtual void windowDone(const std::vector<std::pair<int, WindowStats>> &per_slot) = 0;
    virtual void event(const std::string &kind, const std::string &message) = 0;
    // A thermal run: set point `record.index` measured (after its windows,
    // before its analysis). Nothing by default.
    virtual void thermalStepDone(const ThermalStepRecord &record) { (void)record; }
    virtual void finish(const RunReport &report) = 0;
};

class RunObserver {
public:
    virtual ~RunObserver() = default;
    virtual void onEvent(const EngineEvent &event) = 0;
};

class RunEngine {
public:
    RunEngine(TablePort &table, SamplePort &imus, ClockPort &clock, OperatorPort &op, RunSink &sink,
              RunObserver *observer = nullptr);

    // The station's temperature chamber, for a thermal profile (not owned;
    // nullptr: none). Set before run().
    void setChamber(ChamberPort *chamber) { chamber_ = chamber; }

    // Validates (throws PreconditionError naming every problem) and runs.
    RunReport run(const RunSetup &setup);

    void requestAbort(const std::string &why);
    RunState state() const { return state_.load(); }

    // The profile's physical minimum table time under an averaging decision:
    // static capture + for each window ramp |dw| / accel, settle time after a
    // ramp, averaging time; + ramps to rest for each remount and at the end.
    // On a two-axis table the run's minimum adds the positioning moves
    // (positioningMinimumS, table_geometry.h): see positionedMinimumS.
    static double physicalMinimumS(const Profile &profile, const std::vector<PlannedWindow> &plan,
                                   const AveragingDecision &decision);

private:
    struct Fault;
    struct Aborted;
    // The phases, in run() order (see the top of this file).
    void prepare(const RunSetup &setup);
    void connect();
    void preflight();
    void staticCapture();
    void sizeAveraging();
    void runWindow(std::size_t i);
    void orient(std::size_t i, const PlannedWindow &w);
    // A two-axis table (run_engine_positioning.cpp): to rest, the held axis
    // moved to its position (in position awaited), the turning axis chosen.
    void position(std::size_t i, const PlannedWindow &w);
    void awaitInPosition(int axis, double target_deg);
    void planPoses();
    TableReading readBothAxes();
    Eigen::Vector3d windowAxisFixture(std::size_t i) const;
    // physicalMinimumS of the plan from window `from` on, with the positioning
    // moves of a two-axis table (from the current pose) added.
    double positionedMinimumS(const Profile &profile, std::size_t from) const;
    void accelerate(double rate_dps, double accel_dps2);
    bool settle(double rate_dps, const SettleCriteria &criteria, double &last_rate_dps);
    void average(std::size_t i, const PlannedWindow &w, double averaging_s);
    void commandNextMove(std::size_t i);
    void finishMotion();
    void judge();
    void fail(RunStatus status, FailureCode code, const std::string &message);
    void safeStop();
    void store(RunState &final_state);
    // A thermal run (run_engine_thermal.cpp).
    void prepareThermal();
    void runThermal();
    void soak(std::size_t k, ThermalStepRecord &record);
    void measureSetPoint(std::size_t k, ThermalStepRecord &record);
    void analyzeSetPoint(std::size_t k);
    void judgeThermal();
    void chamberSafe();
    void watchChamber(bool force);
    ChamberReading readChamber();
    void reportSoak(std::size_t k, const ThermalSoak &soak, double timeout_s);
    // The phases' building blocks.
    void waitForStreams();
    void promptMount(std::size_t i, const PlannedWindow &w);
    void waitForRest(double timeout_s);
    void waitForWindowEnd(std::size_t i, std::int64_t t1_ns);
    void reportProgress(std::size_t i, const PlannedWindow &w, double averaging_s);
    void enter(RunState s);
    void notify(EngineEvent::Kind kind, const std::string &text, int slot = -1, std::optional<FailureCode> code = std::nullopt);
    void checkAbort();
    TableReading readTable();
    void command(double rate_dps, double accel_dps2);
    void pump();
    void failUnit(std::size_t u, UnitProblem problem, const std::string &why);
    std::size_t aliveUnits() const;
    void rampTo(double rate_dps, double accel_dps2, const SettleCriteria &criteria, bool commanded = false);
    void waitUntilNs(std::int64_t t_ns, bool read_table, double *rate_sum, int *reads);
    // Runs a sink call; its failure becomes a "database" fault.
    template <class F>
    void record(F &&f);

    TablePort &table_;
    SamplePort &imus_;
    ClockPort &clock_;
    OperatorPort &op_;
    RunSink &sink_;
    RunObserver *observer_;
    ChamberPort *chamber_ = nullptr;
    std::atomic<RunState> state_{RunState::Idle};
    std::atomic<bool> abort_{false};
    std::mutex abort_mutex_;
    std::string abort_reason_;

    // Per-run working state.
    const RunSetup *setup_ = nullptr;
    RunReport report_;
    std::vector<std::vector<ImuSample>> static_samples_;
    std::vector<std::optional<WindowAccumulator>> window_acc_;
    std::vector<std::int64_t> last_sample_ns_;
    std::vector<bool> collecting_static_;
    std::vector<UnitHealth> baseline_;
    std::vector<SampleClock> clocks_;  // per unit, from the run's record on
    std::vector<PlannedWindow> plan_;
    std::string mounted_;              // the fixture axis up; empty until the first prompt
    std::vector<TablePose> poses_;     // two-axis table: each window's pose
    std::optional<TablePose> pose_;    // the pose the table stands in; empty until the first positioning
    TableReading axes_read_[2];        // two-axis table: each axis' last reading
    std::int64_t table_t0_ns_ = 0;     // the static capture's start (0: not reached)
    std::int64_t static_end_ns_ = 0;
    double commanded_rate_ = 0;
    bool settle_pending_ = false;      // commanded_rate_ sent at the end of a window (overlap), not yet settled
    bool sink_begun_ = false;
    // A thermal run's working state (run_engine_thermal.cpp).
    bool thermal_ = false;             // the profile has a thermal plan
    bool chamber_watch_ = false;       // read the chamber in pump() (from the first command on)
    int thermal_step_ = -1;            // the set point being measured (-1: none)
    std::int64_t chamber_read_ns_ = 0; // last chamber read
    std::int64_t chamber_t0_ns_ = 0;   // first set-point command
    double chamber_sum_c_ = 0;         // chamber air summed over the set point's measurement
    int chamber_reads_ = 0;
    std::vector<double> last_unit_c_;  // per unit: the mean temperature of its last batch (NaN: none)
    std::optional<ChamberReading> last_chamber_;  // the chamber's last reading (for the observer's events)
    std::vector<std::vector<bool>> flagged_;   // [set point][unit]: sensor vs chamber beyond the limit
    std::vector<std::vector<UnitAnalysis>> point_analysis_;  // [set point][unit]
    std::vector<std::vector<UnitThermalPoint>> point_data_;   // [set point][unit]
    std::vector<std::vector<std::optional<StaticNoise>>> point_noise_;  // [set point][unit]: the static capture's
    std::size_t thermal_ref_ = 0;      // the reference set point (ThermalPlan::reference_index resolved)
    double thermal_table_s_ = 0;       // the set points' measure_s so far
    double thermal_minimum_s_ = 0;     // their physical minima so far
    bool thermal_done_ = false;        // every set point measured (the totals are final)
};

}  // namespace imualign
