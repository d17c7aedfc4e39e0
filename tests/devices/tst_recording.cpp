// Raw recordings on disk: exact round trip, a cut at any byte (a crash or a
// power cut) keeps every complete block and reports the cut, a flipped byte
// is caught by the block CRC.
#include "imualign/devices/recording.h"

#include <QFile>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <random>

using namespace imualign;
using namespace imualign::devices;

namespace {

ImuSample sampleAt(std::uint64_t k)
{
    ImuSample s;
    s.device_sequence = k;
    s.device_time_s = k / 2460.0;
    s.host_time_ns = std::int64_t(k) * 406504 + 123;
    s.gyro_dps = Eigen::Vector3d(0.1 * k, -1e-7 * k, 100.0 + 1e-9 * k);
    s.accel_g = Eigen::Vector3d(0, 0, 1.0 + 1e-6 * k);
    s.temperature_c = 25.25;
    s.status = static_cast<std::uint16_t>(k % 7 == 0 ? kStatusGyroSaturatedZ : 0);
    return s;
}

// Writes `blocks` blocks of `per_block` samples; returns the byte offset where each block ends.
std::vector<qint64> writeRecording(const QString &path, int blocks, int per_block, QString *sha = nullptr)
{
    RecordingWriter w(path, QJsonObject{{"serial", "SN-REC-1"}, {"slot", 2}, {"rate_hz", 2460}});
    std::vector<qint64> ends;
    ends.push_back(w.bytesWritten());
    DecodeCounters c;
    std::uint64_t k = 0;
    for (int b = 0; b < blocks; ++b) {
        std::vector<ImuSample> batch;
        for (int i = 0; i < per_block; ++i)
            batch.push_back(sampleAt(k++));
        c.frames_ok = k;
        c.dropped_frames = b;
        w.append(batch, c);
        ends.push_back(w.bytesWritten());
    }
    const QString digest = w.close();
    if (sha)
        *sha = digest;
    return ends;
}

}  // namespace

class TstRecording : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;

private slots:
    void roundTrip_exact()
    {
        const QString path = dir_.filePath("rt.imr");
        QString sha;
        writeRecording(path, 40, 256, &sha);
        QString error;
        const auto r = readRecording(path, &error);
        QVERIFY2(r, qPrintable(error));
        QVERIFY2(r->damage.isEmpty(), qPrintable(r->damage));
        QCOMPARE(r->blocks, size_t(40));
        QCOMPARE(r->samples.size(), size_t(40 * 256));
        QCOMPARE(r->metadata["serial"].toString(), QStringLiteral("SN-REC-1"));
        for (std::size_t k = 0; k < r->samples.size(); k += 997) {
            const ImuSample e = sampleAt(k), &g = r->samples[k];
            QCOMPARE(g.device_sequence, e.device_sequence);
            QCOMPARE(g.host_time_ns, e.host_time_ns);
            QVERIFY(g.gyro_dps == e.gyro_dps);  // doubles stored bit-exact
            QCOMPARE(g.status, e.status);
        }
        QCOMPARE(r->counters.frames_ok, std::uint64_t(40 * 256));
        QCOMPARE(r->counters.dropped_frames, std::uint64_t(39));
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(sha, QString::fromLatin1(QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256).toHex()));
    }

    void cutAtRandomByte_everyCompleteBlockKept()
    {
        const QString path = dir_.filePath("full.imr");
        const std::vector<qint64> ends = writeRecording(path, 30, 100);
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray all = f.readAll();
        std::mt19937 rng(2026);
        std::uniform_int_distribution<qint64> cut(ends.front(), all.size() - 1);
        for (int trial = 0; trial < 60; ++trial) {
            const qint64 at = cut(rng);
            const QString cut_path = dir_.filePath(QStringLiteral("cut%1.imr").arg(trial));
            QFile c(cut_path);
            QVERIFY(c.open(QIODevice::WriteOnly));
            c.write(all.left(at));
            c.close();
            QString error;
            const auto r = readRecording(cut_path, &error);
            QVERIFY2(r, qPrintable(error));
            const auto complete = std::upper_bound(ends.begin(), ends.end(), at) - ends.begin() - 1;
            QCOMPARE(qint64(r->blocks), qint64(complete));
            QCOMPARE(r->samples.size(), size_t(complete * 100));
            QCOMPARE(r->good_bytes, ends[complete]);
            if (at == ends[complete])
                QVERIFY(r->damage.isEmpty());
            else
                QVERIFY2(r->damage.contains(QStringLiteral("at byte %1").arg(ends[complete])), qPrintable(r->damage));
        }
    }

    void flippedByte_caughtByBlockCrc()
    {
        const QString path = dir_.filePath("flip.imr");
        const std::vector<qint64> ends = writeRecording(path, 10, 50);
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadWrite));
        f.seek(ends[6] + 500);  // inside block 7's payload
        char b;
        f.getChar(&b);
        f.seek(ends[6] + 500);
        f.putChar(char(b ^ 0x04));
        f.close();
        QString error;
        const auto r = readRecording(path, &error);
        QVERIFY(r);
        QCOMPARE(r->blocks, size_t(6));
        QVERIFY2(r->damage.contains("bad CRC"), qPrintable(r->damage));
    }

    void badFiles_refusedWithReason()
    {
        QString error;
        QVERIFY(!readRecording(dir_.filePath("missing.imr"), &error));
        QVERIFY2(error.contains("cannot read: No such file"), qPrintable(error));
        // A device is refused at once, never read (it was read until memory ran out).
        QVERIFY(!readRecording(QStringLiteral("/dev/zero"), &error));
        QVERIFY2(error.contains("is a character device, not a regular file"), qPrintable(error));
        const QString junk = dir_.filePath("junk.imr");
        QFile f(junk);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("tau_s,dev\n1,2\n");
        f.close();
        QVERIFY(!readRecording(junk, &error));
        QVERIFY(error.contains("not an imualign recording"));
        // The writer never overwrites.
        RecordingWriter w(junk, {});
        QVERIFY(!w.ok());
        QVERIFY(w.error().contains("already exists"));
    }
};

QTEST_GUILESS_MAIN(TstRecording)
#include "tst_recording.moc"
