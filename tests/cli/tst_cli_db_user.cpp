// `imualign db user add|passwd|list` through the real executable, the
// password on stdin (a pipe, as a provisioning script gives it): the hash is
// stored and verifies, bad input is exit 2 with one line naming it and
// nothing written, a missing database is exit 3, no output holds a password.
#include "imualign/db/passwords.h"
#include "imualign/db/station_audit.h"

#include "cli_runner.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

using namespace imualign::db;

namespace {

using Run = imualign::test::CliRun;

// The CLI with `input` on its stdin (then closed).
Run cli(const QStringList &args, const QByteArray &input = {}) { return imualign::test::runCli(args, 60000, input); }

bool oneLine(const QString &err) { return err.trimmed().count(QLatin1Char('\n')) == 0 && !err.trimmed().isEmpty(); }

}  // namespace

class TstCliDbUser : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    QString db_;

private slots:
    void initTestCase() { db_ = dir_.filePath(QStringLiteral("station/results.sqlite")); }

    void add_createsTheDatabaseAndStoresAHash()
    {
        const Run r = cli({"db", "user", "add", "alice", "--role", "engineer", "--db", db_}, "first pass phrase\n");
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        QVERIFY(r.out.contains(QStringLiteral("User alice (engineer) added to ") + db_));
        QVERIFY(!r.out.contains("first pass") && !r.err.contains("first pass"));
        const StationAudit audit(db_, StationAudit::Open::ExistingReadOnly);
        const auto u = audit.user(QStringLiteral("alice"));
        QVERIFY(u.has_value());
        QCOMPARE(u->role, kRoleEngineer);
        QCOMPARE(u->password.iterations, kPasswordIterations);
        QVERIFY(u->password.hash != QByteArray("first pass phrase"));
        QVERIFY(verifyPassword(QStringLiteral("first pass phrase"), u->password));
        const auto log = audit.recent();
        QCOMPARE(log.size(), std::size_t(1));
        QCOMPARE(log[0].kind, audit::kUserAdd);
    }

    void add_badInputIsExit2NothingWritten_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QByteArray>("input");
        QTest::addColumn<QString>("message");
        QTest::newRow("empty stdin") << QStringList{"bob", "--role", "engineer"} << QByteArray() << "no password on stdin for user 'bob'";
        QTest::newRow("short password") << QStringList{"bob", "--role", "engineer"} << QByteArray("short\n")
                                        << "stdin: the password is 5 characters long, at least 8 are needed";
        QTest::newRow("empty line") << QStringList{"bob", "--role", "engineer"} << QByteArray("\n")
                                    << "stdin: the password is 0 characters long";
        QTest::newRow("duplicate") << QStringList{"alice", "--role", "engineer"} << QByteArray("another pass\n") << "user 'alice' exists already";
        QTest::newRow("duplicate, other case") << QStringList{"ALICE", "--role", "engineer"} << QByteArray("another pass\n")
                                               << "user 'ALICE' exists already";
        QTest::newRow("no role") << QStringList{"bob"} << QByteArray("long enough\n") << "missing required option --role";
        QTest::newRow("unknown role") << QStringList{"bob", "--role", "admin"} << QByteArray("long enough\n") << "--role: 'admin' is not a role";
        QTest::newRow("bad name") << QStringList{"bob smith", "--role", "engineer"} << QByteArray("long enough\n")
                                  << "NAME: 'bob smith' is not allowed";
    }
    void add_badInputIsExit2NothingWritten()
    {
        QFETCH(QStringList, args);
        QFETCH(QByteArray, input);
        QFETCH(QString, message);
        const Run r = cli(QStringList{"db", "user", "add"} + args + QStringList{"--db", db_}, input);
        QCOMPARE(r.exit_code, 2);
        QVERIFY2(r.err.startsWith("imualign db: ") && r.err.contains(message) && oneLine(r.err), qPrintable(r.err));
        QVERIFY(r.out.isEmpty());
        const StationAudit audit(db_, StationAudit::Open::ExistingReadOnly);
        QCOMPARE(audit.users().size(), std::size_t(1));
        QVERIFY(verifyPassword(QStringLiteral("first pass phrase"), audit.user(QStringLiteral("alice"))->password));
    }

    void list_showsUsersNeverHashes()
    {
        QCOMPARE(cli({"db", "user", "add", "bob", "--role", "engineer", "--db", db_}, "bobs pass phrase\r\n").exit_code, 0);
        const Run r = cli({"db", "user", "list", "--db", db_});
        QCOMPARE(r.exit_code, 0);
        QVERIFY2(r.out.contains("Users of " + db_ + ": 2") && r.out.contains("alice") && r.out.contains("bob"), qPrintable(r.out));
        const Run j = cli({"db", "user", "list", "--db", db_, "--json"});
        QCOMPARE(j.exit_code, 0);
        const QJsonArray users = QJsonDocument::fromJson(j.out.toUtf8()).object()["users"].toArray();
        QCOMPARE(users.size(), 2);
        QCOMPARE(users[0].toObject()["name"].toString(), QStringLiteral("alice"));
        QCOMPARE(users[1].toObject()["role"].toString(), QStringLiteral("engineer"));
        QVERIFY(!users[0].toObject().contains("hash") && !users[0].toObject().contains("salt"));
        // The CR of a Windows line end is not part of the password.
        QVERIFY(verifyPassword(QStringLiteral("bobs pass phrase"),
                               StationAudit(db_, StationAudit::Open::ExistingReadOnly).user(QStringLiteral("bob"))->password));
    }

    void passwd_replacesThePassword()
    {
        const Run r = cli({"db", "user", "passwd", "Alice", "--db", db_}, "second pass phrase\n");
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        const StationAudit audit(db_, StationAudit::Open::ExistingReadOnly);
        const auto u = audit.user(QStringLiteral("alice"));
        QVERIFY(verifyPassword(QStringLiteral("second pass phrase"), u->password));
        QVERIFY(!verifyPassword(QStringLiteral("first pass phrase"), u->password));
        QCOMPARE(audit.recent().front().kind, audit::kUserPassword);

        const Run unknown = cli({"db", "user", "passwd", "carol", "--db", db_}, "whatever pass\n");
        QCOMPARE(unknown.exit_code, 2);
        QVERIFY2(unknown.err.contains("no user 'carol'") && oneLine(unknown.err), qPrintable(unknown.err));
        const Run empty = cli({"db", "user", "passwd", "alice", "--db", db_}, "");
        QCOMPARE(empty.exit_code, 2);
        QVERIFY(verifyPassword(QStringLiteral("second pass phrase"),
                               StationAudit(db_, StationAudit::Open::ExistingReadOnly).user(QStringLiteral("alice"))->password));
    }

    void missingDatabase_isExit3AndNotCreated()
    {
        const QString missing = dir_.filePath(QStringLiteral("nope.sqlite"));
        for (const QStringList &args : {QStringList{"db", "user", "list", "--db", missing},
                                        QStringList{"db", "user", "passwd", "alice", "--db", missing}}) {
            const Run r = cli(args, "some pass phrase\n");
            QCOMPARE(r.exit_code, 3);
            QVERIFY2(r.err.contains("does not exist") && oneLine(r.err), qPrintable(r.err));
        }
        QVERIFY(!QFileInfo::exists(missing));
    }

    void usage_namesTheSubcommand()
    {
        const Run r = cli({"db", "user", "remove", "alice"});
        QCOMPARE(r.exit_code, 2);
        QVERIFY(r.err.contains("unknown db user command 'remove' (add, passwd, list)"));
    }
};

QTEST_GUILESS_MAIN(TstCliDbUser)
#include "tst_cli_db_user.moc"
