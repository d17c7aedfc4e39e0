#include "imualign/core/table_model.h"

#include <QTest>

#include <cmath>

using namespace imualign;

namespace {

TableModelParams params()
{
    TableModelParams p;
    p.axis.max_accel_dps2 = 100;
    p.axis.overspeed_dps = 500;
    p.axis.settle_band_dps = 0.05;
    p.axis.settle_time_s = 0.1;
    p.watchdog_timeout_s = 0.5;
    return p;
}

void run(TableModel &m, double seconds, double dt = 0.001, bool heartbeat = true)
{
    const int n = static_cast<int>(std::lround(seconds / dt));
    for (int i = 0; i < n; ++i) {
        if (heartbeat && i % 50 == 0)
            m.heartbeat();
        m.step(dt);
    }
}

}  // namespace

class TstTableModel : public QObject {
    Q_OBJECT
private slots:
    void rateCommand_rampsAtAccelerationLimit()
    {
        TableModel m(params());
        QCOMPARE(m.enable(0), CommandResult::Accepted);
        QCOMPARE(m.commandRate(0, 50, 50), CommandResult::Accepted);
        run(m, 0.5);
        QVERIFY(std::fabs(m.axis(0).rate_dps - 25.0) < 1e-6);
        QVERIFY(!m.axis(0).at_rate);
        QVERIFY(m.axis(0).in_motion);
        run(m, 0.55);
        QCOMPARE(m.axis(0).rate_dps, 50.0);
        // Settled for only 0.05 s of the 0.1 s settle time.
        QVERIFY(!m.axis(0).at_rate);
        run(m, 0.06);
        QVERIFY(m.axis(0).at_rate);
    }
    void accelerationAboveDriveLimit_isClamped()
    {
        TableModel m(params());
        m.enable(0);
        m.commandRate(0, 100, 1e6);
        run(m, 0.1);
        QVERIFY(std::fabs(m.axis(0).rate_dps - 10.0) < 1e-6);
    }
    void position_isIntegratedRate()
    {
        TableModel m(params());
        m.enable(0);
        m.commandRate(0, 10, 100);  // 0.1 s ramp: 0.5 deg, then 10 deg/s
        run(m, 1.1);
        QVERIFY(std::fabs(m.axis(0).position_deg - (0.5 + 10.0)) < 1e-6);
    }
    void positionWrapsTo360()
    {
        TableModel m(params());
        m.enable(0);
        m.commandRate(0, -90, 100);
        run(m, 2.0);
        QVERIFY(m.axis(0).position_deg >= 0 && m.axis(0).position_deg < 360);
        QVERIFY(std::fabs(m.axis(0).position_deg - (360.0 - 0.5 * 81 - 90 * 1.1)) < 1e-6);
    }
    void commandWhileDisabled_isRefused()
    {
        TableModel m(params());
        QCOMPARE(m.commandRate(0, 10, 10), CommandResult::NotEnabled);
        QCOMPARE(m.commandRate(1, 10, 10), CommandResult::BadAxis);
    }
    void moveTo_reachesTargetAndReportsInPosition()
    {
        TableModel m(params());
        m.enable(0);
        QCOMPARE(m.moveTo(0, 90, 30, 100), CommandResult::Accepted);
        run(m, 4.0);
        QCOMPARE(m.axis(0).position_deg, 90.0);
        QCOMPARE(m.axis(0).rate_dps, 0.0);
        QVERIFY(m.axis(0).in_position);
        QVERIFY(!m.axis(0).in_motion);
    }
    void moveTo_takesShortestWay()
    {
        TableModel m(params());
        m.enable(0);
        m.moveTo(0, 350, 30, 100);
        m.step(0.01);
        m.step(0.01);
        QVERIFY(m.axis(0).rate_dps < 0);
    }
    void watchdog_missingHeartbeat_stopsTable()
    {
        TableModel m(params());
        m.enable(0);
        m.commandRate(0, 20, 100);
        run(m, 0.4, 0.001, false);
        QVERIFY(m.axis(0).mode == AxisMode::Rate);
        run(m, 0.2, 0.001, false);  // silence now 0.6 s > 0.5 s: braking at 100 deg/s^2 takes 0.2 s
        QVERIFY(m.axis(0).watchdog_tripped);
        run(m, 0.3, 0.001, false);
        QCOMPARE(m.axis(0).rate_dps, 0.0);
        QVERIFY(m.axis(0).mode == AxisMode::Idle);
    }
    void watchdog_withHeartbeat_keepsRunning()
    {
        TableModel m(params());
        m.enable(0);
        m.commandRate(0, 20, 100);
        run(m, 2.0, 0.001, true);
        QVERIFY(!m.axis(0).watchdog_tripped);
        QCOMPARE(m.axis(0).rate_dps, 20.0);
    }
    void overspeed_faults()
    {
        TableModelParams p = params();
        p.axis.overspeed_dps = 30;
        TableModel m(p);
        m.enable(0);
        m.commandRate(0, 40, 100);
        run(m, 0.5);
        QVERIFY(m.axis(0).fault);
        QCOMPARE(m.axis(0).fault_code, kFaultOverspeed);
        QVERIFY(!m.axis(0).enabled);
        QCOMPARE(m.axis(0).rate_dps, 0.0);  // e-stop deceleration brakes it within the 0.2 s left
    }
    void emergencyStop_latchesUntilReleasedAndReset()
    {
        TableModel m(params());
        m.enable(0);
        m.commandRate(0, 20, 100);
        run(m, 0.5);
        m.emergencyStop();
        run(m, 0.1);
        QCOMPARE(m.axis(0).rate_dps, 0.0);
        QVERIFY(m.axis(0).estop);
        QCOMPARE(m.enable(0), CommandResult::EStop);
        QCOMPARE(m.resetFault(0), CommandResult::EStop);
        m.releaseEStop();
        QCOMPARE(m.resetFault(0), CommandResult::Accepted);
        QCOMPARE(m.enable(0), CommandResult::Accepted);
    }
    void doorOpen_stopsAndRefusesCommands()
    {
        TableModel m(params());
        m.enable(0);
        m.commandRate(0, 20, 100);
        run(m, 0.5);
        m.setDoorOpen(true);
        run(m, 0.5);
        QCOMPARE(m.axis(0).rate_dps, 0.0);
        QVERIFY(m.axis(0).door_open);
        QCOMPARE(m.commandRate(0, 20, 100), CommandResult::DoorOpen);
    }
    void stall_raisesFollowingError()
    {
        TableModel m(params());
        m.enable(0);
        m.setStall(0, true);
        m.commandRate(0, 20, 100);
        run(m, 0.5);
        QVERIFY(m.axis(0).fault);
        QCOMPARE(m.axis(0).fault_code, kFaultFollowingError);
    }
    void measuredRate_hasRippleAndSeededNoise()
    {
        TableModelParams p = params();
        p.axis.noise_dps = 0.1;
        p.axis.ripple_dps = 0.5;
        TableModel a(p), b(p);
        p.seed = 2;
        TableModel c(p);
        for (TableModel *m : {&a, &b, &c}) {
            m->enable(0);
            m->commandRate(0, 10, 100);
            run(*m, 1.0);
        }
        QCOMPARE(a.axis(0).measured_rate_dps, b.axis(0).measured_rate_dps);
        QVERIFY(a.axis(0).measured_rate_dps != c.axis(0).measured_rate_dps);
        QVERIFY(a.axis(0).measured_rate_dps != a.axis(0).rate_dps);
        QCOMPARE(a.axis(0).rate_dps, 10.0);  // truth stays clean
    }
};

QTEST_APPLESS_MAIN(TstTableModel)
#include "tst_table_model.moc"
