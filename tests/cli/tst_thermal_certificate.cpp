// A thermal unit's certificate (issue 21): gathered from a thermal run
// stored in an SQLite file, its canonical text carries the thermal record
// (so the content hash covers the model), and the PDF, read back by poppler
// (pdftotext, pdftoppm), has the section, the three plots with their curves,
// the table of estimates and the held-out check. A rate-only unit's text is
// unchanged.
#include "../db/db_test_support.h"
#include "../db/thermal_test_support.h"

#include "imualign/db/sqlite_store.h"
#include "imualign/report/report.h"
#include "imualign/report/report_data.h"
#include "imualign/report/report_pdf.h"

#include <QGuiApplication>
#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace imualign;
using namespace imualign::db::test;

namespace {

QString runTool(const QString &program, const QStringList &args, int *code)
{
    QProcess p;
    p.start(program, args);
    if (!p.waitForFinished(60000))
        return {};
    *code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    return QString::fromUtf8(p.readAllStandardOutput());
}

}  // namespace

class TstThermalCertificate : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    std::optional<db::RunDetails> thermal_, plain_;

private slots:
    void initTestCase()
    {
        db::SqliteStore store({dir_.filePath("runs.sqlite")});
        const QString t = store.beginRun(headerFor(2));
        store.finishRun(t, thermalOutcome(outcomeFor(2), 5, /*no_model_slot=*/3));
        const QString p = store.beginRun(headerFor(3));
        store.finishRun(p, outcomeFor(3));
        thermal_ = store.runDetails(t);
        plain_ = store.runDetails(p);
        QVERIFY(thermal_ && plain_ && thermal_->units[0].thermal);
    }

    // The record is in the canonical text, exactly; a coefficient one ulp
    // away gives another content hash; a rate-only unit's text has none of it.
    void canonicalText_coversTheThermalRecord()
    {
        const report::CertificateData c = report::buildCertificate(*thermal_, 0);
        const ThermalModel &m = *c.result.thermal->model;
        const QStringList lines = c.canonical_text.split('\n', Qt::SkipEmptyParts);
        for (const QString &line : lines.mid(1))
            QVERIFY2(QRegularExpression(QStringLiteral("^[a-z0-9_]+=\"([^\"\\\\\\x00-\\x1f]|\\\\.)*\"$")).match(line).hasMatch(), qPrintable(line));
        auto has = [&](const QString &key, const QString &value) { return lines.contains(key + "=\"" + value + "\""); };
        QVERIFY(has("thermal_order", "2"));
        QVERIFY(has("thermal_t_ref_c", QString::number(m.t_ref_c, 'g', 17)));
        QVERIFY(has("thermal_bias_x_dps_c1", QString::number(m.fits[9].coef(1), 'g', 17)));
        QVERIFY(has("thermal_m12_cov21", QString::number(m.fits[1].cov(2, 1), 'g', 17)));
        QVERIFY(has("thermal_step3_held_out", "1"));
        QVERIFY(has("thermal_point0_sensor_flagged", "0"));
        QVERIFY(has("thermal_held_out_temperature_c", QString::number(c.result.thermal->held_out->temperature_c, 'g', 17)));
        QVERIFY(has("thermal_held_out_residual_deg", QString::number(*c.result.thermal->held_out_residual_deg, 'g', 17)));
        report::CertificateData d = c;
        d.result.thermal->model->fits[9].coef(1) = std::nextafter(m.fits[9].coef(1), 1.0);
        QVERIFY(report::sha256Hex(report::canonicalCertificateText(d).toUtf8()) != c.content_sha256);
        const report::CertificateData plain = report::buildCertificate(*plain_, 0);
        QVERIFY(!plain.canonical_text.contains("thermal_"));
        // The unit without a model says why, and has no coefficient lines.
        const QString none = report::buildCertificate(*thermal_, 3).canonical_text;
        QVERIFY(none.contains("thermal_model_problem=\"too few set points with an estimate\""));
        QVERIFY(none.contains("thermal_point0_problem=\"unit failed at -40 C: samples lost\""));
        QVERIFY(!none.contains("thermal_order="));
    }

    // The PDF: the section with its three plots (their curves drawn: the
    // sixth angle's colour appears only there), the estimates table with the
    // held-out row, the held-out check; the unit without a model says why.
    void certificatePdf_thermalSection_readBack()
    {
        if (QStandardPaths::findExecutable("pdftotext").isEmpty() || QStandardPaths::findExecutable("pdftoppm").isEmpty())
            QSKIP("pdftotext and pdftoppm (poppler-utils) are needed to read the PDF back");
        const QString pdf = dir_.filePath("thermal.pdf");
        const report::WriteResult w = report::writeUnitCertificate(*thermal_, 1, pdf);
        QVERIFY2(w.ok(), qPrintable(w.error));
        const QString plain_pdf = dir_.filePath("plain.pdf");
        const report::WriteResult wp = report::writeUnitCertificate(*plain_, 1, plain_pdf);
        QVERIFY(wp.ok() && w.pages > wp.pages);
        int code = -1;
        const QString text = runTool("pdftotext", {"-raw", pdf, "-"}, &code).simplified();
        QCOMPARE(code, 0);
        for (const char *s : {"6 Calibration over temperature", "Bias against temperature (deg/s)",
                              "Scale error against temperature (ppm)", "Misalignment against temperature (deg)",
                              "Estimates per set point", "held out", "sensor flagged", "Held-out check at",
                              "Residual misalignment after compensation", "phi_zy", "7 Noise of the static capture",
                              "8 Record and traceability", "temperature (deg C)"})
            QVERIFY2(text.contains(QLatin1String(s)), s);
        const UnitThermal &t = *thermal_->units[1].thermal;
        QVERIFY2(text.contains(QString::number(t.points[kHeldOutStep].point.temperature_c, 'f', 2)), "the held-out temperature");
        QVERIFY(text.contains(QString::number(t.points[0].point.bias_dps(2), 'f', 6)));
        // The angle plot's sixth curve (phi_zy, cyan 0x17becf) is drawn: count its pixels.
        runTool("pdftoppm", {"-r", "60", "-png", pdf, dir_.filePath("page")}, &code);
        QCOMPARE(code, 0);
        int cyan = 0;
        for (int page = 1; page <= w.pages; ++page) {
            const QImage img(dir_.filePath(QStringLiteral("page-%1.png").arg(page)));
            for (int y = 0; y < img.height(); ++y)
                for (int x = 0; x < img.width(); ++x) {
                    const QColor px = img.pixelColor(x, y);
                    cyan += std::abs(px.red() - 0x17) < 40 && std::abs(px.green() - 0xbe) < 40 && std::abs(px.blue() - 0xcf) < 40 ? 1 : 0;
                }
        }
        QVERIFY2(cyan > 30, qPrintable(QString::number(cyan)));
        const QString none_pdf = dir_.filePath("none.pdf");
        QVERIFY(report::writeUnitCertificate(*thermal_, 3, none_pdf).ok());
        const QString none = runTool("pdftotext", {"-raw", none_pdf, "-"}, &code).simplified();
        QVERIFY(none.contains("No temperature model: too few set points with an estimate"));
        QVERIFY(none.contains("No estimate at set point -40.0: unit failed at -40 C: samples lost"));
    }
};

int main(int argc, char **argv)
{
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);  // fonts for the PDF
    TstThermalCertificate t;
    return QTest::qExec(&t, argc, argv);
}
#include "tst_thermal_certificate.moc"
