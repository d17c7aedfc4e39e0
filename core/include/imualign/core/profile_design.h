#pragma once
// The profile designer (docs/run.md, "Designing a profile"): the calibration
// profile that meets an accuracy goal on a station in the least table time.
// It chooses one rate for every fixture axis (the axes of a single-axis table
// are equivalent), the window length, the order (+ - - + for calibration, then
// + - verification at the same rate in the same mount: no ramp between them),
// trading ramp time (proportional to the rate) against averaging time
// (~ 1 / rate^2 for white noise). Rates in deg/s, times in s.

#include "imualign/core/averaging_sizing.h"
#include "imualign/core/profile.h"

#include <optional>
#include <string>

namespace imualign {

struct DesignGoal {
    double accuracy_deg = 0.02;      // Psi_T
    double noise_ratio = 10;         // k
    bool whole_revolutions = false;  // round windows up to whole revolutions
    double prompt_s = 0;             // operator time per mount prompt (table time, predicted)
    double static_capture_s = 5;     // the run's own sizing capture
    double margin = 1.05;            // designed window = margin x the model's need
};

// The predicted table time, as RunEngine::physicalMinimumS counts it, plus prompts.
struct DesignBreakdown {
    double static_s = 0, ramps_s = 0, settles_s = 0, averaging_s = 0, prompts_s = 0;
    int prompts = 0, windows = 0;
    double total_s() const { return static_s + ramps_s + settles_s + averaging_s + prompts_s; }
};

struct ProfileDesign {
    Profile profile;
    double rate_dps = 0;
    double window_s = 0;             // every window (the profile's averaging.min_s)
    double need_s = 0;               // the model's need at rate_dps, before margin and rounding
    DesignBreakdown predicted;
};

struct DesignOutcome {
    std::optional<ProfileDesign> design;
    std::string refusal;             // why no profile meets the goal (design empty)
};

// Preconditions: accuracy in (0, 90), noise_ratio > 0, the station's
// max_rate_dps, max_accel_dps2, imu_range_dps > 0.
DesignOutcome designProfile(const StationCapabilities &station, const SizingModel &noise, const DesignGoal &goal);

// The profile in the file format parseProfile reads (docs/run.md).
std::string profileToJson(const Profile &profile);

}  // namespace imualign
