// imualign adev: Allan-family deviation of a recording, with confidence
// bounds and the IEEE 952 noise terms (issue 3).
#include "adev_plot.h"
#include "cli_common.h"
#include "commands.h"

#include "imualign/core/allan.h"
#include "imualign/core/allan_io.h"
#include "imualign/core/allan_noise.h"
#include "imualign/core/errors.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>

#include <algorithm>
#include <cmath>
#include <thread>

namespace imualign::cli {

namespace {

QString g(double v, int digits = 6) { return QString::number(v, 'g', digits); }

QJsonObject readOffJson(const TermReadOff &r)
{
    QJsonObject o;
    o[QStringLiteral("value")] = r.value;
    o[QStringLiteral("tau_s")] = r.tau_s;
    o[QStringLiteral("local_slope")] = r.local_slope;
    o[QStringLiteral("on_slope")] = r.on_slope;
    o[QStringLiteral("part")] = QString::fromStdString(r.part);
    return o;
}

QJsonObject termsJson(const NoiseTerms &t)
{
    QJsonObject o;
    o[QStringLiteral("quantization_deg")] = readOffJson(t.quantization_deg);
    o[QStringLiteral("angle_random_walk_deg_per_rt_h")] = readOffJson(t.arw_deg_per_rt_h);
    o[QStringLiteral("angle_random_walk_dps_per_rt_hz")] = t.arw_dps_per_rt_hz;
    o[QStringLiteral("bias_instability_dph")] = readOffJson(t.bias_instability_dph);
    o[QStringLiteral("rate_random_walk_dph_per_rt_h")] = readOffJson(t.rrw_dph_per_rt_h);
    if (t.fit) {
        QJsonObject f;
        f[QStringLiteral("quantization_deg")] = t.fit->q_deg;
        f[QStringLiteral("angle_random_walk_deg_per_rt_h")] = t.fit->n_dps_per_rt_hz * 60;
        f[QStringLiteral("angle_random_walk_dps_per_rt_hz")] = t.fit->n_dps_per_rt_hz;
        f[QStringLiteral("bias_instability_dph")] = t.fit->b_dps * 3600;
        f[QStringLiteral("rate_random_walk_dph_per_rt_h")] = t.fit->k_dps_per_rt_s * 216000;
        f[QStringLiteral("rate_ramp_dph_per_h")] = t.fit->r_dps_per_s * 3600 * 3600;
        f[QStringLiteral("rms_relative_residual")] = t.fit->rms_rel_residual;
        f[QStringLiteral("points")] = t.fit->points;
        o[QStringLiteral("model_fit")] = f;
    } else {
        o[QStringLiteral("model_fit")] = QJsonValue(QJsonValue::Null);
    }
    return o;
}

QString termsText(const NoiseTerms &t)
{
    auto line = [](const QString &name, const QString &value, const TermReadOff &r) {
        return QStringLiteral("  %1 %2\n      read from: %3\n").arg(name, -28).arg(value, QString::fromStdString(r.part));
    };
    QString s = QStringLiteral("Noise terms (IEEE Std 952 read-offs; curve in deg/s):\n");
    s += line(QStringLiteral("angle random walk"),
              QStringLiteral("%1 deg/sqrt(h) = %2 deg/s/sqrt(Hz)").arg(g(t.arw_deg_per_rt_h.value, 4), g(t.arw_dps_per_rt_hz, 4)),
              t.arw_deg_per_rt_h);
    s += line(QStringLiteral("bias instability"),
              QStringLiteral("%1 deg/h (at tau %2 s)").arg(g(t.bias_instability_dph.value, 4), g(t.bias_instability_dph.tau_s, 4)),
              t.bias_instability_dph);
    s += line(QStringLiteral("rate random walk"), QStringLiteral("%1 deg/h/sqrt(h)").arg(g(t.rrw_dph_per_rt_h.value, 4)),
              t.rrw_dph_per_rt_h);
    s += line(QStringLiteral("quantization"), QStringLiteral("%1 deg").arg(g(t.quantization_deg.value, 4)), t.quantization_deg);
    if (t.fit) {
        s += QStringLiteral("  least-squares fit of the whole model (second estimate, %1 points, rms residual %2 %):\n")
                 .arg(t.fit->points)
                 .arg(g(100 * t.fit->rms_rel_residual, 3));
        s += QStringLiteral("      N %1 deg/sqrt(h), B %2 deg/h, K %3 deg/h/sqrt(h), Q %4 deg, R %5 deg/h/h\n")
                 .arg(g(t.fit->n_dps_per_rt_hz * 60, 4), g(t.fit->b_dps * 3600, 4), g(t.fit->k_dps_per_rt_s * 216000, 4),
                      g(t.fit->q_deg, 4), g(t.fit->r_dps_per_s * 3600 * 3600, 4));
    }
    return s;
}

std::vector<int> parseColumns(const QString &name, const QString &raw)
{
    std::vector<int> out;
    for (const QString &part : raw.split(QLatin1Char(','))) {
        bool ok = false;
        const int c = part.trimmed().toInt(&ok);
        if (!ok || c < 1)
            throw UsageError(QStringLiteral("--%1: '%2' is not a column number (1, 2, ...)").arg(name, part));
        out.push_back(c);
    }
    return out;
}

}  // namespace

int runAdev(const QStringList &args)
{
    VerbParser p(QStringLiteral("adev"),
                 QStringLiteral("Allan-family deviation of a static recording, with confidence bounds and the\n"
                                "gyro noise terms (IEEE Std 952). FILE: text or CSV, one value per row per column,\n"
                                "'#' comments and one header row allowed. Rate data in deg/s (or angle in deg)."));
    QCommandLineParser &qp = p.parser();
    qp.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("Recording to analyse."));
    p.addValueOption(QStringLiteral("rate-hz"), QStringLiteral("Sample rate (required, > 0)."), QStringLiteral("Hz"));
    p.addValueOption(QStringLiteral("column"), QStringLiteral("Column to read (1-based, default 1)."), QStringLiteral("N"));
    p.addValueOption(QStringLiteral("columns"), QStringLiteral("Several columns at once, e.g. 1,2,3 (three gyro axes)."), QStringLiteral("list"));
    p.addValueOption(QStringLiteral("input"), QStringLiteral("rate (deg/s, default) or angle (deg)."), QStringLiteral("type"));
    p.addValueOption(QStringLiteral("kind"), QStringLiteral("oadev (default), adev, mdev, hdev, ohdev, tdev or totdev."), QStringLiteral("kind"));
    p.addValueOption(QStringLiteral("taus"), QStringLiteral("octave (default), decade, all, per-decade:N or list:T1,T2,..."), QStringLiteral("grid"));
    p.addValueOption(QStringLiteral("ci"), QStringLiteral("Confidence level of the bounds (default 0.683 = 1 sigma)."), QStringLiteral("level"));
    p.addValueOption(QStringLiteral("alpha"), QStringLiteral("Force the noise type for the bounds (2 .. -2) instead of identifying it."), QStringLiteral("alpha"));
    p.addValueOption(QStringLiteral("threads"), QStringLiteral("Threads for several columns (default: one per core)."), QStringLiteral("N"));
    p.addFlag(QStringLiteral("csv"), QStringLiteral("Write CSV: tau_s,m,n,dev,ci_lo,ci_hi,edf,alpha,column."));
    p.addValueOption(QStringLiteral("plot"), QStringLiteral("Write a log-log PNG with confidence bars and fitted noise lines."), QStringLiteral("out.png"));

