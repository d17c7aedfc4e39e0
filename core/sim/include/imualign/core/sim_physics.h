#pragma once
// The simulated world's physics, shared by the simulators that run over real
// transports (devices/sim) and the virtual rig that runs in simulated time
// (core/virtual_rig.h), so both sense exactly the same motion.
//
// Frames: the table turns about its +z axis; the fixture sits on it with
// table_R_fixture (its columns are the fixture axes in table coordinates);
// each unit's frame equals the fixture frame. Earth rate is added in the
// table's rotating frame (ENU base: north Omega cos(lat), up Omega sin(lat)).

#include "imualign/core/imu_model.h"
#include "imualign/core/table_geometry.h"
#include "imualign/core/units.h"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>

namespace imualign {

using units::kEarthRateDph;

// table_R_fixture that puts fixture axis "+x", "-x", "+y", "-y", "+z" or "-z"
// along the table's +z axis; empty for anything else.
std::optional<Eigen::Matrix3d> mountRotation(const std::string &fixture_axis_up);

// Rate sensed in the fixture (= unit) frame, deg/s: the table's rotation about
// its axis plus Earth rate seen from the table top turned by position_deg.
// latitude_deg NaN leaves Earth rate out.
Eigen::Vector3d fixtureFrameRateDps(double table_rate_dps, double table_position_deg,
                                    const Eigen::Matrix3d &table_R_fixture, double latitude_deg);

// The same on a two-axis table (core/table_geometry.h): the combined rotation
// of both axes at their rates and positions, plus Earth rate seen from the
// fixture (the base frame is ENU: x east, y north, z up).
Eigen::Vector3d twoAxisFixtureRateDps(const TableGeometry &geometry, double outer_rate_dps, double outer_deg,
                                      double inner_rate_dps, double inner_deg, double latitude_deg);

// Self-heating after power-up: T0 + rise (1 - exp(-t / tau)).
double selfHeatingC(double t0_c, double rise_c, double tau_s, double t_s);

// What the simulated fixture's unit k is, for a farm seed: a random true
// response (seed * 1000 + k), the given noise, a seeded temperature
// coefficient per gyro within +/- max_temp_coeff. max_misalignment_deg and
// max_scale bound M_true's angles and scale errors.
struct SimUnitSpec {
    std::uint64_t farm_seed = 1;
    int unit = 0;
    double max_misalignment_deg = 1.0;
    double max_scale = 0.005;
    ImuNoiseParams noise;
    double max_temp_coeff_dps_per_c = 0.001;
    double reference_temperature_c = 25.0;
    double rate_hz = 2460.0;
    // Temperature dependence of M and bias (issue 21; ImuTruth::responseAt,
    // biasAt), drawn per unit from its own stream (the draws above do not
    // change): every element of M_per_c within +/- max_M_per_c (1/C), of
    // M_per_c2 within +/- max_M_per_c2 (1/C^2), of bias_per_c within
    // +/- max_bias_per_c_dps (deg/s/C), of bias_per_c2 within
    // +/- max_bias_per_c2_dps (deg/s/C^2). Zero (the default): none.
    double max_M_per_c = 0;
    double max_M_per_c2 = 0;
    double max_bias_per_c_dps = 0;
    double max_bias_per_c2_dps = 0;
};
ImuTruth simulatedUnitTruth(const SimUnitSpec &spec);

}  // namespace imualign
