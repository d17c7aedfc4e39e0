#pragma once
// Device failures as values. Nothing in devices/ throws across a thread or the
// event loop: a failed operation returns a DeviceError, and the CLI/UI decide
// how to show it.

#include <QMetaType>

#include <string>
#include <utility>
#include <variant>

namespace imualign::devices {

struct DeviceError {
    enum class Code {
        Config,        // bad map, bad station file, bad settings
        Refused,       // refused before anything was sent (limits, bad axis)
        NotConnected,  // no link (never connected, or reconnect failed)
        Timeout,       // no (complete) reply within the response timeout, after all retries
        Exception,     // the controller answered with a Modbus exception
        Connection,    // the link broke (reset, pty hang-up) and could not be re-opened
        Protocol,      // reply that makes no sense (wrong length, bad CRC after retries)
        DeviceFault,   // the controller reports a fault / e-stop / interlock / refused command
        Internal,      // worker did not answer: a bug, not a device problem
    };
    Code code = Code::Internal;
    std::string text;     // what failed, for a person
    std::string context;  // where: register (function, kind, address) and the libmodbus message

    std::string message() const { return context.empty() ? text : text + " (" + context + ")"; }
};

const char *codeName(DeviceError::Code code);

// Either a value or a DeviceError.
template <class T>
class Outcome {
public:
    Outcome(T value) : v_(std::move(value)) {}
    Outcome(DeviceError error) : v_(std::move(error)) {}
    bool ok() const { return std::holds_alternative<T>(v_); }
    explicit operator bool() const { return ok(); }
    const T &value() const { return std::get<T>(v_); }
    T &value() { return std::get<T>(v_); }
    const DeviceError &error() const { return std::get<DeviceError>(v_); }

private:
    std::variant<T, DeviceError> v_;
};

struct Done {};
using Status = Outcome<Done>;
inline Status ok() { return Status(Done{}); }

}  // namespace imualign::devices

Q_DECLARE_METATYPE(imualign::devices::DeviceError)
