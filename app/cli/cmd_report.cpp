// imualign report: a unit's calibration certificate and a run's report as PDF,
// from the results database (and, for the Allan plot, the unit's verified raw
// recording). The file is written atomically: complete or not at all.
#include "cli_common.h"
#include "commands.h"

#include "imualign/db/sqlite_store.h"
#include "imualign/report/report.h"

#include <QFileInfo>
#include <QJsonObject>

#include <algorithm>
#include <memory>

namespace imualign::cli {
namespace {

using namespace imualign::db;
using report::CertificateData;
using report::PaperSize;
using report::RunReportData;

void addCommonOptions(VerbParser &p)
{
    p.addValueOption(QStringLiteral("out"), QStringLiteral("The PDF file to write (required; replaced atomically)."), QStringLiteral("file.pdf"));
    p.addValueOption(QStringLiteral("page"), QStringLiteral("Paper size: a4 (default) or letter."), QStringLiteral("a4|letter"));
    p.addValueOption(QStringLiteral("db"), QStringLiteral("The results database (default %1).").arg(defaultDatabasePath()), QStringLiteral("file"));
}

struct Common {
    QString out;
    PaperSize paper = PaperSize::A4;
};

Common commonOptions(const VerbParser &p)
{
    Common c;
    if (!p.isSet(QStringLiteral("out")))
        throw UsageError(QStringLiteral("missing required option --out FILE.pdf"));
    c.out = p.text(QStringLiteral("out"));
    if (c.out.isEmpty())
        throw UsageError(QStringLiteral("--out: the file name is empty"));
    if (p.isSet(QStringLiteral("page"))) {
        const QString page = p.text(QStringLiteral("page")).toLower();
        if (page == QLatin1String("letter"))
            c.paper = PaperSize::Letter;
        else if (page != QLatin1String("a4"))
            throw UsageError(QStringLiteral("--page: '%1' is not a4 or letter").arg(p.text(QStringLiteral("page"))));
    }
    return c;
}

// Reports only read: a mistyped database path is an error (exit 3), never a new file.
std::unique_ptr<SqliteStore> openExisting(const VerbParser &p)
{
    const QString path = p.isSet(QStringLiteral("db")) ? p.text(QStringLiteral("db")) : defaultDatabasePath();
    if (!QFileInfo::exists(path))
        throw StoreError(QStringLiteral("database '%1' does not exist").arg(path));
    SqliteOptions options;
    options.path = path;
    options.read_only = true;
    return std::make_unique<SqliteStore>(options);
}

// The library writes through QSaveFile (complete or not at all). An output
// that cannot be written is bad input (exit 2), like db export --output.
int checked(const report::WriteResult &r)
{
    if (!r.ok())
        throw UsageError(QStringLiteral("--out: ") + r.error);
    return r.pages;
}

QString paperName(PaperSize p) { return p == PaperSize::A4 ? QStringLiteral("a4") : QStringLiteral("letter"); }

int runUnitReport(const QStringList &args)
{
    VerbParser p(QStringLiteral("report unit"),
                 QStringLiteral("A unit's calibration certificate as PDF: identification, M and M^-1 with expanded\n"
                                "uncertainty (k = 2), angles, scale errors, verification against the limits, the verdict,\n"
                                "the static capture's Allan deviation (from the verified raw recording) and a content hash.\n"
                                "Without --run: the unit's latest finished run.\n"
                                "Exit codes: 0 written, 2 bad usage, unknown serial or run, or an output that cannot be\n"
                                "written, 3 the database is missing or unreadable."));
    p.addPositional(QStringLiteral("SERIAL"), QStringLiteral("The unit's serial number."));
    p.addValueOption(QStringLiteral("run"), QStringLiteral("The run to certify (default: the unit's latest finished run)."), QStringLiteral("uuid"));
    addCommonOptions(p);
    if (!p.parse(args))
        return kExitOk;
    const Common opt = commonOptions(p);
    const QString serial = p.positional(0);
    const auto store = openExisting(p);

    QString uuid;
    if (p.isSet(QStringLiteral("run"))) {
        uuid = p.text(QStringLiteral("run"));
    } else {
        const auto history = store->unitHistory(serial);
        if (history.empty())
            throw UsageError(QStringLiteral("serial '%1' has no runs in %2").arg(serial, store->path()));
        for (const HistoryRow &h : history)
            if (h.status != RunStatus::Running)
                uuid = h.run_uuid;  // oldest first: the last finished one wins
        if (uuid.isEmpty())
            throw UsageError(QStringLiteral("serial '%1' has no finished run in %2 (its run is still running)").arg(serial, store->path()));
    }
    const auto run = store->runDetails(uuid);
    if (!run)
        throw UsageError(QStringLiteral("--run: no run '%1' in %2").arg(uuid, store->path()));
    const auto unit = std::find_if(run->header.units.begin(), run->header.units.end(), [&](const RunUnit &u) { return u.serial == serial; });
    if (unit == run->header.units.end())
        throw UsageError(QStringLiteral("serial '%1' is not a unit of run %2").arg(serial, uuid));
    if (run->status == RunStatus::Running)
        throw UsageError(QStringLiteral("run %1 is still running: it has no outcome to certify").arg(uuid));

    const CertificateData cert = report::buildCertificate(*run, unit->slot);
    const int pages = checked(report::writeCertificateFile(opt.out, cert, opt.paper));
    if (p.json()) {
        printJson(QJsonObject{{"file", opt.out},
                              {"kind", "certificate"},
                              {"pages", pages},
                              {"paper", paperName(opt.paper)},
                              {"serial", serial},
                              {"run_uuid", uuid},
                              {"slot", unit->slot},
                              {"verdict", toString(cert.result.verdict)},
                              {"raw_data", cert.raw.text()},
                              {"allan_plot", cert.allan.noise.has_value()},
                              {"content_sha256", cert.content_sha256},
                              {"canonical_text", cert.canonical_text}});
    } else {
        printText(QStringLiteral("wrote %1 (%2 page(s)): certificate of %3, run %4, verdict %5\ncontent SHA-256 %6\n%7\n")
                      .arg(opt.out).arg(pages).arg(serial, uuid, toString(cert.result.verdict).toUpper(), cert.content_sha256,
                           cert.allan.noise ? QStringLiteral("Allan plot: ") + cert.raw.text() : cert.allan.note));
    }
    return kExitOk;
}

int runRunReport(const QStringList &args)
{
    VerbParser p(QStringLiteral("report run"),
                 QStringLiteral("A run's report as PDF: every unit with its verdict and key figures, the step\n"
                                "timeline, faults and operator events, dropped-frame counts.\n"
                                "Exit codes: 0 written, 2 bad usage, unknown run or an output that cannot be written,\n"
                                "3 the database is missing or unreadable."));
    p.addPositional(QStringLiteral("UUID"), QStringLiteral("The run's uuid."));
    addCommonOptions(p);
    if (!p.parse(args))
        return kExitOk;
    const Common opt = commonOptions(p);
    const QString uuid = p.positional(0);
    const auto store = openExisting(p);
    const auto run = store->runDetails(uuid);
    if (!run)
        throw UsageError(QStringLiteral("no run '%1' in %2").arg(uuid, store->path()));
    const RunReportData data = report::buildRunReport(*run);
    const int pages = checked(report::writeRunReportFile(opt.out, data, opt.paper));
    if (p.json())
        printJson(QJsonObject{{"file", opt.out},
                              {"kind", "run"},
                              {"pages", pages},
                              {"paper", paperName(opt.paper)},
                              {"run_uuid", uuid},
                              {"status", toString(run->status)},
                              {"units", qint64(run->units.size())},
                              {"chain_hash", run->chain_hash}});
    else
        printText(QStringLiteral("wrote %1 (%2 page(s)): report of run %3, %4, %5 unit(s)\n")
                      .arg(opt.out).arg(pages).arg(uuid, toString(run->status)).arg(run->units.size()));
    return kExitOk;
}

}  // namespace

int reportCommand(const QStringList &args)
{
    const QString sub = args.value(1);
    if (sub.isEmpty())
        throw UsageError(QStringLiteral("missing report kind (unit, run)"));
    if (sub == QLatin1String("--help") || sub == QLatin1String("-h")) {
        printText(QStringLiteral("Usage: imualign report unit SERIAL [--run UUID] --out FILE.pdf [--page a4|letter] [--db FILE] [--json]\n"
                                 "       imualign report run UUID --out FILE.pdf [--page a4|letter] [--db FILE] [--json]\n"));
        return kExitOk;
    }
    if (sub == QLatin1String("unit"))
        return runUnitReport(args.mid(1));
    if (sub == QLatin1String("run"))
        return runRunReport(args.mid(1));
    throw UsageError(QStringLiteral("unknown report kind '%1' (unit, run)").arg(sub));
}

}  // namespace imualign::cli
