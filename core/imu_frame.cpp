#include "imualign/core/imu_frame.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <algorithm>
#include <limits>

namespace imualign {
namespace {

// CRC-16/CCITT-FALSE, slice-by-8: kCrc[k][x] is the CRC contribution of byte x
// followed by k zero bytes, so eight bytes fold in with eight table lookups.
struct CrcTables {
    std::uint16_t t[8][256];
    constexpr CrcTables() : t{}
    {
        for (int x = 0; x < 256; ++x) {
            std::uint16_t c = static_cast<std::uint16_t>(x << 8);
            for (int b = 0; b < 8; ++b)
                c = static_cast<std::uint16_t>((c & 0x8000) ? (c << 1) ^ 0x1021 : (c << 1));
            t[0][x] = c;
        }
        for (int k = 1; k < 8; ++k)
            for (int x = 0; x < 256; ++x)
                t[k][x] = static_cast<std::uint16_t>((t[k - 1][x] << 8) ^ t[0][t[k - 1][x] >> 8]);
    }
};
constexpr CrcTables kCrc;

inline std::uint16_t rd16(const std::uint8_t *p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }
inline std::uint32_t rd32(const std::uint8_t *p)
{
    return std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) | (std::uint32_t(p[2]) << 16) | (std::uint32_t(p[3]) << 24);
}
inline void wr16(std::uint8_t *p, std::uint16_t v)
{
    p[0] = static_cast<std::uint8_t>(v);
    p[1] = static_cast<std::uint8_t>(v >> 8);
}
inline void wr32(std::uint8_t *p, std::uint32_t v)
{
    for (int k = 0; k < 4; ++k)
        p[k] = static_cast<std::uint8_t>(v >> (8 * k));
}

}  // namespace

std::uint16_t crc16CcittFalse(std::span<const std::uint8_t> bytes, std::uint16_t crc)
{
    const std::uint8_t *p = bytes.data();
    std::size_t n = bytes.size();
    const auto &t = kCrc.t;
    while (n >= 8) {
        crc = static_cast<std::uint16_t>(t[7][p[0] ^ (crc >> 8)] ^ t[6][p[1] ^ (crc & 0xFF)] ^ t[5][p[2]] ^ t[4][p[3]] ^
                                         t[3][p[4]] ^ t[2][p[5]] ^ t[1][p[6]] ^ t[0][p[7]]);
        p += 8;
        n -= 8;
    }
    while (n--) {
        crc = static_cast<std::uint16_t>((crc << 8) ^ t[0][(crc >> 8) ^ *p++]);
    }
    return crc;
}

std::array<std::uint8_t, kFrameBytes> encodeFrame(const FrameFields &f)
{
    std::array<std::uint8_t, kFrameBytes> b{};
    b[0] = kFrameSync0;
    b[1] = kFrameSync1;
    b[2] = kFrameTypeSample;
    b[3] = static_cast<std::uint8_t>(kFrameBytes);
    wr16(&b[4], f.sequence);
    wr32(&b[6], f.device_time_us);
    for (int i = 0; i < 3; ++i) {
        wr32(&b[10 + 4 * i], static_cast<std::uint32_t>(f.gyro[i]));
        wr32(&b[22 + 4 * i], static_cast<std::uint32_t>(f.accel[i]));
    }
    wr16(&b[34], static_cast<std::uint16_t>(f.temperature_centi_c));
    wr16(&b[36], f.status);
    wr16(&b[38], crc16CcittFalse(std::span(b).subspan(2, 36)));
    return b;
}

std::int32_t toCounts(double value, double lsb)
{
    const double c = std::nearbyint(value / lsb);
    if (!(c > std::numeric_limits<std::int32_t>::min()))
        return std::numeric_limits<std::int32_t>::min();
    if (!(c < std::numeric_limits<std::int32_t>::max()))
        return std::numeric_limits<std::int32_t>::max();
    return static_cast<std::int32_t>(c);
}

// ---- binary ---------------------------------------------------------------

BinaryFrameDecoder::BinaryFrameDecoder(const FrameScale &scale) : scale_(scale) {}

