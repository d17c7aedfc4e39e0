// imualign adev: Allan-family deviation of a recording, with confidence
// bounds and the IEEE 952 noise terms (issue 3).
#if IMUALIGN_CLI_RENDER
#include "adev_plot.h"
#endif
#include "cli_common.h"
#include "commands.h"

#include "imualign/core/allan.h"
#include "imualign/core/allan_io.h"
#include "imualign/core/allan_noise.h"
#include "imualign/core/errors.h"
#include "imualign/devices/recording.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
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


// Everything the verb was asked, checked.
struct AdevRequest {
    QString file;
    double rate_hz = 0;
    std::vector<int> columns{1};
    bool imr = false;  // a station recording: columns are gyro axes 1..3 (x, y, z)
    SampleReadOptions read;
    QString input;
    QString kind_text;
    DevKind kind = DevKind::OverlappingAllan;
    QString taus_text;
    TauGrid grid;
    CurveOptions options;
    int threads = 1;
    bool csv = false;
    bool json = false;
    QString plot;
};

void addAdevOptions(VerbParser &p)
{
    QCommandLineParser &qp = p.parser();
    qp.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("Recording to analyse ('-' reads stdin)."));
    p.addValueOption(QStringLiteral("rate-hz"), QStringLiteral("Sample rate (required, > 0)."), QStringLiteral("Hz"));
    p.addValueOption(QStringLiteral("column"), QStringLiteral("Column to read (1-based, default 1)."), QStringLiteral("N"));
    p.addValueOption(QStringLiteral("columns"), QStringLiteral("Several columns at once, e.g. 1,2,3 (three gyro axes)."), QStringLiteral("list"));
    p.addValueOption(QStringLiteral("axis"), QStringLiteral("Station recording (.imr): gyro axis x, y or z, or a list x,y,z (default x)."), QStringLiteral("axis"));
    p.addValueOption(QStringLiteral("format"), QStringLiteral("auto (default: text, .npy and .imr by signature), text, f64 (raw float64) or npy; gzip is always recognised."), QStringLiteral("format"));
    p.addValueOption(QStringLiteral("f64-columns"), QStringLiteral("Raw float64: values per row (interleaved channels, default 1)."), QStringLiteral("N"));
    p.addFlag(QStringLiteral("decimal-comma"), QStringLiteral("Text: ',' is the decimal mark (fields separated by ';', tabs or blanks)."));
    p.addFlag(QStringLiteral("decimal-point"), QStringLiteral("Text: ',' separates fields, no decimal-comma check."));
    p.addValueOption(QStringLiteral("input"), QStringLiteral("rate (deg/s, default) or angle (deg)."), QStringLiteral("type"));
    p.addValueOption(QStringLiteral("kind"), QStringLiteral("oadev (default), adev, mdev, hdev, ohdev, tdev or totdev."), QStringLiteral("kind"));
    p.addValueOption(QStringLiteral("taus"), QStringLiteral("octave (default), decade, all, per-decade:N or list:T1,T2,..."), QStringLiteral("grid"));
    p.addValueOption(QStringLiteral("ci"), QStringLiteral("Confidence level of the bounds (default 0.683 = 1 sigma)."), QStringLiteral("level"));
    p.addValueOption(QStringLiteral("alpha"), QStringLiteral("Force the noise type for the bounds (2 .. -2) instead of identifying it."), QStringLiteral("alpha"));
    p.addValueOption(QStringLiteral("threads"), QStringLiteral("Threads for parsing big text files, for several columns, and for the overlapping Allan sweep of one column (default: one per core)."), QStringLiteral("N"));
    p.addFlag(QStringLiteral("csv"), QStringLiteral("Write CSV: tau_s,m,n,dev,ci_lo,ci_hi,edf,alpha,column (17 significant digits)."));
    p.addValueOption(QStringLiteral("plot"), QStringLiteral("Write a log-log PNG with confidence bars and fitted noise lines."), QStringLiteral("out.png"));
}

bool isStationRecording(const QString &file)
{
    if (file == QLatin1String("-"))
        return false;
    if (file.endsWith(QLatin1String(".imr"), Qt::CaseInsensitive))
        return true;
    if (!QFileInfo(file).isFile())  // a FIFO would block on open, and a peek would eat its data
        return false;
    QFile f(file);
    return f.open(QIODevice::ReadOnly) && f.read(8) == QByteArray("IMUREC\0\1", 8);
}

