// `imualign analyze` of a thermal run (issues 21 and 17): a whole thermal run
// made by the real engine in simulated time (the virtual rig's chamber and
// IMUs), recorded by the station's own sink (StationSink: recordings and
// run.json) into a results store on disk (SQLite); then the real `imualign`
// executable recomputes the run folder. The complete run: the same verdicts,
// per-temperature estimates, models M(T), bias(T), held-out check and sensor
// check as the store holds. The run folder as a SIGKILL after the first set
// point leaves it (copied at that moment): no PASS, the set points not
// measured named. And the run's chamber totals in `db history`.
#include "cli_runner.h"

#include "imualign/core/profile.h"
#include "imualign/core/run_engine.h"
#include "imualign/core/virtual_rig.h"
#include "imualign/db/exports.h"
#include "imualign/db/run_sink.h"
#include "imualign/db/sqlite_store.h"
#include "imualign/devices/port_adapters.h"
#include "imualign/station/station_sink.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <limits>
#include <optional>

using namespace imualign;
using imualign::test::CliRun;
using imualign::test::runCli;

namespace {

const QString kProfile = QStringLiteral(IMUALIGN_TEST_DATA "/thermal-analyze-short.json");

// The rig's samples to the engine, each batch appended to the unit's recording
// as it is handed out (what ReaderSamplePort does for the station's readers).
class RecordingRig final : public SamplePort, public devices::SampleRecorder {
public:
    explicit RecordingRig(VirtualRig &rig) : rig_(rig), writers_(std::size_t(rig.units()), nullptr) {}
    int units() const override { return rig_.units(); }
    void take(int unit, std::vector<ImuSample> &out) override
    {
        std::vector<ImuSample> batch;
        rig_.take(unit, batch);
        if (devices::RecordingWriter *w = writers_[std::size_t(unit)]; w && !batch.empty())
            w->append(batch, rig_.health(unit).counters);
        out.insert(out.end(), batch.begin(), batch.end());
    }
    UnitHealth health(int unit) const override { return rig_.health(unit); }
    void setDraining(bool on) override { rig_.setDraining(on); }
    void record(int unit, devices::RecordingWriter *writer) override { writers_[std::size_t(unit)] = writer; }

private:
    VirtualRig &rig_;
    std::vector<devices::RecordingWriter *> writers_;
};

// Copies the run folder when the soak of set point `step` begins: the files
// as a SIGKILL at that moment leaves them (everything before is written).
class SnapshotAtSoak final : public RunObserver {
public:
    SnapshotAtSoak(int step, QString to) : step_(step), to_(std::move(to)) {}
    QString from;
    bool taken = false;
    void onEvent(const EngineEvent &e) override
    {
        if (taken || e.kind != EngineEvent::Kind::Soak || e.thermal_step != step_)
            return;
        QDir().mkpath(to_);
        for (const QString &f : QDir(from).entryList(QDir::Files))
            QFile::copy(QDir(from).filePath(f), QDir(to_).filePath(f));
        taken = true;
    }

private:
    int step_;
    QString to_;
};

VirtualRigOptions rigOptions()
{
    VirtualRigOptions o;
    o.units = 2;
    o.unit.farm_seed = 2104;
    o.table.seed = 2104;
    o.latitude_deg = std::numeric_limits<double>::quiet_NaN();
    o.unit.rate_hz = 200;
    o.unit.noise.bias_instability_dph = 0;
    o.unit.max_M_per_c = 5e-5;  // linear in T: the profile fits order 1
    o.unit.max_M_per_c2 = 0;
    o.unit.max_bias_per_c_dps = 1e-3;
    o.unit.max_bias_per_c2_dps = 0;
    ChamberModelParams c;
    c.ambient_c = 23;
    c.air_tau_s = 8;
    c.unit_tau_s = {25};
    o.chamber = c;
    return o;
}

QByteArray fileBytes(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// Every number of `b` within 1e-7 (relative) of `a`'s, every other value
// equal. (The recording keeps a sample's temperature as float32: the mean
// temperatures, and the model's t_ref_c, t_scale_c and range from them, agree
// to about 1e-8 relative; every other number of a thermal record agreed to
// better than 1e-9 when this test was written.)
bool sameJson(const QJsonValue &a, const QJsonValue &b, const QString &where, QString *why)
{
    if (a.isDouble() && b.isDouble()) {
        const double x = a.toDouble(), y = b.toDouble();
        if (std::abs(x - y) <= 1e-7 * std::max(1.0, std::abs(x)))
            return true;
        *why = QStringLiteral("%1: %2 vs %3").arg(where).arg(x, 0, 'g', 17).arg(y, 0, 'g', 17);
        return false;
    }
    if (a.isObject() && b.isObject()) {
        const QJsonObject oa = a.toObject(), ob = b.toObject();
        if (oa.keys() != ob.keys()) {
            *why = QStringLiteral("%1: keys differ").arg(where);
            return false;
        }
        for (const QString &k : oa.keys())
            if (!sameJson(oa.value(k), ob.value(k), where + QLatin1Char('.') + k, why))
                return false;
        return true;
    }
    if (a.isArray() && b.isArray()) {
        const QJsonArray xa = a.toArray(), xb = b.toArray();
        if (xa.size() != xb.size()) {
            *why = QStringLiteral("%1: %2 vs %3 elements").arg(where).arg(xa.size()).arg(xb.size());
            return false;
        }
        for (qsizetype i = 0; i < xa.size(); ++i)
            if (!sameJson(xa[i], xb[i], QStringLiteral("%1[%2]").arg(where).arg(i), why))
                return false;
        return true;
    }
    if (a != b)
        *why = QStringLiteral("%1: differs").arg(where);
    return a == b;
}

}  // namespace

class TstCliAnalyzeThermal : public QObject {
    Q_OBJECT

