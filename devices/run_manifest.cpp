#include "imualign/devices/run_manifest.h"

#include "imualign/core/id_text.h"
#include "imualign/core/input_file.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <cmath>
#include <limits>
#include <set>

#include <unistd.h>

namespace imualign::devices {
namespace {

QJsonArray matrixJson(const Eigen::Matrix3d &m)
{
    QJsonArray rows;
    for (int i = 0; i < 3; ++i)
        rows.append(QJsonArray{m(i, 0), m(i, 1), m(i, 2)});
    return rows;
}

bool matrixFrom(const QJsonValue &v, Eigen::Matrix3d *m)
{
    const QJsonArray rows = v.toArray();
    if (rows.size() != 3)
        return false;
    for (int i = 0; i < 3; ++i) {
        const QJsonArray r = rows[i].toArray();
        if (r.size() != 3)
            return false;
        for (int j = 0; j < 3; ++j) {
            if (!r[j].isDouble())
                return false;
            (*m)(i, j) = r[j].toDouble();
        }
    }
    return true;
}

// 64-bit nanosecond times do not fit a JSON double exactly: stored as strings.
QString ns(qint64 v) { return QString::number(v); }

// A number that may be NaN (JSON has none): null.
QJsonValue maybeNumber(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null); }

QJsonObject thermalStepJson(const ManifestThermalStep &t)
{
    QJsonObject o{{"index", t.index},
                  {"static_capture", QJsonObject{{"t_start_ns", ns(t.static_start_ns)}, {"t_end_ns", ns(t.static_end_ns)}}},
                  {"measured", t.measured}};
    if (!t.measured)
        return o;
    const ThermalStepRecord &r = t.record;
    QJsonArray flagged;
    for (int slot : r.soak_flagged_slots)
        flagged.append(slot);
    o["set_point_c"] = r.set_point_c;
    o["held_out"] = r.held_out;
    o["soak_s"] = r.soak_s;
    o["chamber_c"] = r.chamber_c;
    o["measure_s"] = r.measure_s;
    o["chamber_mean_c"] = maybeNumber(r.chamber_mean_c);
    o["soak_flagged_slots"] = flagged;
    return o;
}

// A thermal run's set points (absent: none); false with `error` naming the key.
bool readThermalSteps(const QJsonArray &steps, RunManifest &m, const QString &path, QString *error)
{
    for (qsizetype k = 0; k < steps.size(); ++k) {
        const QJsonObject t = steps[k].toObject();
        const QString key = QStringLiteral("thermal_steps[%1]").arg(k);
        ManifestThermalStep step;
        step.index = t.value("index").toInt(-1);
        const QJsonObject st = t.value("static_capture").toObject();
        bool good_start = false, good_end = false;
        step.static_start_ns = st.value("t_start_ns").toString().toLongLong(&good_start);
        step.static_end_ns = st.value("t_end_ns").toString().toLongLong(&good_end);
        if (step.index < 0 || !good_start || !good_end) {
            *error = QStringLiteral("%1: %2: needs an index >= 0 and static_capture's t_start_ns, t_end_ns as 64-bit integer strings")
                         .arg(path, key);
            return false;
        }
        step.measured = t.value("measured").toBool();
        ThermalStepRecord &r = step.record;
        r.index = step.index;
        if (step.measured) {
            for (const char *name : {"set_point_c", "soak_s", "chamber_c", "measure_s"})
                if (!t.value(QLatin1String(name)).isDouble()) {
                    *error = QStringLiteral("%1: %2.%3: not a number").arg(path, key, QLatin1String(name));
                    return false;
                }
            r.set_point_c = t.value("set_point_c").toDouble();
            r.held_out = t.value("held_out").toBool();
            r.soak_s = t.value("soak_s").toDouble();
            r.chamber_c = t.value("chamber_c").toDouble();
            r.measure_s = t.value("measure_s").toDouble();
            const QJsonValue mean = t.value("chamber_mean_c");
            r.chamber_mean_c = mean.isDouble() ? mean.toDouble() : std::numeric_limits<double>::quiet_NaN();
            for (const QJsonValue &slot : t.value("soak_flagged_slots").toArray())
                r.soak_flagged_slots.push_back(slot.toInt(-1));
        }
        m.thermal_steps.push_back(step);
    }
    return true;
}

}  // namespace

