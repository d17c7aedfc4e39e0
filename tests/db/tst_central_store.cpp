// The central store against a real PostgreSQL 15 server (started by
// scripts/test): configuration, creation and migration, credentials, one
// transaction per run (idempotent, all or nothing), immutability, and the
// shared queries giving the station's answers.
#include "central_test_support.h"
#include "db_test_support.h"
#include "thermal_test_support.h"

#include "imualign/db/central_config.h"
#include "imualign/db/outbox.h"
#include "imualign/db/postgres_store.h"
#include "imualign/db/replicator.h"
#include "imualign/db/sqlite_store.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

#include <sys/stat.h>

using namespace imualign::db;
using namespace imualign::db::test;

namespace {

// n generated runs into a station store (run engine not there yet).
void writeRuns(const QString &path, const QString &station, int first, int n)
{
    SqliteStore store({path});
    for (int i = first; i < first + n; ++i) {
        RunHeader h = headerFor(i, station);
        h.fixture_id = station + QStringLiteral("-fx");
        const QString uuid = store.beginRun(h);
        for (int slot = 0; slot < kUnitsPerRun; ++slot)
            for (int seq = 0; seq < kStepsPerUnit; ++seq)
                store.addStep(uuid, stepFor(i, slot, seq));
        store.finishRun(uuid, outcomeFor(i));
    }
}

QString writeConfig(const QString &path, const QByteArray &json, int mode)
{
    QFile f(path);
    f.open(QIODevice::WriteOnly | QIODevice::Truncate);
    f.write(json);
    f.close();
    ::chmod(QFile::encodeName(path).constData(), mode);
    return path;
}

}  // namespace

class TstCentralStore : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