void BinaryFrameDecoder::decodeOne(const std::uint8_t *p, std::int64_t host_time_ns, std::vector<ImuSample> &out)
{
    const std::uint16_t seq = rd16(p + 4);
    if (!have_sequence_) {
        have_sequence_ = true;
        sequence_unwrapped_ = seq;
    } else {
        const std::uint16_t delta = static_cast<std::uint16_t>(seq - last_sequence_);
        if (delta == 0 || delta >= 0x8000) {
            ++counters_.sequence_resets;  // repeated or went backwards: a device restart or a replay
            sequence_unwrapped_ += 1;
        } else {
            if (delta > 1) {
                ++counters_.sequence_gaps;
                counters_.dropped_frames += delta - 1u;
            }
            sequence_unwrapped_ += delta;
        }
    }
    last_sequence_ = seq;

    const std::uint32_t t_us = rd32(p + 6);
    if (have_time_ && t_us < last_time_us_ && last_time_us_ - t_us > 0x80000000u)
        time_base_us_ += 0x100000000ull;  // the 32-bit microsecond counter wrapped
    have_time_ = true;
    last_time_us_ = t_us;

    ImuSample s;
    s.device_sequence = sequence_unwrapped_;
    s.device_time_s = double(time_base_us_ + t_us) * 1e-6;
    s.host_time_ns = host_time_ns;
    for (int i = 0; i < 3; ++i) {
        s.gyro_dps[i] = double(static_cast<std::int32_t>(rd32(p + 10 + 4 * i))) * scale_.gyro_lsb_dps;
        s.accel_g[i] = double(static_cast<std::int32_t>(rd32(p + 22 + 4 * i))) * scale_.accel_lsb_g;
    }
    s.temperature_c = double(static_cast<std::int16_t>(rd16(p + 34))) * 0.01;
    s.status = rd16(p + 36);
    if (s.saturated())
        ++counters_.saturated_samples;
    if (s.status & kStatusSensorError)
        ++counters_.sensor_errors;
    ++counters_.frames_ok;
    out.push_back(s);
}

void BinaryFrameDecoder::feed(std::span<const std::uint8_t> bytes, std::int64_t host_time_ns, std::vector<ImuSample> &out)
{
    counters_.bytes_in += bytes.size();
    pending_.insert(pending_.end(), bytes.begin(), bytes.end());
    const std::uint8_t *buf = pending_.data();
    const std::size_t n = pending_.size();
    std::size_t i = 0;
    while (n - i >= 2) {
        if (buf[i] != kFrameSync0 || buf[i + 1] != kFrameSync1) {
            // Skip to the next candidate sync byte.
            const void *next = std::memchr(buf + i + 1, kFrameSync0, n - i - 1);
            const std::size_t j = next ? std::size_t(static_cast<const std::uint8_t *>(next) - buf) : n;
            if (!next && buf[n - 1] != kFrameSync0) {
                counters_.garbage_bytes += n - i;
                i = n;
                break;
            }
            counters_.garbage_bytes += j - i;
            i = j;
            continue;
        }
        if (n - i < 4)
            break;  // need the type and length bytes
        if (buf[i + 2] != kFrameTypeSample || buf[i + 3] != kFrameBytes) {
            ++counters_.length_errors;
            ++counters_.garbage_bytes;
            ++i;
            continue;
        }
        if (n - i < kFrameBytes)
            break;  // wait for the rest of the frame
        if (crc16CcittFalse(std::span(buf + i + 2, 36)) != rd16(buf + i + 38)) {
            // Skip one byte only: a good frame may start inside this one.
            ++counters_.crc_errors;
            ++counters_.garbage_bytes;
            ++i;
            continue;
        }
        decodeOne(buf + i, host_time_ns, out);
        i += kFrameBytes;
    }
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(i));
}

// ---- text -----------------------------------------------------------------

TextLineDecoder::TextLineDecoder(const TextFormat &format) : format_(format) {}

// Splits the comma-separated numbers of a line into v (at most kMaxTextFields);
// false for anything that is not a finite number.
bool TextLineDecoder::splitFields(std::string_view line, double *v, int &count)
{
    count = 0;
    std::size_t pos = 0;
    while (pos <= line.size()) {
        const std::size_t comma = line.find(',', pos);
        std::string_view field = line.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos);
        while (!field.empty() && field.front() == ' ')
            field.remove_prefix(1);
        while (!field.empty() && field.back() == ' ')
            field.remove_suffix(1);
        if (count == kMaxTextFields || field.empty())
            return false;
        const auto r = std::from_chars(field.data(), field.data() + field.size(), v[count]);
        if (r.ec != std::errc() || r.ptr != field.data() + field.size() || !std::isfinite(v[count]))
            return false;
        ++count;
        if (comma == std::string_view::npos)
            break;
        pos = comma + 1;
    }
    return true;
}

