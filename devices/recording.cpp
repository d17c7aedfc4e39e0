#include "imualign/devices/recording.h"

#include "imualign/core/input_file.h"

#include <QJsonDocument>

#include <cerrno>

#include <array>
#include <bit>
#include <cstring>

#include <unistd.h>

namespace imualign::devices {
namespace {

constexpr char kFileMagic[8] = {'I', 'M', 'U', 'R', 'E', 'C', '\0', '\1'};
constexpr std::uint32_t kBlockMagic = 0x42524D49;  // "IMRB"
constexpr std::size_t kBlockHeaderBytes = 20;
constexpr std::size_t kCounterFields = 11;

struct Crc32Table {
    std::uint32_t t[256];
    constexpr Crc32Table() : t{}
    {
        for (std::uint32_t i = 0; i < 256; ++i) {
            std::uint32_t c = i;
            for (int k = 0; k < 8; ++k)
                c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
            t[i] = c;
        }
    }
};
constexpr Crc32Table kCrc32;

template <typename T>
void put(QByteArray &b, T v)
{
    char raw[sizeof(T)];
    std::memcpy(raw, &v, sizeof(T));  // x86-64 and aarch64 are little-endian; static_assert below
    b.append(raw, sizeof(T));
}

template <typename T>
T get(const char *p)
{
    T v;
    std::memcpy(&v, p, sizeof(T));
    return v;
}

static_assert(std::endian::native == std::endian::little, "recordings are little-endian");

std::array<std::uint64_t, kCounterFields> counterFields(const DecodeCounters &c)
{
    return {c.bytes_in,        c.frames_ok,      c.garbage_bytes,   c.crc_errors,
            c.length_errors,   c.sequence_gaps,  c.dropped_frames,  c.sequence_resets,
            c.saturated_samples, c.sensor_errors, c.malformed_lines};
}

DecodeCounters countersFrom(const char *p)
{
    std::uint64_t f[kCounterFields];
    for (std::size_t k = 0; k < kCounterFields; ++k)
        f[k] = get<std::uint64_t>(p + 8 * k);
    DecodeCounters c;
    c.bytes_in = f[0];
    c.frames_ok = f[1];
    c.garbage_bytes = f[2];
    c.crc_errors = f[3];
    c.length_errors = f[4];
    c.sequence_gaps = f[5];
    c.dropped_frames = f[6];
    c.sequence_resets = f[7];
    c.saturated_samples = f[8];
    c.sensor_errors = f[9];
    c.malformed_lines = f[10];
    return c;
}

std::span<const std::uint8_t> asBytes(const char *p, std::size_t n)
{
    return {reinterpret_cast<const std::uint8_t *>(p), n};
}

}  // namespace

std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc)
{
    crc = ~crc;
    for (std::uint8_t b : bytes)
        crc = kCrc32.t[(crc ^ b) & 0xFF] ^ (crc >> 8);
    return ~crc;
}

RecordingWriter::RecordingWriter(const QString &path, const QJsonObject &metadata) : file_(path)
{
    if (QFile::exists(path)) {
        error_ = QStringLiteral("recording '%1' already exists; refusing to overwrite it").arg(path);
        return;
    }
    if (!file_.open(QIODevice::WriteOnly | QIODevice::Append | QIODevice::NewOnly | QIODevice::Unbuffered)) {  // unbuffered: each block is one write(), and a full disk says so (errno), not "Unknown error"
        error_ = QStringLiteral("cannot create recording '%1': %2").arg(path, file_.errorString());
        return;
    }
    const QByteArray json = QJsonDocument(metadata).toJson(QJsonDocument::Compact);
    QByteArray header(kFileMagic, sizeof kFileMagic);
    put<std::uint32_t>(header, static_cast<std::uint32_t>(json.size()));
    header += json;
    put<std::uint32_t>(header, crc32(asBytes(json.constData(), std::size_t(json.size()))));
    if (write(header))
        sync();
}

RecordingWriter::~RecordingWriter()
{
    if (!closed_)
        close();
}

bool RecordingWriter::write(const QByteArray &bytes)
{
    if (!ok())
        return false;
    // write(2) itself: QFile reports a short write (a disk that fills in the
    // middle of a block) as "Unknown error"; errno names it.
    const char *p = bytes.constData();
    for (qint64 left = bytes.size(); left > 0;) {
        const ssize_t got = ::write(file_.handle(), p, std::size_t(left));
        if (got < 0 && errno == EINTR)
            continue;
        if (got <= 0) {
            error_ = QStringLiteral("writing recording '%1' failed: %2")
                         .arg(file_.fileName(), QString::fromLocal8Bit(std::strerror(got < 0 ? errno : EIO)));
            return false;
        }
        p += got;
        left -= got;
    }
    sha_.addData(bytes);
    bytes_ += bytes.size();
    return true;
}

