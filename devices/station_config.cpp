#include "imualign/devices/station_config.h"

#include "imualign/core/input_file.h"
#include "imualign/core/errors.h"
#include "imualign/core/numbering.h"
#include "imualign/devices/register_codec.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonArray>
#include <QRegularExpression>
#include <QJsonObject>

#include <Eigen/LU>

#include <cmath>
#include <set>
#include <stdexcept>

namespace imualign::devices {

namespace {

struct ConfigError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class Reader {
public:
    Reader(const QJsonObject &o, std::string path, const std::set<QString> &known) : o_(o), path_(std::move(path))
    {
        for (auto it = o.begin(); it != o.end(); ++it)
            if (!known.count(it.key()))
                throw ConfigError("unknown key '" + key(it.key()) + "'");
    }
    std::string key(const QString &k) const { return path_.empty() ? k.toStdString() : path_ + "." + k.toStdString(); }
    bool has(const char *k) const { return o_.contains(QLatin1String(k)); }
    QJsonObject object(const char *k, bool required) const
    {
        const QJsonValue v = o_.value(QLatin1String(k));
        if (v.isUndefined() && !required)
            return {};
        if (!v.isObject())
            throw ConfigError("'" + key(QLatin1String(k)) + "' must be an object");
        return v.toObject();
    }
    // A required string that must not be blank either (a port, a host).
    std::string nonEmpty(const char *k) const
    {
        const std::string t = text(k, "", true);
        if (QString::fromStdString(t).trimmed().isEmpty())
            throw ConfigError("'" + key(QLatin1String(k)) + "' must not be empty");
        return t;
    }
    std::string text(const char *k, const std::string &fallback, bool required = false) const
    {
        const QJsonValue v = o_.value(QLatin1String(k));
        if (v.isUndefined()) {
            if (required)
                throw ConfigError("missing key '" + key(QLatin1String(k)) + "'");
            return fallback;
        }
        if (!v.isString())
            throw ConfigError("'" + key(QLatin1String(k)) + "' must be a string");
        return v.toString().toStdString();
    }
    double number(const char *k, double fallback, double lo, double hi, bool required = false, bool integer = false) const
    {
        const QJsonValue v = o_.value(QLatin1String(k));
        if (v.isUndefined()) {
            if (required)
                throw ConfigError("missing key '" + key(QLatin1String(k)) + "'");
            return fallback;
        }
        const double d = v.toDouble(std::nan(""));
        if (!v.isDouble() || d < lo || d > hi || (integer && d != std::floor(d)))
            throw ConfigError("'" + key(QLatin1String(k)) + "' must be " + (integer ? "an integer" : "a number") + " in [" +
                              QString::number(lo, 'g', 12).toStdString() + ", " + QString::number(hi, 'g', 12).toStdString() + "]");
        return d;
    }
    bool flag(const char *k, bool fallback) const
    {
        const QJsonValue v = o_.value(QLatin1String(k));
        if (v.isUndefined())
            return fallback;
        if (!v.isBool())
            throw ConfigError("'" + key(QLatin1String(k)) + "' must be true or false");
        return v.toBool();
    }

private:
    QJsonObject o_;
    std::string path_;
};

// How long the driver waits for a confirmed state (docs/rate-table.md).
void readTableWaits(const Reader &t, TableWaits &w)
{
    w.enable_timeout_ms = int(t.number("enable_timeout_ms", w.enable_timeout_ms, 1, 600000, false, true));
    w.stop_timeout_ms = int(t.number("stop_timeout_ms", w.stop_timeout_ms, 1, 600000, false, true));
    w.at_rate_timeout_ms = int(t.number("at_rate_timeout_ms", w.at_rate_timeout_ms, 1, 600000, false, true));
    w.position_timeout_ms = int(t.number("position_timeout_ms", w.position_timeout_ms, 1, 3600000, false, true));
    w.poll_ms = int(t.number("state_poll_ms", w.poll_ms, 1, 10000, false, true));
    w.rest_tolerance_dps = t.number("rest_tolerance_dps", w.rest_tolerance_dps, 1e-6, 100);
    w.rate_tolerance_dps = t.number("rate_tolerance_dps", w.rate_tolerance_dps, 1e-6, 100);
    w.position_tolerance_deg = t.number("position_tolerance_deg", w.position_tolerance_deg, 1e-6, 10);
}

// A Modbus link section ("chamber"): transport, its tcp/rtu subsection, timing.
ModbusSettings readLink(const Reader &t, const std::string &section)
{
    ModbusSettings l;
    const std::string transport = t.text("transport", "", true);
    if (transport != "tcp" && transport != "rtu")
        throw ConfigError("'" + section + ".transport' must be \"tcp\" or \"rtu\"");
    l.transport = transport == "tcp" ? ModbusSettings::Transport::Tcp : ModbusSettings::Transport::Rtu;
    if (t.has("tcp") || transport == "tcp") {
        const Reader tcp(t.object("tcp", true), section + ".tcp", {"host", "port", "unit_id"});
        l.host = tcp.nonEmpty("host");
        l.port = int(tcp.number("port", 502, 1, 65535, true, true));
        if (transport == "tcp")
            l.unit_id = int(tcp.number("unit_id", 1, 0, 255, false, true));
    }
    if (t.has("rtu") || transport == "rtu") {
        const Reader rtu(t.object("rtu", true), section + ".rtu", {"path", "baud", "parity", "data_bits", "stop_bits", "slave_id"});
        l.path = rtu.nonEmpty("path");
        l.baud = int(rtu.number("baud", 19200, 50, 4000000, false, true));
        const std::string parity = rtu.text("parity", "N");
        if (parity != "N" && parity != "E" && parity != "O")
            throw ConfigError("'" + section + ".rtu.parity' must be \"N\", \"E\" or \"O\"");
        l.parity = parity[0];
        l.data_bits = int(rtu.number("data_bits", 8, 5, 8, false, true));
        l.stop_bits = int(rtu.number("stop_bits", 1, 1, 2, false, true));
        if (transport == "rtu")
            l.unit_id = int(rtu.number("slave_id", 1, 1, 247, false, true));
    }
    l.response_timeout_ms = int(t.number("response_timeout_ms", 500, 1, 60000, false, true));
    l.byte_timeout_ms = int(t.number("byte_timeout_ms", 50, 1, 60000, false, true));
    l.retries = int(t.number("retries", 2, 0, 10, false, true));
    l.retry_backoff_ms = int(t.number("retry_backoff_ms", 20, 0, 10000, false, true));
    return l;
}

// "chamber.limits": the set-point range must hold the safe set point and fit the map's register.
ChamberLimits readChamberLimits(const Reader &lim, const ChamberMap &map)
{
    ChamberLimits l;
    l.min_set_point_c = lim.number("min_set_point_c", 0, -273.15, 1000, true);
    l.max_set_point_c = lim.number("max_set_point_c", 0, -273.15, 1000, true);
    l.max_ramp_c_per_min = lim.number("max_ramp_c_per_min", 0, 1e-6, 1000, true);
    l.safe_set_point_c = lim.number("safe_set_point_c", 23, -273.15, 1000, false);
    if (l.min_set_point_c >= l.max_set_point_c)
        throw ConfigError("'chamber.limits.min_set_point_c' must be below 'chamber.limits.max_set_point_c'");
    if (l.safe_set_point_c < l.min_set_point_c || l.safe_set_point_c > l.max_set_point_c)
        throw ConfigError("'chamber.limits.safe_set_point_c' (" + formatFixed(l.safe_set_point_c, 1) +
                          ") must lie within min_set_point_c .. max_set_point_c");
    const RegisterSpec &sp = map.functions.at(chamber_fn::kSetPoint);
    for (const auto &[key, v] : {std::pair{"min_set_point_c", l.min_set_point_c}, std::pair{"max_set_point_c", l.max_set_point_c}})
        if (!encodeValue(sp, v))
            throw ConfigError(std::string("'chamber.limits.") + key + "' (" + formatFixed(v, 1) +
                              ") does not fit the map's set_point register");
    if (const RegisterSpec *r = map.find(chamber_fn::kRampRate); r && !encodeValue(*r, l.max_ramp_c_per_min))
        throw ConfigError("'chamber.limits.max_ramp_c_per_min' does not fit the map's ramp_rate register");
    return l;
}

ChamberStation readChamber(const QJsonObject &o, const QString &base_dir)
{
    const Reader t(o, "chamber", {"transport", "tcp", "rtu", "register_map", "response_timeout_ms", "byte_timeout_ms",
                                  "retries", "retry_backoff_ms", "limits", "table_inside", "sim_time_scale", "comment"});
    ChamberStation c;
    c.chamber.link = readLink(t, "chamber");
    const QString map = QString::fromStdString(t.nonEmpty("register_map"));
    if (map == QLatin1String("builtin")) {
        c.register_map_path = map;
        c.chamber.map = defaultChamberMap();
    } else {
        c.register_map_path = QFileInfo(map).isAbsolute() ? map : QDir(base_dir).filePath(map);
        Outcome<ChamberMap> m = loadChamberMap(c.register_map_path);
        if (!m)
            throw ConfigError("chamber.register_map: " + m.error().message());
        c.chamber.map = m.value();
    }
    c.chamber.limits = readChamberLimits(Reader(t.object("limits", true), "chamber.limits",
                                                {"min_set_point_c", "max_set_point_c", "max_ramp_c_per_min", "safe_set_point_c"}),
                                         c.chamber.map);
    c.table_inside = t.flag("table_inside", false);
    c.sim_time_scale = t.number("sim_time_scale", 1, 1, 100000);
    return c;
}

// A list of n numbers at key k of o (row-major for a matrix: n rows of m).
Eigen::MatrixXd readNumbers(const QJsonObject &o, const char *k, const std::string &where, int rows, int cols)
{
    const QJsonValue v = o.value(QLatin1String(k));
    Eigen::MatrixXd out(rows, cols);
    const std::string shape = cols == 1 ? "a list of " + std::to_string(rows) + " numbers"
                                        : "a " + std::to_string(rows) + "x" + std::to_string(cols) + " list of numbers (row-major)";
    const QJsonArray a = v.toArray();
    bool ok = v.isArray() && a.size() == rows;
    for (int i = 0; ok && i < rows; ++i) {
        const QJsonArray row = cols == 1 ? QJsonArray{a[i]} : a[i].toArray();
        ok = (cols == 1 || a[i].isArray()) && row.size() == cols;
        for (int j = 0; ok && j < cols; ++j) {
            ok = row[j].isDouble() && std::isfinite(row[j].toDouble());
            out(i, j) = ok ? row[j].toDouble() : 0.0;
        }
    }
    if (!ok)
        throw ConfigError("'" + where + "." + k + "' must be " + shape);
    return out;
}

// "table.geometry": the two axes, the fixture on the inner one, the positioning moves.
void readGeometry(const Reader &t, int map_axes, StationConfig &c)
{
    const QJsonObject go = t.object("geometry", true);
    const Reader g(go, "table.geometry", {"outer_axis", "inner_axis", "non_orthogonality_arcsec", "inner_R_fixture", "positioning", "comment"});
    if (map_axes < 2)
        throw ConfigError("'table.geometry' describes a two-axis table but the register map has " + std::to_string(map_axes) + " axis");
    TableGeometry geo;
    geo.outer_axis = readNumbers(go, "outer_axis", "table.geometry", 3, 1);
    geo.inner_axis_nominal = readNumbers(go, "inner_axis", "table.geometry", 3, 1);
    geo.inner_R_fixture = readNumbers(go, "inner_R_fixture", "table.geometry", 3, 3);
    geo.non_orthogonality_arcsec = g.number("non_orthogonality_arcsec", 0, -3600, 3600);
    if (const std::string why = geometryProblem(geo); !why.empty())
        throw ConfigError("'table.geometry': " + why);
    c.geometry = geo;
    if (g.has("positioning")) {
        const Reader pr(g.object("positioning", true), "table.geometry.positioning",
                        {"rate_dps", "accel_dps2", "tolerance_deg", "settle_s", "timeout_s"});
        PositioningSpec &p = c.positioning;
        p.rate_dps = pr.number("rate_dps", p.rate_dps, 1e-3, 1e4);
        p.accel_dps2 = pr.number("accel_dps2", p.accel_dps2, 1e-3, 1e6);
        p.tolerance_deg = pr.number("tolerance_deg", p.tolerance_deg, 1e-6, 1);
        p.settle_s = pr.number("settle_s", p.settle_s, 0, 600);
        p.timeout_s = pr.number("timeout_s", p.timeout_s, 0.01, 3600);
    }
}

}  // namespace

Outcome<StationConfig> parseStationConfig(const QByteArray &json, const QString &source, const QString &base_dir)
{
    const std::string src = "station " + source.toStdString() + ": ";
    if (const std::string why = strictJsonProblem(json.toStdString()); !why.empty())
        return DeviceError{DeviceError::Code::Config, src + why, {}};
    const QJsonDocument doc = QJsonDocument::fromJson(json);
    StationConfig c;
    try {
        const Reader top(doc.object(), "", {"version", "name", "id", "latitude_deg", "table", "limits", "fixture", "database", "chamber", "comment"});
        if (int(top.number("version", 0, 0, 1e6, true, true)) != 1)
            throw ConfigError("version must be 1");
        c.name = top.text("name", "");
        c.station_id = QString::fromStdString(top.text("id", c.name));
        if (top.has("latitude_deg"))
            c.latitude_deg = top.number("latitude_deg", 0, -90, 90, true);
        if (top.has("database")) {
            const Reader dbr(top.object("database", true), "database", {"path", "serial_pattern", "comment"});
            const QString db_path = QString::fromStdString(dbr.text("path", ""));
            c.database_path = db_path.isEmpty() || QFileInfo(db_path).isAbsolute() ? db_path : QDir(base_dir).filePath(db_path);
            c.serial_pattern = QString::fromStdString(dbr.text("serial_pattern", ""));
            if (!c.serial_pattern.isEmpty() && !QRegularExpression(c.serial_pattern).isValid())
                throw ConfigError("'database.serial_pattern' is not a valid regular expression");
        }
        const Reader t(top.object("table", true), "table",
                       {"transport", "tcp", "rtu", "register_map", "response_timeout_ms", "byte_timeout_ms", "retries",
                        "retry_backoff_ms", "heartbeat_period_ms", "disable_on_stop", "enable_timeout_ms", "stop_timeout_ms",
                        "at_rate_timeout_ms", "position_timeout_ms", "state_poll_ms", "rest_tolerance_dps",
                        "rate_tolerance_dps", "position_tolerance_deg", "geometry"});
        ModbusSettings &l = c.table.link;
        const std::string transport = t.text("transport", "", true);
        // Both sections are checked when present (a station may keep both); the
        // transport picks the one in use.
        if (transport != "tcp" && transport != "rtu")
            throw ConfigError("'table.transport' must be \"tcp\" or \"rtu\"");
        l.transport = transport == "tcp" ? ModbusSettings::Transport::Tcp : ModbusSettings::Transport::Rtu;
        int tcp_unit = 1, rtu_slave = 1;
        if (t.has("tcp") || transport == "tcp") {
            const Reader tcp(t.object("tcp", true), "table.tcp", {"host", "port", "unit_id"});
            l.host = tcp.nonEmpty("host");
            l.port = int(tcp.number("port", 502, 1, 65535, true, true));
            tcp_unit = int(tcp.number("unit_id", 1, 0, 255, false, true));
        }
        if (t.has("rtu") || transport == "rtu") {
            const Reader rtu(t.object("rtu", true), "table.rtu", {"path", "baud", "parity", "data_bits", "stop_bits", "slave_id"});
            l.path = rtu.nonEmpty("path");
            l.baud = int(rtu.number("baud", 115200, 50, 4000000, false, true));
            const std::string parity = rtu.text("parity", "N");
            if (parity != "N" && parity != "E" && parity != "O")
                throw ConfigError("'table.rtu.parity' must be \"N\", \"E\" or \"O\"");
            l.parity = parity[0];
            l.data_bits = int(rtu.number("data_bits", 8, 5, 8, false, true));
            l.stop_bits = int(rtu.number("stop_bits", 1, 1, 2, false, true));
            rtu_slave = int(rtu.number("slave_id", 1, 1, 247, false, true));
        }
        l.unit_id = transport == "tcp" ? tcp_unit : rtu_slave;
        l.response_timeout_ms = int(t.number("response_timeout_ms", 200, 1, 60000, false, true));
        l.byte_timeout_ms = int(t.number("byte_timeout_ms", 50, 1, 60000, false, true));
        l.retries = int(t.number("retries", 2, 0, 10, false, true));
        l.retry_backoff_ms = int(t.number("retry_backoff_ms", 20, 0, 10000, false, true));
        c.table.heartbeat_period_ms = int(t.number("heartbeat_period_ms", 100, 1, 60000, false, true));
        c.table.disable_on_stop = t.flag("disable_on_stop", true);
        readTableWaits(t, c.table.waits);

        const QString map = QString::fromStdString(t.nonEmpty("register_map"));
        if (map == QLatin1String("builtin")) {
            c.register_map_path = map;
            c.table.map = defaultRegisterMap();
        } else {
            c.register_map_path = QFileInfo(map).isAbsolute() ? map : QDir(base_dir).filePath(map);
            Outcome<RegisterMap> m = loadRegisterMap(c.register_map_path);
            if (!m)
                throw ConfigError("table.register_map: " + m.error().message());
            c.table.map = m.value();
        }
        if (t.has("geometry"))
            readGeometry(t, c.table.map.axes, c);

        const Reader lim(top.object("limits", true), "limits", {"max_rate_dps", "max_accel_dps2", "imu_range_dps"});
        c.table.limits.max_rate_dps = lim.number("max_rate_dps", 0, 1e-9, 1e6, true);
        c.table.limits.max_accel_dps2 = lim.number("max_accel_dps2", 0, 1e-9, 1e9, true);
        c.table.limits.imu_range_dps = lim.number("imu_range_dps", 0, 1e-9, 1e6, true);
        if (top.has("chamber"))
            c.chamber = readChamber(top.object("chamber", true), base_dir);
        if (c.geometry && (c.positioning.rate_dps > c.table.limits.max_rate_dps || c.positioning.accel_dps2 > c.table.limits.max_accel_dps2))
            throw ConfigError("'table.geometry.positioning' moves beyond 'limits' (max_rate_dps, max_accel_dps2)");
        if (top.has("fixture")) {
            const QJsonObject fo = top.object("fixture", true);
            const Reader fx(fo, "fixture", {"id", "slots", "comment"});
            c.fixture_id = QString::fromStdString(fx.nonEmpty("id"));
            const QJsonValue sv = fo.value(QLatin1String("slots"));
            if (!sv.isArray() || sv.toArray().isEmpty() || sv.toArray().size() > 16)
                throw ConfigError("'fixture.slots' must be a list of 1 to 16 slots");
            const QJsonArray arr = sv.toArray();
            for (int k = 0; k < arr.size(); ++k) {
                // Slot k + 1 for the person, fixture.slots[k] to find the entry (core/numbering.h).
                try {
                    const std::string where = "fixture.slots[" + std::to_string(k) + "]";
                    if (!arr[k].isObject())
                        throw ConfigError("'" + where + "' must be an object");
                    std::set<QString> slot_keys{"port", "baud", "fixture_R_unit", "comment"};
                    slot_keys.insert(slotStreamKeys().begin(), slotStreamKeys().end());
                    const Reader sr(arr[k].toObject(), where, slot_keys);
                    FixtureSlot slot;
                    slot.port = QString::fromStdString(sr.nonEmpty("port"));
                    SlotStreamResult stream = parseSlotStream(arr[k].toObject(), where);  // decoder, rate, units, axes, columns
                    if (!stream.error.empty())
                        throw ConfigError(stream.error);
                    slot.stream = stream.stream;
                    slot.decoder = slot.stream.decoder;
                    slot.baud = int(sr.number("baud", 921600, 50, 20000000, false, true));
                    const QJsonValue rv = arr[k].toObject().value(QLatin1String("fixture_R_unit"));
                    if (!rv.isUndefined()) {
                        const QJsonArray rows = rv.toArray();
                        bool shape = rv.isArray() && rows.size() == 3;
                        for (int i = 0; shape && i < 3; ++i) {
                            const QJsonArray row = rows[i].toArray();
                            shape = rows[i].isArray() && row.size() == 3;
                            for (int j = 0; shape && j < 3; ++j) {
                                shape = row[j].isDouble();
                                slot.fixture_R_unit(i, j) = row[j].toDouble();
                            }
                        }
                        if (!shape)
                            throw ConfigError("'" + where + ".fixture_R_unit' must be a 3x3 list of numbers (row-major)");
                        const Eigen::Matrix3d r = slot.fixture_R_unit;
                        if ((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 ||
                            std::abs(r.determinant() - 1) > 1e-6)
                            throw ConfigError("'" + where + ".fixture_R_unit' is not a rotation (orthonormal, determinant +1)");
                    }
                    for (const FixtureSlot &other : c.fixture_slots)
                        if (other.port == slot.port)
                            throw ConfigError("'" + where + ".port' " + slot.port.toStdString() + " is used by another slot");
                    c.fixture_slots.push_back(slot);
                } catch (const ConfigError &e) {
                    throw ConfigError(slotText(k) + ": " + e.what());
                }
            }
        }
    } catch (const ConfigError &e) {
        return DeviceError{DeviceError::Code::Config, src + e.what(), {}};
    }
    return c;
}

Outcome<StationConfig> loadStationConfig(const QString &path)
{
    std::string bytes;
    try {
        bytes = readInputFile(path.toStdString());
    } catch (const InputFileError &e) {
        return DeviceError{DeviceError::Code::Config, "station " + path.toStdString() + ": " + e.what(), {}};
    }
    return parseStationConfig(QByteArray::fromStdString(bytes), path, QFileInfo(path).absolutePath());
}

StationCapabilities::Chamber chamberCapabilities(const ChamberStation &c)
{
    StationCapabilities::Chamber caps;
    caps.min_set_point_c = c.chamber.limits.min_set_point_c;
    caps.max_set_point_c = c.chamber.limits.max_set_point_c;
    // Without a ramp register the controller only steps (ModbusChamber refuses a ramp).
    caps.max_ramp_c_per_min = c.chamber.map.find(chamber_fn::kRampRate) ? c.chamber.limits.max_ramp_c_per_min : 0;
    caps.table_inside = c.table_inside;
    return caps;
}

}  // namespace imualign::devices
