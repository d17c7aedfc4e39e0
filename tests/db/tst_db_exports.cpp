// Exports of a unit's alignment: JSON and CSV read back exactly, and the C
// header compiles with the system C compiler and yields the same numbers.
#include "db_test_support.h"

#include "imualign/db/export_text.h"
#include "imualign/db/exports.h"

#include <QFile>
#include <QFileInfo>

#include <cmath>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace imualign::db;
using namespace imualign::db::test;

namespace {

UnitAlignment sample()
{
    const UnitResult r = resultFor(3, 2);
    UnitAlignment a;
    a.serial = QStringLiteral("ADI-16485.0042");
    a.run_uuid = QStringLiteral("0b6c1c3e-1111-2222-3333-444455556666");
    a.station_id = QStringLiteral("line1-st03");
    a.ended_utc = QDateTime(QDate(2026, 12, 13), QTime(10, 30, 0, 125), Qt::UTC);
    a.software_version = QStringLiteral("0.1.0");
    a.source_revision = QStringLiteral("abcdef123456");
    a.profile_name = QStringLiteral("default");
    a.profile_version = QStringLiteral("1");
    a.limits_version = QStringLiteral("L1");
    a.chain_hash = QString(64, QLatin1Char('e'));
    a.M = r.M;
    a.M_inv = r.M_inv;
    a.M_u = r.M_u;
    a.bias_dps = r.bias_dps;
    a.phi_deg = r.phi_deg;
    a.scale_error_ppm = r.scale_error_ppm;
    a.checks = checksFor(r);
    return a;
}

// Ids a hostile station pattern lets through (the CLI's id rule refuses the
// control characters; the exports must hold whatever the record holds).
const QStringList kHostileIds = {
    QStringLiteral("Z */ int pwned(void) { return 42; } /*"),
    QStringLiteral("X */ #include \"/etc/passwd\" /*"),
    QStringLiteral("=cmd|' /C calc'!A0"),
    QStringLiteral("+1-2"), QStringLiteral("-3"), QStringLiteral("@SUM(A1)"), QStringLiteral("\tTAB"), QStringLiteral("\rCR"),
    QStringLiteral("Q\"uote,comma\nnew line"),
    QStringLiteral("back\\\nslash continues // a line comment"),
    QStringLiteral("trigraph ?\?/ ?\?= ?\?( and \"\\x41\" 0777"),
    QString::fromUtf8("J\xc3\xb6rg \xe2\x80\xae bidi \x1b[31m esc"),
    QStringLiteral("#define IMUALIGN_EVIL 1\n#pragma GCC poison printf"),
    QStringLiteral(" leading and trailing "),
};

UnitAlignment hostile(const QString &id)
{
    UnitAlignment a = sample();
    a.serial = id;
    a.run_uuid = id + QStringLiteral(" run");
    a.station_id = id + QStringLiteral(" station");
    a.software_version = id;
    a.source_revision = id;
    a.profile_name = id;
    a.profile_version = id;
    a.limits_version = id;
    a.chain_hash = id;
    return a;
}

QString run(const QString &program, const QStringList &args, const QByteArray &input = {}, int *code = nullptr)
{
    QProcess p;
    p.start(program, args);
    if (!p.waitForStarted(10000))
        return QStringLiteral("cannot start %1").arg(program);
    p.write(input);
    p.closeWriteChannel();
    p.waitForFinished(60000);
    if (code)
        *code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    return QString::fromUtf8(p.readAllStandardOutput() + p.readAllStandardError());
}

}  // namespace

class TstDbExports : public QObject {
    Q_OBJECT

private slots:
    void json_readsBackExactly()
    {
        const UnitAlignment a = sample();
        const QJsonObject o = QJsonDocument::fromJson(exportAlignment(a, ExportFormat::Json)).object();
        QCOMPARE(o["serial"].toString(), a.serial);
        const QJsonArray minv = o["Minv"].toArray();
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                QCOMPARE(minv[i].toArray()[j].toDouble(), a.M_inv(i, j));
        QCOMPARE(o["bias_dps"].toArray()[2].toDouble(), a.bias_dps[2]);
        QCOMPARE(o["misalignment_deg"].toObject()["phi_yz"].toDouble(), a.phi_deg(1, 2));
        QCOMPARE(o["ended_utc"].toString(), QStringLiteral("2026-12-13T10:30:00.125Z"));
    }

