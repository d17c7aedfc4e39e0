#pragma once
// Raw recordings: every decoded sample of one unit plus its decoder
// counters, in an append-only file of checksummed blocks that stays readable
// up to the last complete block after a crash or a power cut.
//
// Format, version 1 (all integers little-endian; docs/formats.md, "Raw recording"):
//   file header: "IMUREC\0\1" (8 bytes), u32 n, n bytes of UTF-8 JSON
//                metadata, u32 CRC-32 of the JSON
//   block:       u32 magic "IMRB", u32 sample count N, u64 index of the first
//                sample, u32 CRC-32 of (count, first index, payload);
//                payload = N x 80-byte sample records + the decoder counters
//                after the block (11 x u64)
//   sample:      i64 host_time_ns, u64 device_sequence, f64 device_time_s,
//                f64 gyro x,y,z (deg/s), f64 accel x,y,z (g), f32 temperature
//                (degC), u16 status, u16 reserved (0)

#include "imualign/core/imu_frame.h"

#include <QByteArray>
#include <QCryptographicHash>
#include <QFile>
#include <QJsonObject>
#include <QString>

#include <optional>
#include <span>
#include <vector>

namespace imualign::devices {

inline constexpr std::size_t kRecordBytes = 80;

class RecordingWriter {
public:
    // Creates `path` (refuses to overwrite an existing file) and writes the
    // header. Check ok()/error() after construction.
    RecordingWriter(const QString &path, const QJsonObject &metadata);
    ~RecordingWriter();  // closes (syncs) the file

    bool ok() const { return error_.isEmpty(); }
    QString error() const { return error_; }

    // Appends one block (no-op for an empty span) and hands it to the OS;
    // the data is on disk after sync() or close().
    bool append(std::span<const ImuSample> samples, const DecodeCounters &counters);
    bool sync();
    // Syncs, closes and returns the SHA-256 (hex) of the whole file.
    QString close();

    qint64 bytesWritten() const { return bytes_; }
    std::uint64_t samplesWritten() const { return samples_; }

private:
    bool write(const QByteArray &bytes);
    QFile file_;
    QCryptographicHash sha_{QCryptographicHash::Sha256};
    QString error_;
    qint64 bytes_ = 0;
    std::uint64_t samples_ = 0;
    bool closed_ = false;
};

struct Recording {
    QJsonObject metadata;
    std::vector<ImuSample> samples;
    DecodeCounters counters;      // as of the last complete block
    std::size_t blocks = 0;
    qint64 good_bytes = 0;        // header + complete blocks
    qint64 file_bytes = 0;
    // Empty when the file ends exactly after a complete block; otherwise why
    // and where reading stopped ("truncated block at byte N", "bad CRC in block at byte N").
    QString damage;
};

// Reads every complete block. Returns an error text in `error` (and
// nullopt) only when the file cannot be opened or its header is unreadable.
std::optional<Recording> readRecording(const QString &path, QString *error);

std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc = 0);

}  // namespace imualign::devices