    QStringList full = args;
    full[0] = QStringLiteral("imualign adev");
    if (!qp.parse(full))
        throw UsageError(qp.errorText());
    if (qp.isSet(QStringLiteral("help"))) {
        QString help = qp.helpText();
        const qsizetype eol = help.indexOf(QLatin1Char('\n'));
        help.replace(0, eol, QStringLiteral("Usage: imualign adev FILE --rate-hz HZ [options]"));
        printText(help);
        return kExitOk;
    }
    const QStringList pos = qp.positionalArguments();
    if (pos.isEmpty())
        throw UsageError(QStringLiteral("missing FILE (imualign adev FILE --rate-hz HZ)"));
    if (pos.size() > 1)
        throw UsageError(QStringLiteral("unexpected argument '%1'").arg(pos[1]));
    const QString file = pos[0];

    using D = VerbParser::Domain;
    const double rate_hz = p.number(QStringLiteral("rate-hz"), D::Positive);
    if (p.isSet(QStringLiteral("csv")) && p.json())
        throw UsageError(QStringLiteral("give at most one of --csv and --json"));
    if (p.isSet(QStringLiteral("column")) && p.isSet(QStringLiteral("columns")))
        throw UsageError(QStringLiteral("give at most one of --column and --columns"));
    std::vector<int> columns = {1};
    if (p.isSet(QStringLiteral("column")))
        columns = parseColumns(QStringLiteral("column"), p.text(QStringLiteral("column")));
    if (p.isSet(QStringLiteral("columns")))
        columns = parseColumns(QStringLiteral("columns"), p.text(QStringLiteral("columns")));
    if (p.isSet(QStringLiteral("column")) && columns.size() != 1)
        throw UsageError(QStringLiteral("--column takes one column; use --columns for several"));

