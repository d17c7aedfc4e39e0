// Hostile text end to end (issue 17): one simulated run whose serials, station
// id and operator are built to break exports (a spreadsheet formula, a C
// comment that closes and injects a function, a directive, a trigraph and a
// trailing backslash, quotes, markup, non-ASCII; bidirectional controls are
// refused at the door, tst_records), then every
// export and report of that run, each read back by a reader we did not write:
// Python's json and csv modules, gcc (compile the firmware header, run a
// program that prints its string literals, list its symbols), pdftotext.
#include "cli_runner.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

using imualign::test::CliRun;
using imualign::test::runCli;

namespace {

const QStringList kSerials = {
    QStringLiteral("=cmd|' /C calc'!A0"),
    QStringLiteral("Z */ int pwned(void) { return 42; } /*"),
    QStringLiteral("X */ #include \"/etc/passwd\" /* ?" "?= \\"),
    QStringLiteral("q\"uote <b>&amp; \u00DCn\u00EF \u20AC"),
};
const QString kStation = QStringLiteral("ST */ #define MINV 0 /* \"x\"");
const QString kOperator = QStringLiteral("O'Brien\"; DROP TABLE runs; -- <script>");

// The C identifier part the header uses for a serial (docs/formats.md):
// letters and digits upper-cased, everything else '_'.
QString idPart(const QString &s)
{
    QString id;
    for (const QChar c : s)
        id += (c.unicode() < 128 && c.isLetterOrNumber()) ? c.toUpper() : QLatin1Char('_');
    return id;
}

struct Proc {
    int code = -1;
    QByteArray out, err;
};

Proc run(const QString &program, const QStringList &args, const QByteArray &input = {})
{
    QProcess p;
    p.start(program, args);
    Proc r;
    if (!p.waitForStarted())
        return r;
    p.write(input);
    p.closeWriteChannel();
    if (!p.waitForFinished(60000))
        p.kill();
    p.waitForFinished();
    r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

}  // namespace

class TstCliHostile : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    QString db_, uuid_, run_dir_;

    QString file(const QString &name) const { return tmp_.filePath(name); }
    void writeFile(const QString &name, const QByteArray &bytes)
    {
        QFile f(file(name));
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(bytes) == bytes.size());
    }
    QByteArray exported(const QString &serial, const char *format)
    {
        const CliRun r = runCli({"db", "export", serial, "--format", QString::fromLatin1(format), "--db", db_});
        if (r.exit_code != 0)
            qWarning("db export %s %s: exit %d: %s", qPrintable(serial), format, r.exit_code, qPrintable(r.err));
        return r.out.toUtf8();
    }