std::vector<int> parseAxes(const QString &raw)
{
    std::vector<int> out;
    for (const QString &part : raw.split(QLatin1Char(','))) {
        const QString a = part.trimmed().toLower();
        const int c = a == QLatin1String("x") ? 1 : a == QLatin1String("y") ? 2 : a == QLatin1String("z") ? 3 : 0;
        if (c == 0 || std::find(out.begin(), out.end(), c) != out.end())
            throw UsageError(QStringLiteral("--axis: '%1' must be x, y, z or a list of them, each once").arg(part));
        out.push_back(c);
    }
    return out;
}

void parseReadOptions(const VerbParser &p, AdevRequest &r)
{
    if (p.isSet(QStringLiteral("column")) && p.isSet(QStringLiteral("columns")))
        throw UsageError(QStringLiteral("give at most one of --column and --columns"));
    if (p.isSet(QStringLiteral("column")))
        r.columns = parseColumns(QStringLiteral("column"), p.text(QStringLiteral("column")));
    if (p.isSet(QStringLiteral("columns")))
        r.columns = parseColumns(QStringLiteral("columns"), p.text(QStringLiteral("columns")));
    if (p.isSet(QStringLiteral("column")) && r.columns.size() != 1)
        throw UsageError(QStringLiteral("--column takes one column; use --columns for several"));
    r.imr = isStationRecording(r.file);
    if (r.imr && (p.isSet(QStringLiteral("column")) || p.isSet(QStringLiteral("columns"))))
        throw UsageError(QStringLiteral("a station recording (.imr) has gyro axes: use --axis x|y|z, not --column"));
    if (!r.imr && p.isSet(QStringLiteral("axis")))
        throw UsageError(QStringLiteral("--axis is for station recordings (.imr); use --column for text and binary files"));
    if (r.imr)
        r.columns = parseAxes(p.isSet(QStringLiteral("axis")) ? p.text(QStringLiteral("axis")) : QStringLiteral("x"));
    const QString format = p.isSet(QStringLiteral("format")) ? p.text(QStringLiteral("format")) : QStringLiteral("auto");
    const std::pair<const char *, SampleFormat> formats[] = {
        {"auto", SampleFormat::Auto}, {"text", SampleFormat::Text}, {"f64", SampleFormat::Float64}, {"npy", SampleFormat::Npy}};
    const auto f = std::find_if(std::begin(formats), std::end(formats), [&](const auto &e) { return format == QLatin1String(e.first); });
    if (f == std::end(formats))
        throw UsageError(QStringLiteral("--format: '%1' must be auto, text, f64 or npy").arg(format));
    r.read.format = f->second;
    if (auto n = p.optionalNumber(QStringLiteral("f64-columns"), VerbParser::Domain::Positive)) {
        if (*n != std::round(*n) || *n > 4096 || r.read.format != SampleFormat::Float64)
            throw UsageError(QStringLiteral("--f64-columns: '%1' must be a whole number from 1 to 4096, with --format f64")
                                 .arg(p.text(QStringLiteral("f64-columns"))));
        r.read.f64_columns = static_cast<int>(*n);
    }
    if (p.isSet(QStringLiteral("decimal-comma")) && p.isSet(QStringLiteral("decimal-point")))
        throw UsageError(QStringLiteral("give at most one of --decimal-comma and --decimal-point"));
    r.read.decimal = p.isSet(QStringLiteral("decimal-comma")) ? DecimalMark::Comma
                     : p.isSet(QStringLiteral("decimal-point")) ? DecimalMark::Point
                                                                : DecimalMark::Detect;
    r.read.columns = r.columns;
}

