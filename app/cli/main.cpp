// imualign: headless command-line front end of the station.
#include "cli_common.h"
#include "commands.h"

#include "imualign/core/errors.h"

#include <QCoreApplication>

#include <cstdio>
#include <exception>

namespace {

using imualign::cli::kExitOk;
using imualign::cli::kExitUsage;

struct Verb {
    const char *name;
    const char *summary;
    int (*run)(const QStringList &);
};

constexpr Verb kVerbs[] = {
    {"budget", "misalignment budget of a mounting (article Example 1)", imualign::cli::runBudget},
    {"requirement", "allowable misalignment for a maneuver, or the error a given M causes (Example 2)",
     imualign::cli::runRequirement},
    {"plan", "averaging time for an alignment accuracy goal (Example 3)", imualign::cli::runPlan},
    {"table", "manual rate-table control: status, enable, disable, rate, position, stop", imualign::cli::runTable},
};

void printUsage(std::FILE *to)
{
    std::fprintf(to, "Usage: imualign <command> [options]   (imualign <command> --help for its options)\n\n"
                     "Commands:\n");
    for (const auto &v : kVerbs)
        std::fprintf(to, "  %-12s %s\n", v.name, v.summary);
    std::fprintf(to, "\nOptions:\n  --help       this text\n  --version    version and source revision\n");
}

void printError(const char *verb, const char *message)
{
    std::fprintf(stderr, "imualign %s: %s\n", verb, message);
}

}  // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("imualign"));
    QCoreApplication::setApplicationVersion(QStringLiteral(IMUALIGN_VERSION));
    const QStringList args = QCoreApplication::arguments().mid(1);

    if (args.isEmpty()) {
        printUsage(stderr);
        return kExitUsage;
    }
    const QString first = args.first();
    if (first == QLatin1String("--help") || first == QLatin1String("-h") || first == QLatin1String("help")) {
        printUsage(stdout);
        return kExitOk;
    }
    if (first == QLatin1String("--version")) {
        std::printf("imualign %s (source %s)\n", IMUALIGN_VERSION, IMUALIGN_SOURCE_REVISION);
        return kExitOk;
    }
    for (const auto &v : kVerbs) {
        if (first != QLatin1String(v.name))
            continue;
        try {
            return v.run(args);
        } catch (const imualign::cli::UsageError &e) {
            printError(v.name, e.what());
        } catch (const imualign::PreconditionError &e) {
            printError(v.name, e.what());
        } catch (const imualign::IllConditionedError &e) {
            printError(v.name, e.what());
        }
        return kExitUsage;
    }
    std::fprintf(stderr, "imualign: unknown command '%s' (imualign --help lists them)\n", qPrintable(first));
    return kExitUsage;
}
