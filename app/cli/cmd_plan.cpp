// imualign plan: averaging time for an alignment accuracy goal (article Example 3).
#include "cli_common.h"
#include "commands.h"

#include "imualign/core/allan.h"
#include "imualign/core/allan_io.h"
#include "imualign/core/planner.h"
#include "imualign/core/units.h"

#include <QJsonObject>
#include <QJsonValue>

#include <cmath>
#include <fstream>

namespace imualign::cli {

int planCommand(const QStringList &args)
{
    if (args.contains(QStringLiteral("--design-profile")))
        return designProfileCommand(args);
    VerbParser p(QStringLiteral("plan"),
                 QStringLiteral("Averaging time that keeps gyro noise k times below the alignment goal\n"
                                "(article Example 3): limit = w sin(Psi_T) / k, met by white noise of the given\n"
                                "angle random walk or read off an Allan deviation curve.\n"
                                "Exit code 1 when no averaging time on the curve meets the limit."));
    p.addValueOption(QStringLiteral("rate-dps"), QStringLiteral("Table rate during characterisation, w_TR."), QStringLiteral("deg/s"));
    p.addValueOption(QStringLiteral("accuracy-deg"), QStringLiteral("Alignment accuracy goal Psi_T."), QStringLiteral("deg"));
    p.addValueOption(QStringLiteral("noise-ratio"), QStringLiteral("How many times below the goal the noise must be, k (default 10)."), QStringLiteral("k"));
    p.addValueOption(QStringLiteral("arw-deg-per-rt-h"), QStringLiteral("Angle random walk of the gyro (white noise model)."), QStringLiteral("deg/sqrt(h)"));
    p.addValueOption(QStringLiteral("adev-csv"), QStringLiteral("Allan deviation curve: rows tau_s,dev (deg/s); '#' comments and a header allowed\n(the output of imualign adev --csv is read by its tau_s and dev columns)."), QStringLiteral("file"));
    p.addValueOption(QStringLiteral("recording"), QStringLiteral("Static rate recording (deg/s): its overlapping Allan deviation (octave taus) is the curve."), QStringLiteral("file"));
    p.addValueOption(QStringLiteral("rate-hz"), QStringLiteral("Sample rate of --recording."), QStringLiteral("Hz"));
    p.addValueOption(QStringLiteral("column"), QStringLiteral("Column of --recording (1-based, default 1)."), QStringLiteral("N"));
    if (!p.parse(args))
        return kExitOk;

    using D = VerbParser::Domain;
    const double rate = p.number(QStringLiteral("rate-dps"), D::Positive);
    const double accuracy = p.number(QStringLiteral("accuracy-deg"), D::Positive);
    if (accuracy >= 90)
        throw UsageError(QStringLiteral("--accuracy-deg: '%1' must be < 90").arg(p.text(QStringLiteral("accuracy-deg"))));
    const double ratio = p.optionalNumber(QStringLiteral("noise-ratio"), D::Positive).value_or(10.0);
    const bool have_arw = p.isSet(QStringLiteral("arw-deg-per-rt-h"));
    const bool have_recording = p.isSet(QStringLiteral("recording"));
    const bool have_csv = p.isSet(QStringLiteral("adev-csv")) || have_recording;
    if (have_arw == have_csv || (have_recording && p.isSet(QStringLiteral("adev-csv"))))
        throw UsageError(QStringLiteral("give exactly one of --arw-deg-per-rt-h, --adev-csv and --recording"));

    const double limit = noiseLimitDps(rate, accuracy, ratio);
    std::optional<double> tau;
    QJsonObject o;
    QString out = QStringLiteral("Averaging plan (article Example 3)\n");
    auto row = [](const QString &label, const QString &value) { return QStringLiteral("  %1 %2\n").arg(label, -46).arg(value); };
    out += row(QStringLiteral("noise limit w sin(Psi_T) / k"),
               QStringLiteral("%1 deg/s = %2 deg/h  (w %3 deg/s, Psi_T %4 deg, k %5)")
                   .arg(fixed(limit, 6), fixed(units::dpsToDph(limit), 2)).arg(rate).arg(accuracy).arg(ratio));
    o[QStringLiteral("noise_limit_dps")] = limit;
    o[QStringLiteral("noise_limit_dph")] = units::dpsToDph(limit);
    int code = kExitOk;

    if (have_arw) {
        const double arw = p.number(QStringLiteral("arw-deg-per-rt-h"), D::Positive);
        tau = averagingTimeFromArwS(arw, limit);
        const double density = units::arwDegPerRtHourToDpsPerRtHz(arw);
        out += row(QStringLiteral("white noise density N/60"), QStringLiteral("%1 deg/s/sqrt(Hz)  (N %2 deg/sqrt(h))").arg(fixed(density, 6)).arg(arw));
        out += row(QStringLiteral("averaging time ((N/60) / limit)^2"), QStringLiteral("%1 s").arg(fixed(*tau, 4)));
        o[QStringLiteral("source")] = QStringLiteral("arw");
        o[QStringLiteral("noise_density_dps_per_rt_hz")] = density;
    } else {
        std::vector<AdevPoint> curve;
        if (have_recording) {
            // The Allan engine (issue 3): oadev on octave taus of the recording.
            const double fs = p.number(QStringLiteral("rate-hz"), D::Positive);
            int column = 1;
            if (auto c = p.optionalNumber(QStringLiteral("column"), D::Positive))
                column = static_cast<int>(*c);
            SampleColumns data = readSampleColumns(p.text(QStringLiteral("recording")).toStdString(), {column}, 1);
            const PhaseSeries phase = phaseFromRate(std::move(data.columns[0]), fs);
            const auto ms = tauGridFactors(parseTauGrid("octave"), DevKind::OverlappingAllan,
                                           static_cast<std::int64_t>(phase.x.size()), fs);
            CurveOptions options;
            options.confidence = false;
            curve = toAdevPoints(computeCurve(phase, ms, options));
        } else {
            const QString path = p.text(QStringLiteral("adev-csv"));
            std::ifstream in(path.toStdString());
            if (!in)
                throw UsageError(QStringLiteral("--adev-csv: cannot open '%1'").arg(path));
            curve = readAdevCsv(in, path.toStdString());
        }
        const AveragingPlan plan = planFromAdevCurve(curve, rate, accuracy, ratio);
        tau = plan.averaging_time_s;
        o[QStringLiteral("source")] = have_recording ? QStringLiteral("recording") : QStringLiteral("adev-csv");
        o[QStringLiteral("curve_points")] = static_cast<int>(curve.size());
        o[QStringLiteral("floor_dps")] = plan.floor_dps;
        o[QStringLiteral("floor_tau_s")] = plan.floor_tau_s;
        out += row(QStringLiteral("Allan curve"), QStringLiteral("%1 points, tau %2 .. %3 s, floor %4 deg/s at tau %5 s")
                                                      .arg(curve.size()).arg(curve.front().tau_s).arg(curve.back().tau_s)
                                                      .arg(fixed(plan.floor_dps, 6)).arg(plan.floor_tau_s));
        if (tau) {
            out += row(plan.limit_met_at_first_point ? QStringLiteral("averaging time (curve already below the limit)")
                                                     : QStringLiteral("averaging time (log-log crossing)"),
                       QStringLiteral("%1 s").arg(fixed(*tau, 4)));
            o[QStringLiteral("limit_met_at_first_point")] = plan.limit_met_at_first_point;
        } else {
            out += QStringLiteral("  no averaging time meets the limit: the curve's floor %1 deg/s is above %2 deg/s\n")
                       .arg(fixed(plan.floor_dps, 6), fixed(limit, 6));
            out += row(QStringLiteral("rate at which the floor meets it"), QStringLiteral("%1 deg/s (k floor / sin(Psi_T))").arg(fixed(*plan.rate_needed_dps, 1)));
            o[QStringLiteral("rate_needed_dps")] = *plan.rate_needed_dps;
            code = kExitNotMet;
        }
    }

    o[QStringLiteral("averaging_time_s")] = tau ? QJsonValue(*tau) : QJsonValue(QJsonValue::Null);
    if (tau) {
        const double whole = roundUpToWholeRevolutionsS(*tau, rate);
        out += row(QStringLiteral("rounded up to whole revolutions"), QStringLiteral("%1 s (%2 rev at %3 deg/s)")
                                                                         .arg(fixed(whole, 4)).arg(std::lround(whole * rate / 360.0)).arg(rate));
        o[QStringLiteral("whole_revolutions_time_s")] = whole;
    }
    if (p.json())
        printJson(o);
    else
        printText(out);
    return code;
}

}  // namespace imualign::cli
