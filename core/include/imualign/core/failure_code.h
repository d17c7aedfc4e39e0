#pragma once
// Why a run did not pass, as one stable code (PX4's health checks: one event id
// per failure). The engine raises them, the database stores their ids (the
// strings below, unchanged since the first schema, so old databases read the
// same), the operator view and the reports word them. Add a code at the end of
// the enum and of kFailureCodes; never rename an id.

#include <optional>
#include <string>
#include <string_view>

namespace imualign {

enum class FailureCode {
    Config,         // "config": the run's setup is inconsistent (serials, slot count)
    TableComms,     // "table_comms": the table does not answer or refuses a command
    TableFault,     // "table_fault": a drive fault, or the servo did not enable
    Estop,          // "estop": the emergency stop is pressed
    Interlock,      // "interlock": the door is open
    Watchdog,       // "watchdog": the controller's watchdog stopped the table
    SettleTimeout,  // "settle_timeout": the table did not settle or come to rest
    UnitPort,       // "unit_port": a unit's port broke or stayed silent at preflight
    OperatorAbort,  // "operator_abort": the operator (or a signal) aborted the run
    UnitFailed,     // "unit_failed": one or more units failed (or none is left)
    Database,       // "database": the results store failed
    Internal,       // "internal": an unexpected error inside the run
    // A thermal run (issue 21, docs/chamber.md):
    SoakTimeout,    // "soak_timeout": a set point's soak did not settle within its timeout
    ChamberAlarm,   // "chamber_alarm": the chamber reported an alarm, a tripped limit or an open door
    ChamberComms,   // "chamber_comms": the chamber does not answer or refuses a command
};

// The stored id ("estop" ...).
std::string_view failureCodeId(FailureCode code);
inline std::string toString(FailureCode code) { return std::string(failureCodeId(code)); }
// The code of a stored id; empty for an id this build does not know.
std::optional<FailureCode> failureCodeFromId(std::string_view id);

}  // namespace imualign
