#pragma once
// Private to core/profile*.cpp: the strict JSON object reader the profile
// parser is built from (every key consumed or an error naming it), and the
// thermal section's parser and checks (profile_thermal.cpp).

#include "imualign/core/errors.h"
#include "imualign/core/profile.h"

#include <QJsonArray>
#include <QJsonObject>

#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace imualign::profile_detail {


[[noreturn]] inline void fail(const std::string &where, const std::string &why)
{
    throw PreconditionError(where + ": " + why);
}

// A JSON object read strictly: every key must be consumed or declared known.
class Reader {
public:
    Reader(const QJsonObject &o, std::string where) : o_(o), where_(std::move(where)) {}

    std::string key(const char *k) const { return where_ + "." + k; }
    bool has(const char *k) const { return o_.contains(QLatin1String(k)); }

    QJsonValue take(const char *k, bool required)
    {
        used_.insert(k);
        if (!o_.contains(QLatin1String(k))) {
            if (required)
                fail(key(k), "missing");
            return QJsonValue(QJsonValue::Undefined);
        }
        return o_.value(QLatin1String(k));
    }
    double number(const char *k, bool required, double fallback, double lo, double hi)
    {
        const QJsonValue v = take(k, required);
        if (v.isUndefined())
            return fallback;
        if (!v.isDouble())
            fail(key(k), "must be a number");
        const double x = v.toDouble();
        if (!std::isfinite(x) || x < lo || x > hi)
            fail(key(k), formatNumber(x) + " is outside [" + formatNumber(lo) + ", " + formatNumber(hi) + "]");
        return x;
    }
    int integer(const char *k, bool required, int fallback, int lo, int hi)
    {
        const double x = number(k, required, fallback, lo, hi);
        if (x != std::floor(x))
            fail(key(k), "must be a whole number");
        return int(x);
    }
    std::string text(const char *k, bool required, const std::string &fallback)
    {
        const QJsonValue v = take(k, required);
        if (v.isUndefined())
            return fallback;
        if (!v.isString())
            fail(key(k), "must be a string");
        return v.toString().toStdString();
    }
    bool boolean(const char *k, bool fallback)
    {
        const QJsonValue v = take(k, false);
        if (v.isUndefined())
            return fallback;
        if (!v.isBool())
            fail(key(k), "must be true or false");
        return v.toBool();
    }
    QJsonObject object(const char *k, bool required)
    {
        const QJsonValue v = take(k, required);
        if (v.isUndefined())
            return {};
        if (!v.isObject())
            fail(key(k), "must be an object");
        return v.toObject();
    }
    QJsonArray array(const char *k, bool required)
    {
        const QJsonValue v = take(k, required);
        if (v.isUndefined())
            return {};
        if (!v.isArray())
            fail(key(k), "must be a list");
        return v.toArray();
    }
    // Unknown keys are errors: a typo must not silently fall back to a default.
    void finish() const
    {
        for (auto it = o_.begin(); it != o_.end(); ++it) {
            if (!used_.count(it.key().toStdString()))
                fail(where_ + "." + it.key().toStdString(), "unknown key");
        }
    }

private:
    QJsonObject o_;
    std::string where_;
    std::set<std::string> used_;
};

// The profile's "thermal" section (docs/chamber.md), strictly: errors name
// "<where>.set_points[2].set_point_c". Checks what the plan needs by itself
// (enough fitted set points for the model order, distinct set points, one
// held-out point inside the fitted range, the reference a fitted one, the
// soak rules valid).
ThermalPlan readThermal(const QJsonObject &o, const std::string &where);
// validateProfile's thermal checks against the station's chamber; each
// problem names its key ("thermal.set_points[4].set_point_c: ...").
void validateThermal(const ThermalPlan &plan, const StationCapabilities &station, std::vector<std::string> &problems);

}  // namespace imualign::profile_detail
