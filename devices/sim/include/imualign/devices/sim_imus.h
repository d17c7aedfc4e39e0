#pragma once
// Simulated IMUs: N units on the simulated fixture, each streaming the
// station's binary frame on its own pty (DIR/imu0, DIR/imu1, ...), sensing the
// motion of the simulated table through a seeded true response (core
// ImuModel), with Earth rate, and with injectable faults. Writes the ground
// truth so tests can judge the station's answers.
//
// Frames: the table turns about its +z axis; the fixture sits on it with
// table_R_fixture (set by "mounting" it: the operator prompt of a single-axis
// table); each slot's unit frame equals the fixture frame (nominal slot
// rotation identity). The unit senses w_unit = table_R_fixture^T (w_table + earth_table).
//
// One thread streams all units, paced by the monotonic clock. Thread-safe.

#include "imualign/core/imu_model.h"
#include "imualign/core/sim_physics.h"
#include "imualign/devices/device_error.h"

#include <Eigen/Core>

#include <QJsonObject>

#include <functional>
#include <optional>
#include <memory>
#include <string>
#include <vector>

namespace imualign::devices {

// What the table is doing now: rate about its axis and its position (a
// two-axis table: axis 0 the outer, and the inner axis).
struct TableMotion {
    double rate_dps = 0;
    double position_deg = 0;
    double inner_rate_dps = 0;
    double inner_position_deg = 0;
};

struct SimImuOptions {
    std::string dir;                 // where the pty symlinks imu0 .. imuN-1 are made
    int units = 1;                   // 1..16
    double rate_hz = 2460.0;
    std::uint64_t seed = 1;          // unit k's truth uses seed * 1000 + k
    ImuNoiseParams noise;
    double max_misalignment_deg = 1.0;
    double max_scale = 0.005;
    int misalign_unit = -1;          // this unit's misalignments are drawn up to misalign_unit_deg instead
    double misalign_unit_deg = 0;    // (an out-of-spec unit for tests and training)
    double latitude_deg = 45.0;      // Earth rate 15.041 deg/h; NaN disables it
    double temperature_c = 25.0;     // at start
    // Self-heating after power-up: T(t) = T0 + rise (1 - exp(-t / tau)); the
    // bias follows through each unit's temperature coefficient.
    double temperature_rise_c = 5.0;
    double temperature_tau_s = 600.0;
    double max_temp_coeff_dps_per_c = 0.001;  // per gyro, seeded in +/- this
    // Temperature dependence of M and bias (issue 21; SimUnitSpec's spreads,
    // ImuTruth::responseAt/biasAt about temperature_c): each element drawn in
    // +/- these. Zero: none (the default).
    double max_M_per_c = 0;          // 1/C
    double max_M_per_c2 = 0;         // 1/C^2
    double max_bias_per_c_dps = 0;   // deg/s/C
    double max_bias_per_c2_dps = 0;  // deg/s/C^2
    // Output buffering of each unit's serial adapter: frames the pty cannot take
    // at once wait this long before the oldest are lost (frames_unread). It keeps
    // a simulator starved by a loaded machine from losing frames a real device
    // would not, while a reader that stops reading still loses them.
    double backlog_s = 0.5;
    // What the units send: the binary frame, or text lines
    // "gx,gy,gz,ax,ay,az,temp_c" (gyro in deg/s or rad/s, accel in g) like an
    // IMU that prints its readings. Either way each unit's axes go out as
    // stream_axes maps them: a station slot with "axes" set to the same string
    // recovers the unit frame (docs/imu-streams.md).
    enum class Format { Binary, Text } format = Format::Binary;
    bool text_rad_s = false;
    AxisMap stream_axes;
    // A two-axis table: the fixture sits on its inner axis and senses both
    // axes' combined rotation through this (true) geometry; the mount is unused.
    std::optional<TableGeometry> geometry;
    // Faults (probabilities per frame; times from start()).
    double drop_frame_rate = 0;      // frames never sent (the reader sees a counter gap)
    double corrupt_frame_rate = 0;   // one byte of the frame flipped (the reader sees a bad CRC)
    int stop_unit = -1;              // this unit stops streaming after stop_after_s (port stays open)
    double stop_after_s = 0;
    int unplug_unit = -1;            // this unit's pty closes and its symlink goes after unplug_after_s
    double unplug_after_s = 0;
};

struct SimImuStats {
    std::uint64_t frames_sent = 0;       // written intact
    std::uint64_t frames_dropped = 0;    // generated but not sent
    std::uint64_t frames_corrupted = 0;  // written with a flipped byte
    std::uint64_t frames_unread = 0;     // the pty was full (nobody reading): lost on the wire
    std::uint64_t leading_faulty = 0;    // dropped/corrupted before the first intact frame
                                         // (a reader starts counting at its first frame)
    std::uint64_t trailing_faulty = 0;   // dropped/corrupted frames since the last intact one
                                         // (no later frame reveals them to a reader yet)
    bool stopped = false;
    bool unplugged = false;
};

// The mount rotation lives in core (shared with the virtual rig).
using imualign::mountRotation;

class SimImuFarm {
public:
    SimImuFarm(SimImuOptions options, std::function<TableMotion()> motion);
    ~SimImuFarm();
    SimImuFarm(const SimImuFarm &) = delete;
    SimImuFarm &operator=(const SimImuFarm &) = delete;

    Status start();  // creates the ptys and symlinks, then streams
    void pause();    // stops streaming; the ports stay open (readers can drain them)
    void stop();     // pause(), then close the ptys and remove the symlinks

    std::vector<std::string> portPaths() const;
    void setMount(const Eigen::Matrix3d &table_R_fixture);
    // Where the units' temperatures come from instead of the self-heating
    // curve: called once per streaming tick, it returns each unit's
    // temperature (deg C, one per unit; a shorter list leaves the rest
    // self-heating), e.g. the unit masses of a simulated chamber. Set before start().
    void setTemperatureSource(std::function<std::vector<double>()> unit_temperatures_c);
    SimImuStats stats(int unit) const;
    const ImuTruth &truth(int unit) const;
    // {"rate_hz", "latitude_deg", "seed", "temperature_source" ("self-heating" or "external"),
    //  "units": [{"slot", "serial", "M_true" (3x3 row-major, unit frame), "bias_dps",
    //  "arw_deg_per_rt_h", "bias_instability_dph", "temp_coeff_dps_per_c", "reference_temperature_c",
    //  "M_per_c", "M_per_c2" (3x3), "bias_per_c", "bias_per_c2" (per gyro), "seed"}]}
    QJsonObject truthJson() const;

private:
    struct Impl;
    std::unique_ptr<Impl> d_;
};

}  // namespace imualign::devices