bool writeManifest(const QString &path, const RunManifest &m, QString *error)
{
    QJsonArray units;
    for (const ManifestUnit &u : m.units) {
        units.append(QJsonObject{{"slot", u.slot},
                                 {"serial", u.serial},
                                 {"fixture_R_unit", matrixJson(u.fixture_R_unit)},
                                 {"recording", u.recording},
                                 {"failure", u.failure},
                                 {"frames_ok", QString::number(u.frames_ok)},
                                 {"dropped_frames", QString::number(u.dropped_frames)},
                                 {"corrupt_frames", QString::number(u.corrupt_frames)}});
    }
    QJsonArray windows;
    for (const WindowStats &w : m.windows) {
        QJsonObject o{{"window", w.window},
                      {"step", w.step},
                      {"phase", QString::fromStdString(toString(w.phase))},
                      {"axis", QString::fromStdString(w.axis)},
                      {"axis_fixture", QJsonArray{w.axis_fixture.x(), w.axis_fixture.y(), w.axis_fixture.z()}},
                      {"t_start_ns", ns(w.t_start_ns)},
                      {"t_end_ns", ns(w.t_end_ns)},
                      {"commanded_rate_dps", w.commanded_rate_dps},
                      {"table_rate_dps", w.table_rate_dps},
                      {"table_reads", w.table_reads}};
        if (w.thermal_step >= 0)  // a thermal run's set point (a rate-only manifest stays as it was)
            o["thermal_step"] = w.thermal_step;
        windows.append(o);
    }
    QJsonObject root{{"format", "imualign run manifest"},
                     {"version", 1},
                     {"run_uuid", m.run_uuid},
                     {"station_id", m.station_id},
                     {"started_utc", m.started_utc},
                     {"profile_source", m.profile_source},
                     {"profile_json", m.profile_json},
                     {"status", m.status},
                     {"failure_codes", QJsonArray::fromStringList(m.failure_codes)},
                     {"message", m.message},
                     {"units", units},
                     {"static_capture", QJsonObject{{"t_start_ns", ns(m.static_start_ns)}, {"t_end_ns", ns(m.static_end_ns)}}},
                     {"windows", windows}};
    if (m.latitude_deg)
        root["latitude_deg"] = *m.latitude_deg;
    if (!m.thermal_steps.empty()) {
        QJsonArray steps;
        for (const ManifestThermalStep &t : m.thermal_steps)
            steps.append(thermalStepJson(t));
        root["thermal_steps"] = steps;
    }
    QSaveFile f(path);
    const QByteArray bytes = QJsonDocument(root).toJson();
    // fsync before the rename: a full disk must fail here (the old manifest
    // stays), not after the rename with a 0-byte run.json.
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.flush() || ::fsync(f.handle()) != 0 || !f.commit()) {
        *error = QStringLiteral("cannot write the run manifest '%1': %2").arg(path, f.errorString());
        return false;
    }
    return true;
}

std::optional<RunManifest> readManifest(const QString &path, QString *error)
{
    try {
        return parseManifest(QByteArray::fromStdString(readInputFile(path.toStdString())), path, error);
    } catch (const InputFileError &e) {
        *error = QStringLiteral("%1: %2").arg(path, QString::fromStdString(e.what()));
        return std::nullopt;
    }
}

