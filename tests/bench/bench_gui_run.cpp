// bench_gui_run: the operator view (offscreen) through whole simulated runs
// of N units (default 16) over the real transports, twice back to back: with
// the live plots shown and pulling, then with them switched off. Reports, per
// run, the GUI thread's event-loop gaps (a 5 ms precise timer: the longest
// interval and the 99th percentile) and the GUI thread's CPU time per wall
// second, and the ratio of the two runs' CPU (what the plots cost).
//   bench_gui_run [--units 16] [--imu-rate-hz 410] [--profile short] [--seed 1] [--order on-off|off-on]
#include "imualign/ui/live_plot.h"
#include "imualign/ui/operator_view.h"

#include <QApplication>
#include <QCheckBox>
#include <QEventLoop>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <vector>

namespace {

double threadCpuS()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + double(ts.tv_nsec) * 1e-9;
}

struct Figures {
    bool ok = false;
    QString status;
    double wall_s = 0, cpu_s = 0, max_gap_ms = 0, p99_gap_ms = 0;
    std::vector<std::pair<double, double>> worst;  // the longest gaps: (ms, ended at s since Start)
    int redraws = 0;
    int units = 0;
};

Figures runOnce(const QString &station_path, const QString &db, int units, const QString &profile, const QString &rate, quint64 seed, bool plots)
{
    imualign::ui::OperatorViewOptions o;
    o.station_path = station_path;
    o.profile = profile;
    o.db_path = db;
    o.operator_name = QStringLiteral("bench");
    o.sim_executable = QStringLiteral(IMUALIGN_SIM);
    o.sim_args = {QStringLiteral("--imu-rate-hz=%1").arg(rate)};
    o.sim_seed = seed;
    o.software_version = QStringLiteral("bench");
    o.source_revision = QStringLiteral("bench");
    imualign::ui::OperatorView v(o);
    v.resize(1600, 1000);
    v.show();
    v.setEngineer(true);  // a station file run simulated: the engineer's (an operator is refused)
    v.findChild<QCheckBox *>(QStringLiteral("simulate"))->setChecked(true);
    for (int k = 0; k < units; ++k)
        v.findChild<QLineEdit *>(QStringLiteral("serial%1").arg(k))->setText(QStringLiteral("BENCH-%1").arg(k + 1, 2, 10, QLatin1Char('0')));
    auto *live = v.findChild<imualign::ui::LivePlotPanel *>(QStringLiteral("livePlots"));
    live->setLive(plots);
    QCoreApplication::processEvents();

    Figures f;
    f.units = units;
    bool finished = false;
    QObject::connect(&v, &imualign::ui::OperatorView::runFinished, [&](const imualign::ui::RunOutcome &out) {
        finished = true;
        f.ok = out.opened;
        f.status = !out.opened ? out.error
                   : out.report.status == imualign::RunStatus::Passed ? QStringLiteral("passed")
                   : out.report.status == imualign::RunStatus::Failed ? QStringLiteral("failed: ") + QString::fromStdString(out.report.message)
                                                                     : QStringLiteral("aborted: ") + QString::fromStdString(out.report.message);
    });
    std::vector<double> gaps_ms;
    std::vector<std::pair<double, double>> gaps_at;
    gaps_ms.reserve(100000);
    gaps_at.reserve(100000);
    QElapsedTimer wall;
    QElapsedTimer tick_clock;
    QTimer probe;
    probe.setTimerType(Qt::PreciseTimer);
    probe.setInterval(5);
    QObject::connect(&probe, &QTimer::timeout, [&] {
        gaps_ms.push_back(double(tick_clock.nsecsElapsed()) * 1e-6);
        gaps_at.emplace_back(gaps_ms.back(), double(wall.nsecsElapsed()) * 1e-9);
        tick_clock.restart();
    });

    wall.start();
    const double cpu0 = threadCpuS();
    tick_clock.start();
    probe.start();
    v.findChild<QPushButton *>(QStringLiteral("start"))->click();
    // A real event loop (processEvents(flags, ms) ignores WaitForMoreEvents and would spin).
    QEventLoop loop;
    QObject::connect(&v, &imualign::ui::OperatorView::runFinished, &loop, &QEventLoop::quit, Qt::QueuedConnection);
    QTimer::singleShot(600000, &loop, &QEventLoop::quit);
    loop.exec();
    probe.stop();
    f.cpu_s = threadCpuS() - cpu0;
    f.wall_s = double(wall.nsecsElapsed()) * 1e-9;
    if (!finished)
        f.status = QStringLiteral("did not finish in 600 s");
    std::sort(gaps_ms.begin(), gaps_ms.end());
    if (!gaps_ms.empty()) {
        f.max_gap_ms = gaps_ms.back();
        f.p99_gap_ms = gaps_ms[std::min(gaps_ms.size() - 1, std::size_t(double(gaps_ms.size()) * 0.99))];
    }
    f.redraws = live->redrawCount();
    std::sort(gaps_at.begin(), gaps_at.end(), [](const auto &a, const auto &b) { return a.first > b.first; });
    gaps_at.resize(std::min<std::size_t>(3, gaps_at.size()));
    f.worst = gaps_at;
    return f;
}

