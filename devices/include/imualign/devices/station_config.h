#pragma once
// Station configuration (resources/stations/*.json, format in
// docs/rate-table.md): how to reach the table controller, which register map it
// speaks, and the limits no command may exceed. Minimal on purpose: later
// issues add the IMU ports and the database. Unknown keys are errors naming
// the key.

#include "imualign/core/profile.h"
#include "imualign/core/table_geometry.h"
#include "imualign/devices/device_error.h"
#include "imualign/devices/modbus_chamber.h"
#include "imualign/devices/modbus_rate_table.h"
#include "imualign/devices/slot_stream.h"

#include <QByteArray>
#include <QString>

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace imualign::devices {

// One slot of the fixture: where its unit streams and how the unit sits.
struct FixtureSlot {
    QString port;                      // serial port path
    QString decoder = QStringLiteral("binary");  // "binary" or "text"
    qint32 baud = 921600;
    SlotStream stream;                 // rate, units, axis map, text columns (docs/imu-streams.md)
    // Nominal rotation from the unit frame to the fixture frame (M is then
    // expressed in the unit's own frame); identity by default.
    Eigen::Matrix3d fixture_R_unit = Eigen::Matrix3d::Identity();
};

// The station file's "chamber" section (docs/chamber.md): how to reach the
// chamber controller, its map, the limits no command may exceed, and whether
// the rate table sits inside the chamber.
struct ChamberStation {
    ModbusChamberOptions chamber;   // link, map (loaded), limits
    QString register_map_path;      // as resolved ("builtin" for the compiled-in simulator map)
    bool table_inside = false;      // "table_inside": the table turns inside the chamber
    // "sim_time_scale" (1 .. 100000, default 1): with --simulate, the simulated
    // chamber's seconds per second of the station's clock (imualign-sim
    // --chamber-time-scale); the session applies the profile's soak rules in
    // chamber time (docs/chamber.md). Unused off simulation.
    double sim_time_scale = 1;
};

// What a profile may ask of this chamber (StationCapabilities::chamber, for
// validateProfile): the set-point range and ramp of "chamber.limits" (no ramp
// when the map has no ramp_rate register), table_inside.
StationCapabilities::Chamber chamberCapabilities(const ChamberStation &chamber);

struct StationConfig {
    std::string name;
    QString station_id;                // "id": the station's name in the results database
    QString database_path;             // "database.path"; empty: the user's data directory default
    QString serial_pattern;            // "database.serial_pattern"; empty: the store's default
    QString fixture_id;                // empty when the station file has no fixture
    std::vector<FixtureSlot> fixture_slots;  // 0..16 slots, in slot order
    ModbusTableOptions table;      // link, map (loaded), limits, heartbeat, disable_on_stop
    QString register_map_path;     // as resolved ("builtin" for the compiled-in map)
    std::optional<double> latitude_deg;  // "latitude_deg", -90 .. 90; empty when not given
    std::optional<ChamberStation> chamber;  // "chamber"; empty on a station without one
    // "table.geometry": a two-axis table (axis 0 outer, axis 1 inner; docs/run.md
    // "Table geometry"); empty: a single-axis table, the operator mounts the fixture.
    std::optional<TableGeometry> geometry;
    PositioningSpec positioning;       // "table.geometry.positioning"
};

// base_dir resolves a relative register_map path (the station file's folder).
Outcome<StationConfig> parseStationConfig(const QByteArray &json, const QString &source, const QString &base_dir);
Outcome<StationConfig> loadStationConfig(const QString &path);

}  // namespace imualign::devices
