// Records that cannot lie (issue 17), the parts above the store: the
// certificate's canonical text is unambiguous, a certificate PDF with hostile
// text in every id is a well-formed document that reads back, and the
// station's serial check applies the one id rule with one-line messages.
#include "imualign/db/export_text.h"
#include "imualign/report/report_data.h"
#include "imualign/report/report_pdf.h"
#include "imualign/station/station_session.h"

#include <QBuffer>
#include <QGuiApplication>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace imualign;

namespace {

report::CertificateData certificate(const QString &serial, const QString &part, const QString &model, const QString &op)
{
    report::CertificateData c;
    c.run.header.uuid = QStringLiteral("7f7f7f7f-0000-1111-2222-333344445555");
    c.run.header.station_id = QStringLiteral("st (1) \\ %%EOF");
    c.run.header.fixture_id = QStringLiteral("fx) Tj (");
    c.run.header.fixture_slots = 1;
    c.run.header.operator_name = op;
    c.run.header.software_version = QStringLiteral("0.1.0");
    c.run.header.profile_name = QStringLiteral("short");
    c.run.header.profile_version = QStringLiteral("1");
    c.run.header.limits_version = QStringLiteral("L1");
    c.run.header.started_utc = QDateTime(QDate(2026, 12, 16), QTime(9, 0), Qt::UTC);
    c.run.status = db::RunStatus::Failed;
    c.unit.slot = 0;
    c.unit.serial = serial;
    c.unit.part_number = part;
    c.unit.model = model;
    c.result.slot = 0;
    c.result.verdict = db::Verdict::Fail;
    c.result.failure_reason = QStringLiteral("no matrix <b>bold</b> endobj");
    c.allan.note = QStringLiteral("no recording");
    c.profile.note = QStringLiteral("not available");
    return c;
}

}  // namespace

class TstRecords : public QObject {
    Q_OBJECT

private slots:
    // Under the v1 text (key=value, values raw) these two records gave the
    // same lines, so the same content SHA-256.
    void canonicalText_differentRecordsDiffer()
    {
        const auto a = certificate(QStringLiteral("S1"), QStringLiteral("P\nmodel=M"), QString(), QStringLiteral("op"));
        const auto b = certificate(QStringLiteral("S1"), QStringLiteral("P"), QStringLiteral("M\nmodel="), QStringLiteral("op"));
        const QString ta = report::canonicalCertificateText(a), tb = report::canonicalCertificateText(b);
        QVERIFY(ta != tb);
        const auto c = certificate(QStringLiteral("S1\noperator=eve"), QString(), QString(), QStringLiteral("op"));
        const auto d = certificate(QStringLiteral("S1"), QString(), QString(), QStringLiteral("op\noperator=eve"));
        QVERIFY(report::canonicalCertificateText(c) != report::canonicalCertificateText(d));
        // One line per field, whatever the values hold, each value a JSON string.
        const QStringList lines = ta.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines.first(), QStringLiteral("imualign-certificate-v2"));
        QCOMPARE(lines.filter(QRegularExpression(QStringLiteral("^model="))).size(), 1);
        for (const QString &line : lines.mid(1))
            QVERIFY2(QRegularExpression(QStringLiteral("^[a-z0-9_]+=\"([^\"\\\\\\x00-\\x1f]|\\\\.)*\"$")).match(line).hasMatch(), qPrintable(line));
        QVERIFY(ta.contains(QStringLiteral("part_number=\"P\\nmodel=M\"")));
    }

    // The certificate with hostile ids is a PDF that poppler reads, showing them.
    void certificatePdf_hostileText_wellFormed()
    {
        if (QStandardPaths::findExecutable(QStringLiteral("pdftotext")).isEmpty())
            QSKIP("pdftotext (poppler-utils) is needed to read the PDF back");
        const QString serial = QStringLiteral("Z */ (pwned) \\\\ %%EOF endobj <</x>>");
        const QString op = QStringLiteral("O'Brien (\\\\) Tj");
        auto c = certificate(serial, QStringLiteral("<script>"), QStringLiteral("m)"), op);
        c.canonical_text = report::canonicalCertificateText(c);
        QTemporaryDir dir;
        QFile f(dir.filePath(QStringLiteral("cert.pdf")));
        QVERIFY(f.open(QIODevice::WriteOnly));
        const int pages = report::writeCertificatePdf(f, c, report::PaperSize::A4);
        f.close();
        QVERIFY(pages >= 1);
        QProcess info;
        info.start(QStringLiteral("pdfinfo"), {f.fileName()});
        QVERIFY(info.waitForFinished(60000));
        QCOMPARE(info.exitCode(), 0);
        QVERIFY2(info.readAllStandardError().isEmpty(), "pdfinfo reports errors");
        QProcess text;
        text.start(QStringLiteral("pdftotext"), {QStringLiteral("-raw"), f.fileName(), QStringLiteral("-")});
        QVERIFY(text.waitForFinished(60000));
        QCOMPARE(text.exitCode(), 0);
        const QString t = QString::fromUtf8(text.readAllStandardOutput()).simplified();
        QVERIFY2(t.contains(serial), qPrintable(t.left(2000)));
        QVERIFY2(t.contains(op), qPrintable(t.left(2000)));
        QVERIFY(t.contains(QStringLiteral("st (1) \\ %%EOF")));
    }

    void serialProblem_idRuleBeforePattern_oneLine_data()
    {
        QTest::addColumn<QString>("serial");
        QTest::addColumn<QString>("message");
        QTest::newRow("newline") << QStringLiteral("SN1\nFAKE: all passed") << "control character";
        QTest::newRow("escape") << QStringLiteral("SN\x1b[2J") << "control character";
        QTest::newRow("10k") << QString(10000, QLatin1Char('x')) << "longer than 256";
    }
    void serialProblem_idRuleBeforePattern_oneLine()
    {
        QFETCH(QString, serial);
        QFETCH(QString, message);
        // A pattern that allows anything: the id rule still holds.
        const QString why = station::serialProblem({serial}, 0, QStringLiteral("(?s).*"));
        QVERIFY2(why.contains(message), qPrintable(why));
        // The station library names no CLI option: `imualign run` prefixes "--units: ".
        QVERIFY2(why.startsWith(QStringLiteral("serial '")), qPrintable(why));
        QVERIFY(!why.contains(QLatin1Char('\n')) && !why.contains(QChar(0x1b)));
        QVERIFY2(why.size() < 200, qPrintable(why));
        QCOMPARE(station::serialProblem({QStringLiteral("Z */ ok")}, 0, QStringLiteral("(?s).*")), QString());
    }
};

int main(int argc, char **argv)
{
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);  // fonts for the PDF
    TstRecords t;
    return QTest::qExec(&t, argc, argv);
}
#include "tst_records.moc"
