// Forward migrations: a database created at every schema version this
// repository ever shipped opens in the current build, is migrated to the
// current version, and keeps its data and its hash chain.
#include "db_test_support.h"

#include "imualign/db/sqlite_store.h"

#include <QTemporaryDir>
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
};

QTEST_GUILESS_MAIN(TstDbMigrations)
#include "tst_db_migrations.moc"
