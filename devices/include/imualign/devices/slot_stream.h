#pragma once
// How one fixture slot's IMU streams, as the station file declares it
// (docs/imu-streams.md): the decoder, the declared rate, the gyro unit (deg/s,
// rad/s or counts with a scale), the axis map with signs and the text
// columns. Also the check of a stream's measured rate against the declared one.

#include "imualign/core/imu_frame.h"

#include <QJsonObject>
#include <QString>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace imualign::devices {

struct SlotStream {
    QString decoder = QStringLiteral("binary");  // "binary" or "text"
    double rate_hz = 0;             // declared output rate; 0: not declared (binary only)
    FrameScale scale;               // binary frames: counts -> deg/s, g
    TextFormat text;                // text lines
    AxisMap axes;                   // stream axes -> unit axes
};

// The stream keys of one slot object ("decoder", "rate_hz", "gyro_unit",
// "gyro_scale_dps", "accel_unit", "axes", "columns"); `where` names the slot
// ("fixture.slots[2]"). An error names the key and what it must be.
struct SlotStreamResult {
    SlotStream stream;
    std::string error;  // empty: ok
};
SlotStreamResult parseSlotStream(const QJsonObject &slot, const std::string &where);
// The key names parseSlotStream reads (for the station file's unknown-key check).
const std::vector<QString> &slotStreamKeys();

// Decides whether a stream's measured rate matches the declared one within a
// tolerance. Binary frames are timed by their device timestamps; text lines
// (no timestamps) by their arrival on the host: the least-delayed batch near
// the start and near the end of the measuring window, so a batch held up by a
// busy machine does not skew the figure.
class StreamRateCheck {
public:
    enum class State { Measuring, Ok, Mismatch };
    StreamRateCheck(double declared_hz, bool device_timestamps, double window_s = 1.0, double tolerance = 0.02);
    // One decoded batch that arrived at host_ns (samples in order).
    State add(const std::vector<ImuSample> &batch, std::int64_t host_ns);
    State state() const { return state_; }
    double measuredHz() const { return measured_hz_; }
    double declaredHz() const { return declared_hz_; }
    double tolerance() const { return tolerance_; }

private:
    struct Mark {
        double offset_s = 0;  // arrival minus the declared-rate schedule (smaller: less delayed)
        std::int64_t host_ns = 0;
        std::uint64_t count = 0;
        bool set = false;
    };
    State decide(double measured_hz);
    double declared_hz_, window_s_, tolerance_;
    bool device_time_;
    State state_ = State::Measuring;
    double measured_hz_ = 0;
    std::int64_t t0_ns_ = -1;
    std::uint64_t count_ = 0;
    Mark first_, last_;
    double window_begin_s_ = 0;  // arrival timing: the current window's start after the settle time
    double previous_hz_ = 0;     // the last window's figure when it was off (0: none yet)
    bool have_device_ = false;
    std::uint64_t seq0_ = 0;
    double dev0_s_ = 0;
};

}  // namespace imualign::devices
