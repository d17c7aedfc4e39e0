#pragma once
// Real runs in a real SQLite file, fast: the run engine in simulated time
// (core VirtualRig) recording through db::StoreRunSink, as a station does
// without its transports (~0.5 s per run of the short profile). Each run
// gets a run manifest (run.json with the profile's text) in its own
// directory, referenced by raw-data rows, so certificates and the history
// view find the limits of the profile as run; the recordings themselves are
// not written (the certificate says so). Shared by tst_history_view and
// render_history_screenshot.

#include "imualign/core/run_engine.h"
#include "imualign/core/virtual_rig.h"
#include "imualign/db/run_sink.h"
#include "imualign/db/sqlite_store.h"
#include "imualign/devices/run_manifest.h"
#include "imualign/station/station_session.h"

#include <QDir>
#include <QFileInfo>
#include <QStringList>

#include <stdexcept>

namespace imualign::test {

struct RunSpec {
    QString station = QStringLiteral("line1-st01");
    QString fixture = QStringLiteral("fx-4a");
    QString operator_name = QStringLiteral("a.lindqvist");
    QDateTime started_utc;             // the run's recorded start
    QStringList serials;
    std::uint64_t seed = 1;
    int misalign_slot = -1;            // this unit 4 deg out of spec: it fails
    int abort_at_window = -1;          // the operator aborts when this window starts
    bool finish = true;                // false: left running (only begun, one step)
    bool simulated = true;             // false: recorded as a real station's run (no sim_seed)
};

// Aborts the engine when a given window's progress is first reported.
class AbortAtWindow final : public RunObserver {
public:
    explicit AbortAtWindow(int window) : window_(window) {}
    RunEngine *engine = nullptr;
    void onEvent(const EngineEvent &e) override
    {
        if (window_ >= 0 && engine && e.kind == EngineEvent::Kind::Progress && e.window == window_)
            engine->requestAbort("operator pressed Abort");
    }

private:
    int window_;
};

inline db::RunHeader headerOf(const RunSpec &s, const Profile &profile)
{
    db::RunHeader h;
    h.station_id = s.station;
    h.fixture_id = s.fixture;
    h.fixture_slots = 4;
    h.operator_name = s.operator_name;
    h.software_version = QStringLiteral("0.1.0");
    h.source_revision = QStringLiteral("test");
    h.profile_name = QString::fromStdString(profile.name);
    h.profile_version = QString::fromStdString(profile.version);
    h.profile_sha256 = QString::fromStdString(profile.sha256);
    h.limits_version = QString::fromStdString(profile.limits.version);
    h.station_config_sha256 = QString(64, QLatin1Char('c'));
    if (s.simulated)
        h.sim_seed = qint64(s.seed);
    h.started_utc = s.started_utc;
    return h;
}

// Adds one run to the database at db_path (created when absent); returns its uuid.
inline QString addRun(const QString &db_path, const RunSpec &spec)
{
    const auto [profile, profile_text] = station::loadProfileArg(QStringLiteral("short"));
    db::SqliteOptions so;
    so.path = db_path;
    so.synchronous_full = false;  // a test fixture, not a station
    db::SqliteStore store(so);
    db::RunHeader header = headerOf(spec, profile);
    if (!spec.finish) {
        for (int k = 0; k < spec.serials.size(); ++k)
            header.units.push_back(db::RunUnit{k, spec.serials[k], {}, {}});
        const QString uuid = store.beginRun(header);
        db::StepRecord step;
        step.slot = 0;
        step.seq = 0;
        step.kind = db::StepKind::Static;
        step.unit_axis = QStringLiteral("none");
        step.axis_unit = Eigen::Vector3d::Zero();
        step.window_s = 10;
        step.sample_count = 8200;
        store.addStep(uuid, step);
        return uuid;
    }

    RunSetup setup;
    setup.profile = profile;
    setup.station.max_rate_dps = 300;
    setup.station.max_accel_dps2 = 200;
    setup.station.imu_range_dps = 450;
    for (int k = 0; k < spec.serials.size(); ++k)
        setup.units.push_back(UnitSetup{k, spec.serials[k].toStdString(), Eigen::Matrix3d::Identity()});
    VirtualRigOptions ro;
    ro.units = int(spec.serials.size());
    ro.unit.farm_seed = spec.seed;
    ro.table.seed = spec.seed;
    ro.misalign_unit = spec.misalign_slot;
    ro.misalign_unit_deg = 4.0;
    VirtualRig rig(ro);

    const QDir runs_dir(QFileInfo(db_path).absoluteDir().filePath(QStringLiteral("recordings")));
    db::StoreRunSink *sink_ptr = nullptr;
    db::StoreRunSink sink(store, header, [&]() {
        // The manifest beside the (not written) recordings: what the run ran.
        const QString uuid = sink_ptr->runUuid();
        const QString dir = runs_dir.filePath(uuid);
        QDir().mkpath(dir);
        devices::RunManifest m;
        m.run_uuid = uuid;
        m.station_id = spec.station;
        m.started_utc = spec.started_utc.toString(Qt::ISODateWithMs);
        m.profile_source = QStringLiteral("short");
        m.profile_json = profile_text;
        std::vector<db::RawDataRef> refs;
        for (int k = 0; k < spec.serials.size(); ++k) {
            const QString file = QStringLiteral("slot%1.imr").arg(k);
            m.units.push_back(devices::ManifestUnit{k, spec.serials[k], Eigen::Matrix3d::Identity(), file, {}, 0, 0, 0});
            refs.push_back(db::RawDataRef{k, QDir(dir).filePath(file), QString(64, QLatin1Char('0')), 0});
        }
        QString error;
        if (!devices::writeManifest(QDir(dir).filePath(QStringLiteral("run.json")), m, &error))
            throw std::runtime_error(error.toStdString());
        return refs;
    });
    sink_ptr = &sink;
    AbortAtWindow observer(spec.abort_at_window);
    RunEngine engine(rig, rig, rig, rig, sink, &observer);
    observer.engine = &engine;
    engine.run(setup);
    return sink.runUuid();
}

}  // namespace imualign::test