    QTemporaryDir tmp_;
    QString db_, run_dir_, cut_dir_;
    RunReport report_;
    std::optional<db::RunDetails> stored_;

private slots:
    // One thermal run, recorded as the station records it.
    void initTestCase()
    {
        QVERIFY(tmp_.isValid());
        db_ = tmp_.filePath(QStringLiteral("results.sqlite"));
        const QByteArray profile_text = fileBytes(kProfile);
        QVERIFY(!profile_text.isEmpty());
        RunSetup setup;
        setup.profile = parseProfile(profile_text.toStdString(), kProfile.toStdString());
        setup.station.max_rate_dps = 300;
        setup.station.max_accel_dps2 = 200;
        setup.station.imu_range_dps = 450;
        setup.station.latitude_deg = 90.0;  // the rig leaves Earth rate out
        setup.station.chamber = StationCapabilities::Chamber{-45, 90, 5, true};
        for (int k = 0; k < 2; ++k)
            setup.units.push_back(UnitSetup{k, "TA" + std::to_string(100 + k), Eigen::Matrix3d::Identity()});

        db::SqliteStore store({db_});
        db::RunHeader header;
        header.uuid = QStringLiteral("6b0c1d3e-21a1-4c17-9f00-000000002104");
        header.station_id = QStringLiteral("st-analyze");
        header.fixture_id = QStringLiteral("fx-2");
        header.fixture_slots = 2;
        header.operator_name = QStringLiteral("tester");
        header.software_version = QStringLiteral("test");
        header.source_revision = QStringLiteral("test");
        header.station_config_sha256 = QString(64, QLatin1Char('c'));
        std::vector<db::RawDataRef> raw;
        db::StoreRunSink store_sink(store, header, [&raw] { return raw; });
        devices::RunManifest manifest;
        manifest.run_uuid = header.uuid;
        manifest.station_id = header.station_id;
        manifest.profile_source = kProfile;
        manifest.profile_json = QString::fromUtf8(profile_text);
        for (int k = 0; k < 2; ++k)
            manifest.units.push_back(devices::ManifestUnit{k, QStringLiteral("TA%1").arg(100 + k), Eigen::Matrix3d::Identity(),
                                                           QStringLiteral("slot%1.imr").arg(k), {}, 0, 0, 0});
        VirtualRig rig(rigOptions());
        RecordingRig samples(rig);
        run_dir_ = tmp_.filePath(header.uuid);
        cut_dir_ = tmp_.filePath(QStringLiteral("killed-after-set-point-1"));
        station::StationSink sink(store_sink, raw, samples, run_dir_, manifest,
                                  QJsonObject{{"format", "imualign raw recording 1"}, {"station", header.station_id}});
        SnapshotAtSoak snapshot(1, cut_dir_);
        snapshot.from = run_dir_;
        RunEngine engine(rig, samples, rig, rig, sink, &snapshot);
        engine.setChamber(&rig);
        report_ = engine.run(setup);
        QVERIFY2(report_.final_state == RunState::Done, report_.message.c_str());
        QCOMPARE(report_.units.size(), std::size_t(2));
        QVERIFY(snapshot.taken);
        stored_ = store.runDetails(header.uuid);
        QVERIFY(stored_ && stored_->units.size() == 2);
    }