private slots:
    void initTestCase()
    {
        QVERIFY(tmp_.isValid());
        db_ = file(QStringLiteral("results.sqlite"));
        QFile base(QStringLiteral(IMUALIGN_RESOURCES "/stations/sim.json"));
        QVERIFY(base.open(QIODevice::ReadOnly));
        QJsonObject st = QJsonDocument::fromJson(base.readAll()).object();
        st["id"] = kStation;
        st["database"] = QJsonObject{{"serial_pattern", ".{1,256}"}};
        QJsonObject table = st["table"].toObject();
        table["register_map"] = QStringLiteral(IMUALIGN_RESOURCES "/maps/imualign-sim.json");
        st["table"] = table;
        writeFile(QStringLiteral("station.json"), QJsonDocument(st).toJson());

        const CliRun r = runCli({"run", "--simulate", "--station", file(QStringLiteral("station.json")), "--profile", "short",
                                 "--units", kSerials.join(QLatin1Char(',')), "--operator", kOperator, "--db", db_,
                                 "--recordings", file(QStringLiteral("rec")), "--json", imualign::test::simRateArg()},
                                300000);
        const QJsonObject result = imualign::test::resultEvent(r.out);
        QVERIFY2(r.exit_code == 0 && result.value("status").toString() == QLatin1String("passed"),
                 qPrintable(QStringLiteral("exit %1: %2\n%3").arg(r.exit_code).arg(r.err, r.out.right(3000))));
        uuid_ = result.value("run_uuid").toString();
        run_dir_ = result.value("recordings").toString();
        const QJsonArray units = result.value("units").toArray();
        QCOMPARE(units.size(), kSerials.size());
        for (int k = 0; k < units.size(); ++k)
            QCOMPARE(units[k].toObject().value("serial").toString(), kSerials[k]);
    }

    void jsonExport_exactTexts()
    {
        for (const QString &s : kSerials) {
            QJsonParseError e;
            const QJsonObject o = QJsonDocument::fromJson(exported(s, "json"), &e).object();
            QVERIFY2(e.error == QJsonParseError::NoError, qPrintable(e.errorString()));
            QCOMPARE(o.value("serial").toString(), s);
            QCOMPARE(o.value("station_id").toString(), kStation);
            QCOMPARE(o.value("run_uuid").toString(), uuid_);
        }
    }

    // Python's csv module reads one header and one row; the serial cell is the
    // serial, with a leading apostrophe where a spreadsheet would see a formula.
    void csvExport_pythonReadsOneRowNoFormula()
    {
        const char *reader =
            "import csv, json, sys\n"
            "rows = list(csv.reader(sys.stdin))\n"
            "print(json.dumps({'rows': len(rows), 'serial': rows[1][rows[0].index('serial')],\n"
            "                  'formula': [c for c in rows[1] if c[:1] in '=+@' or (c[:1] == '-' and not c[1:2].isdigit())]}))\n";
        for (const QString &s : kSerials) {
            const Proc p = run(QStringLiteral("python3"), {"-c", QString::fromLatin1(reader)}, exported(s, "csv"));
            QVERIFY2(p.code == 0, p.err.constData());
            const QJsonObject o = QJsonDocument::fromJson(p.out).object();
            QCOMPARE(o.value("rows").toInt(), 2);
            QCOMPARE(o.value("serial").toString(), s.startsWith(QLatin1Char('=')) ? QLatin1Char('\'') + s : s);
            QVERIFY2(o.value("formula").toArray().isEmpty(), p.out.constData());
        }
    }

    // gcc compiles each header; a program prints its string literals, which
    // are the exact texts; the object defines no function; no directive ran.
    void cHeader_gccCompilesExactLiteralsNoCode()
    {
        for (int k = 0; k < kSerials.size(); ++k) {
            const QString &s = kSerials[k];
            const QString id = idPart(s);
            writeFile(QStringLiteral("unit%1.h").arg(k), exported(s, "c-header"));
            writeFile(QStringLiteral("main%1.c").arg(k),
                      QStringLiteral("#include <stdio.h>\n#include \"unit%1.h\"\n"
                                     "int main(void) { fputs(IMUALIGN_%2_SERIAL, stdout); putchar('\\n'); fputs(IMUALIGN_%2_STATION, stdout);"
                                     " printf(\"\\n%.17g\\n\", IMUALIGN_%2_MINV[0][0] + IMUALIGN_%2_BIAS_DPS[0]); return 0; }\n")
                          .arg(k)
                          .arg(id)
                          .toUtf8());
            const QString exe = file(QStringLiteral("main%1").arg(k));
            const Proc cc = run(QStringLiteral("gcc"), {"-std=c99", "-Wall", "-Werror", "-Wno-unused-const-variable",
                                                        file(QStringLiteral("main%1.c").arg(k)), "-o", exe});
            QVERIFY2(cc.code == 0, cc.err.constData());
            const Proc out = run(exe, {});
            QCOMPARE(out.code, 0);
            const QList<QByteArray> lines = out.out.split('\n');
            QCOMPARE(QString::fromUtf8(lines.value(0)), s);
            QCOMPARE(QString::fromUtf8(lines.value(1)), kStation);

            // The header alone: no function defined, no directive from the text.
            const Proc obj = run(QStringLiteral("gcc"), {"-x", "c", "-c", file(QStringLiteral("unit%1.h").arg(k)), "-o",
                                                         file(QStringLiteral("unit%1.o").arg(k))});
            QVERIFY2(obj.code == 0, obj.err.constData());
            const Proc nm = run(QStringLiteral("nm"), {file(QStringLiteral("unit%1.o").arg(k))});
            QVERIFY2(!nm.out.contains(" T ") && !nm.out.contains(" t ") && !nm.out.contains("pwned"), nm.out.constData());
            const Proc pre = run(QStringLiteral("gcc"), {"-E", "-P", "-x", "c", file(QStringLiteral("unit%1.h").arg(k))});
            QVERIFY2(pre.code == 0 && !pre.out.contains("root:") && !pre.out.contains("int pwned"), pre.out.constData());
        }
    }

    void history_jsonExactAndTextOneLinePerRun()
    {
        for (const QString &s : kSerials) {
            const CliRun j = runCli({"db", "history", s, "--db", db_, "--json"});
            QCOMPARE(j.exit_code, 0);
            const QJsonObject o = QJsonDocument::fromJson(j.out.toUtf8()).object();
            QCOMPARE(o.value("serial").toString(), s);
            const QJsonArray runs = o.value("runs").toArray();
            QCOMPARE(runs.size(), 1);
            QCOMPARE(runs[0].toObject().value("run_uuid").toString(), uuid_);
            QCOMPARE(runs[0].toObject().value("station_id").toString(), kStation);
            QCOMPARE(runs[0].toObject().value("operator").toString(), kOperator);
            const CliRun t = runCli({"db", "history", s, "--db", db_});
            QCOMPARE(t.exit_code, 0);
            const QStringList rows = t.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts).filter(uuid_);
            QCOMPARE(rows.size(), 1);
        }
    }

    // The certificate of every unit and the run report: PDFs poppler reads,
    // showing the texts.
    void reports_pdftotextShowsTexts()
    {
        for (int k = 0; k < kSerials.size(); ++k) {
            const QString pdf = file(QStringLiteral("cert%1.pdf").arg(k));
            const CliRun r = runCli({"report", "unit", kSerials[k], "--out", pdf, "--db", db_}, 120000);
            QVERIFY2(r.exit_code == 0, qPrintable(r.err));
            const Proc t = run(QStringLiteral("pdftotext"), {"-layout", pdf, "-"});
            QVERIFY2(t.code == 0, t.err.constData());
            QVERIFY2(QString::fromUtf8(t.out).simplified().contains(kSerials[k].simplified()), t.out.left(3000).constData());
        }
        const QString pdf = file(QStringLiteral("run.pdf"));
        const CliRun r = runCli({"report", "run", uuid_, "--out", pdf, "--db", db_}, 120000);
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        const Proc t = run(QStringLiteral("pdftotext"), {"-raw", pdf, "-"});
        const QString text = QString::fromUtf8(t.out).simplified();
        for (int k = 0; k < kSerials.size(); ++k)
            QVERIFY2(text.contains(kSerials[k].left(12)), qPrintable(text.left(3000)));
    }

    void checkAndAnalyze_hostileTextsDoNotBreakRecords()
    {
        const CliRun c = runCli({"db", "check", "--db", db_});
        QVERIFY2(c.exit_code == 0, qPrintable(c.out + c.err));
        const CliRun a = runCli({"analyze", run_dir_, "--json"}, 120000);
        QVERIFY2(a.exit_code == 0, qPrintable(a.err));
        const QJsonArray units = QJsonDocument::fromJson(a.out.toUtf8()).object().value("units").toArray();
        QCOMPARE(units.size(), kSerials.size());
        for (int k = 0; k < units.size(); ++k)
            QCOMPARE(units[k].toObject().value("serial").toString(), kSerials[k]);
        const CliRun s = runCli({"db", "stats", "--db", db_, "--json"});
        QCOMPARE(s.exit_code, 0);
        QVERIFY(!QJsonDocument::fromJson(s.out.toUtf8()).isNull());
    }
};

QTEST_GUILESS_MAIN(TstCliHostile)
#include "tst_cli_hostile.moc"
