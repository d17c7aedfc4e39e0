#include "imualign/core/profile.h"

#include "profile_reader.h"

#include "imualign/core/errors.h"
#include "imualign/core/input_file.h"
#include "imualign/core/table_geometry.h"

#include <Eigen/Eigenvalues>

#include <QCryptographicHash>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <set>

namespace imualign {

using profile_detail::fail;
using profile_detail::Reader;

namespace {

SettleCriteria readSettle(const QJsonObject &o, const std::string &where, const SettleCriteria &base)
{
    Reader r(o, where);
    SettleCriteria s = base;
    s.tolerance_dps = r.number("tolerance_dps", false, base.tolerance_dps, 1e-6, 100);
    s.time_s = r.number("time_s", false, base.time_s, 0, 600);
    s.timeout_s = r.number("timeout_s", false, base.timeout_s, 0.01, 3600);
    s.retries = r.integer("retries", false, base.retries, 0, 10);
    const std::string mode = r.text("mode", false, base.mode == SettleCriteria::Mode::Noise ? "noise" : "hold");
    if (mode != "hold" && mode != "noise")
        fail(r.key("mode"), "'" + mode + "' is not \"hold\" or \"noise\"");
    s.mode = mode == "noise" ? SettleCriteria::Mode::Noise : SettleCriteria::Mode::Hold;
    r.finish();
    return s;
}

}  // namespace

std::optional<Eigen::Vector3d> fixtureAxisVector(const std::string &axis)
{
    if (axis.size() != 2 || (axis[0] != '+' && axis[0] != '-'))
        return std::nullopt;
    const std::string names = "xyz";
    const auto k = names.find(axis[1]);
    if (k == std::string::npos)
        return std::nullopt;
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    v[Eigen::Index(k)] = axis[0] == '+' ? 1.0 : -1.0;
    return v;
}

std::string fixtureAxisText(const Eigen::Vector3d &v)
{
    for (const char *name : {"+x", "-x", "+y", "-y", "+z", "-z"})
        if ((*fixtureAxisVector(name) - v).cwiseAbs().maxCoeff() <= 1e-9)
            return name;
    return vectorText(v);
}

std::string toString(StepPhase phase)
{
    return phase == StepPhase::Calibration ? "calibration" : "verification";
}

std::string toString(RateOrder order)
{
    return order == RateOrder::PlusMinus ? "+-" : "+--+";
}

namespace {

// name, profile_version, description and the optional product object.
void readIdentity(Reader &top, const std::string &source, Profile &p)
{
    p.name = top.text("name", true, "");
    if (p.name.empty())
        fail(top.key("name"), "must not be empty");
    p.version = top.text("profile_version", true, "");
    if (p.version.empty())
        fail(top.key("profile_version"), "must not be empty");
    p.description = top.text("description", false, "");
    if (top.has("product")) {
        Reader r(top.object("product", true), source + ".product");
        p.product_model = r.text("model", false, "");
        p.product_part_number = r.text("part_number", false, "");
        for (const auto &[key, value] : {std::pair{"model", &p.product_model}, std::pair{"part_number", &p.product_part_number}})
            if (value->size() > 64)
                fail(r.key(key), "longer than 64 characters");
        r.finish();
    }
}

AveragingSpec readAveraging(const QJsonObject &o, const std::string &where, AveragingSpec a)
{
    Reader r(o, where);
    const std::string mode = r.text("mode", true, "");
    if (mode == "fixed") {
        a.mode = AveragingSpec::Mode::Fixed;
        a.time_s = r.number("time_s", true, 0, 1e-3, 3600);
    } else if (mode == "auto") {
        a.mode = AveragingSpec::Mode::Auto;
        a.accuracy_deg = r.number("accuracy_deg", true, 0, 1e-6, 10);
        a.noise_ratio = r.number("noise_ratio", true, 0, 1, 1000);
        a.min_s = r.number("min_s", true, 0, 1e-3, 3600);
        a.max_s = r.number("max_s", true, 0, 1e-3, 3600);
        if (a.max_s < a.min_s)
            fail(r.key("max_s"), formatNumber(a.max_s) + " is less than min_s " + formatNumber(a.min_s));
    } else {
        fail(r.key("mode"), "'" + mode + "' is not \"fixed\" or \"auto\"");
    }
    a.whole_revolutions = r.boolean("whole_revolutions", a.whole_revolutions);
    r.finish();
    return a;
}

// "axis": a named fixture axis, or a list of three numbers (any length but zero).
void readStepAxis(Reader &r, ProfileStep &s)
{
    const QJsonValue v = r.take("axis", true);
    if (v.isArray()) {
        const QJsonArray a = v.toArray();
        Eigen::Vector3d d = Eigen::Vector3d::Zero();
        bool ok = a.size() == 3;
        for (qsizetype k = 0; ok && k < 3; ++k) {
            ok = a[k].isDouble() && std::isfinite(a[k].toDouble());
            d[Eigen::Index(k)] = ok ? a[k].toDouble() : 0.0;
        }
        if (!ok || !(d.norm() > 1e-9))
            fail(r.key("axis"), "a vector must be a list of three numbers, not all zero (e.g. [1, 1, 0])");
        s.axis_fixture = d.normalized();
        s.axis = fixtureAxisText(s.axis_fixture);
        return;
    }
    if (!v.isString())
        fail(r.key("axis"), "must be +x, -x, +y, -y, +z, -z or a vector [x, y, z]");
    s.axis = v.toString().toStdString();
    const auto named = fixtureAxisVector(s.axis);
    if (!named)
        fail(r.key("axis"), "'" + s.axis + "' is not +x, -x, +y, -y, +z, -z or a vector [x, y, z]");
    s.axis_fixture = *named;
}

ProfileStep readStep(const QJsonValue &v, const std::string &where, const SettleCriteria &settle)
{
    if (!v.isObject())
        fail(where, "must be an object");
    Reader r(v.toObject(), where);
    ProfileStep s;
    const std::string phase = r.text("phase", true, "");
    if (phase == "calibration")
        s.phase = StepPhase::Calibration;
    else if (phase == "verification")
        s.phase = StepPhase::Verification;
    else
        fail(r.key("phase"), "'" + phase + "' is not \"calibration\" or \"verification\"");
    readStepAxis(r, s);
    const QJsonArray rates = r.array("rates_dps", true);
    if (rates.isEmpty())
        fail(r.key("rates_dps"), "must list at least one rate");
    for (qsizetype k = 0; k < rates.size(); ++k) {
        const std::string rk = r.key("rates_dps") + "[" + std::to_string(k) + "]";
        if (!rates[k].isDouble() || !(rates[k].toDouble() > 0) || !std::isfinite(rates[k].toDouble()))
            fail(rk, "must be a rate magnitude > 0 (both signs are run)");
        s.rates_dps.push_back(rates[k].toDouble());
    }
    const std::string order = r.text("order", false, s.phase == StepPhase::Calibration ? "+--+" : "+-");
    if (order == "+-")
        s.order = RateOrder::PlusMinus;
    else if (order == "+--+")
        s.order = RateOrder::PlusMinusMinusPlus;
    else
        fail(r.key("order"), "'" + order + "' is not \"+-\" or \"+--+\"");
    if (r.has("accel_dps2"))
        s.accel_dps2 = r.number("accel_dps2", true, 0, 1e-3, 1e6);
    if (r.has("settle"))
        s.settle = readSettle(r.object("settle", true), r.key("settle"), settle);
    if (r.has("averaging_s"))
        s.averaging_s = r.number("averaging_s", true, 0, 1e-3, 3600);
    r.finish();
    return s;
}

ProfileLimits readLimits(const QJsonObject &o, const std::string &where, ProfileLimits l)
{
    Reader r(o, where);
    l.version = r.text("version", true, "");
    if (l.version.empty())
        fail(r.key("version"), "must not be empty");
    l.max_residual_misalignment_deg = r.number("max_residual_misalignment_deg", true, 0, 0, 90);
    l.max_residual_scale_error_ppm = r.number("max_residual_scale_error_ppm", true, 0, 0, 1e6);
    l.max_uncertainty_deg = r.number("max_uncertainty_deg", true, 0, 0, 90);
    l.max_dropped_fraction = r.number("max_dropped_fraction", true, 0, 0, 1);
    l.max_misalignment_deg = r.number("max_misalignment_deg", false, l.max_misalignment_deg, 0, 90);
    l.max_scale_error_ppm = r.number("max_scale_error_ppm", false, l.max_scale_error_ppm, 0, 1e6);
    r.finish();
    return l;
}

}  // namespace

Profile parseProfile(const std::string &json, const std::string &source)
{
    if (const std::string why = strictJsonProblem(json); !why.empty())
        fail(source, why);
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(json));
    Reader top(doc.object(), source);
    const std::string format = top.text("format", true, "");
    if (format != "imualign profile")
        fail(top.key("format"), "'" + format + "' is not \"imualign profile\"");
    const int version = top.integer("version", true, 0, 0, 1000);
    if (version != 1)
        fail(top.key("version"), std::to_string(version) + " is not a version this software reads (1)");