void parseCurveOptions(const VerbParser &p, AdevRequest &r)
{
    using D = VerbParser::Domain;
    r.input = p.isSet(QStringLiteral("input")) ? p.text(QStringLiteral("input")) : QStringLiteral("rate");
    if (r.input != QLatin1String("rate") && r.input != QLatin1String("angle"))
        throw UsageError(QStringLiteral("--input: '%1' must be rate or angle").arg(r.input));
    r.kind_text = p.isSet(QStringLiteral("kind")) ? p.text(QStringLiteral("kind")) : QStringLiteral("oadev");
    const auto kind = parseDevKind(r.kind_text.toStdString());
    if (!kind)
        throw UsageError(QStringLiteral("--kind: '%1' must be one of oadev, adev, mdev, hdev, ohdev, tdev, totdev").arg(r.kind_text));
    r.kind = *kind;
    r.taus_text = p.isSet(QStringLiteral("taus")) ? p.text(QStringLiteral("taus")) : QStringLiteral("octave");
    r.grid = parseTauGrid(r.taus_text.toStdString());
    r.options.kind = r.kind;
    if (auto ci = p.optionalNumber(QStringLiteral("ci"), D::Positive)) {
        if (!(*ci < 1))
            throw UsageError(QStringLiteral("--ci: '%1' must be between 0 and 1").arg(p.text(QStringLiteral("ci"))));
        r.options.ci = *ci;
    }
    if (auto a = p.optionalNumber(QStringLiteral("alpha"), D::Any)) {
        if (*a != std::round(*a) || *a < -2 || *a > 2)
            throw UsageError(QStringLiteral("--alpha: '%1' must be a whole number from -2 to 2").arg(p.text(QStringLiteral("alpha"))));
        r.options.alpha = static_cast<int>(*a);
    }
    r.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    if (auto t = p.optionalNumber(QStringLiteral("threads"), D::Positive))
        r.threads = static_cast<int>(*t);
}

// Parses the command line; empty when --help was printed.
std::optional<AdevRequest> parseAdev(const QStringList &args)
{
    VerbParser p(QStringLiteral("adev"),
                 QStringLiteral("Allan-family deviation of a static recording, with confidence bounds and the\n"
                                "gyro noise terms (IEEE Std 952). FILE: text or CSV (one value per row per column,\n"
                                "'#' comments and one header row allowed), raw float64, .npy, a station recording\n"
                                "(.imr), each optionally gzip-compressed; '-' reads stdin. Rate data in deg/s (or\n"
                                "angle in deg). docs/allan.md has the formats."));
    addAdevOptions(p);
    QCommandLineParser &qp = p.parser();
    QStringList full = args;
    full[0] = QStringLiteral("imualign adev");
    if (!qp.parse(full))
        throw UsageError(qp.errorText());
    if (qp.isSet(QStringLiteral("help"))) {
        QString help = qp.helpText();
        help.replace(0, help.indexOf(QLatin1Char('\n')), QStringLiteral("Usage: imualign adev FILE --rate-hz HZ [options]"));
        printText(help);
        return std::nullopt;
    }
    const QStringList pos = qp.positionalArguments();
    if (pos.isEmpty())
        throw UsageError(QStringLiteral("missing FILE (imualign adev FILE --rate-hz HZ)"));
    if (pos.size() > 1)
        throw UsageError(QStringLiteral("unexpected argument '%1'").arg(QString::fromStdString(displayPath(pos[1].toStdString()))));
    AdevRequest r;
    r.file = pos[0];
    r.rate_hz = p.number(QStringLiteral("rate-hz"), VerbParser::Domain::Positive);
    r.csv = p.isSet(QStringLiteral("csv"));
    r.json = p.json();
    if (r.csv && r.json)
        throw UsageError(QStringLiteral("give at most one of --csv and --json"));
    if (p.isSet(QStringLiteral("plot")))
        r.plot = p.text(QStringLiteral("plot"));
    parseReadOptions(p, r);
    parseCurveOptions(p, r);
    r.read.threads = r.threads;
    return r;
}

// The gyro axes of a station recording, one column each.
SampleColumns readStationRecording(const AdevRequest &r, const QString &name)
{
    QString error;
    const auto rec = devices::readRecording(r.file, &error);
    if (!rec)
        throw UsageError(QStringLiteral("%1: %2").arg(name, error));
    if (!rec->damage.isEmpty())
        std::fprintf(stderr, "imualign adev: warning: %s: %s; read the %zu complete blocks\n", qPrintable(name),
                     qPrintable(rec->damage), rec->blocks);
    if (rec->samples.empty())
        throw UsageError(QStringLiteral("%1: no samples in the recording").arg(name));
    SampleColumns out;
    out.rows = static_cast<std::int64_t>(rec->samples.size());
    for (int axis : r.columns) {
        std::vector<double> col;
        col.reserve(rec->samples.size() + 1);
        for (const ImuSample &s : rec->samples)
            col.push_back(s.gyro_dps[axis - 1]);
        out.columns.push_back(std::move(col));
    }
    return out;
}

