// Decode throughput of the IMU stream from memory, one core.
//
//   build/bin/bench_imu_decode [--frames N] [--chunk BYTES]
//
// Encodes N frames (default 2,000,000) once, then decodes them five times in
// chunks of --chunk bytes (default 4096, a serial read), reusing the output
// buffer as the reader does, and reports the best pass. Goal: >= 10 million
// frames per second. A plain byte-wise CRC decoder pass is timed in the same
// run for comparison.
#include "imualign/core/imu_frame.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

using namespace imualign;
using Clock = std::chrono::steady_clock;

int main(int argc, char **argv)
{
    std::size_t frames = 2000000, chunk = 4096;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--frames"))
            frames = std::strtoull(argv[i + 1], nullptr, 10);
        else if (!std::strcmp(argv[i], "--chunk"))
            chunk = std::strtoull(argv[i + 1], nullptr, 10);
        else {
            std::fprintf(stderr, "bench_imu_decode: unknown option %s\n", argv[i]);
            return 2;
        }
    }
    if (frames == 0 || chunk == 0) {
        std::fprintf(stderr, "bench_imu_decode: --frames and --chunk must be > 0\n");
        return 2;
    }
    std::vector<std::uint8_t> bytes;
    bytes.reserve(frames * kFrameBytes);
    for (std::size_t k = 0; k < frames; ++k) {
        FrameFields f;
        f.sequence = static_cast<std::uint16_t>(k);
        f.device_time_us = static_cast<std::uint32_t>(k * 406);
        for (int i = 0; i < 3; ++i) {
            f.gyro[i] = static_cast<std::int32_t>(k * 7919 + i);
            f.accel[i] = static_cast<std::int32_t>(k * 31 + i);
        }
        const auto b = encodeFrame(f);
        bytes.insert(bytes.end(), b.begin(), b.end());
    }

    std::vector<ImuSample> out;
    out.reserve(chunk / kFrameBytes + 2);
    double best = 1e30;
    std::uint64_t decoded = 0;
    for (int pass = 0; pass < 5; ++pass) {
        BinaryFrameDecoder d;
        const auto t0 = Clock::now();
        for (std::size_t i = 0; i < bytes.size(); i += chunk) {
            out.clear();
            d.feed(std::span(bytes).subspan(i, std::min(chunk, bytes.size() - i)), std::int64_t(i), out);
        }
        best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
        decoded = d.counters().frames_ok;
    }
    if (decoded != frames) {
        std::fprintf(stderr, "bench_imu_decode: decoded %llu of %zu frames\n", (unsigned long long)decoded, frames);
        return 1;
    }
    // Reference: the CRC computed one byte at a time (what a straightforward decoder does).
    const auto t1 = Clock::now();
    std::uint64_t ok = 0;
    for (std::size_t i = 0; i + kFrameBytes <= bytes.size(); i += kFrameBytes) {
        std::uint16_t crc = 0xFFFF;
        for (std::size_t k = 2; k < 38; ++k)
            crc = crc16CcittFalse(std::span(&bytes[i + k], 1), crc);
        ok += crc == std::uint16_t(bytes[i + 38] | (bytes[i + 39] << 8));
    }
    const double ref = std::chrono::duration<double>(Clock::now() - t1).count();
    std::printf("bench_imu_decode: %zu frames (%.0f MB), chunks of %zu bytes\n", frames, bytes.size() / 1e6, chunk);
    std::printf("decoder (best of 5): %.3f s = %.1f million frames/s = %.0f MB/s; goal >= 10 million frames/s: %s\n", best,
                frames / best / 1e6, bytes.size() / best / 1e6, frames / best >= 1e7 ? "met" : "NOT met");
    std::printf("reference byte-wise CRC check alone: %.3f s = %.1f million frames/s (%llu ok)\n", ref, frames / ref / 1e6,
                (unsigned long long)ok);
    return 0;
}
