// imualign report: certificates and run reports of a real simulated run
// (imualign run --simulate over the real transports, one unit out of spec),
// read back with pdftotext and compared with the database as `db export` and
// SQL give it; the content hash; the raw recording's SHA-256 check; errors.
#include "cli_runner.h"

#include "imualign/db/sqlite_store.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRandomGenerator>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QSqlRecord>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using imualign::test::CliRun;
using imualign::test::resultEvent;
using imualign::test::runCli;
using imualign::test::pdfText;

namespace {

const QString kSimRate = imualign::test::simRateArg();


int pdfPages(const QString &pdf)
{
    QProcess p;
    p.start(QStringLiteral("pdfinfo"), {pdf});
    if (!p.waitForFinished(60000))
        return -1;
    const QString out = QString::fromUtf8(p.readAllStandardOutput());
    const QRegularExpressionMatch m = QRegularExpression(QStringLiteral("Pages:\\s+(\\d+)")).match(out);
    return m.hasMatch() ? m.captured(1).toInt() : -1;
}

QString pageSize(const QString &pdf)
{
    QProcess p;
    p.start(QStringLiteral("pdfinfo"), {pdf});
    p.waitForFinished(60000);
    const QRegularExpressionMatch m =
        QRegularExpression(QStringLiteral("Page size:\\s+([0-9.]+) x ([0-9.]+) pts")).match(QString::fromUtf8(p.readAllStandardOutput()));
    return m.hasMatch() ? QStringLiteral("%1x%2").arg(qRound(m.captured(1).toDouble())).arg(qRound(m.captured(2).toDouble())) : QString();
}

QList<QVariantList> rows(const QString &db, const QString &sql, const QVariantList &binds)
{
    const QString name = QStringLiteral("rows-%1").arg(QRandomGenerator::global()->generate());
    QList<QVariantList> out;
    {
        QSqlDatabase d = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
        d.setDatabaseName(db);
        d.setConnectOptions(QStringLiteral("QSQLITE_OPEN_READONLY"));
        if (d.open()) {
            QSqlQuery q(d);
            q.prepare(sql);
            for (const QVariant &b : binds)
                q.addBindValue(b);
            if (q.exec())
                while (q.next()) {
                    QVariantList r;
                    for (int i = 0; i < q.record().count(); ++i)
                        r << q.value(i);
                    out << r;
                }
        }
    }
    QSqlDatabase::removeDatabase(name);
    return out;
}

QString f6(double v) { return QString::number(v, 'f', 6); }

}  // namespace

class TstCliReport : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    QString uuid_;
    QJsonObject result_;
    QString db() const { return tmp_.filePath(QStringLiteral("results.sqlite")); }
    QString out(const QString &name) const { return tmp_.filePath(name); }

