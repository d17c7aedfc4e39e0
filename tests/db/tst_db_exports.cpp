// Exports of a unit's alignment: JSON and CSV read back exactly, and the C
// header compiles with the system C compiler and yields the same numbers.
#include "db_test_support.h"

#include "imualign/db/exports.h"

#include <QFile>
#include <cmath>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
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

    void formatNames_parsed()
    {
        QVERIFY(exportFormatFromString("json") == ExportFormat::Json);
        QVERIFY(exportFormatFromString("c-header") == ExportFormat::CHeader);
        QVERIFY(!exportFormatFromString("xml").has_value());
    }
};

QTEST_GUILESS_MAIN(TstDbExports)
#include "tst_db_exports.moc"
