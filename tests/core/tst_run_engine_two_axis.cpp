// The run engine on a two-axis table (core/run_engine_positioning.cpp) in
// simulated time: no prompt, positioning moves, the answers against the
// simulator's ground truth over seeded runs (coverage, residual, the skew-axis
// verification), the table's non-orthogonality declared and undeclared, and a
// fault on the outer axis stopping both.
#include "engine_test_support.h"

#include "imualign/core/errors.h"
#include "imualign/core/run_engine.h"
#include "imualign/core/units.h"
#include "imualign/core/virtual_rig.h"

#include <QtTest>

#include <cmath>

using namespace imualign;
using imualign::test::RecordingObserver;
using imualign::test::RecordingSink;
using imualign::test::trueResidualDeg;

namespace {

const Eigen::Vector3d kSkew = Eigen::Vector3d(1, 1, 0).normalized();

RunSetup twoAxisSetup(int units, double declared_arcsec = 0)
{
    RunSetup s;
    s.profile = loadProfile(IMUALIGN_PROFILE_DIR "/two-axis.json");
    s.station.max_rate_dps = 300;
    s.station.max_accel_dps2 = 200;
    s.station.imu_range_dps = 450;
    s.station.table_axes = 2;
    s.geometry = nominalTwoAxisGeometry(declared_arcsec);
    s.positioning.rate_dps = 90;
    s.positioning.accel_dps2 = 200;
    s.positioning.settle_s = 0.2;
    for (int k = 0; k < units; ++k)
        s.units.push_back(UnitSetup{k, "SN" + std::to_string(2000 + k), Eigen::Matrix3d::Identity()});
    return s;
}

VirtualRigOptions twoAxisRig(std::uint64_t seed, int units, double true_arcsec = 0)
{
    VirtualRigOptions o;
    o.units = units;
    o.unit.farm_seed = seed;
    o.table.seed = seed;
    o.geometry = nominalTwoAxisGeometry(true_arcsec);
    return o;
}

struct Run {
    RunReport report;
    RecordingSink sink;
    RecordingObserver observer;
    std::vector<ImuTruth> truth;
    int prompts = 0;
};

void runOn(VirtualRig &rig, const RunSetup &setup, Run &out)
{
    RunEngine engine(rig, rig, rig, rig, out.sink, &out.observer);
    out.report = engine.run(setup);
    out.prompts = rig.prompts();
    for (int k = 0; k < rig.units(); ++k)
        out.truth.push_back(rig.truth(k));
}

// The true residual of a verification direction after correction (deg), and
// the station's estimate of it in units of its uncertainty.
struct VerifyFigure {
    double estimate_deg = 0, true_deg = 0, u_deg = 0;
};
std::optional<VerifyFigure> skewFigure(const UnitAnalysis &a, const Eigen::Matrix3d &M_true)
{
    for (const VerificationAxis &v : a.verification) {
        const Eigen::Vector3d axis = v.residual.axis.normalized();
        if (std::abs(axis.dot(kSkew)) < 0.999)
            continue;
        VerifyFigure f;
        f.true_deg = test::trueVerificationResidualDeg(a.alignment.A, M_true, axis);
        f.estimate_deg = v.residual.misalignment_deg;
        f.u_deg = v.residual.misalignment_u_deg;
        return f;
    }
    return std::nullopt;
}

}  // namespace

