// imualign record: a static capture of every unit on the fixture into raw
// recordings (one .imr file per slot), for the Allan engine and re-analysis.
#include "cli_common.h"
#include "imualign/core/numbering.h"
#include "commands.h"

#include "imualign/devices/imu_reader.h"
#include "imualign/devices/recording.h"
#include "imualign/devices/station_config.h"

#include <QDateTime>
#include <QDir>
#include <QEventLoop>
#include <QJsonArray>
#include <QJsonObject>
#include <QSocketNotifier>
#include <QTimer>

#include <csignal>
#include <memory>

#include <unistd.h>

namespace imualign::cli {
namespace {

using namespace imualign::devices;

int g_pipe[2] = {-1, -1};
void onSignal(int)
{
    const char b = 1;
    [[maybe_unused]] const auto n = ::write(g_pipe[1], &b, 1);
}

struct Slot {
    std::unique_ptr<ImuReader> reader;
    std::unique_ptr<RecordingWriter> writer;
    QString path;
    QString sha256;
};

}  // namespace

int recordCommand(const QStringList &args)
{
    VerbParser p(QStringLiteral("record"),
                 QStringLiteral("Static capture of every fixture slot of a station into raw recordings\n"
                                "(OUT/record-<UTC time>/slot<K>.imr). Exit code 3 when a port cannot be opened,\n"
                                "falls silent or vanishes, or on SIGINT/SIGTERM; the files then end at their\n"
                                "last complete block."));
    p.addValueOption(QStringLiteral("station"), QStringLiteral("Station configuration with a fixture section."), QStringLiteral("file"));
    p.addValueOption(QStringLiteral("seconds"), QStringLiteral("Capture length."), QStringLiteral("s"));
    p.addValueOption(QStringLiteral("out"), QStringLiteral("Parent directory of the recording (default: the current one)."), QStringLiteral("dir"));
    if (!p.parse(args))
        return kExitOk;
    const double seconds = p.number(QStringLiteral("seconds"), VerbParser::Domain::Positive);
    if (seconds > 7 * 24 * 3600)
        throw UsageError(QStringLiteral("--seconds: '%1' is more than a week").arg(p.text(QStringLiteral("seconds"))));
    const Outcome<StationConfig> cfg = loadStationConfig(p.text(QStringLiteral("station")));
    if (!cfg)
        throw UsageError(QString::fromStdString(cfg.error().message()));
    if (cfg.value().fixture_slots.empty())
        throw UsageError(QStringLiteral("--station: '%1' has no fixture section: nothing to record").arg(p.text(QStringLiteral("station"))));
    const QDir parent(p.isSet(QStringLiteral("out")) ? p.text(QStringLiteral("out")) : QDir::currentPath());
    const QString name = QStringLiteral("record-") + QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd'T'HHmmss'Z'"));
    if (!parent.exists() || !parent.mkdir(name))
        throw UsageError(QStringLiteral("--out: cannot create '%1'").arg(parent.filePath(name)));
    const QDir dir(parent.filePath(name));

    if (g_pipe[0] < 0 && ::pipe(g_pipe) != 0)
        throw UsageError(QStringLiteral("cannot set up signal handling"));
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);

    QEventLoop loop;
    QString fault;
    auto fail = [&](const QString &why) {
        if (fault.isEmpty())
            fault = why;
        loop.quit();
    };
    QSocketNotifier signals_(g_pipe[0], QSocketNotifier::Read);
    QObject::connect(&signals_, &QSocketNotifier::activated, &loop, [&] { fail(QStringLiteral("interrupted by a signal")); });

    const auto &slots_cfg = cfg.value().fixture_slots;
    std::vector<Slot> units(slots_cfg.size());
    int opened = 0;
    for (std::size_t k = 0; k < slots_cfg.size(); ++k) {
        ImuPortSettings s;
        s.port_path = slots_cfg[k].port;
        applySlotStream(slots_cfg[k].stream, s);  // decoder, rate, units, axes
        s.baud = slots_cfg[k].baud;
        units[k].reader = std::make_unique<ImuReader>(s);
        ImuReader *r = units[k].reader.get();
        QObject::connect(r, &ImuReader::opened, &loop, [&] {
            if (++opened == int(units.size()))
                loop.quit();
        });
        QObject::connect(r, &ImuReader::failed, &loop, [&, k](const QString &e) { fail(QStringLiteral("slot %1: %2").arg(slotNumber(int(k))).arg(e)); });
        QObject::connect(r, &ImuReader::vanished, &loop, [&, k](const QString &e) { fail(QStringLiteral("slot %1: %2").arg(slotNumber(int(k))).arg(e)); });
        QObject::connect(r, &ImuReader::silent, &loop, [&, k](int ms) {
            fail(QStringLiteral("slot %1: port '%2' silent for %3 ms").arg(slotNumber(int(k))).arg(slots_cfg[k].port).arg(ms));
        });
        r->start();
    }
    QTimer::singleShot(10000, &loop, [&] { fail(QStringLiteral("the ports did not open within 10 s")); });
    loop.exec();