    Profile p;
    readIdentity(top, source, p);
    {
        Reader r(top.object("static_capture", true), source + ".static_capture");
        p.static_capture_s = r.number("duration_s", true, 0, 1, 24 * 3600);
        r.finish();
    }
    {
        Reader r(top.object("motion", true), source + ".motion");
        p.accel_dps2 = r.number("accel_dps2", true, 0, 1e-3, 1e6);
        if (r.has("settle"))
            p.settle = readSettle(r.object("settle", true), source + ".motion.settle", p.settle);
        r.finish();
    }
    p.averaging = readAveraging(top.object("averaging", true), source + ".averaging", p.averaging);
    const QJsonArray steps = top.array("steps", true);
    if (steps.isEmpty())
        fail(top.key("steps"), "must list at least one step");
    for (qsizetype i = 0; i < steps.size(); ++i)
        p.steps.push_back(readStep(steps[i], source + ".steps[" + std::to_string(i) + "]", p.settle));
    p.limits = readLimits(top.object("limits", true), source + ".limits", p.limits);
    if (top.has("thermal"))
        p.thermal = profile_detail::readThermal(top.object("thermal", true), source + ".thermal");
    top.finish();

    // Every unit axis must be calibrated, or M cannot be determined: the
    // calibration directions must span all three (named axes: x, y and z).
    Eigen::Matrix3d gram = Eigen::Matrix3d::Zero();
    for (const ProfileStep &s : p.steps) {
        if (s.phase == StepPhase::Calibration)
            gram += s.axis_fixture * s.axis_fixture.transpose();
    }
    if (Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(gram).eigenvalues().minCoeff() < 0.1)
        fail(top.key("steps"), "calibration steps must turn about all three fixture axes x, y and z (or directions that span them)");
    p.sha256 = QCryptographicHash::hash(QByteArray::fromStdString(json), QCryptographicHash::Sha256).toHex().toStdString();
    return p;
}