std::optional<RunManifest> parseManifest(const QByteArray &bytes, const QString &path, QString *error)
{
    if (const std::string why = strictJsonProblem(bytes.toStdString()); !why.empty()) {
        *error = QStringLiteral("%1: %2").arg(path, QString::fromStdString(why));
        return std::nullopt;
    }
    const QJsonObject o = QJsonDocument::fromJson(bytes).object();
    auto bad = [&](const QString &key, const QString &why) {
        *error = QStringLiteral("%1: %2: %3").arg(path, key, why);
        return std::nullopt;
    };
    if (o.value("format").toString() != QLatin1String("imualign run manifest") || o.value("version").toInt() != 1)
        return bad(QStringLiteral("format"), QStringLiteral("not an imualign run manifest, version 1"));
    RunManifest m;
    m.run_uuid = o.value("run_uuid").toString();
    m.station_id = o.value("station_id").toString();
    m.started_utc = o.value("started_utc").toString();
    m.profile_source = o.value("profile_source").toString();
    m.profile_json = o.value("profile_json").toString();
    m.status = o.value("status").toString();
    m.message = o.value("message").toString();
    if (o.value("latitude_deg").isDouble())
        m.latitude_deg = o.value("latitude_deg").toDouble();
    for (const QJsonValue &c : o.value("failure_codes").toArray())
        m.failure_codes << c.toString();
    if (m.profile_json.isEmpty())
        return bad(QStringLiteral("profile_json"), QStringLiteral("missing"));
    bool ok = true;
    auto number64 = [&](const QJsonValue &v, const QString &key) -> qint64 {
        bool good = false;
        const qint64 x = v.toString().toLongLong(&good);
        if (!good && ok) {
            ok = false;
            *error = QStringLiteral("%1: %2: not a 64-bit integer string").arg(path, key);
        }
        return x;
    };
    const QJsonArray units = o.value("units").toArray();
    if (units.isEmpty())
        return bad(QStringLiteral("units"), QStringLiteral("missing or empty"));
    for (qsizetype k = 0; k < units.size(); ++k) {
        const QJsonObject u = units[k].toObject();
        const QString key = QStringLiteral("units[%1]").arg(k);
        ManifestUnit mu;
        mu.slot = u.value("slot").toInt(-1);
        mu.serial = u.value("serial").toString();
        mu.recording = u.value("recording").toString();
        mu.failure = u.value("failure").toString();
        if (mu.slot < 0 || mu.serial.isEmpty() || mu.recording.isEmpty())
            return bad(key, QStringLiteral("needs slot, serial and recording"));
        if (!matrixFrom(u.value("fixture_R_unit"), &mu.fixture_R_unit))
            return bad(key + QStringLiteral(".fixture_R_unit"), QStringLiteral("not a 3x3 matrix"));
        mu.frames_ok = quint64(number64(u.value("frames_ok"), key + QStringLiteral(".frames_ok")));
        mu.dropped_frames = quint64(number64(u.value("dropped_frames"), key + QStringLiteral(".dropped_frames")));
        mu.corrupt_frames = quint64(number64(u.value("corrupt_frames"), key + QStringLiteral(".corrupt_frames")));
        m.units.push_back(mu);
    }
    const QJsonObject st = o.value("static_capture").toObject();
    m.static_start_ns = number64(st.value("t_start_ns"), QStringLiteral("static_capture.t_start_ns"));
    m.static_end_ns = number64(st.value("t_end_ns"), QStringLiteral("static_capture.t_end_ns"));
    const QJsonArray windows = o.value("windows").toArray();
    for (qsizetype k = 0; k < windows.size(); ++k) {
        const QJsonObject w = windows[k].toObject();
        const QString key = QStringLiteral("windows[%1]").arg(k);
        WindowStats ws;
        ws.window = w.value("window").toInt();
        ws.step = w.value("step").toInt();
        const QString phase = w.value("phase").toString();
        if (phase != QLatin1String("calibration") && phase != QLatin1String("verification"))
            return bad(key + QStringLiteral(".phase"), QStringLiteral("'%1' is not calibration or verification").arg(phase));
        ws.phase = phase == QLatin1String("calibration") ? StepPhase::Calibration : StepPhase::Verification;
        ws.axis = w.value("axis").toString().toStdString();
        // The rotation vector the run used (a two-axis table: from its geometry);
        // a manifest without it (single-axis, before issue 19): the named axis.
        const QJsonArray v = w.value("axis_fixture").toArray();
        std::optional<Eigen::Vector3d> axis = fixtureAxisVector(ws.axis);
        if (v.size() == 3 && v[0].isDouble() && v[1].isDouble() && v[2].isDouble())
            axis = Eigen::Vector3d(v[0].toDouble(), v[1].toDouble(), v[2].toDouble());
        if (!axis || !axis->allFinite() || std::abs(axis->norm() - 1) > 1e-6)
            return bad(key + QStringLiteral(".axis"), QStringLiteral("'%1' is not a fixture axis and axis_fixture is not a unit vector")
                                                          .arg(QString::fromStdString(ws.axis)));
        ws.axis_fixture = *axis;
        ws.t_start_ns = number64(w.value("t_start_ns"), key + QStringLiteral(".t_start_ns"));
        ws.t_end_ns = number64(w.value("t_end_ns"), key + QStringLiteral(".t_end_ns"));
        ws.commanded_rate_dps = w.value("commanded_rate_dps").toDouble();
        ws.table_rate_dps = w.value("table_rate_dps").toDouble();
        ws.table_reads = w.value("table_reads").toInt();
        ws.thermal_step = w.value("thermal_step").toInt(-1);  // absent: not a thermal run's
        m.windows.push_back(ws);
    }
    if (!ok || !readThermalSteps(o.value("thermal_steps").toArray(), m, path, error))
        return std::nullopt;
    if (const QString why = manifestProblem(m); !why.isEmpty()) {
        *error = QStringLiteral("%1: %2").arg(path, why);
        return std::nullopt;
    }
    return m;
}