    void csv_readsBackExactly()
    {
        const UnitAlignment a = sample();
        const QStringList lines = QString::fromUtf8(exportAlignment(a, ExportFormat::Csv)).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 2);
        const QStringList header = lines[0].split(','), row = lines[1].split(',');
        QCOMPARE(header.size(), row.size());
        QCOMPARE(row[header.indexOf("serial")], a.serial);
        QCOMPARE(row[header.indexOf("minv23")].toDouble(), a.M_inv(1, 2));
        QCOMPARE(row[header.indexOf("m_u11")].toDouble(), a.M_u(0, 0));
        QCOMPARE(row[header.indexOf("bias_y_dps")].toDouble(), a.bias_dps[1]);
    }

    // A simulated run's matrix says so in every format (a field, a column, a
    // comment and a macro a firmware build can test); a real run's says not.
    void simulatedRun_markedInJsonCsvAndCHeader()
    {
        UnitAlignment a = sample();
        for (const bool simulated : {false, true}) {
            a.sim_seed = simulated ? std::optional<qint64>(7) : std::nullopt;
            const QJsonObject o = QJsonDocument::fromJson(exportAlignment(a, ExportFormat::Json)).object();
            QCOMPARE(o["simulated"].toBool(true), simulated);
            QCOMPARE(o.contains("sim_seed"), simulated);
            if (simulated)
                QCOMPARE(o["sim_seed"].toInt(), 7);
            const QStringList lines = QString::fromUtf8(exportAlignment(a, ExportFormat::Csv)).split('\n', Qt::SkipEmptyParts);
            const QStringList header = lines[0].split(','), row = lines[1].split(',');
            QVERIFY(header.indexOf("simulated") >= 0);
            QCOMPARE(row[header.indexOf("simulated")], simulated ? QStringLiteral("1") : QStringLiteral("0"));
            const QString h = QString::fromUtf8(exportAlignment(a, ExportFormat::CHeader));
            const QString id = cIdentifierPart(a.serial);
            QVERIFY2(h.contains(QStringLiteral("#define IMUALIGN_%1_SIMULATED %2\n").arg(id).arg(simulated ? 1 : 0)), qPrintable(h));
            QCOMPARE(h.contains(QStringLiteral("SIMULATED STATION (seed 7)")), simulated);
        }
    }

    void limitChecks_inJsonAndCsv_readBackExactly()
    {
        const UnitAlignment a = sample();
        const QJsonArray checks = QJsonDocument::fromJson(exportAlignment(a, ExportFormat::Json)).object()["checks"].toArray();
        QCOMPARE(checks.size(), qsizetype(a.checks.size()));
        for (qsizetype k = 0; k < checks.size(); ++k) {
            const QJsonObject c = checks[k].toObject();
            const LimitCheckRecord &e = a.checks[std::size_t(k)];
            QCOMPARE(c["id"].toString(), e.id);
            if (std::isnan(e.value))
                QVERIFY(c["value"].isNull());
            else
                QCOMPARE(c["value"].toDouble(), e.value);
            QCOMPARE(c["u"].toDouble(), e.u);
            QCOMPARE(c["limit"].toDouble(), e.limit);
            QCOMPARE(c["unit"].toString(), e.unit);
            QCOMPARE(c["passed"].toBool(), e.passed);
        }
        const QStringList lines = QString::fromUtf8(exportAlignment(a, ExportFormat::Csv)).split('\n', Qt::SkipEmptyParts);
        const QStringList header = lines[0].split(','), row = lines[1].split(',');
        QCOMPARE(header.size(), row.size());
        QCOMPARE(row[header.indexOf("residual_scale_error_ppm")].toDouble(), a.checks[3].value);  // 1/3: all 17 digits
        QCOMPARE(row[header.indexOf("residual_scale_error_ppm_u")].toDouble(), 84.5);
        QCOMPARE(row[header.indexOf("residual_misalignment_deg_limit")].toDouble(), 0.01);
        QCOMPARE(row[header.indexOf("residual_misalignment_deg_passed")], a.checks[2].passed ? QStringLiteral("1") : QStringLiteral("0"));
        QCOMPARE(row[header.indexOf("misalignment_uncertainty_deg")], QString());  // NaN: empty
    }

    void cHeader_compilesAndCarriesTheMatrix()
    {
        const QString cc = QStandardPaths::findExecutable("cc");
        if (cc.isEmpty())
            QSKIP("no C compiler (cc) on PATH to compile the exported header");
        const UnitAlignment a = sample();
        QTemporaryDir dir;
        QFile h(dir.filePath("alignment.h"));
        QVERIFY(h.open(QIODevice::WriteOnly));
        h.write(exportAlignment(a, ExportFormat::CHeader));
        h.close();
        QFile c(dir.filePath("main.c"));
        QVERIFY(c.open(QIODevice::WriteOnly));
        c.write("#include <stdio.h>\n#include \"alignment.h\"\n#include \"alignment.h\" /* guarded */\n"
                "int main(void) {\n  printf(\"%s\\n\", IMUALIGN_ADI_16485_0042_SERIAL);\n"
                "  for (int i = 0; i < 3; ++i) for (int j = 0; j < 3; ++j) printf(\"%.17g\\n\", IMUALIGN_ADI_16485_0042_MINV[i][j]);\n"
                "  for (int i = 0; i < 3; ++i) printf(\"%.17g\\n\", IMUALIGN_ADI_16485_0042_BIAS_DPS[i]);\n  return 0;\n}\n");
        c.close();
        QProcess build;
        build.start(cc, {"-std=c99", "-Wall", "-Wextra", "-Werror", "-o", dir.filePath("probe"), c.fileName()});
        QVERIFY(build.waitForFinished(60000));
        QVERIFY2(build.exitCode() == 0, build.readAllStandardError().constData());
        QProcess probe;
        probe.start(dir.filePath("probe"));
        QVERIFY(probe.waitForFinished(10000));
        const QStringList out = QString::fromUtf8(probe.readAllStandardOutput()).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(out.size(), 13);
        QCOMPARE(out[0], a.serial);
        for (int k = 0; k < 9; ++k)
            QCOMPARE(out[1 + k].toDouble(), a.M_inv(k / 3, k % 3));
        for (int k = 0; k < 3; ++k)
            QCOMPARE(out[10 + k].toDouble(), a.bias_dps[k]);
    }

    // The firmware header with hostile text in every field: it compiles, the
    // preprocessor defines exactly the header's own macros (no injected
    // directive), it defines no function (no injected code), includes nothing,
    // and the string literals hold the texts byte for byte.
    void cHeader_hostileIds_noInjectionAndRoundTrip()
    {
        const QString cc = QStandardPaths::findExecutable("gcc");
        if (cc.isEmpty())
            QSKIP("no gcc on PATH to compile the exported header");
        for (const QString &id : kHostileIds) {
            const UnitAlignment a = hostile(id);
            QTemporaryDir dir;
            QFile h(dir.filePath("alignment.h"));
            QVERIFY(h.open(QIODevice::WriteOnly));
            const QByteArray header = exportAlignment(a, ExportFormat::CHeader);
            h.write(header);
            h.close();
            const QString name = QStringLiteral("IMUALIGN_") + cIdentifierPart(id);
            int code = 0;
            // Macros: those of an empty file plus exactly our five.
            const QStringList base = run(cc, {"-std=c99", "-dM", "-E", "-x", "c", "/dev/null"}).split('\n');
            QStringList mine;
            for (const QString &line : run(cc, {"-std=c99", "-trigraphs", "-dM", "-E", h.fileName()}, {}, &code).split('\n'))
                if (!line.isEmpty() && !base.contains(line))
                    mine << line.section(' ', 1, 1);
            QCOMPARE(code, 0);
            mine.sort();
            QCOMPARE(mine, QStringList({QStringLiteral("IMUALIGN_ALIGNMENT_") + cIdentifierPart(id) + QStringLiteral("_H"),
                                        name + QStringLiteral("_RUN_UUID"), name + QStringLiteral("_SERIAL"),
                                        name + QStringLiteral("_SIMULATED"), name + QStringLiteral("_STATION")}));
            // No function and no other object: only the two arrays (nm of the header alone).
            const QString obj = dir.filePath("h.o");
            QCOMPARE((run(cc, {"-std=c99", "-trigraphs", "-c", "-x", "c", h.fileName(), "-o", obj}, {}, &code), code), 0);
            QStringList symbols;
            for (const QString &line : run(QStringLiteral("nm"), {obj}).split('\n', Qt::SkipEmptyParts))
                symbols << line.section(' ', 1);
            symbols.sort();
            QCOMPARE(symbols, QStringList({QStringLiteral("r ") + name + QStringLiteral("_BIAS_DPS"),
                                           QStringLiteral("r ") + name + QStringLiteral("_MINV")}));
            // Nothing included.
            const QString includes = run(cc, {"-std=c99", "-H", "-fsyntax-only", "-x", "c", h.fileName()});
            QVERIFY2(!includes.contains(QRegularExpression(QStringLiteral("^\\.+ "), QRegularExpression::MultilineOption)),
                     qPrintable(includes));
            QVERIFY2(!QString::fromUtf8(header).contains(QRegularExpression(QStringLiteral("^\\s*#\\s*(include|pragma)"),
                                                                           QRegularExpression::MultilineOption)),
                     header.constData());
            // The literals round-trip: a program prints them in hex.
            QFile c(dir.filePath("main.c"));
            QVERIFY(c.open(QIODevice::WriteOnly));
            c.write(QStringLiteral("#include <stdio.h>\n#include \"alignment.h\"\n"
                                   "static void hex(const char *s) { while (*s) printf(\"%02x\", (unsigned char)*s++); printf(\"\\n\"); }\n"
                                   "int pwned(void) { return 7; }\n"
                                   "int main(void) { hex(%1_SERIAL); hex(%1_RUN_UUID); hex(%1_STATION); return pwned() == 7 ? 0 : 1; }\n")
                        .arg(name).toUtf8());
            c.close();
            const QString probe = dir.filePath("probe");
            const QString build = run(cc, {"-std=c99", "-trigraphs", "-Wall", "-Wextra", "-Werror", "-Wno-unused-const-variable", "-o", probe, c.fileName()}, {}, &code);
            QVERIFY2(code == 0, qPrintable(id + QStringLiteral(": ") + build));
            const QStringList out = run(probe, {}, {}, &code).split('\n', Qt::SkipEmptyParts);
            QCOMPARE(code, 0);
            QCOMPARE(out.size(), 3);
            QCOMPARE(out[0].toLatin1(), a.serial.toUtf8().toHex());
            QCOMPARE(out[1].toLatin1(), a.run_uuid.toUtf8().toHex());
            QCOMPARE(out[2].toLatin1(), a.station_id.toUtf8().toHex());
        }
    }

    // CSV with hostile serials, parsed back by Python's csv module: one row,
    // the columns in place, formula starts neutralised by a leading apostrophe.
    void csv_hostileIds_parsedBackByPython()
    {
        const QString python = QStringLiteral("/usr/bin/python3");
        if (!QFileInfo::exists(python))
            QSKIP("no /usr/bin/python3 to parse the CSV independently");
        for (const QString &id : kHostileIds) {
            const UnitAlignment a = hostile(id);
            int code = 0;
            const QString out = run(python, {"-c", "import csv, io, json, sys\n"
                                                   "rows = list(csv.reader(io.StringIO(sys.stdin.read(), newline='')))\n"
                                                   "print(json.dumps(rows))"},
                                    exportAlignment(a, ExportFormat::Csv), &code);
            QVERIFY2(code == 0, qPrintable(out));
            const QJsonArray rows = QJsonDocument::fromJson(out.toUtf8()).array();
            QCOMPARE(rows.size(), 2);
            const QJsonArray header = rows[0].toArray(), row = rows[1].toArray();
            QCOMPARE(row.size(), header.size());
            const bool formula = QStringLiteral("=+-@\t\r").contains(id.front());
            QCOMPARE(row[0].toString(), formula ? QLatin1Char('\'') + id : id);
            QCOMPARE(row[1].toString(), (formula ? QLatin1Char('\'') + id : id) + QStringLiteral(" run"));
            QCOMPARE(row[header.toVariantList().indexOf(QVariant(QStringLiteral("minv23")))].toString().toDouble(), a.M_inv(1, 2));
        }
    }

    void json_hostileIds_parsedBack()
    {
        for (const QString &id : kHostileIds) {
            const UnitAlignment a = hostile(id);
            QJsonParseError err{};
            const QJsonObject o = QJsonDocument::fromJson(exportAlignment(a, ExportFormat::Json), &err).object();
            QCOMPARE(err.error, QJsonParseError::NoError);
            QCOMPARE(o["serial"].toString(), id);
            QCOMPARE(o["station_id"].toString(), a.station_id);
            QCOMPARE(o["Minv"].toArray()[1].toArray()[2].toDouble(), a.M_inv(1, 2));
        }
    }

    void textCells_escapedAsDocumented()
    {
        QCOMPARE(csvTextCell(QStringLiteral("=1+1")), QStringLiteral("'=1+1"));
        QCOMPARE(csvTextCell(QStringLiteral("a\"b")), QStringLiteral("\"a\"\"b\""));
        QCOMPARE(csvTextCell(QStringLiteral("-x,y")), QStringLiteral("\"'-x,y\""));
        QCOMPARE(csvTextCell(QStringLiteral("SN-1")), QStringLiteral("SN-1"));
        QCOMPARE(cStringLiteral(QString::fromUtf8("a\"\\?\n\xc3\xa9")), QStringLiteral("\"a\\\"\\\\\\?\\012\\303\\251\""));
        QCOMPARE(cCommentText(QStringLiteral("a */ b /* c // d \\")), QStringLiteral("a __ b __ c __ d _"));
        QCOMPARE(canonicalValue(QStringLiteral("A\nmodel=B")), QStringLiteral("\"A\\nmodel=B\""));
    }

    void formatNames_parsed()
    {
        QVERIFY(exportFormatFromString("json") == ExportFormat::Json);
        QVERIFY(exportFormatFromString("c-header") == ExportFormat::CHeader);
        QVERIFY(!exportFormatFromString("xml").has_value());
    }
};

QTEST_GUILESS_MAIN(TstDbExports)
#include "tst_db_exports.moc"