    const QString input = p.isSet(QStringLiteral("input")) ? p.text(QStringLiteral("input")) : QStringLiteral("rate");
    if (input != QLatin1String("rate") && input != QLatin1String("angle"))
        throw UsageError(QStringLiteral("--input: '%1' must be rate or angle").arg(input));
    const QString kind_text = p.isSet(QStringLiteral("kind")) ? p.text(QStringLiteral("kind")) : QStringLiteral("oadev");
    const auto kind = parseDevKind(kind_text.toStdString());
    if (!kind)
        throw UsageError(QStringLiteral("--kind: '%1' must be one of oadev, adev, mdev, hdev, ohdev, tdev, totdev").arg(kind_text));
    const QString taus_text = p.isSet(QStringLiteral("taus")) ? p.text(QStringLiteral("taus")) : QStringLiteral("octave");
    const TauGrid grid = parseTauGrid(taus_text.toStdString());
    CurveOptions options;
    options.kind = *kind;
    if (auto ci = p.optionalNumber(QStringLiteral("ci"), D::Positive)) {
        if (!(*ci < 1))
            throw UsageError(QStringLiteral("--ci: '%1' must be between 0 and 1").arg(p.text(QStringLiteral("ci"))));
        options.ci = *ci;
    }
    if (auto a = p.optionalNumber(QStringLiteral("alpha"), D::Any)) {
        if (*a != std::round(*a) || *a < -2 || *a > 2)
            throw UsageError(QStringLiteral("--alpha: '%1' must be a whole number from -2 to 2").arg(p.text(QStringLiteral("alpha"))));
        options.alpha = static_cast<int>(*a);
    }
    int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    if (auto t = p.optionalNumber(QStringLiteral("threads"), D::Positive))
        threads = static_cast<int>(*t);

    // Read (one array per column), convert to phase in place, compute.
    SampleColumns data = readSampleColumns(file.toStdString(), columns, 1);
    std::vector<PhaseSeries> phases;
    for (auto &col : data.columns) {
        if (input == QLatin1String("rate"))
            phases.push_back(phaseFromRate(std::move(col), rate_hz));
        else
            phases.push_back(phaseFromAngle(std::move(col), rate_hz));
    }
    const auto n_phase = static_cast<std::int64_t>(phases.front().x.size());
    const std::vector<std::int64_t> ms = tauGridFactors(grid, *kind, n_phase, rate_hz);
    std::vector<const PhaseSeries *> ptrs;
    for (const auto &ph : phases)
        ptrs.push_back(&ph);
    const std::vector<DevCurve> curves = computeCurves(ptrs, ms, options, threads);
    const bool allan_type = *kind == DevKind::OverlappingAllan || *kind == DevKind::Allan || *kind == DevKind::TotalDev;
    std::vector<std::optional<NoiseTerms>> terms(curves.size());
    if (allan_type && input == QLatin1String("rate"))
        for (std::size_t k = 0; k < curves.size(); ++k)
            if (curves[k].points.size() >= 2)
                terms[k] = readNoiseTerms(curves[k]);

    if (p.isSet(QStringLiteral("plot"))) {
        std::vector<PlotChannel> pc;
        for (std::size_t k = 0; k < curves.size(); ++k)
            pc.push_back({QStringLiteral("column %1").arg(columns[k]), &curves[k], terms[k]});
        const QString out = p.text(QStringLiteral("plot"));
        const QString title = QStringLiteral("%1 of %2 at %3 Hz (%4 %5 samples)")
                                  .arg(kind_text, file).arg(rate_hz).arg(data.rows).arg(input);
        if (!writeDeviationPlot(out, pc, title, *kind == DevKind::TimeDev ? QStringLiteral("deg") : QStringLiteral("deg/s")))
            throw UsageError(QStringLiteral("--plot: cannot write '%1'").arg(out));
    }

