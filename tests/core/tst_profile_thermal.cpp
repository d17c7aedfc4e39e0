// A profile's "thermal" section (issue 21, docs/chamber.md): the shipped
// thermal profile, strict parsing with errors naming the key, the rules
// between set points, and validation against the station's chamber.
#include "imualign/core/errors.h"
#include "imualign/core/profile.h"

#include <QFile>
#include <QtTest>

using namespace imualign;

namespace {

std::string thermalText()
{
    QFile f(QStringLiteral(IMUALIGN_PROFILE_DIR "/thermal.json"));
    if (!f.open(QIODevice::ReadOnly))
        throw std::runtime_error("cannot read thermal.json");
    return f.readAll().toStdString();
}

// edits: from, to, from, to ... applied in order; each `from` must be there.
std::string edited(std::string text, const QStringList &edits)
{
    for (qsizetype k = 0; k + 1 < edits.size(); k += 2) {
        const std::string from = edits[k].toStdString(), to = edits[k + 1].toStdString();
        const auto at = text.find(from);
        if (at == std::string::npos)
            throw std::logic_error("test edit: '" + from + "' not in the profile");
        text.replace(at, from.size(), to);
    }
    return text;
}

// resources/stations/sim-thermal.json's table and chamber.
StationCapabilities thermalStation()
{
    StationCapabilities s;
    s.max_rate_dps = 300;
    s.max_accel_dps2 = 200;
    s.imu_range_dps = 450;
    s.chamber = StationCapabilities::Chamber{-40, 85, 5, true};
    return s;
}

}  // namespace

class TstProfileThermal : public QObject {
    Q_OBJECT
private slots:
    void shippedThermalProfile_parsesIntoThePlan()
    {
        const Profile p = loadProfile(IMUALIGN_PROFILE_DIR "/thermal.json");
        QVERIFY(p.thermal);
        const ThermalPlan &t = *p.thermal;
        QCOMPARE(int(t.set_points.size()), 5);
        const double expected[] = {-40, -10, 25, 55, 85};
        for (int i = 0; i < 5; ++i) {
            QCOMPARE(t.set_points[std::size_t(i)].set_point_c, expected[i]);
            QCOMPARE(t.set_points[std::size_t(i)].held_out, i == 3);
            QVERIFY(!t.set_points[std::size_t(i)].soak);
        }
        QCOMPARE(t.model_order, 2);
        QCOMPARE(t.reference_index, 2);
        QCOMPARE(t.ramp_c_per_min, 3.0);
        QCOMPARE(t.soak.chamber_tolerance_c, 1.0);
        QCOMPARE(t.soak.unit_rate_limit_c_per_min, 0.1);
        QCOMPARE(t.soak.rate_window_s, 120.0);
        QCOMPARE(t.soak.stable_for_s, 300.0);
        QCOMPARE(t.soak.timeout_s, 7200.0);
        QCOMPARE(t.soak.unit_chamber_limit_c, 3.0);
        QCOMPARE(t.max_held_out_residual_deg, 0.01);
        QCOMPARE(t.max_held_out_bias_sigma, 3.0);
        // The rate steps are the default profile's.
        const Profile d = loadProfile(IMUALIGN_PROFILE_DIR "/default.json");
        QCOMPARE(p.steps.size(), d.steps.size());
        QCOMPARE(expandProfile(p).size(), expandProfile(d).size());
        QVERIFY(!d.thermal);
        const auto problems = validateProfile(p, thermalStation());
        QVERIFY2(problems.empty(), problems.empty() ? "" : problems.front().c_str());
    }

    void setPointSoak_overridesThePlansRuleFieldByField()
    {
        const Profile p = parseProfile(
            edited(thermalText(), {R"({"set_point_c": -40})", R"({"set_point_c": -40, "soak": {"timeout_s": 9000, "stable_for_s": 600}})"}), "src");
        const ThermalSetPoint &sp = p.thermal->set_points[0];
        QVERIFY(sp.soak);
        QCOMPARE(sp.soak->timeout_s, 9000.0);
        QCOMPARE(sp.soak->stable_for_s, 600.0);
        QCOMPARE(sp.soak->rate_window_s, 120.0);  // from the plan's rule
        QCOMPARE(sp.soak->unit_chamber_limit_c, 3.0);
    }

    void minimalSection_takesTheDocumentedDefaults()
    {
        const std::string text = edited(thermalText(), {R"("ramp_c_per_min": 3,)", "", R"("model_order": 2,)", "",
                                                        R"("reference_set_point_c": 25,)", ""});
        const std::string minimal = text.substr(0, text.find("\"soak\"")) + "\"model_order\": 1}\n}\n";
        const ThermalPlan t = *parseProfile(minimal, "src").thermal;
        QCOMPARE(t.ramp_c_per_min, 0.0);
        QCOMPARE(t.model_order, 1);
        QCOMPARE(t.reference_index, -1);
        QCOMPARE(t.soak.stable_for_s, SoakRule{}.stable_for_s);
        QCOMPARE(t.max_held_out_residual_deg, ThermalPlan{}.max_held_out_residual_deg);
    }

