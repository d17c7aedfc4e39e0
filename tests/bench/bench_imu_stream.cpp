// End to end: N simulated IMUs (imualign-sim, a separate process) stream over
// ptys to the station's serial readers in this process.
//
//   build/bin/bench_imu_stream [--units 16] [--seconds 60] [--rate-hz 2460] [--load 0]
//
// The figures of issue 15 (say `uptime` with each; the machine may be shared):
//   build/bin/bench_imu_stream --units 16 --rate-hz 2460 --seconds 60            # idle
//   build/bin/bench_imu_stream --units 16 --rate-hz 2460 --seconds 60 --load 2   # + two busy loops
//
// --load N starts N CPU-bound processes beside it (busy loops at normal
// priority: load about N + 2 on 2 cores). The simulator runs at high priority
// (chrt --fifo 30 where permitted, else nice -n -15; the line "simulator
// priority:" says which) so the frames counted as lost are the reader's, not a
// starved simulator's. The readers raise their own priority (docs/imu-streams.md).
//
// Reports frames received and dropped per unit (goal: zero dropped) and the
// CPU the reading side used (this process: readers, decoders, buffers, a
// consumer draining every 40 ms) as a share of one core (goal: <= 15 %).
#include "imualign/devices/imu_reader.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QProcess>
#include <QTemporaryDir>
#include <QTimer>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

#include <sys/resource.h>

using namespace imualign::devices;

namespace {

double cpuSeconds()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Starts the simulator at real-time priority, else at nice -15, else as it is.
const char *startHighPriority(QProcess &sim, const QString &exe, const QStringList &args)
{
    struct Try {
        const char *how;
        QString program;
        QStringList prefix;
    };
    const Try tries[] = {{"SCHED_FIFO 30 (chrt)", QStringLiteral("chrt"), {"--fifo", "30", exe}},
                         {"nice -15", QStringLiteral("nice"), {"-n", "-15", exe}}};
    for (const Try &t : tries) {
        // chrt/nice fail at once when not permitted; a started simulator prints its ports.
        QProcess probe;
        probe.start(t.program, t.prefix.mid(0, t.prefix.size() - 1) + QStringList{"true"});
        if (!probe.waitForFinished(5000) || probe.exitStatus() != QProcess::NormalExit || probe.exitCode() != 0)
            continue;
        sim.start(t.program, t.prefix + args);
        return t.how;
    }
    sim.start(exe, args);
    return "normal (chrt and nice -15 were refused)";
}

}  // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    int units = 16;
    double seconds = 60, rate = 2460;
    int load = 0;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--units"))
            units = std::atoi(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--seconds"))
            seconds = std::atof(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--rate-hz"))
            rate = std::atof(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--load"))
            load = std::atoi(argv[i + 1]);
        else {
            std::fprintf(stderr, "bench_imu_stream: unknown option %s\n", argv[i]);
            return 2;
        }
    }
    QTemporaryDir dir;
    QProcess sim;
    sim.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    const QString sim_exe = QDir(QCoreApplication::applicationDirPath()).filePath("imualign-sim");
    const QStringList sim_args{"--imu-ports", dir.path(), "--units", QString::number(units), "--imu-rate-hz", QString::number(rate)};
    const char *priority = startHighPriority(sim, sim_exe, sim_args);
    std::printf("simulator priority: %s\n", priority);
    std::vector<std::unique_ptr<QProcess>> hogs;
    for (int k = 0; k < load; ++k) {
        hogs.push_back(std::make_unique<QProcess>());
        hogs.back()->start(QStringLiteral("/bin/sh"), {"-c", "while :; do :; done"});
    }
    int announced = 0;
    QElapsedTimer wait;
    wait.start();
    while (announced < units && wait.elapsed() < 10000 && sim.waitForReadyRead(1000))
        while (sim.canReadLine())
            announced += sim.readLine().startsWith("imu ") ? 1 : 0;
    if (announced < units) {
        std::fprintf(stderr, "bench_imu_stream: imualign-sim did not start its IMUs\n");
        return 3;
    }
    std::vector<std::unique_ptr<ImuReader>> readers;
    for (int k = 0; k < units; ++k) {
        ImuPortSettings s;
        s.port_path = dir.filePath(QStringLiteral("imu%1").arg(k));
        readers.push_back(std::make_unique<ImuReader>(s));
        readers.back()->start();
    }
    // The consumer: drains every buffer every 40 ms, as the run engine will.
    std::uint64_t consumed = 0;
    QTimer drain;
    QObject::connect(&drain, &QTimer::timeout, [&] {
        for (auto &r : readers)
            consumed += r->buffer().take().size();
    });
    drain.start(40);
    // Run the event loop (blocking, not spinning) for ms milliseconds.
    auto runFor = [](int ms) {
        QEventLoop loop;
        QTimer::singleShot(ms, &loop, &QEventLoop::quit);
        loop.exec();
    };
    // Skip the first second (ports opening), then measure.
    runFor(1000);
    std::vector<std::uint64_t> ok0, drop0;
    for (auto &r : readers) {
        ok0.push_back(r->status().counters.frames_ok);
        drop0.push_back(r->status().counters.dropped_frames + r->status().counters.crc_errors);
    }
    const double cpu0 = cpuSeconds();
    QElapsedTimer wall;
    wall.start();
    runFor(int(seconds * 1000));
    const double wall_s = wall.elapsed() / 1000.0, cpu = cpuSeconds() - cpu0;
    std::uint64_t frames = 0, dropped = 0, overflow = 0;
    for (int k = 0; k < units; ++k) {
        const ReaderStatus st = readers[k]->status();
        frames += st.counters.frames_ok - ok0[k];
        dropped += st.counters.dropped_frames + st.counters.crc_errors - drop0[k];
        overflow += st.overflowed;
    }
    sim.terminate();
    sim.waitForFinished(5000);
    for (auto &h : hogs) {
        h->kill();
        h->waitForFinished(2000);
    }
    double loadavg[3] = {};
    getloadavg(loadavg, 3);
    std::printf("bench_imu_stream: %d units at %.0f Hz for %.1f s over ptys, %d CPU-bound processes beside it, "
                "load average %.2f %.2f %.2f\n",
                units, rate, wall_s, load, loadavg[0], loadavg[1], loadavg[2]);
    std::printf("frames received %llu (%.0f per unit per s, expected %.0f), dropped or corrupt %llu, buffer overflow %llu\n",
                (unsigned long long)frames, frames / wall_s / units, rate, (unsigned long long)dropped,
                (unsigned long long)overflow);
    std::printf("reading side CPU: %.2f s in %.1f s = %.1f %% of one core (goal <= 15 %%); consumed %llu samples\n", cpu,
                wall_s, 100 * cpu / wall_s, (unsigned long long)consumed);
    return dropped == 0 ? 0 : 1;
}
