// A unit's typed limit checks (core/limit_check.h) and the verdict derived
// from them: stable ids in a fixed order, the operator's sentences worded from
// the checks, the same pass/fail as the limits say; and the averaging
// decision's whole-revolutions flag.
#include "engine_test_support.h"

#include "imualign/core/limit_check.h"
#include "imualign/core/planner.h"
#include "imualign/core/run_analysis.h"
#include "imualign/core/run_engine.h"
#include "imualign/core/units.h"
#include "imualign/core/virtual_rig.h"

#include <QtTest>

#include <cmath>

using namespace imualign;

namespace {

const std::vector<std::string> kMatrixIds = {
    "misalignment_xy_deg", "misalignment_xz_deg", "scale_error_x_ppm", "misalignment_yx_deg", "misalignment_yz_deg",
    "scale_error_y_ppm",   "misalignment_zx_deg", "misalignment_zy_deg", "scale_error_z_ppm", "misalignment_uncertainty_deg"};

std::vector<std::string> idsOf(const UnitAnalysis &a)
{
    std::vector<std::string> ids;
    for (const LimitCheck &c : a.checks)
        ids.push_back(c.id);
    return ids;
}

const LimitCheck *find(const UnitAnalysis &a, const std::string &id)
{
    for (const LimitCheck &c : a.checks)
        if (c.id == id)
            return &c;
    return nullptr;
}

RunReport runShort(int units, VirtualRigOptions o)
{
    RunSetup s;
    s.profile = loadProfile(std::string(IMUALIGN_PROFILE_DIR) + "/short.json");
    s.station.max_rate_dps = 300;
    s.station.max_accel_dps2 = 200;
    s.station.imu_range_dps = 450;
    for (int k = 0; k < units; ++k)
        s.units.push_back(UnitSetup{k, "SN" + std::to_string(2000 + k), Eigen::Matrix3d::Identity()});
    o.units = units;
    VirtualRig rig(o);
    test::RecordingSink sink;
    RunEngine engine(rig, rig, rig, rig, sink);
    return engine.run(s);
}

}  // namespace

class TstUnitAnalysis : public QObject {
    Q_OBJECT
private slots:
    void passingUnit_everyCheckPassesWithStableIdsInOrder()
    {
        VirtualRigOptions o;
        o.unit.farm_seed = 7;
        o.table.seed = 7;
        const RunReport r = runShort(2, o);
        QVERIFY2(r.status == RunStatus::Passed, r.message.c_str());
        std::vector<std::string> expected = {"dropped_fraction", "saturated_samples"};
        expected.insert(expected.end(), kMatrixIds.begin(), kMatrixIds.end());
        expected.insert(expected.end(), {"residual_misalignment_deg", "residual_scale_error_ppm"});
        for (const UnitAnalysis &a : r.units) {
            QCOMPARE(idsOf(a), expected);
            for (const LimitCheck &c : a.checks)
                QVERIFY2(c.passed, c.id.c_str());
            // The checks carry the analysis' own numbers and the profile's limits.
            QCOMPARE(find(a, "residual_misalignment_deg")->value, *a.residual_misalignment_deg);
            QCOMPARE(find(a, "residual_misalignment_deg")->u, *a.residual_misalignment_u_deg);
            QCOMPARE(find(a, "residual_misalignment_deg")->unit, std::string("deg"));
            QCOMPARE(find(a, "misalignment_yz_deg")->value, a.decomposition.phi_deg(1, 2));
            QCOMPARE(find(a, "misalignment_yz_deg")->u, a.decomposition.phi_u_deg(1, 2));
            QCOMPARE(find(a, "scale_error_z_ppm")->value, a.decomposition.scale_error_ppm[2]);
            QCOMPARE(find(a, "misalignment_uncertainty_deg")->value, a.max_angle_u_deg);
            QCOMPARE(find(a, "dropped_fraction")->value, a.dropped_fraction);
            QCOMPARE(find(a, "dropped_fraction")->limit, 0.001);  // short.json limits
            QVERIFY(a.reasons.empty());
            QVERIFY(a.run_problems.empty() && a.fit_problem.empty());
        }
    }