    void badThermalSection_errorNamesTheKey_data()
    {
        QTest::addColumn<QStringList>("edits");
        QTest::addColumn<QString>("message");
        const QString fit = R"({"set_point_c": 55, "held_out": true})";
        QTest::newRow("unknown key") << QStringList{R"("model_order": 2)", R"("model_order": 2, "order": 2)"} << "src.thermal.order: unknown key";
        QTest::newRow("wrong type") << QStringList{R"({"set_point_c": -10})", R"({"set_point_c": "-10"})"}
                                    << "src.thermal.set_points[1].set_point_c: must be a number";
        QTest::newRow("out of domain") << QStringList{R"({"set_point_c": 25})", R"({"set_point_c": 250})"}
                                       << "src.thermal.set_points[2].set_point_c: 250 is outside [-100, 200]";
        QTest::newRow("not an object") << QStringList{R"({"set_point_c": -40})", "-40"} << "src.thermal.set_points[0]: must be an object";
        QTest::newRow("unknown set point key") << QStringList{R"({"set_point_c": 85})", R"({"set_point_c": 85, "hold": 1})"}
                                               << "src.thermal.set_points[4].hold: unknown key";
        QTest::newRow("same temperature twice") << QStringList{R"({"set_point_c": 85})", R"({"set_point_c": 25.5})"}
                                                << "src.thermal.set_points[4].set_point_c: 25.5 C is within 1 C of set_points[2] (25 C)";
        QTest::newRow("two held out") << QStringList{R"({"set_point_c": -10})", R"({"set_point_c": -10, "held_out": true})"}
                                      << "src.thermal.set_points[3].held_out: only one set point may be held out (set_points[1] is)";
        QTest::newRow("held out outside the fit")
            << QStringList{fit, R"({"set_point_c": 55})", R"({"set_point_c": 85})", R"({"set_point_c": 85, "held_out": true})"}
            << "src.thermal.set_points[4].set_point_c: the held-out 85 C must lie inside the fitted range -40 C .. 55 C";
        QTest::newRow("held_out not a flag") << QStringList{R"("held_out": true)", R"("held_out": 1)"}
                                             << "src.thermal.set_points[3].held_out: must be true or false";
        QTest::newRow("too few for the order") << QStringList{R"({"set_point_c": -10},)", "", R"("model_order": 2)", R"("model_order": 3)"}
                                               << "src.thermal.set_points: 3 fitted set points cannot determine a model of order 3 (needs at least 4)";
        QTest::newRow("order beyond 3") << QStringList{R"("model_order": 2)", R"("model_order": 4)"}
                                        << "src.thermal.model_order: 4 is outside [0, 3]";
        QTest::newRow("order not whole") << QStringList{R"("model_order": 2)", R"("model_order": 1.5)"}
                                         << "src.thermal.model_order: must be a whole number";
        QTest::newRow("negative ramp") << QStringList{R"("ramp_c_per_min": 3)", R"("ramp_c_per_min": -1)"}
                                       << "src.thermal.ramp_c_per_min: -1 is outside [0, 100]";
        QTest::newRow("timeout not beyond stable") << QStringList{R"("timeout_s": 7200)", R"("timeout_s": 200)"}
                                                   << "src.thermal.soak.timeout_s: 200 s must exceed stable_for_s (300 s)";
        QTest::newRow("zero tolerance") << QStringList{R"("chamber_tolerance_c": 1.0)", R"("chamber_tolerance_c": 0)"}
                                        << "src.thermal.soak.chamber_tolerance_c: 0 is outside [0.01, 50]";
        QTest::newRow("set point soak key") << QStringList{R"({"set_point_c": 85})", R"({"set_point_c": 85, "soak": {"stable_s": 1}})"}
                                            << "src.thermal.set_points[4].soak.stable_s: unknown key";
        QTest::newRow("set point soak rule") << QStringList{R"({"set_point_c": 85})", R"({"set_point_c": 85, "soak": {"timeout_s": 100}})"}
                                             << "src.thermal.set_points[4].soak.timeout_s: 100 s must exceed stable_for_s (300 s)";
        QTest::newRow("reference not a set point") << QStringList{R"("reference_set_point_c": 25)", R"("reference_set_point_c": 20)"}
                                                   << "src.thermal.reference_set_point_c: 20 C is not one of the set points";
        QTest::newRow("reference held out") << QStringList{R"("reference_set_point_c": 25)", R"("reference_set_point_c": 55)"}
                                            << "src.thermal.reference_set_point_c: 55 C is the held-out set point";
        QTest::newRow("limits key") << QStringList{R"("max_bias_sigma": 3.0)", R"("max_bias_sigma": 3.0, "max_bias": 1)"}
                                    << "src.thermal.held_out_limits.max_bias: unknown key";
        QTest::newRow("thermal not an object") << QStringList{R"("thermal": {)", R"("thermal": 1, "x": {)"} << "src.thermal: must be an object";
    }
    void badThermalSection_errorNamesTheKey()
    {
        QFETCH(QStringList, edits);
        QFETCH(QString, message);
        try {
            parseProfile(edited(thermalText(), edits), "src");
            QFAIL("accepted");
        } catch (const PreconditionError &e) {
            QVERIFY2(QString::fromUtf8(e.what()).startsWith(message), e.what());
        }
    }

