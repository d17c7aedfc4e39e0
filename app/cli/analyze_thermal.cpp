// `imualign analyze` of a thermal run (issue 21, docs/chamber.md): per set
// point the windows recorded for it against the profile's plan, its static
// capture and averaging decision, each unit's estimate there; then per unit
// the model M(T), bias(T), the held-out check and the sensor-vs-chamber check,
// all with core's functions (thermal_analysis.h) as the live run made them.
// The chamber air over each set point and the units the soak flagged come
// from the manifest (the run records them per set point); everything else
// from the recordings. A set point the run did not finish (an interrupted
// run) leaves the run incomplete: no unit passes, and the output names the
// set points and windows missing.
#include "analyze_thermal.h"

#include "cli_common.h"
#include "unit_table.h"

#include "imualign/core/errors.h"
#include "imualign/core/numbering.h"
#include "imualign/core/run_completeness.h"
#include "imualign/core/thermal_analysis.h"
#include "imualign/db/exports.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace imualign::cli {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

QString celsius(double c) { return QString::fromStdString(formatFixed(c, 1)) + QStringLiteral(" C"); }

// One set point as recorded: its completeness against the plan and each unit's answer.
struct SetPointResult {
    const devices::ManifestThermalStep *step = nullptr;  // nullptr: the run never reached it
    RunCompleteness completeness;
    bool measured = false;                               // the run finished its windows
    std::vector<UnitRunData> data;                       // per unit, that set point's windows and noise
    std::vector<SetPointAnswer> answers;                 // per unit
};

const devices::ManifestThermalStep *findStep(const devices::RunManifest &m, std::size_t k)
{
    const auto it = std::find_if(m.thermal_steps.begin(), m.thermal_steps.end(), [&](const devices::ManifestThermalStep &t) {
        return t.index == int(k);
    });
    return it == m.thermal_steps.end() ? nullptr : &*it;
}

// Each unit's data at set point k. `gone[u]`: the unit had failed by then (its
// recording holds no complete set point from here on); the live run analysed
// it as failed from the set point in which it stopped delivering.
std::vector<UnitRunData> setPointData(const std::vector<RecordedUnit> &units, std::optional<double> latitude_deg,
                                      const devices::ManifestThermalStep *step, const std::vector<WindowStats> &windows,
                                      std::vector<bool> &gone)
{
    std::vector<UnitRunData> out;
    for (std::size_t u = 0; u < units.size(); ++u) {
        const devices::ManifestUnit &mu = *units[u].manifest;
        UnitRunData d;
        d.slot = mu.slot;
        d.serial = mu.serial.toStdString();
        d.fixture_R_unit = mu.fixture_R_unit;
        d.frames_ok = mu.frames_ok;
        d.dropped_frames = mu.dropped_frames;
        d.corrupt_frames = mu.corrupt_frames;
        d.latitude_deg = latitude_deg;
        const bool failed = !mu.failure.isEmpty();
        if (step && step->static_end_ns > step->static_start_ns && !gone[u])
            d.noise = recordedStaticNoise(units[u], step->static_start_ns, step->static_end_ns, failed);
        if (!gone[u])
            d.windows = recordedWindows(units[u], windows, failed);
        const bool short_of_data = (step && step->static_end_ns > step->static_start_ns && !d.noise) || d.windows.size() < windows.size();
        if (failed && (gone[u] || short_of_data))
            gone[u] = true;
        if (gone[u])
            d.failure = mu.failure.toStdString();
        out.push_back(std::move(d));
    }
    return out;
}

SetPointResult analyzeSetPoint(const devices::RunManifest &m, const Profile &profile, const std::vector<PlannedWindow> &plan,
                               std::size_t k, const std::vector<RecordedUnit> &units, std::vector<bool> &gone)
{
    SetPointResult r;
    r.step = findStep(m, k);
    r.measured = r.step && r.step->measured;
    std::vector<WindowStats> windows;
    for (const WindowStats &w : m.windows)
        if (w.thermal_step == int(k))
            windows.push_back(w);
    const bool static_recorded = r.step && r.step->static_end_ns > r.step->static_start_ns;
    r.completeness = checkCompleteness(plan, windows, static_recorded);
    r.data = setPointData(units, m.latitude_deg, r.step, windows, gone);
    std::vector<const StaticNoise *> noises;
    for (const UnitRunData &d : r.data)
        noises.push_back(d.noise ? &*d.noise : nullptr);
    const AveragingDecision decision = decideAveraging(profile, plan, noises);
    const double chamber_c = r.measured ? r.step->record.chamber_mean_c : kNaN;
    for (std::size_t u = 0; u < r.data.size(); ++u) {
        UnitRunData &d = r.data[u];
        if (d.failure.empty() && !decision.unit_failure[u].empty()) {
            d.averaging_failure = decision.unit_failure[u];
            d.averaging_problem = decision.unit_problem[u];
        }
        const std::vector<int> &flagged = r.measured ? r.step->record.soak_flagged_slots : std::vector<int>{};
        const bool soak_flagged = std::find(flagged.begin(), flagged.end(), d.slot) != flagged.end();
        SetPointAnswer a = analyzeThermalSetPoint(profile, plan, k, d, chamber_c, soak_flagged);
        if (!r.step && windows.empty() && d.failure.empty())  // (the live run never has such a point: it ends first)
            a.point.problem = "not measured: the run ended before this set point";
        r.answers.push_back(std::move(a));
    }
    return r;
}

