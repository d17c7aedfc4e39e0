#include "imualign/devices/modbus_link.h"

#include <modbus.h>

#include <cerrno>
#include <chrono>
#include <thread>

namespace imualign::devices {

std::string ModbusSettings::describe() const
{
    if (transport == Transport::Tcp)
        return "tcp " + host + ":" + std::to_string(port) + " unit " + std::to_string(unit_id);
    return "rtu " + path + " " + std::to_string(baud) + " " + std::to_string(data_bits) + std::string(1, parity) +
           std::to_string(stop_bits) + " slave " + std::to_string(unit_id);
}

ModbusLink::ModbusLink(ModbusSettings settings) : settings_(std::move(settings)) {}

ModbusLink::~ModbusLink() { close(); }

LinkCounters ModbusLink::counters() const
{
    return LinkCounters{requests_.load(), retries_.load(), timeouts_.load(), reconnects_.load()};
}

void ModbusLink::close()
{
    if (ctx_) {
        modbus_close(ctx_);
        modbus_free(ctx_);
        ctx_ = nullptr;
    }
}

Status ModbusLink::open()
{
    close();
    const ModbusSettings &s = settings_;
    if (s.transport == ModbusSettings::Transport::Tcp)
        ctx_ = modbus_new_tcp(s.host.c_str(), s.port);
    else
        ctx_ = modbus_new_rtu(s.path.c_str(), s.baud, s.parity, s.data_bits, s.stop_bits);
    if (!ctx_)
        return DeviceError{DeviceError::Code::Config, "cannot create the Modbus context",
                           s.describe() + ": " + modbus_strerror(errno)};
    modbus_set_slave(ctx_, s.unit_id);
    // Retries, flushing and reconnects are ours (bounded); libmodbus' own
    // recovery would retry a dead link forever.
    modbus_set_error_recovery(ctx_, MODBUS_ERROR_RECOVERY_NONE);
    modbus_set_response_timeout(ctx_, uint32_t(s.response_timeout_ms / 1000), uint32_t(s.response_timeout_ms % 1000) * 1000);
    modbus_set_byte_timeout(ctx_, uint32_t(s.byte_timeout_ms / 1000), uint32_t(s.byte_timeout_ms % 1000) * 1000);
    // Note: no modbus_rtu_set_serial_mode(RS485): a pty (and most USB adapters) refuse it.
    if (modbus_connect(ctx_) != 0) {
        const std::string msg = modbus_strerror(errno);
        close();
        return DeviceError{DeviceError::Code::Connection, "cannot connect to the table controller",
                           s.describe() + ": " + msg};
    }
    return ok();
}

namespace {

// "reading state at input 10+5" (built with append: GCC 12 warns falsely on the operator+ chain).
std::string describeRegisters(const char *verb, const std::string &what, RegisterKind kind, int address, int count)
{
    std::string s(verb);
    s.append(" ").append(what).append(" at ").append(kindName(kind)).append(" ").append(std::to_string(address));
    if (count > 1)
        s.append("+").append(std::to_string(count - 1));
    return s;
}

bool isException(int e) { return e > MODBUS_ENOBASE && e <= MODBUS_ENOBASE + MODBUS_EXCEPTION_GATEWAY_TARGET; }
bool isProtocol(int e) { return e == EMBBADCRC || e == EMBBADDATA || e == EMBMDATA || e == EMBBADSLAVE || e == EMBBADEXC; }

}  // namespace

template <class Op>
Status ModbusLink::attempt(const std::string &context, Op op)
{
    const ModbusSettings &s = settings_;
    int backoff = s.retry_backoff_ms;
    DeviceError last{DeviceError::Code::NotConnected, "", ""};
    for (int i = 0; i <= s.retries; ++i) {
        if (i > 0) {
            std::this_thread::sleep_for(std::chrono::milliseconds(backoff));  // bounded backoff between attempts
            backoff *= 2;
        }
        if (flush_pending_ && ctx_) {
            modbus_flush(ctx_);
            flush_pending_ = false;
        }
        if (i > 0)
            ++retries_;
        if (!ctx_) {
            if (i > 0)
                ++reconnects_;
            if (Status o = open(); !o) {
                last = o.error();
                continue;
            }
        }
        errno = 0;
        ++requests_;
        if (op(ctx_) >= 0)
            return ok();
        const int e = errno;
        const std::string where = context + ", " + s.describe() + ": " + modbus_strerror(e);
        if (isException(e))
            return DeviceError{DeviceError::Code::Exception, "the controller answered with a Modbus exception", where};
        if (e == ETIMEDOUT) {
            ++timeouts_;
            last = {DeviceError::Code::Timeout,
                    "no reply within " + std::to_string(s.response_timeout_ms) + " ms (" + std::to_string(i + 1) + " attempts)",
                    where};
            // A late reply would answer our next request. TCP: start a fresh
            // connection; RTU: the retry's backoff lets it arrive, then flush.
            if (s.transport == ModbusSettings::Transport::Tcp)
                close();
            else
                flush_pending_ = true;
        } else if (isProtocol(e)) {
            last = {DeviceError::Code::Protocol, "bad reply (" + std::to_string(i + 1) + " attempts)", where};
            modbus_flush(ctx_);
        } else {
            // Broken link: reset, pipe, hang-up. Reopen on the next attempt.
            last = {DeviceError::Code::Connection, "link to the table controller broke", where};
            close();
        }
    }
    return last;
}

Status ModbusLink::write(RegisterKind kind, int address, const std::vector<std::uint16_t> &words, const std::string &what)
{
    const std::string context = describeRegisters("writing", what, kind, address, int(words.size()));
    if (kind != RegisterKind::Holding && kind != RegisterKind::Coil)
        return DeviceError{DeviceError::Code::Config, "register kind is read-only", context};
    return attempt(context, [&](modbus_t *c) {
        if (kind == RegisterKind::Coil) {
            if (words.size() == 1)
                return modbus_write_bit(c, address, words[0] ? 1 : 0);
            std::vector<std::uint8_t> bits(words.begin(), words.end());
            return modbus_write_bits(c, address, int(bits.size()), bits.data());
        }
        if (words.size() == 1)
            return modbus_write_register(c, address, words[0]);
        return modbus_write_registers(c, address, int(words.size()), words.data());
    });
}

Outcome<std::vector<std::uint16_t>> ModbusLink::read(RegisterKind kind, int address, int count, const std::string &what)
{
    const std::string context = describeRegisters("reading", what, kind, address, count);
    std::vector<std::uint16_t> out(static_cast<size_t>(count));
    Status s = attempt(context, [&](modbus_t *c) {
        int rc = -1;
        if (kind == RegisterKind::Holding)
            rc = modbus_read_registers(c, address, count, out.data());
        else if (kind == RegisterKind::Input)
            rc = modbus_read_input_registers(c, address, count, out.data());
        else {
            std::vector<std::uint8_t> bits(static_cast<size_t>(count));
            rc = kind == RegisterKind::Coil ? modbus_read_bits(c, address, count, bits.data())
                                            : modbus_read_input_bits(c, address, count, bits.data());
            for (int i = 0; rc >= 0 && i < count; ++i)
                out[size_t(i)] = bits[size_t(i)];
        }
        if (rc >= 0 && rc != count) {
            errno = EMBBADDATA;
            return -1;
        }
        return rc;
    });
    if (!s)
        return s.error();
    return out;
}

}  // namespace imualign::devices
