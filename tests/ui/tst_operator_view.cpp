// The operator view through its widgets, offscreen: serials typed as a barcode
// scanner does (text + Enter), Start clicked, the run on the worker thread
// against imualign-sim over real transports, the PASS tiles and the database
// record; an abort mid-run; serials refused inline. Waits are QTRY_* with
// deadlines on the GUI's own event loop (which must never block). Also: the
// live plots get every unit's and the table's data and repaint at most 25
// times a second; each mount prompt shows the picture of its axis; the
// devices panel shows the station's replication backlog (a real outbox).
#include "db_test_support.h"

#include "imualign/db/central_config.h"
#include "imualign/db/outbox.h"
#include "imualign/db/sqlite_store.h"
#include "imualign/devices/modbus_link.h"
#include "imualign/devices/sim_registers.h"
#include "imualign/station/sim_child.h"
#include "imualign/ui/live_plot.h"
#include "imualign/ui/main_window.h"
#include "imualign/ui/operator_text.h"
#include "imualign/ui/operator_view.h"
#include "imualign/ui/orientation_drawing.h"
#include "imualign/ui/result_tile.h"

#include <QCheckBox>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QListWidget>
#include <QPushButton>
#include <QRegularExpression>
#include <QSqlError>
#include <QScopeGuard>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QtTest>

using imualign::ui::OperatorView;
using imualign::ui::OperatorViewOptions;
using imualign::ui::RunOutcome;

namespace {

// A third of the simulated IMUs' 2460 Hz, as tst_cli_run: a starved reader on
// a loaded 2-core machine would drop frames and rightly fail the unit.
const QString kSimRate = QStringLiteral("--imu-rate-hz=820");

// The run's status; *units: its passing units that have a result row.
QString runStatusInDb(const QString &db, const QString &uuid, int *units = nullptr)
{
    const QString name = QStringLiteral("check-%1").arg(uuid);
    QString status;
    {
        QSqlDatabase d = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
        d.setDatabaseName(db);
        if (d.open()) {
            QSqlQuery q(d);
            q.prepare(QStringLiteral("SELECT status FROM runs WHERE uuid = ?"));
            q.addBindValue(uuid);
            if (q.exec() && q.next())
                status = q.value(0).toString();
            if (units) {
                QSqlQuery u(d);
                u.prepare(QStringLiteral("SELECT COUNT(*) FROM run_units ru JOIN runs ON runs.id = ru.run_id "
                                         "JOIN results r ON r.run_id = ru.run_id AND r.slot = ru.slot "
                                         "WHERE runs.uuid = ? AND ru.verdict = 'pass'"));
                u.addBindValue(uuid);
                *units = u.exec() && u.next() ? u.value(0).toInt() : -1;
            }
        }
    }
    QSqlDatabase::removeDatabase(name);
    return status;
}

void scan(OperatorView &v, int slot, const QString &serial)
{
    auto *e = v.findChild<QLineEdit *>(QStringLiteral("serial%1").arg(slot));
    QVERIFY(e);
    e->setFocus();
    QTest::keyClicks(e, serial);
    QTest::keyClick(e, Qt::Key_Return);
}

// The mount picture the test expects for a prompt's text ("... with +X along ..."):
// read from the words here, independently of the view, which maps the event's axis.
QString expectedPicture(const QString &prompt)
{
    const QRegularExpressionMatch m = QRegularExpression(QStringLiteral("with ([+-])([XYZ]) along")).match(prompt);
    if (!m.hasMatch())
        return {};
    return QStringLiteral(":/imualign/orientation/%1-%2.png").arg(m.captured(1) == QLatin1String("+") ? "plus" : "minus", m.captured(2).toLower());
}

int stepsInState(OperatorView &v, int state)
{
    auto *steps = v.findChild<QListWidget *>(QStringLiteral("steps"));
    int n = 0;
    for (int i = 0; i < steps->count(); ++i)
        n += steps->item(i)->data(Qt::UserRole).toInt() == state;
    return n;
}

}  // namespace

class TstOperatorView : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;

    OperatorViewOptions options(const QString &db_name) const
    {
        OperatorViewOptions o;
        o.profile = QStringLiteral("short");
        o.db_path = tmp_.filePath(db_name);
        o.operator_name = QStringLiteral("tester");
        o.sim_executable = QStringLiteral(IMUALIGN_SIM);
        o.sim_args = {kSimRate};
        o.sim_seed = 42;
        o.software_version = QStringLiteral("test");
        o.source_revision = QStringLiteral("test");
        return o;
    }

    // An imualign-sim with one unit, started by the test; why not, empty when started.
    static QString startOneUnit(imualign::station::SimChild &sim)
    {
        imualign::station::SimChildOptions so;
        so.units = 1;
        so.extra_args = {kSimRate};
        so.executable = QStringLiteral(IMUALIGN_SIM);
        return sim.start(so);
    }

    // A station file for one unit on an imualign-sim started by the test (real devices, no simulated operator).
    QString writeStation(const imualign::station::SimChild &sim, const QString &name) const
    {
        QJsonObject tcp{{"host", "127.0.0.1"}, {"port", sim.modbusPort()}, {"unit_id", 1}};
        QJsonObject table{{"transport", "tcp"}, {"tcp", tcp}, {"register_map", QStringLiteral(IMUALIGN_MAPS "/imualign-sim.json")},
                          {"response_timeout_ms", 200}, {"byte_timeout_ms", 50}, {"retries", 2}, {"retry_backoff_ms", 20},
                          {"heartbeat_period_ms", 100}, {"disable_on_stop", true}};
        QJsonObject station{{"version", 1}, {"name", "bench station"}, {"id", "bench-01"}, {"table", table},
                            {"limits", QJsonObject{{"max_rate_dps", 300}, {"max_accel_dps2", 200}, {"imu_range_dps", 450}}},
                            {"fixture", QJsonObject{{"id", "fx-1"}, {"slots", QJsonArray{QJsonObject{{"port", sim.imuPorts()[0]}, {"decoder", "binary"}}}}}}};
        const QString station_path = tmp_.filePath(name);
        QFile f(station_path);
        if (!f.open(QIODevice::WriteOnly))
            return {};
        f.write(QJsonDocument(station).toJson());
        f.close();
        return station_path;
    }