    // The complete run recomputed: the verdict and reasons, M, the points, the
    // models and the held-out check as stored, in JSON; the same in text.
    void completeRun_sameVerdictEstimatesAndModelsAsStored()
    {
        const CliRun r = runCli({"analyze", run_dir_, "--json"});
        const bool passed = report_.status == RunStatus::Passed;
        QVERIFY2(r.exit_code == (passed ? 0 : 1), qPrintable(r.err));
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(o.value("complete").toBool(), true);
        QCOMPARE(o.value("missing_set_points").toString(), QString());
        QCOMPARE(o.value("set_points").toArray().size(), 3);
        const QJsonArray units = o.value("units").toArray();
        QCOMPARE(units.size(), 2);
        for (int k = 0; k < 2; ++k) {
            const QJsonObject u = units[k].toObject();
            const db::UnitResult &s = stored_->units[std::size_t(k)];
            QCOMPARE(u.value("verdict").toString(), s.verdict == db::Verdict::Pass ? QStringLiteral("pass") : QStringLiteral("fail"));
            QCOMPARE(u.value("verdict").toString() == "pass", report_.units[std::size_t(k)].pass);
            QCOMPARE(u.value("reasons").toArray().size(), qsizetype(report_.units[std::size_t(k)].reasons.size()));
            QVERIFY(s.thermal && s.thermal->model);
            QString why;
            QVERIFY2(sameJson(db::thermalRecordJson(*s.thermal), u.value("thermal"), QStringLiteral("thermal"), &why), qPrintable(why));
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j)
                    QVERIFY(std::abs(u.value("M").toArray()[i].toArray()[j].toDouble() - s.M(i, j)) <= 1e-12);
            QVERIFY(std::abs(u.value("residual_misalignment_deg").toDouble() - *s.residual_misalignment_deg) <= 1e-12);
        }
        const CliRun text = runCli({"analyze", run_dir_});
        QCOMPARE(text.exit_code, r.exit_code);
        QVERIFY(text.out.contains(QStringLiteral("thermal: 3 set points, reference 40.0 C, held out 25.0 C")));
        QVERIFY2(text.out.contains(QStringLiteral("    model: order 1 over ")), qPrintable(text.out));
        QVERIFY(text.out.contains(QStringLiteral("held out, compensated with M(T)^-1: residual misalignment %1")
                                      .arg(*stored_->units[0].thermal->held_out_residual_deg, 0, 'f', 4)));
        QVERIFY(text.err.isEmpty());
    }

    // The folder as a SIGKILL after the first set point leaves it: no unit
    // passes, exit 1, and the set points not measured are named.
    void killedAfterTheFirstSetPoint_noPass_missingSetPointsNamed()
    {
        const CliRun r = runCli({"analyze", cut_dir_, "--json"});
        QCOMPARE(r.exit_code, 1);
        QVERIFY2(r.err.contains(QStringLiteral("imualign analyze: incomplete thermal run: set points not measured: 40.0 C, 25.0 C: no unit passes")),
                 qPrintable(r.err));
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(o.value("recorded_status").toString(), QStringLiteral("running"));
        QCOMPARE(o.value("complete").toBool(), false);
        const QJsonArray sp = o.value("set_points").toArray();
        QCOMPARE(sp.size(), 3);
        QCOMPARE(sp[0].toObject().value("complete").toBool(), true);
        QCOMPARE(sp[1].toObject().value("measured").toBool(), false);
        QCOMPARE(sp[2].toObject().value("missing_windows").toArray().size(), qsizetype(expandProfile(loadProfile(kProfile.toStdString())).size()));
        QVERIFY(o.value("missing_windows").toArray().first().toString().startsWith(QStringLiteral("at 40.0 C: window 1 (")));
        for (const QJsonValue &u : o.value("units").toArray()) {
            QCOMPARE(u.toObject().value("verdict").toString(), QStringLiteral("fail"));
            const QString reasons = u.toObject().value("reasons").toVariant().toStringList().join(QLatin1Char('|'));
            QVERIFY2(reasons.contains(QStringLiteral("incomplete run:")), qPrintable(reasons));
            // The set point that was measured has its estimate, as the live run had it.
            const QJsonArray points = u.toObject().value("thermal").toObject().value("points").toArray();
            QCOMPARE(points[0].toObject().value("has_estimate").toBool(), true);
            QCOMPARE(points[1].toObject().value("has_estimate").toBool(), false);
        }
        const CliRun text = runCli({"analyze", cut_dir_});
        QCOMPARE(text.exit_code, 1);
        QVERIFY(!text.out.contains(QStringLiteral("PASS")));
    }

    // The run's chamber totals are stored with it and shown by db history.
    void chamberTotals_storedAndInDbHistory()
    {
        QVERIFY(stored_->chamber);
        QCOMPARE(stored_->chamber->chamber_time_s, report_.chamber_time_s);
        QCOMPARE(stored_->chamber->soak_time_s, report_.soak_time_s);
        QCOMPARE(stored_->chamber->chamber_safe, true);
        QVERIFY(report_.soak_time_s > 0 && report_.chamber_time_s > report_.soak_time_s);
        const CliRun r = runCli({"db", "history", "TA100", "--db", db_, "--json"});
        QCOMPARE(r.exit_code, 0);
        const QJsonObject run = QJsonDocument::fromJson(r.out.toUtf8()).object().value("runs").toArray().first().toObject();
        QCOMPARE(run.value("chamber").toObject().value("soak_time_s").toDouble(), report_.soak_time_s);
        QCOMPARE(run.value("chamber").toObject().value("chamber_safe").toBool(), true);
        const CliRun text = runCli({"db", "history", "TA100", "--db", db_});
        QVERIFY2(text.out.contains(QStringLiteral("[chamber %1 s, soaks %2 s, chamber left safe]")
                                       .arg(report_.chamber_time_s, 0, 'f', 1)
                                       .arg(report_.soak_time_s, 0, 'f', 1)),
                 qPrintable(text.out));
    }
};

QTEST_GUILESS_MAIN(TstCliAnalyzeThermal)
#include "tst_cli_analyze_thermal.moc"