Profile loadProfile(const std::string &path)
{
    std::string text;
    try {
        text = readInputFile(path);
    } catch (const InputFileError &e) {
        fail(path, e.what());
    }
    return parseProfile(text, path);
}

std::vector<std::string> validateProfile(const Profile &p, const StationCapabilities &st)
{
    std::vector<std::string> problems;
    auto add = [&](const std::string &key, const std::string &why) { problems.push_back(key + ": " + why); };
    const double top_accel = p.accel_dps2;
    if (top_accel > st.max_accel_dps2)
        add("motion.accel_dps2", formatNumber(top_accel) + " deg/s^2 is beyond the table's " + formatNumber(st.max_accel_dps2));
    double prev_rate = 0;  // the ramp into each window starts from the previous command
    for (std::size_t i = 0; i < p.steps.size(); ++i) {
        const ProfileStep &s = p.steps[i];
        const std::string where = "steps[" + std::to_string(i) + "]";
        // A two-axis table reaches its directions by positioning (validateProfileOnTable).
        if (st.table_axes < 2 && std::find(st.mountable_axes.begin(), st.mountable_axes.end(), s.axis) == st.mountable_axes.end())
            add(where + ".axis", fixtureAxisVector(s.axis)
                                     ? "'" + s.axis + "' is not an orientation this station's fixture can be mounted in"
                                     : s.axis + " is not a fixture axis: a single-axis table turns the fixture only about the axis "
                                                "the operator mounts along it (+x ... -z); a skewed direction needs a two-axis table");
        const double accel = s.accel_dps2.value_or(p.accel_dps2);
        if (s.accel_dps2 && accel > st.max_accel_dps2)
            add(where + ".accel_dps2", formatNumber(accel) + " deg/s^2 is beyond the table's " + formatNumber(st.max_accel_dps2));
        const SettleCriteria settle = s.settle.value_or(p.settle);
        for (std::size_t k = 0; k < s.rates_dps.size(); ++k) {
            const double w = s.rates_dps[k];
            const std::string rk = where + ".rates_dps[" + std::to_string(k) + "]";
            if (w > st.max_rate_dps)
                add(rk, formatNumber(w) + " deg/s is beyond the table's " + formatNumber(st.max_rate_dps));
            else if (w > st.imu_range_dps)
                add(rk, formatNumber(w) + " deg/s is beyond the IMU's range " + formatNumber(st.imu_range_dps));
            // The longest ramp of this rate: from the previous command to +w, or +w to -w.
            const double ramp = std::max(std::abs(w - prev_rate), 2 * w) / accel;
            if (settle.timeout_s < ramp + settle.time_s) {
                add((s.settle ? where + ".settle" : std::string("motion.settle")) + ".timeout_s",
                    formatNumber(settle.timeout_s) + " s is shorter than the ramp (" + formatNumber(ramp) +
                        " s at " + formatNumber(accel) + " deg/s^2) plus the settle time (" + formatNumber(settle.time_s) +
                        " s) of " + rk);
            }
            prev_rate = s.order == RateOrder::PlusMinus ? -w : w;
        }
    }
    if (p.thermal)
        profile_detail::validateThermal(*p.thermal, st, problems);
    return problems;
}

std::vector<PlannedWindow> expandProfile(const Profile &p)
{
    std::vector<PlannedWindow> out;
    for (std::size_t i = 0; i < p.steps.size(); ++i) {
        const ProfileStep &s = p.steps[i];
        for (double w : s.rates_dps) {
            std::vector<double> signs = s.order == RateOrder::PlusMinus ? std::vector<double>{1, -1}
                                                                        : std::vector<double>{1, -1, -1, 1};
            for (double sign : signs) {
                PlannedWindow pw;
                pw.step = int(i);
                pw.phase = s.phase;
                pw.axis = s.axis;
                pw.axis_fixture = s.axis_fixture;
                pw.rate_dps = sign * w;
                pw.accel_dps2 = s.accel_dps2.value_or(p.accel_dps2);
                pw.settle = s.settle.value_or(p.settle);
                if (s.averaging_s)
                    pw.fixed_averaging_s = s.averaging_s;
                else if (p.averaging.mode == AveragingSpec::Mode::Fixed)
                    pw.fixed_averaging_s = p.averaging.time_s;
                out.push_back(pw);
            }
        }
    }
    return out;
}

}  // namespace imualign
