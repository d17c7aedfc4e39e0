// The GUI's thermal views (issue 21), offscreen, driven with the run
// engine's own events from a seeded thermal run on core_sim's VirtualRig
// (thermal_fixture.h: two units, the second of three times the first's
// thermal mass; set points -10, 55 (held out), 25 C): the operator view's
// soak panel (band, traces, the lagging unit named, time left), the chamber
// in its devices panel (link and map, state, a door opened while soaking as
// a fault, the safe state at the end), and the engineering view's thermal
// page (each plot's curves and estimates from the run's UnitThermal, the
// held-out point drawn open).
#include "imualign/ui/device_panel.h"
#include "imualign/ui/operator_text.h"
#include "imualign/ui/operator_view.h"
#include "imualign/ui/run_controller.h"
#include "imualign/ui/soak_view.h"
#include "imualign/ui/thermal_page.h"

#include "thermal_fixture.h"

#include <QLabel>
#include <QLocale>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace imualign;
using imualign::test::ThermalRun;

namespace {

const QString kSource = QStringLiteral(IMUALIGN_SOURCE_DIR);

ui::OperatorViewOptions thermalStation(const QTemporaryDir &tmp)
{
    ui::OperatorViewOptions o;
    o.station_path = kSource + QStringLiteral("/resources/stations/sim-thermal.json");
    o.profile = kSource + QStringLiteral("/resources/profiles/thermal.json");
    o.db_path = tmp.filePath(QStringLiteral("results.sqlite"));
    o.backlog_poll_ms = 600000;
    return o;
}

// The first soak event at which the air is in the band and only the second unit holds the step.
int lagMoment(const std::vector<EngineEvent> &events)
{
    for (std::size_t i = 0; i < events.size(); ++i) {
        const EngineEvent &e = events[i];
        if (e.kind == EngineEvent::Kind::Soak && e.thermal_step == 0 && e.chamber_in_band && e.unit_stable.size() == 2 &&
            e.unit_stable[0] && !e.unit_stable[1] && std::isfinite(e.unit_rate_c_per_min[1]))
            return int(i);
    }
    return -1;
}

// Feeds events [from, to) as the controller's signals (the view's only input during a run).
void feed(ui::RunController *c, const std::vector<EngineEvent> &events, std::size_t from, std::size_t to)
{
    for (std::size_t i = from; i < to && i < events.size(); ++i)
        emit c->engineEvent(events[i]);
}

bool notWhite(const QColor &c) { return c.red() < 235 || c.green() < 235 || c.blue() < 235; }

}  // namespace

class TstThermalViews : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    ThermalRun run_;

