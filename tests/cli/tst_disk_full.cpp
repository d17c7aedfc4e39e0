// A full disk (issue 17), on a real filesystem that fills: a tmpfs of a few
// MiB mounted in a private mount namespace (`unshare -rm`: root in CI, or an
// unprivileged user namespace elsewhere). main() re-runs this executable
// inside the namespace with the tmpfs's path in IMUALIGN_FULL_DIR.
// - The run manifest on a full disk: the write fails with the file and the
//   reason named, the previous run.json stays byte for byte, no temporary file
//   is left, and the next write after space is freed succeeds.
// - A whole simulated run whose recordings fill the disk mid-run: exit 3 with
//   one line naming the recording and "No space left on device", the
//   simulator's table confirmed stopped, the run stored as not passed, no
//   unit with an alignment to export, and run.json still a manifest that
//   `analyze` reads (and refuses to pass).
#include "cli_runner.h"

#include "imualign/devices/run_manifest.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QProcess>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QStorageInfo>
#include <QTemporaryDir>
#include <QTest>

#include <unistd.h>

using imualign::test::CliRun;
using imualign::test::runCli;
namespace dev = imualign::devices;

namespace {

QString fullDir() { return qEnvironmentVariable("IMUALIGN_FULL_DIR"); }

// Writes zeros into `path` until the filesystem refuses a single byte.
qint64 fillDisk(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Append | QIODevice::Unbuffered))
        return -1;
    const QByteArray block(64 * 1024, '\0');
    while (f.write(block) == block.size()) {
    }
    while (f.write("\0", 1) == 1) {
    }
    return f.size();
}

dev::RunManifest manifestWith(int windows)
{
    dev::RunManifest m;
    m.run_uuid = QStringLiteral("9b1f0d3e-0000-4000-8000-000000000017");
    m.station_id = QStringLiteral("DISK-FULL");
    m.started_utc = QStringLiteral("2026-12-17T02:00:00Z");
    m.profile_source = QStringLiteral("builtin:short");
    m.profile_json = QStringLiteral("{}");
    dev::ManifestUnit u;
    u.serial = QStringLiteral("F1");
    u.recording = QStringLiteral("slot0.imr");
    m.units.push_back(u);
    for (int k = 0; k < windows; ++k) {
        imualign::WindowStats w;
        w.window = k;
        w.step = k;
        w.axis = "+z";
        w.t_start_ns = 1000000000LL * k;
        w.t_end_ns = w.t_start_ns + 500000000LL;
        m.windows.push_back(w);
    }
    return m;
}

QVariant scalar(const QString &db, const QString &sql)
{
    QVariant v;
    {
        QSqlDatabase d = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("scalar"));
        d.setDatabaseName(db);
        d.setConnectOptions(QStringLiteral("QSQLITE_OPEN_READONLY"));
        if (d.open()) {
            QSqlQuery q(d);
            if (q.exec(sql) && q.next())
                v = q.value(0);
        }
    }
    QSqlDatabase::removeDatabase(QStringLiteral("scalar"));
    return v;
}

}  // namespace

class TstDiskFull : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;  // on the ordinary disk: the database, the CLI's TMPDIR

