// Store-and-forward against a real PostgreSQL 15 server, with real
// processes: station processes (central_station, each with its own SQLite
// file) write generated runs while `imualign db sync` processes replicate
// them. The network, the server and the replicators fail in the ways a line
// sees: concurrent stations, the server stopped mid-replication and
// restarted, a replicator SIGKILLed mid-send, connections refused for a while
// and dropped mid-send. Afterwards the central database holds exactly the
// union of the stations' finished runs, each once and whole
// (centralHoldsExactly). Waits poll with deadlines; nothing sleeps.
#include "central_test_support.h"

#include "imualign/db/outbox.h"
#include "imualign/db/station_audit.h"

#include <QDeadlineTimer>
#include <QFile>
#include <QPointer>
#include <QProcess>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTemporaryDir>
#include <QTest>

#include <memory>
#include <random>

#include <signal.h>
#include <sys/stat.h>

using namespace imualign::db;
using namespace imualign::db::test;

namespace {

std::unique_ptr<QProcess> startStation(const QString &db, const QString &station, int first, int count, bool no_sync = false)
{
    auto p = std::make_unique<QProcess>();
    QStringList args = {db, station, QString::number(first), QString::number(count)};
    if (no_sync)
        args << QStringLiteral("--no-sync");
    p->start(QStringLiteral(CENTRAL_STATION), args);
    return p;
}

std::unique_ptr<QProcess> startSync(const QString &db, const CentralConfig &c, const QStringList &extra = {})
{
    auto p = std::make_unique<QProcess>();
    p->setProcessEnvironment(centralEnv(c));
    p->start(QStringLiteral(IMUALIGN_CLI),
             QStringList{"db", "sync", "--db", db, "--interval-s", "0.1", "--max-backoff-s", "0.4"} + extra);
    return p;
}

struct Cli {
    int code = -1;
    QString out, err;
};

Cli runCli(const QStringList &args, const QProcessEnvironment &env = QProcessEnvironment::systemEnvironment())
{
    QProcess p;
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(IMUALIGN_CLI), args);
    Cli r;
    if (!p.waitForFinished(60000)) {
        p.kill();
        p.waitForFinished();
        return r;
    }
    r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

bool finishedOk(QProcess &p, int ms)
{
    return p.waitForFinished(ms) && p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
}

qint64 centralRuns(const CentralConfig &c)
{
    PgRaw raw(c);
    return raw.ok() ? raw.scalar(QStringLiteral("SELECT COUNT(*) FROM runs")).toLongLong() : -1;
}

OutboxBacklog backlogOf(const QString &db) { return Outbox(db, /*read_only=*/true).backlog(); }

bool drained(const QStringList &dbs)
{
    for (const QString &db : dbs) {
        const OutboxBacklog b = backlogOf(db);
        if (b.pending != 0 || b.pending_events != 0)
            return false;
    }
    return true;
}

// SIGTERM, then the replicator must stop by itself, cleanly.
QString stopSync(QProcess &p)
{
    ::kill(pid_t(p.processId()), SIGTERM);
    // Keep this thread's event loop going meanwhile: the test's proxy may be
    // carrying the replicator's last query.
    const QDeadlineTimer deadline(20000);
    while (p.state() != QProcess::NotRunning && !deadline.hasExpired())
        QTest::qWait(20);
    if (p.state() != QProcess::NotRunning)
        return QStringLiteral("did not stop within 20 s of SIGTERM");
    const QString out = QString::fromUtf8(p.readAllStandardOutput());
    if (p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0 || !out.contains(QLatin1String("stopped:")))
        return QStringLiteral("exit %1: %2 %3").arg(p.exitCode()).arg(out.right(400), QString::fromUtf8(p.readAllStandardError()));
    return {};
}

bool pgThrowaway(const QStringList &args, QString *log)
{
    QProcess p;
    p.start(QStringLiteral(PG_THROWAWAY), args);
    const bool ok = p.waitForFinished(120000) && p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
    *log = QString::fromUtf8(p.readAllStandardError());
    return ok;
}

// "The network": a TCP forwarder to the server that the test can close
// (connection refused), reopen on the same port, and cut mid-stream.
class Proxy : public QObject {
public:
    Proxy(quint16 target) : target_(target) {}
    quint16 reservePort()
    {
        QTcpServer probe;
        probe.listen(QHostAddress::LocalHost, 0);
        port_ = probe.serverPort();
        return port_;  // closed again: connections are refused until open()
    }
    bool open()
    {
        connect(&server_, &QTcpServer::newConnection, this, &Proxy::accept, Qt::UniqueConnection);
        return server_.listen(QHostAddress::LocalHost, port_);
    }
    // Refuse new connections and cut the open ones.
    void close()
    {
        server_.close();
        for (const QPointer<QTcpSocket> &s : sockets_)
            if (s)
                s->abort();
        sockets_.clear();
    }
    int accepted() const { return accepted_; }

private:
    void accept()
    {
        while (QTcpSocket *in = server_.nextPendingConnection()) {
            ++accepted_;
            auto *out = new QTcpSocket(in);
            sockets_ << in << out;
            connect(in, &QTcpSocket::readyRead, out, [in, out] { out->write(in->readAll()); });
            connect(out, &QTcpSocket::readyRead, in, [in, out] { in->write(out->readAll()); });
            connect(out, &QTcpSocket::disconnected, in, [in] { in->disconnectFromHost(); });
            connect(in, &QTcpSocket::disconnected, in, [in, out] {
                out->disconnectFromHost();
                in->deleteLater();
            });
            out->connectToHost(QHostAddress::LocalHost, target_);
        }
    }
    quint16 target_;
    quint16 port_ = 0;
    QTcpServer server_;
    QList<QPointer<QTcpSocket>> sockets_;
    int accepted_ = 0;
};

}  // namespace

