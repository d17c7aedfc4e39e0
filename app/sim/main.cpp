// imualign-sim: the simulated station hardware. Serves the simulated rate-table
// controller over Modbus TCP or RTU (a pty) and the simulated IMUs on ptys,
// sensing that table. The options are parsed in sim_options.cpp; the server
// logic lives in devices/.
#include "sim_options.h"

#include "imualign/devices/sim_chamber.h"
#include "imualign/devices/sim_controller.h"
#include "imualign/devices/sim_imus.h"
#include "imualign/devices/sim_registers.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QSocketNotifier>
#include <QTimer>

#include <memory>

#include <csignal>
#include <cstdio>
#include <unistd.h>

using namespace imualign::devices;
using imualign::sim_app::AppOptions;

namespace {

int g_signal_pipe[2] = {-1, -1};

void onSignal(int)
{
    const char b = 1;
    [[maybe_unused]] auto n = write(g_signal_pipe[1], &b, 1);
}

int usage(const QString &message)
{
    std::fprintf(stderr, "imualign-sim: %s (imualign-sim --help lists the options)\n", qPrintable(message));
    return 2;
}

// The controller on its transport; prints where it listens. Null on failure (printed).
std::unique_ptr<SimController> startTable(const AppOptions &a)
{
    auto sim = std::make_unique<SimController>(a.table);
    if (Status s = sim->start(); !s) {
        std::fprintf(stderr, "imualign-sim: %s\n", s.error().message().c_str());
        return nullptr;
    }
    if (a.tcp)
        std::printf("listening on %s:%d\n", a.table.host.c_str(), sim->port());
    else
        std::printf("listening on %s -> %s (slave %d)\n", a.table.rtu_link.c_str(), sim->ptyName().c_str(), a.table.slave_id);
    return sim;
}

// The IMUs, sensing the simulated table's axis 0 (a static fixture without a
// controller), or on a two-axis table (--axes 2) both axes, the fixture on the
// inner one (the geometry of resources/stations/sim-2axis.json with the true
// non-orthogonality); writes the truth file; prints their ports. Null on failure (printed).
std::unique_ptr<SimImuFarm> startImus(const AppOptions &a, SimController *table, SimChamber *chamber)
{
    SimImuOptions io = a.imu;
    const bool two_axes = a.table.map.axes == 2;
    if (two_axes)
        io.geometry = imualign::nominalTwoAxisGeometry(a.non_orthogonality_arcsec);
    auto farm = std::make_unique<SimImuFarm>(io, [table, two_axes] {
        if (!table)
            return TableMotion{};
        const imualign::AxisState s = table->axis(0);
        TableMotion m{s.rate_dps, s.position_deg, 0, 0};
        if (two_axes) {
            const imualign::AxisState inner = table->axis(1);
            m.inner_rate_dps = inner.rate_dps;
            m.inner_position_deg = inner.position_deg;
        }
        return m;
    });
    farm->setMount(a.mount);
    if (chamber)  // the units sit in the chamber: IMU k is its unit mass k
        farm->setTemperatureSource([chamber, n = io.units] {
            const imualign::ChamberModel m = chamber->model();
            std::vector<double> c;
            for (int k = 0; k < n && k < m.units(); ++k)
                c.push_back(m.unitC(k));
            return c;
        });
    if (Status s = farm->start(); !s) {
        std::fprintf(stderr, "imualign-sim: %s\n", s.error().message().c_str());
        return nullptr;
    }
    if (!a.truth_path.isEmpty()) {
        QSaveFile f(a.truth_path);
        QJsonObject truth = farm->truthJson();
        if (chamber) {
            QJsonArray taus;
            for (double tau : a.chamber_sim.model.unit_tau_s)
                taus.append(tau);
            truth[QStringLiteral("temperature_source")] = QStringLiteral("chamber");
            truth[QStringLiteral("chamber")] = QJsonObject{{"time_scale", a.chamber_sim.time_scale},
                                                           {"ambient_c", a.chamber_sim.model.ambient_c},
                                                           {"air_tau_s", a.chamber_sim.model.air_tau_s},
                                                           {"unit_tau_s", taus}};
        }
        const QByteArray json = QJsonDocument(truth).toJson();
        if (!f.open(QIODevice::WriteOnly) || f.write(json) != json.size() || !f.commit()) {
            std::fprintf(stderr, "imualign-sim: --truth: cannot write '%s'\n", qPrintable(f.fileName()));
            return nullptr;
        }
    }
    const auto paths = farm->portPaths();
    for (std::size_t k = 0; k < paths.size(); ++k)
        std::printf("imu %zu on %s\n", k, paths[k].c_str());
    return farm;
}

// The simulated chamber on its own TCP port; prints where it listens. Null on failure (printed).
std::unique_ptr<SimChamber> startChamber(const AppOptions &a)
{
    auto chamber = std::make_unique<SimChamber>(a.chamber_sim);
    if (Status s = chamber->start(); !s) {
        std::fprintf(stderr, "imualign-sim: --chamber-tcp: %s\n", s.error().message().c_str());
        return nullptr;
    }
    std::printf("chamber listening on %s:%d (time scale %g)\n", a.chamber_sim.host.c_str(), chamber->port(),
                a.chamber_sim.time_scale);
    return chamber;
}

}  // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("imualign-sim"));
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Simulated station hardware: the rate-table controller (a Modbus server) and the IMUs\n"
        "on its fixture (one pty each, streaming the station's binary frame, sensing the table).\n"
        "Give at most one of --modbus-tcp and --modbus-rtu, --imu-ports for IMUs, --chamber-tcp for\n"
        "a temperature chamber on its own port (docs/chamber.md).\n"
        "Prints 'listening on ...' and 'imu N on PATH' lines once ready.\n"
        "Stops on SIGINT/SIGTERM. Fault-injection registers: holding 900-907 (docs/rate-table.md)."));
    p.addHelpOption();
    imualign::sim_app::declareTableOptions(p);
    imualign::sim_app::declareImuOptions(p);
    imualign::sim_app::declareChamberOptions(p);
    p.process(app);
    // Each option holds one value: a repeated one (--imu-stop=0:5 --imu-stop=1:9)
    // would silently keep only the last, so it is refused.
    const QStringList given = p.optionNames();
    for (const QString &name : given)
        if (given.count(name) > 1)
            return usage(QStringLiteral("--%1 is given %2 times: give it once (one fault of each kind per run)")
                             .arg(name).arg(given.count(name)));

    AppOptions a;
    if (auto e = imualign::sim_app::parseTableOptions(p, a))
        return usage(*e);
    if (auto e = imualign::sim_app::parseImuOptions(p, a))
        return usage(*e);
    if (auto e = imualign::sim_app::parseChamberOptions(p, a))
        return usage(*e);
    if (!a.tcp && !a.rtu && !a.imus && !a.chamber)
        return usage(QStringLiteral("nothing to simulate: give --modbus-tcp, --modbus-rtu, --imu-ports or --chamber-tcp"));

    std::unique_ptr<SimController> sim;
    if (a.tcp || a.rtu)
        if (!(sim = startTable(a)))
            return 3;
    // The chamber before the IMUs, which take their temperatures from it.
    std::unique_ptr<SimChamber> chamber;
    if (a.chamber)
        if (!(chamber = startChamber(a)))
            return 3;
    std::unique_ptr<SimImuFarm> farm;
    if (a.imus)
        if (!(farm = startImus(a, sim.get(), chamber.get())))
            return 3;
    std::fflush(stdout);

    // The simulated operator remounts the fixture by writing the mount register
    // (holding 908): the IMUs then sense the table about that fixture axis.
    QTimer mount_poll;
    std::uint16_t mount_code = 0;
    if (farm && sim) {
        QObject::connect(&mount_poll, &QTimer::timeout, &app, [&] {
            const std::uint16_t code = sim->holdingRegister(sim::kSimMount);
            if (code == mount_code || code < 1 || code > 6)
                return;
            mount_code = code;
            farm->setMount(*mountRotation(sim::kMountAxes[code - 1]));
            std::printf("mounted %s up\n", sim::kMountAxes[code - 1]);
            std::fflush(stdout);
        });
        mount_poll.start(2);
    }

    if (pipe(g_signal_pipe) != 0)
        return 3;
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    QSocketNotifier notifier(g_signal_pipe[0], QSocketNotifier::Read);
    QObject::connect(&notifier, &QSocketNotifier::activated, &app, [&] { app.quit(); });
    const int rc = app.exec();
    if (farm)
        farm->stop();
    if (sim)
        sim->stop();
    if (chamber)
        chamber->stop();
    return rc;
}
