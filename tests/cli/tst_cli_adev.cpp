// The built `imualign adev` verb, run as a process: outputs and bad inputs.
#include "../core/nbs1000.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <random>

namespace {

struct Run {
    int code = -1;
    QByteArray out, err;
};

Run runVerb(const QStringList &args)
{
    QProcess p;
    p.start(QStringLiteral(IMUALIGN_BINARY), args);
    if (!p.waitForFinished(120000))
        qFatal("imualign adev did not finish");
    return {p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
}

Run runAdev(const QStringList &args) { return runVerb(QStringList{QStringLiteral("adev")} + args); }

}  // namespace

class TstCliAdev : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void csv_nbs1000MatchesPublished();
    void json_hasPointsAndNoiseTerms();
    void table_isDefaultAndNamesNoiseTerms();
    void threeColumns_oneCurveEach();
    void plot_writesPng();
    void plan_recordingAndAdevCsvAgreeWithArw();
    void badInput_exit2OneLineNoStdout_data();
    void badInput_exit2OneLineNoStdout();

private:
    QString write(const QString &name, const QByteArray &text)
    {
        const QString path = dir_.filePath(name);
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly))
            qFatal("cannot write a test file");
        f.write(text);
        return path;
    }
    QTemporaryDir dir_;
    QString nbs_;
};

void TstCliAdev::initTestCase()
{
    QVERIFY(dir_.isValid());
    QByteArray text = "# NBS 1000-point set, rate at 1 Hz\n";
    for (double y : nbs1000Rate())
        text += QByteArray::number(y, 'g', 17) + '\n';
    nbs_ = write(QStringLiteral("nbs.txt"), text);
}

void TstCliAdev::csv_nbs1000MatchesPublished()
{
    const Run r = runAdev({nbs_, QStringLiteral("--rate-hz"), QStringLiteral("1"), QStringLiteral("--csv"),
                           QStringLiteral("--taus"), QStringLiteral("list:1,10,100")});
    QCOMPARE(r.code, 0);
    const QList<QByteArray> lines = r.out.trimmed().split('\n');
    QVERIFY(lines[0].startsWith("tau_s,m,n,dev,ci_lo,ci_hi"));
    QCOMPARE(lines.size(), 4);
    // NIST SP 1065 p. 108: overlapping Allan deviation 0.2922319, 0.09159953, 0.03241343.
    const double published[] = {2.922319e-01, 9.159953e-02, 3.241343e-02};
    const int n[] = {999, 981, 801};
    for (int i = 0; i < 3; ++i) {
        const QList<QByteArray> c = lines[i + 1].split(',');
        QCOMPARE(c[2].toInt(), n[i]);
        QVERIFY2(std::fabs(c[3].toDouble() - published[i]) / published[i] < 1e-4, lines[i + 1].constData());
        QVERIFY(c[4].toDouble() < c[3].toDouble() && c[3].toDouble() < c[5].toDouble());
    }
    QVERIFY(r.err.isEmpty());
}

void TstCliAdev::json_hasPointsAndNoiseTerms()
{
    const Run r = runAdev({nbs_, QStringLiteral("--rate-hz"), QStringLiteral("1"), QStringLiteral("--json")});
    QCOMPARE(r.code, 0);
    const QJsonObject o = QJsonDocument::fromJson(r.out).object();
    const QJsonObject ch = o[QStringLiteral("channels")].toArray()[0].toObject();
    const QJsonArray pts = ch[QStringLiteral("points")].toArray();
    QCOMPARE(pts.size(), 9);  // octave 1 .. 256 for 1001 phase points
    QCOMPARE(pts[0].toObject()[QStringLiteral("n")].toInt(), 999);
    QVERIFY(std::fabs(pts[0].toObject()[QStringLiteral("dev")].toDouble() - 0.2922319) < 1e-6);
    const QJsonObject terms = ch[QStringLiteral("noise_terms")].toObject();
    QVERIFY(terms.contains(QStringLiteral("bias_instability_dph")));
    QVERIFY(terms[QStringLiteral("angle_random_walk_deg_per_rt_h")].toObject().contains(QStringLiteral("part")));
}

