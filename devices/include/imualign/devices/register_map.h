#pragma once
// Register map of a rate-table controller, loaded from JSON (format:
// docs/rate-table.md). A new controller is supported by writing a map file:
// every function the driver uses names its register kind, address, data type,
// word and byte order, scale and unit, and status flags name their bits.

#include "imualign/devices/device_error.h"

#include <QByteArray>
#include <QString>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace imualign::devices {

enum class RegisterKind { Holding, Input, Coil, Discrete };
enum class DataType { Bool, U16, I16, U32, I32, F32 };
enum class Order { Big, Little };

struct RegisterSpec {
    std::string function;  // e.g. "rate_command"
    RegisterKind kind = RegisterKind::Holding;
    int address = 0;       // 0-based protocol address of axis 0
    DataType type = DataType::U16;
    Order word_order = Order::Big;  // Big: most significant word first (32-bit types)
    Order byte_order = Order::Big;  // Big: most significant byte first within a word
    double scale = 1.0;    // engineering value = raw * scale
    std::string unit;
    bool per_axis = true;  // address + axis * axis_stride
    std::map<std::string, int> bits;    // status flags: name -> bit position
    std::map<std::string, int> values;  // enumerations (command codes): name -> raw value

    int words() const;     // 16-bit registers (or bits) occupied: 1 or 2
    bool writable() const { return kind == RegisterKind::Holding || kind == RegisterKind::Coil; }
};

struct RegisterMap {
    std::string name;
    int axes = 1;
    int axis_stride = 0;
    std::map<std::string, RegisterSpec> functions;

    const RegisterSpec *find(const std::string &function) const;
    const RegisterSpec &at(const std::string &function) const;  // precondition: validated map
    int address(const RegisterSpec &spec, int axis) const;
};

// Names the driver needs (validated at load).
namespace fn {
inline constexpr const char *kModelId = "model_id";
inline constexpr const char *kFirmware = "firmware_version";  // optional
inline constexpr const char *kServoEnable = "servo_enable";
inline constexpr const char *kCommand = "command";
inline constexpr const char *kRateCommand = "rate_command";
inline constexpr const char *kAccelLimit = "accel_limit";
inline constexpr const char *kPositionCommand = "position_command";
inline constexpr const char *kMoveRate = "move_rate";
inline constexpr const char *kHeartbeat = "heartbeat";
inline constexpr const char *kMeasuredRate = "measured_rate";
inline constexpr const char *kPosition = "position";
inline constexpr const char *kStatus = "status";
inline constexpr const char *kFaultCode = "fault_code";
}  // namespace fn

// Status bits and command values every map must define.
const std::vector<std::string> &requiredStatusBits();    // enabled, in_motion, at_rate, in_position, fault, estop, door_open
const std::vector<std::string> &requiredCommandValues();  // rate, position, stop, estop, reset

// Parses and validates; the error text names the entry (and key) at fault.
// `source` is used in messages (usually the file path).
Outcome<RegisterMap> parseRegisterMap(const QByteArray &json, const QString &source);
Outcome<RegisterMap> loadRegisterMap(const QString &path);
// The simulator's map, compiled in (resources/maps/imualign-sim.json).
RegisterMap defaultRegisterMap();
QByteArray defaultRegisterMapJson();

const char *kindName(RegisterKind kind);

}  // namespace imualign::devices
