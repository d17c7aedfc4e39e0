// Renders the thermal views (offscreen QWidget::grab) into PNGs:
//   render_thermal_screenshots OUT_DIR
// operator-soak: the operator view during a simulated thermal run
// (resources/stations/sim-thermal.json, imualign-sim serving the chamber,
// the thermal profile), at the first soak reading with the air in its band
// and a unit still holding the step; the run is then aborted.
// engineering-thermal: the engineering view's temperature models page of a
// five-set-point run of four units on the virtual rig (thermal_fixture.h).
// Used by scripts/screenshots for docs/screenshots/.
#include "imualign/ui/operator_view.h"
#include "imualign/ui/run_controller.h"
#include "imualign/ui/thermal_page.h"

#include "render_support.h"
#include "thermal_fixture.h"

#include <QApplication>
#include <QCheckBox>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPushButton>
#include <QTemporaryDir>

#include <algorithm>
#include <cstdio>

using imualign::test::waitFor;

namespace {

void scan(QLineEdit *e, const QString &serial)
{
    e->setFocus();
    e->setText(serial);
    QKeyEvent enter(QEvent::KeyPress, Qt::Key_Return, Qt::NoModifier);
    QCoreApplication::sendEvent(e, &enter);
}

bool soakShot(const QDir &out)
{
    QTemporaryDir tmp;
    imualign::ui::OperatorViewOptions o;
    o.station_path = QStringLiteral(IMUALIGN_SOURCE_DIR "/resources/stations/sim-thermal.json");
    o.profile = QStringLiteral(IMUALIGN_SOURCE_DIR "/resources/profiles/thermal.json");
    o.db_path = tmp.filePath(QStringLiteral("results.sqlite"));
    o.sim_executable = QStringLiteral(IMUALIGN_SIM);
    o.sim_args = {QStringLiteral("--imu-rate-hz=820")};
    o.sim_seed = 7;
    o.operator_name = QStringLiteral("demo");
    o.software_version = QStringLiteral(IMUALIGN_VERSION);
    o.source_revision = QStringLiteral(IMUALIGN_SOURCE_REVISION);
    imualign::ui::OperatorView v(o);
    v.setEngineer(true);
    v.findChild<QCheckBox *>(QStringLiteral("simulate"))->setChecked(true);
    v.resize(1440, 900);
    v.show();
    for (int k = 0; k < 4; ++k)
        scan(v.findChild<QLineEdit *>(QStringLiteral("serial%1").arg(k)), QStringLiteral("IMU-24-%1").arg(201 + k, 4, 10, QLatin1Char('0')));
    bool finished = false, holding = false;
    int soaks = 0;
    QObject::connect(&v, &imualign::ui::OperatorView::runFinished, [&](const imualign::ui::RunOutcome &r) {
        finished = true;
        if (!holding)
            std::fprintf(stderr, "the thermal run ended: %s%s\n", qPrintable(r.error), r.report.message.c_str());
    });
    auto *controller = v.findChild<imualign::ui::RunController *>(QStringLiteral("runController"));
    QObject::connect(controller, &imualign::ui::RunController::engineEvent, [&](const imualign::EngineEvent &e) {
        if (e.kind != imualign::EngineEvent::Kind::Soak)
            return;
        ++soaks;
        holding = holding || (e.chamber_in_band && std::count(e.unit_stable.begin(), e.unit_stable.end(), false) > 0 && soaks > 20);
    });
    QKeyEvent enter(QEvent::KeyPress, Qt::Key_Return, Qt::NoModifier);  // Enter on the focused START
    QCoreApplication::sendEvent(v.findChild<QPushButton *>(QStringLiteral("start")), &enter);
    const bool ok = waitFor([&] { return finished || holding; }, 180000);
    if (ok && !finished) {
        waitFor([] { return false; }, 300);  // painted
        v.grab().save(out.filePath(QStringLiteral("operator-soak.png")));
    } else {
        std::fprintf(stderr, "the thermal run showed no soak with a unit holding the step (%d soak events)\n", soaks);
    }
    v.findChild<QPushButton *>(QStringLiteral("abort"))->click();
    waitFor([&] { return finished; }, 60000);
    return ok && holding;
}

bool modelsShot(const QDir &out)
{
    imualign::test::ThermalRunOptions o;
    o.unit_tau_s = {25, 30, 40, 75};
    o.set_points = {{25, false, std::nullopt}, {55, true, std::nullopt}, {85, false, std::nullopt}, {-10, false, std::nullopt}, {-40, false, std::nullopt}};
    o.model_order = 2;
    const imualign::test::ThermalRun run = imualign::test::runThermal(IMUALIGN_SOURCE_DIR "/resources/profiles", o);
    if (run.report.status != imualign::RunStatus::Passed) {
        std::fprintf(stderr, "the virtual-rig thermal run did not pass: %s\n", run.report.message.c_str());
        return false;
    }
    imualign::ui::ThermalPage page;
    page.showRun(run.report);
    page.resize(1100, 900);
    page.show();
    waitFor([] { return false; }, 200);
    return page.grab().save(out.filePath(QStringLiteral("engineering-thermal.png")));
}

}  // namespace

int main(int argc, char **argv)
{
    imualign::test::renderOffscreenByDefault();
    QApplication app(argc, argv);
    const std::optional<QDir> out = imualign::test::renderOutputDir(argc, argv, "render_thermal_screenshots");
    if (!out)
        return 2;
    const bool models = modelsShot(*out);
    const bool soak = soakShot(*out);
    return models && soak ? 0 : 1;
}