QString manifestProblem(const RunManifest &m)
{
    std::set<int> used_slots, step_ids;
    std::set<std::pair<int, int>> window_ids;  // (thermal_step, window)
    std::set<QString> serials, recordings;
    for (std::size_t k = 0; k < m.units.size(); ++k) {
        const ManifestUnit &u = m.units[k];
        const QString key = QStringLiteral("units[%1]").arg(k);
        // A recording lies in the run folder: a plain file name, nothing else.
        const QString &r = u.recording;
        if (r.contains(QLatin1Char('/')) || r.contains(QLatin1Char('\\')) || r == QLatin1String(".") || r == QLatin1String("..") ||
            r.contains(QChar(0)))
            return QStringLiteral("%1.recording: '%2' is not a file name in the run folder (no path, no ..)")
                .arg(key, QString::fromStdString(quotedForMessage(r.toStdString())));
        if (!used_slots.insert(u.slot).second)
            return QStringLiteral("%1: slot %2 given twice").arg(key).arg(u.slot);
        if (!serials.insert(u.serial).second)
            return QStringLiteral("%1: serial '%2' given twice").arg(key, QString::fromStdString(quotedForMessage(u.serial.toStdString())));
        if (!recordings.insert(r).second)
            return QStringLiteral("%1: recording '%2' given twice").arg(key, r);
    }
    if (m.static_end_ns < m.static_start_ns)
        return QStringLiteral("static_capture: ends before it starts");
    for (std::size_t k = 0; k < m.windows.size(); ++k) {
        const WindowStats &w = m.windows[k];
        if (w.t_end_ns <= w.t_start_ns)
            return QStringLiteral("windows[%1]: window %2 has zero or negative length").arg(k).arg(w.window);
        if (!window_ids.insert({w.thermal_step, w.window}).second)
            return w.thermal_step < 0 ? QStringLiteral("windows[%1]: window %2 given twice").arg(k).arg(w.window)
                                      : QStringLiteral("windows[%1]: window %2 given twice at set point %3").arg(k).arg(w.window).arg(w.thermal_step);
    }
    for (std::size_t k = 0; k < m.thermal_steps.size(); ++k) {
        const ManifestThermalStep &t = m.thermal_steps[k];
        if (!step_ids.insert(t.index).second)
            return QStringLiteral("thermal_steps[%1]: set point %2 given twice").arg(k).arg(t.index);
        if (t.static_end_ns < t.static_start_ns)
            return QStringLiteral("thermal_steps[%1]: static_capture ends before it starts").arg(k);
    }
    return {};
}

}  // namespace imualign::devices
