// The serial IMU reader over real pseudo-terminals: exact sample and drop
// counts, resynchronisation, batching, silence and hang-up detection.
#include "pty_pair.h"

#include "imualign/devices/imu_reader.h"

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>

#include <random>

using namespace imualign;
using namespace imualign::devices;
using imualign::test::PtyPair;

namespace {

std::vector<std::uint8_t> frames(std::uint32_t first, std::uint32_t count, std::uint32_t skip_every = 0)
{
    std::vector<std::uint8_t> out;
    for (std::uint32_t k = first; k < first + count; ++k) {
        if (skip_every && k % skip_every == skip_every - 1)
            continue;  // the IMU dropped this frame
        FrameFields f;
        f.sequence = static_cast<std::uint16_t>(k);
        f.device_time_us = 406 * k;
        f.gyro = {static_cast<std::int32_t>(k), -static_cast<std::int32_t>(k), 3};
        const auto b = encodeFrame(f);
        out.insert(out.end(), b.begin(), b.end());
    }
    return out;
}

}  // namespace

class TstImuReader : public QObject {
    Q_OBJECT

private slots:
    void streamOverPty_countsExact()
    {
        PtyPair pty;
        QVERIFY(pty.ok());
        ImuPortSettings s;
        s.port_path = pty.slavePath();
        ImuReader reader(s);
        QSignalSpy opened(&reader, &ImuReader::opened);
        reader.start();
        QVERIFY(opened.wait(5000));

        // 10000 frames, every 100th dropped by the IMU, 50 corrupt frames, garbage in between.
        std::vector<std::uint8_t> bytes = frames(0, 10000, 100);
        std::mt19937 rng(3);
        int corrupted = 0;
        for (std::size_t at = 4000; at + kFrameBytes < bytes.size() && corrupted < 50; at += 7000) {
            bytes[at - at % kFrameBytes + 20] ^= 0x55;  // inside a frame: its CRC fails
            ++corrupted;
        }
        const std::uint8_t junk[] = {0x00, 0xA5, 0x13, 0xA5, 0x5A, 0x02};
        bytes.insert(bytes.begin() + 40 * 123, std::begin(junk), std::end(junk));
        for (std::size_t i = 0; i < bytes.size(); i += 1000)
            QVERIFY(pty.write(std::span(bytes).subspan(i, std::min<std::size_t>(1000, bytes.size() - i))));

        const std::uint64_t expected_ok = 10000 - 100 - corrupted;
        QTRY_COMPARE_WITH_TIMEOUT(reader.status().counters.frames_ok, expected_ok, 10000);
        const ReaderStatus st = reader.status();
        QCOMPARE(st.counters.crc_errors, std::uint64_t(corrupted));
        QCOMPARE(st.counters.length_errors, std::uint64_t(1));          // the stray A5 5A 02
        // Frame 9999 (dropped by the IMU) is the last: no later counter reveals it.
        QCOMPARE(st.counters.dropped_frames, std::uint64_t(99 + corrupted));
        QCOMPARE(st.overflowed, std::uint64_t(0));
        const std::vector<ImuSample> got = reader.buffer().take();
        QCOMPARE(got.size(), std::size_t(expected_ok));
        for (std::size_t k = 1; k < got.size(); ++k) {
            QVERIFY(got[k].device_sequence > got[k - 1].device_sequence);
            QVERIFY(got[k].host_time_ns >= got[k - 1].host_time_ns);
        }
        QCOMPARE(got.front().gyro_dps[0], 0.0);
        QVERIFY(reader.buffer().take().empty());
    }

    void silentPort_reportedWithinOneSecond()
    {
        PtyPair pty;
        ImuPortSettings s;
        s.port_path = pty.slavePath();
        ImuReader reader(s);
        QSignalSpy opened(&reader, &ImuReader::opened), silent(&reader, &ImuReader::silent),
            resumed(&reader, &ImuReader::resumed);
        reader.start();
        QVERIFY(opened.wait(5000));
        QVERIFY(pty.write(frames(0, 10)));
        QTRY_COMPARE_WITH_TIMEOUT(reader.status().counters.frames_ok, std::uint64_t(10), 5000);
        QElapsedTimer quiet;
        quiet.start();
        QVERIFY(silent.wait(3000));
        QVERIFY2(quiet.elapsed() <= 1000, qPrintable(QStringLiteral("silence reported after %1 ms").arg(quiet.elapsed())));
        QVERIFY(reader.status().silent);
        QCOMPARE(silent.count(), 1);
        QVERIFY(pty.write(frames(10, 10)));
        QVERIFY(resumed.wait(3000));
        QVERIFY(!reader.status().silent);
    }

    void hangUp_reportedAsVanished()
    {
        PtyPair pty;
        ImuPortSettings s;
        s.port_path = pty.slavePath();
        ImuReader reader(s);
        QSignalSpy opened(&reader, &ImuReader::opened), vanished(&reader, &ImuReader::vanished),
            silent(&reader, &ImuReader::silent);
        reader.start();
        QVERIFY(opened.wait(5000));
        pty.closeSlave();
        QVERIFY(pty.write(frames(0, 5)));
        QTRY_COMPARE_WITH_TIMEOUT(reader.status().counters.frames_ok, std::uint64_t(5), 5000);
        QElapsedTimer since;
        since.start();
        pty.closeMaster();
        QVERIFY(vanished.wait(3000));
        QVERIFY2(since.elapsed() <= 1000, qPrintable(QStringLiteral("hang-up noticed after %1 ms").arg(since.elapsed())));
        QVERIFY(vanished.first().first().toString().contains(s.port_path));
        QVERIFY(reader.status().vanished);
        QVERIFY(!reader.status().open);
    }

    void missingPort_failsNamingThePath()
    {
        ImuPortSettings s;
        s.port_path = QStringLiteral("/nonexistent/ttyIMU9");
        ImuReader reader(s);
        QSignalSpy failed(&reader, &ImuReader::failed);
        reader.start();
        QVERIFY(failed.wait(5000));
        QVERIFY(failed.first().first().toString().contains("/nonexistent/ttyIMU9"));
        QVERIFY(!reader.status().open);
    }

    void boundedBuffer_countsOverflow()
    {
        SampleBuffer b(100);
        std::vector<ImuSample> batch(70);
        b.push(batch);
        QVERIFY(batch.empty());
        batch.resize(70);
        b.push(batch);
        QCOMPARE(b.size(), std::size_t(100));
        QCOMPARE(b.overflowed(), std::uint64_t(40));
        QCOMPARE(b.take().size(), std::size_t(100));
        QCOMPARE(b.size(), std::size_t(0));
    }
};

QTEST_GUILESS_MAIN(TstImuReader)
#include "tst_imu_reader.moc"