    // The verdict derives from the checks: every failed check's sentence is a
    // reason, in check order, and nothing else is.
    void outOfSpecUnit_reasonsAreTheFailedChecksWorded()
    {
        VirtualRigOptions o;
        o.unit.farm_seed = 11;
        o.table.seed = 11;
        o.misalign_unit = 1;
        o.misalign_unit_deg = 4.0;
        const RunReport r = runShort(2, o);
        QVERIFY(r.status == RunStatus::Failed);
        const UnitAnalysis &bad = r.units[1];
        QVERIFY(!bad.pass);
        std::vector<std::string> worded;
        for (const LimitCheck &c : bad.checks)
            if (!c.passed)
                worded.push_back(failureText(c));
        QVERIFY(!worded.empty());
        QCOMPARE(bad.reasons, worded);
        int misalignment_failures = 0;
        for (const LimitCheck &c : bad.checks)
            if (!c.passed && c.id.starts_with("misalignment_") && c.id != "misalignment_uncertainty_deg") {
                ++misalignment_failures;
                QVERIFY(std::abs(c.value) > c.limit);
            }
        QVERIFY(misalignment_failures >= 1);
        QVERIFY(r.units[0].pass);
    }

    void unitFailedDuringRun_streamChecksOnlyAndItsFailureFirst()
    {
        UnitRunData d;
        d.slot = 3;
        d.serial = "SN3";
        d.failure = "the unit vanished";
        d.averaging_failure = "gyro x noise floor too high";
        d.frames_ok = 990;
        d.dropped_frames = 10;
        ProfileLimits limits;
        limits.max_dropped_fraction = 0.001;
        const UnitAnalysis a = analyzeUnit(d, limits);
        QVERIFY(!a.pass);
        QVERIFY(!a.has_matrix);
        QCOMPARE(idsOf(a), (std::vector<std::string>{"dropped_fraction", "saturated_samples"}));
        QCOMPARE(a.reasons, (std::vector<std::string>{"the unit vanished", "averaging: gyro x noise floor too high",
                                                      "dropped frames 0.01 of the stream is above the limit 0.001"}));
    }

    void noCalibrationWindows_fitProblemAfterTheStreamChecks()
    {
        UnitRunData d;
        d.frames_ok = 100;
        const UnitAnalysis a = analyzeUnit(d, ProfileLimits{});
        QVERIFY(!a.pass);
        QVERIFY(!a.has_matrix);
        QCOMPARE(idsOf(a), (std::vector<std::string>{"dropped_fraction", "saturated_samples"}));
        QCOMPARE(int(a.reasons.size()), 1);
        QVERIFY2(a.reasons[0].starts_with("no alignment matrix: "), a.reasons[0].c_str());
        QCOMPARE(a.reasons[0], a.fit_problem);
    }

    // The operator's sentences, as the verdict always worded them.
    void failureText_wordsEachCheck_data()
    {
        QTest::addColumn<QString>("id");
        QTest::addColumn<double>("value");
        QTest::addColumn<double>("limit");
        QTest::addColumn<QString>("text");
        QTest::newRow("dropped") << "dropped_fraction" << 0.25 << 0.001 << "dropped frames 0.25 of the stream is above the limit 0.001";
        QTest::newRow("saturated") << "saturated_samples" << 12.0 << 0.0 << "12 saturated samples in the averaging windows";
        QTest::newRow("phi") << "misalignment_zx_deg" << -2.5 << 2.0 << "out of spec: misalignment phi_zx -2.5000 deg is beyond 2 deg";
        QTest::newRow("scale") << "scale_error_y_ppm" << 25000.4 << 20000.0 << "out of spec: scale error of gyro y 25000 ppm is beyond 20000 ppm";
        QTest::newRow("uncertainty") << "misalignment_uncertainty_deg" << 0.0075 << 0.005
                                     << "uncertainty 0.0075 deg of a misalignment angle is above 0.005 deg";
        QTest::newRow("residual") << "residual_misalignment_deg" << 0.03 << 0.02
                                  << "verification: residual misalignment 0.0300 deg is above 0.02 deg";
        QTest::newRow("residual scale") << "residual_scale_error_ppm" << -612.0 << 500.0
                                        << "verification: residual scale error -612 ppm is above 500 ppm";
    }
    void failureText_wordsEachCheck()
    {
        QFETCH(QString, id);
        QFETCH(double, value);
        QFETCH(double, limit);
        QFETCH(QString, text);
        const LimitCheck c = limitCheck(id.toStdString(), value, 0, limit, "x", true);
        QVERIFY(!c.passed);
        QCOMPARE(QString::fromStdString(failureText(c)), text);
    }

