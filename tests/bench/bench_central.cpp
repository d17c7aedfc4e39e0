// bench_central: replication into the central PostgreSQL database.
//   1. sustained throughput: 8 stations, each with a backlog of generated
//      runs, replicate concurrently (8 `imualign db sync --once` processes);
//      runs per second into the central server.
//   2. one-hour outage of a 16-station line: each station finished one 4-unit
//      run every 3 minutes while the server was down (20 runs each, 320 in
//      all); time for all 16 replicators to drain once it is back.
// Runs are generated through SqliteStore (a backlog in seconds, not hours):
// 4 units, 6 averaging windows per unit, results, raw-data references,
// events. The server: IMUALIGN_CENTRAL_* when set, otherwise a throwaway
// PostgreSQL 15 started here with fsync on (scripts/pg-throwaway).
// Usage: bench_central [--runs-per-station N]   (phase 1, default 250)
#include "../db/db_test_support.h"

#include "imualign/db/central_config.h"
#include "imualign/db/postgres_store.h"
#include "imualign/db/sqlite_store.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>

#include <cstdio>
#include <memory>

using namespace imualign::db;
using namespace imualign::db::test;

namespace {

void generate(const QString &path, const QString &station, int first, int n, const QDateTime &start, int spacing_s)
{
    SqliteOptions o;
    o.path = path;
    o.synchronous_full = false;  // generation only; the replicator's reads and marks are what is timed
    SqliteStore store(o);
    for (int i = first; i < first + n; ++i) {
        RunHeader h = headerFor(i, station, start.addSecs(qint64(spacing_s) * (i - first) - 600LL * i));
        h.fixture_id = station + QStringLiteral("-fx");
        const QString uuid = store.beginRun(h);
        for (int seq = 0; seq < kStepsPerUnit; ++seq) {
            std::vector<StepRecord> table_step;
            for (int slot = 0; slot < kUnitsPerRun; ++slot)
                table_step.push_back(stepFor(i, slot, seq));
            store.addSteps(uuid, table_step);
        }
        RunOutcome out = outcomeFor(i);
        out.ended_utc = h.started_utc.addSecs(170);
        store.finishRun(uuid, out);
    }
}

// All stations' `db sync --once` at once; wall time until the last exits.
double syncAll(const QStringList &dbs, const CentralConfig &c)
{
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("IMUALIGN_CENTRAL_HOST", c.host);
    env.insert("IMUALIGN_CENTRAL_PORT", QString::number(c.port));
    env.insert("IMUALIGN_CENTRAL_DATABASE", c.database);
    env.insert("IMUALIGN_CENTRAL_USER", c.user);
    env.insert("IMUALIGN_CENTRAL_PASSWORD", c.password);
    std::vector<std::unique_ptr<QProcess>> procs;
    QElapsedTimer t;
    t.start();
    for (const QString &db : dbs) {
        auto p = std::make_unique<QProcess>();
        p->setProcessEnvironment(env);
        p->start(QStringLiteral(IMUALIGN_CLI), {"db", "sync", "--once", "--db", db});
        procs.push_back(std::move(p));
    }
    for (auto &p : procs)
        if (!p->waitForFinished(600000) || p->exitCode() != 0) {
            std::fprintf(stderr, "bench_central: a replicator failed: %s\n", p->readAllStandardError().constData());
            std::exit(3);
        }
    return double(t.nsecsElapsed()) / 1e9;
}

}  // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    int per_station = 250;
    for (int i = 1; i + 1 < argc; ++i)
        if (QByteArray(argv[i]) == "--runs-per-station")
            per_station = std::max(1, std::atoi(argv[i + 1]));
    QTemporaryDir dir;
    // Its own directory under /tmp: the server runs as user postgres when
    // started by root, and must reach it.
    QTemporaryDir pg_tmp(QStringLiteral("/tmp/imualign-bench-pg-XXXXXX"));
    const QString pgdir = pg_tmp.path();
    const bool own_server = qEnvironmentVariableIsEmpty("IMUALIGN_CENTRAL_HOST");
    CentralConfig base;
    if (own_server) {
        QProcess start;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("PG_FSYNC", "on");
        start.setProcessEnvironment(env);
        start.start(QStringLiteral(PG_THROWAWAY), {"start", pgdir});
        if (!start.waitForFinished(120000) || start.exitCode() != 0) {
            std::fprintf(stderr, "bench_central: cannot start PostgreSQL: %s\n", start.readAllStandardError().constData());
            return 3;
        }
        QFile port(pgdir + "/port"), pw(pgdir + "/pwfile");
        port.open(QIODevice::ReadOnly);
        pw.open(QIODevice::ReadOnly);
        base.host = "127.0.0.1";
        base.port = port.readAll().trimmed().toInt();
        base.user = "postgres";
        base.password = QString::fromUtf8(pw.readAll().trimmed());
    } else {
        base = loadCentralConfig({});
    }
    auto stop = [&] {
        if (own_server)
            QProcess::execute(QStringLiteral(PG_THROWAWAY), {"stop", pgdir});
    };
    std::printf("server: %s%s\n", qPrintable(base.describe()), own_server ? " (throwaway, fsync on)" : "");
    try {
        // 1. sustained throughput, 8 stations
        CentralConfig c1 = base;
        c1.database = QStringLiteral("bench_throughput_%1").arg(QCoreApplication::applicationPid());
        { PostgresStore create(c1); }
        QStringList dbs;
        const QDateTime t0 = QDateTime::currentDateTimeUtc().addDays(-1);
        for (int s = 0; s < 8; ++s) {
            dbs << dir.filePath(QStringLiteral("tp-st%1.sqlite").arg(s));
            generate(dbs.back(), QStringLiteral("line1-st%1").arg(s, 2, 10, QLatin1Char('0')), 10000 * s, per_station, t0, 180);
        }
        const double t1 = syncAll(dbs, c1);
        const qint64 n1 = PostgresStore(c1, true).runCount();
        std::printf("throughput: 8 stations x %d runs (4 units, %d windows each): %lld runs in %.2f s = %.0f runs/s "
                    "(%.0f unit results/s)\n",
                    per_station, kStepsPerUnit, static_cast<long long>(n1), t1, double(n1) / t1, 4.0 * double(n1) / t1);

        // 2. one-hour outage of a 16-station line: a 4-unit run every 3 min per station
        CentralConfig c2 = base;
        c2.database = QStringLiteral("bench_outage_%1").arg(QCoreApplication::applicationPid());
        { PostgresStore create(c2); }
        QStringList line;
        const QDateTime outage_start = QDateTime::currentDateTimeUtc().addSecs(-3600);
        for (int s = 0; s < 16; ++s) {
            line << dir.filePath(QStringLiteral("line-st%1.sqlite").arg(s));
            generate(line.back(), QStringLiteral("line2-st%1").arg(s, 2, 10, QLatin1Char('0')), 10000 * s, 20, outage_start, 180);
        }
        const double t2 = syncAll(line, c2);
        const qint64 n2 = PostgresStore(c2, true).runCount();
        std::printf("outage: 16 stations x 1 run / 3 min for 1 h = %lld runs backlog; drained in %.2f s (%.0f runs/s) "
                    "once the server answers (plus at most the replicator's backoff, 30 s by default, before it retries)\n",
                    static_cast<long long>(n2), t2, double(n2) / t2);
        const CheckReport check = PostgresStore(c2, true).check();
        std::printf("central check after the drain: %s (%lld runs)\n", check.ok() ? "ok" : "FAILED",
                    static_cast<long long>(check.finished_runs));
    } catch (const std::exception &e) {
        std::fprintf(stderr, "bench_central: %s\n", e.what());
        stop();
        return 3;
    }
    stop();
    return 0;
}
