// imualign: headless command-line front end of the station. Built twice
// (app/cli/CMakeLists.txt): `imualign` (QtCore only), which hands the verbs
// that draw to `imualign-render` (IMUALIGN_CLI_RENDER: the same CLI with
// QtGui, a QGuiApplication for them).
#include "cli_common.h"
#include "commands.h"

#include "imualign/core/data_dir.h"
#include "imualign/core/errors.h"
#include "imualign/db/results_store.h"

#include <QCoreApplication>
#if IMUALIGN_CLI_RENDER
#include <QGuiApplication>
#endif

#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

namespace {

using imualign::cli::kExitOk;
using imualign::cli::kExitUsage;

struct Verb {
    const char *name;
    const char *summary;
    int (*run)(const QStringList &);
};

constexpr Verb kVerbs[] = {
    {"run", "calibrate the fixture's units: the station's main job (--simulate for the simulator)", imualign::cli::runCommand},
    {"analyze", "recompute a run from its raw recordings and print its table", imualign::cli::analyzeCommand},
    {"budget", "misalignment budget of a mounting (article Example 1)", imualign::cli::budgetCommand},
    {"requirement", "allowable misalignment for a maneuver, or the error a given M causes (Example 2)",
     imualign::cli::requirementCommand},
    {"plan", "averaging time for an alignment accuracy goal (Example 3)", imualign::cli::planCommand},
    {"adev", "Allan deviation of a recording, confidence bounds and noise terms", imualign::cli::adevCommand},
    {"db", "results database: history, export, stats, check; sync to the central database; station users", imualign::cli::dbCommand},
    {"table", "manual rate-table control: status, enable, disable, rate, position, stop", imualign::cli::tableCommand},
    {"record", "static capture of every fixture slot into raw recordings", imualign::cli::recordCommand},
#if IMUALIGN_CLI_RENDER
    {"report", "a unit's calibration certificate or a run's report as PDF", imualign::cli::reportCommand},
#else
    {"report", "a unit's calibration certificate or a run's report as PDF", nullptr},  // imualign-render's
#endif
};

void printUsage(std::FILE *to)
{
    std::fprintf(to, "Usage: imualign <command> [options]   (imualign <command> --help for its options)\n\n"
                     "Commands:\n");
    for (const auto &v : kVerbs)
        std::fprintf(to, "  %-12s %s\n", v.name, v.summary);
    std::fprintf(to, "\nOptions:\n  --help       this text\n  --version    version, source revision and data directory\n");
}

void printError(const char *verb, const char *message)
{
    std::fprintf(stderr, "imualign %s: %s\n", verb, message);
}

// A verb that renders a plot (text needs fonts) gets a QGuiApplication on the
// offscreen platform unless the caller chose one; all others stay QtCore only.
bool wantsGui(int argc, char *argv[])
{
    if (argc > 1 && std::strcmp(argv[1], "report") == 0)  // PDF pages: fonts and QPdfWriter
        return true;
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "--plot") == 0 || std::strncmp(argv[i], "--plot=", 7) == 0)
            return true;
    return false;
}

#if IMUALIGN_CLI_RENDER
std::unique_ptr<QCoreApplication> makeApplication(int &argc, char *argv[])
{
    if (wantsGui(argc, argv)) {
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
            qputenv("QT_QPA_PLATFORM", "offscreen");
        // Qt falls back to /tmp/runtime-<user> itself but warns on stderr;
        // provide that directory so an error stays the only stderr line.
        if (qEnvironmentVariableIsEmpty("XDG_RUNTIME_DIR")) {
            const QByteArray dir = QByteArray("/tmp/runtime-") + QByteArray::number(static_cast<qulonglong>(::getuid()));
            ::mkdir(dir.constData(), 0700);
            struct stat st {};
            if (::stat(dir.constData(), &st) == 0 && st.st_uid == ::getuid() && (st.st_mode & 0777) == 0700)
                qputenv("XDG_RUNTIME_DIR", dir);
        }
        return std::make_unique<QGuiApplication>(argc, argv);
    }
    return std::make_unique<QCoreApplication>(argc, argv);
}
#endif

}  // namespace

int main(int argc, char *argv[])
{
#if IMUALIGN_CLI_RENDER
    const std::unique_ptr<QCoreApplication> app_holder = makeApplication(argc, argv);
#else
    if (wantsGui(argc, argv))
        return imualign::cli::execRenderer(argc, argv);  // returns only when it cannot
    const auto app_holder = std::make_unique<QCoreApplication>(argc, argv);
#endif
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
        // Which data directory this program reads (core/data_dir.h): the package's test checks it.
        const std::string data = imualign::dataDirectory();
        std::printf("data: %s\n", data.empty() ? "none on disk (the compiled-in copies only)" : data.c_str());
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
        } catch (const imualign::db::StoreError &e) {
            printError(v.name, e.what());
            return imualign::cli::kExitStation;
        }
        return kExitUsage;
    }
    std::fprintf(stderr, "imualign: unknown command '%s' (imualign --help lists them)\n", qPrintable(first));
    return kExitUsage;
}
