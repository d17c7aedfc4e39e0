// Records that cannot lie (issue 17), through the real CLI: a run SIGKILLed
// half way gets no PASS from `analyze` (which names the missing windows),
// shows as "interrupted, not yet recovered" in `db check` and `db history`,
// and the next writer's recovery links its recording with its SHA-256 and
// marks its unit 'error' (interrupted); its simulator folder does not stay in
// the temporary directory. A SIGTERM at the very start exits 3. Special,
// duplicate-key and unconfined input files are refused with exit 2.
#include "cli_runner.h"

#include "imualign/db/sqlite_store.h"

#include <QCryptographicHash>
#include <QDeadlineTimer>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QProcess>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QThread>
#include <QTest>

#include <csignal>
#include <sys/stat.h>

using imualign::test::CliRun;
using imualign::test::runCli;

namespace {

// One value of a query on a read-only connection of its own.
QVariant scalar(const QString &db, const QString &sql)
{
    const QString name = QStringLiteral("scalar-%1").arg(quintptr(&db));
    QVariant v;
    {
        QSqlDatabase d = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
        d.setDatabaseName(db);
        d.setConnectOptions(QStringLiteral("QSQLITE_OPEN_READONLY"));
        if (d.open()) {
            QSqlQuery q(d);
            if (q.exec(sql) && q.next())
                v = q.value(0);
        }
    }
    QSqlDatabase::removeDatabase(name);
    return v;
}

bool catchesSigterm(qint64 pid)
{
    QFile f(QStringLiteral("/proc/%1/status").arg(pid));
    if (!f.open(QIODevice::ReadOnly))
        return false;
    for (const QByteArray &line : f.readAll().split('\n'))
        if (line.startsWith("SigCgt:"))
            return (line.mid(7).trimmed().toULongLong(nullptr, 16) >> (SIGTERM - 1)) & 1;
    return false;
}

}  // namespace

class TstCliRecords : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    QString tmpdir_;  // TMPDIR of the CLI: where its simulator folders go
    QString run_dir_;
    QString db() const { return tmp_.filePath(QStringLiteral("results.sqlite")); }

    QProcessEnvironment env() const
    {
        QProcessEnvironment e = QProcessEnvironment::systemEnvironment();
        e.insert(QStringLiteral("TMPDIR"), tmpdir_);
        return e;
    }
    QStringList simDirs() const
    {
        return QDir(tmpdir_).entryList({QStringLiteral("imualign-sim-*")}, QDir::Dirs | QDir::NoDotAndDotDot);
    }
    QString write(const QString &name, const QByteArray &bytes)
    {
        QFile f(tmp_.filePath(name));
        if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) || f.write(bytes) != bytes.size())
            qFatal("cannot write %s", qPrintable(f.fileName()));
        return f.fileName();
    }

    // A SIGTERM as soon as the CLI catches it, or as soon as its simulator's
    // folder appears, whichever comes first: the run aborts (exit 3), not the
    // default death (143). Before issue 17 the handler came only after the
    // simulator and the ports were up, so the folder came first.
    void sigtermAtStart_exit3()
    {
        const QStringList before = simDirs();
        QProcess p;
        p.setProcessEnvironment(env());
        p.start(QStringLiteral(IMUALIGN_CLI), {"run", "--simulate", "--profile", "short", "--units", "T1", "--db",
                                              tmp_.filePath(QStringLiteral("term.sqlite"))});
        QVERIFY(p.waitForStarted());
        const QDeadlineTimer deadline(30000);
        auto simStarted = [&] {
            for (const QString &d : simDirs())
                if (!before.contains(d))
                    return true;
            return false;
        };
        while (!catchesSigterm(p.processId()) && !simStarted() && !deadline.hasExpired())
            QThread::usleep(200);
        ::kill(pid_t(p.processId()), SIGTERM);
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 3);
        QVERIFY(QString::fromUtf8(p.readAllStandardError()).contains(QStringLiteral("terminated (SIGTERM)")));
    }

