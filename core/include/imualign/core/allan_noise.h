#pragma once
// Gyro noise terms read off an Allan deviation curve of rate data (IEEE Std
// 952 / 1431 conventions; docs/allan.md): quantization, angle random walk, bias
// instability, rate random walk; plus a least-squares fit of the whole model.
// The curve's deviations are in deg/s (rate units); tau in seconds.

#include "imualign/core/allan_types.h"

#include <optional>
#include <string>

namespace imualign {

// One term read off the curve: the straight line of the term's slope that
// touches the curve from below (the graphical IEEE 952 read-off), where it
// touches, and whether the curve has that slope there.
struct TermReadOff {
    double value = 0;        // in the unit named by the NoiseTerms field
    double tau_s = 0;        // curve point where the line touches (for B: the minimum)
    double local_slope = 0;  // log-log slope of the curve around that point
    bool on_slope = false;   // |local_slope - nominal slope| <= 0.25: the term dominates there
    std::string part;        // plain words: which part of the curve was used
};

// sigma^2(tau) = 3 Q^2 / tau^2 + N^2 / tau + (2 ln2 / pi) B^2 + K^2 tau / 3 + R^2 tau^2 / 2,
// coefficients >= 0, fitted to the variances with weights edf / sigma^4.
struct NoiseModelFit {
    double q_deg = 0;                // quantization (angle)
    double n_dps_per_rt_hz = 0;      // white rate noise density (ARW)
    double b_dps = 0;                // bias instability
    double k_dps_per_rt_s = 0;       // rate random walk
    double r_dps_per_s = 0;          // rate ramp
    double rms_rel_residual = 0;     // rms of (model - dev) / dev over the fitted points
    int points = 0;
};

struct NoiseTerms {
    TermReadOff quantization_deg;            // slope -1 line: Q = sigma tau / sqrt(3)
    TermReadOff arw_deg_per_rt_h;            // slope -1/2 line at tau = 1 s, times 60
    double arw_dps_per_rt_hz = 0;            // the same line in rate-noise-density units
    TermReadOff bias_instability_dph;        // curve minimum / 0.664, times 3600
    TermReadOff rrw_dph_per_rt_h;            // slope +1/2 line at tau = 3 s, times 216000
    std::optional<NoiseModelFit> fit;        // empty when fewer than 3 points or no solution
};

// Reads the terms off an Allan-type curve (oadev, adev or totdev) of rate data
// in deg/s. Points whose n < 2 are ignored. Preconditions: at least 2 points
// with positive deviation; kind is Allan-type.
NoiseTerms readNoiseTerms(const DevCurve &curve);

}  // namespace imualign