// The whole run's completeness: every set point measured with every window of
// the plan; the missing windows named with their set point.
RunCompleteness runCompleteness(const ThermalPlan &tp, const std::vector<SetPointResult> &points)
{
    RunCompleteness c;
    for (std::size_t k = 0; k < points.size(); ++k) {
        const SetPointResult &r = points[k];
        const QString at = QStringLiteral("at %1: ").arg(celsius(tp.set_points[k].set_point_c));
        c.planned += r.completeness.planned;
        if (!r.completeness.static_capture)
            c.static_capture = false;
        for (const std::string &w : r.completeness.missing)
            c.missing.push_back((at + QString::fromStdString(w)).toStdString());
        if (r.completeness.complete() && !r.measured)  // every window there, but the set point's record is not
            c.missing.push_back((at + QStringLiteral("the set point's record (chamber air, soak)")).toStdString());
    }
    return c;
}

// The set points not measured (none of their windows) and those cut short, in words.
QString missingSetPointsText(const ThermalPlan &tp, const std::vector<SetPointResult> &points)
{
    QStringList none, partial;
    for (std::size_t k = 0; k < points.size(); ++k) {
        const RunCompleteness &c = points[k].completeness;
        if (c.complete() && points[k].measured)
            continue;
        if (c.missing.size() == c.planned && !c.static_capture)
            none << celsius(tp.set_points[k].set_point_c);
        else
            partial << QStringLiteral("%1 (%2 of %3 windows missing%4)")
                           .arg(celsius(tp.set_points[k].set_point_c))
                           .arg(c.missing.size())
                           .arg(c.planned)
                           .arg(c.static_capture ? QString() : QStringLiteral(", no static capture"));
    }
    QStringList parts;
    if (!none.isEmpty())
        parts << QStringLiteral("set points not measured: %1").arg(none.join(QStringLiteral(", ")));
    if (!partial.isEmpty())
        parts << QStringLiteral("set points cut short: %1").arg(partial.join(QStringLiteral(", ")));
    return parts.join(QStringLiteral("; "));
}

QString vectorText(const Eigen::Vector3d &v, int decimals)
{
    return QStringLiteral("[%1 %2 %3]").arg(fixed(v(0), decimals), fixed(v(1), decimals), fixed(v(2), decimals));
}

// The thermal part of a unit's table: the points, the model, the held-out check.
QString thermalTable(const ThermalPlan &tp, const UnitThermal &t)
{
    QString s = QStringLiteral("  thermal (set point: unit sensor, chamber air; bias deg/s):\n");
    for (const UnitThermalPoint &p : t.points) {
        s += QStringLiteral("    %1%2: unit %3, chamber %4")
                 .arg(celsius(tp.set_points[std::size_t(p.step)].set_point_c), 8)
                 .arg(p.held_out ? QStringLiteral(" (held out)") : QString())
                 .arg(std::isfinite(p.point.temperature_c) ? celsius(p.point.temperature_c) : QStringLiteral("-"))
                 .arg(std::isfinite(p.chamber_c) ? celsius(p.chamber_c) : QStringLiteral("-"));
        s += p.has_estimate ? QStringLiteral(", bias %1").arg(vectorText(p.point.bias_dps, 6))
                            : QStringLiteral(", no estimate: %1").arg(QString::fromStdString(p.problem));
        s += p.sensor_flagged ? QStringLiteral(", sensor FLAGGED against the chamber\n") : QStringLiteral("\n");
    }
    if (!t.model) {
        s += QStringLiteral("    no model: %1\n").arg(QString::fromStdString(t.model_problem));
        return s;
    }
    s += QStringLiteral("    model: order %1 over %2 .. %3 (t_ref %4, t_scale %5)\n")
             .arg(t.model->order)
             .arg(celsius(t.model->t_min_c), celsius(t.model->t_max_c), celsius(t.model->t_ref_c))
             .arg(fixed(t.model->t_scale_c, 3));
    if (t.held_out)
        s += QStringLiteral("    held out at %1: worst |model - estimate| %2 sigma%3\n")
                 .arg(celsius(t.held_out->temperature_c), fixed(t.held_out->max_abs_normalized, 2),
                      t.held_out->extrapolated ? QStringLiteral(" (extrapolated)") : QString());
    if (t.held_out_residual_deg)
        s += QStringLiteral("    held out, compensated with M(T)^-1: residual misalignment %1 +/- %2 deg\n")
                 .arg(fixed(*t.held_out_residual_deg, 4), fixed(t.held_out_residual_u_deg.value_or(0), 4));
    return s;
}