bool RecordingWriter::append(std::span<const ImuSample> samples, const DecodeCounters &counters)
{
    if (samples.empty())
        return ok();
    QByteArray body;
    body.reserve(int(16 + samples.size() * kRecordBytes + 8 * kCounterFields));
    put<std::uint32_t>(body, static_cast<std::uint32_t>(samples.size()));
    put<std::uint64_t>(body, samples_);
    for (const ImuSample &s : samples) {
        put<std::int64_t>(body, s.host_time_ns);
        put<std::uint64_t>(body, s.device_sequence);
        put<double>(body, s.device_time_s);
        for (int i = 0; i < 3; ++i)
            put<double>(body, s.gyro_dps[i]);
        for (int i = 0; i < 3; ++i)
            put<double>(body, s.accel_g[i]);
        put<float>(body, static_cast<float>(s.temperature_c));
        put<std::uint16_t>(body, s.status);
        put<std::uint16_t>(body, 0);
    }
    for (std::uint64_t v : counterFields(counters))
        put<std::uint64_t>(body, v);
    // Block: magic, count, first index, CRC over (count, first index, payload), payload.
    QByteArray block;
    put<std::uint32_t>(block, kBlockMagic);
    block += body.left(12);
    put<std::uint32_t>(block, crc32(asBytes(body.constData(), std::size_t(body.size()))));
    block += body.mid(12);
    if (!write(block))
        return false;
    samples_ += samples.size();
    return true;
}

bool RecordingWriter::sync()
{
    if (!ok() || !file_.isOpen())
        return false;
    if (!file_.flush() || ::fdatasync(file_.handle()) != 0) {
        error_ = QStringLiteral("syncing recording '%1' failed").arg(file_.fileName());
        return false;
    }
    return true;
}

QString RecordingWriter::close()
{
    if (closed_)
        return QString::fromLatin1(sha_.result().toHex());
    closed_ = true;
    if (file_.isOpen()) {
        sync();
        file_.close();
    }
    return QString::fromLatin1(sha_.result().toHex());
}

std::optional<Recording> readRecording(const QString &path, QString *error)
{
    try {
        checkInputFile(path.toStdString(), kMaxRecordingBytes);  // no FIFO, no /dev/zero
    } catch (const InputFileError &e) {
        if (error)
            *error = QStringLiteral("recording '%1': %2").arg(path, QString::fromStdString(e.what()));
        return std::nullopt;
    }
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        if (error)
            *error = QStringLiteral("cannot open recording '%1': %2").arg(path, f.errorString());
        return std::nullopt;
    }
    const QByteArray all = f.readAll();
    const char *p = all.constData();
    const qint64 n = all.size();
    auto fail = [&](const QString &why) {
        if (error)
            *error = QStringLiteral("recording '%1': %2").arg(path, why);
        return std::nullopt;
    };
    if (n < 12 || std::memcmp(p, kFileMagic, sizeof kFileMagic) != 0)
        return fail(QStringLiteral("not an imualign recording (bad magic)"));
    const std::uint32_t json_len = get<std::uint32_t>(p + 8);
    if (qint64(12) + json_len + 4 > n)
        return fail(QStringLiteral("header truncated"));
    const QByteArray json(p + 12, int(json_len));
    if (crc32(asBytes(json.constData(), json_len)) != get<std::uint32_t>(p + 12 + json_len))
        return fail(QStringLiteral("header CRC mismatch"));
    Recording r;
    r.metadata = QJsonDocument::fromJson(json).object();
    r.file_bytes = n;
    qint64 at = 12 + qint64(json_len) + 4;
    r.good_bytes = at;
    while (at < n) {
        if (n - at < qint64(kBlockHeaderBytes)) {
            r.damage = QStringLiteral("truncated block header at byte %1").arg(at);
            break;
        }
        if (get<std::uint32_t>(p + at) != kBlockMagic) {
            r.damage = QStringLiteral("bad block magic at byte %1").arg(at);
            break;
        }
        const std::uint32_t count = get<std::uint32_t>(p + at + 4);
        const qint64 payload = qint64(count) * qint64(kRecordBytes) + qint64(8 * kCounterFields);
        if (count == 0 || n - at - qint64(kBlockHeaderBytes) < payload) {
            r.damage = QStringLiteral("truncated block at byte %1 (%2 samples announced)").arg(at).arg(count);
            break;
        }
        // CRC covers count + first index (12 bytes after the magic) and the payload.
        std::uint32_t crc = crc32(asBytes(p + at + 4, 12));
        crc = crc32(asBytes(p + at + kBlockHeaderBytes, std::size_t(payload)), crc);
        if (crc != get<std::uint32_t>(p + at + 16)) {
            r.damage = QStringLiteral("bad CRC in block at byte %1").arg(at);
            break;
        }
        const char *s = p + at + kBlockHeaderBytes;
        for (std::uint32_t k = 0; k < count; ++k, s += kRecordBytes) {
            ImuSample x;
            x.host_time_ns = get<std::int64_t>(s);
            x.device_sequence = get<std::uint64_t>(s + 8);
            x.device_time_s = get<double>(s + 16);
            for (int i = 0; i < 3; ++i) {
                x.gyro_dps[i] = get<double>(s + 24 + 8 * i);
                x.accel_g[i] = get<double>(s + 48 + 8 * i);
            }
            x.temperature_c = get<float>(s + 72);
            x.status = get<std::uint16_t>(s + 76);
            r.samples.push_back(x);
        }
        r.counters = countersFrom(s);
        ++r.blocks;
        at += qint64(kBlockHeaderBytes) + payload;
        r.good_bytes = at;
    }
    return r;
}

}  // namespace imualign::devices
