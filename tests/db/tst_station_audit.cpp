// The station's users and audit log: PBKDF2-HMAC-SHA256 against published
// vectors, hashing and verification, the users table (case-insensitive
// names, duplicates refused, nothing half-written), sign-in logging, the
// change-with-audit transaction, and that users stay off the outbox.
#include "db_test_support.h"

#include "imualign/db/outbox.h"
#include "imualign/db/passwords.h"
#include "imualign/db/sqlite_store.h"
#include "imualign/db/station_audit.h"

#include <QTemporaryDir>
#include <QTest>

#include <stdexcept>

using namespace imualign::db;
using namespace imualign::db::test;

class TstStationAudit : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    int files_ = 0;
    QString freshPath() { return dir_.filePath(QStringLiteral("s%1.sqlite").arg(files_++)); }

private slots:
    // RFC 7914 section 11 (PBKDF2-HMAC-SHA256 test vectors), and the widely
    // published SHA-256 counterpart of RFC 6070's c=4096 vector.
    void pbkdf2_matchesPublishedVectors_data()
    {
        QTest::addColumn<QByteArray>("password");
        QTest::addColumn<QByteArray>("salt");
        QTest::addColumn<int>("iterations");
        QTest::addColumn<QByteArray>("hex");
        QTest::addRow("rfc7914 c=1") << QByteArray("passwd") << QByteArray("salt") << 1
                                     << QByteArray("55ac046e56e3089fec1691c22544b605f94185216dde0465e68b9d57c20dacbc"
                                                   "49ca9cccf179b645991664b39d77ef317c71b845b1e30bd509112041d3a19783");
        QTest::addRow("rfc7914 c=80000") << QByteArray("Password") << QByteArray("NaCl") << 80000
                                         << QByteArray("4ddcd8f60b98be21830cee5ef22701f9641a4418d04c0414aeff08876b34ab56"
                                                       "a1d425a1225833549adb841b51c9b3176a272bdebba1d078478f62b397f33c8d");
        QTest::addRow("c=4096 dk=32") << QByteArray("password") << QByteArray("salt") << 4096
                                      << QByteArray("c5e478d59288c841aa530db6845c4c8d962893a001ce4e11a4963873aa98134a");
        // A key longer than the HMAC block is hashed first (RFC 2104); 40
        // bytes take two PBKDF2 blocks. Value from Python's hashlib (OpenSSL).
        QTest::addRow("long password, 2 blocks") << QByteArray("passwordPASSWORDpasswordPASSWORDpasswordPASSWORDpasswordPASSWORDx")
                                       << QByteArray("saltSALTsaltSALTsaltSALTsaltSALTsalt") << 4096
                                       << QByteArray("403d7332f583193d423a27cb9b6681ccf00bf6a04c046e93a1a767b305496f527616168b455c9d04");
    }
    void pbkdf2_matchesPublishedVectors()
    {
        QFETCH(QByteArray, password);
        QFETCH(QByteArray, salt);
        QFETCH(int, iterations);
        QFETCH(QByteArray, hex);
        QCOMPARE(pbkdf2HmacSha256(password, salt, iterations, int(hex.size() / 2)).toHex(), hex);
    }

    void constantTimeEqual_comparesWholeContent()
    {
        QVERIFY(constantTimeEqual("abcdef", "abcdef"));
        QVERIFY(!constantTimeEqual("abcdef", "abcdeg"));
        QVERIFY(!constantTimeEqual("abcdef", "bbcdef"));
        QVERIFY(!constantTimeEqual("abcdef", "abcde"));
        QVERIFY(constantTimeEqual("", ""));
    }

    void hashPassword_saltedAndVerifies()
    {
        const PasswordHash a = hashPassword(QStringLiteral("correct horse"));
        const PasswordHash b = hashPassword(QStringLiteral("correct horse"));
        QCOMPARE(a.iterations, kPasswordIterations);
        QCOMPARE(a.salt.size(), kSaltBytes);
        QCOMPARE(a.hash.size(), kHashBytes);
        QVERIFY(a.salt != b.salt);
        QVERIFY(a.hash != b.hash);
        QVERIFY(verifyPassword(QStringLiteral("correct horse"), a));
        QVERIFY(!verifyPassword(QStringLiteral("correct hors"), a));
        QVERIFY(!verifyPassword(QStringLiteral("Correct horse"), a));
        // The same text composed or decomposed is the same password (NFC).
        const PasswordHash c = hashPassword(QStringLiteral("caf\u00e9-latte"));
        QVERIFY(verifyPassword(QStringLiteral("cafe\u0301-latte"), c));
    }

    void addUser_storedHashedAndAudited()
    {
        const QString path = freshPath();
        {
            StationAudit audit(path);
            audit.addUser(QStringLiteral("alice"), kRoleEngineer, QStringLiteral("s3cret-pass"), QStringLiteral("root"));
        }
        RawConnection raw(path);
        QCOMPARE(raw.scalar("PRAGMA user_version").toInt(), kSchemaVersion);
        QSqlQuery q(raw.db());
        QVERIFY(q.exec("SELECT role, algorithm, iterations, salt, hash FROM users WHERE name = 'alice'") && q.next());
        QCOMPARE(q.value(0).toString(), kRoleEngineer);
        QCOMPARE(q.value(1).toString(), kPasswordAlgorithm);
        const QByteArray salt = q.value(3).toByteArray(), hash = q.value(4).toByteArray();
        QVERIFY(!hash.contains("s3cret"));
        QCOMPARE(pbkdf2HmacSha256("s3cret-pass", salt, q.value(2).toInt(), kHashBytes), hash);
        QCOMPARE(raw.scalar("SELECT COUNT(*) FROM events WHERE kind = 'user-add' AND actor = 'root' AND run_id IS NULL").toInt(), 1);
        // The password appears nowhere in the file's rows.
        QSqlQuery all(raw.db());
        QVERIFY(all.exec("SELECT message FROM events"));
        while (all.next())
            QVERIFY(!all.value(0).toString().contains("s3cret"));
    }

    void addUser_badInputRefusedNothingWritten()
    {
        const QString path = freshPath();
        StationAudit audit(path);
        audit.addUser(QStringLiteral("alice"), kRoleEngineer, QStringLiteral("s3cret-pass"), QStringLiteral("root"));
        QVERIFY_THROWS_EXCEPTION(UserInputError, audit.addUser(QStringLiteral("Alice"), kRoleEngineer, QStringLiteral("other-pass"), QStringLiteral("root")));
        QVERIFY_THROWS_EXCEPTION(UserInputError, audit.addUser(QStringLiteral("bob"), kRoleEngineer, QStringLiteral("short"), QStringLiteral("root")));
        QVERIFY_THROWS_EXCEPTION(UserInputError, audit.addUser(QStringLiteral("bob"), QStringLiteral("admin"), QStringLiteral("long enough"), QStringLiteral("root")));
        QVERIFY_THROWS_EXCEPTION(UserInputError, audit.addUser(QStringLiteral("1bob"), kRoleEngineer, QStringLiteral("long enough"), QStringLiteral("root")));
        QVERIFY_THROWS_EXCEPTION(UserInputError, audit.addUser(QStringLiteral("bob smith"), kRoleEngineer, QStringLiteral("long enough"), QStringLiteral("root")));
        QCOMPARE(audit.users().size(), std::size_t(1));
        QCOMPARE(audit.recent().size(), std::size_t(1));  // the one user-add
        // Alice's password is still hers.
        QVERIFY(verifyPassword(QStringLiteral("s3cret-pass"), audit.user(QStringLiteral("ALICE"))->password));
    }

    void setPassword_replacesHash()
    {
        StationAudit audit(freshPath());
        audit.addUser(QStringLiteral("alice"), kRoleEngineer, QStringLiteral("first-pass"), QStringLiteral("root"));
        const PasswordHash before = audit.user(QStringLiteral("alice"))->password;
        audit.setPassword(QStringLiteral("alice"), QStringLiteral("second-pass"), QStringLiteral("root"));
        const UserRecord after = *audit.user(QStringLiteral("alice"));
        QVERIFY(after.password.salt != before.salt);
        QVERIFY(verifyPassword(QStringLiteral("second-pass"), after.password));
        QVERIFY(!verifyPassword(QStringLiteral("first-pass"), after.password));
        QVERIFY_THROWS_EXCEPTION(UserInputError, audit.setPassword(QStringLiteral("nobody"), QStringLiteral("second-pass"), QStringLiteral("root")));
        QCOMPARE(audit.recent().front().kind, audit::kUserPassword);
    }

    void signIn_rightAndWrongAreLogged()
    {
        StationAudit audit(freshPath());
        audit.addUser(QStringLiteral("alice"), kRoleEngineer, QStringLiteral("s3cret-pass"), QStringLiteral("root"));
        const auto wrong = audit.signIn(QStringLiteral("alice"), QStringLiteral("s3cret-pas"));
        QVERIFY(!wrong.ok);
        const auto unknown = audit.signIn(QStringLiteral("my-password-by-mistake"), QStringLiteral("s3cret-pass"));
        QVERIFY(!unknown.ok);
        const auto right = audit.signIn(QStringLiteral("Alice"), QStringLiteral("s3cret-pass"));
        QVERIFY(right.ok);
        QCOMPARE(right.name, QStringLiteral("alice"));
        QCOMPARE(right.role, kRoleEngineer);
        const auto log = audit.recent();
        QCOMPARE(log.size(), std::size_t(4));
        QCOMPARE(log[0].kind, audit::kSignIn);
        QCOMPARE(log[0].actor, QStringLiteral("alice"));
        QCOMPARE(log[1].kind, audit::kSignInRefused);
        QCOMPARE(log[1].actor, QStringLiteral("unknown"));
        QVERIFY(!log[1].message.contains("my-password"));  // an unknown name is not written down
        QCOMPARE(log[2].kind, audit::kSignInRefused);
        QCOMPARE(log[2].actor, QStringLiteral("alice"));
    }

    void recordChange_rollsBackWhenTheChangeFails()
    {
        StationAudit audit(freshPath());
        bool applied = false;
        audit.recordChange(audit::kStationSettings, QStringLiteral("alice"), QStringLiteral("a: 1 -> 2"), [&] { applied = true; });
        QVERIFY(applied);
        QVERIFY_THROWS_EXCEPTION(std::runtime_error,
                                 audit.recordChange(audit::kStationSettings, QStringLiteral("alice"), QStringLiteral("a: 2 -> 3"),
                                                    [] { throw std::runtime_error("disk full"); }));
        const auto log = audit.recent();
        QCOMPARE(log.size(), std::size_t(1));
        QCOMPARE(log[0].message, QStringLiteral("a: 1 -> 2"));
    }

    // Users live in schema 3; a v2 station file is migrated with its runs, and
    // the outbox (what replicates) carries runs and events, no user.
    void usersStayOffTheOutbox()
    {
        const QString path = freshPath();
        {
            SqliteStore store({path});
            const QString uuid = store.beginRun(headerFor(1));
            store.finishRun(uuid, outcomeFor(1));
        }
        StationAudit audit(path);
        audit.addUser(QStringLiteral("alice"), kRoleEngineer, QStringLiteral("s3cret-pass"), QStringLiteral("root"));
        Outbox outbox(path);
        const auto run = outbox.nextPending();
        QVERIFY(run.has_value());
        const auto events = outbox.pendingEvents(100);
        QCOMPARE(events.events.size(), std::size_t(0));  // waits for the run
        outbox.markSent(run->local_run_id, 0);
        const auto after = outbox.pendingEvents(100);
        bool saw_user_add = false;
        for (const EventPayload &e : after.events) {
            saw_user_add |= e.row.value("kind").toString() == audit::kUserAdd;
            for (int i = 0; i < e.row.count(); ++i)
                QVERIFY(!e.row.value(i).toString().contains("s3cret"));
        }
        QVERIFY(saw_user_add);  // the audit event replicates, the users row does not
    }

    void readOnly_needsAnExistingFile()
    {
        QVERIFY_THROWS_EXCEPTION(StoreError, StationAudit(dir_.filePath("missing.sqlite"), StationAudit::Open::ExistingReadOnly));
        QVERIFY(!QFileInfo::exists(dir_.filePath("missing.sqlite")));
    }
};

QTEST_GUILESS_MAIN(TstStationAudit)
#include "tst_station_audit.moc"