// What was computed, for every output form.
struct AdevResult {
    SampleColumns data;
    std::vector<PhaseSeries> phases;
    std::int64_t n_phase = 0;
    std::vector<DevCurve> curves;
    std::vector<std::optional<NoiseTerms>> terms;
};

QString channelName(const AdevRequest &r, std::size_t k);

AdevResult computeAdev(const AdevRequest &r)
{
    AdevResult res;
    const QString name = QString::fromStdString(displayPath(r.file.toStdString()));
    res.data = r.imr ? readStationRecording(r, name) : readSamples(r.file.toStdString(), r.read);
    for (auto &col : res.data.columns) {
        if (r.input == QLatin1String("rate"))
            res.phases.push_back(phaseFromRate(std::move(col), r.rate_hz));
        else
            res.phases.push_back(phaseFromAngle(std::move(col), r.rate_hz));
    }
    res.n_phase = static_cast<std::int64_t>(res.phases.front().x.size());
    const std::vector<std::int64_t> ms = tauGridFactors(r.grid, r.kind, res.n_phase, r.rate_hz);
    std::vector<const PhaseSeries *> ptrs;
    for (const auto &ph : res.phases)
        ptrs.push_back(&ph);
    res.curves = computeCurves(ptrs, ms, r.options, r.threads);
    const bool allan_type = r.kind == DevKind::OverlappingAllan || r.kind == DevKind::Allan || r.kind == DevKind::TotalDev;
    res.terms.resize(res.curves.size());
    for (std::size_t k = 0; k < res.curves.size(); ++k)
        if (std::all_of(res.curves[k].points.begin(), res.curves[k].points.end(), [](const DevPoint &p) { return p.dev == 0; }))
            throw PreconditionError(name.toStdString() + ": " + channelName(r, k).toStdString() +
                                    " is constant: its deviation is 0 at every tau, there is no noise to read "
                                    "(a stuck sensor, or the wrong column?)");
    if (allan_type && r.input == QLatin1String("rate"))
        for (std::size_t k = 0; k < res.curves.size(); ++k)
            if (res.curves[k].points.size() >= 2)
                res.terms[k] = readNoiseTerms(res.curves[k]);
    return res;
}

QString channelName(const AdevRequest &r, std::size_t k)
{
    if (r.imr)
        return QStringLiteral("gyro %1").arg(QLatin1Char("xyz"[r.columns[k] - 1]));
    return QStringLiteral("column %1").arg(r.columns[k]);
}

void writePlot(const AdevRequest &r, const AdevResult &res)
{
#if !IMUALIGN_CLI_RENDER
    // imualign hands every --plot to imualign-render before it parses the
    // command (main.cpp): only the renderer gets here.
    (void)r;
    (void)res;
    throw UsageError(QStringLiteral("--plot: only imualign-render draws plots"));
#else
    std::vector<PlotChannel> pc;
    for (std::size_t k = 0; k < res.curves.size(); ++k)
        pc.push_back({channelName(r, k), &res.curves[k], res.terms[k]});
    const QString title = QStringLiteral("%1 of %2 at %3 Hz (%4 %5 samples)")
                              .arg(r.kind_text, QString::fromStdString(displayPath(r.file.toStdString())))
                              .arg(r.rate_hz).arg(res.data.rows).arg(r.input);
    if (!writeDeviationPlot(r.plot, pc, title, r.kind == DevKind::TimeDev ? QStringLiteral("deg") : QStringLiteral("deg/s")))
        throw UsageError(QStringLiteral("--plot: cannot write '%1'").arg(QString::fromStdString(displayPath(r.plot.toStdString()))));
#endif
}

// Every number with 17 significant digits: it reads back to the same double, as in the JSON.
QString csvText(const AdevRequest &r, const AdevResult &res)
{
    QString s = QStringLiteral("tau_s,m,n,dev,ci_lo,ci_hi,edf,alpha,column\n");
    for (std::size_t k = 0; k < res.curves.size(); ++k)
        for (const DevPoint &pt : res.curves[k].points)
            s += QStringLiteral("%1,%2,%3,%4,%5,%6,%7,%8,%9\n")
                     .arg(g(pt.tau_s, 17)).arg(pt.m).arg(pt.n).arg(g(pt.dev, 17), g(pt.ci_lo, 17), g(pt.ci_hi, 17), g(pt.edf, 17))
                     .arg(pt.alpha).arg(r.columns[k]);
    return s;
}

