// The IMU stream codec: binary frames and text lines, every malformed input
// counted, chunking and resynchronisation, counter wrap-around.
#include "imualign/core/imu_frame.h"

#include <QTest>

#include <random>

using namespace imualign;

namespace {

FrameFields fieldsFor(std::uint32_t k)
{
    FrameFields f;
    f.sequence = static_cast<std::uint16_t>(k);
    f.device_time_us = 406u * k;  // ~2460 Hz
    for (int i = 0; i < 3; ++i) {
        f.gyro[i] = static_cast<std::int32_t>(k * 7919u + i * 104729u) - 500000000;
        f.accel[i] = static_cast<std::int32_t>(k * 31u) * (i + 1);
    }
    f.temperature_centi_c = static_cast<std::int16_t>(2500 + k % 100);
    return f;
}

std::vector<std::uint8_t> streamOf(std::uint32_t first, std::uint32_t count)
{
    std::vector<std::uint8_t> bytes;
    for (std::uint32_t k = first; k < first + count; ++k) {
        const auto f = encodeFrame(fieldsFor(k));
        bytes.insert(bytes.end(), f.begin(), f.end());
    }
    return bytes;
}

std::vector<ImuSample> decodeAll(FrameDecoder &d, const std::vector<std::uint8_t> &bytes, std::mt19937 *chunker = nullptr)
{
    std::vector<ImuSample> out;
    std::size_t i = 0;
    std::uniform_int_distribution<std::size_t> size(1, 97);
    while (i < bytes.size()) {
        const std::size_t n = chunker ? std::min(size(*chunker), bytes.size() - i) : bytes.size() - i;
        d.feed(std::span(bytes).subspan(i, n), 0, out);
        i += n;
    }
    return out;
}

void verifyAccounting(const FrameDecoder &d, std::size_t pending_max = kFrameBytes)
{
    const auto &c = d.counters();
    const std::uint64_t accounted = c.frames_ok * kFrameBytes + c.garbage_bytes;
    QVERIFY2(accounted <= c.bytes_in && c.bytes_in - accounted < pending_max,
             qPrintable(QStringLiteral("bytes_in %1, frames %2, garbage %3").arg(c.bytes_in).arg(c.frames_ok).arg(c.garbage_bytes)));
}

}  // namespace

class TstImuFrame : public QObject {
    Q_OBJECT

private slots:
    void crc_knownCheckValue()
    {
        const std::string check = "123456789";
        QCOMPARE(crc16CcittFalse(std::span(reinterpret_cast<const std::uint8_t *>(check.data()), check.size())),
                 std::uint16_t(0x29B1));  // the catalogued check value of CRC-16/CCITT-FALSE
        // Slice-by-8 and byte-wise agree for every length.
        std::mt19937 rng(1);
        std::vector<std::uint8_t> data(100);
        for (auto &b : data)
            b = static_cast<std::uint8_t>(rng());
        for (std::size_t n = 0; n <= data.size(); ++n) {
            std::uint16_t bytewise = 0xFFFF;
            for (std::size_t k = 0; k < n; ++k)
                bytewise = crc16CcittFalse(std::span(&data[k], 1), bytewise);
            QCOMPARE(crc16CcittFalse(std::span(data.data(), n)), bytewise);
        }
    }

