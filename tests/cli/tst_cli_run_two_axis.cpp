// `imualign run` on the simulated two-axis station over the real transports
// (imualign-sim --axes 2: Modbus TCP, the IMUs on ptys): no prompt at all, the
// table positioned for every direction, every unit passing with the skew-axis
// verification, the table stopped; and a drive fault on the outer axis
// mid-run stopping both axes (exit 3, table_fault).
#include "cli_runner.h"

#include <QFile>
#include <QJsonArray>
#include <QTemporaryDir>
#include <QtTest>

using namespace imualign::test;

namespace {

const QString kStation = QStringLiteral(IMUALIGN_SOURCE_DIR "/resources/stations/sim-2axis.json");
const QString kProfile = QStringLiteral(IMUALIGN_SOURCE_DIR "/tests/cli/data/two-axis-short.json");
// A 5 s controller watchdog, as tst_cli_prompt: the simulator counts heartbeat
// silence in wall time, and a simulator starved for 0.5 s on a loaded 2-core
// machine trips it although the station kept beating (seen once here, load 10).
// The watchdog itself is under test in tst_cli_table (and on both axes in tst_run_engine_two_axis).
const QString kWatchdog = QStringLiteral("--sim-arg=--watchdog-ms=5000");

std::vector<QJsonObject> events(const QString &out)
{
    std::vector<QJsonObject> v;
    for (const QString &line : out.split(QLatin1Char('\n'), Qt::SkipEmptyParts))
        v.push_back(QJsonDocument::fromJson(line.toUtf8()).object());
    return v;
}

int count(const std::vector<QJsonObject> &ev, const QString &event, const QString &text_starts = {})
{
    int n = 0;
    for (const QJsonObject &e : ev)
        n += e.value("event").toString() == event && e.value("text").toString().startsWith(text_starts) ? 1 : 0;
    return n;
}

}  // namespace

class TstCliRunTwoAxis : public QObject {
    Q_OBJECT
private slots:
    void twoAxisRun_noPromptEveryUnitPassesWithSkewVerification()
    {
        QTemporaryDir tmp;
        const QString truth_path = tmp.filePath("truth.json");
        const CliRun r = runCli({"run", "--simulate", "--seed", "3", "--station", kStation, "--profile", kProfile, "--units", "A,B,C,D",
                                 "--db", tmp.filePath("r.db"), "--json", simRateArg(), kWatchdog, "--sim-truth", truth_path},
                                180000);
        QVERIFY2(r.exit_code == 0, qPrintable(r.err + r.out.right(2000)));
        const auto ev = events(r.out);
        QCOMPARE(count(ev, "prompt"), 0);
        QCOMPARE(count(ev, "info", "positioned: "), 4);  // +z, +x, +y, [1,1,0]
        const QJsonObject result = ev.back();
        QCOMPARE(result.value("event").toString(), QStringLiteral("result"));
        QCOMPARE(result.value("status").toString(), QStringLiteral("passed"));
        QVERIFY(result.value("table_stopped").toBool());  // every axis at rest, confirmed (ModbusRateTable::stopAll)
        const QJsonArray units = result.value("units").toArray();
        QCOMPARE(units.size(), 4);
        // The simulated IMUs sensed the two axes' combined rotation: M against the simulator's truth.
        QFile tf(truth_path);
        QVERIFY(tf.open(QIODevice::ReadOnly));
        const QJsonArray truth = QJsonDocument::fromJson(tf.readAll()).object().value("units").toArray();
        QCOMPARE(truth.size(), 4);
        const auto at = [](const QJsonValue &m, int i, int j) { return m.toArray()[i].toArray()[j].toDouble(); };
        for (int k = 0; k < 4; ++k)
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) {
                    const double e = std::abs(at(units[k].toObject().value("M"), i, j) - at(truth[k].toObject().value("M_true"), i, j));
                    const double u = at(units[k].toObject().value("M_u"), i, j);
                    QVERIFY2(e < 5 * u, qPrintable(QStringLiteral("unit %1 M(%2,%3): error %4, u %5").arg(k).arg(i).arg(j).arg(e).arg(u)));
                }
        for (const QJsonValue &u : units) {
            QCOMPARE(u.toObject().value("verdict").toString(), QStringLiteral("pass"));
            QStringList axes;
            for (const QJsonValue &v : u.toObject().value("verification").toArray())
                axes << v.toObject().value("axis").toString();
            QCOMPARE(axes, (QStringList{"+z", "[0.7071, 0.7071, 0.0000]"}));
        }
        // analyze recomputes the run from its manifest (each window's rotation vector) and recordings.
        const CliRun a = runCli({"analyze", result.value("recordings").toString(), "--json"});
        QVERIFY2(a.exit_code == 0, qPrintable(a.err));
        const QJsonArray again = QJsonDocument::fromJson(a.out.toUtf8()).object().value("units").toArray();
        QCOMPARE(again.size(), 4);
        for (int k = 0; k < 4; ++k)
            QCOMPARE(again[k].toObject().value("M"), units[k].toObject().value("M"));

