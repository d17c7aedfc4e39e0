// The run engine end to end in simulated time (core VirtualRig): the states in
// order, the answers against the simulator's ground truth (uncertainty
// coverage over 20 seeded runs, residual after correction), and every way out
// of a run (fault, e-stop, unplug, operator abort, store failure) stopping the table.
#include "engine_test_support.h"

#include "imualign/core/errors.h"
#include "imualign/core/run_engine.h"
#include "imualign/core/units.h"
#include "imualign/core/virtual_rig.h"

#include <QtTest>

#include <cmath>
#include <random>

using namespace imualign;
using imualign::test::trueResidualDeg;
using imualign::test::RecordingObserver;
using imualign::test::RecordingSink;

namespace {

Profile profileNamed(const char *name)
{
    return loadProfile(std::string(IMUALIGN_PROFILE_DIR) + "/" + name + ".json");
}

RunSetup setupFor(const Profile &p, int units)
{
    RunSetup s;
    s.profile = p;
    s.station.max_rate_dps = 300;
    s.station.max_accel_dps2 = 200;
    s.station.imu_range_dps = 450;
    for (int k = 0; k < units; ++k)
        s.units.push_back(UnitSetup{k, "SN" + std::to_string(1000 + k), Eigen::Matrix3d::Identity()});
    return s;
}

VirtualRigOptions rigOptions(std::uint64_t seed, int units = 4)
{
    VirtualRigOptions o;
    o.units = units;
    o.unit.farm_seed = seed;
    o.table.seed = seed;
    return o;
}

struct Outcome {
    RunReport report;
    RecordingSink sink;
    RecordingObserver observer;
    int stop_calls = 0;
    std::vector<ImuTruth> truth;
};

void runOn(VirtualRig &rig, const RunSetup &setup, Outcome &out, int abort_at_window = -1)
{
    RunEngine engine(rig, rig, rig, rig, out.sink, &out.observer);
    out.observer.engine = &engine;
    out.observer.abort_at_window = abort_at_window;
    out.report = engine.run(setup);
    out.stop_calls = rig.stopCalls();
    for (int k = 0; k < rig.units(); ++k)
        out.truth.push_back(rig.truth(k));
}

bool contains(const std::vector<RunState> &states, RunState s)
{
    return std::find(states.begin(), states.end(), s) != states.end();
}

// A table whose reported rate creeps into the command (issue 22): after the
// true rate reaches each command, the reading carries an offset
// d0 exp(-t / tau) (inside the settle tolerance from the start) plus seeded
// white noise. The last reading's offset is kept for the observer.
class SlowApproachTable final : public TablePort {
public:
    SlowApproachTable(VirtualRig &rig, double d0, double tau_s, double noise_dps) : rig_(rig), d0_(d0), tau_(tau_s), noise_(noise_dps) {}
    PortStatus connect(TableInfo &info) override { return rig_.connect(info); }
    PortStatus enable() override { return rig_.enable(); }
    PortStatus commandRate(double rate_dps, double accel_dps2) override
    {
        command_ = rate_dps;
        reach_s_ = -1;
        return rig_.commandRate(rate_dps, accel_dps2);
    }
    PortStatus read(TableReading &out) override
    {
        const PortStatus st = rig_.read(out);
        const double now = rig_.worldTimeS();
        if (reach_s_ < 0 && command_ != 0 && std::abs(out.measured_rate_dps - command_) < 1e-9)
            reach_s_ = now;
        offset = reach_s_ < 0 ? 0 : d0_ * std::exp(-(now - reach_s_) / tau_);
        out.measured_rate_dps += offset + (command_ != 0 ? noise_ * gauss_(rng_) : 0);
        return st;
    }
    PortStatus stopAll() override { return rig_.stopAll(); }
    void setRunActive(bool a) override { rig_.setRunActive(a); }
    double offset = 0;

private:
    VirtualRig &rig_;
    double d0_, tau_, noise_, command_ = 0, reach_s_ = -1;
    std::mt19937_64 rng_{11};
    std::normal_distribution<double> gauss_;
};

// The largest creeping offset at which a window started (the observer sees Average entered).
class WindowStartObserver final : public RunObserver {
public:
    explicit WindowStartObserver(const SlowApproachTable &t) : table_(t) {}
    void onEvent(const EngineEvent &e) override
    {
        if (e.kind == EngineEvent::Kind::State && e.state == RunState::Average)
            worst_offset = std::max(worst_offset, table_.offset);
    }
    double worst_offset = 0;

private:
    const SlowApproachTable &table_;
};

// A results store that takes 50 ms (virtual) to record each window.
class SlowStoreSink final : public RecordingSink {
public:
    explicit SlowStoreSink(VirtualRig &rig) : rig_(rig) {}
    void windowDone(const std::vector<std::pair<int, WindowStats>> &per_slot) override
    {
        RecordingSink::windowDone(per_slot);
        rig_.sleepUntilNs(rig_.nowNs() + 50'000'000);
    }

private:
    VirtualRig &rig_;
};

Profile withSettle(Profile p, SettleCriteria::Mode mode, double time_s)
{
    p.settle.mode = mode;
    p.settle.time_s = time_s;
    return p;
}

}  // namespace