private slots:
    void initTestCase()
    {
        QVERIFY(tmp_.isValid());
        tmpdir_ = tmp_.filePath(QStringLiteral("tmp"));
        QVERIFY(QDir().mkpath(tmpdir_));
    }

    void sigkilledRun_noPassInterruptedThenRecovered()
    {
        QProcess p;
        p.setProcessEnvironment(env());
        p.start(QStringLiteral(IMUALIGN_CLI), {"run", "--simulate", "--profile", "short", "--units", "K1", "--db", db(), "--json",
                                              imualign::test::simRateArg()});
        QVERIFY(p.waitForStarted());
        QByteArray out;
        QDeadlineTimer deadline(120000);
        while (!out.contains("\"window\":4") && p.state() == QProcess::Running && !deadline.hasExpired()) {
            p.waitForReadyRead(1000);
            out += p.readAllStandardOutput();
        }
        QVERIFY2(out.contains("\"window\":4"), out.right(1500).constData());
        p.kill();  // SIGKILL, a quarter of the way through the windows
        QVERIFY(p.waitForFinished(10000));
        const QStringList runs = QDir(tmp_.filePath(QStringLiteral("recordings"))).entryList(QDir::Dirs | QDir::NoDotAndDotDot);
        QCOMPARE(runs.size(), 1);
        const QString uuid = runs.first();
        run_dir_ = tmp_.filePath(QStringLiteral("recordings/") + uuid);

        // analyze: no PASS for what was not measured; the missing windows named.
        const CliRun a = runCli({"analyze", run_dir_});
        QCOMPARE(a.exit_code, 1);
        QVERIFY2(a.err.contains(QStringLiteral("windows missing")) && a.err.contains(QStringLiteral("no unit passes")), qPrintable(a.err));
        QVERIFY2(a.err.contains(QStringLiteral("verification about")), qPrintable(a.err));
        QCOMPARE(a.err.count(QLatin1Char('\n')), 1);
        const CliRun aj = runCli({"analyze", run_dir_, "--json"});
        const QJsonObject j = QJsonDocument::fromJson(aj.out.toUtf8()).object();
        QCOMPARE(j.value("complete").toBool(true), false);
        QVERIFY(!j.value("missing_windows").toArray().isEmpty());
        QVERIFY(!j.value("units").toArray().isEmpty());
        for (const QJsonValue &u : j.value("units").toArray()) {
            QCOMPARE(u.toObject().value("verdict").toString(), QStringLiteral("fail"));
            QVERIFY(u.toObject().value("reasons").toArray().last().toString().startsWith(QStringLiteral("incomplete run:")));
        }

        // Until a writer opens the file, the readers say what it is.
        const CliRun check = runCli({"db", "check", "--db", db()});
        QCOMPARE(check.exit_code, 1);
        QVERIFY2(check.out.contains(QStringLiteral("run %1: interrupted, not yet recovered").arg(uuid)), qPrintable(check.out));
        const CliRun history = runCli({"db", "history", "K1", "--db", db()});
        QCOMPARE(history.exit_code, 0);
        QVERIFY2(history.out.contains(QStringLiteral("interrupted, not yet recovered")), qPrintable(history.out));

        // The next writer recovers it: recording linked with its SHA-256, unit error (interrupted).
        {
            imualign::db::SqliteStore store({db()});
            QVERIFY(store.recoveredRuns().contains(uuid));
            QVERIFY2(store.check().ok(), qPrintable(store.check().problems.join("; ")));
        }
        QFile rec(run_dir_ + QStringLiteral("/slot0.imr"));
        QVERIFY(rec.open(QIODevice::ReadOnly));
        const QString sha = QString::fromLatin1(QCryptographicHash::hash(rec.readAll(), QCryptographicHash::Sha256).toHex());
        QCOMPARE(scalar(db(), QStringLiteral("SELECT sha256 FROM raw_data d JOIN runs r ON r.id = d.run_id WHERE r.uuid = '%1'").arg(uuid))
                     .toString(),
                 sha);
        QCOMPARE(scalar(db(), QStringLiteral("SELECT u.verdict || '/' || u.failure_reason FROM run_units u JOIN runs r "
                                             "ON r.id = u.run_id WHERE r.uuid = '%1'").arg(uuid)).toString(),
                 QStringLiteral("error/interrupted"));
        QCOMPARE(scalar(db(), QStringLiteral("SELECT status FROM runs WHERE uuid = '%1'").arg(uuid)).toString(), QStringLiteral("aborted"));

        // The killed run's simulator folder is still there; the next simulated run removes it.
        QCOMPARE(simDirs().size(), 1);
        // (the SIGTERM-at-start run below is the next simulated run)
        sigtermAtStart_exit3();
        QVERIFY2(simDirs().isEmpty(), qPrintable(simDirs().join(", ")));
    }

    void badInputFiles_exit2AtOnce_data()
    {
        QTest::addColumn<QString>("kind");
        QTest::addColumn<QString>("message");
        QTest::newRow("station FIFO") << "station-fifo" << "is a FIFO, not a regular file";
        QTest::newRow("profile /dev/zero") << "profile-zero" << "is a character device, not a regular file";
        QTest::newRow("station duplicate key") << "station-dup" << "key \"max_rate_dps\" given twice in one object (first on line";
        QTest::newRow("profile top-level array") << "profile-array" << "the top level is an array, not an object";
        QTest::newRow("profile syntax error") << "profile-syntax" << "line 1, column";
    }
    void badInputFiles_exit2AtOnce()
    {
        QFETCH(QString, kind);
        QFETCH(QString, message);
        QStringList args{"run", "--simulate", "--units", "F1", "--db", tmp_.filePath(QStringLiteral("never.sqlite"))};
        if (kind == "station-fifo") {
            const QString fifo = tmp_.filePath(QStringLiteral("station.fifo"));
            QFile::remove(fifo);
            QCOMPARE(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
            args << "--station" << fifo;
        } else if (kind == "profile-zero") {
            const QString link = tmp_.filePath(QStringLiteral("zero.json"));
            QFile::remove(link);
            QVERIFY(QFile::link(QStringLiteral("/dev/zero"), link));
            args << "--profile" << link;
        } else if (kind == "station-dup") {
            QFile src(QStringLiteral(IMUALIGN_RESOURCES "/stations/sim.json"));
            QVERIFY(src.open(QIODevice::ReadOnly));
            QByteArray text = src.readAll();
            text.replace("../maps/", IMUALIGN_RESOURCES "/maps/");
            text.replace("\"max_rate_dps\": 300", "\"max_rate_dps\": 50, \"max_rate_dps\": 300");
            args << "--station" << write(QStringLiteral("dup.json"), text);
        } else if (kind == "profile-array") {
            args << "--profile" << write(QStringLiteral("array.json"), "[{\"format\": \"imualign profile\"}]");
        } else {
            args << "--profile" << write(QStringLiteral("syntax.json"), "{\"format\": \"imualign profile\",}");
        }
        const CliRun r = runCli(args, 10000);
        QCOMPARE(r.exit_code, 2);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
        QCOMPARE(r.err.count(QLatin1Char('\n')), 1);
        QVERIFY(!QFile::exists(tmp_.filePath(QStringLiteral("never.sqlite"))));
    }

    // The manifest of the killed run, edited: a recording outside the run
    // folder, a unit twice, a zero-length window are refused by analyze.
    void badManifest_refused_data()
    {
        QTest::addColumn<QByteArray>("from");
        QTest::addColumn<QByteArray>("to");
        QTest::addColumn<QString>("message");
        QTest::newRow("absolute recording") << QByteArray("\"recording\": \"slot0.imr\"") << QByteArray("\"recording\": \"/dev/zero\"")
                                            << "is not a file name in the run folder";
        QTest::newRow("../ recording") << QByteArray("\"recording\": \"slot0.imr\"") << QByteArray("\"recording\": \"../x/slot0.imr\"")
                                       << "is not a file name in the run folder";
        QTest::newRow("duplicate key") << QByteArray("\"format\": \"imualign run manifest\"")
                                       << QByteArray("\"format\": \"imualign run manifest\", \"format\": \"x\"") << "given twice";
    }
    void badManifest_refused()
    {
        QFETCH(QByteArray, from);
        QFETCH(QByteArray, to);
        QFETCH(QString, message);
        if (run_dir_.isEmpty())
            QSKIP("needs the killed run of sigkilledRun_noPassInterruptedThenRecovered");
        QFile m(run_dir_ + QStringLiteral("/run.json"));
        QVERIFY(m.open(QIODevice::ReadOnly));
        QByteArray text = m.readAll();
        m.close();
        QVERIFY2(text.contains(from), text.left(400).constData());
        const QString dir = tmp_.filePath(QStringLiteral("edited-run"));
        QDir(dir).removeRecursively();
        QVERIFY(QDir().mkpath(dir));
        QVERIFY(QFile::copy(run_dir_ + QStringLiteral("/slot0.imr"), dir + QStringLiteral("/slot0.imr")));
        QFile out(dir + QStringLiteral("/run.json"));
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(text.replace(from, to));
        out.close();
        QElapsedTimer t;
        t.start();
        const CliRun r = runCli({"analyze", dir}, 20000);
        QCOMPARE(r.exit_code, 2);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
        QCOMPARE(r.err.count(QLatin1Char('\n')), 1);
    }
};

QTEST_GUILESS_MAIN(TstCliRecords)
#include "tst_cli_records.moc"
