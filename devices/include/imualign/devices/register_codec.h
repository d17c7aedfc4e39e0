#pragma once
// Engineering value <-> 16-bit Modbus registers for one RegisterSpec.
// Packs floats by hand: libmodbus 3.1.6's modbus_set_float_* write the wrong
// byte order on x86, so we never call them.
//
// Layout: the value's big-endian bytes A B C D (A most significant). With
// word_order big the high word (A B) comes first; little puts (C D) first.
// byte_order little swaps the two bytes inside every word. So
// big/big = ABCD, little/big = CDAB, big/little = BADC, little/little = DCBA.

#include "imualign/devices/device_error.h"
#include "imualign/devices/register_map.h"

#include <cstdint>
#include <vector>

namespace imualign::devices {

// value -> raw (value / scale, rounded to the nearest integer for integer
// types). Refused (Code::Refused) when not finite or outside the type's range.
Outcome<std::vector<std::uint16_t>> encodeValue(const RegisterSpec &spec, double value);
// words.size() must equal spec.words().
double decodeValue(const RegisterSpec &spec, const std::vector<std::uint16_t> &words);
// Raw unsigned integer (no scale), for bit fields and enumerations.
std::uint32_t decodeRaw(const RegisterSpec &spec, const std::vector<std::uint16_t> &words);
std::vector<std::uint16_t> encodeRaw(const RegisterSpec &spec, std::uint32_t raw);

}  // namespace imualign::devices