QJsonArray setPointsJson(const ThermalPlan &tp, const std::vector<SetPointResult> &points)
{
    QJsonArray out;
    for (std::size_t k = 0; k < points.size(); ++k) {
        const SetPointResult &r = points[k];
        QJsonArray missing;
        for (const std::string &w : r.completeness.missing)
            missing.append(QString::fromStdString(w));
        QJsonObject o{{"index", int(k)},
                      {"set_point_c", tp.set_points[k].set_point_c},
                      {"held_out", tp.set_points[k].held_out},
                      {"measured", r.measured},
                      {"complete", r.measured && r.completeness.complete()},
                      {"static_capture", r.completeness.static_capture},
                      {"missing_windows", missing}};
        if (r.measured) {
            o["soak_s"] = r.step->record.soak_s;
            o["chamber_c"] = r.step->record.chamber_c;
            o["measure_s"] = r.step->record.measure_s;
        }
        out.append(o);
    }
    return out;
}

}  // namespace

int analyzeThermal(const QDir &dir, const devices::RunManifest &m, const Profile &profile, const std::vector<RecordedUnit> &units,
                   bool json)
{
    const ThermalPlan &tp = *profile.thermal;
    const std::vector<PlannedWindow> plan = expandProfile(profile);
    std::vector<bool> gone(units.size(), false);
    std::vector<SetPointResult> points;
    for (std::size_t k = 0; k < tp.set_points.size(); ++k)
        points.push_back(analyzeSetPoint(m, profile, plan, k, units, gone));
    const RunCompleteness complete = runCompleteness(tp, points);
    const std::size_t ref = thermalReferenceIndex(tp);
    const int held_k = heldOutIndex(tp);

    bool all_pass = true;
    QJsonArray json_units;
    QString t = QStringLiteral("Run %1 recomputed from %2 (profile %3 %4, limits %5; recorded status %6)\n"
                               "thermal: %7 set points, reference %8%9\n\n")
                    .arg(m.run_uuid, dir.path(), QString::fromStdString(profile.name), QString::fromStdString(profile.version),
                         QString::fromStdString(profile.limits.version), m.status)
                    .arg(tp.set_points.size())
                    .arg(celsius(tp.set_points[ref].set_point_c),
                         held_k >= 0 ? QStringLiteral(", held out %1").arg(celsius(tp.set_points[std::size_t(held_k)].set_point_c)) : QString());
    for (std::size_t u = 0; u < units.size(); ++u) {
        std::vector<UnitThermalPoint> unit_points;
        for (const SetPointResult &r : points)
            unit_points.push_back(r.answers[u].point);
        const UnitRunData held_data = held_k >= 0 ? points[std::size_t(held_k)].data[u] : UnitRunData{};
        UnitAnalysis a = judgeThermalUnit(tp, ref, points[ref].answers[u].analysis, unit_points, held_data);
        if (units[u].manifest->failure.isEmpty())
            requireComplete(a, complete);  // a verdict only for what was measured: every set point
        all_pass = all_pass && a.pass;
        QJsonObject o = unitToJson(a, profile.limits);
        o["thermal"] = db::thermalRecordJson(*a.thermal);
        json_units.append(o);
        t += unitTable(a, profile.limits) + thermalTable(tp, *a.thermal) + QLatin1Char('\n');
    }
    const QString missing_points = missingSetPointsText(tp, points);
    if (json) {
        QJsonArray missing;
        for (const std::string &w : complete.missing)
            missing.append(QString::fromStdString(w));
        printJson(QJsonObject{{"run_uuid", m.run_uuid},
                              {"recorded_status", m.status},
                              {"complete", complete.complete()},
                              {"static_capture", complete.static_capture},
                              {"missing_windows", missing},
                              {"missing_set_points", missing_points},
                              {"set_points", setPointsJson(tp, points)},
                              {"units", json_units}});
    } else {
        printText(t);
    }
    if (!complete.complete())
        std::fprintf(stderr, "imualign analyze: incomplete thermal run: %s: no unit passes\n", qPrintable(missing_points));
    return all_pass ? kExitOk : kExitNotMet;
}

}  // namespace imualign::cli
