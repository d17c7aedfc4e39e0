// Renders the history view (offscreen QWidget::grab, 1280x800) over a
// temporary database of a few weeks of simulated runs (history_fixture.h:
// the engine in simulated time), with a run that has a unit out of spec
// selected on that unit:
//   render_history_screenshot OUT_DIR      -> OUT_DIR/history.png
// Used by scripts/screenshots for docs/screenshots/.
#include "history_fixture.h"

#include "imualign/ui/history_view.h"

#include "render_support.h"

#include <QApplication>
#include <QDeadlineTimer>
#include <QTemporaryDir>
#include <QTimeZone>

#include <cstdio>
#include <functional>

using imualign::test::RunSpec;

using imualign::test::waitFor;

int main(int argc, char **argv)
{
    imualign::test::renderOffscreenByDefault();
    QApplication app(argc, argv);
    const std::optional<QDir> out_dir = imualign::test::renderOutputDir(argc, argv, "render_history_screenshot");
    if (!out_dir)
        return 2;
    const QDir &out = *out_dir;
    QTemporaryDir tmp;
    const QString db = tmp.filePath(QStringLiteral("results.sqlite"));

    // A week of two stations, oldest first; the newest run (started a few
    // minutes ago, so its end time reads right) has a unit out of spec.
    struct Plan {
        int days_ago, hour;
        const char *station;
        const char *op;
        int first_serial, units, misalign, abort_at;
    };
    const Plan plans[] = {
        {7, 8, "line1-st01", "a.lindqvist", 101, 4, -1, -1}, {7, 13, "line1-st02", "m.okafor", 105, 4, -1, -1},
        {6, 9, "line1-st01", "a.lindqvist", 109, 4, 3, -1},  {6, 15, "line1-st02", "m.okafor", 113, 2, -1, 2},
        {5, 8, "line1-st01", "j.ferreira", 115, 4, -1, -1},   {5, 11, "line1-st02", "m.okafor", 119, 3, -1, -1},
        {4, 9, "line1-st01", "a.lindqvist", 122, 4, -1, -1}, {4, 14, "line1-st02", "j.ferreira", 126, 4, -1, -1},
        {3, 8, "line1-st01", "j.ferreira", 130, 4, -1, -1},   {3, 10, "line1-st02", "m.okafor", 134, 4, -1, -1},
        {3, 15, "line1-st01", "j.ferreira", 138, 4, -1, -1},  {2, 9, "line1-st02", "m.okafor", 142, 4, 0, -1},
        {2, 13, "line1-st01", "a.lindqvist", 146, 3, -1, -1}, {1, 8, "line1-st02", "j.ferreira", 149, 4, -1, -1},
        {1, 11, "line1-st01", "a.lindqvist", 153, 4, -1, -1}, {0, -1, "line1-st01", "a.lindqvist", 157, 4, 1, -1},
    };
    const QDateTime now = QDateTime::currentDateTimeUtc();
    QString selected;
    std::uint64_t seed = 40;
    int index = 0;
    for (const Plan &p : plans) {
        RunSpec s;
        // A station's history: its runs recorded as real hardware records them
        // (no seed), but for one try-out with Simulate, which History marks.
        s.simulated = index++ == 8;
        s.station = QString::fromLatin1(p.station);
        s.fixture = s.station.endsWith(QLatin1Char('1')) ? QStringLiteral("fx-4a") : QStringLiteral("fx-4b");
        s.operator_name = QString::fromLatin1(p.op);
        s.started_utc = p.hour < 0 ? now.addSecs(-4 * 60) : QDateTime(now.date().addDays(-p.days_ago), QTime(p.hour, 12), QTimeZone::utc());
        for (int k = 0; k < p.units; ++k)
            s.serials << QStringLiteral("IMU-24-%1").arg(p.first_serial + k, 4, 10, QLatin1Char('0'));
        s.seed = ++seed;
        s.misalign_slot = p.misalign;
        s.abort_at_window = p.abort_at;
        selected = imualign::test::addRun(db, s);  // the last one stays selected
    }

    imualign::ui::HistoryViewOptions o;
    o.db_path = db;
    imualign::ui::HistoryView v(o);
    v.resize(1440, 900);  // the station's screen (issue 16 was tried at 1440x900)
    v.show();
    if (!waitFor([&] { return !v.loading(); }, 10000) || !v.selectRun(selected) || !v.selectUnit(1)) {
        std::fprintf(stderr, "render_history_screenshot: cannot select the run: %s\n", qPrintable(v.message()));
        return 1;
    }
    QCoreApplication::processEvents();
    const QString png = out.filePath(QStringLiteral("history.png"));
    if (!v.grab().save(png)) {
        std::fprintf(stderr, "render_history_screenshot: cannot write %s\n", qPrintable(png));
        return 1;
    }
    std::printf("wrote %s\n", qPrintable(png));
    return 0;
}