class TstRunEngine : public QObject {
    Q_OBJECT
private slots:
    // Noise-mode settle (issue 22): on a table that settles cleanly a 0.1 s
    // statistics span instead of a 0.3 s hold saves ~0.2 s per settle at the
    // same residual; on a table whose rate creeps into the command (inside the
    // tolerance, trending) it does not start a window while the trend is
    // still beyond the reading noise, where a 0.1 s hold does.
    void noiseSettle_shorterOnACleanTable_waitsOutASlowApproach()
    {
        const Profile base = profileNamed("short");
        const RunSetup hold = setupFor(withSettle(base, SettleCriteria::Mode::Hold, 0.3), 4);
        const RunSetup noise = setupFor(withSettle(base, SettleCriteria::Mode::Noise, 0.1), 4);
        Outcome a, b;
        VirtualRig ra(rigOptions(21)), rb(rigOptions(21));
        runOn(ra, hold, a);
        runOn(rb, noise, b);
        QVERIFY(a.report.status == RunStatus::Passed && b.report.status == RunStatus::Passed);
        const int settles = 15;  // 5 rate changes per axis
        const double saved = a.report.table_time_s - b.report.table_time_s;
        qInfo("clean table: hold 0.3 s %.3f s, noise 0.1 s %.3f s of table time (saved %.3f s)", a.report.table_time_s,
              b.report.table_time_s, saved);
        QVERIFY2(saved >= settles * 0.18 && saved <= settles * 0.22, qPrintable(QString::number(saved)));
        for (std::size_t k = 0; k < 4; ++k)
            QVERIFY(trueResidualDeg(b.truth[k].M, b.report.units[k].alignment.A) < 0.02);
        // The creeping table: 0.04 deg/s inside the 0.05 tolerance, decaying with 0.5 s, readings +-0.0003 deg/s
        // (over 0.1 s of 20 ms reads a slope is resolved at 2 standard errors, 0.023 deg/s^2).
        double worst[2] = {0, 0};
        int i = 0;
        for (const RunSetup *setup : {&noise, &hold}) {
            RunSetup s = *setup;
            s.profile = withSettle(base, s.profile.settle.mode, 0.1);
            VirtualRig rig(rigOptions(22));
            SlowApproachTable table(rig, 0.04, 0.5, 0.0003);
            WindowStartObserver obs(table);
            RecordingSink sink;
            RunEngine engine(table, rig, rig, rig, sink, &obs);
            const RunReport r = engine.run(s);
            QVERIFY2(r.status == RunStatus::Passed, r.message.c_str());
            worst[i++] = obs.worst_offset;
        }
        qInfo("creeping table: largest offset at a window start: noise %.4f deg/s, hold 0.1 s %.4f deg/s", worst[0], worst[1]);
        QVERIFY2(worst[1] > 0.03, qPrintable(QString::number(worst[1])));   // the hold starts the window on the creep
        QVERIFY2(worst[0] < 0.015, qPrintable(QString::number(worst[0])));  // the trend test waits it out
    }

