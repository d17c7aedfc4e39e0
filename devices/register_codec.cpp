#include "imualign/devices/register_codec.h"

#include "imualign/core/errors.h"

#include <cmath>
#include <cstring>
#include <limits>

namespace imualign::devices {

namespace {

std::uint16_t swapBytes(std::uint16_t w) { return static_cast<std::uint16_t>((w >> 8) | (w << 8)); }

// 32-bit pattern -> two words in the spec's order (and the reverse).
std::vector<std::uint16_t> split(const RegisterSpec &spec, std::uint32_t bits)
{
    std::uint16_t hi = static_cast<std::uint16_t>(bits >> 16);
    std::uint16_t lo = static_cast<std::uint16_t>(bits & 0xFFFF);
    if (spec.byte_order == Order::Little) {
        hi = swapBytes(hi);
        lo = swapBytes(lo);
    }
    if (spec.word_order == Order::Big)
        return {hi, lo};
    return {lo, hi};
}

std::uint32_t join(const RegisterSpec &spec, const std::vector<std::uint16_t> &w)
{
    std::uint16_t hi = spec.word_order == Order::Big ? w[0] : w[1];
    std::uint16_t lo = spec.word_order == Order::Big ? w[1] : w[0];
    if (spec.byte_order == Order::Little) {
        hi = swapBytes(hi);
        lo = swapBytes(lo);
    }
    return (static_cast<std::uint32_t>(hi) << 16) | lo;
}

DeviceError refused(const RegisterSpec &spec, double value, const char *why)
{
    return DeviceError{DeviceError::Code::Refused,
                       "value " + formatNumber(value) + " " + spec.unit + " " + why,
                       "function '" + spec.function + "'"};
}

}  // namespace

std::vector<std::uint16_t> encodeRaw(const RegisterSpec &spec, std::uint32_t raw)
{
    if (spec.words() == 1) {
        const auto w = static_cast<std::uint16_t>(raw & 0xFFFF);
        return {spec.byte_order == Order::Little ? swapBytes(w) : w};
    }
    return split(spec, raw);
}

std::uint32_t decodeRaw(const RegisterSpec &spec, const std::vector<std::uint16_t> &words)
{
    require(static_cast<int>(words.size()) == spec.words(), "words.size()", static_cast<double>(words.size()),
            "must match the register's width");
    if (spec.words() == 1)
        return spec.byte_order == Order::Little ? swapBytes(words[0]) : words[0];
    return join(spec, words);
}

Outcome<std::vector<std::uint16_t>> encodeValue(const RegisterSpec &spec, double value)
{
    if (!std::isfinite(value))
        return refused(spec, value, "is not finite");
    const double raw = value / spec.scale;
    auto integral = [&](double lo, double hi) -> Outcome<std::vector<std::uint16_t>> {
        const double r = std::nearbyint(raw);
        if (r < lo || r > hi)
            return refused(spec, value, "does not fit the register's type");
        return encodeRaw(spec, static_cast<std::uint32_t>(static_cast<std::int64_t>(r)));
    };
    switch (spec.type) {
    case DataType::Bool:
        return std::vector<std::uint16_t>{static_cast<std::uint16_t>(value != 0.0)};
    case DataType::U16:
        return integral(0, 65535);
    case DataType::I16:
        return integral(-32768, 32767);
    case DataType::U32:
        return integral(0, 4294967295.0);
    case DataType::I32:
        return integral(-2147483648.0, 2147483647.0);
    case DataType::F32: {
        if (std::fabs(raw) > std::numeric_limits<float>::max())
            return refused(spec, value, "does not fit a 32-bit float");
        const float f = static_cast<float>(raw);
        std::uint32_t bits = 0;
        std::memcpy(&bits, &f, sizeof bits);
        return split(spec, bits);
    }
    }
    return refused(spec, value, "has an unknown type");
}

double decodeValue(const RegisterSpec &spec, const std::vector<std::uint16_t> &words)
{
    const std::uint32_t raw = decodeRaw(spec, words);
    switch (spec.type) {
    case DataType::Bool:
        return raw != 0 ? 1.0 : 0.0;
    case DataType::U16:
    case DataType::U32:
        return static_cast<double>(raw) * spec.scale;
    case DataType::I16:
        return static_cast<double>(static_cast<std::int16_t>(raw)) * spec.scale;
    case DataType::I32:
        return static_cast<double>(static_cast<std::int32_t>(raw)) * spec.scale;
    case DataType::F32: {
        float f = 0;
        std::memcpy(&f, &raw, sizeof f);
        return static_cast<double>(f) * spec.scale;
    }
    }
    return 0;
}

}  // namespace imualign::devices
