#pragma once
// RAII guard for a run: however the scope is left (done, abort, fault,
// exception), the table is commanded to stop (and disabled where the station
// says so) and the heartbeat ends. Errors of that last stop are kept, not
// thrown: read them with lastError() before the guard goes away if you care.

#include "imualign/devices/rate_table.h"

#include <optional>

namespace imualign::devices {

class SafeStop {
public:
    explicit SafeStop(RateTable &table) : table_(table) { table_.setRunActive(true); }
    ~SafeStop() { stopNow(); }
    SafeStop(const SafeStop &) = delete;
    SafeStop &operator=(const SafeStop &) = delete;

    // Stops now (idempotent); the destructor then does nothing more.
    Status stopNow()
    {
        if (done_)
            return ok();
        done_ = true;
        Status s = table_.stopAll();
        table_.setRunActive(false);
        if (!s)
            error_ = s.error();
        return s;
    }
    const std::optional<DeviceError> &lastError() const { return error_; }

private:
    RateTable &table_;
    bool done_ = false;
    std::optional<DeviceError> error_;
};

}  // namespace imualign::devices