    const QString ci_pct = g(100 * options.ci, 4);
    if (p.isSet(QStringLiteral("csv"))) {
        QString s = QStringLiteral("tau_s,m,n,dev,ci_lo,ci_hi,edf,alpha,column\n");
        for (std::size_t k = 0; k < curves.size(); ++k)
            for (const DevPoint &pt : curves[k].points)
                s += QStringLiteral("%1,%2,%3,%4,%5,%6,%7,%8,%9\n")
                         .arg(g(pt.tau_s, 10)).arg(pt.m).arg(pt.n).arg(g(pt.dev, 10), g(pt.ci_lo, 10), g(pt.ci_hi, 10), g(pt.edf, 8))
                         .arg(pt.alpha).arg(columns[k]);
        printText(s);
        return kExitOk;
    }
    if (p.json()) {
        QJsonObject o;
        o[QStringLiteral("file")] = file;
        o[QStringLiteral("kind")] = kind_text;
        o[QStringLiteral("input")] = input;
        o[QStringLiteral("rate_hz")] = rate_hz;
        o[QStringLiteral("samples")] = static_cast<double>(data.rows);
        o[QStringLiteral("phase_points")] = static_cast<double>(n_phase);
        o[QStringLiteral("ci")] = options.ci;
        o[QStringLiteral("taus")] = taus_text;
        QJsonArray chans;
        for (std::size_t k = 0; k < curves.size(); ++k) {
            QJsonObject c;
            c[QStringLiteral("column")] = columns[k];
            c[QStringLiteral("removed_mean")] = phases[k].removed_mean;
            QJsonArray pts;
            for (const DevPoint &pt : curves[k].points) {
                QJsonObject q;
                q[QStringLiteral("tau_s")] = pt.tau_s;
                q[QStringLiteral("m")] = static_cast<double>(pt.m);
                q[QStringLiteral("n")] = static_cast<double>(pt.n);
                q[QStringLiteral("dev")] = pt.dev;
                q[QStringLiteral("ci_lo")] = pt.ci_lo;
                q[QStringLiteral("ci_hi")] = pt.ci_hi;
                q[QStringLiteral("edf")] = pt.edf;
                q[QStringLiteral("alpha")] = pt.alpha;
                q[QStringLiteral("noise_type")] = QString::fromStdString(noiseTypeName(pt.alpha));
                q[QStringLiteral("alpha_identified")] = pt.alpha_identified;
                pts.append(q);
            }
            c[QStringLiteral("points")] = pts;
            c[QStringLiteral("noise_terms")] = terms[k] ? QJsonValue(termsJson(*terms[k])) : QJsonValue(QJsonValue::Null);
            chans.append(c);
        }
        o[QStringLiteral("channels")] = chans;
        printJson(o);
        return kExitOk;
    }
    QString s;
    for (std::size_t k = 0; k < curves.size(); ++k) {
        s += QStringLiteral("%1 of %2, column %3: %4 %5 samples at %6 Hz (mean %7 removed), %8 % bounds\n")
                 .arg(kind_text, file).arg(columns[k]).arg(data.rows).arg(input).arg(rate_hz)
                 .arg(g(phases[k].removed_mean)).arg(ci_pct);
        s += QStringLiteral("  %1 %2 %3 %4 %5 %6 %7  %8\n")
                 .arg(QStringLiteral("tau_s"), 12).arg(QStringLiteral("m"), 10).arg(QStringLiteral("n"), 10)
                 .arg(QStringLiteral("dev"), 12).arg(QStringLiteral("ci_lo"), 12).arg(QStringLiteral("ci_hi"), 12)
                 .arg(QStringLiteral("edf"), 10).arg(QStringLiteral("noise"));
        for (const DevPoint &pt : curves[k].points)
            s += QStringLiteral("  %1 %2 %3 %4 %5 %6 %7  %8%9\n")
                     .arg(g(pt.tau_s, 6), 12).arg(pt.m, 10).arg(pt.n, 10).arg(g(pt.dev, 6), 12).arg(g(pt.ci_lo, 6), 12)
                     .arg(g(pt.ci_hi, 6), 12).arg(g(pt.edf, 5), 10)
                     .arg(QString::fromStdString(noiseTypeName(pt.alpha)))
                     .arg(pt.alpha_identified ? QString() : QStringLiteral(" (not identified)"));
        if (terms[k])
            s += termsText(*terms[k]);
        else
            s += QStringLiteral("Noise terms: read off an Allan-type curve of rate data (--kind oadev, --input rate).\n");
        s += QLatin1Char('\n');
    }
    printText(s);
    return kExitOk;
}

}  // namespace imualign::cli
