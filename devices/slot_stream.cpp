#include "imualign/devices/slot_stream.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>

namespace imualign::devices {
namespace {

struct KeyError {
    std::string text;
};

std::string quoted(const std::string &where, const char *key) { return "'" + where + "." + key + "'"; }

std::optional<QString> optionalText(const QJsonObject &o, const std::string &where, const char *key)
{
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined())
        return std::nullopt;
    if (!v.isString())
        throw KeyError{quoted(where, key) + " must be a string"};
    return v.toString();
}

std::optional<double> optionalPositive(const QJsonObject &o, const std::string &where, const char *key, double hi)
{
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined())
        return std::nullopt;
    const double d = v.toDouble(std::nan(""));
    if (!v.isDouble() || !(d > 0) || d > hi)
        throw KeyError{quoted(where, key) + " must be a number above 0 and at most " + QString::number(hi, 'g', 12).toStdString()};
    return d;
}

std::vector<TextColumn> parseColumns(const QJsonValue &v, const std::string &where)
{
    const std::string key = quoted(where, "columns");
    if (!v.isArray() || v.toArray().isEmpty() || v.toArray().size() > kMaxTextFields)
        throw KeyError{key + " must be a list of 1 to " + std::to_string(kMaxTextFields) + " column names"};
    static const std::pair<const char *, TextColumn> names[] = {
        {"gx", TextColumn::Gx}, {"gy", TextColumn::Gy}, {"gz", TextColumn::Gz}, {"ax", TextColumn::Ax},
        {"ay", TextColumn::Ay}, {"az", TextColumn::Az}, {"temp_c", TextColumn::TempC}, {"skip", TextColumn::Skip}};
    std::vector<TextColumn> cols;
    int seen[8] = {};
    const QJsonArray a = v.toArray();
    for (qsizetype k = 0; k < a.size(); ++k) {
        const QString name = a[k].toString();
        const auto it = std::find_if(std::begin(names), std::end(names), [&](const auto &n) { return name == QLatin1String(n.first); });
        if (!a[k].isString() || it == std::end(names))
            throw KeyError{"'" + where + ".columns[" + std::to_string(k) + "]' must be one of gx, gy, gz, ax, ay, az, temp_c, skip"};
        if (it->second != TextColumn::Skip && seen[int(it->second)]++)
            throw KeyError{key + ": '" + name.toStdString() + "' appears twice"};
        cols.push_back(it->second);
    }
    if (!seen[int(TextColumn::Gx)] || !seen[int(TextColumn::Gy)] || !seen[int(TextColumn::Gz)])
        throw KeyError{key + " must name gx, gy and gz"};
    const int accel = seen[int(TextColumn::Ax)] + seen[int(TextColumn::Ay)] + seen[int(TextColumn::Az)];
    if (accel != 0 && accel != 3)
        throw KeyError{key + " must name all of ax, ay, az or none"};
    return cols;
}

void parseGyroUnit(const QJsonObject &o, const std::string &where, SlotStream &s)
{
    const bool text = s.decoder == QLatin1String("text");
    const QString unit = optionalText(o, where, "gyro_unit").value_or(text ? QStringLiteral("dps") : QStringLiteral("counts"));
    const std::optional<double> scale = optionalPositive(o, where, "gyro_scale_dps", 1e6);
    if (unit == QLatin1String("counts")) {
        if (text && !scale)
            throw KeyError{"missing key " + quoted(where, "gyro_scale_dps") + ": counts need their scale (deg/s per count)"};
        if (text) {
            s.text.gyro_unit = TextFormat::GyroUnit::Counts;
            s.text.gyro_scale_dps = *scale;
        } else if (scale) {
            s.scale.gyro_lsb_dps = *scale;
        }
        return;
    }
    if (unit != QLatin1String("dps") && unit != QLatin1String("rad_s"))
        throw KeyError{quoted(where, "gyro_unit") + " must be \"dps\", \"rad_s\" or \"counts\""};
    if (!text)
        throw KeyError{quoted(where, "gyro_unit") + " must be \"counts\" for binary frames (they carry integers; give gyro_scale_dps)"};
    if (scale)
        throw KeyError{quoted(where, "gyro_scale_dps") + " is only for gyro_unit \"counts\""};
    s.text.gyro_unit = unit == QLatin1String("rad_s") ? TextFormat::GyroUnit::Rps : TextFormat::GyroUnit::Dps;
}

}  // namespace

const std::vector<QString> &slotStreamKeys()
{
    static const std::vector<QString> keys{QStringLiteral("decoder"),        QStringLiteral("rate_hz"),
                                           QStringLiteral("gyro_unit"),      QStringLiteral("gyro_scale_dps"),
                                           QStringLiteral("accel_unit"),     QStringLiteral("axes"),
                                           QStringLiteral("columns")};
    return keys;
}