private slots:
    void initTestCase()
    {
        QVERIFY2(!QStandardPaths::findExecutable(QStringLiteral("pdftotext")).isEmpty(),
                 "pdftotext is missing: scripts/setup installs poppler-utils");
        // Slot 1 out of spec: one certificate says PASS, one FAIL; the run is failed (exit 1).
        const CliRun r = runCli({"run", "--simulate", "--seed", "7", "--profile", "short", "--units", "R-001,R-002,R-003", "--db", db(),
                                 "--json", "--operator", "inspector", "--sim-arg=--imu-misalign=1:4", kSimRate},
                                240000);
        QVERIFY2(r.exit_code == 1, qPrintable(r.err + r.out.right(1500)));
        result_ = resultEvent(r.out);
        uuid_ = result_.value("run_uuid").toString();
        QVERIFY(!uuid_.isEmpty());
        const QJsonArray units = result_.value("units").toArray();
        QCOMPARE(units.size(), 3);
        QCOMPARE(units[0].toObject().value("verdict").toString(), QStringLiteral("pass"));
        QCOMPARE(units[1].toObject().value("verdict").toString(), QStringLiteral("fail"));
    }

    void passingUnit_certificateShowsWhatDbExportHolds_data()
    {
        QTest::addColumn<QString>("page");
        QTest::addColumn<QString>("size");
        QTest::newRow("a4") << "a4" << "595x842";
        QTest::newRow("letter") << "letter" << "612x792";
    }
    void passingUnit_certificateShowsWhatDbExportHolds()
    {
        QFETCH(QString, page);
        QFETCH(QString, size);
        const QString pdf = out(QStringLiteral("R-001-%1.pdf").arg(page));
        const CliRun r = runCli({"report", "unit", "R-001", "--db", db(), "--out", pdf, "--page", page, "--json"}, 120000);
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        QVERIFY(r.err.isEmpty());
        const QJsonObject rep = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(rep.value("run_uuid").toString(), uuid_);  // the latest run, without --run
        QCOMPARE(rep.value("verdict").toString(), QStringLiteral("pass"));
        QVERIFY(rep.value("allan_plot").toBool());
        QVERIFY(rep.value("raw_data").toString().contains("verified"));
        QCOMPARE(pageSize(pdf), size);
        QCOMPARE(pdfPages(pdf), rep.value("pages").toInt());
        // Vector pages: no raster image anywhere (pdfimages lists only its two header lines).
        QProcess images;
        images.start(QStringLiteral("pdfimages"), {QStringLiteral("-list"), pdf});
        QVERIFY(images.waitForFinished(60000));
        QCOMPARE(QString::fromUtf8(images.readAllStandardOutput()).split(QLatin1Char('\n'), Qt::SkipEmptyParts).size(), 2);

        // The content hash is the SHA-256 of the canonical text it came with.
        const QString canonical = rep.value("canonical_text").toString();
        const QString hash = rep.value("content_sha256").toString();
        QCOMPARE(QString::fromLatin1(QCryptographicHash::hash(canonical.toUtf8(), QCryptographicHash::Sha256).toHex()), hash);

        const CliRun e = runCli({"db", "export", "R-001", "--json", "--db", db()});
        QCOMPARE(e.exit_code, 0);
        const QJsonObject x = QJsonDocument::fromJson(e.out.toUtf8()).object();
        QCOMPARE(x.value("run_uuid").toString(), uuid_);

        const QString text = pdfText(pdf);
        QVERIFY2(!text.isEmpty(), "pdftotext gave no text");
        QVERIFY(text.contains(QStringLiteral("R-001")));
        QVERIFY(text.contains(QStringLiteral("PASS")));
        QVERIFY(!text.contains(QStringLiteral("FAIL")));
        QVERIFY(text.contains(uuid_));
        QVERIFY(text.contains(hash));
        QVERIFY(text.contains(x.value("chain_hash").toString()));
        QVERIFY(text.contains(QStringLiteral("k = 2")));
        QVERIFY(text.contains(QStringLiteral("inspector")));
        // The unit's own verdict, not the run's (R-002 failed, so the run did):
        // the other units are not the customer's business.
        QVERIFY2(!text.contains(QStringLiteral("Run status")) && !text.contains(QStringLiteral("failed")), qPrintable(text.left(3000)));
        QVERIFY(text.contains(QRegularExpression(QStringLiteral("Unit verdict\\s+PASS"))));
        QVERIFY(text.contains(QStringLiteral("Calibrated by: inspector (operator)")));  // a name apart from the role: both, once
        QVERIFY(!text.contains(QStringLiteral("differs")));  // the engineering note belongs in the run report
        QVERIFY(text.contains(QStringLiteral("slot 1 of")));
        QVERIFY(text.contains(QStringLiteral("model 0x")));  // the rate table's identity event
        QVERIFY(text.contains(QStringLiteral("Page 1 of")));
        for (const char *key : {"M", "Minv", "M_u"}) {
            const QJsonArray m = x.value(QLatin1String(key)).toArray();
            QCOMPARE(m.size(), 3);
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) {
                    const double v = m[i].toArray()[j].toDouble();
                    // M and M^-1 as printed; M_u appears as U = 2 u.
                    const QString printed = f6(QLatin1String(key) == QLatin1String("M_u") ? 2 * v : v);
                    QVERIFY2(text.contains(printed), qPrintable(QStringLiteral("%1(%2,%3) = %4 not on the page").arg(key).arg(i).arg(j).arg(printed)));
                    // and exactly, in the canonical text the hash covers
                    const QString ck = QStringLiteral("%1%2%3=").arg(QLatin1String(key) == QLatin1String("M") ? "m" : QLatin1String(key) == QLatin1String("Minv") ? "minv" : "m_u").arg(i + 1).arg(j + 1);
                    // (v2: every value a JSON string, docs/records.md)
                    QVERIFY(canonical.contains(ck + QLatin1Char('"') + QString::number(v, 'g', 17) + QStringLiteral("\"\n")));
                }
        }
        const QJsonObject angles = x.value("misalignment_deg").toObject();
        QVERIFY(!angles.isEmpty());
        for (const QString &k : angles.keys())
            QVERIFY2(text.contains(QString::number(angles.value(k).toDouble(), 'f', 4)), qPrintable(k));
    }

    void failingUnit_certificateSaysFailWithTheReason()
    {
        const QString pdf = out(QStringLiteral("R-002.pdf"));
        const CliRun r = runCli({"report", "unit", "R-002", "--run", uuid_, "--db", db(), "--out", pdf}, 120000);
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        QVERIFY(r.out.contains(QStringLiteral("FAIL")));
        // The failed unit has no passing matrix to export: read the stored values directly.
        const auto res = rows(db(), "SELECT m11, m12, m13, m21, m22, m23, m31, m32, m33, u.verdict, u.failure_reason FROM results res "
                                    "JOIN runs r ON r.id = res.run_id JOIN run_units u ON u.run_id = res.run_id AND u.slot = res.slot "
                                    "WHERE r.uuid = ? AND u.serial = 'R-002'", {uuid_});
        QCOMPARE(res.size(), 1);
        QCOMPARE(res[0][9].toString(), QStringLiteral("fail"));
        const QString text = pdfText(pdf);
        QVERIFY(text.contains(QStringLiteral("R-002")));
        QVERIFY(text.contains(QStringLiteral("FAIL")));
        QVERIFY(!text.contains(QStringLiteral("Verdict: PASS")));
        QVERIFY(text.contains(QStringLiteral("out of spec")));
        for (int k = 0; k < 9; ++k)
            QVERIFY2(text.contains(f6(res[0][k].toDouble())), qPrintable(f6(res[0][k].toDouble())));
    }

    void runReport_listsUnitsTimelineEventsAndFrames()
    {
        const QString pdf = out(QStringLiteral("run.pdf"));
        const CliRun r = runCli({"report", "run", uuid_, "--db", db(), "--out", pdf, "--json"}, 120000);
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        const QJsonObject rep = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(rep.value("status").toString(), QStringLiteral("failed"));
        QCOMPARE(rep.value("units").toInt(), 3);
        const QString text = pdfText(pdf);
        QVERIFY(text.contains(uuid_));
        QVERIFY(text.contains(QStringLiteral("FAILED")));
        for (const char *s : {"R-001", "R-002", "R-003"})
            QVERIFY(text.contains(QLatin1String(s)));
        QCOMPARE(text.count(QRegularExpression(QStringLiteral("\\bPASS\\b"))), 2);
        QVERIFY(text.count(QRegularExpression(QStringLiteral("\\bFAIL\\b"))) >= 1);
        // No ligature glyphs: "fi" in "verification" and "Profile" extracts (and searches) as written.
        QVERIFY(!text.contains(QRegularExpression(QStringLiteral("[\\x{FB00}-\\x{FB06}]"))));
        QVERIFY(text.contains(QStringLiteral("Profile settle criterion")));
        QVERIFY(text.contains(QStringLiteral("Step timeline")));
        QVERIFY(text.contains(QStringLiteral("SIMULATED STATION (seed 7): every unit of this run comes from the simulator")));
        QVERIFY(text.contains(QStringLiteral("verification")));
        QVERIFY(text.contains(QStringLiteral("prompt")));
        QVERIFY(text.contains(QStringLiteral("mounted")));
        QVERIFY(text.contains(QStringLiteral("table-identity")));
        QVERIFY(text.contains(QStringLiteral("Dropped")));
        // 1 static capture + 18 windows of the short profile, each a timeline row.
        const auto steps = rows(db(), "SELECT COUNT(DISTINCT seq) FROM steps s JOIN runs r ON r.id = s.run_id WHERE r.uuid = ?", {uuid_});
        QCOMPARE(steps[0][0].toInt(), 19);
        const auto windows = rows(db(), "SELECT seq, window_s FROM steps s JOIN runs r ON r.id = s.run_id WHERE r.uuid = ? AND slot = 0 ORDER BY seq", {uuid_});
        for (const QVariantList &w : windows)
            QVERIFY2(text.contains(QString::number(w[1].toDouble(), 'f', 3)), qPrintable(w[0].toString()));
    }

    void rawRecording_changedOrMissing_isSaidOnThePage()
    {
        const auto raw = rows(db(), "SELECT path, sha256 FROM raw_data d JOIN runs r ON r.id = d.run_id WHERE r.uuid = ? AND slot = 2", {uuid_});
        QCOMPARE(raw.size(), 1);
        const QString path = raw[0][0].toString();
        QFile f(path);
        QVERIFY(f.open(QIODevice::Append));
        QVERIFY(f.write("x", 1) == 1);
        f.close();
        const QString pdf = out(QStringLiteral("R-003-tampered.pdf"));
        CliRun r = runCli({"report", "unit", "R-003", "--db", db(), "--out", pdf, "--json"}, 120000);
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        QJsonObject rep = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QVERIFY(!rep.value("allan_plot").toBool());
        QString text = pdfText(pdf);
        QVERIFY(text.contains(QStringLiteral("does NOT match the database")));
        QVERIFY(text.contains(QStringLiteral("No Allan deviation plot")));
        const QString hash_tampered = rep.value("content_sha256").toString();

        QVERIFY(QFile::rename(path, path + QStringLiteral(".moved")));
        r = runCli({"report", "unit", "R-003", "--db", db(), "--out", pdf, "--json"}, 120000);
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        rep = QJsonDocument::fromJson(r.out.toUtf8()).object();
        text = pdfText(pdf);
        QVERIFY(text.contains(QStringLiteral("is missing")));
        // The content hash is the database record's: the file's state does not change it.
        QCOMPARE(rep.value("content_sha256").toString(), hash_tampered);
    }

    void runningRun_reportedButNotCertified_thenAbortedCertifiedAsError()
    {
        // A run that has begun and not finished (this process is its live writer).
        const QString path = tmp_.filePath(QStringLiteral("running.sqlite"));
        QString uuid;
        {
            imualign::db::SqliteOptions so;
            so.path = path;
            imualign::db::SqliteStore store(so);
            imualign::db::RunHeader h;
            h.station_id = QStringLiteral("st-9");
            h.fixture_id = QStringLiteral("fx-1");
            h.operator_name = QStringLiteral("nightshift");
            h.software_version = QStringLiteral("0.1.0");
            h.source_revision = QStringLiteral("test");
            h.profile_name = QStringLiteral("short");
            h.profile_version = QStringLiteral("1");
            h.profile_sha256 = QString(64, QLatin1Char('a'));
            h.limits_version = QStringLiteral("L1");
            h.station_config_sha256 = QString(64, QLatin1Char('b'));
            h.units.push_back({0, QStringLiteral("RUN-1"), {}, {}});
            uuid = store.beginRun(h);
        }
        CliRun r = runCli({"report", "unit", "RUN-1", "--run", uuid, "--db", path, "--out", out(QStringLiteral("running-unit.pdf"))});
        QCOMPARE(r.exit_code, 2);
        QVERIFY(r.err.contains(QStringLiteral("still running")));
        QVERIFY(!QFile::exists(out(QStringLiteral("running-unit.pdf"))));
        r = runCli({"report", "unit", "RUN-1", "--db", path, "--out", out(QStringLiteral("running-unit.pdf"))});
        QCOMPARE(r.exit_code, 2);
        QVERIFY(r.err.contains(QStringLiteral("no finished run")));
        const QString pdf = out(QStringLiteral("running-run.pdf"));
        r = runCli({"report", "run", uuid, "--db", path, "--out", pdf}, 60000);
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        const QString text = pdfText(pdf);
        QVERIFY(text.contains(QStringLiteral("RUNNING")));
        QVERIFY(text.contains(QStringLiteral("RUN-1")));
        QVERIFY(text.contains(QStringLiteral("nightshift")));
        QVERIFY(text.contains(QStringLiteral("not recorded for this run")));  // no table identity yet

        // Aborted with the unit in error and no matrix: the certificate says so, and has no plot.
        {
            imualign::db::SqliteOptions so;
            so.path = path;
            imualign::db::SqliteStore store(so);
            imualign::db::RunOutcome o;
            o.status = imualign::db::RunStatus::Aborted;
            o.failure_codes = QStringList{QStringLiteral("estop")};
            o.failure_message = QStringLiteral("e-stop pressed");
            imualign::db::UnitResult u;
            u.slot = 0;
            u.verdict = imualign::db::Verdict::Error;
            u.failure_reason = QStringLiteral("e-stop pressed");
            u.has_matrix = false;
            o.units.push_back(u);
            store.finishRun(uuid, o);
        }
        const QString cert = out(QStringLiteral("aborted-unit.pdf"));
        r = runCli({"report", "unit", "RUN-1", "--db", path, "--out", cert, "--json"}, 60000);
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        QCOMPARE(QJsonDocument::fromJson(r.out.toUtf8()).object().value("verdict").toString(), QStringLiteral("error"));
        const QString ctext = pdfText(cert);
        QVERIFY(ctext.contains(QStringLiteral("ERROR")));
        QVERIFY(ctext.contains(QStringLiteral("No response matrix was determined")));
        QVERIFY(ctext.contains(QStringLiteral("e-stop pressed")));
        QVERIFY(ctext.contains(QStringLiteral("No Allan deviation plot: the database holds no raw recording")));
        QVERIFY(!ctext.contains(QStringLiteral("PASS")));
    }

    void errors_documentedExitCodesAndNothingWritten()
    {
        const QString existing = out(QStringLiteral("keep.pdf"));
        {
            QFile f(existing);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("previous");
        }
        auto unchanged = [&] {
            QFile f(existing);
            return f.open(QIODevice::ReadOnly) && f.readAll() == "previous";
        };
        // A run that does not exist.
        CliRun r = runCli({"report", "run", "00000000-0000-0000-0000-000000000000", "--db", db(), "--out", existing});
        QCOMPARE(r.exit_code, 2);
        QVERIFY(r.err.contains(QStringLiteral("no run '00000000-0000-0000-0000-000000000000'")));
        QVERIFY(r.out.isEmpty());
        QVERIFY(unchanged());
        r = runCli({"report", "unit", "R-001", "--run", "no-such-run", "--db", db(), "--out", existing});
        QCOMPARE(r.exit_code, 2);
        QVERIFY(r.err.contains(QStringLiteral("no run 'no-such-run'")));
        QVERIFY(unchanged());
        // A serial that does not exist, and one that is not in the given run.
        r = runCli({"report", "unit", "NOPE-9", "--db", db(), "--out", existing});
        QCOMPARE(r.exit_code, 2);
        QVERIFY(r.err.contains(QStringLiteral("serial 'NOPE-9' has no runs")));
        r = runCli({"report", "unit", "NOPE-9", "--run", uuid_, "--db", db(), "--out", existing});
        QCOMPARE(r.exit_code, 2);
        QVERIFY(r.err.contains(QStringLiteral("not a unit of run")));
        QVERIFY(unchanged());
        // Outputs that cannot be written: a missing directory, a directory.
        r = runCli({"report", "run", uuid_, "--db", db(), "--out", tmp_.filePath(QStringLiteral("no/such/dir/x.pdf"))});
        QCOMPARE(r.exit_code, 2);
        QVERIFY(r.err.contains(QStringLiteral("--out: cannot write")));
        r = runCli({"report", "unit", "R-001", "--db", db(), "--out", tmp_.path()});
        QCOMPARE(r.exit_code, 2);
        QVERIFY(r.err.contains(QStringLiteral("--out: cannot write")));
        QVERIFY(QDir(tmp_.path()).entryList({QStringLiteral("*.pdf.*"), QStringLiteral("*.tmp")}).isEmpty());  // no temp files left
        // Bad usage.
        r = runCli({"report", "run", uuid_, "--db", db()});
        QCOMPARE(r.exit_code, 2);
        QVERIFY(r.err.contains(QStringLiteral("--out")));
        r = runCli({"report", "run", uuid_, "--db", db(), "--out", existing, "--page", "a5"});
        QCOMPARE(r.exit_code, 2);
        QVERIFY(r.err.contains(QStringLiteral("--page: 'a5'")));
        r = runCli({"report", "certificate", "R-001"});
        QCOMPARE(r.exit_code, 2);
        QVERIFY(unchanged());
        // No database: a station fault.
        r = runCli({"report", "run", uuid_, "--db", tmp_.filePath(QStringLiteral("absent.sqlite")), "--out", existing});
        QCOMPARE(r.exit_code, 3);
        QVERIFY(r.err.contains(QStringLiteral("does not exist")));
        QVERIFY(!QFile::exists(tmp_.filePath(QStringLiteral("absent.sqlite"))));
        QVERIFY(unchanged());
    }
};

QTEST_GUILESS_MAIN(TstCliReport)
#include "tst_cli_report.moc"