    void roundTrip_exact()
    {
        FrameFields f = fieldsFor(12345);
        f.status = kStatusGyroSaturatedY | kStatusSensorError;
        f.temperature_centi_c = -1234;
        const auto bytes = encodeFrame(f);
        QCOMPARE(bytes.size(), kFrameBytes);
        QCOMPARE(bytes[0], kFrameSync0);
        BinaryFrameDecoder d;
        std::vector<ImuSample> out;
        d.feed(bytes, 777, out);
        QCOMPARE(out.size(), size_t(1));
        const FrameScale scale;
        for (int i = 0; i < 3; ++i) {
            QCOMPARE(out[0].gyro_dps[i], f.gyro[i] * scale.gyro_lsb_dps);
            QCOMPARE(out[0].accel_g[i], f.accel[i] * scale.accel_lsb_g);
        }
        QCOMPARE(out[0].temperature_c, -12.34);
        QCOMPARE(out[0].status, f.status);
        QCOMPARE(out[0].host_time_ns, std::int64_t(777));
        QCOMPARE(out[0].device_time_s, f.device_time_us * 1e-6);
        QCOMPARE(d.counters().saturated_samples, std::uint64_t(1));
        QCOMPARE(d.counters().sensor_errors, std::uint64_t(1));
        QCOMPARE(toCounts(450.0, scale.gyro_lsb_dps), std::int32_t(1474560000));
        QCOMPARE(toCounts(1e12, scale.gyro_lsb_dps), std::numeric_limits<std::int32_t>::max());
    }

    void anyChunking_sameSamples()
    {
        const auto bytes = streamOf(0, 3000);
        BinaryFrameDecoder whole, pieces;
        std::mt19937 rng(9);
        const auto a = decodeAll(whole, bytes), b = decodeAll(pieces, bytes, &rng);
        QCOMPARE(a.size(), size_t(3000));
        QCOMPARE(b.size(), a.size());
        for (std::size_t k = 0; k < a.size(); ++k) {
            QCOMPARE(b[k].device_sequence, std::uint64_t(k));
            QVERIFY(b[k].gyro_dps == a[k].gyro_dps);
        }
        QCOMPARE(pieces.counters().garbage_bytes, std::uint64_t(0));
        QCOMPARE(pieces.counters().dropped_frames, std::uint64_t(0));
    }

    // Garbage (including stray sync bytes) between frames: every good frame is
    // recovered and every garbage byte is counted.
    void garbageBetweenFrames_everyGoodFrameRecovered()
    {
        std::mt19937 rng(5);
        std::vector<std::uint8_t> bytes;
        std::uint64_t garbage = 0;
        for (std::uint32_t k = 0; k < 2000; ++k) {
            const int junk = int(rng() % 8);
            for (int j = 0; j < junk; ++j)
                bytes.push_back(j == 0 ? kFrameSync0 : static_cast<std::uint8_t>(rng()));
            garbage += junk;
            const auto f = encodeFrame(fieldsFor(k));
            bytes.insert(bytes.end(), f.begin(), f.end());
        }
        BinaryFrameDecoder d;
        const auto out = decodeAll(d, bytes, &rng);
        QCOMPARE(out.size(), size_t(2000));
        QCOMPARE(d.counters().garbage_bytes, garbage);
        QCOMPARE(d.counters().dropped_frames, std::uint64_t(0));
        verifyAccounting(d);
    }

    void malformedFrames_countedAndNextFrameKept_data()
    {
        QTest::addColumn<int>("damage");
        QTest::addColumn<int>("crc");
        QTest::addColumn<int>("length");
        QTest::newRow("payload bit flip") << 0 << 1 << 0;
        QTest::newRow("crc byte flip") << 1 << 1 << 0;
        QTest::newRow("wrong length byte") << 2 << 0 << 1;
        QTest::newRow("wrong frame type") << 3 << 0 << 1;
        QTest::newRow("truncated to 20 bytes") << 4 << 1 << 0;
    }
    void malformedFrames_countedAndNextFrameKept()
    {
        QFETCH(int, damage);
        QFETCH(int, crc);
        QFETCH(int, length);
        auto bytes = streamOf(0, 10);
        const std::size_t at = 5 * kFrameBytes;  // frame 5
        switch (damage) {
        case 0: bytes[at + 15] ^= 0x10; break;
        case 1: bytes[at + 39] ^= 0x01; break;
        case 2: bytes[at + 3] = 41; break;
        case 3: bytes[at + 2] = 0x02; break;
        case 4: bytes.erase(bytes.begin() + at + 20, bytes.begin() + at + 40); break;
        }
        BinaryFrameDecoder d;
        const auto out = decodeAll(d, bytes);
        QCOMPARE(out.size(), size_t(9));
        QCOMPARE(out[5].device_sequence, std::uint64_t(6));  // frame 6 survived
        QCOMPARE(d.counters().crc_errors, std::uint64_t(crc));
        QCOMPARE(d.counters().length_errors, std::uint64_t(length));
        QCOMPARE(d.counters().sequence_gaps, std::uint64_t(1));
        QCOMPARE(d.counters().dropped_frames, std::uint64_t(1));
        verifyAccounting(d);
    }