void print(const char *label, const Figures &f)
{
    std::printf("%-12s %s\n", label, qPrintable(f.status));
    std::printf("  wall %.1f s, GUI thread CPU %.2f s = %.4f CPU s per wall s\n", f.wall_s, f.cpu_s, f.cpu_s / f.wall_s);
    std::printf("  event-loop gap (5 ms probe): max %.1f ms, p99 %.1f ms; longest at", f.max_gap_ms, f.p99_gap_ms);
    for (const auto &[ms, at] : f.worst)
        std::printf(" %.0f ms (t = %.1f s)", ms, at);
    std::printf("\n");
    std::printf("  plot refreshes %d (%.1f per s)\n", f.redraws, f.redraws / f.wall_s);
}

}  // namespace

int main(int argc, char **argv)
{
    qputenv("QT_QPA_PLATFORM", qgetenv("QT_QPA_PLATFORM").isEmpty() ? QByteArray("offscreen") : qgetenv("QT_QPA_PLATFORM"));
    QApplication app(argc, argv);
    int units = 16;
    QString rate = QStringLiteral("410"), profile = QStringLiteral("short"), order = QStringLiteral("on-off");
    quint64 seed = 1;
    const QStringList args = app.arguments();
    for (qsizetype i = 1; i + 1 < args.size(); i += 2) {
        if (args[i] == QLatin1String("--units"))
            units = std::clamp(args[i + 1].toInt(), 1, 16);
        else if (args[i] == QLatin1String("--imu-rate-hz"))
            rate = args[i + 1];
        else if (args[i] == QLatin1String("--profile"))
            profile = args[i + 1];
        else if (args[i] == QLatin1String("--seed"))
            seed = args[i + 1].toULongLong();
        else if (args[i] == QLatin1String("--order"))
            order = args[i + 1];
        else {
            std::fprintf(stderr, "usage: bench_gui_run [--units 16] [--imu-rate-hz 410] [--profile short] [--seed 1] [--order on-off|off-on]\n");
            return 2;
        }
    }
    QTemporaryDir tmp;
    // A station with `units` slots on the simulated table (the simulator's
    // ptys replace the ports when simulating).
    QJsonArray fixture_slots;
    for (int k = 0; k < units; ++k)
        fixture_slots.append(QJsonObject{{"port", QStringLiteral("/tmp/imualign-sim/imu%1").arg(k)}, {"decoder", "binary"}});
    const QJsonObject table{{"transport", "tcp"}, {"tcp", QJsonObject{{"host", "127.0.0.1"}, {"port", 1502}, {"unit_id", 1}}},
                            {"register_map", QStringLiteral(IMUALIGN_MAPS "/imualign-sim.json")}, {"response_timeout_ms", 200},
                            {"byte_timeout_ms", 50}, {"retries", 2}, {"retry_backoff_ms", 20}, {"heartbeat_period_ms", 100},
                            {"disable_on_stop", true}};
    const QJsonObject station{{"version", 1}, {"name", "bench station"}, {"id", "bench-16"}, {"table", table},
                              {"limits", QJsonObject{{"max_rate_dps", 300}, {"max_accel_dps2", 200}, {"imu_range_dps", 450}}},
                              {"fixture", QJsonObject{{"id", QStringLiteral("fx-%1").arg(units)}, {"slots", fixture_slots}}}};
    const QString station_path = tmp.filePath(QStringLiteral("station.json"));
    QFile sf(station_path);
    if (!sf.open(QIODevice::WriteOnly) || sf.write(QJsonDocument(station).toJson()) < 0)
        return 3;
    sf.close();

    std::printf("bench_gui_run: %d units at %s Hz, profile %s, offscreen 1600x1000\n", units, qPrintable(rate), qPrintable(profile));
    const bool on_first = order != QLatin1String("off-on");
    Figures on, off;
    if (on_first) {
        on = runOnce(station_path, tmp.filePath(QStringLiteral("on.sqlite")), units, profile, rate, seed, true);
        off = runOnce(station_path, tmp.filePath(QStringLiteral("off.sqlite")), units, profile, rate, seed, false);
    } else {
        off = runOnce(station_path, tmp.filePath(QStringLiteral("off.sqlite")), units, profile, rate, seed, false);
        on = runOnce(station_path, tmp.filePath(QStringLiteral("on.sqlite")), units, profile, rate, seed, true);
    }
    print("plots on:", on);
    print("plots off:", off);
    const double r_on = on.cpu_s / on.wall_s, r_off = off.cpu_s / off.wall_s;
    std::printf("GUI CPU per wall s: plots on %.4f, off %.4f, ratio %.2f; the plots cost %.4f CPU s per s (%.1f %% of a core)\n",
                r_on, r_off, r_off > 0 ? r_on / r_off : 0.0, r_on - r_off, 100 * (r_on - r_off));
    return on.ok && off.ok ? 0 : 1;
}