private slots:
    void initTestCase()
    {
        QLocale::setDefault(QLocale::c());
        QVERIFY(tmp_.isValid());
        run_ = test::runThermal((kSource + QStringLiteral("/resources/profiles")).toStdString());
        QVERIFY2(run_.report.status == RunStatus::Passed, (run_.report.message + ": " + (run_.report.units.empty() ? std::string() : run_.report.units[0].reasonText() + " / " + run_.report.units.back().reasonText())).c_str());
        QCOMPARE(int(run_.report.units.size()), 2);
    }

    void soakEvents_soakPanelShowsBandTracesLaggingUnitAndTimeLeft()
    {
        ui::OperatorView v(thermalStation(tmp_));
        v.resize(1280, 800);
        v.show();
        auto *controller = v.findChild<ui::RunController *>(QStringLiteral("runController"));
        auto *soak = v.findChild<ui::SoakPanel *>(QStringLiteral("soakPanel"));
        auto *devices = v.findChild<ui::DevicePanel *>();
        QVERIFY(controller && soak && devices);
        // The chamber in the devices panel before any run: its link and map, idle.
        QVERIFY2(devices->chamberText().contains(QStringLiteral("tcp 127.0.0.1:1503 unit 1 · map imualign-sim chamber controller")),
                 qPrintable(devices->chamberText()));
        QVERIFY(devices->chamberText().contains(QStringLiteral("Chamber: idle")));
        QVERIFY(!soak->isVisible());

        const int lag = lagMoment(run_.events);
        QVERIFY2(lag > 0, "no soak event with the heavy unit alone holding the step");
        feed(controller, run_.events, 0, std::size_t(lag) + 1);
        const EngineEvent &e = run_.events[std::size_t(lag)];
        QVERIFY(soak->isVisible());
        ui::SoakPlot *plot = soak->plot();
        // The band: set point -10 C +- the rule's 0.5 C.
        QCOMPARE(plot->setPointC(), -10.0);
        QCOMPARE(plot->bandLowC(), -10.5);
        QCOMPARE(plot->bandHighC(), -9.5);
        // One point per soak event of this set point on each trace, the last the event's values.
        int soak_events = 0;
        for (int i = 0; i <= lag; ++i)
            soak_events += run_.events[std::size_t(i)].kind == EngineEvent::Kind::Soak ? 1 : 0;
        QCOMPARE(int(plot->chamberTrace().size()), soak_events);
        QCOMPARE(plot->unitTraces(), 2);
        QCOMPARE(plot->chamberTrace().last().y(), e.chamber_c);
        QCOMPARE(plot->unitTrace(0).last().y(), e.unit_c[0]);
        QCOMPARE(plot->unitTrace(1).last().y(), e.unit_c[1]);
        QCOMPARE(plot->chamberTrace().last().x(), e.soak_timeout_s - e.time_left_s);
        QVERIFY(std::abs(e.unit_c[1] - e.set_point_c) > std::abs(e.unit_c[0] - e.set_point_c));  // the heavy unit lags
        // The lagging unit is named, with its rate against the limit; the other is not.
        QCOMPARE(plot->holding(), QVector<int>{1});
        const QString holding = soak->holdingText();
        QVERIFY2(holding.startsWith(QStringLiteral("Holding the step: Slot 2 at ")), qPrintable(holding));
        QVERIFY2(holding.contains(QStringLiteral("changes %1 °C/min (limit 0.30)").arg(QString::number(e.unit_rate_c_per_min[1], 'f', 2).replace('-', QChar(0x2212)))),
                 qPrintable(holding));
        QVERIFY(!holding.contains(QStringLiteral("Slot 1")) && !holding.contains(QStringLiteral("chamber air")));
        // Time left to the soak's timeout (900 s).
        QCOMPARE(soak->timeText(), QStringLiteral("%1 left of 15:00 (the soak's timeout)").arg(ui::OperatorText::minutesSeconds(e.time_left_s)));
        QVERIFY(soak->headline().startsWith(QStringLiteral("Set point 1 of 3: −10.0 °C")));
        QCOMPARE(v.findChild<QLabel *>(QStringLiteral("timeLeft"))->text(),
                 QStringLiteral("Soaking: %1 left").arg(ui::OperatorText::minutesSeconds(e.time_left_s)));
        // Drawn: the band shaded green under the traces' start (they start at 23 C, far above it).
        const QImage img = plot->grab().toImage();
        const QPointF in_band = plot->toPixel(0, -10.25);
        const QColor band = img.pixelColor(int(in_band.x()) + 3, int(in_band.y()));
        QVERIFY2(notWhite(band) && band.green() > band.red(), qPrintable(band.name()));
        const QPointF outside = plot->toPixel(0, -11.5);
        QVERIFY(!notWhite(img.pixelColor(int(outside.x()) + 3, int(outside.y()))));
        // The chamber's state in the devices panel, as the soak event read it.
        QVERIFY(e.chamber.has_value());
        const QString chamber = devices->chamberText();
        QVERIFY2(chamber.contains(QStringLiteral("Chamber: %1 °C, set point -10.0 °C").arg(QString::number(e.chamber->process_c, 'f', 1))) &&
                     chamber.contains(QStringLiteral("door closed")),
                 qPrintable(chamber));

        // The soak settles, the static capture starts: the live plots again.
        std::size_t capture = std::size_t(lag);
        while (capture < run_.events.size() && !(run_.events[capture].kind == EngineEvent::Kind::State && run_.events[capture].state == RunState::StaticCapture))
            ++capture;
        feed(controller, run_.events, std::size_t(lag) + 1, capture + 1);
        QVERIFY(!soak->isVisible());
        QCOMPARE(plot->holding(), QVector<int>{});
        // The rest of the run; the chamber's last reading came with the last window's start.
        feed(controller, run_.events, capture + 1, run_.events.size());
        QVERIFY2(devices->chamberText().contains(QStringLiteral("set point 25.0 °C")), qPrintable(devices->chamberText()));
        ui::RunOutcome o;
        o.opened = true;
        o.report = run_.report;
        for (const std::string &s : run_.serials)
            o.serials << QString::fromStdString(s);
        emit controller->finished(o);
        QVERIFY(devices->chamberText().contains(QStringLiteral("Chamber: sent to its safe set point")));
        QVERIFY(!devices->chamberFaulted());
    }

    void doorOpensWhileSoaking_chamberFaultInTheDevicesPanel()
    {
        test::ThermalRunOptions opt;
        opt.unit_tau_s = {25};
        opt.set_points = {{25, false, std::nullopt}};
        opt.model_order = 0;
        opt.door_open_at_s = 5;
        const ThermalRun door = test::runThermal((kSource + QStringLiteral("/resources/profiles")).toStdString(), opt);
        QCOMPARE(QString::fromStdString(toString(door.report.failure_codes.at(0))), QStringLiteral("chamber_alarm"));
        ui::OperatorView v(thermalStation(tmp_));
        auto *controller = v.findChild<ui::RunController *>(QStringLiteral("runController"));
        auto *devices = v.findChild<ui::DevicePanel *>();
        std::size_t fault = 0;
        while (fault < door.events.size() && door.events[fault].kind != EngineEvent::Kind::Fault)
            ++fault;
        QVERIFY(fault < door.events.size());
        feed(controller, door.events, 0, fault);
        // The last soak reading showed the open door in red, before the fault.
        QVERIFY2(devices->chamberText().contains(QStringLiteral("Chamber: <b>DOOR OPEN</b>")), qPrintable(devices->chamberText()));
        feed(controller, door.events, fault, door.events.size());
        QVERIFY(devices->chamberFaulted());
        const QString fault_text = ui::OperatorText::failureCodeText(FailureCode::ChamberAlarm).toHtmlEscaped();
        QVERIFY2(devices->chamberText().contains(QStringLiteral("Chamber: <b>FAULT</b> — ") + fault_text), qPrintable(devices->chamberText()));
        ui::RunOutcome o;
        o.opened = true;
        o.report = door.report;
        o.serials << QString::fromStdString(door.serials[0]);
        emit controller->finished(o);
        QVERIFY(door.report.chamber_safe);
        QVERIFY(devices->chamberText().contains(QStringLiteral("FAULT")));
        QVERIFY(devices->chamberText().contains(QStringLiteral("Chamber: sent to its safe set point")));

        // A station without a chamber shows no chamber line.
        ui::OperatorViewOptions plain = thermalStation(tmp_);
        plain.station_path.clear();
        plain.profile = QStringLiteral("short");
        ui::OperatorView w(plain);
        QVERIFY(w.findChild<ui::DevicePanel *>()->chamberText().isEmpty());
    }

    void thermalPage_recordedRun_plotsModelsEstimatesAndHeldOutPoint()
    {
        ui::ThermalPage page;
        QCOMPARE(page.unitCount(), 0);
        QVERIFY(page.summaryText().startsWith(QStringLiteral("No thermal run yet")));
        page.showRun(run_.report);
        QCOMPARE(page.unitCount(), 2);
        page.selectUnit(1);
        const UnitThermal &t = *run_.report.units[1].thermal;
        QVERIFY(t.model && t.held_out);
        QCOMPARE(page.biasPlot()->series().size(), std::size_t(3));
        QCOMPARE(page.scalePlot()->series().size(), std::size_t(3));
        QCOMPARE(page.anglePlot()->series().size(), std::size_t(6));
        // Bias z: the three set points' estimates with their u, the 55 C one held out; the model's curve.
        const report::ThermalSeries &bz = page.biasPlot()->series()[2];
        QCOMPARE(bz.name, QStringLiteral("bias z"));
        QCOMPARE(bz.points.size(), std::size_t(3));
        for (std::size_t k = 0; k < 3; ++k) {
            QCOMPARE(bz.points[k].t_c, t.points[k].point.temperature_c);
            QCOMPARE(bz.points[k].value, t.points[k].point.bias_dps(2));
            QCOMPARE(bz.points[k].u, t.points[k].point.bias_sigma_dps(2));
            QCOMPARE(bz.points[k].held_out, k == 1);
        }
        QCOMPARE(bz.curve.size(), std::size_t(49));
        for (const QPointF &q : {bz.curve.front(), bz.curve[24], bz.curve.back()})
            QCOMPARE(q.y(), t.model->evaluate(q.x()).bias_dps(2));
        // From the coldest estimate to the held-out (hottest) one.
        QCOMPARE(bz.curve.front().x(), t.points[0].point.temperature_c);
        QCOMPARE(bz.curve.back().x(), t.points[1].point.temperature_c);
        QVERIFY(page.summaryText().contains(QStringLiteral("Model: order 1")));
        QVERIFY2(page.summaryText().contains(QStringLiteral("held out at %1 °C").arg(QString::number(t.held_out->temperature_c, 'f', 1))),
                 qPrintable(page.summaryText()));
        // Drawn: the held-out estimate is an open square (its frame coloured,
        // beside the bar), a fitted one a filled square.
        page.resize(1100, 900);
        page.show();
        QVERIFY(QTest::qWaitForWindowExposed(&page));
        const QImage img = page.biasPlot()->grab().toImage();
        QVERIFY(page.biasPlot()->axes().has_value());
        const report::ThermalAxes &a = *page.biasPlot()->axes();
        auto at = [&](const report::ThermalMarker &m, double dx, double dy) {
            return img.pixelColor(int(std::lround(a.X(m.t_c) + dx)), int(std::lround(a.Y(m.value) + dy)));
        };
        QVERIFY(a.plot.contains(QPointF(a.X(bz.points[1].t_c), a.Y(bz.points[1].value))));
        QVERIFY2(notWhite(at(bz.points[1], 4.5, 2)), qPrintable(at(bz.points[1], 4.5, 2).name()));   // the open square's right side
        QVERIFY2(notWhite(at(bz.points[0], 1.5, 1.5)), qPrintable(at(bz.points[0], 1.5, 1.5).name()));  // inside the filled square
    }
};

QTEST_MAIN(TstThermalViews)
#include "tst_thermal_views.moc"