    void sequence_wrapGapAndReset()
    {
        std::vector<std::uint8_t> bytes;
        auto add = [&](std::uint16_t seq, std::uint32_t t_us) {
            FrameFields f = fieldsFor(0);
            f.sequence = seq;
            f.device_time_us = t_us;
            const auto b = encodeFrame(f);
            bytes.insert(bytes.end(), b.begin(), b.end());
        };
        add(65534, 0xFFFFFC00u);
        add(65535, 0xFFFFFE00u);
        add(0, 0x00000100u);   // both counters wrap: no gap
        add(1, 0x00000300u);
        add(11, 0x00000500u);  // 9 frames dropped
        add(3, 0x00000700u);   // backwards: a reset
        BinaryFrameDecoder d;
        const auto out = decodeAll(d, bytes);
        QCOMPARE(out.size(), size_t(6));
        QCOMPARE(out[2].device_sequence, std::uint64_t(65536));
        QCOMPARE(out[3].device_sequence, std::uint64_t(65537));
        QCOMPARE(out[4].device_sequence, std::uint64_t(65547));
        QVERIFY(out[2].device_time_s > out[1].device_time_s);
        QCOMPARE_LE(std::abs(out[2].device_time_s - out[1].device_time_s - 768e-6), 1e-9);  // 0x200 to the wrap + 0x100 after it
        QCOMPARE(d.counters().sequence_gaps, std::uint64_t(1));
        QCOMPARE(d.counters().dropped_frames, std::uint64_t(9));
        QCOMPARE(d.counters().sequence_resets, std::uint64_t(1));
    }

    void randomBytes_noCrashAndAccounted()
    {
        std::mt19937 rng(77);
        std::vector<std::uint8_t> bytes(1 << 20);
        for (auto &b : bytes)
            b = static_cast<std::uint8_t>(rng() % 3 == 0 ? (rng() % 2 ? kFrameSync0 : kFrameSync1) : rng());
        BinaryFrameDecoder d;
        const auto out = decodeAll(d, bytes, &rng);
        QCOMPARE(d.counters().frames_ok, std::uint64_t(out.size()));
        QVERIFY(d.counters().garbage_bytes > bytes.size() - 100);
        verifyAccounting(d);
    }

    void text_linesParsedAndMalformedCounted()
    {
        TextFormat f;
        f.rate_hz = 100;
        f.gyro_unit = TextFormat::GyroUnit::Rps;
        f.accel_unit = TextFormat::AccelUnit::Mps2;
        f.gyro_range_dps = 300;
        TextLineDecoder d(f);
        const std::string text = "# header comment\n"
                                 "0.1,0.2,0.3\n"
                                 "1, 2 ,3,9.80665,0,-9.80665,25.5\r\n"
                                 "\n"
                                 "1,2\n"             // too few fields
                                 "1,2,3,4\n"         // neither 3, 6 nor 7
                                 "1,x,3\n"           // not a number
                                 "nan,0,0\n"         // not finite
                                 "6,0,0\n"           // 344 deg/s: saturated at a 300 deg/s range
                                 "0,0,0";            // incomplete: waits for its newline
        std::vector<ImuSample> out;
        for (std::size_t i = 0; i < text.size(); i += 7)
            d.feed(std::span(reinterpret_cast<const std::uint8_t *>(text.data()) + i, std::min<std::size_t>(7, text.size() - i)), 5, out);
        QCOMPARE(out.size(), size_t(3));
        QCOMPARE_LE(std::abs(out[0].gyro_dps[1] - 0.2 * 180 / M_PI), 1e-12);
        QCOMPARE_LE(std::abs(out[1].accel_g[0] - 1.0), 1e-15);
        QCOMPARE_LE(std::abs(out[1].accel_g[2] + 1.0), 1e-15);
        QCOMPARE(out[1].temperature_c, 25.5);
        QCOMPARE(out[1].device_time_s, 0.01);
        QVERIFY(out[2].saturated());
        QCOMPARE(d.counters().malformed_lines, std::uint64_t(4));
        QCOMPARE(d.counters().saturated_samples, std::uint64_t(1));
        out.clear();
        d.feed(std::span(reinterpret_cast<const std::uint8_t *>("\n"), 1), 6, out);
        QCOMPARE(out.size(), size_t(1));  // the held line completes
    }