SlotStreamResult parseSlotStream(const QJsonObject &o, const std::string &where)
{
    SlotStreamResult r;
    SlotStream &s = r.stream;
    try {
        s.decoder = optionalText(o, where, "decoder").value_or(QStringLiteral("binary"));
        if (s.decoder != QLatin1String("binary") && s.decoder != QLatin1String("text"))
            throw KeyError{quoted(where, "decoder") + " must be \"binary\" or \"text\""};
        const bool text = s.decoder == QLatin1String("text");
        const std::optional<double> rate = optionalPositive(o, where, "rate_hz", 100000);
        if (text && !rate)
            throw KeyError{"missing key " + quoted(where, "rate_hz") + ": text lines carry no timestamps, declare the IMU's output rate"};
        s.rate_hz = rate.value_or(0);
        if (text)
            s.text.rate_hz = s.rate_hz;
        parseGyroUnit(o, where, s);
        if (const std::optional<QString> a = optionalText(o, where, "accel_unit")) {
            if (!text)
                throw KeyError{quoted(where, "accel_unit") + " is only for text lines (binary frames carry counts)"};
            if (*a != QLatin1String("g") && *a != QLatin1String("m_s2"))
                throw KeyError{quoted(where, "accel_unit") + " must be \"g\" or \"m_s2\""};
            s.text.accel_unit = *a == QLatin1String("g") ? TextFormat::AccelUnit::G : TextFormat::AccelUnit::Mps2;
        }
        if (const std::optional<QString> a = optionalText(o, where, "axes")) {
            const std::optional<AxisMap> m = parseAxisMap(a->toStdString());
            if (!m)
                throw KeyError{quoted(where, "axes") + " must name x, y and z once each, with optional signs, e.g. \"-y,x,z\""};
            s.axes = *m;
        }
        if (o.contains(QLatin1String("columns"))) {
            if (!text)
                throw KeyError{quoted(where, "columns") + " is only for text lines"};
            s.text.columns = parseColumns(o.value(QLatin1String("columns")), where);
        }
    } catch (const KeyError &e) {
        r.error = e.text;
    }
    return r;
}

// ---- rate check -------------------------------------------------------------

namespace {
constexpr double kSettleS = 0.25;  // skip what the port held before it was read
}  // namespace

StreamRateCheck::StreamRateCheck(double declared_hz, bool device_timestamps, double window_s, double tolerance)
    : declared_hz_(declared_hz), window_s_(window_s), tolerance_(tolerance), device_time_(device_timestamps)
{
}

StreamRateCheck::State StreamRateCheck::decide(double measured_hz)
{
    measured_hz_ = measured_hz;
    state_ = std::abs(measured_hz / declared_hz_ - 1.0) > tolerance_ ? State::Mismatch : State::Ok;
    return state_;
}

StreamRateCheck::State StreamRateCheck::add(const std::vector<ImuSample> &batch, std::int64_t host_ns)
{
    if (state_ != State::Measuring || batch.empty())
        return state_;
    if (t0_ns_ < 0)
        t0_ns_ = host_ns;
    const double since_open = double(host_ns - t0_ns_) * 1e-9;
    if (since_open < kSettleS)
        return state_;
    if (device_time_) {
        if (!have_device_) {
            have_device_ = true;
            seq0_ = batch.front().device_sequence;
            dev0_s_ = batch.front().device_time_s;
        }
        const double span = batch.back().device_time_s - dev0_s_;
        if (span >= window_s_)
            return decide(double(batch.back().device_sequence - seq0_) / span);
        if (since_open < kSettleS + 3 * window_s_)
            return state_;
        device_time_ = false;  // the timestamps do not advance: time the arrivals instead
        count_ = 0;
        first_ = last_ = Mark{};
        t0_ns_ = host_ns - std::int64_t(kSettleS * 1e9);
        return state_;
    }
    count_ += batch.size();
    const double t = since_open - kSettleS - window_begin_s_;  // within the current window
    const Mark m{t - double(count_) / declared_hz_, host_ns, count_, true};
    const double block = window_s_ / 4;
    if (!first_.set || (t < block && m.offset_s < first_.offset_s))
        first_ = m;
    if (t >= window_s_ - block && (!last_.set || m.offset_s < last_.offset_s))
        last_ = m;
    if (t < window_s_ || !last_.set || last_.host_ns <= first_.host_ns)
        return state_;
    const double hz = double(last_.count - first_.count) / (double(last_.host_ns - first_.host_ns) * 1e-9);
    // Within the tolerance: done. Off: only when the next window agrees within
    // 1 % (a busy machine that holds batches up gives scattered figures, a
    // stream at another rate the same figure twice); else measure again.
    if (std::abs(hz / declared_hz_ - 1.0) <= tolerance_ || (previous_hz_ > 0 && std::abs(hz / previous_hz_ - 1.0) < 0.01))
        return decide(hz);
    previous_hz_ = hz;
    window_begin_s_ += t;
    first_ = last_ = Mark{};
    return state_;
}

}  // namespace imualign::devices