class TstCentralReplication : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

private slots:
    void concurrentStations_centralHoldsExactlyTheUnion()
    {
        REQUIRE_PG();
        const CentralConfig c = serverConfig(freshDatabaseName("union"));  // created by the first replicator
        const int stations = 4, runs = 15;
        QStringList dbs;
        std::vector<std::unique_ptr<QProcess>> writers, syncs;
        for (int s = 0; s < stations; ++s) {
            const QString db = dir_.filePath(QStringLiteral("union-st%1.sqlite").arg(s));
            dbs << db;
            writers.push_back(startStation(db, QStringLiteral("line1-st%1").arg(s), 100 * s, runs));
        }
        for (auto &w : writers)
            QVERIFY(w->waitForStarted(10000));
        // The replicators start while the stations write (they create the
        // central database and schema concurrently, too).
        for (int s = 0; s < stations; ++s) {
            QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(dbs[s]), 20000);
            QTRY_VERIFY_WITH_TIMEOUT(sqliteMap(dbs[s], "SELECT key, value FROM replication").contains("origin"), 20000);
            syncs.push_back(startSync(dbs[s], c));
        }
        for (auto &w : writers)
            QVERIFY2(finishedOk(*w, 120000), qPrintable(QString::fromUtf8(w->readAllStandardError())));
        QTRY_VERIFY_WITH_TIMEOUT(drained(dbs), 120000);
        for (auto &s : syncs)
            QCOMPARE(stopSync(*s), QString());
        qint64 total = 0;
        const QStringList problems = centralHoldsExactly(dbs, c, &total);
        QVERIFY2(problems.isEmpty(), qPrintable(problems.join("\n")));
        QCOMPARE(total, qint64(stations * runs));
        PgRaw raw(c);
        QCOMPARE(raw.scalar("SELECT COUNT(DISTINCT origin) FROM runs").toInt(), stations);
    }

    void serverStoppedMidReplication_restarted_nothingLostOrDoubled()
    {
        REQUIRE_PG();
        const QString pgdir = qEnvironmentVariable("IMUALIGN_TEST_PG_DIR");
        if (pgdir.isEmpty())
            QFAIL("IMUALIGN_TEST_PG_DIR is not set: run through scripts/test (it owns the server this test restarts)");
        const CentralConfig c = serverConfig(freshDatabaseName("restart"));
        const QString db = dir_.filePath("restart.sqlite");
        const int runs = 400;
        auto writer = startStation(db, "line1-st7", 0, runs, /*no_sync=*/true);
        QVERIFY2(finishedOk(*writer, 120000), qPrintable(QString::fromUtf8(writer->readAllStandardError())));
        auto sync = startSync(db, c);
        QTRY_VERIFY_WITH_TIMEOUT(centralRuns(c) >= 5, 60000);
        QString log;
        QVERIFY2(pgThrowaway({"stop", pgdir, "immediate"}, &log), qPrintable(log));
        const OutboxBacklog during = backlogOf(db);
        QVERIFY2(during.pending > 0, "the server stopped after replication had finished: nothing was tested");
        // The station keeps working while the server is down.
        auto more = startStation(db, "line1-st7", runs, 5);
        QVERIFY2(finishedOk(*more, 60000), qPrintable(QString::fromUtf8(more->readAllStandardError())));
        QTRY_VERIFY_WITH_TIMEOUT(backlogOf(db).failed_attempts >= 2, 30000);  // retrying, with backoff
        QVERIFY(sync->state() == QProcess::Running);
        const Cli stats = runCli({"db", "stats", "--db", db, "--json"});
        QCOMPARE(stats.code, 0);
        QVERIFY2(stats.out.contains("\"pending_runs\"") && !stats.out.contains("\"pending_runs\": 0,"), qPrintable(stats.out.right(600)));
        QVERIFY2(pgThrowaway({"start", pgdir}, &log), qPrintable(log));
        QTRY_VERIFY_WITH_TIMEOUT(drained({db}), 120000);
        QCOMPARE(stopSync(*sync), QString());
        const QStringList problems = centralHoldsExactly({db}, c);
        QVERIFY2(problems.isEmpty(), qPrintable(problems.join("\n")));
        QCOMPARE(centralRuns(c), qint64(runs + 5));
        qInfo("server stopped with %lld of %d runs unsent", static_cast<long long>(during.pending), runs);
    }

    void replicatorKilledMidSend_nothingLostOrDoubled()
    {
        REQUIRE_PG();
        const CentralConfig c = serverConfig(freshDatabaseName("sigkill"));
        const QString db = dir_.filePath("sigkill.sqlite");
        const int runs = 300;
        auto writer = startStation(db, "line1-st8", 0, runs, true);
        QVERIFY2(finishedOk(*writer, 120000), qPrintable(QString::fromUtf8(writer->readAllStandardError())));
        std::mt19937 rng(808);
        int kills_mid_backlog = 0;
        qint64 seen = 0;
        for (int k = 0; k < 8; ++k) {
            auto sync = startSync(db, c);
            QVERIFY(sync->waitForStarted(10000));
            // Kill at a seeded point after it made progress (1..20 more runs).
            const qint64 target = std::min<qint64>(runs, seen + 1 + qint64(rng() % 20));
            QTRY_VERIFY_WITH_TIMEOUT(centralRuns(c) >= target, 60000);
            ::kill(pid_t(sync->processId()), SIGKILL);
            QVERIFY(sync->waitForFinished(10000));
            QCOMPARE(sync->exitStatus(), QProcess::CrashExit);
            seen = centralRuns(c);
            if (backlogOf(db).pending > 0)
                ++kills_mid_backlog;
        }
        QVERIFY2(kills_mid_backlog >= 6, qPrintable(QStringLiteral("only %1 kills landed with runs left to send").arg(kills_mid_backlog)));
        const Cli once = runCli({"db", "sync", "--db", db, "--once"}, centralEnv(c));
        QVERIFY2(once.code == 0, qPrintable(once.err));
        QVERIFY(drained({db}));
        const QStringList problems = centralHoldsExactly({db}, c);
        QVERIFY2(problems.isEmpty(), qPrintable(problems.join("\n")));
        QCOMPARE(centralRuns(c), qint64(runs));
        qInfo("%d SIGKILLs with a backlog left; final --once: %s", kills_mid_backlog, qPrintable(once.out.trimmed()));
    }

    void connectionRefusedForAWhile_thenDroppedMidSend_nothingLostOrDoubled()
    {
        REQUIRE_PG();
        CentralConfig real = serverConfig(freshDatabaseName("network"));
        { PostgresStore create(real); }
        Proxy proxy(quint16(real.port));
        CentralConfig via = real;
        via.port = proxy.reservePort();
        const QString db = dir_.filePath("network.sqlite");
        auto writer = startStation(db, "line1-st9", 0, 30, true);
        QVERIFY(finishedOk(*writer, 60000));

        // --once against the closed port: exit 3, a clear message, backlog kept.
        const Cli once = runCli({"db", "sync", "--db", db, "--once"}, centralEnv(via));
        QCOMPARE(once.code, 3);
        QVERIFY2(once.err.contains("Connection refused") && once.err.contains("cannot connect"), qPrintable(once.err));
        QVERIFY(!once.err.contains(via.password));
        QCOMPARE(backlogOf(db).pending, 30);

        auto sync = startSync(db, via);
        QTRY_VERIFY_WITH_TIMEOUT(backlogOf(db).failed_attempts >= 3, 30000);
        QVERIFY(backlogOf(db).last_error.contains("Connection refused"));
        QVERIFY(proxy.open());
        QTRY_VERIFY_WITH_TIMEOUT(drained({db}), 60000);

        // More runs; cut the connection while they are being sent.
        auto more = startStation(db, "line1-st9", 30, 300, true);
        QTRY_VERIFY_WITH_TIMEOUT(centralRuns(real) >= 40, 60000);
        proxy.close();
        QTRY_VERIFY_WITH_TIMEOUT(backlogOf(db).failed_attempts >= 2, 30000);
        const qint64 pending_at_cut = backlogOf(db).pending;
        QTRY_VERIFY_WITH_TIMEOUT(more->state() == QProcess::NotRunning, 120000);
        QCOMPARE(more->exitCode(), 0);
        QVERIFY(proxy.open());
        QTRY_VERIFY_WITH_TIMEOUT(drained({db}), 120000);
        QCOMPARE(stopSync(*sync), QString());
        const QStringList problems = centralHoldsExactly({db}, real);
        QVERIFY2(problems.isEmpty(), qPrintable(problems.join("\n")));
        QCOMPARE(centralRuns(real), qint64(330));
        QVERIFY(proxy.accepted() >= 2);
        qInfo("cut with %lld runs unsent; %d connections through the proxy", static_cast<long long>(pending_at_cut), proxy.accepted());
    }

    void cli_credentialsAndConfigFile_andCentralQueries()
    {
        REQUIRE_PG();
        const CentralConfig c = serverConfig(freshDatabaseName("cli"));
        const QString db = dir_.filePath("cli.sqlite");
        auto writer = startStation(db, "line1-st5", 0, 6, true);
        QVERIFY(finishedOk(*writer, 60000));

        CentralConfig wrong = c;
        wrong.password = QStringLiteral("not-the-password");
        Cli r = runCli({"db", "sync", "--db", db, "--once"}, centralEnv(wrong));
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains("wrong user or password"), qPrintable(r.err));
        QVERIFY(!r.err.contains(wrong.password) && !r.out.contains(wrong.password));

        // A config file others can read is refused (exit 2); chmod 600 fixes it.
        const QString file = dir_.filePath("central.json");
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QStringLiteral(R"({"version":1,"host":"%1","port":%2,"database":"%3","user":"%4","password":"%5",
                                   "tls":{"sslmode":"disable"}})")
                    .arg(c.host).arg(c.port).arg(c.database, c.user, c.password).toUtf8());
        f.close();
        ::chmod(QFile::encodeName(file).constData(), 0644);
        QProcessEnvironment clean = QProcessEnvironment::systemEnvironment();
        for (const QString &k : clean.keys())
            if (k.startsWith("IMUALIGN_CENTRAL_"))
                clean.remove(k);
        r = runCli({"db", "sync", "--db", db, "--once", "--central-config", file}, clean);
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("chmod 600") && r.out.isEmpty(), qPrintable(r.err));
        QVERIFY(!r.err.contains(c.password));
        ::chmod(QFile::encodeName(file).constData(), 0600);
        r = runCli({"db", "sync", "--db", db, "--once", "--central-config", file, "--json"}, clean);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains("\"runs_sent\": 6"), qPrintable(r.out));
        QVERIFY(!r.out.contains(c.password) && !r.err.contains(c.password));

        r = runCli({"db", "stats", "--central", "--central-config", file}, clean);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains("line1-st5") && r.out.contains("24 tested"), qPrintable(r.out));
        r = runCli({"db", "history", "--central", "--central-config", file, "SN1-0"}, clean);
        QVERIFY2(r.code == 0 && r.out.contains("line1-st5"), qPrintable(r.out + r.err));
        r = runCli({"db", "history", "--central", "--central-config", file, "NO-SUCH-SERIAL"}, clean);
        QCOMPARE(r.code, 1);
        r = runCli({"db", "stats", "--central", "--db", db, "--central-config", file}, clean);
        QCOMPARE(r.code, 2);
        r = runCli({"db", "stats", "--db", db, "--json"});
        QVERIFY2(r.code == 0 && r.out.contains("\"pending_runs\": 0") && r.out.contains("\"sent_runs\": 6"), qPrintable(r.out.right(500)));
    }

    // Schema 3: the station's users and their password hashes stay on the
    // station; the audit events (station-level) reach the central database.
    void stationUsers_stayOnTheStation_auditEventsReplicate()
    {
        REQUIRE_PG();
        const CentralConfig c = serverConfig(freshDatabaseName("users"));
        const QString db = dir_.filePath("users.sqlite");
        auto writer = startStation(db, "line1-st6", 0, 2, true);
        QVERIFY(finishedOk(*writer, 60000));
        {
            StationAudit audit(db);
            audit.addUser(QStringLiteral("alice"), kRoleEngineer, QStringLiteral("station-only secret"), QStringLiteral("root"));
            QVERIFY(audit.signIn(QStringLiteral("alice"), QStringLiteral("station-only secret")).ok);
            audit.log(audit::kStationSettings, QStringLiteral("alice"), QStringLiteral("station file x.json: table.tcp.port: 1502 -> 1503"));
        }
        const Cli r = runCli({"db", "sync", "--db", db, "--once"}, centralEnv(c));
        QVERIFY2(r.code == 0, qPrintable(r.err));
        PgRaw raw(c);
        QVERIFY2(raw.ok(), qPrintable(raw.error()));
        QCOMPARE(raw.scalar("SELECT COUNT(*) FROM runs").toInt(), 2);
        QCOMPARE(raw.scalar("SELECT COUNT(*) FROM information_schema.tables WHERE table_name = 'users'").toInt(), 0);
        QCOMPARE(raw.scalar("SELECT COUNT(*) FROM events WHERE run_id IS NULL AND kind = 'user-add' AND actor = 'root'").toInt(), 1);
        QCOMPARE(raw.scalar("SELECT COUNT(*) FROM events WHERE kind = 'sign-in' AND actor = 'alice'").toInt(), 1);
        QCOMPARE(raw.scalar("SELECT message FROM events WHERE kind = 'station-settings'").toString(),
                 QStringLiteral("station file x.json: table.tcp.port: 1502 -> 1503"));
        QCOMPARE(raw.scalar("SELECT COUNT(*) FROM events WHERE message LIKE '%station-only secret%'").toInt(), 0);
        QVERIFY(drained({db}));
    }
};

QTEST_GUILESS_MAIN(TstCentralReplication)
#include "tst_central_replication.moc"