private slots:
    // ---- configuration (no server needed) ----
    void configFile_readableByOthers_refusedNamingChmod_data()
    {
        QTest::addColumn<int>("mode");
        QTest::newRow("0644") << 0644;
        QTest::newRow("0640") << 0640;
        QTest::newRow("0604") << 0604;
        QTest::newRow("0660") << 0660;
    }
    void configFile_readableByOthers_refusedNamingChmod()
    {
        QFETCH(int, mode);
        const QString path = writeConfig(dir_.filePath("open.json"), R"({"host":"h","user":"u","password":"s3cret-pw"})", mode);
        const std::map<QString, QString> no_env;
        try {
            loadCentralConfig(path, &no_env);
            QFAIL("a group/world-accessible file was accepted");
        } catch (const ConfigError &e) {
            const QString m = QString::fromUtf8(e.what());
            QVERIFY2(m.contains("accessible by group or others") && m.contains("chmod 600"), qPrintable(m));
            QVERIFY(!m.contains("s3cret-pw"));
        }
    }

    void configFile_ownerOnly_readWithTlsAndEnvOverride()
    {
        const QString path = writeConfig(dir_.filePath("ok.json"),
                                         R"({"version":1,"host":"central.line1","port":6543,"database":"line1",
                                             "user":"station","password":"s3cret-pw","connect_timeout_s":7,
                                             "tls":{"sslmode":"verify-full","sslrootcert":"/etc/imualign/ca.pem"}})",
                                         0600);
        const std::map<QString, QString> env = {{"IMUALIGN_CENTRAL_PORT", "7654"}, {"IMUALIGN_CENTRAL_USER", "st03"}};
        const CentralConfig c = loadCentralConfig(path, &env);
        QCOMPARE(c.host, QStringLiteral("central.line1"));
        QCOMPARE(c.port, 7654);
        QCOMPARE(c.user, QStringLiteral("st03"));
        QCOMPARE(c.database, QStringLiteral("line1"));
        QCOMPARE(c.password, QStringLiteral("s3cret-pw"));
        QCOMPARE(c.describe(), QStringLiteral("st03@central.line1:7654/line1 (sslmode=verify-full)"));
        const QString options = c.connectOptions();
        QVERIFY2(options.contains("sslmode=verify-full") && options.contains("sslrootcert=/etc/imualign/ca.pem") &&
                     options.contains("connect_timeout=7"),
                 qPrintable(options));
        QVERIFY(!options.contains("s3cret-pw"));
    }

    void configErrors_nameTheKey_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("message");
        QTest::newRow("unknown key") << QByteArray(R"({"host":"h","user":"u","pasword":"x"})") << "unknown key 'pasword'";
        QTest::newRow("no host") << QByteArray(R"({"user":"u"})") << "no host";
        QTest::newRow("no user") << QByteArray(R"({"host":"h"})") << "no user";
        QTest::newRow("bad port") << QByteArray(R"({"host":"h","user":"u","port":70000})") << "port 70000 out of range";
        QTest::newRow("bad sslmode") << QByteArray(R"({"host":"h","user":"u","tls":{"sslmode":"maybe"}})") << "sslmode 'maybe'";
        QTest::newRow("unknown tls") << QByteArray(R"({"host":"h","user":"u","tls":{"sslfoo":"1"}})") << "unknown tls option 'sslfoo'";
        QTest::newRow("injection") << QByteArray(R"({"host":"h","user":"u","tls":{"sslmode":"require;host=evil"}})") << "must not contain";
        QTest::newRow("not json") << QByteArray("host=h") << "not valid JSON";
    }
    void configErrors_nameTheKey()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, message);
        const QString path = writeConfig(dir_.filePath("bad.json"), json, 0600);
        const std::map<QString, QString> no_env;
        try {
            loadCentralConfig(path, &no_env);
            QFAIL("accepted");
        } catch (const ConfigError &e) {
            QVERIFY2(QString::fromUtf8(e.what()).contains(message), e.what());
        }
    }

    void environmentOnly_isEnough()
    {
        const std::map<QString, QString> env = {{"IMUALIGN_CENTRAL_HOST", "127.0.0.1"},
                                                {"IMUALIGN_CENTRAL_USER", "u"},
                                                {"IMUALIGN_CENTRAL_SSLMODE", "require"}};
        const CentralConfig c = loadCentralConfig({}, &env);
        QCOMPARE(c.port, 5432);
        QCOMPARE(c.tls.at("sslmode"), QStringLiteral("require"));
    }

    void backoff_doublesUpToTheBound_data()
    {
        QTest::addColumn<int>("failures");
        QTest::addColumn<int>("expected_ms");
        QTest::newRow("none") << 0 << 0;
        QTest::newRow("first") << 1 << 500;
        QTest::newRow("second") << 2 << 1000;
        QTest::newRow("sixth") << 6 << 16000;
        QTest::newRow("seventh: capped") << 7 << 30000;
        QTest::newRow("many") << 1000 << 30000;
    }
    void backoff_doublesUpToTheBound()
    {
        QFETCH(int, failures);
        QFETCH(int, expected_ms);
        QCOMPARE(Replicator::backoffMs(failures, 500, 30000), expected_ms);
    }

    // ---- against the server ----
    void freshServer_databaseAndSchemaCreated_secondOpenNoop()
    {
        REQUIRE_PG();
        const CentralConfig c = serverConfig(freshDatabaseName("create"));
        {
            PostgresStore store(c);
            QCOMPARE(store.schemaVersion(), kCentralSchemaVersion);
            QCOMPARE(store.runCount(), 0);
            QVERIFY(store.check().ok());
        }
        PostgresStore again(c);
        QCOMPARE(again.schemaVersion(), kCentralSchemaVersion);
        PgRaw raw(c);
        QCOMPARE(raw.scalar("SELECT COUNT(*) FROM schema_version").toInt(), kCentralSchemaVersion);
        PostgresStore reader(c, true);
        QCOMPARE(reader.schemaVersion(), kCentralSchemaVersion);
    }

    void readOnly_missingDatabase_notCreated()
    {
        REQUIRE_PG();
        CentralConfig c = serverConfig(freshDatabaseName("absent"));
        QVERIFY_THROWS_EXCEPTION(StoreError, PostgresStore(c, true));
        c.create_database = false;
        try {
            PostgresStore s(c);
            QFAIL("created although create_database is false");
        } catch (const StoreError &e) {
            QVERIFY2(QString::fromUtf8(e.what()).contains("does not exist"), e.what());
        }
    }

    void wrongPassword_clearErrorWithoutThePassword()
    {
        REQUIRE_PG();
        CentralConfig c = serverConfig(freshDatabaseName("auth"));
        c.password = QStringLiteral("definitely-wrong-pw");
        try {
            PostgresStore s(c);
            QFAIL("connected with a wrong password");
        } catch (const StoreError &e) {
            const QString m = QString::fromUtf8(e.what());
            QVERIFY2(m.contains("password authentication failed") && m.contains("wrong user or password") &&
                         m.contains(c.describe()),
                     qPrintable(m));
            QVERIFY(!m.contains(c.password));
        }
        c = serverConfig(freshDatabaseName("auth"));
        c.user = QStringLiteral("nobody_here");
        QVERIFY_THROWS_EXCEPTION(StoreError, PostgresStore{c});
    }

    void closedPort_connectionRefused()
    {
        CentralConfig c = serverConfig("x");
        c.host = QStringLiteral("127.0.0.1");
        c.user = QStringLiteral("u");
        c.port = 1;  // nothing listens on port 1 here
        try {
            PostgresStore s(c);
            QFAIL("connected to port 1");
        } catch (const StoreError &e) {
            QVERIFY2(QString::fromUtf8(e.what()).contains("Connection refused"), e.what());
        }
    }

    void drain_sendsEveryRunOnce_queriesAnswerAsTheStation()
    {
        REQUIRE_PG();
        const CentralConfig c = serverConfig(freshDatabaseName("drain"));
        const QString path = dir_.filePath("drain.sqlite");
        writeRuns(path, "st-01", 0, 12);
        ReplicatorOptions o;
        o.sqlite_path = path;
        o.central = c;
        Replicator rep(o);
        QCOMPARE(rep.outbox().backlog().pending, 12);
        QVERIFY(rep.outbox().backlog().oldest_pending_utc.isValid());
        const SyncReport r = rep.drain();
        QVERIFY2(!r.failed, qPrintable(r.error));
        QCOMPARE(r.runs_sent, 12);
        QCOMPARE(r.backlog.pending, 0);
        QCOMPARE(r.backlog.pending_events, 0);
        QCOMPARE(r.backlog.sent, 12);
        const SyncReport again = rep.drain();
        QCOMPARE(again.runs_sent + again.runs_already_present + again.events_sent, 0);
        QVERIFY2(centralHoldsExactly({path}, c).isEmpty(), qPrintable(centralHoldsExactly({path}, c).join("\n")));

        SqliteOptions ro;
        ro.path = path;
        ro.read_only = true;
        SqliteStore local(ro);
        PostgresStore central(c, true);
        for (int i = 0; i < 7; ++i) {
            const QString serial = serialFor(i, 1);
            const auto a = local.unitHistory(serial), b = central.unitHistory(serial);
            QCOMPARE(b.size(), a.size());
            for (size_t k = 0; k < a.size(); ++k) {
                QCOMPARE(b[k].run_uuid, a[k].run_uuid);
                QCOMPARE(b[k].started_utc, a[k].started_utc);
                QVERIFY(b[k].verdict == a[k].verdict);
            }
            const auto la = local.latestPassingAlignment(serial), lb = central.latestPassingAlignment(serial);
            QCOMPARE(bool(lb), bool(la));
            if (la) {
                QCOMPARE(lb->run_uuid, la->run_uuid);
                QCOMPARE(lb->chain_hash, la->chain_hash);
                QVERIFY(lb->M_inv == la->M_inv);  // bit for bit
            }
        }
        const StatsReport sa = local.stats({}), sb = central.stats({});
        auto same = [](const std::vector<YieldRow> &x, const std::vector<YieldRow> &y) {
            if (x.size() != y.size())
                return false;
            for (size_t i = 0; i < x.size(); ++i)
                if (x[i].group != y[i].group || x[i].units_tested != y[i].units_tested || x[i].units_passed != y[i].units_passed)
                    return false;
            return true;
        };
        QVERIFY(!sa.yield_by_day.empty());
        QVERIFY(same(sa.yield_by_day, sb.yield_by_day));
        QVERIFY(same(sa.yield_by_station, sb.yield_by_station));
        QVERIFY(same(sa.yield_by_slot, sb.yield_by_slot));
        QCOMPARE(sb.serials_tested, sa.serials_tested);
        QCOMPARE(sb.serials_retested, sa.serials_retested);
        QCOMPARE(sb.distributions.size(), sa.distributions.size());
        for (size_t i = 0; i < sa.distributions.size(); ++i) {
            QCOMPARE(sb.distributions[i].count, sa.distributions[i].count);
            QVERIFY(std::abs(sb.distributions[i].mean - sa.distributions[i].mean) <= 1e-12 * (1 + std::abs(sa.distributions[i].mean)));
            QCOMPARE(sb.distributions[i].max, sa.distributions[i].max);
        }
    }

    // Each unit's limit checks (schema 4 / central 2) travel with their run:
    // the central rows hash to the station's chain hash, and the central
    // store reads the same checks back.
    void limitChecks_replicatedWithTheirRun_sameHashSameChecks()
    {
        REQUIRE_PG();
        const CentralConfig c = serverConfig(freshDatabaseName("checks"));
        const QString path = dir_.filePath("checks.sqlite");
        {
            SqliteStore store({path});
            RunHeader h = headerFor(3, "st-09");
            h.fixture_id = QStringLiteral("st-09-fx");
            const QString uuid = store.beginRun(h);
            RunOutcome o = outcomeFor(3);
            for (UnitResult &u : o.units)
                u.checks = checksFor(u);
            store.finishRun(uuid, o);
        }
        ReplicatorOptions ro;
        ro.sqlite_path = path;
        ro.central = c;
        Replicator rep(ro);
        const SyncReport r = rep.drain();
        QVERIFY2(!r.failed, qPrintable(r.error));
        QCOMPARE(r.runs_sent, 1);
        PostgresStore central(c, true);
        QCOMPARE(central.schemaVersion(), kCentralSchemaVersion);
        const CheckReport cc = central.check();  // recomputes each run's hash from its central rows
        QVERIFY2(cc.ok(), qPrintable(cc.problems.join("\n")));
        SqliteOptions so;
        so.path = path;
        so.read_only = true;
        SqliteStore local(so);
        int compared = 0;
        for (int slot = 0; slot < kUnitsPerRun; ++slot) {
            const auto la = local.latestPassingAlignment(serialFor(3, slot)), lb = central.latestPassingAlignment(serialFor(3, slot));
            QCOMPARE(bool(lb), bool(la));
            if (!la)
                continue;
            QCOMPARE(int(la->checks.size()), 4);
            QCOMPARE(lb->checks.size(), la->checks.size());
            for (std::size_t k = 0; k < la->checks.size(); ++k) {
                QCOMPARE(lb->checks[k].id, la->checks[k].id);
                QVERIFY(lb->checks[k].value == la->checks[k].value || (std::isnan(lb->checks[k].value) && std::isnan(la->checks[k].value)));
                QCOMPARE(lb->checks[k].u, la->checks[k].u);
                QCOMPARE(lb->checks[k].limit, la->checks[k].limit);
                QCOMPARE(lb->checks[k].unit, la->checks[k].unit);
                QCOMPARE(lb->checks[k].passed, la->checks[k].passed);
            }
            ++compared;
        }
        QVERIFY(compared >= 1);
    }

    // A thermal run's records (schema 5 / central 3) travel with their run:
    // the central rows (windows with their set points, set points, estimates,
    // models, coefficients, and the run's chamber totals of schema 6 / central
    // 4) hash to the station's chain hash, and the central store reads the same
    // model, totals and coefficient statistics back.
    void thermalRecords_replicatedWithTheirRun_sameHashSameModel()
    {
        REQUIRE_PG();
        const CentralConfig c = serverConfig(freshDatabaseName("thermal"));
        const QString path = dir_.filePath("thermal.sqlite");
        {
            SqliteStore store({path});
            RunHeader h = headerFor(4, "st-10");
            h.fixture_id = QStringLiteral("st-10-fx");
            const QString uuid = store.beginRun(h);
            for (int slot = 0; slot < kUnitsPerRun; ++slot)
                for (int seq = 0; seq < kStepsPerUnit; ++seq) {
                    StepRecord st = stepFor(4, slot, seq);
                    st.thermal_step = seq % int(kThermalSetPoints.size());
                    store.addStep(uuid, st);
                }
            RunOutcome o = thermalOutcome(outcomeFor(4), 77, /*no_model_slot=*/1);
            o.chamber = ChamberTotals{7301.0625, 6900.25, false};  // schema 6 / central 4: columns of the run, in its hash
            store.finishRun(uuid, o);
        }
        ReplicatorOptions ro;
        ro.sqlite_path = path;
        ro.central = c;
        Replicator rep(ro);
        const SyncReport r = rep.drain();
        QVERIFY2(!r.failed, qPrintable(r.error));
        QCOMPARE(r.runs_sent, 1);
        PostgresStore central(c, true);
        const CheckReport cc = central.check();
        QVERIFY2(cc.ok(), qPrintable(cc.problems.join("\n")));
        SqliteOptions so;
        so.path = path;
        so.read_only = true;
        SqliteStore local(so);
        int compared = 0;
        for (int slot = 0; slot < kUnitsPerRun; ++slot) {
            const auto la = local.latestPassingAlignment(serialFor(4, slot)), lb = central.latestPassingAlignment(serialFor(4, slot));
            QCOMPARE(bool(lb), bool(la));
            if (!la)
                continue;
            QVERIFY(la->thermal && lb->thermal);
            QVERIFY(la->chamber && lb->chamber);
            QCOMPARE(lb->chamber->chamber_time_s, 7301.0625);
            QCOMPARE(lb->chamber->soak_time_s, 6900.25);
            QCOMPARE(lb->chamber->chamber_safe, false);
            const auto hb = central.unitHistory(serialFor(4, slot));
            QVERIFY(hb.size() == 1 && hb[0].chamber && hb[0].chamber->soak_time_s == 6900.25);
            QCOMPARE(bool(lb->thermal->model), slot != 1);
            QCOMPARE(lb->thermal->points.size(), la->thermal->points.size());
            QCOMPARE(lb->thermal->points[0].has_estimate, la->thermal->points[0].has_estimate);
            QCOMPARE(lb->thermal->points[2].point.M(0, 1), la->thermal->points[2].point.M(0, 1));
            if (la->thermal->model) {
                for (int q = 0; q < imualign::kThermalQuantities; ++q) {
                    QVERIFY(lb->thermal->model->fits[std::size_t(q)].coef == la->thermal->model->fits[std::size_t(q)].coef);
                    QVERIFY(lb->thermal->model->fits[std::size_t(q)].cov == la->thermal->model->fits[std::size_t(q)].cov);
                }
                QVERIFY(lb->thermal->held_out->difference == la->thermal->held_out->difference);
            }
            ++compared;
        }
        QVERIFY(compared >= 2);
        const auto ta = local.thermalDistributions({}), tb = central.thermalDistributions({});
        QCOMPARE(tb.size(), ta.size());
        for (std::size_t i = 0; i < ta.size(); ++i) {
            QCOMPARE(tb[i].quantity, ta[i].quantity);
            QCOMPARE(tb[i].count, ta[i].count);
            QVERIFY(ta[i].count > 0);
            QCOMPARE(tb[i].min, ta[i].min);
            QCOMPARE(tb[i].max, ta[i].max);
        }
    }

    // The crash window between the central commit and the local "sent" mark:
    // the next drain finds the run there and only marks it.
    void committedButNotMarked_resendIsANoop()
    {
        REQUIRE_PG();
        const CentralConfig c = serverConfig(freshDatabaseName("resend"));
        const QString path = dir_.filePath("resend.sqlite");
        writeRuns(path, "st-02", 0, 3);
        {
            Outbox outbox(path);
            PostgresStore central(c);
            const auto payload = outbox.nextPending();
            QVERIFY(payload);
            QVERIFY(central.replicateRun(*payload) == PostgresStore::Replicated::Inserted);
            QVERIFY(central.replicateRun(*payload) == PostgresStore::Replicated::AlreadyPresent);
            QCOMPARE(central.runCount(), 1);
        }
        ReplicatorOptions o;
        o.sqlite_path = path;
        o.central = c;
        Replicator rep(o);
        const SyncReport r = rep.drain();
        QVERIFY2(!r.failed, qPrintable(r.error));
        QCOMPARE(r.runs_already_present, 1);
        QCOMPARE(r.runs_sent, 2);
        QVERIFY2(centralHoldsExactly({path}, c).isEmpty(), qPrintable(centralHoldsExactly({path}, c).join("\n")));
    }

    // A send that fails half-way leaves nothing of the run on the server.
    void failureMidRun_rollsBackWholeRun()
    {
        REQUIRE_PG();
        const CentralConfig c = serverConfig(freshDatabaseName("partial"));
        const QString path = dir_.filePath("partial.sqlite");
        writeRuns(path, "st-03", 0, 1);
        Outbox outbox(path);
        PostgresStore central(c);
        auto payload = outbox.nextPending();
        QVERIFY(payload && payload->results.size() == size_t(kUnitsPerRun));
        payload->results.back().setValue(QStringLiteral("slot"), 9);  // no such unit in the run: FK violation
        QVERIFY_THROWS_EXCEPTION(StoreError, central.replicateRun(*payload));
        PgRaw raw(c);
        for (const char *table : {"runs", "run_units", "steps", "results", "raw_data", "events", "yield_daily"})
            QVERIFY2(raw.scalar(QStringLiteral("SELECT COUNT(*) FROM %1").arg(table)).toInt() == 0, table);
        // The same connection goes on working after the rollback.
        const auto good = outbox.nextPending();
        QVERIFY(central.replicateRun(*good) == PostgresStore::Replicated::Inserted);
        QCOMPARE(central.runCount(), 1);
    }

    void sameUuidDifferentContent_conflictNotOverwritten()
    {
        REQUIRE_PG();
        const CentralConfig c = serverConfig(freshDatabaseName("conflict"));
        const QString path = dir_.filePath("conflict.sqlite");
        writeRuns(path, "st-04", 0, 1);
        Outbox outbox(path);
        PostgresStore central(c);
        auto payload = outbox.nextPending();
        QVERIFY(central.replicateRun(*payload) == PostgresStore::Replicated::Inserted);
        payload->run.setValue(QStringLiteral("chain_hash"), QString(64, QLatin1Char('f')));
        QVERIFY_THROWS_EXCEPTION(ReplicationConflict, central.replicateRun(*payload));
        QVERIFY(central.check().ok());
    }

    void centralRows_immutable_andWritesThroughTheStoreRefused()
    {
        REQUIRE_PG();
        const CentralConfig c = serverConfig(freshDatabaseName("immutable"));
        const QString path = dir_.filePath("immutable.sqlite");
        writeRuns(path, "st-05", 0, 2);
        ReplicatorOptions o;
        o.sqlite_path = path;
        o.central = c;
        QVERIFY(!Replicator(o).drain().failed);
        PgRaw raw(c);
        QString error;
        QVERIFY(!raw.exec("UPDATE runs SET operator = 'x'", &error));
        QVERIFY2(error.contains("immutable"), qPrintable(error));
        QVERIFY(!raw.exec("DELETE FROM steps", &error));
        QVERIFY(!raw.exec("UPDATE results SET m11 = 2", &error));
        QVERIFY(!raw.exec("DELETE FROM events", &error));
        QVERIFY(!raw.exec("INSERT INTO raw_data (run_id, slot, path, sha256, bytes) SELECT id, 0, '/x', 'ab', 1 FROM runs LIMIT 1", &error));
        QVERIFY2(error.contains("cannot grow"), qPrintable(error));
        PostgresStore central(c);
        QVERIFY_THROWS_EXCEPTION(StoreError, central.beginRun(headerFor(1)));
        QVERIFY_THROWS_EXCEPTION(StoreError, central.finishRun("x", outcomeFor(1)));
        // check() notices a dropped guard and an edited copy.
        QVERIFY(central.check().ok());
        QVERIFY(raw.exec("ALTER TABLE results DISABLE TRIGGER results_no_update"));
        QVERIFY(raw.exec("UPDATE results SET m11 = 2 WHERE slot = 0"));
        const CheckReport bad = central.check();
        QVERIFY(!bad.ok());
        QCOMPARE(bad.chain_breaks, 2);  // both runs' slot 0 edited
        QVERIFY2(bad.problems.join(" ").contains("results_no_update"), qPrintable(bad.problems.join("\n")));
    }

    // A station database from before the outbox (schema 1) with finished
    // runs: the migration queues its whole history.
    void schemaOneStation_migrated_historyQueued()
    {
        const QString path = dir_.filePath("v1.sqlite");
        writeRuns(path, "st-07", 0, 3);
        {
            RawConnection raw(path);
            for (const char *sql : {"DROP TRIGGER runs_enqueue_finished", "DROP TRIGGER outbox_no_delete",
                                    "DROP TRIGGER outbox_sent_final", "DROP TABLE outbox", "DROP TABLE replication",
                                    "DROP TABLE users",  // schema 3
                                    "DROP TABLE unit_checks",  // schema 4
                                    "DROP TABLE thermal_fits", "DROP TABLE thermal_points", "DROP TABLE thermal_models",
                                    "DROP TABLE thermal_steps", "ALTER TABLE steps DROP COLUMN thermal_step",  // schema 5
                                    "ALTER TABLE runs DROP COLUMN chamber_time_s", "ALTER TABLE runs DROP COLUMN soak_time_s",
                                    "ALTER TABLE runs DROP COLUMN chamber_safe",  // schema 6
                                    "PRAGMA user_version = 1"}) {
                QString error;
                QVERIFY2(raw.exec(sql, &error), qPrintable(error));
            }
        }
        {
            SqliteStore store({path});
            QCOMPARE(store.schemaVersion(), kSchemaVersion);
            QVERIFY(store.check().ok());
        }
        Outbox outbox(path);
        QCOMPARE(outbox.backlog().pending, 3);
        QCOMPARE(outbox.origin().size(), 32);
        QCOMPARE(outbox.nextPending()->run.value("chain_seq").toLongLong(), 1);
    }

    // Station side: the outbox is filled by the finishing transaction itself,
    // crash-recovered runs included, and db check insists on it.
    void outbox_queuedByTheFinishTransaction_checkedByDbCheck()
    {
        const QString path = dir_.filePath("queue.sqlite");
        QString running;
        {
            SqliteStore store({path});
            writeRuns(path, "st-06", 0, 2);
            running = store.beginRun(headerFor(5, "st-06"));
        }
        Outbox outbox(path);
        QCOMPARE(outbox.backlog().pending, 2);  // the running run is not finished
        {
            RawConnection raw(path);
            QVERIFY(!raw.exec("DELETE FROM outbox"));
            QVERIFY(raw.exec("DROP TRIGGER runs_enqueue_finished"));
        }
        SqliteStore store({path});
        const CheckReport c = store.check();
        QVERIFY(!c.ok());
        QVERIFY2(c.problems.join(" ").contains("runs_enqueue_finished"), qPrintable(c.problems.join("\n")));
    }
};

QTEST_GUILESS_MAIN(TstCentralStore)
#include "tst_central_store.moc"