void TextLineDecoder::decodeLine(std::string_view line, std::int64_t host_time_ns, std::vector<ImuSample> &out)
{
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t'))
        line.remove_suffix(1);
    while (!line.empty() && (line.front() == ' ' || line.front() == '\t'))
        line.remove_prefix(1);
    if (line.empty() || line.front() == '#')
        return;
    double v[kMaxTextFields];
    int count = 0;
    const bool positional = format_.columns.empty();
    if (!splitFields(line, v, count) || (positional && count != 3 && count != 6 && count != 7) ||
        (!positional && count != int(format_.columns.size()))) {
        ++counters_.malformed_lines;
        return;
    }
    double gyro[3] = {}, accel[3] = {}, temp = 0;
    bool have_accel = false;
    if (positional) {
        std::copy(v, v + 3, gyro);
        have_accel = count >= 6;
        if (have_accel)
            std::copy(v + 3, v + 6, accel);
        if (count == 7)
            temp = v[6];
    } else {
        for (int k = 0; k < count; ++k) {
            const auto c = int(format_.columns[std::size_t(k)]);
            if (format_.columns[std::size_t(k)] == TextColumn::TempC)
                temp = v[k];
            else if (c >= int(TextColumn::Ax)) {
                accel[c - int(TextColumn::Ax)] = v[k];
                have_accel = true;
            } else if (c >= int(TextColumn::Gx))
                gyro[c - int(TextColumn::Gx)] = v[k];
        }
    }
    ImuSample s;
    s.device_sequence = lines_;
    s.device_time_s = double(lines_) / format_.rate_hz;
    s.host_time_ns = host_time_ns;
    ++lines_;
    const double g = format_.gyro_unit == TextFormat::GyroUnit::Rps      ? 180.0 / M_PI
                     : format_.gyro_unit == TextFormat::GyroUnit::Counts ? format_.gyro_scale_dps
                                                                         : 1.0;
    const double a = format_.accel_unit == TextFormat::AccelUnit::Mps2 ? 1.0 / 9.80665 : 1.0;
    for (int i = 0; i < 3; ++i) {
        s.gyro_dps[i] = gyro[i] * g;
        if (std::abs(s.gyro_dps[i]) >= format_.gyro_range_dps)
            s.status |= static_cast<std::uint16_t>(kStatusGyroSaturatedX << i);
        if (have_accel)
            s.accel_g[i] = accel[i] * a;
    }
    s.temperature_c = temp;
    if (s.saturated())
        ++counters_.saturated_samples;
    ++counters_.frames_ok;
    out.push_back(s);
}

void TextLineDecoder::feed(std::span<const std::uint8_t> bytes, std::int64_t host_time_ns, std::vector<ImuSample> &out)
{
    counters_.bytes_in += bytes.size();
    pending_.append(reinterpret_cast<const char *>(bytes.data()), bytes.size());
    std::size_t start = 0;
    for (;;) {
        const std::size_t nl = pending_.find('\n', start);
        if (nl == std::string::npos)
            break;
        decodeLine(std::string_view(pending_).substr(start, nl - start), host_time_ns, out);
        start = nl + 1;
    }
    pending_.erase(0, start);
    if (pending_.size() > 4096) {  // no newline in 4 KiB: not this format
        ++counters_.malformed_lines;
        counters_.garbage_bytes += pending_.size();
        pending_.clear();
    }
}

// ---- axis map ---------------------------------------------------------------

Eigen::Vector3d AxisMap::toUnit(const Eigen::Vector3d &stream) const
{
    Eigen::Vector3d u;
    for (int i = 0; i < 3; ++i)
        u[i] = sign[std::size_t(i)] * stream[source[std::size_t(i)]];
    return u;
}

Eigen::Vector3d AxisMap::toStream(const Eigen::Vector3d &unit) const
{
    Eigen::Vector3d s;
    for (int i = 0; i < 3; ++i)
        s[source[std::size_t(i)]] = sign[std::size_t(i)] * unit[i];
    return s;
}

std::optional<AxisMap> parseAxisMap(std::string_view text)
{
    AxisMap m;
    bool used[3] = {false, false, false};
    int i = 0;
    std::size_t pos = 0;
    for (; i < 3; ++i) {
        const std::size_t comma = text.find(',', pos);
        std::string_view f = text.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos);
        while (!f.empty() && f.front() == ' ')
            f.remove_prefix(1);
        while (!f.empty() && f.back() == ' ')
            f.remove_suffix(1);
        int sign = 1;
        if (!f.empty() && (f.front() == '-' || f.front() == '+')) {
            sign = f.front() == '-' ? -1 : 1;
            f.remove_prefix(1);
        }
        if (f.size() != 1 || f[0] < 'x' || f[0] > 'z' || used[f[0] - 'x'])
            return std::nullopt;
        used[f[0] - 'x'] = true;
        m.source[std::size_t(i)] = f[0] - 'x';
        m.sign[std::size_t(i)] = sign;
        if (comma == std::string_view::npos) {
            ++i;
            break;
        }
        pos = comma + 1;
        if (i == 2)
            return std::nullopt;  // a fourth field
    }
    if (i != 3)
        return std::nullopt;
    return m;
}

void applyAxisMap(const AxisMap &map, std::span<ImuSample> samples)
{
    if (map.identity())
        return;
    for (ImuSample &s : samples) {
        s.gyro_dps = map.toUnit(s.gyro_dps);
        s.accel_g = map.toUnit(s.accel_g);
        // Saturation flags follow their axes.
        const std::uint16_t sat = s.status & (kStatusGyroSaturatedX | kStatusGyroSaturatedY | kStatusGyroSaturatedZ);
        std::uint16_t moved = 0;
        for (int i = 0; i < 3; ++i)
            if (sat & (kStatusGyroSaturatedX << map.source[std::size_t(i)]))
                moved |= std::uint16_t(kStatusGyroSaturatedX << i);
        s.status = std::uint16_t((s.status & ~sat) | moved);
    }
}

std::unique_ptr<FrameDecoder> makeDecoder(const std::string &name)
{
    if (name == "binary")
        return std::make_unique<BinaryFrameDecoder>();
    if (name == "text")
        return std::make_unique<TextLineDecoder>(TextFormat{});
    return nullptr;
}

}  // namespace imualign
