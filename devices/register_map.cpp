#include "imualign/devices/register_map.h"

#include "imualign/core/errors.h"
#include "imualign/core/input_file.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <set>
#include <stdexcept>

namespace imualign::devices {

const char *codeName(DeviceError::Code code)
{
    switch (code) {
    case DeviceError::Code::Config: return "config";
    case DeviceError::Code::Refused: return "refused";
    case DeviceError::Code::NotConnected: return "not connected";
    case DeviceError::Code::Timeout: return "timeout";
    case DeviceError::Code::Exception: return "exception";
    case DeviceError::Code::Connection: return "connection";
    case DeviceError::Code::Protocol: return "protocol";
    case DeviceError::Code::DeviceFault: return "device fault";
    case DeviceError::Code::Internal: return "internal";
    }
    return "?";
}

const char *kindName(RegisterKind kind)
{
    switch (kind) {
    case RegisterKind::Holding: return "holding";
    case RegisterKind::Input: return "input";
    case RegisterKind::Coil: return "coil";
    case RegisterKind::Discrete: return "discrete";
    }
    return "?";
}

int RegisterSpec::words() const
{
    switch (type) {
    case DataType::U32:
    case DataType::I32:
    case DataType::F32:
        return 2;
    default:
        return 1;
    }
}

const RegisterSpec *RegisterMap::find(const std::string &function) const
{
    const auto it = functions.find(function);
    return it == functions.end() ? nullptr : &it->second;
}

const RegisterSpec &RegisterMap::at(const std::string &function) const
{
    const RegisterSpec *s = find(function);
    if (!s)
        throw PreconditionError("register map has no function '" + function + "'");
    return *s;
}

int RegisterMap::address(const RegisterSpec &spec, int axis) const
{
    return spec.address + (spec.per_axis ? axis * axis_stride : 0);
}

const std::vector<std::string> &requiredStatusBits()
{
    static const std::vector<std::string> bits = {"enabled", "in_motion", "at_rate", "in_position",
                                                  "fault",   "estop",     "door_open"};
    return bits;
}

const std::vector<std::string> &requiredCommandValues()
{
    static const std::vector<std::string> values = {"rate", "position", "stop", "estop", "reset"};
    return values;
}

namespace {

struct MapError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

[[noreturn]] void fail(const std::string &what) { throw MapError(what); }

void rejectUnknownKeys(const QJsonObject &o, const std::set<QString> &known, const std::string &where)
{
    for (auto it = o.begin(); it != o.end(); ++it)
        if (!known.count(it.key()))
            fail(where + ": unknown key '" + it.key().toStdString() + "'");
}

int integer(const QJsonValue &v, const std::string &where, int lo, int hi)
{
    if (!v.isDouble() || v.toDouble() != std::floor(v.toDouble()) || v.toDouble() < lo || v.toDouble() > hi)
        fail(where + " must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v.toInt();
}

Order order(const QJsonValue &v, const std::string &where)
{
    const QString s = v.toString();
    if (s == QLatin1String("big"))
        return Order::Big;
    if (s == QLatin1String("little"))
        return Order::Little;
    fail(where + " must be \"big\" or \"little\", got '" + v.toVariant().toString().toStdString() + "'");
}

std::map<std::string, int> intTable(const QJsonValue &v, const std::string &where, int lo, int hi)
{
    if (!v.isObject())
        fail(where + " must be an object of name: integer");
    std::map<std::string, int> out;
    const QJsonObject o = v.toObject();
    for (auto it = o.begin(); it != o.end(); ++it)
        out[it.key().toStdString()] = integer(it.value(), where + "." + it.key().toStdString(), lo, hi);
    return out;
}

RegisterSpec parseEntry(const std::string &name, const QJsonValue &value)
{
    const std::string where = "function '" + name + "'";
    if (!value.isObject())
        fail(where + " must be an object");
    const QJsonObject o = value.toObject();
    rejectUnknownKeys(o, {"kind", "address", "type", "word_order", "byte_order", "scale", "unit", "per_axis", "bits", "values", "comment"},
                      where);
    RegisterSpec s;
    s.function = name;
    const QString kind = o.value(QStringLiteral("kind")).toString();
    if (kind == QLatin1String("holding"))
        s.kind = RegisterKind::Holding;
    else if (kind == QLatin1String("input"))
        s.kind = RegisterKind::Input;
    else if (kind == QLatin1String("coil"))
        s.kind = RegisterKind::Coil;
    else if (kind == QLatin1String("discrete"))
        s.kind = RegisterKind::Discrete;
    else
        fail(where + ": kind must be holding, input, coil or discrete, got '" + kind.toStdString() + "'");
    if (!o.contains(QStringLiteral("address")))
        fail(where + ": missing key 'address'");
    s.address = integer(o.value(QStringLiteral("address")), where + ": address", 0, 65535);

    const bool bitKind = s.kind == RegisterKind::Coil || s.kind == RegisterKind::Discrete;
    const QString type = o.value(QStringLiteral("type")).toString(bitKind ? QStringLiteral("bool") : QString());
    if (type == QLatin1String("bool"))
        s.type = DataType::Bool;
    else if (type == QLatin1String("u16"))
        s.type = DataType::U16;
    else if (type == QLatin1String("i16"))
        s.type = DataType::I16;
    else if (type == QLatin1String("u32"))
        s.type = DataType::U32;
    else if (type == QLatin1String("i32"))
        s.type = DataType::I32;
    else if (type == QLatin1String("f32"))
        s.type = DataType::F32;
    else
        fail(where + ": unknown type '" + type.toStdString() + "' (u16, i16, u32, i32, f32; bool for coils)");
    if (bitKind != (s.type == DataType::Bool))
        fail(where + ": type '" + type.toStdString() + "' does not fit kind '" + kind.toStdString() + "'");

    if (o.contains(QStringLiteral("word_order")))
        s.word_order = order(o.value(QStringLiteral("word_order")), where + ": word_order");
    if (o.contains(QStringLiteral("byte_order")))
        s.byte_order = order(o.value(QStringLiteral("byte_order")), where + ": byte_order");
    if (o.contains(QStringLiteral("scale"))) {
        const QJsonValue v = o.value(QStringLiteral("scale"));
        if (!v.isDouble() || v.toDouble() == 0 || !std::isfinite(v.toDouble()))
            fail(where + ": scale must be a non-zero number");
        s.scale = v.toDouble();
    }
    s.unit = o.value(QStringLiteral("unit")).toString().toStdString();
    if (o.contains(QStringLiteral("per_axis"))) {
        if (!o.value(QStringLiteral("per_axis")).isBool())
            fail(where + ": per_axis must be true or false");
        s.per_axis = o.value(QStringLiteral("per_axis")).toBool();
    }
    if (o.contains(QStringLiteral("bits"))) {
        if (s.type == DataType::Bool || s.type == DataType::F32)
            fail(where + ": bits need an integer type");
        s.bits = intTable(o.value(QStringLiteral("bits")), where + ": bits", 0, s.words() * 16 - 1);
        std::set<int> used;
        for (const auto &[bit_name, bit] : s.bits)
            if (!used.insert(bit).second)
                fail(where + ": bit " + std::to_string(bit) + " is used twice (" + bit_name + ")");
    }
    if (o.contains(QStringLiteral("values"))) {
        if (s.type == DataType::Bool || s.type == DataType::F32)
            fail(where + ": values need an integer type");
        s.values = intTable(o.value(QStringLiteral("values")), where + ": values", 0, 65535);
    }
    return s;
}

struct Need {
    const char *name;
    bool writable;
    bool numeric;  // must carry a number (not a bool)
};

void validate(const RegisterMap &m)
{
    const Need needs[] = {
        {fn::kModelId, false, true},         {fn::kServoEnable, true, false},     {fn::kCommand, true, true},
        {fn::kRateCommand, true, true},      {fn::kAccelLimit, true, true},      {fn::kPositionCommand, true, true},
        {fn::kHeartbeat, true, true},        {fn::kMeasuredRate, false, true},   {fn::kPosition, false, true},
        {fn::kStatus, false, true},          {fn::kFaultCode, false, true},
    };
    for (const Need &n : needs) {
        const RegisterSpec *s = m.find(n.name);
        if (!s)
            fail(std::string("missing required function '") + n.name + "'");
        if (n.writable && !s->writable())
            fail(std::string("function '") + n.name + "' is written by the driver: kind must be holding or coil, got " +
                 kindName(s->kind));
        if (n.numeric && s->type == DataType::Bool)
            fail(std::string("function '") + n.name + "' must be a register, not a " + kindName(s->kind));
    }
    if (const RegisterSpec *s = m.find(fn::kMoveRate); s && (!s->writable() || s->type == DataType::Bool))
        fail("function 'move_rate' must be a holding register");
    for (const std::string &bit : requiredStatusBits())
        if (!m.at(fn::kStatus).bits.count(bit))
            fail("function 'status': missing bit '" + bit + "'");
    for (const std::string &value : requiredCommandValues())
        if (!m.at(fn::kCommand).values.count(value))
            fail("function 'command': missing value '" + value + "'");

    // Overlaps: every (kind, address) is owned by at most one function and axis.
    std::map<std::pair<RegisterKind, int>, std::string> owner;
    for (const auto &[name, s] : m.functions) {
        const int axes = s.per_axis ? m.axes : 1;
        for (int axis = 0; axis < axes; ++axis) {
            for (int w = 0; w < s.words(); ++w) {
                const int addr = m.address(s, axis) + w;
                if (addr > 65535)
                    fail("function '" + name + "': address " + std::to_string(addr) + " (axis " + std::to_string(axis) +
                         ") is beyond 65535");
                const std::string me = "'" + name + "'" + (s.per_axis && m.axes > 1 ? " axis " + std::to_string(axis) : "");
                auto [it, inserted] = owner.emplace(std::make_pair(s.kind, addr), me);
                if (!inserted)
                    fail("functions " + it->second + " and " + me + " overlap at " + kindName(s.kind) + " address " +
                         std::to_string(addr));
            }
        }
    }
}

}  // namespace

Outcome<RegisterMap> parseRegisterMap(const QByteArray &json, const QString &source)
{
    const std::string src = source.toStdString();
    if (const std::string why = strictJsonProblem(json.toStdString()); !why.empty())
        return DeviceError{DeviceError::Code::Config, "register map " + src + ": " + why, {}};
    const QJsonDocument doc = QJsonDocument::fromJson(json);
    try {
        const QJsonObject o = doc.object();
        rejectUnknownKeys(o, {"version", "name", "axes", "axis_stride", "functions", "comment"}, "top level");
        if (!o.contains(QStringLiteral("version")))
            fail("missing key 'version'");
        if (integer(o.value(QStringLiteral("version")), "version", 0, 1000000) != 1)
            fail("version " + std::to_string(o.value(QStringLiteral("version")).toInt()) + " is not supported (1)");
        RegisterMap m;
        m.name = o.value(QStringLiteral("name")).toString().toStdString();
        m.axes = o.contains(QStringLiteral("axes")) ? integer(o.value(QStringLiteral("axes")), "axes", 1, 3) : 1;
        m.axis_stride = o.contains(QStringLiteral("axis_stride"))
                            ? integer(o.value(QStringLiteral("axis_stride")), "axis_stride", 0, 65535)
                            : 0;
        if (m.axes > 1 && m.axis_stride == 0)
            fail("axis_stride must be > 0 when axes > 1");
        if (!o.value(QStringLiteral("functions")).isObject())
            fail("missing object 'functions'");
        const QJsonObject f = o.value(QStringLiteral("functions")).toObject();
        for (auto it = f.begin(); it != f.end(); ++it)
            m.functions[it.key().toStdString()] = parseEntry(it.key().toStdString(), it.value());
        validate(m);
        return m;
    } catch (const MapError &e) {
        return DeviceError{DeviceError::Code::Config, "register map " + src + ": " + e.what(), {}};
    }
}

Outcome<RegisterMap> loadRegisterMap(const QString &path)
{
    std::string bytes;
    try {
        bytes = readInputFile(path.toStdString());
    } catch (const InputFileError &e) {
        return DeviceError{DeviceError::Code::Config, "register map " + path.toStdString() + ": " + e.what(), {}};
    }
    return parseRegisterMap(QByteArray::fromStdString(bytes), path);
}

QByteArray defaultRegisterMapJson()
{
    QFile file(QStringLiteral(":/imualign/maps/imualign-sim.json"));
    if (!file.open(QIODevice::ReadOnly))
        throw std::logic_error("built-in register map resource missing");
    return file.readAll();
}

RegisterMap defaultRegisterMap()
{
    Outcome<RegisterMap> m = parseRegisterMap(defaultRegisterMapJson(), QStringLiteral("(built-in imualign-sim)"));
    if (!m)
        throw std::logic_error(m.error().message());
    return m.value();
}

}  // namespace imualign::devices