    void limitCheck_beyondFailsAtOrBelowPasses()
    {
        QVERIFY(limitCheck("a", 0.02, 0, 0.02, "deg", false).passed);
        QVERIFY(!limitCheck("a", 0.0200001, 0, 0.02, "deg", false).passed);
        QVERIFY(limitCheck("a", -5, 0, 0.02, "deg", false).passed);  // signed: only above fails
        QVERIFY(!limitCheck("a", -5, 0, 0.02, "deg", true).passed);  // magnitude
        QVERIFY(limitCheck("a", std::nan(""), 0, 0.02, "deg", true).passed);  // as the verdict always did
    }

    // windowAveragingS rounds a step's own fixed time by the decision's flag,
    // not by its words.
    void averagingDecision_roundingCarriedByTheFlag()
    {
        Profile p = loadProfile(std::string(IMUALIGN_PROFILE_DIR) + "/short.json");
        p.averaging.mode = AveragingSpec::Mode::Fixed;
        p.averaging.time_s = 0.5;
        p.averaging.whole_revolutions = true;
        std::vector<PlannedWindow> plan = expandProfile(p);
        AveragingDecision d = decideAveraging(p, plan, {});
        QCOMPARE(d.whole_revolutions.size(), d.rates_dps.size());
        QVERIFY(d.whole_revolutions[0]);
        PlannedWindow w = plan[0];
        w.fixed_averaging_s = 1.0;
        QCOMPARE(windowAveragingS(w, d), roundUpToWholeRevolutionsS(1.0, std::abs(w.rate_dps)));
        d.whole_revolutions.assign(d.rates_dps.size(), false);  // the basis text still says "whole revolutions"
        QVERIFY(d.basis[0].find("whole revolutions") != std::string::npos);
        QCOMPARE(windowAveragingS(w, d), 1.0);
    }

    // The station's latitude: the Earth-rate term of a window of not-whole
    // revolutions uses the horizontal component Omega_E cos(lat), which turns
    // with the table; without a latitude the full Omega_E bounds it.
    void latitude_horizontalEarthTermShrinks()
    {
        const double omega = units::dphToDps(units::kEarthRateDph);
        QCOMPARE(horizontalEarthRateDps(std::nullopt), omega);
        QVERIFY(std::abs(horizontalEarthRateDps(45.0) - omega / std::sqrt(2.0)) < 1e-15);
        QVERIFY(std::abs(horizontalEarthRateDps(-60.0) - omega / 2) < 1e-15);
        QVERIFY(horizontalEarthRateDps(90.0) < 1e-18);  // at the pole it is all along the axis
        WindowStats w;
        w.commanded_rate_dps = 90;  // a quarter revolution in 1 s: most of it stays
        w.t_start_ns = 0;
        w.t_end_ns = 1'000'000'000;
        w.samples = 1000;
        const Eigen::Vector3d axis(0, 0, 1);
        const Eigen::Vector3d bound = windowMeanUncertainty(w, nullptr, axis);
        const Eigen::Vector3d at45 = windowMeanUncertainty(w, nullptr, axis, 45.0);
        QVERIFY(bound.x() > 0);
        QVERIFY(std::abs(at45.x() * at45.x() / (bound.x() * bound.x()) - 0.5) < 1e-12);  // half the variance
        QCOMPARE(at45.z(), 0.0);  // along the axis: cancelled by the +/- windows
    }
};

QTEST_GUILESS_MAIN(TstUnitAnalysis)
#include "tst_unit_analysis.moc"