    void textColumns_countsAndOrderAsDeclared()
    {
        TextFormat f;
        f.rate_hz = 1000;
        f.gyro_unit = TextFormat::GyroUnit::Counts;
        f.gyro_scale_dps = 0.01;
        f.columns = {TextColumn::Skip, TextColumn::Gz, TextColumn::Gx, TextColumn::Gy, TextColumn::TempC};
        TextLineDecoder d(f);
        const std::string text = "12.5,300,100,-200,31.25\n"   // time stamp skipped, gyro z first
                                 "12.6,1,2,3\n";               // four fields where five are declared
        std::vector<ImuSample> out;
        d.feed(std::span(reinterpret_cast<const std::uint8_t *>(text.data()), text.size()), 1, out);
        QCOMPARE(out.size(), size_t(1));
        QCOMPARE(out[0].gyro_dps, Eigen::Vector3d(1.0, -2.0, 3.0));
        QCOMPARE(out[0].temperature_c, 31.25);
        QCOMPARE(out[0].accel_g, Eigen::Vector3d::Zero().eval());
        QCOMPARE(d.counters().malformed_lines, std::uint64_t(1));
    }

    void axisMap_parsesAppliesAndInverts_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<bool>("valid");
        QTest::newRow("identity") << "x,y,z" << true;
        QTest::newRow("swap negate") << "-y,x,z" << true;
        QTest::newRow("signs spaces") << " +z, -x ,y" << true;
        QTest::newRow("repeat") << "x,x,z" << false;
        QTest::newRow("two") << "x,y" << false;
        QTest::newRow("four") << "x,y,z,x" << false;
        QTest::newRow("w") << "x,y,w" << false;
        QTest::newRow("empty") << "" << false;
        QTest::newRow("double sign") << "--x,y,z" << false;
    }
    void axisMap_parsesAppliesAndInverts()
    {
        QFETCH(QString, text);
        QFETCH(bool, valid);
        const std::optional<AxisMap> m = parseAxisMap(text.toStdString());
        QCOMPARE(m.has_value(), valid);
        if (!m)
            return;
        const Eigen::Vector3d unit(1, 2, 3);
        QCOMPARE(m->toUnit(m->toStream(unit)), unit);
        if (text == QLatin1String("-y,x,z")) {
            QCOMPARE(m->toUnit(Eigen::Vector3d(10, 20, 30)), Eigen::Vector3d(-20, 10, 30));
            ImuSample s;
            s.gyro_dps = Eigen::Vector3d(10, 20, 30);
            s.status = kStatusGyroSaturatedY;  // the stream's y saturated: the unit's x
            std::vector<ImuSample> v{s};
            applyAxisMap(*m, v);
            QCOMPARE(v[0].gyro_dps, Eigen::Vector3d(-20, 10, 30));
            QCOMPARE(v[0].status, kStatusGyroSaturatedX);
        }
    }

    void decoderFactory_knowsTheFormats()
    {
        QVERIFY(makeDecoder("binary"));
        QVERIFY(makeDecoder("text"));
        QVERIFY(!makeDecoder("vendor-x"));
    }
};

QTEST_APPLESS_MAIN(TstImuFrame)
#include "tst_imu_frame.moc"