    // Overlap (issue 22): the next move is commanded as soon as a window's
    // samples are taken, so a results store that takes 50 ms per window costs
    // table time after the static capture and the windows followed by no move
    // (the middle pair of + - - +), plus the settle polls' phase; without the
    // overlap it would cost 50 ms after every window (0.95 s here).
    void overlap_slowStoreHiddenUnderTheNextMove()
    {
        const RunSetup setup = setupFor(profileNamed("short"), 4);
        Outcome fast;
        VirtualRig rf(rigOptions(23));
        runOn(rf, setup, fast);
        VirtualRig rs(rigOptions(23));
        SlowStoreSink slow(rs);
        RunEngine engine(rs, rs, rs, rs, slow);
        const RunReport r = engine.run(setup);
        QVERIFY(r.status == RunStatus::Passed && fast.report.status == RunStatus::Passed);
        const auto plan = expandProfile(setup.profile);
        int still = 0;  // windows after which the table keeps its rate and mount
        for (std::size_t i = 0; i + 1 < plan.size(); ++i)
            still += plan[i + 1].axis == plan[i].axis && plan[i + 1].rate_dps == plan[i].rate_dps ? 1 : 0;
        const double cost = r.table_time_s - fast.report.table_time_s;
        qInfo("slow store: +%.3f s of table time over %zu windows (%d without a following move)", cost, plan.size(), still);
        QCOMPARE(still, 3);
        QVERIFY2(cost <= (still + 1) * 0.05 + 0.15, qPrintable(QString::number(cost)));
        // The ramp does not leak into the windows: the same samples per window as with the fast store.
        QCOMPARE(slow.windows.size(), fast.sink.windows.size());
        for (std::size_t w = 0; w < slow.windows.size(); ++w)
            for (std::size_t u = 0; u < slow.windows[w].size(); ++u)
                QVERIFY(std::abs(slow.windows[w][u].second.samples - fast.sink.windows[w][u].second.samples) <= 1);
        for (std::size_t k = 0; k < 4; ++k)
            QVERIFY(r.units[k].pass);
    }