void TstCliAdev::table_isDefaultAndNamesNoiseTerms()
{
    const Run r = runAdev({nbs_, QStringLiteral("--rate-hz"), QStringLiteral("1"), QStringLiteral("--kind"), QStringLiteral("oadev")});
    QCOMPARE(r.code, 0);
    QVERIFY(r.out.contains("angle random walk"));
    QVERIFY(r.out.contains("/ 0.664"));
    QVERIFY(r.out.contains("0.292232"));
}

void TstCliAdev::threeColumns_oneCurveEach()
{
    QByteArray text = "gx,gy,gz\n";
    const auto y = nbs1000Rate();
    for (std::size_t i = 0; i < y.size(); ++i)
        text += QByteArray::number(y[i], 'g', 17) + ',' + QByteArray::number(2 * y[i], 'g', 17) + ',' +
                QByteArray::number(y[999 - i], 'g', 17) + '\n';
    const QString path = write(QStringLiteral("xyz.csv"), text);
    const Run r = runAdev({path, QStringLiteral("--rate-hz"), QStringLiteral("1"), QStringLiteral("--columns"),
                           QStringLiteral("1,2,3"), QStringLiteral("--csv"), QStringLiteral("--taus"), QStringLiteral("list:1")});
    QCOMPARE(r.code, 0);
    const QList<QByteArray> lines = r.out.trimmed().split('\n');
    QCOMPARE(lines.size(), 4);
    const double d1 = lines[1].split(',')[3].toDouble(), d2 = lines[2].split(',')[3].toDouble();
    QVERIFY(std::fabs(d2 - 2 * d1) / d1 < 1e-9);  // column 2 is twice column 1
    QCOMPARE(lines[3].split(',')[8].trimmed(), QByteArray("3"));
}

void TstCliAdev::plot_writesPng()
{
    const QString png = dir_.filePath(QStringLiteral("curve.png"));
    const Run r = runAdev({nbs_, QStringLiteral("--rate-hz"), QStringLiteral("1"), QStringLiteral("--plot"), png});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.err.isEmpty(), r.err.constData());  // no Qt platform chatter on stderr
    QFile f(png);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    QVERIFY(bytes.size() > 10000);
    QVERIFY(bytes.startsWith("\x89PNG"));
}

void TstCliAdev::plan_recordingAndAdevCsvAgreeWithArw()
{
    // White rate noise of density 0.005 deg/s/sqrt(Hz) (0.3 deg/sqrt(h)) at 100 Hz, seeded.
    std::mt19937_64 rng(77);
    std::normal_distribution<double> g(0.0, 0.005 * 10.0);
    QByteArray text;
    for (int i = 0; i < 200000; ++i)
        text += QByteArray::number(0.1 + g(rng), 'g', 12) + '\n';
    const QString rec = write(QStringLiteral("static.txt"), text);
    const QStringList goal = {QStringLiteral("--rate-dps"), QStringLiteral("100"), QStringLiteral("--accuracy-deg"), QStringLiteral("0.1"), QStringLiteral("--json")};
    auto tau = [](const Run &r) { return QJsonDocument::fromJson(r.out).object()[QStringLiteral("averaging_time_s")].toDouble(); };

    const Run from_rec = runVerb(QStringList{QStringLiteral("plan"), QStringLiteral("--recording"), rec, QStringLiteral("--rate-hz"), QStringLiteral("100")} + goal);
    QCOMPARE(from_rec.code, 0);
    const Run csv = runAdev({rec, QStringLiteral("--rate-hz"), QStringLiteral("100"), QStringLiteral("--csv")});
    QCOMPARE(csv.code, 0);
    const QString curve = write(QStringLiteral("curve.csv"), csv.out);
    const Run from_csv = runVerb(QStringList{QStringLiteral("plan"), QStringLiteral("--adev-csv"), curve} + goal);
    QCOMPARE(from_csv.code, 0);
    const Run from_arw = runVerb(QStringList{QStringLiteral("plan"), QStringLiteral("--arw-deg-per-rt-h"), QStringLiteral("0.3")} + goal);
    QCOMPARE(from_arw.code, 0);
    QVERIFY(tau(from_arw) > 0.08 && tau(from_arw) < 0.085);  // ((0.005) / 0.01745)^2 = 0.082 s
    QVERIFY2(std::fabs(tau(from_rec) - tau(from_arw)) / tau(from_arw) < 0.1, qPrintable(QString::number(tau(from_rec))));
    QVERIFY(std::fabs(tau(from_csv) - tau(from_rec)) / tau(from_rec) < 1e-6);
}