    std::int64_t t0 = 0;
    std::vector<DecodeCounters> at_start(units.size());
    if (fault.isEmpty()) {
        // Start clean: what a port held from before it was opened (a pty keeps
        // what nobody read) is drained and discarded for 300 ms, and the
        // counters are taken as the baseline of this recording.
        QTimer::singleShot(300, &loop, &QEventLoop::quit);
        loop.exec();
    }
    if (fault.isEmpty()) {
        for (std::size_t k = 0; k < units.size(); ++k) {
            units[k].reader->buffer().take();
            at_start[k] = units[k].reader->status().counters;
            units[k].path = dir.filePath(QStringLiteral("slot%1.imr").arg(k));
            units[k].writer = std::make_unique<RecordingWriter>(
                units[k].path,
                QJsonObject{{"format", "imualign raw recording 1"},
                            {"station", QString::fromStdString(cfg.value().name)},
                            {"fixture_id", cfg.value().fixture_id},
                            {"slot", int(k)},
                            {"port", slots_cfg[k].port},
                            {"decoder", slots_cfg[k].decoder},
                            {"counters_at_start", QJsonObject{{"frames_ok", qint64(at_start[k].frames_ok)},
                                                              {"dropped_frames", qint64(at_start[k].dropped_frames)},
                                                              {"crc_errors", qint64(at_start[k].crc_errors)}}},
                            {"started_utc", QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs)},
                            {"software", QStringLiteral(IMUALIGN_VERSION " (" IMUALIGN_SOURCE_REVISION ")")}});
            if (!units[k].writer->ok())
                throw UsageError(units[k].writer->error());
        }
        t0 = monotonicNs();
        QTimer flush;
        QObject::connect(&flush, &QTimer::timeout, &loop, [&] {
            for (std::size_t k = 0; k < units.size(); ++k) {
                const std::vector<ImuSample> batch = units[k].reader->buffer().take();
                if (!units[k].writer->append(batch, units[k].reader->status().counters))
                    fail(units[k].writer->error());
            }
            if (monotonicNs() - t0 >= std::int64_t(seconds * 1e9))
                loop.quit();
        });
        flush.start(100);
        loop.exec();
    }
    QJsonArray report;
    QString table = QStringLiteral("Recording %1 (%2 s)\n").arg(dir.path()).arg(fixed((monotonicNs() - t0) * 1e-9, 1));
    for (std::size_t k = 0; k < units.size(); ++k) {
        if (!units[k].writer)
            continue;
        units[k].writer->append(units[k].reader->buffer().take(), units[k].reader->status().counters);
        units[k].sha256 = units[k].writer->close();
        ReaderStatus st = units[k].reader->status();
        st.counters.dropped_frames -= at_start[k].dropped_frames;
        st.counters.crc_errors -= at_start[k].crc_errors;
        st.counters.saturated_samples -= at_start[k].saturated_samples;
        report.append(QJsonObject{{"slot", int(k)},
                                  {"file", units[k].path},
                                  {"sha256", units[k].sha256},
                                  {"samples", qint64(units[k].writer->samplesWritten())},
                                  {"dropped_frames", qint64(st.counters.dropped_frames)},
                                  {"crc_errors", qint64(st.counters.crc_errors)},
                                  {"saturated_samples", qint64(st.counters.saturated_samples)}});
        table += QStringLiteral("  slot %1  %2 samples  dropped %3  crc errors %4  saturated %5  %6  sha256 %7\n")
                     .arg(slotNumber(int(k)))
                     .arg(units[k].writer->samplesWritten(), 9)
                     .arg(st.counters.dropped_frames)
                     .arg(st.counters.crc_errors)
                     .arg(st.counters.saturated_samples)
                     .arg(units[k].path, units[k].sha256.left(16));
    }
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    if (!fault.isEmpty()) {
        if (t0 == 0)
            QDir(dir.path()).removeRecursively();  // failed before anything was recorded
        std::fprintf(stderr, "imualign record: %s\n", qPrintable(fault));
        return kExitStation;
    }
    if (p.json())
        printJson(QJsonObject{{"directory", dir.path()}, {"slots", report}});
    else
        printText(table);
    return kExitOk;
}

}  // namespace imualign::cli