    void shortProfile_everyUnitPassesCloseToTruth()
    {
        const RunSetup setup = setupFor(profileNamed("short"), 4);
        VirtualRig rig(rigOptions(7));
        Outcome out;
        runOn(rig, setup, out);
        QVERIFY(out.report.status == RunStatus::Passed);
        QVERIFY(out.report.final_state == RunState::Done);
        QVERIFY(out.report.table_stopped);
        QVERIFY(out.stop_calls >= 1);
        QCOMPARE(out.sink.begins, 1);
        QCOMPARE(out.sink.finishes, 1);
        // Static capture + every window of the plan, each with all four units.
        const auto plan = expandProfile(setup.profile);
        QCOMPARE(int(out.sink.windows.size()), 1 + int(plan.size()));
        for (const auto &w : out.sink.windows)
            QCOMPARE(int(w.size()), 4);
        QCOMPARE(rig.prompts(), 3);  // +z, +x, +y
        QCOMPARE(int(out.report.units.size()), 4);
        for (int k = 0; k < 4; ++k) {
            const UnitAnalysis &a = out.report.units[std::size_t(k)];
            QVERIFY2(a.pass, a.reasonText().c_str());
            const Eigen::Matrix3d err = a.fit.M - out.truth[std::size_t(k)].M;
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j)
                    QVERIFY2(std::abs(err(i, j)) < 5 * a.fit.M_u(i, j),
                             qPrintable(QStringLiteral("unit %1 M(%2,%3) error %4 u %5").arg(k).arg(i).arg(j).arg(err(i, j)).arg(a.fit.M_u(i, j))));
            QVERIFY(a.residual_misalignment_deg.has_value());
            QCOMPARE(int(a.verification.size()), 3);
        }
        // The states of the header, in that order.
        const std::vector<RunState> order = {RunState::Connect, RunState::Preflight, RunState::StaticCapture,
                                             RunState::SizeAveraging, RunState::Orient, RunState::Accelerate,
                                             RunState::Settle, RunState::Average, RunState::ComputeM,
                                             RunState::Verify, RunState::Judge, RunState::SafeStop,
                                             RunState::Store, RunState::Done};
        std::size_t at = 0;
        for (RunState s : out.observer.states)
            if (at < order.size() && s == order[at])
                ++at;
        QCOMPARE(at, order.size());
        // Table time against the physical minimum: the engine adds polls only.
        // A single-axis table has no positioning moves: the profile's minimum as it was.
        QCOMPARE(out.report.physical_minimum_s, RunEngine::physicalMinimumS(setup.profile, plan, out.report.averaging));
        for (const EngineEvent &e : out.observer.events)
            QVERIFY(!e.pose);  // no two-axis pose to draw: the mount prompt's picture instead
        QVERIFY(out.report.physical_minimum_s > 20);
        QVERIFY2(out.report.table_time_s < 1.10 * out.report.physical_minimum_s,
                 qPrintable(QStringLiteral("%1 s vs %2 s").arg(out.report.table_time_s).arg(out.report.physical_minimum_s)));
        QVERIFY(out.report.table_time_s >= out.report.physical_minimum_s - 0.5);
    }

    // The acceptance statistics: 20 seeded runs of the default profile, 4 units each.
    void defaultProfile_uncertaintyIsHonestAndResidualSmall()
    {
        const RunSetup setup = setupFor(profileNamed("default"), 4);
        int inside = 0, total = 0, verif_inside = 0, verif_total = 0;
        double worst_residual = 0, worst_verif_z = 0;
        for (std::uint64_t seed = 1; seed <= 20; ++seed) {
            VirtualRig rig(rigOptions(seed));
            Outcome out;
            runOn(rig, setup, out);
            QVERIFY(out.report.status == RunStatus::Passed);
            for (int k = 0; k < 4; ++k) {
                const UnitAnalysis &a = out.report.units[std::size_t(k)];
                const Eigen::Matrix3d &Mt = out.truth[std::size_t(k)].M;
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 3; ++j) {
                        ++total;
                        inside += std::abs(a.fit.M(i, j) - Mt(i, j)) <= 1.959964 * a.fit.M_u(i, j) ? 1 : 0;
                    }
                worst_residual = std::max(worst_residual, trueResidualDeg(Mt, a.alignment.A));
                // The station's verification estimate of the residual against the truth.
                for (const VerificationAxis &v : a.verification) {
                    const Eigen::Vector3d axis = v.residual.axis.normalized();
                    const Eigen::Vector3d d_true = a.alignment.A * Mt * axis;
                    const double true_deg = units::radToDeg(std::acos(std::clamp(d_true.normalized().dot(axis), -1.0, 1.0)));
                    const double z = std::abs(v.residual.misalignment_deg - true_deg) / v.residual.misalignment_u_deg;
                    worst_verif_z = std::max(worst_verif_z, z);
                    ++verif_total;
                    verif_inside += z <= 2.0 ? 1 : 0;
                }
            }
        }
        const double coverage = double(inside) / total;
        qInfo("coverage of the 95 %% intervals: %d of %d = %.4f; worst true residual %.5f deg; verification within 2u: %d of %d, worst %.2f u",
              inside, total, coverage, worst_residual, verif_inside, verif_total, worst_verif_z);
        QVERIFY2(coverage >= 0.93 && coverage <= 0.97, qPrintable(QString::number(coverage)));
        QVERIFY2(worst_residual <= 0.01, qPrintable(QString::number(worst_residual)));
        QVERIFY(double(verif_inside) / verif_total >= 0.90);
        QVERIFY2(worst_verif_z <= 4.5, qPrintable(QString::number(worst_verif_z)));
    }

    // The short profile's 0.5 s windows at 90 deg/s turn 45 deg, not whole
    // revolutions: part of the horizontal Earth rate stays in each window and
    // the reported uncertainty must carry it (without that term: 0.939).
    void shortProfile_uncertaintyHonestWithoutWholeRevolutions()
    {
        const RunSetup setup = setupFor(profileNamed("short"), 4);
        int inside = 0, total = 0;
        for (std::uint64_t seed = 1; seed <= 20; ++seed) {
            VirtualRig rig(rigOptions(100 + seed));
            Outcome out;
            runOn(rig, setup, out);
            QVERIFY(out.report.status == RunStatus::Passed);
            for (int k = 0; k < 4; ++k) {
                const UnitAnalysis &a = out.report.units[std::size_t(k)];
                const Eigen::Matrix3d &Mt = out.truth[std::size_t(k)].M;
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 3; ++j) {
                        ++total;
                        inside += std::abs(a.fit.M(i, j) - Mt(i, j)) <= 1.959964 * a.fit.M_u(i, j) ? 1 : 0;
                    }
            }
        }
        const double coverage = double(inside) / total;
        qInfo("short profile: %d of %d = %.4f inside the 95 %% intervals", inside, total, coverage);
        QVERIFY2(coverage >= 0.93 && coverage <= 0.97, qPrintable(QString::number(coverage)));
    }

    void outOfSpecUnit_failsWithReason_neighboursPass()
    {
        const RunSetup setup = setupFor(profileNamed("short"), 3);
        VirtualRigOptions o = rigOptions(11, 3);
        o.misalign_unit = 1;
        o.misalign_unit_deg = 4.0;
        VirtualRig rig(o);
        Outcome out;
        runOn(rig, setup, out);
        QVERIFY(out.report.status == RunStatus::Failed);
        QVERIFY(out.report.units[0].pass);
        QVERIFY(!out.report.units[1].pass);
        QVERIFY(out.report.units[2].pass);
        QVERIFY2(out.report.units[1].reasonText().find("out of spec: misalignment") != std::string::npos,
                 out.report.units[1].reasonText().c_str());
        QVERIFY(out.report.units[1].has_matrix);  // measured, then refused
        QVERIFY(out.report.table_stopped);
    }

    void faults_stopTheTableAndRecordTheReason_data()
    {
        QTest::addColumn<int>("fault");
        QTest::addColumn<QString>("code");
        QTest::newRow("drive fault") << 0 << "table_fault";
        QTest::newRow("e-stop") << 1 << "estop";
        QTest::newRow("operator abort at prompt") << 2 << "operator_abort";
        QTest::newRow("abort request mid-run") << 3 << "operator_abort";
        QTest::newRow("store fails") << 4 << "database";
    }
    void faults_stopTheTableAndRecordTheReason()
    {
        QFETCH(int, fault);
        QFETCH(QString, code);
        const RunSetup setup = setupFor(profileNamed("short"), 2);
        VirtualRigOptions o = rigOptions(3, 2);
        if (fault == 0)
            o.drive_fault_after_s = 6.0;
        if (fault == 1)
            o.estop_at_s = 12.0;
        if (fault == 2)
            o.operator_aborts = true;
        VirtualRig rig(o);
        Outcome out;
        if (fault == 4)
            out.sink.fail_on_window = 3;
        runOn(rig, setup, out, fault == 3 ? 5 : -1);
        QVERIFY(out.report.status == RunStatus::Aborted);
        QCOMPARE(QString::fromStdString(toString(out.report.failure_codes.at(0))), code);
        QVERIFY(!out.report.message.empty());
        QVERIFY(out.stop_calls >= 1);
        QVERIFY(contains(out.observer.states, RunState::SafeStop));
        QVERIFY(out.report.final_state == RunState::Faulted || out.report.final_state == RunState::Aborted);
        QVERIFY(out.report.units.empty());
        QCOMPARE(out.sink.finishes, 1);
        // The fault event carries the run's code, for the GUI to word (EngineEvent::code).
        const auto fault_event = std::find_if(out.observer.events.begin(), out.observer.events.end(),
                                              [](const EngineEvent &e) { return e.kind == EngineEvent::Kind::Fault; });
        QVERIFY(fault_event != out.observer.events.end());
        QVERIFY(fault_event->code && *fault_event->code == out.report.failure_codes.at(0));
        // After the stop the table spins down and stays down.
        rig.sleepUntilNs(rig.nowNs() + 5'000'000'000);
        QVERIFY(std::abs(rig.table().axis(0).rate_dps) < 1e-9);
    }

    // An abort requested while the table comes to rest after the last window
    // ends the run there: the rest wait watches for aborts like every other wait.
    void abortDuringFinalRest_runAbortedTableStopped()
    {
        struct AbortAfterLastWindow : RecordingSink {
            RunEngine *engine = nullptr;
            int last = 0;
            void windowDone(const std::vector<std::pair<int, WindowStats>> &per_slot) override
            {
                RecordingSink::windowDone(per_slot);
                if (int(windows.size()) == last)
                    engine->requestAbort("signal");
            }
        };
        const RunSetup setup = setupFor(profileNamed("short"), 2);
        VirtualRig rig(rigOptions(3, 2));
        AbortAfterLastWindow sink;
        sink.last = 1 + int(expandProfile(setup.profile).size());
        RunEngine engine(rig, rig, rig, rig, sink);
        sink.engine = &engine;
        const RunReport r = engine.run(setup);
        QCOMPARE(int(sink.windows.size()), sink.last);
        QVERIFY(r.status == RunStatus::Aborted);
        QVERIFY(r.final_state == RunState::Aborted);
        QCOMPARE(QString::fromStdString(toString(r.failure_codes.at(0))), QStringLiteral("operator_abort"));
        QVERIFY(r.units.empty());
        QVERIFY(r.table_stopped);
        QCOMPARE(sink.finishes, 1);
    }

    // The stored ids never change: old databases read the same.
    void failureCodes_stableIdsRoundTrip()
    {
        const std::vector<std::pair<FailureCode, std::string>> ids = {
            {FailureCode::Config, "config"},          {FailureCode::TableComms, "table_comms"},
            {FailureCode::TableFault, "table_fault"}, {FailureCode::Estop, "estop"},
            {FailureCode::Interlock, "interlock"},    {FailureCode::Watchdog, "watchdog"},
            {FailureCode::SettleTimeout, "settle_timeout"}, {FailureCode::UnitPort, "unit_port"},
            {FailureCode::OperatorAbort, "operator_abort"}, {FailureCode::UnitFailed, "unit_failed"},
            {FailureCode::Database, "database"},      {FailureCode::Internal, "internal"}};
        for (const auto &[code, id] : ids) {
            QCOMPARE(toString(code), id);
            QVERIFY(failureCodeFromId(id) == code);
        }
        QVERIFY(!failureCodeFromId("verification"));
        QVERIFY(!failureCodeFromId(""));
    }

    void unplug_failsThatUnitOnly()
    {
        const RunSetup setup = setupFor(profileNamed("short"), 3);
        VirtualRigOptions o = rigOptions(5, 3);
        o.unplug_unit = 2;
        o.unplug_at_s = 15.0;
        VirtualRig rig(o);
        Outcome out;
        runOn(rig, setup, out);
        QVERIFY(out.report.status == RunStatus::Failed);
        QVERIFY(out.report.units[0].pass);
        QVERIFY(out.report.units[1].pass);
        QVERIFY(!out.report.units[2].pass);
        QVERIFY2(out.report.units[2].reasonText().find("vanished") != std::string::npos, out.report.units[2].reasonText().c_str());
        // The same as a code for the GUI, with the driver's words as the detail; the neighbours have none.
        QVERIFY(out.report.data[2].problem.kind == UnitProblem::Kind::Vanished);
        QVERIFY(out.report.data[0].problem.kind == UnitProblem::Kind::None);
        QVERIFY(out.report.data[1].problem.kind == UnitProblem::Kind::None);
        QVERIFY(!out.report.units[2].has_matrix);
        QVERIFY(out.report.table_stopped);
        // The unit's later windows are missing; its neighbours have all of them.
        QVERIFY(out.report.data[2].windows.size() < out.report.data[0].windows.size());
    }

    // A reader starved for 300 ms every 2 s: samples arrive late and in bursts,
    // but each is placed at its measurement time by the device clock, so no
    // sample of a ramp lands in a window and every unit still passes.
    void starvedReader_samplesPlacedByDeviceTime()
    {
        const RunSetup setup = setupFor(profileNamed("short"), 2);
        VirtualRigOptions o = rigOptions(9, 2);
        o.stall_every_s = 2.0;
        o.stall_s = 0.3;
        VirtualRig rig(o);
        Outcome out;
        runOn(rig, setup, out);
        QVERIFY2(out.report.status == RunStatus::Passed, out.report.message.c_str());
        for (int k = 0; k < 2; ++k) {
            const UnitAnalysis &a = out.report.units[std::size_t(k)];
            QVERIFY2(a.pass, a.reasonText().c_str());
            const Eigen::Matrix3d err = a.fit.M - out.truth[std::size_t(k)].M;
            QVERIFY2((err.array().abs() < 5 * a.fit.M_u.array()).all(), "M outside 5 u with a starved reader");
        }
    }

    void sampleClock_undoesArrivalDelay()
    {
        std::vector<ImuSample> s(200);
        for (int k = 0; k < 200; ++k) {
            s[std::size_t(k)].device_time_s = 100.0 + k * 1e-3;
            // 2 ms base latency; every 50th batch of samples arrives 400 ms late.
            const double delay = 2e-3 + ((k / 10) % 5 == 0 ? 0.4 : 0.0);
            s[std::size_t(k)].host_time_ns = std::int64_t((5.0 + k * 1e-3 + delay) * 1e9);
        }
        SampleClock clock;
        clock.correct(s);
        // The first ten arrive late; after the first timely sample, every sample sits at device time + (5 s - 100 s + 2 ms).
        for (int k = 10; k < 200; ++k)
            QVERIFY(std::abs(s[std::size_t(k)].host_time_ns - std::llround((5.0 + k * 1e-3 + 2e-3) * 1e9)) <= 1);
        // A restart (device time back to 0) starts the estimate again.
        std::vector<ImuSample> r(1);
        r[0].device_time_s = 0.5;
        r[0].host_time_ns = std::int64_t(300e9);
        clock.correct(r);
        QCOMPARE(r[0].host_time_ns, std::int64_t(300e9));
    }

    void duplicateSerial_refusedBeforeAnythingMoves()
    {
        RunSetup setup = setupFor(profileNamed("short"), 2);
        setup.units[1].serial = setup.units[0].serial;
        VirtualRig rig(rigOptions(1, 2));
        Outcome out;
        runOn(rig, setup, out);
        QVERIFY(out.report.status == RunStatus::Aborted);
        QCOMPARE(QString::fromStdString(toString(out.report.failure_codes.at(0))), QStringLiteral("config"));
        QCOMPARE(out.sink.begins, 0);
        QVERIFY(!rig.table().axis(0).in_motion);
        QVERIFY(out.stop_calls >= 1);
    }

    void profileBeyondStation_refusedNamingTheKey()
    {
        RunSetup setup = setupFor(profileNamed("short"), 1);
        setup.station.max_rate_dps = 80;  // the profile turns at 90
        VirtualRig rig(rigOptions(1, 1));
        RecordingSink sink;
        RunEngine engine(rig, rig, rig, rig, sink);
        try {
            engine.run(setup);
            QFAIL("no error");
        } catch (const PreconditionError &e) {
            QVERIFY2(std::string(e.what()).find("steps[0].rates_dps[0]: 90 deg/s is beyond the table's 80") != std::string::npos, e.what());
        }
        QCOMPARE(sink.begins, 0);
        QCOMPARE(rig.stopCalls(), 0);
    }
};

QTEST_GUILESS_MAIN(TstRunEngine)
#include "tst_run_engine.moc"