QJsonObject pointJson(const DevPoint &pt)
{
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
    return q;
}

QJsonObject adevJson(const AdevRequest &r, const AdevResult &res)
{
    QJsonObject o;
    o[QStringLiteral("file")] = r.file;
    o[QStringLiteral("kind")] = r.kind_text;
    o[QStringLiteral("input")] = r.input;
    o[QStringLiteral("rate_hz")] = r.rate_hz;
    o[QStringLiteral("samples")] = static_cast<double>(res.data.rows);
    o[QStringLiteral("phase_points")] = static_cast<double>(res.n_phase);
    o[QStringLiteral("ci")] = r.options.ci;
    o[QStringLiteral("taus")] = r.taus_text;
    QJsonArray chans;
    for (std::size_t k = 0; k < res.curves.size(); ++k) {
        QJsonObject c;
        c[QStringLiteral("column")] = r.columns[k];
        if (r.imr)
            c[QStringLiteral("axis")] = QString(QLatin1Char("xyz"[r.columns[k] - 1]));
        c[QStringLiteral("removed_mean")] = res.phases[k].removed_mean;
        QJsonArray pts;
        for (const DevPoint &pt : res.curves[k].points)
            pts.append(pointJson(pt));
        c[QStringLiteral("points")] = pts;
        c[QStringLiteral("noise_terms")] = res.terms[k] ? QJsonValue(termsJson(*res.terms[k])) : QJsonValue(QJsonValue::Null);
        chans.append(c);
    }
    o[QStringLiteral("channels")] = chans;
    return o;
}

QString tableText(const AdevRequest &r, const AdevResult &res)
{
    const QString ci_pct = g(100 * r.options.ci, 4);
    const QString name = QString::fromStdString(displayPath(r.file.toStdString()));
    QString s;
    for (std::size_t k = 0; k < res.curves.size(); ++k) {
        s += QStringLiteral("%1 of %2, %3: %4 %5 samples at %6 Hz (mean %7 removed), %8 % bounds\n")
                 .arg(r.kind_text, name, channelName(r, k)).arg(res.data.rows).arg(r.input).arg(r.rate_hz)
                 .arg(g(res.phases[k].removed_mean)).arg(ci_pct);
        s += QStringLiteral("  %1 %2 %3 %4 %5 %6 %7  %8\n")
                 .arg(QStringLiteral("tau_s"), 12).arg(QStringLiteral("m"), 10).arg(QStringLiteral("n"), 10)
                 .arg(QStringLiteral("dev"), 12).arg(QStringLiteral("ci_lo"), 12).arg(QStringLiteral("ci_hi"), 12)
                 .arg(QStringLiteral("edf"), 10).arg(QStringLiteral("noise"));
        for (const DevPoint &pt : res.curves[k].points)
            s += QStringLiteral("  %1 %2 %3 %4 %5 %6 %7  %8%9\n")
                     .arg(g(pt.tau_s, 6), 12).arg(pt.m, 10).arg(pt.n, 10).arg(g(pt.dev, 6), 12).arg(g(pt.ci_lo, 6), 12)
                     .arg(g(pt.ci_hi, 6), 12).arg(g(pt.edf, 5), 10)
                     .arg(QString::fromStdString(noiseTypeName(pt.alpha)))
                     .arg(pt.alpha_identified ? QString() : QStringLiteral(" (not identified)"));
        if (res.terms[k])
            s += termsText(*res.terms[k]);
        else
            s += QStringLiteral("Noise terms: read off an Allan-type curve of rate data (--kind oadev, --input rate).\n");
        s += QLatin1Char('\n');
    }
    return s;
}

}  // namespace

int adevCommand(const QStringList &args)
{
    const std::optional<AdevRequest> r = parseAdev(args);
    if (!r)
        return kExitOk;
    const AdevResult res = computeAdev(*r);
    if (!r->plot.isEmpty())
        writePlot(*r, res);
    if (r->csv)
        printText(csvText(*r, res));
    else if (r->json)
        printJson(adevJson(*r, res));
    else
        printText(tableText(*r, res));
    return kExitOk;
}

}  // namespace imualign::cli