void TstCliAdev::badInput_exit2OneLineNoStdout_data()
{
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<QStringList>("extra");
    QTest::addColumn<QString>("expected");
    QTest::newRow("empty file") << QByteArray() << QStringList{QStringLiteral("--rate-hz"), QStringLiteral("100")} << "no data rows";
    QTest::newRow("non-numeric value") << QByteArray("0.1\n0.2\n0.x3\n0.4\n") << QStringList{QStringLiteral("--rate-hz"), QStringLiteral("100")}
                                       << ":3: '0.x3'";
    QTest::newRow("NaN value") << QByteArray("# c\n0.1\n0.2\n0.3\nNaN\n") << QStringList{QStringLiteral("--rate-hz"), QStringLiteral("100")}
                               << ":5: 'NaN' in column 1 is not a finite number";
    QTest::newRow("too few samples for tau") << QByteArray("1\n2\n3\n4\n5\n6\n7\n8\n9\n10\n")
                                             << QStringList{QStringLiteral("--rate-hz"), QStringLiteral("1"), QStringLiteral("--taus"), QStringLiteral("list:2,50")}
                                             << "too few samples for tau 50 s";
    QTest::newRow("too few samples at all") << QByteArray("1\n") << QStringList{QStringLiteral("--rate-hz"), QStringLiteral("1")} << "too few samples";
    QTest::newRow("negative rate") << QByteArray("1\n2\n3\n") << QStringList{QStringLiteral("--rate-hz"), QStringLiteral("-5")} << "--rate-hz: '-5' must be > 0";
    QTest::newRow("zero rate") << QByteArray("1\n2\n3\n") << QStringList{QStringLiteral("--rate-hz"), QStringLiteral("0")} << "--rate-hz: '0' must be > 0";
    QTest::newRow("missing column") << QByteArray("1,2\n3,4\n") << QStringList{QStringLiteral("--rate-hz"), QStringLiteral("1"), QStringLiteral("--column"), QStringLiteral("3")}
                                    << ":1: column 3 missing";
    QTest::newRow("unknown kind") << QByteArray("1\n2\n3\n") << QStringList{QStringLiteral("--rate-hz"), QStringLiteral("1"), QStringLiteral("--kind"), QStringLiteral("xdev")} << "--kind: 'xdev'";
}

void TstCliAdev::badInput_exit2OneLineNoStdout()
{
    QFETCH(QByteArray, content);
    QFETCH(QStringList, extra);
    QFETCH(QString, expected);
    const QString path = write(QStringLiteral("bad.txt"), content);
    const Run r = runAdev(QStringList{path} + extra);
    QCOMPARE(r.code, 2);
    QVERIFY2(r.out.isEmpty(), r.out.constData());
    QCOMPARE(r.err.count('\n'), 1);
    QVERIFY2(r.err.startsWith("imualign adev: "), r.err.constData());
    QVERIFY2(QString::fromUtf8(r.err).contains(expected), r.err.constData());
}

QTEST_GUILESS_MAIN(TstCliAdev)
#include "tst_cli_adev.moc"
