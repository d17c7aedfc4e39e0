#pragma once
// Plain records the run engine writes and the UI/CLI read through the
// results store. Units in names; times as UTC QDateTime (stored ISO 8601, ms).

#include "imualign/core/thermal_result.h"

#include <Eigen/Core>

#include <QDateTime>
#include <QString>

#include <optional>
#include <vector>

namespace imualign::db {

enum class RunStatus { Running, Passed, Failed, Aborted, Error };
enum class Verdict { Pending, Pass, Fail, Error };
enum class StepKind { Static, Rotation, Verification };

QString toString(RunStatus s);
QString toString(Verdict v);
QString toString(StepKind k);
std::optional<RunStatus> runStatusFromString(const QString &s);
std::optional<Verdict> verdictFromString(const QString &s);
std::optional<StepKind> stepKindFromString(const QString &s);

struct RunUnit {
    int slot = 0;           // 0..15
    QString serial;
    QString part_number;    // recorded on first sight of the serial
    QString model;
};

// A thermal run's chamber totals (core RunReport; schema 6, central 4; part
// of the run's chain hash): chamber time from the first set point's command
// to the table at rest after the last, the sum of the soaks, and whether the
// chamber confirmed its safe state on the way out. Absent for a rate-only run.
struct ChamberTotals {
    double chamber_time_s = 0;
    double soak_time_s = 0;
    bool chamber_safe = false;
};

// Everything known when a run starts: what will produce its results.
struct RunHeader {
    QString uuid;                   // empty: the store generates one
    QString station_id;
    QString fixture_id;
    int fixture_slots = 1;
    QString operator_name;
    QString software_version;
    QString source_revision;
    QString profile_name;
    QString profile_version;
    QString profile_sha256;
    QString limits_version;
    QString station_config_sha256;
    std::optional<qint64> sim_seed;  // set in simulation
    QDateTime started_utc;           // invalid: now
    std::vector<RunUnit> units;
};

struct StepRecord {
    int slot = 0;
    int seq = 0;
    StepKind kind = StepKind::Rotation;
    QString unit_axis;                                   // "+x", "-z", "none", "skew"
    Eigen::Vector3d axis_unit = Eigen::Vector3d::UnitX();  // table axis in the unit frame
    double commanded_rate_dps = 0;
    double measured_rate_dps = 0;
    double window_start_s = 0;
    double window_s = 0;
    qint64 sample_count = 0;
    qint64 dropped_frames = 0;
    qint64 corrupt_frames = 0;
    qint64 saturated_samples = 0;
    Eigen::Vector3d gyro_mean_dps = Eigen::Vector3d::Zero();
    Eigen::Vector3d gyro_std_dps = Eigen::Vector3d::Zero();
    std::optional<double> temperature_c;
    std::optional<int> thermal_step;                     // a thermal run's set point (ThermalStepRecord::index); schema 5
};

// One limit check of a unit as stored (core/limit_check.h: ids and rules).
struct LimitCheckRecord {
    QString id;              // stable, e.g. "residual_misalignment_deg"
    double value = 0;        // in `unit`; NaN when not a number
    double u = 0;            // standard uncertainty; 0 where none is estimated
    double limit = 0;
    QString unit;            // "deg", "ppm", "fraction", "samples"
    bool passed = true;
};

struct UnitResult {
    int slot = 0;
    Verdict verdict = Verdict::Pending;
    QString failure_reason;
    Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
    Eigen::Matrix3d M_inv = Eigen::Matrix3d::Identity();
    Eigen::Matrix3d M_u = Eigen::Matrix3d::Zero();
    Eigen::Vector3d bias_dps = Eigen::Vector3d::Zero();
    Eigen::Matrix3d phi_deg = Eigen::Matrix3d::Zero();        // off-diagonal used
    Eigen::Vector3d scale_error_ppm = Eigen::Vector3d::Zero();
    std::optional<double> residual_misalignment_deg;
    std::optional<double> residual_scale_error_ppm;
    std::optional<double> arw_deg_per_rt_h;
    std::optional<double> bias_instability_dph;
    std::optional<double> averaging_time_s;
    std::vector<LimitCheckRecord> checks;  // the verdict's limit checks, in analysis order (none before schema 4)
    bool has_matrix = true;  // false: the unit failed before M existed (only the verdict is stored)
    // A thermal run (schema 5, docs/records.md "Thermal records"): the estimates
    // per set point, the model M(T), bias(T) and the held-out check, as the
    // engine made them (core/thermal_result.h). Absent for a rate-only run.
    std::optional<UnitThermal> thermal;
};

struct RawDataRef {
    int slot = 0;
    QString path;
    QString sha256;
    qint64 bytes = 0;
};

struct RunOutcome {
    RunStatus status = RunStatus::Passed;  // not Running
    QStringList failure_codes;
    QString failure_message;
    QDateTime ended_utc;                   // invalid: now
    std::vector<UnitResult> units;         // one per slot that has an outcome
    std::vector<RawDataRef> raw_data;
    std::vector<ThermalStepRecord> thermal_steps;  // a thermal run's set points (schema 5); empty otherwise
    std::optional<ChamberTotals> chamber;          // a thermal run (schema 6); empty otherwise
};

// ---- read side ----

struct HistoryRow {
    QString run_uuid;
    QString station_id;
    QString fixture_id;
    int slot = 0;
    QString operator_name;
    QString profile_name;
    QString profile_version;
    QDateTime started_utc;
    QDateTime ended_utc;
    RunStatus status = RunStatus::Running;
    Verdict verdict = Verdict::Pending;
    QString failure_reason;
    bool interrupted = false;  // 'running', but its writer is gone: interrupted, not yet recovered
    std::optional<ChamberTotals> chamber;  // a finished thermal run
};

struct UnitAlignment {
    QString serial;
    QString run_uuid;
    QString station_id;
    QDateTime ended_utc;
    QString software_version;
    QString source_revision;
    QString profile_name;
    QString profile_version;
    QString limits_version;
    QString chain_hash;
    std::optional<qint64> sim_seed;        // the run was simulated (its seed); every export says so
    Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
    Eigen::Matrix3d M_inv = Eigen::Matrix3d::Identity();
    Eigen::Matrix3d M_u = Eigen::Matrix3d::Zero();
    Eigen::Vector3d bias_dps = Eigen::Vector3d::Zero();
    Eigen::Matrix3d phi_deg = Eigen::Matrix3d::Zero();
    Eigen::Vector3d scale_error_ppm = Eigen::Vector3d::Zero();
    std::vector<LimitCheckRecord> checks;  // the run's limit checks of this unit
    std::optional<UnitThermal> thermal;    // the run's temperature record of this unit (a thermal run)
    std::optional<ChamberTotals> chamber;  // the run's chamber totals (a thermal run)
};

enum class YieldGroup { Day, Station, FixtureSlot };

struct YieldRow {
    QString group;  // "2026-12-13", a station id, or "fixture/slot"
    qint64 units_tested = 0;
    qint64 units_passed = 0;
    double yield() const { return units_tested ? double(units_passed) / double(units_tested) : 0.0; }
};

struct Distribution {
    QString quantity;  // e.g. "phi_xy_deg"
    qint64 count = 0;
    double mean = 0;
    double std_dev = 0;
    double min = 0;
    double max = 0;
};

struct StatsFilter {
    QDateTime since_utc;   // invalid: unbounded
    QDateTime until_utc;   // invalid: unbounded
    QString station_id;    // empty: all
};

struct StatsReport {
    std::vector<YieldRow> yield_by_day;
    std::vector<YieldRow> yield_by_station;
    std::vector<YieldRow> yield_by_slot;
    std::vector<Distribution> distributions;  // six angles, three scale errors (passing units)
    // First-order temperature coefficients of passing units with a model:
    // bias per C, scale error per C, misalignment per C (ResultsStore::thermalDistributions).
    std::vector<Distribution> thermal_distributions;
    qint64 serials_tested = 0;
    qint64 serials_retested = 0;  // serials with more than one run in the period
    double retestRate() const { return serials_tested ? double(serials_retested) / double(serials_tested) : 0.0; }
};

// One run in full, as stored (reports and certificates read it).
struct RunEvent {
    QDateTime time_utc;
    QString kind;     // e.g. "run-start", "prompt", "mounted", "unit_failed", "table-identity", "run-end"
    QString actor;    // operator name, "engine" or "station"
    QString message;
};

struct RunDetails {
    RunHeader header;                  // uuid, provenance, started_utc; units with part number and model
    QDateTime ended_utc;               // invalid while running
    RunStatus status = RunStatus::Running;
    QStringList failure_codes;
    QString failure_message;
    std::optional<qint64> chain_seq;   // empty while running
    QString chain_hash;
    std::vector<UnitResult> units;     // one per unit of the run, slot order: verdict and reason always,
                                       // has_matrix false when it has no results row
    std::vector<StepRecord> steps;     // by slot, then seq (seq 0: the static capture)
    std::vector<RunEvent> events;      // in the order they were logged
    std::vector<RawDataRef> raw_data;  // by slot
    std::vector<ThermalStepRecord> thermal_steps;  // a thermal run's set points, in index order (schema 5)
    std::optional<ChamberTotals> chamber;          // a finished thermal run's chamber totals (schema 6)
};

// A page of the list of runs (the GUI's history), newest first.
struct RunSummary {
    QString run_uuid;
    QString station_id;
    QString fixture_id;
    QString operator_name;
    QString profile_name;
    QString profile_version;
    QDateTime started_utc;
    QDateTime ended_utc;               // invalid while running
    RunStatus status = RunStatus::Running;
    int units = 0;                     // units in the run, and how many of them have each verdict
    int passed = 0;
    int failed = 0;
    int errors = 0;
    int pending = 0;
    QStringList serials;               // slot order
    std::vector<Verdict> verdicts;     // slot order, with serials
    std::optional<qint64> sim_seed;    // set when the run was simulated
};

struct RunFilter {
    QString serial_contains;              // empty: any; else a unit's serial contains it (ASCII case-insensitive)
    std::optional<Verdict> unit_verdict;  // a unit with this verdict (the same unit as serial_contains when both)
    std::optional<RunStatus> status;      // the run's status
    QDateTime since_utc;                  // started at or after (invalid: unbounded)
    QDateTime until_utc;                  // started before (invalid: unbounded)
    QString station_id;                   // empty: all
};

struct RunPage {
    std::vector<RunSummary> runs;      // at most the limit asked for
    qint64 total = 0;                  // runs matching the filter
};

struct CheckReport {
    bool integrity_ok = false;
    QString integrity_message;
    qint64 finished_runs = 0;
    qint64 chain_breaks = 0;
    QStringList problems;  // first problems found, each naming the run
    bool ok() const { return integrity_ok && chain_breaks == 0 && problems.isEmpty(); }
};

}  // namespace imualign::db