        // Unit A's certificate (PDF, read back with pdftotext) lists the
        // skew-axis verification by its vector, with its residual (the run's,
        // recomputed from the stored windows) and the profile's limits.
        const QString pdf = tmp.filePath("A.pdf");
        const CliRun c = runCli({"report", "unit", "A", "--db", tmp.filePath("r.db"), "--out", pdf});
        QVERIFY2(c.exit_code == 0, qPrintable(c.err));
        const QString text = pdfText(pdf);
        QVERIFY2(!text.isEmpty(), "pdftotext gave no text (poppler-utils)");
        const QRegularExpressionMatch row =
            QRegularExpression(QStringLiteral("about \\[0\\.707, 0\\.707, 0\\.000\\]\\s+60\\.0\\s+([0-9.]+)\\s+0\\.0500\\s+(-?[0-9.]+)\\s+2000\\.0\\s+PASS"))
                .match(text);
        QVERIFY2(row.hasMatch(), qPrintable(text.mid(text.indexOf(QStringLiteral("Verification rotation")), 600)));
        QVERIFY(text.contains(QRegularExpression(QStringLiteral("about \\+z\\s+60\\.0\\s+[0-9.]+\\s+0\\.0500"))));
        const QJsonObject skew = units[0].toObject().value("verification").toArray()[1].toObject();
        QVERIFY2(std::abs(row.captured(1).toDouble() - skew.value("misalignment_deg").toDouble()) <= 1e-4,
                 qPrintable(row.captured(0) + QStringLiteral(" vs ") + QString::number(skew.value("misalignment_deg").toDouble())));
        QVERIFY(std::abs(row.captured(2).toDouble() - skew.value("scale_error_ppm").toDouble()) <= 0.1);
    }

    // 6 s after the first motion: the outer axis holds its position while the
    // inner one turns the +z windows; the fault on the outer axis stops both.
    void outerAxisDriveFault_stopsBothAxesExit3()
    {
        QTemporaryDir tmp;
        const CliRun r = runCli({"run", "--simulate", "--seed", "3", "--station", kStation, "--profile", kProfile, "--units", "A,B",
                                 "--db", tmp.filePath("r.db"), "--json", simRateArg(), kWatchdog, "--sim-arg=--drive-fault-after-s=6"},
                                180000);
        QCOMPARE(r.exit_code, 3);
        const auto ev = events(r.out);
        const QJsonObject result = ev.back();
        QCOMPARE(result.value("status").toString(), QStringLiteral("aborted"));
        QCOMPARE(result.value("failure_codes").toArray().first().toString(), QStringLiteral("table_fault"));
        QVERIFY2(result.value("message").toString().contains(QStringLiteral("outer axis: drive fault")), qPrintable(result.value("message").toString()));
        QVERIFY(result.value("table_stopped").toBool());  // both axes stopped and confirmed at rest
        QCOMPARE(count(ev, "prompt"), 0);
    }
};

QTEST_GUILESS_MAIN(TstCliRunTwoAxis)
#include "tst_cli_run_two_axis.moc"
