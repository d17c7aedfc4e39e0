// The engineering view through the main window, offscreen: the engineer's
// tab is absent until sign-in; an engineer provisioned through the real
// `imualign db user add` (password on stdin) signs in through the dialog; a
// wrong password is refused inline and audited; the stored hash is not the
// password and verifies; a profile beyond the station's table is shown with
// its problem (naming the key) and cannot be used; device settings are saved
// (the real station loader reads the file back; the audit event carries old
// and new values), and an invalid value is refused inline with nothing written.
// Real SQLite files; waits are QTRY_* with deadlines.
#include "imualign/db/passwords.h"
#include "imualign/db/station_audit.h"
#include "imualign/devices/station_config.h"
#include "imualign/ui/audit_page.h"
#include "imualign/ui/engineer_session.h"
#include "imualign/ui/engineering_view.h"
#include "imualign/ui/main_window.h"
#include "imualign/ui/profile_page.h"
#include "imualign/ui/sign_in_dialog.h"
#include "imualign/ui/station_page.h"

#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QSqlRecord>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

using namespace imualign;
using namespace imualign::ui;

namespace {

const QString kPassword = QStringLiteral("correct horse 42");

// Rows of `sql` on the database file (a connection of its own), as text.
QStringList rowsOf(const QString &db, const QString &sql)
{
    static int n = 0;
    const QString name = QStringLiteral("tst-eng-%1").arg(++n);
    QStringList out;
    {
        QSqlDatabase d = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
        d.setDatabaseName(db);
        if (d.open()) {
            QSqlQuery q(d);
            if (q.exec(sql))
                while (q.next()) {
                    QStringList cells;
                    for (int i = 0; i < q.record().count(); ++i)
                        cells << q.value(i).toString();
                    out << cells.join(QLatin1Char('|'));
                }
        }
    }
    QSqlDatabase::removeDatabase(name);
    return out;
}

int auditCount(const QString &db, const QString &kind)
{
    return rowsOf(db, QStringLiteral("SELECT COUNT(*) FROM events WHERE run_id IS NULL AND kind = '%1'").arg(kind)).value(0).toInt();
}

void typeInto(QLineEdit *e, const QString &text)
{
    e->setFocus();
    e->selectAll();
    QTest::keyClick(e, Qt::Key_Backspace);
    QTest::keyClicks(e, text);
}

}  // namespace

class TstEngineeringView : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    QString db_;
    std::unique_ptr<MainWindow> window_;

    int engineeringIndex() const { return window_->tabs()->indexOf(window_->engineeringView()); }
    SignInDialog *openSignIn()
    {
        QTest::mouseClick(window_->signInButton(), Qt::LeftButton);
        // The dialog opens window-modal without blocking (open(), not exec()).
        QDeadlineTimer deadline(5000);
        SignInDialog *d = nullptr;
        while (!((d = window_->findChild<SignInDialog *>()) && d->isVisible()) && !deadline.hasExpired())
            QTest::qWait(10);
        return d;
    }
    void attempt(SignInDialog *d, const QString &name, const QString &password)
    {
        typeInto(d->findChild<QLineEdit *>(QStringLiteral("signInName")), name);
        typeInto(d->findChild<QLineEdit *>(QStringLiteral("signInPassword")), password);
        QTest::mouseClick(d->findChild<QPushButton *>(QStringLiteral("signInButton")), Qt::LeftButton);
    }

