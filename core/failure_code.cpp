#include "imualign/core/failure_code.h"

#include <array>
#include <utility>

namespace imualign {
namespace {

constexpr std::array<std::pair<FailureCode, std::string_view>, 15> kFailureCodes = {{
    {FailureCode::Config, "config"},
    {FailureCode::TableComms, "table_comms"},
    {FailureCode::TableFault, "table_fault"},
    {FailureCode::Estop, "estop"},
    {FailureCode::Interlock, "interlock"},
    {FailureCode::Watchdog, "watchdog"},
    {FailureCode::SettleTimeout, "settle_timeout"},
    {FailureCode::UnitPort, "unit_port"},
    {FailureCode::OperatorAbort, "operator_abort"},
    {FailureCode::UnitFailed, "unit_failed"},
    {FailureCode::Database, "database"},
    {FailureCode::Internal, "internal"},
    {FailureCode::SoakTimeout, "soak_timeout"},
    {FailureCode::ChamberAlarm, "chamber_alarm"},
    {FailureCode::ChamberComms, "chamber_comms"},
}};

}  // namespace

std::string_view failureCodeId(FailureCode code)
{
    for (const auto &[c, id] : kFailureCodes)
        if (c == code)
            return id;
    return "internal";
}

std::optional<FailureCode> failureCodeFromId(std::string_view id)
{
    for (const auto &[c, known] : kFailureCodes)
        if (known == id)
            return c;
    return std::nullopt;
}

}  // namespace imualign
