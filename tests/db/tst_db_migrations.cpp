// Forward migrations: a database created at every schema version this
// repository ever shipped opens in the current build, is migrated to the
// current version, and keeps its data and its hash chain.
#include "db_test_support.h"
#include "thermal_test_support.h"

#include "imualign/db/exports.h"
#include "imualign/db/sqlite_store.h"

#include <QJsonDocument>
#include <QJsonObject>

#include <QFile>
#include <QTemporaryDir>

#include <cmath>
#include <QTest>

using namespace imualign::db;
using namespace imualign::db::test;

class TstDbMigrations : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;

private slots:
    void everyMigrationShipped()
    {
        for (int v = 1; v <= kSchemaVersion; ++v)
            QVERIFY2(!migrationSql(v).isEmpty(), qPrintable(QStringLiteral("migration %1 missing").arg(v)));
        QVERIFY(migrationSql(kSchemaVersion + 1).isEmpty());
    }

    void emptyFile_migratedToCurrent()
    {
        const QString path = dir_.filePath("empty.sqlite");
        SqliteStore store({path});
        QCOMPARE(store.schemaVersion(), kSchemaVersion);
        QVERIFY(store.check().ok());
    }

    // A file as the build of version `from` left it (its migrations only, plus
    // a run where that version is the current one) opens and migrates.
    void fromEveryVersion_toCurrent_data()
    {
        QTest::addColumn<int>("from");
        for (int v = 1; v <= kSchemaVersion; ++v)
            QTest::addRow("from v%d", v) << v;
    }
    void fromEveryVersion_toCurrent()
    {
        QFETCH(int, from);
        const QString path = dir_.filePath(QStringLiteral("v%1.sqlite").arg(from));
        {
            RawConnection raw(path);
            for (int v = 1; v <= from; ++v) {
                for (const QString &statement : migrationStatements(v)) {
                    QString error;
                    QVERIFY2(raw.exec(statement, &error), qPrintable(error + "\n" + statement));
                }
                QVERIFY(raw.exec(QStringLiteral("PRAGMA user_version = %1").arg(v)));
            }
        }
        QString uuid;
        if (from == kSchemaVersion) {
            SqliteStore store({path});
            uuid = store.beginRun(headerFor(5));
            store.finishRun(uuid, outcomeFor(5));
        }
        SqliteStore store({path});
        QCOMPARE(store.schemaVersion(), kSchemaVersion);
        QVERIFY(store.check().ok());
        if (!uuid.isEmpty())
            QCOMPARE(store.unitHistory(serialFor(5, 0)).front().run_uuid, uuid);
    }

    // A file the build of schema 3 wrote (tests/db/data/schema3_run.sqlite:
    // `imualign run --simulate --profile short` of that build, two units): after
    // the migration to 4 its run hashes to the chain hash it was sealed with
    // (a run without limit checks hashes as before) and reads the same; a new
    // run stores its checks, which are then part of its hash and immutable.
    void schema3File_oldRunHashesTheSame_newRunStoresItsChecks()
    {
        const QString path = dir_.filePath("schema3.sqlite");
        QVERIFY(QFile::copy(QStringLiteral(IMUALIGN_DB_TEST_DATA "/schema3_run.sqlite"), path));
        QVERIFY(QFile::setPermissions(path, QFile::ReadOwner | QFile::WriteOwner));
        const QString old_uuid = QStringLiteral("8bbd695a-eb4d-4e1f-8d7c-02f53ffbea79");
        {
            RawConnection raw(path);
            QCOMPARE(raw.scalar(QStringLiteral("PRAGMA user_version")).toInt(), 3);
        }
        SqliteStore store({path});
        QCOMPARE(store.schemaVersion(), kSchemaVersion);
        const CheckReport c = store.check();
        QVERIFY2(c.ok(), qPrintable(c.problems.join("\n")));
        const auto old_run = store.runDetails(old_uuid);
        QVERIFY(old_run);
        QCOMPARE(old_run->chain_hash, QStringLiteral("f78008860a9c1c6c6753d9353d217afaa9ad1e9a9fa3adb122027ac2d02c0830"));
        QCOMPARE(int(old_run->units.size()), 2);
        for (const UnitResult &u : old_run->units) {
            QVERIFY(u.verdict == Verdict::Pass);
            QVERIFY(u.checks.empty());
        }

        const QString uuid = store.beginRun(headerFor(5));
        RunOutcome o = outcomeFor(5);
        for (UnitResult &u : o.units)
            u.checks = checksFor(u);
        store.finishRun(uuid, o);
        QVERIFY(store.check().ok());
        const auto d = store.runDetails(uuid);
        QVERIFY(d);
        for (std::size_t k = 0; k < o.units.size(); ++k) {
            const std::vector<LimitCheckRecord> &want = o.units[k].checks, &got = d->units[k].checks;
            QCOMPARE(got.size(), want.size());
            for (std::size_t i = 0; i < want.size(); ++i) {
                QCOMPARE(got[i].id, want[i].id);
                QVERIFY(got[i].value == want[i].value || (std::isnan(got[i].value) && std::isnan(want[i].value)));
                QCOMPARE(got[i].u, want[i].u);
                QCOMPARE(got[i].limit, want[i].limit);
                QCOMPARE(got[i].unit, want[i].unit);
                QCOMPARE(got[i].passed, want[i].passed);
            }
        }
        // Immutable, and in the hash: a check edited behind the store's back breaks the chain.
        RawConnection raw(path);
        QVERIFY(!raw.exec(QStringLiteral("UPDATE unit_checks SET value = 0.5")));
        QVERIFY(!raw.exec(QStringLiteral("DELETE FROM unit_checks")));
        QVERIFY(raw.exec(QStringLiteral("DROP TRIGGER unit_checks_no_update")));
        QVERIFY(raw.exec(QStringLiteral("UPDATE unit_checks SET limit_value = 0.02 WHERE check_id = 'residual_misalignment_deg' AND slot = 0")));
        const CheckReport bad = store.check();
        QVERIFY(!bad.ok());
        QCOMPARE(bad.chain_breaks, qint64(1));
    }

    // Migration 5 (the thermal records) on a file of schema 3: the old run's
    // windows get a NULL thermal_step and no thermal rows, so it hashes to its
    // sealed chain hash; the four thermal tables and their twelve guards are there.
    void schema3File_migratedTo5_thermalTablesAndOldRunUnchanged()
    {
        const QString path = dir_.filePath("schema3to5.sqlite");
        QVERIFY(QFile::copy(QStringLiteral(IMUALIGN_DB_TEST_DATA "/schema3_run.sqlite"), path));
        QVERIFY(QFile::setPermissions(path, QFile::ReadOwner | QFile::WriteOwner));
        {
            SqliteStore store({path});
            QCOMPARE(store.schemaVersion(), kSchemaVersion);
            const CheckReport c = store.check();
            QVERIFY2(c.ok(), qPrintable(c.problems.join("\n")));
            const auto old_run = store.runDetails(QStringLiteral("8bbd695a-eb4d-4e1f-8d7c-02f53ffbea79"));
            QVERIFY(old_run && old_run->thermal_steps.empty() && !old_run->steps.empty());
            for (const StepRecord &s : old_run->steps)
                QVERIFY(!s.thermal_step);
            for (const UnitResult &u : old_run->units)
                QVERIFY(!u.thermal);
        }
        RawConnection raw(path);
        QCOMPARE(raw.scalar(QStringLiteral("SELECT COUNT(*) FROM steps WHERE thermal_step IS NOT NULL")).toInt(), 0);
        QCOMPARE(raw.scalar(QStringLiteral("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name LIKE 'thermal_%'")).toInt(), 4);
        QCOMPARE(raw.scalar(QStringLiteral("SELECT COUNT(*) FROM sqlite_master WHERE type = 'trigger' AND name LIKE 'thermal_%'")).toInt(), 12);
    }

    // Migration 6 (a thermal run's chamber totals, issue 21) on a file of
    // schema 3: the old run reads without them and hashes to its sealed chain
    // hash; a thermal run stores chamber time, soak time and the chamber's
    // safe state, reads them back in run details, unit history and the JSON
    // export, and they are in its chain hash; a rate-only run has none.
    void schema3File_migratedTo6_chamberTotalsStoredHashedReadBack()
    {
        const QString path = dir_.filePath("schema3to6.sqlite");
        QVERIFY(QFile::copy(QStringLiteral(IMUALIGN_DB_TEST_DATA "/schema3_run.sqlite"), path));
        QVERIFY(QFile::setPermissions(path, QFile::ReadOwner | QFile::WriteOwner));
        SqliteStore store({path});
        QCOMPARE(store.schemaVersion(), 6);
        QVERIFY(store.check().ok());
        const auto old_run = store.runDetails(QStringLiteral("8bbd695a-eb4d-4e1f-8d7c-02f53ffbea79"));
        QVERIFY(old_run && !old_run->chamber);
        QCOMPARE(old_run->chain_hash, QStringLiteral("f78008860a9c1c6c6753d9353d217afaa9ad1e9a9fa3adb122027ac2d02c0830"));

        const QString uuid = store.beginRun(headerFor(6));
        RunOutcome o = imualign::db::test::thermalOutcome(outcomeFor(6), 6);
        o.chamber = ChamberTotals{5432.125, 4800.5, true};
        store.finishRun(uuid, o);
        const QString plain = store.beginRun(headerFor(7));
        store.finishRun(plain, outcomeFor(7));
        QVERIFY(store.check().ok());
        const auto d = store.runDetails(uuid);
        QVERIFY(d && d->chamber);
        QCOMPARE(d->chamber->chamber_time_s, 5432.125);
        QCOMPARE(d->chamber->soak_time_s, 4800.5);
        QCOMPARE(d->chamber->chamber_safe, true);
        QVERIFY(!store.runDetails(plain)->chamber);
        const auto h = store.unitHistory(serialFor(6, 0));
        QVERIFY(!h.empty() && h.back().chamber && h.back().chamber->soak_time_s == 4800.5);
        QVERIFY(!store.unitHistory(serialFor(7, 0)).back().chamber);
        const auto a = alignmentOf(*d, 0);
        QVERIFY(a && a->chamber);
        const QJsonObject j = QJsonDocument::fromJson(exportAlignment(*a, ExportFormat::Json)).object();
        QCOMPARE(j.value("chamber").toObject().value("chamber_time_s").toDouble(), 5432.125);
        QCOMPARE(j.value("chamber").toObject().value("chamber_safe").toBool(), true);
        QVERIFY(!QJsonDocument::fromJson(exportAlignment(*alignmentOf(*store.runDetails(plain), 0), ExportFormat::Json)).object().contains("chamber"));
        // Immutable, and in the hash: a total edited behind the store's back breaks the chain.
        RawConnection raw(path);
        QVERIFY(!raw.exec(QStringLiteral("UPDATE runs SET chamber_safe = 0 WHERE uuid = '%1'").arg(uuid)));
        QVERIFY(raw.exec(QStringLiteral("DROP TRIGGER runs_immutable_update")));
        QVERIFY(raw.exec(QStringLiteral("UPDATE runs SET chamber_safe = 0 WHERE uuid = '%1'").arg(uuid)));
        const CheckReport bad = store.check();
        QVERIFY(!bad.ok());
        QCOMPARE(bad.chain_breaks, qint64(1));
    }
};

QTEST_GUILESS_MAIN(TstDbMigrations)
#include "tst_db_migrations.moc"