private slots:
    void initTestCase()
    {
        QVERIFY(tmp_.isValid());
        QStandardPaths::setTestModeEnabled(true);  // QSettings away from the user's own
        QCoreApplication::setOrganizationName(QStringLiteral("imualign-test"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_operator_view"));
        QSettings().clear();
    }

    void mainWindow_geometry_persistsAcrossSessions()
    {
        {
            imualign::ui::MainWindow w(options(QStringLiteral("geometry.sqlite")));
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            w.resize(1111, 777);
            QTRY_COMPARE(w.size(), QSize(1111, 777));
            QVERIFY(w.close());
        }
        imualign::ui::MainWindow again(options(QStringLiteral("geometry.sqlite")));
        QCOMPARE(again.size(), QSize(1111, 777));
        QSettings().clear();
    }

    void serials_duplicateAndPatternMismatch_refusedInline()
    {
        OperatorView v(options(QStringLiteral("refuse.sqlite")));
        v.resize(1280, 800);
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        auto *s1 = v.findChild<QLineEdit *>(QStringLiteral("serial1"));
        auto *s2 = v.findChild<QLineEdit *>(QStringLiteral("serial2"));
        auto *e1 = v.findChild<QLabel *>(QStringLiteral("serialError1"));
        auto *e2 = v.findChild<QLabel *>(QStringLiteral("serialError2"));
        QVERIFY(v.findChild<QCheckBox *>(QStringLiteral("simulate"))->isChecked());  // the built-in station is simulated

        scan(v, 0, QStringLiteral("A1"));
        QTRY_VERIFY(s1->hasFocus());  // Enter moved on to the next slot
        scan(v, 1, QStringLiteral("A1"));
        QVERIFY(e1->isVisible());
        QVERIFY2(e1->text().contains(QStringLiteral("already in slot 1")), qPrintable(e1->text()));
        QVERIFY(s1->hasFocus());  // refused: the operator scans again here
        QCOMPARE(s1->property("refused").toBool(), true);

        s1->clear();
        QTest::keyClicks(s1, QStringLiteral("A2"));
        QVERIFY(!e1->isVisible());  // editing clears the refusal
        QTest::keyClick(s1, Qt::Key_Return);
        QVERIFY(!e1->isVisible());
        QTRY_VERIFY(s2->hasFocus());

        // The same unit in another case is the same unit.
        scan(v, 2, QStringLiteral("a2"));
        QVERIFY(e2->isVisible());
        QVERIFY2(e2->text().contains(QStringLiteral("already in slot 2")), qPrintable(e2->text()));
        // A click into a field that holds a serial, then a scan: the scan replaces it.
        QTest::mouseClick(s1, Qt::LeftButton, {}, QPoint(s1->width() - 8, s1->height() / 2));
        QTRY_VERIFY(s1->hasFocus());
        QTRY_COMPARE(s1->selectedText(), QStringLiteral("A2"));
        QTest::keyClicks(s1, QStringLiteral("A3"));
        QCOMPARE(s1->text(), QStringLiteral("A3"));

        s2->setFocus();
        QTRY_COMPARE(s2->selectedText(), QStringLiteral("a2"));
        QTest::keyClicks(s2, QStringLiteral("bad serial!"));
        QTest::keyClick(s2, Qt::Key_Return);
        QVERIFY(e2->isVisible());
        // Worded for the operator (ui/input_text.h): what to do, no regular expression.
        QVERIFY2(e2->text().contains(QStringLiteral("not a serial number of the units this station calibrates")), qPrintable(e2->text()));
        QVERIFY2(!e2->text().contains(QRegularExpression(QStringLiteral("[\\[\\]\\\\^$*+{}|]"))) && !e2->text().contains(QStringLiteral("pattern")),
                 qPrintable(e2->text()));

        // A 64-character serial shows whole below its field (head and tail), not only its tail.
        auto *s3 = v.findChild<QLineEdit *>(QStringLiteral("serial3"));
        const QString long_serial = QStringLiteral("HEAD") + QString(56, QLatin1Char('7')) + QStringLiteral("TAIL");
        s3->setFocus();
        QTest::keyClicks(s3, long_serial);
        auto *whole = v.findChild<QLabel *>(QStringLiteral("serialWhole3"));
        QVERIFY(whole->isVisible());
        QCOMPARE(whole->property("serial").toString(), long_serial);
        QCOMPARE(whole->text().remove(QChar(0x200B)), long_serial);

        // Start refuses too while a serial is refused: nothing runs.
        QTest::mouseClick(v.findChild<QPushButton *>(QStringLiteral("start")), Qt::LeftButton);
        QVERIFY(!v.running());
        QVERIFY(!QFile::exists(tmp_.filePath(QStringLiteral("refuse.sqlite"))));
    }

    void simulatedRun_throughWidgets_passTilesAndDatabase()
    {
        OperatorView v(options(QStringLiteral("run.sqlite")));
        v.resize(1280, 800);
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        QSignalSpy finished(&v, &OperatorView::runFinished);
        QSignalSpy prompts(&v, &OperatorView::promptShown);
        // Each prompt, at the moment it is shown: the banner's picture is its axis's.
        QStringList picture_problems;
        int pictures_checked = 0;
        auto *picture = v.findChild<QLabel *>(QStringLiteral("promptPicture"));
        QVERIFY(picture);
        connect(&v, &OperatorView::promptShown, this, [&](const QString &text) {
            const QString want = expectedPicture(text);
            const QString shown = picture->property("picture").toString();
            if (want.isEmpty() || shown != want || !picture->isVisible() || picture->pixmap().isNull() ||
                picture->pixmap().toImage() != QPixmap(want).toImage())
                picture_problems << QStringLiteral("'%1': shown '%2', want '%3'").arg(text, shown, want);
            ++pictures_checked;
        });
        const QStringList serials{"A1", "A2", "A3", "A4"};
        for (int k = 0; k < serials.size(); ++k)
            scan(v, k, serials[k]);
        QTRY_VERIFY(v.findChild<QPushButton *>(QStringLiteral("start"))->hasFocus());  // after the last slot
        auto *live = v.findChild<imualign::ui::LivePlotPanel *>(QStringLiteral("livePlots"));
        QVERIFY(live);
        QElapsedTimer run_clock;
        run_clock.start();
        QTest::mouseClick(v.findChild<QPushButton *>(QStringLiteral("start")), Qt::LeftButton);
        QVERIFY(v.running());
        QVERIFY(!v.findChild<QLineEdit *>(QStringLiteral("serial0"))->isEnabled());
        QVERIFY(live->isVisible());

        // Live plots during the run: every unit's rates and the table's (it
        // is polled while settling and averaging) reach the snapshot.
        const auto fed = [&] {
            const imualign::devices::LiveSnapshot &snap = live->lastSnapshot();
            if (snap.units.size() != 4 || snap.table.buckets.empty())
                return false;
            for (const auto &u : snap.units)
                if (u.buckets.empty())
                    return false;
            return true;
        };
        QTRY_VERIFY_WITH_TIMEOUT(fed() || finished.count() > 0, 120000);
        QVERIFY2(fed(), "the live plots got no data for some unit or the table during the run");
        QCOMPARE(live->plots().size(), std::size_t(4));
        QTRY_VERIFY_WITH_TIMEOUT(live->plots()[3]->paintCount() > 0, 10000);  // shown and painted
        // A click shows that unit alone, another the grid again.
        QTest::mouseClick(live->plots()[1], Qt::LeftButton);
        QVERIFY(live->plots()[0]->isHidden() && !live->plots()[1]->isHidden() && live->plots()[3]->isHidden());
        QTest::mouseClick(live->plots()[1], Qt::LeftButton);
        for (imualign::ui::LivePlot *p : live->plots())
            QVERIFY(!p->isHidden());

        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 240000);
        const double run_s = double(run_clock.elapsed()) / 1000.0;
        // At most 25 refreshes a second (a 40 ms timer), however fast samples come.
        QVERIFY2(live->redrawCount() > 0 && live->redrawCount() <= 25 * run_s + 1,
                 qPrintable(QStringLiteral("%1 redraws in %2 s").arg(live->redrawCount()).arg(run_s)));
        for (imualign::ui::LivePlot *p : live->plots())
            QVERIFY2(p->paintCount() <= 25 * run_s + 5, qPrintable(QStringLiteral("plot %1: %2 paints in %3 s").arg(p->slot()).arg(p->paintCount()).arg(run_s)));
        QVERIFY(live->lastSnapshot().samples_total > 4 * 820 * 10);  // the trace saw the streams
        const RunOutcome o = finished.takeFirst().at(0).value<RunOutcome>();
        QVERIFY2(o.opened, qPrintable(o.error));
        QString why = QString::fromStdString(o.report.message);
        for (const imualign::UnitAnalysis &u : o.report.units)
            if (!u.pass)
                why += QStringLiteral("; slot %1: %2").arg(u.slot).arg(QString::fromStdString(u.reasonText()));
        QVERIFY2(o.report.status == imualign::RunStatus::Passed, qPrintable(why));
        QVERIFY(o.report.table_stopped);
        // A mount prompt per fixture axis, shown although the simulated operator answered them.
        QVERIFY(prompts.count() >= 3);
        QVERIFY2(prompts.first().at(0).toString().startsWith(QStringLiteral("Mount the fixture")), qPrintable(prompts.first().at(0).toString()));
        QCOMPARE(pictures_checked, prompts.count());
        QVERIFY2(picture_problems.isEmpty(), qPrintable(picture_problems.join(QStringLiteral("; "))));

        QList<QFrame *> tiles;
        for (QFrame *f : v.findChildren<QFrame *>())
            if (f->property("verdict").isValid())
                tiles << f;
        QCOMPARE(tiles.size(), 4);
        for (QFrame *t : tiles) {
            QCOMPARE(t->property("verdict").toString(), QStringLiteral("pass"));
            QVERIFY(t->isVisible());
        }
        auto *steps = v.findChild<QListWidget *>(QStringLiteral("steps"));
        QCOMPARE(stepsInState(v, 2), steps->count());  // every step done
        QVERIFY(!v.findChild<QFrame *>(QStringLiteral("faultBanner"))->isVisible());
        QVERIFY(v.findChild<QLineEdit *>(QStringLiteral("serial0"))->isEnabled());

        int units = 0;
        QCOMPARE(runStatusInDb(tmp_.filePath(QStringLiteral("run.sqlite")), QString::fromStdString(o.report.run_id), &units),
                 QStringLiteral("passed"));
        QCOMPARE(units, 4);
        QVERIFY(QFile::exists(QDir(o.recordings_dir).filePath(QStringLiteral("run.json"))));
    }

    // A simulated two-axis run (the built-in sim-2axis station, run simulated
    // as an engineer may) through the widgets: no mount prompt at all; each
    // window's pose beside the band while positioning and turning, its picture
    // drawn from the engine's pose (EngineEvent::pose, not its words) and its
    // words naming the turning axis, the direction and the held axis' angle;
    // the band itself hands off, "positioning" while the table moves.
    void twoAxisRun_showsThePosePicture_neverAMountPrompt()
    {
        OperatorViewOptions o = options(QStringLiteral("two-axis.sqlite"));
        o.station_path = QStringLiteral(IMUALIGN_SOURCE_DIR "/resources/stations/sim-2axis.json");
        o.profile = QStringLiteral(IMUALIGN_SOURCE_DIR "/tests/ui/data/two-axis-gui.json");
        o.sim_args << QStringLiteral("--watchdog-ms=5000");  // as tst_cli_run_two_axis: a starved simulator on a loaded machine
        OperatorView v(o);
        v.setEngineer(true);
        auto *simulate = v.findChild<QCheckBox *>(QStringLiteral("simulate"));
        simulate->setChecked(true);
        v.resize(1280, 800);
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        QSignalSpy finished(&v, &OperatorView::runFinished);
        QSignalSpy prompts(&v, &OperatorView::promptShown);
        auto *controller = v.findChild<imualign::ui::RunController *>(QStringLiteral("runController"));
        auto *picture = v.findChild<QLabel *>(QStringLiteral("posePicture"));
        auto *words = v.findChild<QLabel *>(QStringLiteral("poseText"));
        auto *instruction = v.findChild<QLabel *>(QStringLiteral("instruction"));
        QVERIFY(controller && picture && words && instruction);
        QVERIFY(!picture->isVisible());
        // After the view's own slot (connected first): what the band shows for each event.
        QStringList problems, texts;
        int progress = 0, orient = 0;
        connect(controller, &imualign::ui::RunController::engineEvent, this, [&](const imualign::EngineEvent &e) {
            if (v.findChild<QFrame *>(QStringLiteral("promptBanner"))->isVisible())
                problems << QStringLiteral("a prompt banner is up");
            if (e.kind == imualign::EngineEvent::Kind::State && e.state == imualign::RunState::Orient) {
                ++orient;
                if (!instruction->text().startsWith(QStringLiteral("Hands off – table positioning the fixture")))
                    problems << QStringLiteral("orient: band says '%1'").arg(instruction->text());
            }
            if (e.kind != imualign::EngineEvent::Kind::Progress)
                return;
            ++progress;
            if (!e.pose) {
                problems << QStringLiteral("window %1: no pose").arg(e.window);
                return;
            }
            const QImage want = imualign::ui::drawing::posePicture(*e.pose, imualign::ui::OperatorText::poseLabels(*e.pose));
            if (!picture->isVisible() || picture->pixmap().toImage() != QPixmap::fromImage(want).toImage())
                problems << QStringLiteral("window %1: the picture is not its pose's").arg(e.window);
            if (!words->isVisible() || !instruction->text().startsWith(QStringLiteral("Hands off")))
                problems << QStringLiteral("window %1: '%2' / '%3'").arg(e.window).arg(instruction->text(), words->text());
            if (!texts.contains(words->text()))
                texts << words->text();
        });
        scan(v, 0, QStringLiteral("T1"));
        QTest::mouseClick(v.findChild<QPushButton *>(QStringLiteral("start")), Qt::LeftButton);
        QVERIFY(v.running());
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 180000);
        const RunOutcome out = finished.takeFirst().at(0).value<RunOutcome>();
        QVERIFY2(out.opened, qPrintable(out.error));
        QVERIFY2(out.report.status == imualign::RunStatus::Passed, out.report.message.c_str());
        QCOMPARE(prompts.count(), 0);
        QVERIFY2(problems.isEmpty(), qPrintable(problems.join(QStringLiteral("; "))));
        QCOMPARE(progress, 8);  // + - about each of the four directions
        QCOMPARE(orient, 4);    // one positioning move per direction
        // One pose per direction, named as the station turns it.
        QCOMPARE(texts, (QStringList{QStringLiteral("The inner axis turns the fixture about +Z, the outer axis held at 0.0°"),
                                     QStringLiteral("The outer axis turns the fixture about +X, the inner axis held at 0.0°"),
                                     QStringLiteral("The outer axis turns the fixture about +Y, the inner axis held at 270.0°"),
                                     QStringLiteral("The outer axis turns the fixture about [0.707, 0.707, 0.000], the inner axis held at 315.0°")}));
        QVERIFY(!picture->isVisible() && !words->isVisible());  // the run is over: no pose
    }

    // Two batches back to back, as an operator runs them: batch 1 scanned
    // (Enter on START starts), its run ended early (unit 1 stops streaming,
    // then the simulated e-stop) with each unit's own reason on its tile and
    // header and state agreeing; batch 2 scanned over batch 1's result: the
    // scan replaces slot 1's serial, every old tile greys at once, the other
    // slots empty, so batch 2 runs with its own serials only; then "Unload -
    // scan next batch" clears serials and tiles and focuses slot 1.
    void batchCycle_twoBatches_secondScannedOverFirstResult()
    {
        OperatorViewOptions o = options(QStringLiteral("cycle.sqlite"));
        o.sim_args = {kSimRate, QStringLiteral("--imu-stop=0:1"), QStringLiteral("--estop-after-s=6")};
        OperatorView v(o);
        v.resize(1280, 800);
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        QSignalSpy finished(&v, &OperatorView::runFinished);
        auto *start = v.findChild<QPushButton *>(QStringLiteral("start"));
        auto *next = v.findChild<QPushButton *>(QStringLiteral("nextBatch"));
        auto *band = v.findChild<QLabel *>(QStringLiteral("instruction"));
        auto *s0 = v.findChild<QLineEdit *>(QStringLiteral("serial0"));
        QTRY_VERIFY(s0->hasFocus());  // slot 1 first
        QCOMPARE(band->text(), QStringLiteral("Scan 4 serials, then START"));
        const QStringList first{"IMU0001", "IMU0002", "IMU0003", "IMU0004"};
        for (int k = 0; k < 4; ++k)
            scan(v, k, first[k]);
        QTRY_VERIFY(start->hasFocus());
        QVERIFY(band->text().contains(QStringLiteral("Press START")));
        auto *band_frame = v.findChild<QWidget *>(QStringLiteral("instructionBand"));
        const QRect band_at = band_frame->geometry();
        const QRect units_at = v.findChild<QLineEdit *>(QStringLiteral("serial3"))->geometry();
        QTest::keyClick(start, Qt::Key_Return);
        QVERIFY(v.running());
        QCOMPARE(v.batch(), OperatorView::Batch::Running);
        QTRY_VERIFY_WITH_TIMEOUT(band->text().startsWith(QStringLiteral("Hands off")) || finished.count() > 0, 30000);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
        const RunOutcome o1 = finished.takeFirst().at(0).value<RunOutcome>();
        QVERIFY2(o1.opened, qPrintable(o1.error));

        // Result: one tile per unit, each with its own reason; header and state agree.
        QCOMPARE(v.batch(), OperatorView::Batch::Result);
        QList<imualign::ui::ResultTile *> tiles = v.findChildren<imualign::ui::ResultTile *>();
        QCOMPARE(tiles.size(), 4);
        QStringList firsts;
        for (auto *t : tiles) {
            QVERIFY(t->isVisible());
            QVERIFY(!t->property("stale").toBool());
            QVERIFY2(!t->reasons().join(QLatin1Char(' ')).contains(QStringLiteral("no unit left")), qPrintable(t->reasons().join(QLatin1Char('|'))));
            firsts << t->reasons().value(0);
        }
        // Slot 1 stopped streaming: worded from its UnitProblem code (silent for a time, or silent after a step).
        QVERIFY2(firsts[0].startsWith(QStringLiteral("The unit sent no data")), qPrintable(firsts.join(QLatin1Char('|'))));
        QVERIFY2(firsts[1] != firsts[0], qPrintable(firsts.join(QLatin1Char('|'))));  // its own reason, not the run's
        auto *state = v.findChild<QLabel *>(QStringLiteral("stateLabel"));
        const QString summary = v.findChild<QLabel *>(QStringLiteral("summary"))->text();
        QVERIFY2(summary.startsWith(state->text()), qPrintable(state->text() + QStringLiteral(" / ") + summary));
        QVERIFY2(summary.contains(QStringLiteral("finished ")), qPrintable(summary));
        QVERIFY(!start->isVisible() && next->isVisible());  // nothing to start with the last batch's serials
        QVERIFY2(band->text().contains(QStringLiteral("again")), qPrintable(band->text()));  // not judged: a retest
        // Nothing moved: the band and the fields where they were, the window its size.
        QCoreApplication::sendPostedEvents();  // the pending relayout done (no wait)
        QCoreApplication::processEvents();
        QCOMPARE(band_frame->geometry(), band_at);
        QCOMPARE(v.findChild<QLineEdit *>(QStringLiteral("serial3"))->geometry(), units_at);
        QCOMPARE(v.size(), QSize(1280, 800));
        QTRY_VERIFY(s0->hasFocus());
        QTRY_COMPARE(s0->selectedText(), first[0]);

        // Batch 2, scanned straight over the result.
        QTest::keyClicks(s0, QStringLiteral("IMU0005"));
        QCOMPARE(s0->text(), QStringLiteral("IMU0005"));  // replaced, not "IMU0001IMU0005"
        QCOMPARE(v.batch(), OperatorView::Batch::Load);
        for (auto *t : v.findChildren<imualign::ui::ResultTile *>())
            QVERIFY(t->property("stale").toBool());  // every old tile at once
        for (int k = 1; k < 4; ++k)
            QVERIFY(v.findChild<QLineEdit *>(QStringLiteral("serial%1").arg(k))->text().isEmpty());
        QVERIFY(!v.findChild<QFrame *>(QStringLiteral("faultBanner"))->isVisible());  // the old banner is gone
        QTest::keyClick(s0, Qt::Key_Return);
        const QStringList second{"IMU0005", "IMU0006", "IMU0007", "IMU0008"};
        for (int k = 1; k < 4; ++k)
            scan(v, k, second[k]);
        QTRY_VERIFY(start->hasFocus());
        QTest::keyClick(start, Qt::Key_Return);
        QVERIFY(v.running());
        QVERIFY(v.findChildren<imualign::ui::ResultTile *>().isEmpty());  // batch 1's tiles are gone
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
        const RunOutcome o2 = finished.takeFirst().at(0).value<RunOutcome>();
        QVERIFY2(o2.opened, qPrintable(o2.error));
        QCOMPARE(o2.serials, second);
        {
            QSqlDatabase d = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("cycle"));
            d.setDatabaseName(tmp_.filePath(QStringLiteral("cycle.sqlite")));
            QVERIFY(d.open());
            QSqlQuery q(d);
            q.prepare(QStringLiteral("SELECT ru.serial FROM run_units ru JOIN runs ON runs.id = ru.run_id WHERE runs.uuid = ? ORDER BY ru.slot"));
            q.addBindValue(QString::fromStdString(o2.report.run_id));
            QVERIFY(q.exec());
            QStringList stored;
            while (q.next())
                stored << q.value(0).toString();
            QCOMPARE(stored, second);
        }
        QSqlDatabase::removeDatabase(QStringLiteral("cycle"));

        // Unload: serials and tiles cleared, slot 1 focused, the band asks for the next scans.
        QTest::mouseClick(next, Qt::LeftButton);
        QCOMPARE(v.batch(), OperatorView::Batch::Load);
        QVERIFY(v.findChildren<imualign::ui::ResultTile *>().isEmpty());
        for (int k = 0; k < 4; ++k)
            QVERIFY(v.findChild<QLineEdit *>(QStringLiteral("serial%1").arg(k))->text().isEmpty());
        QTRY_VERIFY(s0->hasFocus());
        QCOMPARE(band->text(), QStringLiteral("Scan 4 serials, then START"));
        QVERIFY(start->isVisible() && !next->isVisible());
    }

    void abortMidRun_tableStopped_recordedAborted()
    {
        OperatorView v(options(QStringLiteral("abort.sqlite")));
        v.resize(1280, 800);
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        QSignalSpy finished(&v, &OperatorView::runFinished);
        scan(v, 0, QStringLiteral("B1"));
        scan(v, 1, QStringLiteral("B2"));
        QTest::mouseClick(v.findChild<QPushButton *>(QStringLiteral("start")), Qt::LeftButton);
        // Mid-run: the static capture and two windows done.
        QTRY_VERIFY_WITH_TIMEOUT(stepsInState(v, 2) >= 3 || finished.count() > 0, 120000);
        QCOMPARE(finished.count(), 0);
        auto *abort = v.findChild<QPushButton *>(QStringLiteral("abort"));
        QVERIFY(abort->isEnabled());
        QTest::mouseClick(abort, Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
        const RunOutcome o = finished.takeFirst().at(0).value<RunOutcome>();
        QVERIFY2(o.opened, qPrintable(o.error));
        QVERIFY(o.report.status == imualign::RunStatus::Aborted);
        QVERIFY(o.report.table_stopped);
        QVERIFY(std::find(o.report.failure_codes.begin(), o.report.failure_codes.end(), imualign::FailureCode::OperatorAbort) != o.report.failure_codes.end());
        QVERIFY(v.findChild<QFrame *>(QStringLiteral("faultBanner"))->isVisible());
        QCOMPARE(v.findChild<QLabel *>(QStringLiteral("faultHeadline"))->text(), QStringLiteral("RUN ABORTED"));
        // Header and state say the same, in words: not "FAILED", not "aborted: aborted by the operator".
        auto *state = v.findChild<QLabel *>(QStringLiteral("stateLabel"));
        QCOMPARE(state->text(), QStringLiteral("Run aborted by the operator"));
        QVERIFY2(v.findChild<QLabel *>(QStringLiteral("summary"))->text().startsWith(state->text()),
                 qPrintable(v.findChild<QLabel *>(QStringLiteral("summary"))->text()));
        for (auto *t : v.findChildren<imualign::ui::ResultTile *>())
            QVERIFY2(t->reasons().value(0).contains(QStringLiteral("Aborted by the operator")), qPrintable(t->reasons().join(QLatin1Char('|'))));
        QCOMPARE(runStatusInDb(tmp_.filePath(QStringLiteral("abort.sqlite")), QString::fromStdString(o.report.run_id)), QStringLiteral("aborted"));
    }

    // A unit whose stream stops (the simulator's --imu-stop) shows as silent in
    // the devices panel while the run goes on, and the window keeps its pace:
    // a 5 ms timer on the GUI thread never waits anywhere near a second.
    void stalledReader_showsSilent_windowKeepsResponding()
    {
        OperatorViewOptions o = options(QStringLiteral("stall.sqlite"));
        o.sim_args = {kSimRate, QStringLiteral("--imu-stop=1:6")};
        OperatorView v(o);
        v.resize(1280, 800);
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        QSignalSpy finished(&v, &OperatorView::runFinished);
        scan(v, 0, QStringLiteral("D1"));
        scan(v, 1, QStringLiteral("D2"));
        QElapsedTimer since;
        qint64 longest_ms = 0;
        QTimer probe;
        probe.setInterval(5);
        connect(&probe, &QTimer::timeout, this, [&] {
            longest_ms = std::max(longest_ms, since.restart());
        });
        since.start();
        probe.start();
        QTest::mouseClick(v.findChild<QPushButton *>(QStringLiteral("start")), Qt::LeftButton);
        const auto slotText = [&](int k) {
            for (QLabel *l : v.findChildren<QLabel *>(QStringLiteral("device")))
                if (l->text().contains(QStringLiteral("Slot %1:").arg(k + 1)))
                    return l->text();
            return QString();
        };
        QTRY_VERIFY_WITH_TIMEOUT(slotText(1).contains(QStringLiteral("silent")) || finished.count() > 0, 90000);
        QVERIFY2(slotText(1).contains(QStringLiteral("silent")), qPrintable(slotText(1)));
        QVERIFY2(slotText(0).contains(QStringLiteral("streaming")), qPrintable(slotText(0)));  // the other unit goes on
        QTest::mouseClick(v.findChild<QPushButton *>(QStringLiteral("abort")), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
        probe.stop();
        QVERIFY2(longest_ms < 1000, qPrintable(QStringLiteral("the GUI thread stalled %1 ms").arg(longest_ms)));
        QVERIFY(slotText(1).contains(QStringLiteral("silent")));  // still said after the run
    }

    // The table stops answering mid-run (the simulator drops every request,
    // register 901): the devices panel says the table is not answering, the
    // fault banner goes up, the window never waits on the table.
    void tableNotAnswering_shownInStatus_windowKeepsResponding()
    {
        imualign::station::SimChild sim;
        const QString err = startOneUnit(sim);
        QVERIFY2(err.isEmpty(), qPrintable(err));
        OperatorViewOptions o = options(QStringLiteral("lost-table.sqlite"));
        o.station_path = writeStation(sim, QStringLiteral("lost-table.json"));
        OperatorView v(o);
        v.resize(1280, 800);
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        QSignalSpy finished(&v, &OperatorView::runFinished);
        QSignalSpy prompts(&v, &OperatorView::promptShown);
        scan(v, 0, QStringLiteral("E1"));
        QTest::mouseClick(v.findChild<QPushButton *>(QStringLiteral("start")), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(prompts.count() == 1 || finished.count() > 0, 60000);  // the engine waits on the operator
        QCOMPARE(finished.count(), 0);

        // From now on the controller answers nothing (our own write may go unanswered too).
        imualign::devices::ModbusSettings link;
        link.host = "127.0.0.1";
        link.port = sim.modbusPort();
        link.retries = 0;
        imualign::devices::ModbusLink modbus(link);
        QVERIFY(modbus.open());
        (void)modbus.write(imualign::devices::RegisterKind::Holding, imualign::devices::sim::kFaultDropReplies, {65535}, "drop all");

        QElapsedTimer since;
        qint64 longest_ms = 0;
        QTimer probe;
        probe.setInterval(5);
        connect(&probe, &QTimer::timeout, this, [&] { longest_ms = std::max(longest_ms, since.restart()); });
        since.start();
        probe.start();
        QTest::mouseClick(v.findChild<QPushButton *>(QStringLiteral("promptContinue")), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
        probe.stop();
        const RunOutcome out = finished.takeFirst().at(0).value<RunOutcome>();
        QVERIFY2(out.opened, qPrintable(out.error));
        QVERIFY(out.report.status == imualign::RunStatus::Aborted);
        QVERIFY(!out.report.table_stopped);  // nobody answered the stop either
        QLabel *table = nullptr;
        for (QLabel *l : v.findChildren<QLabel *>(QStringLiteral("device")))
            if (l->text().contains(QStringLiteral("Rate table")))
                table = l;
        QVERIFY(table);
        QVERIFY2(table->text().contains(QStringLiteral("NOT ANSWERING")), qPrintable(table->text()));
        QVERIFY(v.findChild<QFrame *>(QStringLiteral("faultBanner"))->isVisible());
        QVERIFY2(longest_ms < 1000, qPrintable(QStringLiteral("the GUI thread stalled %1 ms").arg(longest_ms)));
    }

    // The devices panel shows the station's replication backlog, read from the
    // real outbox of the station's SQLite (runs made through the store, as
    // the db tests make them): count and age of the oldest, a warning colour
    // past the threshold; once the runs are marked sent, all sent.
    void backlog_unsentRuns_shownThenClearedWhenSent()
    {
        namespace dbt = imualign::db::test;
        const QString db = tmp_.filePath(QStringLiteral("backlog.sqlite"));
        {
            imualign::db::SqliteOptions so;
            so.path = db;
            imualign::db::SqliteStore store(so);
            for (int i = 0; i < 3; ++i) {
                const QString uuid = store.beginRun(dbt::headerFor(i));
                for (int slot = 0; slot < dbt::kUnitsPerRun; ++slot)
                    for (int seq = 0; seq < dbt::kStepsPerUnit; ++seq)
                        store.addStep(uuid, dbt::stepFor(i, slot, seq));
                store.finishRun(uuid, dbt::outcomeFor(i));
            }
        }
        {
            // Queued 2 h 14 min (and 20 s) ago: the trigger stamped them now.
            QSqlDatabase d = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("backdate"));
            d.setDatabaseName(db);
            QVERIFY(d.open());
            QSqlQuery q(d);
            q.prepare(QStringLiteral("UPDATE outbox SET queued_utc = ?"));
            q.addBindValue(QDateTime::currentDateTimeUtc().addSecs(-(2 * 3600 + 14 * 60 + 20)).toString(Qt::ISODateWithMs));
            QVERIFY2(q.exec(), qPrintable(q.lastError().text()));
            d.close();
        }
        QSqlDatabase::removeDatabase(QStringLiteral("backdate"));

        // A central database is configured (as by the environment of `db sync`).
        qputenv("IMUALIGN_CENTRAL_HOST", "central.line1");
        const auto unset = qScopeGuard([] { qunsetenv("IMUALIGN_CENTRAL_HOST"); });
        OperatorViewOptions o = options(QStringLiteral("backlog.sqlite"));
        o.backlog_poll_ms = 200;
        OperatorView v(o);
        v.resize(1280, 800);
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        auto *label = v.findChild<QLabel *>(QStringLiteral("backlog"));
        QVERIFY(label);
        QTRY_VERIFY_WITH_TIMEOUT(label->property("pending").toLongLong() == 3, 10000);
        QVERIFY2(label->text().contains(QStringLiteral("3 runs waiting, oldest 2 h 14 min")), qPrintable(label->text()));
        QVERIFY(label->property("warning").toBool());  // older than an hour
        QVERIFY(label->isVisible());

        {
            imualign::db::Outbox writer(db);
            while (const auto run = writer.nextPending())
                writer.markSent(run->local_run_id, 0);
            QCOMPARE(writer.backlog().pending, 0);
        }
        QTRY_VERIFY_WITH_TIMEOUT(label->property("pending").toLongLong() == 0, 5000);
        QVERIFY2(label->text().contains(QStringLiteral("all runs sent")), qPrintable(label->text()));
        QVERIFY(!label->property("warning").toBool());
    }

    // A station with no central database (no configuration file, no
    // IMUALIGN_CENTRAL_HOST, nothing ever sent or tried): its finished runs
    // are not a backlog; the panel says "not configured", no count, no amber.
    void backlog_noCentralDatabase_saysNotConfigured()
    {
        namespace dbt = imualign::db::test;
        QVERIFY(qEnvironmentVariableIsEmpty("IMUALIGN_CENTRAL_HOST"));
        QVERIFY(!QFileInfo::exists(imualign::db::defaultCentralConfigPath()));  // test mode: not the user's own
        const QString db = tmp_.filePath(QStringLiteral("no-central.sqlite"));
        {
            imualign::db::SqliteOptions so;
            so.path = db;
            imualign::db::SqliteStore store(so);
            for (int i = 0; i < 2; ++i) {
                const QString uuid = store.beginRun(dbt::headerFor(i));
                store.addStep(uuid, dbt::stepFor(i, 0, 0));
                store.finishRun(uuid, dbt::outcomeFor(i));
            }
        }
        OperatorViewOptions o = options(QStringLiteral("no-central.sqlite"));
        o.backlog_poll_ms = 200;
        o.backlog_warn_age_s = 0;  // any waiting run would be amber at once
        OperatorView v(o);
        v.resize(1280, 800);
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        auto *label = v.findChild<QLabel *>(QStringLiteral("backlog"));
        QVERIFY(label);
        QTRY_VERIFY_WITH_TIMEOUT(label->text().contains(QStringLiteral("Central database: not configured")), 10000);
        QVERIFY2(!label->text().contains(QStringLiteral("waiting")) && !label->text().contains(QStringLiteral("sent")),
                 qPrintable(label->text()));
        QVERIFY(!label->property("warning").toBool());
        QCOMPARE(label->property("pending").toLongLong(), 2);  // the runs are there, only not a backlog
    }

    // Off simulation the operator answers: the engine waits on the banner's
    // Continue. The station file points at an imualign-sim started here (no
    // simulated operator: the fixture is never remounted, so the run is only
    // taken past the first prompt, then aborted). The operator waits 60 s at
    // the prompt on the view's clock (the test's: it jumps the minute, no
    // sleep): the band counts the wait, and the live plots keep getting the
    // units' data meanwhile (the readers drain into the live trace).
    void realStation_promptWait60s_bandCountsPlotsRun_thenContinue()
    {
        imualign::station::SimChild sim;
        const QString err = startOneUnit(sim);
        QVERIFY2(err.isEmpty(), qPrintable(err));
        const QString station_path = writeStation(sim, QStringLiteral("bench.json"));

        OperatorViewOptions o = options(QStringLiteral("real.sqlite"));
        o.station_path = station_path;
        QElapsedTimer real;
        real.start();
        qint64 jumped_ms = 0;  // the operator's wait, added to the view's clock
        o.clock_ms = [&] { return real.elapsed() + jumped_ms; };
        OperatorView v(o);
        v.resize(1280, 800);
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        QVERIFY(!v.findChild<QCheckBox *>(QStringLiteral("simulate"))->isChecked());  // a station file: real devices
        QSignalSpy finished(&v, &OperatorView::runFinished);
        QSignalSpy prompts(&v, &OperatorView::promptShown);
        scan(v, 0, QStringLiteral("C1"));
        QTest::mouseClick(v.findChild<QPushButton *>(QStringLiteral("start")), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(prompts.count() == 1 || finished.count() > 0, 60000);
        QCOMPARE(finished.count(), 0);
        auto *banner = v.findChild<QFrame *>(QStringLiteral("promptBanner"));
        auto *go_on = v.findChild<QPushButton *>(QStringLiteral("promptContinue"));
        auto *note = v.findChild<QLabel *>(QStringLiteral("promptNote"));
        auto *state = v.findChild<QLabel *>(QStringLiteral("stateLabel"));
        auto *live = v.findChild<imualign::ui::LivePlotPanel *>(QStringLiteral("livePlots"));
        QVERIFY(banner->isVisible());
        QVERIFY(go_on->isEnabled());
        QCOMPARE(state->property("state").toString(), QStringLiteral("orient"));  // the engine waits for the answer
        QCOMPARE(v.findChild<QWidget *>(QStringLiteral("instructionBand"))->height(), v.findChild<QWidget *>(QStringLiteral("instructionPage"))->height());
        QCOMPARE(v.size(), QSize(1280, 800));  // the prompt took the band's reserved room

        // The minute passes on the view's clock: the band says so.
        jumped_ms += 60000;
        QTRY_VERIFY2(note->text().contains(QStringLiteral("waiting for operator 1:0")), qPrintable(note->text()));
        // Meanwhile the plots keep running: new samples and repaints while the engine waits.
        const std::uint64_t samples_at_prompt = live->lastSnapshot().samples_total;
        const int redraws_at_prompt = live->redrawCount();
        const std::int64_t end_at_prompt = live->lastSnapshot().end_ns;
        QTRY_VERIFY_WITH_TIMEOUT(live->lastSnapshot().samples_total > samples_at_prompt + 820 && live->redrawCount() > redraws_at_prompt + 5, 20000);
        QVERIFY(live->lastSnapshot().end_ns > end_at_prompt);
        QCOMPARE(state->property("state").toString(), QStringLiteral("orient"));  // still waiting: the data came during the prompt
        QVERIFY(banner->isVisible());

        QTest::mouseClick(go_on, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(state->property("state").toString() != QStringLiteral("orient") || finished.count() > 0, 30000);
        QCOMPARE(finished.count(), 0);
        QVERIFY(!banner->isVisible());
        QTest::mouseClick(v.findChild<QPushButton *>(QStringLiteral("abort")), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
        const RunOutcome out = finished.takeFirst().at(0).value<RunOutcome>();
        QVERIFY2(out.opened, qPrintable(out.error));
        QVERIFY(out.report.status == imualign::RunStatus::Aborted);
        QVERIFY(out.report.table_stopped);
        QCOMPARE(runStatusInDb(tmp_.filePath(QStringLiteral("real.sqlite")), QString::fromStdString(out.report.run_id)), QStringLiteral("aborted"));
    }

    // Simulate is the engineer's on a real station file: the operator sees it
    // refused (unticked, disabled, saying why); an engineer may tick it; the
    // built-in station offers it to everyone.
    void simulate_realStationFile_refusedForOperator()
    {
        imualign::station::SimChild sim;
        const QString err = startOneUnit(sim);
        QVERIFY2(err.isEmpty(), qPrintable(err));
        OperatorViewOptions o = options(QStringLiteral("simulate.sqlite"));
        o.station_path = writeStation(sim, QStringLiteral("simulate.json"));
        OperatorView v(o);
        v.resize(1280, 800);
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        auto *simulate = v.findChild<QCheckBox *>(QStringLiteral("simulate"));
        QVERIFY(!v.simulateAllowed());
        QVERIFY(!simulate->isEnabled());
        QVERIFY(!simulate->isChecked());
        QVERIFY2(simulate->text().contains(QStringLiteral("engineer only")), qPrintable(simulate->text()));
        QVERIFY(!simulate->toolTip().isEmpty());
        QTest::mouseClick(simulate, Qt::LeftButton, {}, QPoint(12, simulate->height() / 2));
        QVERIFY(!simulate->isChecked());
        v.setEngineer(true);
        QVERIFY(simulate->isEnabled());
        QTest::mouseClick(simulate, Qt::LeftButton, {}, QPoint(12, simulate->height() / 2));  // on its box
        QVERIFY(simulate->isChecked());
        v.setEngineer(false);  // signed out: refused again, and unticked
        QVERIFY(!simulate->isEnabled() && !simulate->isChecked());
        QVERIFY(v.setStationPath(QString()).isEmpty());  // the built-in station: everyone's
        QVERIFY(simulate->isEnabled() && simulate->isChecked());
    }

    // A unit with several reasons: the tile shows the first in the operator's
    // words (an ill-conditioned M says to check the remount), the reject
    // instruction, and the whole list one click away.
    void resultTile_manyReasons_wordedAndAllOneClickAway()
    {
        imualign::UnitAnalysis a;
        a.slot = 2;
        a.serial = "IMU0023";
        a.checks.push_back(imualign::limitCheck("dropped_fraction", 0.02, 0, 0.001, "fraction", false));
        a.checks.push_back(imualign::limitCheck("misalignment_xy_deg", -3.6912, 0, 2.0, "deg", true));
        a.fit_condition = 79023.646;
        a.fit_problem = "no alignment matrix: response matrix M is ill-conditioned (condition number 79023.64620894742, limit 10)";
        imualign::judgeUnit(a);
        QVERIFY(!a.pass);
        const QStringList reasons = imualign::ui::OperatorText::unitReasons(&a, nullptr, imualign::RunReport{}, true);
        QCOMPARE(reasons.size(), 3);
        QVERIFY2(reasons[0].contains(QStringLiteral("frames lost")), qPrintable(reasons[0]));
        QVERIFY2(reasons[1].contains(QStringLiteral("φxy")) && reasons[1].contains(QStringLiteral("±2")), qPrintable(reasons[1]));
        QVERIFY2(reasons[2].contains(QStringLiteral("remounted")) && !reasons[2].contains(QStringLiteral("79023.646")), qPrintable(reasons[2]));
        for (const QString &r : reasons)
            QVERIFY2(!r.contains(QStringLiteral("phi_")) && !r.contains(QStringLiteral("(+")), qPrintable(r));

        QWidget host;
        auto *tile = new imualign::ui::ResultTile(2, QStringLiteral("IMU0023"), &a, reasons, QStringLiteral("Finished 10:42:07"), &host);
        host.resize(400, 500);
        host.show();
        QVERIFY(QTest::qWaitForWindowExposed(&host));
        QCOMPARE(tile->findChild<QLabel *>(QStringLiteral("tileInstruction"))->text(), QStringLiteral("→ Reject bin"));
        QCOMPARE(imualign::ui::OperatorText::rejectInstruction({QStringLiteral("IMU0023")}), QStringLiteral("Put IMU0023 in the reject bin"));
        QCOMPARE(tile->findChild<QLabel *>(QStringLiteral("tileReason"))->text(), reasons[0]);
        QVERIFY(tile->findChild<QLabel *>(QStringLiteral("tileSerial"))->text().contains(QStringLiteral("Slot 3")));
        auto *more = tile->findChild<QPushButton *>(QStringLiteral("tileMore"));
        QVERIFY(more);
        QTest::mouseClick(more, Qt::LeftButton);
        QMessageBox *box = nullptr;
        QTRY_VERIFY((box = tile->findChild<QMessageBox *>(QStringLiteral("tileReasons"))) && box->isVisible());
        for (const QString &r : reasons)
            QVERIFY2(box->informativeText().contains(r), qPrintable(box->informativeText()));
        box->close();

        // A long serial: head and tail both show in the title (elided in the middle).
        const QString long_serial = QStringLiteral("HEAD") + QString(56, QLatin1Char('7')) + QStringLiteral("TAIL");
        auto *long_tile = new imualign::ui::ResultTile(0, long_serial, &a, reasons, QString(), &host);
        long_tile->resize(300, 400);
        long_tile->show();
        const QString title = long_tile->findChild<QLabel *>(QStringLiteral("tileSerial"))->text();
        QVERIFY2(title.contains(QStringLiteral("HEAD")) && title.endsWith(QStringLiteral("TAIL")) && title.contains(QChar(0x2026)), qPrintable(title));
    }
};

QTEST_MAIN(TstOperatorView)
#include "tst_operator_view.moc"