    void againstTheStationsChamber_problemsNameTheKey_data()
    {
        QTest::addColumn<QStringList>("edits");
        QTest::addColumn<double>("min_c");
        QTest::addColumn<double>("max_c");
        QTest::addColumn<double>("max_ramp");
        QTest::addColumn<bool>("chamber");
        QTest::addColumn<int>("count");
        QTest::addColumn<QString>("problem");
        QTest::newRow("no chamber") << QStringList{} << -40.0 << 85.0 << 5.0 << false << 1
                                    << "thermal: a thermal profile needs a temperature chamber, and this station has none";
        QTest::newRow("too cold") << QStringList{} << -20.0 << 85.0 << 5.0 << true << 1
                                  << "thermal.set_points[0].set_point_c: -40 C is outside the chamber's set-point range -20 C .. 85 C";
        QTest::newRow("too hot") << QStringList{} << -40.0 << 70.0 << 5.0 << true << 1
                                 << "thermal.set_points[4].set_point_c: 85 C is outside the chamber's set-point range -40 C .. 70 C";
        QTest::newRow("ramp too fast") << QStringList{} << -40.0 << 85.0 << 2.0 << true << 1
                                       << "thermal.ramp_c_per_min: 3 C/min is beyond the chamber's 2 C/min";
        QTest::newRow("no ramp register") << QStringList{} << -40.0 << 85.0 << 0.0 << true << 1
                                          << "thermal.ramp_c_per_min: 3 C/min: this station's chamber takes no ramp rate";
        QTest::newRow("timeout shorter than the ramp")
            << QStringList{R"("timeout_s": 7200)", R"("timeout_s": 400)"} << -40.0 << 85.0 << 5.0 << true << 4  // every step after the first
            << "thermal.soak.timeout_s: 400 s is shorter than the ramp from -40 C (600 s at 3 C/min) plus stable_for_s (300 s) of "
               "thermal.set_points[1]";
    }
    void againstTheStationsChamber_problemsNameTheKey()
    {
        QFETCH(QStringList, edits);
        QFETCH(double, min_c);
        QFETCH(double, max_c);
        QFETCH(double, max_ramp);
        QFETCH(bool, chamber);
        QFETCH(int, count);
        QFETCH(QString, problem);
        const Profile p = parseProfile(edited(thermalText(), edits), "src");
        StationCapabilities st = thermalStation();
        st.chamber = StationCapabilities::Chamber{min_c, max_c, max_ramp, true};
        if (!chamber)
            st.chamber.reset();
        const std::vector<std::string> problems = validateProfile(p, st);
        QCOMPARE(int(problems.size()), count);
        QVERIFY2(QString::fromStdString(problems.front()).startsWith(problem), problems.front().c_str());
    }

    void fasterChamberTime_shortensTheRampInStationTime()
    {
        // A simulated chamber 10x faster: the 600 s ramp from -40 to -10 C takes 60 s of the station's clock.
        const Profile p = parseProfile(edited(thermalText(), {R"("timeout_s": 7200)", R"("timeout_s": 400)"}), "src");
        StationCapabilities st = thermalStation();
        QCOMPARE(int(validateProfile(p, st).size()), 4);
        st.chamber->time_scale = 10;
        const auto problems = validateProfile(p, st);
        QVERIFY2(problems.empty(), problems.empty() ? "" : problems.front().c_str());
    }
    void rateOnlyProfile_needsNoChamber()
    {
        const Profile p = loadProfile(IMUALIGN_PROFILE_DIR "/short.json");
        QVERIFY(!p.thermal);
        StationCapabilities st = thermalStation();
        st.chamber.reset();
        QVERIFY(validateProfile(p, st).empty());
    }
};

QTEST_APPLESS_MAIN(TstProfileThermal)
#include "tst_profile_thermal.moc"
