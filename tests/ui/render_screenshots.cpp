// Renders the operator view (offscreen QWidget::grab) before, during and
// after a simulated run of the short profile into PNGs, and a run ended by
// the simulated e-stop:
//   render_operator_screenshots OUT_DIR
// One unit is simulated out of spec (--imu-misalign) so the result shows
// both verdicts. Used by scripts/screenshots for docs/screenshots/.
#include "imualign/ui/operator_view.h"

#include "render_support.h"

#include <QApplication>
#include <QDeadlineTimer>
#include <QDir>
#include <QFrame>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QTemporaryDir>

#include <cstdio>
#include <functional>

using imualign::test::waitFor;

int main(int argc, char **argv)
{
    imualign::test::renderOffscreenByDefault();
    QApplication app(argc, argv);
    const std::optional<QDir> out_dir = imualign::test::renderOutputDir(argc, argv, "render_operator_screenshots");
    if (!out_dir)
        return 2;
    const QDir &out = *out_dir;
    QTemporaryDir tmp;
    imualign::ui::OperatorViewOptions o;
    o.profile = QStringLiteral("short");
    o.db_path = tmp.filePath(QStringLiteral("results.sqlite"));
    o.operator_name = QStringLiteral("demo");
    o.sim_executable = QStringLiteral(IMUALIGN_SIM);
    o.sim_args = {QStringLiteral("--imu-rate-hz=820"), QStringLiteral("--imu-misalign=2:4")};
    o.sim_seed = 7;
    o.software_version = QStringLiteral(IMUALIGN_VERSION);
    o.source_revision = QStringLiteral(IMUALIGN_SOURCE_REVISION);
    imualign::ui::OperatorView v(o);
    v.resize(1440, 900);
    v.show();
    const QStringList serials{"IMU-24-0117", "IMU-24-0118", "IMU-24-0119", "IMU-24-0120"};
    for (int k = 0; k < 4; ++k)
        v.findChild<QLineEdit *>(QStringLiteral("serial%1").arg(k))->setText(serials[k]);
    QCoreApplication::processEvents();
    v.grab().save(out.filePath(QStringLiteral("operator-ready.png")));

    bool finished = false;
    QObject::connect(&v, &imualign::ui::OperatorView::runFinished, [&] { finished = true; });
    v.findChild<QPushButton *>(QStringLiteral("start"))->click();
    auto *steps = v.findChild<QListWidget *>(QStringLiteral("steps"));
    auto *prompt = v.findChild<QFrame *>(QStringLiteral("promptBanner"));
    // During: a mount prompt after the first axis (the banner is up), else mid-run.
    const auto doneSteps = [&] {
        int n = 0;
        for (int i = 0; i < steps->count(); ++i)
            n += steps->item(i)->data(Qt::UserRole).toInt() == 2;
        return n;
    };
    if (!waitFor([&] { return finished || (doneSteps() >= 5 && prompt->isVisible()); }, 120000))
        waitFor([&] { return finished || doneSteps() >= 7; }, 60000);
    v.grab().save(out.filePath(QStringLiteral("operator-running.png")));
    if (!waitFor([&] { return finished; }, 240000)) {
        std::fprintf(stderr, "the run did not finish\n");
        return 1;
    }
    QCoreApplication::processEvents();
    v.grab().save(out.filePath(QStringLiteral("operator-result.png")));

    // A run the simulated controller's e-stop ends (8 s into the run).
    imualign::ui::OperatorViewOptions o2 = o;
    o2.sim_args = {QStringLiteral("--imu-rate-hz=820"), QStringLiteral("--estop-after-s=8")};
    imualign::ui::OperatorView v2(o2);
    v2.resize(1440, 900);
    v2.show();
    for (int k = 0; k < 4; ++k)
        v2.findChild<QLineEdit *>(QStringLiteral("serial%1").arg(k))->setText(QStringLiteral("IMU-24-%1").arg(121 + k, 4, 10, QLatin1Char('0')));
    bool finished2 = false;
    QObject::connect(&v2, &imualign::ui::OperatorView::runFinished, [&] { finished2 = true; });
    v2.findChild<QPushButton *>(QStringLiteral("start"))->click();
    if (!waitFor([&] { return finished2; }, 120000)) {
        std::fprintf(stderr, "the e-stop run did not finish\n");
        return 1;
    }
    QCoreApplication::processEvents();
    v2.grab().save(out.filePath(QStringLiteral("operator-estop.png")));
    std::printf("wrote %s/operator-{ready,running,result,estop}.png\n", qPrintable(out.path()));
    return 0;
}
