// libFuzzer target for the IMU stream decoders. Invariants checked on every
// input (a violation traps, which libFuzzer reports with the input):
// - no crash, no sanitizer report;
// - every byte is accounted for: frames * 40 + garbage + held-back bytes;
// - the samples do not depend on how the bytes were chunked;
// - frames_ok equals the number of samples returned.
#include "imualign/core/imu_frame.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

using namespace imualign;

namespace {

void check(bool ok)
{
    if (!ok)
        __builtin_trap();
}

std::vector<ImuSample> run(FrameDecoder &d, std::span<const std::uint8_t> bytes, std::size_t chunk)
{
    std::vector<ImuSample> out;
    for (std::size_t i = 0; i < bytes.size(); i += chunk)
        d.feed(bytes.subspan(i, std::min(chunk, bytes.size() - i)), 0, out);
    return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::span<const std::uint8_t> bytes(data, size);
    const std::size_t chunk = size ? 1 + data[0] % 61 : 1;

    BinaryFrameDecoder whole, pieces;
    const auto a = run(whole, bytes, size ? size : 1), b = run(pieces, bytes, chunk);
    check(a.size() == b.size());
    for (std::size_t k = 0; k < a.size(); ++k)
        check(a[k].device_sequence == b[k].device_sequence && a[k].gyro_dps == b[k].gyro_dps &&
              a[k].status == b[k].status);
    for (const BinaryFrameDecoder *d : {&whole, &pieces}) {
        const DecodeCounters &c = d->counters();
        check(c.frames_ok == a.size());
        const std::uint64_t accounted = c.frames_ok * kFrameBytes + c.garbage_bytes;
        check(accounted <= c.bytes_in && c.bytes_in - accounted < kFrameBytes);
        check(c.bytes_in == size);
    }
    check(whole.counters().crc_errors == pieces.counters().crc_errors);
    check(whole.counters().dropped_frames == pieces.counters().dropped_frames);

    TextLineDecoder t1(TextFormat{}), t2(TextFormat{});
    const auto c = run(t1, bytes, size ? size : 1), e = run(t2, bytes, chunk);
    check(c.size() == e.size());
    check(t1.counters().malformed_lines == t2.counters().malformed_lines || size > 4096);
    return 0;
}
