#pragma once
// Station configuration (resources/stations/*.json, format in
// docs/rate-table.md): how to reach the table controller, which register map it
// speaks, and the limits no command may exceed. Minimal on purpose: later
// issues add the IMU ports and the database. Unknown keys are errors naming
// the key.

#include "imualign/devices/device_error.h"
#include "imualign/devices/modbus_rate_table.h"

#include <QByteArray>
#include <QString>

namespace imualign::devices {

struct StationConfig {
    std::string name;
    ModbusTableOptions table;      // link, map (loaded), limits, heartbeat, disable_on_stop
    QString register_map_path;     // as resolved ("builtin" for the compiled-in map)
};

// base_dir resolves a relative register_map path (the station file's folder).
Outcome<StationConfig> parseStationConfig(const QByteArray &json, const QString &source, const QString &base_dir);
Outcome<StationConfig> loadStationConfig(const QString &path);

}  // namespace imualign::devices
