#pragma once
// The station's IMU stream: the binary sample frame, a plain-text line
// format, and their decoders. Pure (bytes in, samples and counters out): the
// serial readers, the simulated IMUs, the recorder and the fuzz target all
// share this code.
//
// Binary frame, version 1, 40 bytes, little-endian (docs/formats.md, "IMU stream"):
//   off size field
//    0   2   sync 0xA5 0x5A
//    2   1   frame type 0x01 (gyro + accel sample)
//    3   1   frame length in bytes (40)
//    4   2   sequence counter, +1 per frame, wraps at 65536
//    6   4   device timestamp, microseconds, wraps at 2^32
//   10  12   gyro x, y, z: int32, gyro_lsb_dps per count (unit frame)
//   22  12   accel x, y, z: int32, accel_lsb_g per count
//   34   2   temperature: int16, 0.01 degC per count
//   36   2   status flags (kStatus*)
//   38   2   CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF) of bytes 2..37
// Gyro and accel are 32-bit scaled integers as the ADIS1648x family outputs
// them (16-bit high word + 16-bit low word).

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace imualign {

inline constexpr std::uint8_t kFrameSync0 = 0xA5;
inline constexpr std::uint8_t kFrameSync1 = 0x5A;
inline constexpr std::uint8_t kFrameTypeSample = 0x01;
inline constexpr std::size_t kFrameBytes = 40;

// Status flags.
inline constexpr std::uint16_t kStatusGyroSaturatedX = 1u << 0;
inline constexpr std::uint16_t kStatusGyroSaturatedY = 1u << 1;
inline constexpr std::uint16_t kStatusGyroSaturatedZ = 1u << 2;
inline constexpr std::uint16_t kStatusAccelSaturated = 1u << 3;
inline constexpr std::uint16_t kStatusSensorError = 1u << 4;
inline constexpr std::uint16_t kStatusSaturatedMask =
    kStatusGyroSaturatedX | kStatusGyroSaturatedY | kStatusGyroSaturatedZ | kStatusAccelSaturated;

// Scale of the integer fields. Defaults: ADIS16485 32-bit outputs
// (0.02 deg/s and 0.8 mg per high-word LSB, / 2^16 for the 32-bit value).
struct FrameScale {
    double gyro_lsb_dps = 0.02 / 65536.0;
    double accel_lsb_g = 0.0008 / 65536.0;
};

// Raw frame fields as they travel.
struct FrameFields {
    std::uint16_t sequence = 0;
    std::uint32_t device_time_us = 0;
    std::array<std::int32_t, 3> gyro{};
    std::array<std::int32_t, 3> accel{};
    std::int16_t temperature_centi_c = 0;
    std::uint16_t status = 0;
};

std::uint16_t crc16CcittFalse(std::span<const std::uint8_t> bytes, std::uint16_t crc = 0xFFFF);

// Serialises one frame (CRC included).
std::array<std::uint8_t, kFrameBytes> encodeFrame(const FrameFields &f);

// Nearest integer counts for physical values, clamped to the int32 range
// (the caller sets the saturation flags).
std::int32_t toCounts(double value, double lsb);

// One decoded sample.
struct ImuSample {
    std::uint64_t device_sequence = 0;   // the frame counter, unwrapped
    double device_time_s = 0;            // device timestamp, unwrapped (0 for text lines: from the declared rate)
    std::int64_t host_time_ns = 0;       // when the bytes arrived (the reader's monotonic clock)
    Eigen::Vector3d gyro_dps = Eigen::Vector3d::Zero();
    Eigen::Vector3d accel_g = Eigen::Vector3d::Zero();
    double temperature_c = 0;
    std::uint16_t status = 0;
    bool saturated() const { return (status & kStatusSaturatedMask) != 0; }
};

// What a decoder saw. Every byte that entered is either part of a good frame
// or counted as garbage, so bytes_in == good_bytes + garbage_bytes + pending.
struct DecodeCounters {
    std::uint64_t bytes_in = 0;
    std::uint64_t frames_ok = 0;
    std::uint64_t garbage_bytes = 0;     // skipped while searching for a frame
    std::uint64_t crc_errors = 0;        // a frame-shaped run of bytes with a bad CRC
    std::uint64_t length_errors = 0;     // sync found but the type/length byte is wrong
    std::uint64_t sequence_gaps = 0;     // times the counter jumped
    std::uint64_t dropped_frames = 0;    // frames missing in those jumps
    std::uint64_t sequence_resets = 0;   // the counter repeated or went backwards (device restart)
    std::uint64_t saturated_samples = 0;
    std::uint64_t sensor_errors = 0;
    std::uint64_t malformed_lines = 0;   // text format only
};

// A stream decoder: feed bytes in any chunking, get samples in order.
class FrameDecoder {
public:
    virtual ~FrameDecoder() = default;
    // Appends the complete samples found in `bytes` (plus any carried over)
    // to `out`, stamped with host_time_ns.
    virtual void feed(std::span<const std::uint8_t> bytes, std::int64_t host_time_ns, std::vector<ImuSample> &out) = 0;
    const DecodeCounters &counters() const { return counters_; }

protected:
    DecodeCounters counters_;
};

class BinaryFrameDecoder final : public FrameDecoder {
public:
    explicit BinaryFrameDecoder(const FrameScale &scale = {});
    void feed(std::span<const std::uint8_t> bytes, std::int64_t host_time_ns, std::vector<ImuSample> &out) override;

private:
    void decodeOne(const std::uint8_t *frame, std::int64_t host_time_ns, std::vector<ImuSample> &out);
    FrameScale scale_;
    std::vector<std::uint8_t> pending_;  // bytes of an incomplete frame
    bool have_sequence_ = false;
    std::uint16_t last_sequence_ = 0;
    std::uint64_t sequence_unwrapped_ = 0;
    bool have_time_ = false;
    std::uint32_t last_time_us_ = 0;
    std::uint64_t time_base_us_ = 0;
};

// One text field's meaning (TextFormat::columns).
enum class TextColumn { Skip, Gx, Gy, Gz, Ax, Ay, Az, TempC };

// Text lines at a declared rate. Without columns: "gx,gy,gz[,ax,ay,az[,temp]]"
// (3, 6 or 7 fields). With columns: exactly that many comma-separated fields,
// each read as the column says (gx, gy and gz required, accel all or none).
// Gyro in deg/s, rad/s, or raw counts times gyro_scale_dps; accel in g or m/s^2,
// temperature in degC. Blank lines and lines starting with '#' are skipped;
// other non-numeric lines, and lines with the wrong field count, count as malformed.
struct TextFormat {
    enum class GyroUnit { Dps, Rps, Counts } gyro_unit = GyroUnit::Dps;
    enum class AccelUnit { G, Mps2 } accel_unit = AccelUnit::G;
    double gyro_scale_dps = 1.0;         // deg/s per count (GyroUnit::Counts only)
    double rate_hz = 2460.0;             // device time = line index / rate
    double gyro_range_dps = 450.0;       // |value| at or above this counts as saturated
    std::vector<TextColumn> columns;     // empty: the positional default above
};

// A signed permutation from the stream's axes to the unit's: unit axis i is
// sign[i] * stream axis source[i]. Written as the unit's x, y, z in terms of the
// stream's: "-y,x,z" means unit x = -stream y, unit y = stream x, unit z = stream z.
struct AxisMap {
    std::array<int, 3> source{0, 1, 2};
    std::array<int, 3> sign{1, 1, 1};
    bool identity() const { return source == std::array<int, 3>{0, 1, 2} && sign == std::array<int, 3>{1, 1, 1}; }
    Eigen::Vector3d toUnit(const Eigen::Vector3d &stream) const;
    Eigen::Vector3d toStream(const Eigen::Vector3d &unit) const;  // the inverse (what a device sends)
};
// "x,y,z", "-y,x,z", "+z,-x,y" ...: each of x, y, z exactly once, optional sign;
// empty optional otherwise.
std::optional<AxisMap> parseAxisMap(std::string_view text);
// Gyro and accel of each sample into the unit frame.
void applyAxisMap(const AxisMap &map, std::span<ImuSample> samples);

class TextLineDecoder final : public FrameDecoder {
public:
    explicit TextLineDecoder(const TextFormat &format);
    void feed(std::span<const std::uint8_t> bytes, std::int64_t host_time_ns, std::vector<ImuSample> &out) override;

private:
    void decodeLine(std::string_view line, std::int64_t host_time_ns, std::vector<ImuSample> &out);
    bool splitFields(std::string_view line, double *v, int &count);
    TextFormat format_;
    std::string pending_;
    std::uint64_t lines_ = 0;
};

// "binary" (with the default scale) or "text" (with the default format);
// nullptr for an unknown name.
inline constexpr int kMaxTextFields = 32;

std::unique_ptr<FrameDecoder> makeDecoder(const std::string &name);

}  // namespace imualign
