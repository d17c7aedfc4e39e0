// imualign db sync: the station's replicator, headless. Sends the outbox of
// finished runs to the central database; --once drains and exits, otherwise
// it keeps going (backing off while the server is unreachable) until SIGINT
// or SIGTERM, finishing or abandoning (rolled back) the run in flight.
#include "cmd_db_central.h"

#include "imualign/db/replicator.h"
#include "imualign/db/sqlite_store.h"

#include <QFileInfo>
#include <QJsonObject>

#include <csignal>
#include <cstdio>

namespace imualign::cli {
namespace {

volatile std::sig_atomic_t g_stop = 0;
void onStopSignal(int) { g_stop = 1; }

QString ageText(double s)
{
    if (s < 120)
        return QStringLiteral("%1 s").arg(qint64(s));
    if (s < 7200)
        return QStringLiteral("%1 min").arg(qint64(s / 60));
    return QStringLiteral("%1 h").arg(fixed(s / 3600, 1));
}

QString summary(const db::SyncReport &r)
{
    QString s = QStringLiteral("sent %1 run(s)").arg(r.runs_sent);
    if (r.runs_already_present)
        s += QStringLiteral(" (+%1 already there)").arg(r.runs_already_present);
    s += QStringLiteral(", %1 event(s); backlog %2 run(s)").arg(r.events_sent).arg(r.backlog.pending);
    if (r.backlog.pending)
        s += QStringLiteral(", oldest %1").arg(ageText(r.backlog.oldestAgeS()));
    return s;
}

QJsonObject reportJson(const db::SyncReport &r)
{
    return QJsonObject{{"runs_sent", r.runs_sent},
                       {"runs_already_present", r.runs_already_present},
                       {"events_sent", r.events_sent},
                       {"ok", !r.failed},
                       {"error", r.error},
                       {"backlog_runs", r.backlog.pending},
                       {"backlog_oldest_age_s", r.backlog.oldestAgeS()},
                       {"backlog_events", r.backlog.pending_events}};
}

}  // namespace

void addCentralConfigOption(VerbParser &p)
{
    p.addValueOption(QStringLiteral("central-config"),
                     QStringLiteral("The central database's connection file (default %1 when it exists; "
                                    "IMUALIGN_CENTRAL_* variables override it).")
                         .arg(db::defaultCentralConfigPath()),
                     QStringLiteral("file"));
}

db::CentralConfig centralConfig(const VerbParser &p)
{
    QString path;
    if (p.isSet(QStringLiteral("central-config")))
        path = p.text(QStringLiteral("central-config"));
    else if (QFileInfo::exists(db::defaultCentralConfigPath()))
        path = db::defaultCentralConfigPath();
    try {
        return db::loadCentralConfig(path);
    } catch (const db::ConfigError &e) {
        throw UsageError(QString::fromStdString(e.what()));
    }
}

std::unique_ptr<db::PostgresStore> openCentral(const VerbParser &p)
{
    return std::make_unique<db::PostgresStore>(centralConfig(p), /*read_only=*/true);
}

int runDbSync(const QStringList &args)
{
    VerbParser p(QStringLiteral("db sync"),
                 QStringLiteral("Send the station's finished runs (steps, results, raw-data references, events) to the\n"
                                "central database, one transaction per run, keyed by the run uuid. Without --once it\n"
                                "keeps going until SIGINT/SIGTERM, retrying with backoff while the server is unreachable.\n"
                                "Exit code 3 when --once could not reach the server or a run was refused."));
    p.addValueOption(QStringLiteral("db"), QStringLiteral("The station's results database (default %1).").arg(db::defaultDatabasePath()),
                     QStringLiteral("file"));
    addCentralConfigOption(p);
    p.addFlag(QStringLiteral("once"), QStringLiteral("Send what is pending now and exit."));
    p.addValueOption(QStringLiteral("interval-s"), QStringLiteral("Look for newly finished runs this often (default 2)."),
                     QStringLiteral("s"));
    p.addValueOption(QStringLiteral("max-backoff-s"),
                     QStringLiteral("Longest wait between retries while the server is unreachable (default 30)."), QStringLiteral("s"));
    if (!p.parse(args))
        return kExitOk;
    db::ReplicatorOptions o;
    o.sqlite_path = p.isSet(QStringLiteral("db")) ? p.text(QStringLiteral("db")) : db::defaultDatabasePath();
    o.central = centralConfig(p);
    if (auto v = p.optionalNumber(QStringLiteral("interval-s"), VerbParser::Domain::Positive))
        o.idle_poll_ms = int(*v * 1000);
    if (auto v = p.optionalNumber(QStringLiteral("max-backoff-s"), VerbParser::Domain::Positive)) {
        o.backoff_max_ms = int(*v * 1000);
        o.backoff_initial_ms = std::min(o.backoff_initial_ms, o.backoff_max_ms);
    }
    if (!QFileInfo::exists(o.sqlite_path))
        throw db::StoreError(QStringLiteral("database '%1' does not exist").arg(o.sqlite_path));
    db::Replicator replicator(o);

    if (p.isSet(QStringLiteral("once"))) {
        const db::SyncReport r = replicator.drain();
        if (p.json())
            printJson(reportJson(r));
        else
            printText(summary(r) + QLatin1Char('\n'));
        if (r.failed) {
            std::fprintf(stderr, "imualign db sync: %s\n", qPrintable(r.error));
            return kExitStation;
        }
        return kExitOk;
    }

    struct sigaction sa {}, old_int {}, old_term {};
    sa.sa_handler = onStopSignal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
    if (!p.json()) {
        std::printf("imualign db sync: %s -> %s (origin %s)\n", qPrintable(o.sqlite_path), qPrintable(o.central.describe()),
                    qPrintable(replicator.outbox().origin()));
        std::fflush(stdout);
    }
    db::SyncReport total;
    QString last_error;
    replicator.run([] { return g_stop != 0; },
                   [&](const db::SyncReport &r) {
                       total.runs_sent += r.runs_sent;
                       total.runs_already_present += r.runs_already_present;
                       total.events_sent += r.events_sent;
                       total.backlog = r.backlog;
                       if (p.json())
                           return;  // one JSON object at the end, nothing else on stdout
                       // One line per change: progress, a new error, recovery; not one per retry.
                       if (r.failed && r.error != last_error)
                           std::printf("unreachable or refused (retrying with backoff, backlog %lld): %s\n",
                                       static_cast<long long>(r.backlog.pending), qPrintable(r.error));
                       else if (!r.failed && !last_error.isEmpty())
                           std::printf("central database reachable again\n");
                       if (r.runs_sent || r.runs_already_present || r.events_sent)
                           std::printf("%s\n", qPrintable(summary(r)));
                       last_error = r.failed ? r.error : QString();
                       std::fflush(stdout);
                   });
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGTERM, &old_term, nullptr);
    if (p.json())
        printJson(reportJson(total));
    else
        printText(QStringLiteral("stopped: ") + summary(total) + QLatin1Char('\n'));
    return kExitOk;
}

}  // namespace imualign::cli