private slots:
    void initTestCase()
    {
        if (fullDir() == QLatin1String("none")) {
            if (::geteuid() == 0)
                QFAIL("running as root but `unshare -rm` + `mount -t tmpfs` failed: see the lines above");
            QSKIP("no private mount namespace here (unshare -rm failed): a full disk cannot be made without root");
        }
        QVERIFY(tmp_.isValid());
        const QStorageInfo fs(fullDir());
        QVERIFY2(fs.fileSystemType() == "tmpfs" && fs.bytesTotal() < 64LL * 1024 * 1024,
                 qPrintable(QStringLiteral("%1 is %2 of %3 bytes").arg(fullDir(), QString(fs.fileSystemType())).arg(fs.bytesTotal())));
    }

    void manifest_fullDisk_oldKeptReasonNamed()
    {
        QDir dir(fullDir());
        QVERIFY(dir.mkpath(QStringLiteral("manifest")));
        const QString path = dir.filePath(QStringLiteral("manifest/run.json"));
        QString error;
        QVERIFY2(dev::writeManifest(path, manifestWith(2), &error), qPrintable(error));
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray before = f.readAll();
        f.close();

        const QString filler = dir.filePath(QStringLiteral("filler"));
        QVERIFY(fillDisk(filler) > 0);
        QVERIFY(!dev::writeManifest(path, manifestWith(40), &error));
        QVERIFY2(error.contains(path) && error.contains(QStringLiteral("No space left on device")), qPrintable(error));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), before);
        f.close();
        QCOMPARE(QDir(dir.filePath(QStringLiteral("manifest"))).entryList(QDir::Files | QDir::Hidden), QStringList{"run.json"});
        QString read_error;
        const auto back = dev::readManifest(path, &read_error);
        QVERIFY2(back && back->windows.size() == 2, qPrintable(read_error));

        QVERIFY(QFile::remove(filler));
        QVERIFY2(dev::writeManifest(path, manifestWith(40), &error), qPrintable(error));
        QCOMPARE(dev::readManifest(path, &read_error)->windows.size(), std::size_t(40));
    }

    // The recordings fill the tmpfs a few seconds into the run.
    void run_recordingsFillDisk_exit3TableStoppedNoPass()
    {
        QDir dir(fullDir());
        QVERIFY(dir.mkpath(QStringLiteral("rec")));
        const QString filler = dir.filePath(QStringLiteral("filler2"));
        QVERIFY(fillDisk(filler) > 0);
        {   // leave ~300 KiB: the start's files fit, a few seconds of samples do not
            QFile f(filler);
            QVERIFY(f.resize(std::max<qint64>(0, f.size() - 300 * 1024)));
        }
        const QString db = tmp_.filePath(QStringLiteral("results.sqlite"));
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("TMPDIR"), tmp_.path());
        p.setProcessEnvironment(env);
        p.start(QStringLiteral(IMUALIGN_CLI), {"run", "--simulate", "--profile", "short", "--units", "F1,F2", "--db", db,
                                              "--recordings", dir.filePath(QStringLiteral("rec")), "--json",
                                              imualign::test::simRateArg()});
        QVERIFY(p.waitForFinished(240000));
        const QString out = QString::fromUtf8(p.readAllStandardOutput());
        const QString err = QString::fromUtf8(p.readAllStandardError());
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QVERIFY2(p.exitCode() == 3, qPrintable(QStringLiteral("exit %1\n%2\n%3").arg(p.exitCode()).arg(err, out.right(2000))));
        // The first write to fail names its file: a recording (slotK.imr) or the manifest (run.json).
        QVERIFY2(err.contains(QStringLiteral("No space left on device")) && err.contains(dir.filePath(QStringLiteral("rec/"))),
                 qPrintable(err));
        QVERIFY2(out.contains(QStringLiteral("\"table_stopped\":true")), qPrintable(out.right(2000)));

        // Stored as not passed; nothing to export for either unit.
        const QStringList runs = QDir(dir.filePath(QStringLiteral("rec"))).entryList(QDir::Dirs | QDir::NoDotAndDotDot);
        QCOMPARE(runs.size(), 1);
        const QString status = scalar(db, QStringLiteral("SELECT status FROM runs WHERE uuid = '%1'").arg(runs.first())).toString();
        QVERIFY2(status == QLatin1String("aborted") || status == QLatin1String("failed"), qPrintable(status));
        for (const char *serial : {"F1", "F2"})
            QCOMPARE(runCli({"db", "export", serial, "--format", "json", "--db", db}).exit_code, 1);
        QCOMPARE(runCli({"db", "check", "--db", db}).exit_code, 0);

        // run.json is whole: analyze reads it and does not pass the run.
        QVERIFY(QFile::remove(filler));
        const CliRun a = runCli({"analyze", dir.filePath(QStringLiteral("rec/") + runs.first())});
        QVERIFY2(a.exit_code == 1 || a.exit_code == 2, qPrintable(a.err));
        QVERIFY2(!a.err.contains(QStringLiteral("run.json")) || !a.err.contains(QStringLiteral("parse")), qPrintable(a.err));
    }
};

// Re-runs this test inside a private mount namespace with a 4 MiB tmpfs;
// without one (no root, no user namespaces) runs it with "none" (initTestCase
// says why).
int runInNamespace(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    const int probe = QProcess::execute(QStringLiteral("unshare"),
                                        {"-rm", "sh", "-c", "d=$(mktemp -d) && mount -t tmpfs -o size=64k probe \"$d\" && umount \"$d\"; r=$?; rmdir \"$d\"; exit $r"});
    if (probe != 0)
        return -1;
    QTemporaryDir mnt;
    QStringList args{QStringLiteral("-rm"), QStringLiteral("sh"), QStringLiteral("-c"),
                     QStringLiteral("mount -t tmpfs -o size=4m imualign-full \"$0\" && IMUALIGN_FULL_DIR=\"$0\" exec \"$@\""),
                     mnt.path()};
    args += app.arguments();
    QProcess p;
    p.setProcessChannelMode(QProcess::ForwardedChannels);
    p.start(QStringLiteral("unshare"), args);
    if (!p.waitForFinished(-1) || p.exitStatus() != QProcess::NormalExit)
        return 1;
    return p.exitCode();
}

int main(int argc, char **argv)
{
    if (qEnvironmentVariableIsEmpty("IMUALIGN_FULL_DIR")) {
        const int rc = runInNamespace(argc, argv);
        if (rc >= 0)
            return rc;
        qputenv("IMUALIGN_FULL_DIR", "none");
    }
    QCoreApplication app(argc, argv);
    TstDiskFull t;
    return QTest::qExec(&t, argc, argv);
}

#include "tst_disk_full.moc"
