#pragma once
// Calibration profiles (resources/profiles/*.json, format in docs/run.md):
// what the station does to a fixture, step by step, and the limits a unit is
// judged against. A profile is parsed strictly (unknown keys are errors naming
// the key) and validated against the station's table before anything moves.
//
// Frames: a step turns the table about one fixture axis ("+x" ... "-z"); on a
// single-axis table the operator mounts the fixture with that axis along the
// table's rotation axis. Rates in deg/s, accelerations in deg/s^2, times in s.

#include "imualign/core/thermal_profile.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace imualign {

struct SettleCriteria {
    // Hold: every reading within the tolerance for time_s. Noise (issue 22):
    // the readings of the last time_s (at least 4) all within the tolerance
    // and their fitted trend not beyond the measured rate's own noise: the
    // slope within 2 standard errors of zero, or its change over time_s
    // below a tenth of the tolerance (docs/run.md, "Settle").
    enum class Mode { Hold, Noise };
    Mode mode = Mode::Hold;
    double tolerance_dps = 0.05;  // |measured - commanded| within this ...
    double time_s = 0.3;          // ... continuously for this long (noise: the span of the statistics)
    double timeout_s = 10.0;      // from the rate command (includes the ramp)
    int retries = 1;              // re-commands after a timeout before the step faults
};

struct AveragingSpec {
    enum class Mode { Fixed, Auto };
    Mode mode = Mode::Fixed;
    double time_s = 2.0;          // fixed mode
    // Auto mode (article Example 3): the noise limit w sin(Psi_T) / k, read
    // off the static capture's Allan deviation at each rotation rate.
    double accuracy_deg = 0.01;   // Psi_T
    double noise_ratio = 10.0;    // k
    double min_s = 0.5;
    double max_s = 20.0;
    bool whole_revolutions = true;  // round up to whole table revolutions at each rate
};

enum class StepPhase { Calibration, Verification };
enum class RateOrder { PlusMinus, PlusMinusMinusPlus };

// One group of windows about one fixture axis.
struct ProfileStep {
    StepPhase phase = StepPhase::Calibration;
    // The fixture direction the table turns about: "+x" ... "-z", or a unit
    // vector written as a list ("axis": [1, 1, 0], normalised by the parser;
    // axis then reads "[0.7071, 0.7071, 0.0000]"). axis_fixture is its vector.
    std::string axis = "+z";
    Eigen::Vector3d axis_fixture = Eigen::Vector3d::UnitZ();
    std::vector<double> rates_dps;        // magnitudes > 0
    RateOrder order = RateOrder::PlusMinusMinusPlus;
    std::optional<double> accel_dps2;     // empty: the profile's motion default
    std::optional<SettleCriteria> settle; // empty: the profile's motion default
    std::optional<double> averaging_s;    // fixed override for this step
};

struct ProfileLimits {
    std::string version = "1";
    double max_residual_misalignment_deg = 0.02;   // after correction, per verification axis
    double max_residual_scale_error_ppm = 500;     // after correction
    double max_uncertainty_deg = 0.005;            // largest standard uncertainty of a misalignment angle
    double max_dropped_fraction = 0.001;           // of the unit's frames over the run
    double max_misalignment_deg = 2.0;             // raw, before correction: beyond is a defective unit
    double max_scale_error_ppm = 20000;            // raw
};

struct Profile {
    std::string name;
    std::string version;          // the profile's own version ("profile_version")
    std::string description;
    // The product the profile tests ("product" object, optional): recorded
    // with every unit first seen in a run of this profile (certificates).
    std::string product_model;
    std::string product_part_number;
    std::string sha256;           // of the file's bytes, filled by the parser
    double static_capture_s = 10;
    double accel_dps2 = 200;      // motion default
    SettleCriteria settle;        // motion default
    AveragingSpec averaging;
    std::vector<ProfileStep> steps;
    ProfileLimits limits;
    std::optional<ThermalPlan> thermal;   // a thermal profile: the steps run at every set point (thermal_profile.h)
};

// What the station can do, for validation.
struct StationCapabilities {
    double max_rate_dps = 0;        // table
    double max_accel_dps2 = 0;      // table
    double imu_range_dps = 0;       // the units under test
    int table_axes = 1;             // 2: a two-axis table with its geometry (positions instead of mount prompts)
    // Station latitude (deg, -90 .. 90; station file "latitude_deg"); empty:
    // not configured (the Earth-rate terms take the full Omega_E as a bound).
    std::optional<double> latitude_deg;
    std::vector<std::string> mountable_axes = {"+x", "-x", "+y", "-y", "+z", "-z"};  // operator mounts
    // The station's temperature chamber (station file "chamber"); empty: none,
    // and a thermal profile cannot run.
    struct Chamber {
        double min_set_point_c = -40;
        double max_set_point_c = 85;
        double max_ramp_c_per_min = 0;  // 0: no ramp register (only step changes)
        bool table_inside = false;
        // Chamber seconds per second of the station's clock (added for issue 21's
        // simulated station): 1 for a real chamber; imualign-sim's chamber runs
        // faster (--chamber-time-scale), and the session then hands the engine
        // the profile's soak rules in station time (docs/chamber.md). Validation
        // converts a ramp's chamber time with it.
        double time_scale = 1;
    };
    std::optional<Chamber> chamber;
};

// Unit vector of "+x" ... "-z"; empty for anything else.
std::optional<Eigen::Vector3d> fixtureAxisVector(const std::string &axis);
// The step's axis as a named fixture axis or as a vector ("[0.7071, 0.7071, 0.0000]"):
// the named axis when the vector is one (within 1e-9), else the vector's text.
std::string fixtureAxisText(const Eigen::Vector3d &unit_vector);

// Parses a profile file's bytes. Throws PreconditionError naming
// "<source>: <key>" for a missing or unknown key, a wrong type or a value out
// of its domain. Fills sha256 from the bytes.
Profile parseProfile(const std::string &json, const std::string &source);
// Reads and parses a file (PreconditionError when unreadable).
Profile loadProfile(const std::string &path);

// Checks the profile against the station: rates within the table's and the
// IMU's range, accelerations within the table's, every axis mountable, every
// settle timeout long enough for the ramp it follows plus the settle time.
// Returns the problems, each naming the key ("steps[2].rates_dps[0]: ...");
// empty when the profile can run on this station.
std::vector<std::string> validateProfile(const Profile &profile, const StationCapabilities &station);

// One averaging window of the expanded plan, in execution order.
struct PlannedWindow {
    int step = 0;                    // index into Profile::steps
    StepPhase phase = StepPhase::Calibration;
    std::string axis;                // "+x" ...
    Eigen::Vector3d axis_fixture = Eigen::Vector3d::UnitZ();
    double rate_dps = 0;             // signed command
    double accel_dps2 = 0;
    SettleCriteria settle;
    std::optional<double> fixed_averaging_s;  // step override or fixed mode
};

// The windows of every step: for each rate, + - or + - - + (the two middle
// windows of + - - + are consecutive at the same rate).
std::vector<PlannedWindow> expandProfile(const Profile &profile);

std::string toString(StepPhase phase);
std::string toString(RateOrder order);

}  // namespace imualign
