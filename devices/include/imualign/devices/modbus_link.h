#pragma once
// A blocking Modbus master over libmodbus, RTU or TCP: explicit response and
// byte timeouts, bounded retries with backoff, reconnect on a broken link.
// Every failure is a DeviceError whose context names the register and carries
// the libmodbus message. Not thread-safe: it belongs to one worker thread
// (ModbusRateTable's); tests and tools may use it directly on one thread.

#include "imualign/devices/device_error.h"
#include "imualign/devices/register_map.h"

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

struct _modbus;

namespace imualign::devices {

struct ModbusSettings {
    enum class Transport { Tcp, Rtu };
    Transport transport = Transport::Tcp;
    // TCP
    std::string host = "127.0.0.1";
    int port = 502;
    // RTU
    std::string path;
    int baud = 115200;
    char parity = 'N';   // N, E, O
    int data_bits = 8;
    int stop_bits = 1;
    int unit_id = 1;     // TCP unit id / RTU slave id
    // Timing
    int response_timeout_ms = 200;
    int byte_timeout_ms = 50;
    int retries = 2;           // extra attempts after a timeout or broken link
    int retry_backoff_ms = 20; // doubled after each failed attempt

    std::string describe() const;  // "tcp 127.0.0.1:1502 unit 1" / "rtu /dev/x 115200 8N1 slave 1"
};

// Counts since construction; readable from any thread.
struct LinkCounters {
    std::uint64_t requests = 0;   // Modbus transactions attempted (including retries)
    std::uint64_t retries = 0;    // attempts after the first
    std::uint64_t timeouts = 0;   // attempts that got no (complete) reply
    std::uint64_t reconnects = 0; // link re-opened after a break or a TCP timeout
};

class ModbusLink {
public:
    explicit ModbusLink(ModbusSettings settings);
    ~ModbusLink();
    ModbusLink(const ModbusLink &) = delete;
    ModbusLink &operator=(const ModbusLink &) = delete;

    Status open();
    void close();
    bool isOpen() const { return ctx_ != nullptr; }
    const ModbusSettings &settings() const { return settings_; }
    LinkCounters counters() const;

    // `what` names the function for error messages ("rate_command").
    Status write(RegisterKind kind, int address, const std::vector<std::uint16_t> &words, const std::string &what);
    Outcome<std::vector<std::uint16_t>> read(RegisterKind kind, int address, int count, const std::string &what);

private:
    template <class Op>
    Status attempt(const std::string &context, Op op);

    ModbusSettings settings_;
    _modbus *ctx_ = nullptr;
    bool flush_pending_ = false;
    std::atomic<std::uint64_t> requests_{0}, retries_{0}, timeouts_{0}, reconnects_{0};
};

}  // namespace imualign::devices