private slots:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        QStandardPaths::setTestModeEnabled(true);  // QSettings away from the user's own
        QCoreApplication::setOrganizationName(QStringLiteral("imualign-test"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_engineering_view"));
        QSettings().clear();
        db_ = dir_.filePath(QStringLiteral("results.sqlite"));

        // The engineer, provisioned as on a real station: the CLI, password on stdin.
        QProcess add;
        add.start(QStringLiteral(IMUALIGN_CLI), {"db", "user", "add", "alice", "--role", "engineer", "--db", db_});
        QVERIFY(add.waitForStarted());
        add.write((kPassword + QLatin1Char('\n')).toUtf8());
        add.closeWriteChannel();
        QVERIFY(add.waitForFinished(60000));
        QVERIFY2(add.exitCode() == 0, add.readAllStandardError().constData());
        QVERIFY(!QString::fromUtf8(add.readAllStandardOutput()).contains(kPassword));

        OperatorViewOptions o;
        o.db_path = db_;
        o.profile = QStringLiteral("short");
        window_ = std::make_unique<MainWindow>(o);
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    }
    void cleanupTestCase() { window_.reset(); }

    void engineeringTab_unavailableBeforeSignIn()
    {
        QVERIFY(engineeringIndex() >= 0);
        QVERIFY(!window_->tabs()->isTabVisible(engineeringIndex()));
        QVERIFY(!window_->tabs()->isTabEnabled(engineeringIndex()));
        QCOMPARE(window_->tabs()->currentWidget(), window_->operatorView());
        QVERIFY(!window_->engineerSession()->signedIn());
        // The pages refuse changes without an engineer as well.
        ProfilePage *profiles = window_->engineeringView()->profilePage();
        profiles->showProfile(QStringLiteral("default"));
        QVERIFY(profiles->problems().isEmpty());
        QVERIFY(!profiles->findChild<QPushButton *>(QStringLiteral("useProfile"))->isEnabled());
        QVERIFY(profiles->useForRuns().contains(QStringLiteral("Sign in")));
        QCOMPARE(profiles->profileInUse(), QStringLiteral("short"));
        profiles->showProfile(QStringLiteral("short"));
        QVERIFY(!window_->engineeringView()->findChild<QPushButton *>(QStringLiteral("stationSaveAs"))->isEnabled());
    }

    void wrongPassword_refusedInlineAndAudited()
    {
        SignInDialog *d = openSignIn();
        QVERIFY(d);
        attempt(d, QStringLiteral("alice"), QStringLiteral("correct horse 41"));
        auto *error = d->findChild<QLabel *>(QStringLiteral("signInError"));
        QTRY_VERIFY_WITH_TIMEOUT(error->isVisible(), 10000);
        QVERIFY2(error->text().contains(QStringLiteral("Wrong user name or password")), qPrintable(error->text()));
        QVERIFY(error->text().contains(QStringLiteral("4 attempt")));
        QVERIFY(d->isVisible());
        QVERIFY(d->findChild<QLineEdit *>(QStringLiteral("signInPassword"))->text().isEmpty());
        QVERIFY(!window_->tabs()->isTabVisible(engineeringIndex()));
        QVERIFY(!window_->engineerSession()->signedIn());
        const QStringList refused = rowsOf(db_, "SELECT actor, message FROM events WHERE kind = 'sign-in-refused'");
        QCOMPARE(refused.size(), 1);
        QVERIFY2(refused[0].startsWith(QStringLiteral("alice|")) && refused[0].contains("wrong password"), qPrintable(refused[0]));
        QVERIFY(!refused[0].contains(QStringLiteral("correct horse")));
    }

    // The keyboard path: a name + Enter only moves to the password field (no
    // attempt); a wrong password + Enter is exactly one refusal in the audit
    // log. The refusal takes room of its own: the fields keep their height and
    // the error sits below them, whole.
    void enterKeys_oneAttemptPerEnter_fieldsNotSquashed()
    {
        auto *d = window_->findChild<SignInDialog *>();
        QVERIFY(d && d->isVisible());
        auto *name = d->findChild<QLineEdit *>(QStringLiteral("signInName"));
        auto *password = d->findChild<QLineEdit *>(QStringLiteral("signInPassword"));
        auto *error = d->findChild<QLabel *>(QStringLiteral("signInError"));
        const int before = auditCount(db_, QStringLiteral("sign-in-refused"));
        QCOMPARE(before, 1);  // the wrong password above
        typeInto(name, QStringLiteral("alice"));
        QTest::keyClick(name, Qt::Key_Return);
        QCOMPARE(d->focusWidget(), password);
        QCOMPARE(auditCount(db_, QStringLiteral("sign-in-refused")), before);
        QTest::keyClicks(password, QStringLiteral("correct horse 40"));
        QTest::keyClick(password, Qt::Key_Return);
        QCOMPARE(auditCount(db_, QStringLiteral("sign-in-refused")), before + 1);
        QCoreApplication::processEvents();
        QCOMPARE(auditCount(db_, QStringLiteral("sign-in-refused")), before + 1);
        QVERIFY2(error->text().contains(QStringLiteral("3 attempt")), qPrintable(error->text()));
        QVERIFY(d->isVisible() && error->isVisible());
        QCOMPARE(d->focusWidget(), password);
        for (QLineEdit *e : {name, password})
            QVERIFY2(e->height() >= e->sizeHint().height(), qPrintable(QStringLiteral("%1: %2 px of %3").arg(e->objectName()).arg(e->height()).arg(e->sizeHint().height())));
        QVERIFY(password->mapTo(d, QPoint(0, password->height())).y() <= error->y());
        QVERIFY2(error->height() >= error->heightForWidth(error->width()),
                 qPrintable(QStringLiteral("error %1 px, needs %2").arg(error->height()).arg(error->heightForWidth(error->width()))));
        QVERIFY(error->geometry().bottom() < d->height());
    }

    void rightPassword_unlocksTheEngineeringTab()
    {
        auto *d = window_->findChild<SignInDialog *>();
        QVERIFY(d && d->isVisible());
        attempt(d, QStringLiteral("alice"), kPassword);
        QTRY_VERIFY_WITH_TIMEOUT(window_->engineerSession()->signedIn(), 10000);
        QTRY_VERIFY_WITH_TIMEOUT(!window_->findChild<SignInDialog *>(), 5000);  // closed and deleted
        QVERIFY(window_->tabs()->isTabVisible(engineeringIndex()));
        QVERIFY(window_->tabs()->isTabEnabled(engineeringIndex()));
        QCOMPARE(window_->tabs()->currentWidget(), window_->engineeringView());
        QCOMPARE(window_->engineerSession()->engineer(), QStringLiteral("alice"));
        QVERIFY(window_->signInButton()->text().contains(QStringLiteral("Sign out")));
        QCOMPARE(rowsOf(db_, "SELECT actor FROM events WHERE kind = 'sign-in'"), QStringList{QStringLiteral("alice")});
    }

    void storedHash_isNotThePasswordAndVerifies()
    {
        const QStringList row = rowsOf(db_, "SELECT hex(salt), iterations, hex(hash), role FROM users WHERE name = 'alice'");
        QCOMPARE(row.size(), 1);
        const QStringList f = row[0].split(QLatin1Char('|'));
        const QByteArray salt = QByteArray::fromHex(f[0].toLatin1()), hash = QByteArray::fromHex(f[2].toLatin1());
        QCOMPARE(f[3], QStringLiteral("engineer"));
        QCOMPARE(hash.size(), db::kHashBytes);
        QVERIFY(hash != kPassword.toUtf8());
        QVERIFY(!f[2].contains(QString::fromLatin1(kPassword.toUtf8().toHex()), Qt::CaseInsensitive));
        QCOMPARE(db::pbkdf2HmacSha256(kPassword.toUtf8(), salt, f[1].toInt(), db::kHashBytes), hash);
        QVERIFY(db::verifyPassword(kPassword, {salt, f[1].toInt(), hash}));
        QVERIFY(!db::verifyPassword(QStringLiteral("correct horse 41"), {salt, f[1].toInt(), hash}));
    }

    void profileBeyondTheTable_showsTheKeyAndCannotBeUsed()
    {
        ProfilePage *page = window_->engineeringView()->profilePage();
        window_->engineeringView()->showPage(page);
        QFile in(QStringLiteral(":/imualign/profiles/short.json"));
        QVERIFY(in.open(QIODevice::ReadOnly));
        QJsonObject p = QJsonDocument::fromJson(in.readAll()).object();
        QJsonArray steps = p["steps"].toArray();
        QJsonObject s2 = steps[2].toObject();
        s2["rates_dps"] = QJsonArray{400};  // the simulated table turns at most 300 deg/s
        steps[2] = s2;
        p["steps"] = steps;
        const QString path = dir_.filePath(QStringLiteral("too-fast.json"));
        QFile out(path);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(QJsonDocument(p).toJson());
        out.close();

        page->showProfile(path);
        QVERIFY(!page->problems().isEmpty());
        QVERIFY2(page->problems().front().startsWith(QStringLiteral("steps[2].rates_dps[0]: 400 deg/s is beyond the table's 300")),
                 qPrintable(page->problems().join('\n')));
        auto *errors = page->findChild<QLabel *>(QStringLiteral("profileErrors"));
        QVERIFY(errors->isVisible());
        QVERIFY(errors->text().contains(QStringLiteral("steps[2].rates_dps[0]")));
        auto *use = page->findChild<QPushButton *>(QStringLiteral("useProfile"));
        QVERIFY(!use->isEnabled());
        QVERIFY(!page->useForRuns().isEmpty());
        QCOMPARE(window_->operatorView()->profile(), QStringLiteral("short"));
        QCOMPARE(auditCount(db_, db::audit::kRunProfile), 0);
        // The plan is shown all the same: the window at 400 deg/s is in it.
        auto *plan = page->findChild<QTableWidget *>(QStringLiteral("profileSteps"));
        QVERIFY(!plan->findItems(QStringLiteral("+400"), Qt::MatchExactly).isEmpty());
    }

    void profileProduct_shownInTheHeader()
    {
        ProfilePage *page = window_->engineeringView()->profilePage();
        QFile in(QStringLiteral(":/imualign/profiles/short.json"));
        QVERIFY(in.open(QIODevice::ReadOnly));
        QJsonObject p = QJsonDocument::fromJson(in.readAll()).object();
        p["product"] = QJsonObject{{"model", "GX-3 tactical IMU"}, {"part_number", "PN-4410-02"}};
        const QString path = dir_.filePath(QStringLiteral("with-product.json"));
        QFile out(path);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(QJsonDocument(p).toJson());
        out.close();
        const auto headerTexts = [page] {
            QStringList t;
            for (auto *l : page->findChildren<QLabel *>())
                t << l->text();
            return t.join('\n');
        };
        page->showProfile(path);
        QVERIFY2(headerTexts().contains(QStringLiteral("product GX-3 tactical IMU, part number PN-4410-02")), qPrintable(headerTexts()));
        page->showProfile(QStringLiteral("short"));
        QVERIFY(!headerTexts().contains(QStringLiteral("part number")));
    }

    void validProfile_usedForRunsAuditedAndRemembered()
    {
        ProfilePage *page = window_->engineeringView()->profilePage();
        page->showProfile(QStringLiteral("default"));
        QVERIFY2(page->problems().isEmpty(), qPrintable(page->problems().join('\n')));
        auto *plan = page->findChild<QTableWidget *>(QStringLiteral("profileSteps"));
        // The remount prompts are in the plan, one per change of axis.
        QVERIFY(plan->findItems(QStringLiteral("Operator prompt"), Qt::MatchContains).size() >= 3);
        auto *use = page->findChild<QPushButton *>(QStringLiteral("useProfile"));
        QVERIFY(use->isEnabled());
        QTest::mouseClick(use, Qt::LeftButton);
        QCOMPARE(page->profileInUse(), QStringLiteral("default"));
        QCOMPARE(window_->operatorView()->profile(), QStringLiteral("default"));
        QCOMPARE(QSettings().value(kSettingProfile).toString(), QStringLiteral("default"));
        const QStringList ev = rowsOf(db_, "SELECT actor, message FROM events WHERE kind = 'run-profile'");
        QCOMPARE(ev.size(), 1);
        QVERIFY2(ev[0].startsWith(QStringLiteral("alice|profile for runs: short -> default")), qPrintable(ev[0]));
        QVERIFY(!use->isEnabled());  // in use already
    }

    void invalidDeviceSetting_refusedInlineNothingWritten()
    {
        StationPage *page = window_->engineeringView()->stationPage();
        window_->engineeringView()->showPage(page);
        QVERIFY(page->isBuiltin());
        const int before = auditCount(db_, db::audit::kStationSettings);
        auto *baud = page->findChild<QComboBox *>(QStringLiteral("slotBaud0"));
        QVERIFY(baud);
        typeInto(baud->lineEdit(), QStringLiteral("0"));
        auto *error = page->findChild<QLabel *>(QStringLiteral("stationError"));
        QVERIFY2(error->text().contains(QStringLiteral("'fixture.slots[0].baud' must be an integer in [50, 20000000]")), qPrintable(error->text()));
        QVERIFY(baud->property("refused").toBool());
        QVERIFY(!page->findChild<QPushButton *>(QStringLiteral("stationSaveAs"))->isEnabled());
        const QString target = dir_.filePath(QStringLiteral("refused.json"));
        QVERIFY(page->saveAs(target).contains(QStringLiteral("fixture.slots[0].baud")));
        QVERIFY(!QFileInfo::exists(target));
        typeInto(baud->lineEdit(), QStringLiteral("921600"));
        QVERIFY(page->validationError().isEmpty());

        auto *port = page->findChild<QComboBox *>(QStringLiteral("slotPort1"));
        typeInto(port->lineEdit(), QString());
        QVERIFY2(error->text().contains(QStringLiteral("'fixture.slots[1].port' must not be empty")), qPrintable(error->text()));
        QVERIFY(port->property("refused").toBool());
        QVERIFY(!baud->property("refused").toBool());
        QVERIFY(!page->saveAs(target).isEmpty());
        QVERIFY(!QFileInfo::exists(target));
        QCOMPARE(auditCount(db_, db::audit::kStationSettings), before);
        QTest::mouseClick(page->findChild<QPushButton *>(QStringLiteral("stationRevert")), Qt::LeftButton);
        QVERIFY(page->validationError().isEmpty());
        QVERIFY(page->changes().isEmpty());
    }

    void deviceSettings_savedLoadableAndAudited()
    {
        StationPage *page = window_->engineeringView()->stationPage();
        QVERIFY(page->isBuiltin());
        QVERIFY(!page->findChild<QPushButton *>(QStringLiteral("stationSave"))->isEnabled());  // read-only
        typeInto(page->findChild<QLineEdit *>(QStringLiteral("tablePort")), QStringLiteral("1503"));
        QCOMPARE(page->changes(), QStringList{QStringLiteral("table.tcp.port: 1502 -> 1503")});
        const QString path = dir_.filePath(QStringLiteral("stations/line1-st03.json"));
        QVERIFY(QDir().mkpath(QFileInfo(path).absolutePath()));
        QCOMPARE(page->saveAs(path), QString());
        // The station loader (imualign run --station) accepts the file as written.
        devices::Outcome<devices::StationConfig> cfg = devices::loadStationConfig(path);
        QVERIFY2(cfg.ok(), cfg.ok() ? "" : cfg.error().message().c_str());
        QCOMPARE(cfg.value().table.link.port, 1503);
        QCOMPARE(cfg.value().register_map_path, QStringLiteral("builtin"));
        QCOMPARE(page->stationPath(), path);
        QCOMPARE(window_->operatorView()->stationPath(), path);
        QCOMPARE(QSettings().value(kSettingStation).toString(), path);
        QStringList ev = rowsOf(db_, "SELECT actor, message FROM events WHERE kind = 'station-settings' ORDER BY id");
        QCOMPARE(ev.size(), 1);
        QVERIFY2(ev[0].startsWith(QStringLiteral("alice|the built-in station saved as station file ") + path), qPrintable(ev[0]));
        QVERIFY(ev[0].contains(QStringLiteral("table.tcp.port: 1502 -> 1503")));

        // Now a file: edited in place, a pty path typed into the slot's port.
        auto *save = page->findChild<QPushButton *>(QStringLiteral("stationSave"));
        auto *port = page->findChild<QComboBox *>(QStringLiteral("slotPort2"));
        typeInto(port->lineEdit(), QStringLiteral("/dev/pts/7"));
        auto *baud = page->findChild<QComboBox *>(QStringLiteral("slotBaud2"));
        typeInto(baud->lineEdit(), QStringLiteral("2000000"));
        QVERIFY(save->isEnabled());
        QTest::mouseClick(save, Qt::LeftButton);
        cfg = devices::loadStationConfig(path);
        QVERIFY(cfg.ok());
        QCOMPARE(cfg.value().fixture_slots[2].port, QStringLiteral("/dev/pts/7"));
        QCOMPARE(cfg.value().fixture_slots[2].baud, 2000000);
        QCOMPARE(cfg.value().table.link.port, 1503);
        ev = rowsOf(db_, "SELECT actor, message FROM events WHERE kind = 'station-settings' ORDER BY id");
        QCOMPARE(ev.size(), 2);
        QVERIFY2(ev[1].contains(QStringLiteral("fixture.slots[2].port: \"/tmp/imualign-sim/imu2\" -> \"/dev/pts/7\"")), qPrintable(ev[1]));
        QVERIFY(ev[1].contains(QStringLiteral("fixture.slots[2].baud: (absent) -> 2000000")));
        QVERIFY(!save->isEnabled());  // nothing left to save
    }

    void auditPage_listsTheEvents()
    {
        EngineeringView *v = window_->engineeringView();
        v->showPage(v->auditPage());
        auto *table = v->auditPage()->findChild<QTableWidget *>(QStringLiteral("auditTable"));
        QTRY_VERIFY_WITH_TIMEOUT(table->rowCount() >= 5, 5000);
        QCOMPARE(table->item(0, 1)->data(Qt::UserRole).toString(), db::audit::kStationSettings);  // newest first
        QCOMPARE(table->item(0, 2)->text(), QStringLiteral("alice"));
        QStringList kinds;
        for (int r = 0; r < table->rowCount(); ++r)
            kinds << table->item(r, 1)->data(Qt::UserRole).toString();
        for (const QString &k : {db::audit::kUserAdd, db::audit::kSignInRefused, db::audit::kSignIn, db::audit::kRunProfile})
            QVERIFY2(kinds.contains(k), qPrintable(k));
    }

    void addPage_appendsAPage()
    {
        EngineeringView *v = window_->engineeringView();
        const int n = v->pageCount();
        auto *page = new QLabel(QStringLiteral("calculators"));
        v->addPage(page, QStringLiteral("Calculators"));
        QCOMPARE(v->pageCount(), n + 1);
        v->showPage(page);
        QCOMPARE(v->currentPage(), page);
    }

    void signOut_returnsToTheOperator()
    {
        QTest::mouseClick(window_->signInButton(), Qt::LeftButton);
        QVERIFY(!window_->engineerSession()->signedIn());
        QVERIFY(!window_->tabs()->isTabVisible(engineeringIndex()));
        QCOMPARE(window_->tabs()->currentWidget(), window_->operatorView());
        QCOMPARE(auditCount(db_, db::audit::kSignOut), 1);
        QVERIFY(window_->signInButton()->text().contains(QStringLiteral("sign-in")));
    }

    // A station without users says how to provision one (and logs nothing).
    void noUsers_signInExplainsProvisioning()
    {
        const QString empty = dir_.filePath(QStringLiteral("no-users.sqlite"));
        EngineerSession session(empty);
        const EngineerSession::Attempt a = session.signIn(QStringLiteral("alice"), kPassword);
        QCOMPARE(a.result, EngineerSession::Attempt::Failed);
        QVERIFY2(a.message.contains(QStringLiteral("imualign db user add NAME --role engineer --db ") + empty), qPrintable(a.message));
        QVERIFY(!session.signedIn());
    }

    // Five refusals in a row lock sign-in (without checking) for a while.
    void fiveRefusals_lockSignIn()
    {
        EngineerSession session(db_);
        for (int i = 0; i < EngineerSession::kMaxFailures - 1; ++i)
            QCOMPARE(session.signIn(QStringLiteral("alice"), QStringLiteral("wrong password")).result, EngineerSession::Attempt::Refused);
        QCOMPARE(session.signIn(QStringLiteral("alice"), QStringLiteral("wrong password")).result, EngineerSession::Attempt::LockedOut);
        const EngineerSession::Attempt locked = session.signIn(QStringLiteral("alice"), kPassword);
        QCOMPARE(locked.result, EngineerSession::Attempt::LockedOut);  // even the right password, until the time is up
        QVERIFY(locked.message.contains(QStringLiteral("locked")));
        QVERIFY(!session.signedIn());
        QVERIFY(!rowsOf(db_, "SELECT message FROM events WHERE kind = 'sign-in-refused' AND message LIKE '%locked%'").isEmpty());
    }
};

QTEST_MAIN(TstEngineeringView)
#include "tst_engineering_view.moc"