class TstRunEngineTwoAxis : public QObject {
    Q_OBJECT
private slots:
    void twoAxisProfile_noPromptPositionsAndPasses()
    {
        const RunSetup setup = twoAxisSetup(4);
        VirtualRig rig(twoAxisRig(7, 4));
        Run out;
        runOn(rig, setup, out);
        QVERIFY2(out.report.status == RunStatus::Passed, out.report.message.c_str());
        QCOMPARE(out.prompts, 0);
        for (const EngineEvent &e : out.observer.events)
            QVERIFY(e.kind != EngineEvent::Kind::Prompt);
        int positioned = 0;
        for (const auto &[kind, text] : out.sink.events)
            positioned += kind == "positioned" ? 1 : 0;
        QCOMPARE(positioned, 4);  // +z (inner turns), +x, +y, [1,1,0] (outer turns)
        QVERIFY(out.report.table_stopped);
        QVERIFY(rig.stopCalls() >= 1);
        for (int k = 0; k < 4; ++k) {
            const UnitAnalysis &a = out.report.units[std::size_t(k)];
            QVERIFY2(a.pass, a.reasonText().c_str());
            QCOMPARE(int(a.verification.size()), 2);  // +z and the skew
            QVERIFY(skewFigure(a, out.truth[std::size_t(k)].M));
            QVERIFY(trueResidualDeg(out.truth[std::size_t(k)].M, a.alignment.A) <= 0.01);
        }
        // Both axes at rest after the run's stop.
        rig.sleepUntilNs(rig.nowNs() + 5'000'000'000);
        QVERIFY(std::abs(rig.table().axis(0).rate_dps) < 1e-9 && std::abs(rig.table().axis(1).rate_dps) < 1e-9);
        // The physical minimum counts the positioning moves (table_geometry.h,
        // tst_table_geometry counts them by hand): the table time cannot beat it.
        const std::vector<PlannedWindow> plan = expandProfile(setup.profile);
        const double turning = RunEngine::physicalMinimumS(setup.profile, plan, out.report.averaging);
        std::vector<TablePose> poses;
        for (const PlannedWindow &w : plan)
            poses.push_back(*poseFor(*setup.geometry, w.axis_fixture));
        const double moves = positioningMinimumS(poses, setup.positioning);
        QVERIFY(std::abs(moves - 3.2) < 1e-9);
        QVERIFY(std::abs(out.report.physical_minimum_s - (turning + moves)) < 1e-9);
        QVERIFY2(out.report.table_time_s >= out.report.physical_minimum_s,
                 qPrintable(QStringLiteral("%1 s vs %2 s").arg(out.report.table_time_s).arg(out.report.physical_minimum_s)));
        // The windows' Progress events carry their pose (what the operator view draws).
        int with_pose = 0;
        for (const EngineEvent &e : out.observer.events)
            if (e.kind == EngineEvent::Kind::Progress) {
                QVERIFY(e.pose);
                QVERIFY(e.pose->pose == poses[std::size_t(e.window)]);
                ++with_pose;
            }
        QCOMPARE(with_pose, int(plan.size()));
        qInfo("two-axis run: table time %.1f s, physical minimum %.1f s (positioning moves %.1f s)", out.report.table_time_s,
              out.report.physical_minimum_s, moves);
    }

    // The acceptance statistics on a few seeds (bench_two_axis runs 20).
    void seededRuns_coverageResidualAndSkewVerificationHonest()
    {
        const RunSetup setup = twoAxisSetup(4);
        int inside = 0, total = 0, skew_inside = 0, skew_total = 0;
        double worst_residual = 0, worst_skew_z = 0;
        for (std::uint64_t seed = 1; seed <= 5; ++seed) {
            VirtualRig rig(twoAxisRig(seed, 4));
            Run out;
            runOn(rig, setup, out);
            QVERIFY2(out.report.status == RunStatus::Passed, out.report.message.c_str());
            for (int k = 0; k < 4; ++k) {
                const UnitAnalysis &a = out.report.units[std::size_t(k)];
                const Eigen::Matrix3d &Mt = out.truth[std::size_t(k)].M;
                test::countInside95(a.fit.M, a.fit.M_u, Mt, inside, total);
                worst_residual = std::max(worst_residual, trueResidualDeg(Mt, a.alignment.A));
                const VerifyFigure f = *skewFigure(a, Mt);
                const double z = std::abs(f.estimate_deg - f.true_deg) / f.u_deg;
                worst_skew_z = std::max(worst_skew_z, z);
                ++skew_total;
                skew_inside += z <= 2 ? 1 : 0;
            }
        }
        const double coverage = double(inside) / total;
        qInfo("two-axis, 5 seeds x 4 units: %d of %d inside the 95 %% intervals (%.4f); worst true residual %.5f deg; "
              "skew verification within 2 u: %d of %d, worst %.2f u",
              inside, total, coverage, worst_residual, skew_inside, skew_total, worst_skew_z);
        QVERIFY2(coverage >= 0.90 && coverage <= 0.99, qPrintable(QString::number(coverage)));  // 180 elements: wider than the bench's 93-97 %
        QVERIFY2(worst_residual <= 0.01, qPrintable(QString::number(worst_residual)));
        QVERIFY(double(skew_inside) / skew_total >= 0.85);
        QVERIFY2(worst_skew_z <= 4, qPrintable(QString::number(worst_skew_z)));
    }

    // 30 arcsec between the axes: declared, the truth is recovered; left out,
    // the calibration absorbs it (the true residual grows to about 30 arcsec)
    // and only the skew verification, a direction no calibration window
    // contained, shows it: (sqrt(2) - 1) 30 arcsec = 0.0034 deg on every unit.
    void nonOrthogonality_declaredRecovered_undeclaredShownBySkewVerification()
    {
        double true_declared = 0, true_undeclared = 0, skew_declared = 0, skew_undeclared = 0, skew_truth_declared = 0;
        int n = 0;
        for (std::uint64_t seed = 1; seed <= 3; ++seed) {
            for (const bool declared : {true, false}) {
                VirtualRig rig(twoAxisRig(seed, 4, 30));
                Run out;
                runOn(rig, twoAxisSetup(4, declared ? 30 : 0), out);
                QVERIFY2(out.report.status == RunStatus::Passed, out.report.message.c_str());
                for (int k = 0; k < 4; ++k) {
                    const UnitAnalysis &a = out.report.units[std::size_t(k)];
                    const Eigen::Matrix3d &Mt = out.truth[std::size_t(k)].M;
                    const VerifyFigure f = *skewFigure(a, Mt);
                    (declared ? true_declared : true_undeclared) = std::max(declared ? true_declared : true_undeclared,
                                                                            trueResidualDeg(Mt, a.alignment.A));
                    (declared ? skew_declared : skew_undeclared) += f.estimate_deg;
                    if (declared) {
                        skew_truth_declared += f.true_deg;
                        ++n;
                    }
                }
            }
        }
        skew_declared /= n;
        skew_undeclared /= n;
        skew_truth_declared /= n;
        qInfo("30 arcsec: worst true residual declared %.5f deg, undeclared %.5f deg; mean skew verification residual "
              "declared %.5f deg (truth %.5f), undeclared %.5f deg",
              true_declared, true_undeclared, skew_declared, skew_truth_declared, skew_undeclared);
        QVERIFY(true_declared <= 0.005);
        QVERIFY(true_undeclared >= 0.007);  // 30 arcsec = 0.0083 deg, absorbed into M
        QVERIFY(skew_undeclared - skew_declared >= 0.002);
    }

    void outerAxisFault_stopsBothAxes()
    {
        const RunSetup setup = twoAxisSetup(2);
        VirtualRigOptions o = twoAxisRig(3, 2);
        o.drive_fault_after_s = 30;  // into the +x calibration: the outer axis turns
        o.drive_fault_axis = 0;
        VirtualRig rig(o);
        Run out;
        runOn(rig, setup, out);
        QVERIFY(out.report.status == RunStatus::Aborted);
        QCOMPARE(QString::fromStdString(toString(out.report.failure_codes.at(0))), QStringLiteral("table_fault"));
        QVERIFY2(out.report.message.find("outer axis") != std::string::npos, out.report.message.c_str());
        QVERIFY(rig.stopCalls() >= 1);
        QVERIFY(out.report.units.empty());
        rig.sleepUntilNs(rig.nowNs() + 5'000'000'000);
        for (int axis = 0; axis < 2; ++axis) {
            QVERIFY(std::abs(rig.table().axis(axis).rate_dps) < 1e-9);
            QVERIFY(rig.table().axis(axis).mode == AxisMode::Idle);
        }
    }

    // The controller's watchdog (the virtual rig sends no heartbeat): the
    // watchdog of the held axis ends the run as that of the turning one would.
    void watchdog_onEitherAxisEndsTheRun()
    {
        VirtualRigOptions o = twoAxisRig(3, 2);
        o.table.watchdog_timeout_s = 2;  // no command for 2 s: the +--+ windows at one rate
        VirtualRig rig(o);
        Run out;
        runOn(rig, twoAxisSetup(2), out);
        QVERIFY(out.report.status == RunStatus::Aborted);
        QCOMPARE(QString::fromStdString(toString(out.report.failure_codes.at(0))), QStringLiteral("watchdog"));
        QVERIFY2(out.report.message.find("outer axis: the controller's watchdog") != std::string::npos ||
                     out.report.message.find("inner axis: the controller's watchdog") != std::string::npos,
                 out.report.message.c_str());
        QVERIFY(out.report.table_stopped);
        rig.sleepUntilNs(rig.nowNs() + 5'000'000'000);
        QVERIFY(std::abs(rig.table().axis(0).rate_dps) < 1e-9 && std::abs(rig.table().axis(1).rate_dps) < 1e-9);
    }

    void unreachableAxis_refusedBeforeAnythingMoves()
    {
        RunSetup setup = twoAxisSetup(2);
        setup.profile.steps.back().axis_fixture = Eigen::Vector3d(1, 1, 1).normalized();
        setup.profile.steps.back().axis = fixtureAxisText(setup.profile.steps.back().axis_fixture);
        VirtualRig rig(twoAxisRig(3, 2));
        RecordingSink sink;
        RunEngine engine(rig, rig, rig, rig, sink);
        try {
            engine.run(setup);
            QFAIL("accepted");
        } catch (const PreconditionError &e) {
            QVERIFY2(std::string(e.what()).find("steps[4].axis: [0.5774, 0.5774, 0.5774] is out of this table's reach") != std::string::npos,
                     e.what());
        }
        QCOMPARE(sink.begins, 0);
        QCOMPARE(rig.table().axis(0).mode, AxisMode::Idle);
    }
};

QTEST_GUILESS_MAIN(TstRunEngineTwoAxis)
#include "tst_run_engine_two_axis.moc"
