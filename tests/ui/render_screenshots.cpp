// Renders the operator view (offscreen QWidget::grab) through two batches,
// as an operator runs them, into PNGs:
//   render_operator_screenshots OUT_DIR
// operator-ready (batch 1 scanned, START focused), operator-prompt (a mount
// prompt; in simulation its Continue is greyed), operator-running (hands
// off, time left), operator-result (one unit simulated out of spec with
// --imu-misalign: the reject instruction), operator-reasons (that unit's
// reasons, one click away), operator-next-batch (batch 2 scanned over the
// result: the old tiles greyed), operator-unloaded (after "Unload - scan next
// batch"), and operator-estop: a run that ends early (one unit stops
// streaming, then the simulated e-stop), each unit with its own reason; and
// operator-two-axis: the simulated two-axis station during the skew-axis
// verification, the table's pose beside the band instead of a mount prompt.
// Used by scripts/screenshots for docs/screenshots/.
//   render_operator_screenshots OUT_DIR LOCALE
// renders the window in that language (the build's .qm, as imualign-gui
// --lang LOCALE loads it) and writes four of them, named
// operator-{ready,prompt,result,estop}-LOCALE.png.
#include "imualign/ui/operator_view.h"
#include "imualign/ui/result_tile.h"
#include "imualign/ui/translations.h"

#include "render_support.h"

#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QTemporaryDir>

#include <cstdio>

using imualign::test::waitFor;

namespace {

// As a barcode scanner types: key events into the focused field, then Enter.
void scan(QLineEdit *e, const QString &serial)
{
    e->setFocus();
    QCoreApplication::processEvents();
    for (QChar c : serial) {
        QKeyEvent press(QEvent::KeyPress, 0, Qt::NoModifier, QString(c));
        QCoreApplication::sendEvent(e, &press);
    }
    QKeyEvent enter(QEvent::KeyPress, Qt::Key_Return, Qt::NoModifier);
    QCoreApplication::sendEvent(e, &enter);
    QCoreApplication::processEvents();
}

// "-de" when rendering a translation: the file names' suffix, and only the shots the docs show per language.
QString g_locale_suffix;

// Saves the view; says so when the view outgrew the size it was given (a layout jump).
void save(imualign::ui::OperatorView &v, const QDir &out, const char *name)
{
    QString file = QString::fromLatin1(name);
    if (!g_locale_suffix.isEmpty()) {
        static const QStringList per_language{"operator-ready.png", "operator-prompt.png", "operator-result.png", "operator-estop.png"};
        if (!per_language.contains(file))
            return;
        file.replace(QStringLiteral(".png"), g_locale_suffix + QStringLiteral(".png"));
    }
    const QPixmap shot = v.grab();
    if (shot.size() != QSize(1440, 900))
        std::fprintf(stderr, "%s: the view is %dx%d, not 1440x900\n", name, shot.width(), shot.height());
    shot.save(out.filePath(file));
}

QLineEdit *field(imualign::ui::OperatorView &v, int k) { return v.findChild<QLineEdit *>(QStringLiteral("serial%1").arg(k)); }

bool runToEnd(imualign::ui::OperatorView &v, const char *what)
{
    bool finished = false;
    auto c = QObject::connect(&v, &imualign::ui::OperatorView::runFinished, [&] { finished = true; });
    QKeyEvent enter(QEvent::KeyPress, Qt::Key_Return, Qt::NoModifier);  // Enter on the focused START
    QCoreApplication::sendEvent(v.findChild<QPushButton *>(QStringLiteral("start")), &enter);
    const bool ok = waitFor([&] { return finished; }, 240000);
    QObject::disconnect(c);
    if (!ok)
        std::fprintf(stderr, "the %s run did not finish\n", what);
    waitFor([] { return false; }, 200);  // the result laid out and painted
    return ok;
}

// The simulated two-axis station (run simulated, as an engineer may): the
// band during the skew-axis verification, the table's pose beside it.
bool twoAxisShot(const imualign::ui::OperatorViewOptions &base, const QDir &out)
{
    imualign::ui::OperatorViewOptions o = base;
    o.station_path = QStringLiteral(IMUALIGN_SOURCE_DIR "/resources/stations/sim-2axis.json");
    o.profile = QStringLiteral(IMUALIGN_SOURCE_DIR "/tests/cli/data/two-axis-short.json");
    o.sim_args = {QStringLiteral("--imu-rate-hz=820"), QStringLiteral("--watchdog-ms=5000")};
    imualign::ui::OperatorView v(o);
    v.setEngineer(true);
    v.findChild<QCheckBox *>(QStringLiteral("simulate"))->setChecked(true);
    v.resize(1440, 900);
    v.show();
    for (int k = 0; k < 4; ++k)
        scan(field(v, k), QStringLiteral("IMU-24-%1").arg(131 + k, 4, 10, QLatin1Char('0')));
    bool finished = false;
    QObject::connect(&v, &imualign::ui::OperatorView::runFinished, [&] { finished = true; });
    QKeyEvent enter(QEvent::KeyPress, Qt::Key_Return, Qt::NoModifier);
    QCoreApplication::sendEvent(v.findChild<QPushButton *>(QStringLiteral("start")), &enter);
    auto *words = v.findChild<QLabel *>(QStringLiteral("poseText"));
    auto *instruction = v.findChild<QLabel *>(QStringLiteral("instruction"));
    const bool skew = waitFor([&] {
        return finished || (words->isVisible() && words->text().contains(QStringLiteral("315")) &&
                            instruction->text().contains(QStringLiteral("turning")));
    }, 180000);
    if (!skew || finished) {
        std::fprintf(stderr, "the two-axis run showed no skew-axis pose\n");
        return false;
    }
    waitFor([] { return false; }, 300);  // the live plots drawn
    save(v, out, "operator-two-axis.png");
    if (!waitFor([&] { return finished; }, 180000)) {
        std::fprintf(stderr, "the two-axis run did not finish\n");
        return false;
    }
    return true;
}

}  // namespace

