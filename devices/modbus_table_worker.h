#pragma once
// Private to devices/: the worker half of ModbusRateTable. Lives on the
// table's QThread and owns the link; everything here runs on that thread.
// It executes the register map's actions (single writes, coils, sequences),
// reads the state (deriving the flags a map does not carry) and feeds the
// heartbeat. The waits for a confirmed state are the facade's
// (modbus_rate_table.cpp): they poll this worker between other calls.

#include "imualign/devices/modbus_rate_table.h"

#include <QObject>
#include <QTimer>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace imualign::devices {

class ModbusRateTable::Worker : public QObject {
public:
    Worker(const ModbusTableOptions &o, ModbusRateTable *owner);

    Outcome<TableIdentity> connectAndIdentify();
    void close();

    // Writes the named values; adjacent registers of one kind go out as one
    // request. Functions absent from the map are skipped.
    Status writeValues(int axis, const std::vector<std::pair<const char *, double>> &values);
    // Runs the map's action (precondition: the map has it); a controller's
    // refusal (Modbus exception) is explained from the status bits.
    Status runAction(int axis, const std::string &action);
    // The rate set point to zero (every stop path and before every enable).
    Status zeroRate(int axis);
    Status commandRate(int axis, double rate_dps, double accel_dps2);
    Status moveTo(int axis, double position_deg, double move_rate_dps, double accel_dps2);
    Outcome<TableState> readState(int axis);

    Status writeHeartbeat();
    void setHeartbeat(bool on);
    LinkCounters counters() const { return link_.counters(); }

private:
    enum class Mode { None, Rate, Position };
    struct AxisCommand {
        Mode mode = Mode::None;
        double rate_dps = 0;      // last rate set point written
        double target_deg = 0;    // last position set point written
    };
    Outcome<double> readValue(const char *name, int axis);
    Status writeStep(int axis, const ActionStep &step, const std::string &action);
    Status explainRefusal(int axis, const std::string &what, const DeviceError &e);
    void deriveFlags(int axis, TableState &t, bool fault_bit) const;
    void reportAsync(const DeviceError &e);

    const ModbusTableOptions &o_;
    ModbusLink link_;
    ModbusRateTable *owner_;
    QTimer *heartbeat_;
    std::uint32_t heartbeat_counter_ = 0;
    bool error_reported_ = false;
    std::vector<AxisCommand> commanded_;
};

}  // namespace imualign::devices