int main(int argc, char **argv)
{
    imualign::test::renderOffscreenByDefault();
    QApplication app(argc, argv);
    const std::optional<QDir> out_dir = imualign::test::renderOutputDir(argc, argv, "render_operator_screenshots");
    if (!out_dir)
        return 2;
    const QDir &out = *out_dir;
    if (argc > 2) {
        const QLocale locale(QString::fromLocal8Bit(argv[2]));
        if (imualign::ui::installTranslations(app, locale).isEmpty()) {
            std::fprintf(stderr, "render_operator_screenshots: no translation for %s in %s\n", argv[2],
                         qPrintable(imualign::ui::translationDirectories().join(QStringLiteral(", "))));
            return 2;
        }
        g_locale_suffix = QLatin1Char('-') + QString::fromLocal8Bit(argv[2]);
    }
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
        scan(field(v, k), serials[k]);
    save(v, out, "operator-ready.png");

    bool finished = false;
    QObject::connect(&v, &imualign::ui::OperatorView::runFinished, [&] { finished = true; });
    // The second mount prompt, as it goes up (the simulated operator answers it at once).
    int prompts = 0;
    QObject::connect(&v, &imualign::ui::OperatorView::promptShown, [&] {
        if (++prompts != 2)
            return;
        QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
        save(v, out, "operator-prompt.png");
    });
    auto *steps = v.findChild<QListWidget *>(QStringLiteral("steps"));
    const auto doneSteps = [&] {
        int n = 0;
        for (int i = 0; i < steps->count(); ++i)
            n += steps->item(i)->data(Qt::UserRole).toInt() == 2;
        return n;
    };
    QKeyEvent enter(QEvent::KeyPress, Qt::Key_Return, Qt::NoModifier);
    QCoreApplication::sendEvent(v.findChild<QPushButton *>(QStringLiteral("start")), &enter);
    waitFor([&] { return finished || doneSteps() >= 7; }, 120000);
    save(v, out, "operator-running.png");
    if (!waitFor([&] { return finished; }, 240000)) {
        std::fprintf(stderr, "the run did not finish\n");
        return 1;
    }
    waitFor([] { return false; }, 200);
    save(v, out, "operator-result.png");

    // The failed unit's reasons, one click away.
    for (imualign::ui::ResultTile *t : v.findChildren<imualign::ui::ResultTile *>())
        if (auto *more = t->findChild<QPushButton *>(QStringLiteral("tileMore"))) {
            more->click();
            QMessageBox *box = nullptr;
            waitFor([&] { return (box = t->findChild<QMessageBox *>(QStringLiteral("tileReasons"))) && box->isVisible(); }, 5000);
            if (box) {
                if (g_locale_suffix.isEmpty())
                    box->grab().save(out.filePath(QStringLiteral("operator-reasons.png")));
                box->close();
            }
            break;
        }

    // Batch 2 scanned over batch 1's result: slot 1 has the focus, the scan replaces it.
    for (QChar c : QStringLiteral("IMU-24-0121")) {
        QKeyEvent press(QEvent::KeyPress, 0, Qt::NoModifier, QString(c));
        QCoreApplication::sendEvent(field(v, 0), &press);
    }
    QCoreApplication::processEvents();
    save(v, out, "operator-next-batch.png");

    // A run that ends early: unit 1 stops streaming, then the simulated e-stop (8 s after the first motion).
    imualign::ui::OperatorViewOptions o2 = o;
    o2.sim_args = {QStringLiteral("--imu-rate-hz=820"), QStringLiteral("--imu-stop=0:1"), QStringLiteral("--estop-after-s=8")};
    imualign::ui::OperatorView v2(o2);
    v2.resize(1440, 900);
    v2.show();
    for (int k = 0; k < 4; ++k)
        scan(field(v2, k), QStringLiteral("IMU-24-%1").arg(121 + k, 4, 10, QLatin1Char('0')));
    if (!runToEnd(v2, "e-stop"))
        return 1;
    save(v2, out, "operator-estop.png");
    v2.findChild<QPushButton *>(QStringLiteral("nextBatch"))->click();
    QCoreApplication::processEvents();
    save(v2, out, "operator-unloaded.png");
    if (g_locale_suffix.isEmpty() && !twoAxisShot(o, out))
        return 1;
    std::printf("wrote %s/operator-{ready,prompt,running,result,reasons,next-batch,estop,unloaded,two-axis}.png\n", qPrintable(out.path()));
    return 0;
}
