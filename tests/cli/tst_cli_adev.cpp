// The built `imualign adev` verb, run as a process: outputs and bad inputs.
#include "../core/nbs1000.h"

#include "imualign/devices/recording.h"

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

// `imualign adev ARGS` with `input` on its stdin (then closed).
Run runAdevStdin(const QStringList &args, const QByteArray &input)
{
    QProcess p;
    p.start(QStringLiteral(IMUALIGN_BINARY), QStringList{QStringLiteral("adev")} + args);
    if (!p.waitForStarted())
        qFatal("imualign did not start");
    p.write(input);
    p.closeWriteChannel();
    if (!p.waitForFinished(120000))
        qFatal("imualign adev did not finish");
    return {p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
}

// The dev column of `imualign adev --csv` output.
QList<QByteArray> devs(const QByteArray &csv)
{
    QList<QByteArray> out;
    const QList<QByteArray> lines = csv.trimmed().split('\n');
    for (qsizetype i = 1; i < lines.size(); ++i)
        out << lines[i].split(',').value(3);
    return out;
}

QByteArray doubles(const std::vector<double> &v) { return QByteArray(reinterpret_cast<const char *>(v.data()), qsizetype(v.size() * 8)); }

// A .npy (version 1) holding `v` as little-endian float64, shape (n,).
QByteArray npyOf(const std::vector<double> &v)
{
    QByteArray h = "{'descr': '<f8', 'fortran_order': False, 'shape': (" + QByteArray::number(qsizetype(v.size())) + ",), }";
    while ((10 + h.size() + 1) % 64)
        h += ' ';
    h += '\n';
    QByteArray out("\x93NUMPY\x01\x00", 8);
    out += char(h.size() & 0xff);
    out += char(h.size() >> 8);
    return out + h + doubles(v);
}

bool printableAscii(const QByteArray &b)
{
    for (char c : b)
        if ((static_cast<unsigned char>(c) < 0x20 && c != '\n') || static_cast<unsigned char>(c) >= 0x7f)
            return false;
    return true;
}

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
    void csv_17DigitsAsJson();
    void decimalCommaOption_sameCurveAsPoints();
    void bom_sameCurveAsWithout();
    void stdin_dashAndDevStdin_sameCurveAsFile();
    void binaryFormats_sameCurveAsText();
    void stationRecording_axisOption();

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
    // Issue 17: decimal commas were split into two fields and "0" kept, exit 0.
    QTest::newRow("decimal commas") << QByteArray("# rate\n0,2003\n0,1987\n-0,0012\n") << QStringList{QStringLiteral("--rate-hz"), QStringLiteral("1")}
                                    << "bad.txt:2: one comma between digits";
    QTest::newRow("binary input") << doubles({0.25, 0.5, 1.0, 2.0}) << QStringList{QStringLiteral("--rate-hz"), QStringLiteral("1")}
                                  << "bad.txt: binary data (a NUL byte at offset 0)";
    QTest::newRow("escape sequence") << QByteArray("1\n\x1b]0;owned\x07\n") << QStringList{QStringLiteral("--rate-hz"), QStringLiteral("1")}
                                     << "bad.txt:2: binary data";
    QTest::newRow("npy as text") << npyOf({1, 2, 3}) << QStringList{QStringLiteral("--rate-hz"), QStringLiteral("1"), QStringLiteral("--format"), QStringLiteral("text")}
                                 << "a NumPy .npy file, not text";
    QTest::newRow("bad format") << QByteArray("1\n") << QStringList{QStringLiteral("--rate-hz"), QStringLiteral("1"), QStringLiteral("--format"), QStringLiteral("xls")}
                                << "--format: 'xls' must be auto, text, f64 or npy";
    QTest::newRow("axis on text") << QByteArray("1\n") << QStringList{QStringLiteral("--rate-hz"), QStringLiteral("1"), QStringLiteral("--axis"), QStringLiteral("x")}
                                  << "--axis is for station recordings";
    QTest::newRow("constant input") << QByteArray(QByteArray("0.5\n").repeated(500)) << QStringList{QStringLiteral("--rate-hz"), QStringLiteral("100")}
                                    << "bad.txt: column 1 is constant: its deviation is 0 at every tau";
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
    QVERIFY2(printableAscii(r.err), r.err.toHex().constData());  // no input bytes echoed
}

void TstCliAdev::csv_17DigitsAsJson()
{
    const QStringList a = {nbs_, QStringLiteral("--rate-hz"), QStringLiteral("1")};
    const Run csv = runAdev(a + QStringList{QStringLiteral("--csv")});
    const Run json = runAdev(a + QStringList{QStringLiteral("--json")});
    QCOMPARE(csv.code, 0);
    const QJsonArray pts = QJsonDocument::fromJson(json.out).object()[QStringLiteral("channels")].toArray()[0].toObject()[QStringLiteral("points")].toArray();
    const QList<QByteArray> lines = csv.out.trimmed().split('\n');
    QCOMPARE(lines.size(), pts.size() + 1);
    for (qsizetype i = 0; i < pts.size(); ++i) {
        const QList<QByteArray> c = lines[i + 1].split(',');
        const QJsonObject p = pts[i].toObject();
        // Before: 10 significant digits; now every value reads back to the JSON's double.
        QCOMPARE(c[3].toDouble(), p[QStringLiteral("dev")].toDouble());
        QCOMPARE(c[4].toDouble(), p[QStringLiteral("ci_lo")].toDouble());
        QCOMPARE(c[5].toDouble(), p[QStringLiteral("ci_hi")].toDouble());
        QCOMPARE(c[6].toDouble(), p[QStringLiteral("edf")].toDouble());
    }
}

void TstCliAdev::decimalCommaOption_sameCurveAsPoints()
{
    QByteArray text = "rate\n";
    for (double y : nbs1000Rate())
        text += QByteArray::number(y, 'g', 17).replace('.', ',') + '\n';
    const QString path = write(QStringLiteral("comma.txt"), text);
    const QStringList a = {QStringLiteral("--rate-hz"), QStringLiteral("1"), QStringLiteral("--csv")};
    const Run refused = runAdev(QStringList{path} + a);
    QCOMPARE(refused.code, 2);
    QVERIFY2(refused.err.contains("comma.txt:2: ") && refused.err.contains("--decimal-comma"), refused.err.constData());
    const Run comma = runAdev(QStringList{path, QStringLiteral("--decimal-comma")} + a);
    QCOMPARE(comma.code, 0);
    QCOMPARE(comma.out, runAdev(QStringList{nbs_} + a).out);
    QVERIFY(devs(comma.out).first().startsWith("0.292231"));  // NIST SP 1065: 0.2922319
}

void TstCliAdev::bom_sameCurveAsWithout()
{
    QFile f(nbs_);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QByteArray text = f.readAll();
    text.remove(0, text.indexOf('\n') + 1);  // the comment line: the BOM goes before the first sample
    const QString path = write(QStringLiteral("bom.txt"), "\xEF\xBB\xBF" + text);
    const QStringList a = {QStringLiteral("--rate-hz"), QStringLiteral("1"), QStringLiteral("--json")};
    const Run r = runAdev(QStringList{path} + a);
    QCOMPARE(r.code, 0);
    // Before the fix the BOM made the first sample a header: 999 samples.
    QCOMPARE(QJsonDocument::fromJson(r.out).object()[QStringLiteral("samples")].toInt(), 1000);
    QCOMPARE(devs(runAdev({path, QStringLiteral("--rate-hz"), QStringLiteral("1"), QStringLiteral("--csv")}).out),
             devs(runAdev({nbs_, QStringLiteral("--rate-hz"), QStringLiteral("1"), QStringLiteral("--csv")}).out));
}

void TstCliAdev::stdin_dashAndDevStdin_sameCurveAsFile()
{
    QFile f(nbs_);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray text = f.readAll();
    const QStringList a = {QStringLiteral("--rate-hz"), QStringLiteral("1"), QStringLiteral("--csv")};
    const Run file = runAdev(QStringList{nbs_} + a);
    QCOMPARE(file.code, 0);
    for (const QString &name : {QStringLiteral("-"), QStringLiteral("/dev/stdin")}) {
        const Run r = runAdevStdin(QStringList{name} + a, text);  // a pipe: before, refused or "empty file"
        QVERIFY2(r.code == 0, r.err.constData());
        QCOMPARE(r.out, file.out);
    }
    const Run empty = runAdevStdin(QStringList{QStringLiteral("-")} + a, QByteArray());
    QCOMPARE(empty.code, 2);
    QVERIFY2(empty.err.startsWith("imualign adev: stdin: no data rows"), empty.err.constData());
}

void TstCliAdev::binaryFormats_sameCurveAsText()
{
    const std::vector<double> y = nbs1000Rate();
    const QStringList a = {QStringLiteral("--rate-hz"), QStringLiteral("1"), QStringLiteral("--csv")};
    const QList<QByteArray> want = devs(runAdev(QStringList{nbs_} + a).out);
    QCOMPARE(want.size(), 9);
    const QString f64 = write(QStringLiteral("nbs.f64"), doubles(y));
    const Run r1 = runAdev(QStringList{f64, QStringLiteral("--format"), QStringLiteral("f64")} + a);
    QVERIFY2(r1.code == 0, r1.err.constData());
    QCOMPARE(devs(r1.out), want);
    const QString npy = write(QStringLiteral("nbs.npy"), npyOf(y));
    QCOMPARE(devs(runAdev(QStringList{npy} + a).out), want);
    // gzip by the system's gzip (not our code), of the text and of the .npy.
    for (const QString &path : {nbs_, npy}) {
        QProcess gz;
        gz.start(QStringLiteral("gzip"), {QStringLiteral("-k"), QStringLiteral("-f"), path});
        if (!gz.waitForFinished(30000) || gz.exitCode() != 0)
            QSKIP("no gzip program on this machine");
        const Run r = runAdev(QStringList{path + QStringLiteral(".gz")} + a);
        QVERIFY2(r.code == 0, r.err.constData());
        QCOMPARE(devs(r.out), want);
    }
    // Three interleaved channels of float64: the second is the data.
    std::vector<double> three;
    for (double v : y)
        three.insert(three.end(), {0.0, v, 1.0});
    const QString inter = write(QStringLiteral("three.f64"), doubles(three));
    QCOMPARE(devs(runAdev(QStringList{inter, QStringLiteral("--format"), QStringLiteral("f64"), QStringLiteral("--f64-columns"),
                                      QStringLiteral("3"), QStringLiteral("--column"), QStringLiteral("2")} + a).out),
             want);
}

void TstCliAdev::stationRecording_axisOption()
{
    const std::vector<double> y = nbs1000Rate();
    const QString imr = dir_.filePath(QStringLiteral("slot0.imr"));
    {
        imualign::devices::RecordingWriter w(imr, QJsonObject{{"serial", "SN-ADEV-1"}});
        QVERIFY2(w.ok(), qPrintable(w.error()));
        std::vector<imualign::ImuSample> samples(y.size());
        for (std::size_t k = 0; k < y.size(); ++k) {
            samples[k].device_sequence = k;
            samples[k].gyro_dps = Eigen::Vector3d(0.5 * y[k], y[k], -y[k]);
        }
        QVERIFY(w.append(samples, imualign::DecodeCounters{}));
        w.close();
    }
    const QStringList a = {QStringLiteral("--rate-hz"), QStringLiteral("1"), QStringLiteral("--csv")};
    const QList<QByteArray> want = devs(runAdev(QStringList{nbs_} + a).out);
    const Run r = runAdev(QStringList{imr, QStringLiteral("--axis"), QStringLiteral("y")} + a);
    QVERIFY2(r.code == 0, r.err.constData());
    QCOMPARE(devs(r.out), want);
    const Run three = runAdev(QStringList{imr, QStringLiteral("--axis"), QStringLiteral("x,y,z"), QStringLiteral("--json")} +
                              QStringList{QStringLiteral("--rate-hz"), QStringLiteral("1")});
    QCOMPARE(three.code, 0);
    const QJsonArray ch = QJsonDocument::fromJson(three.out).object()[QStringLiteral("channels")].toArray();
    QCOMPARE(ch.size(), 3);
    QCOMPARE(ch[2].toObject()[QStringLiteral("axis")].toString(), QStringLiteral("z"));
    const Run bad = runAdev(QStringList{imr, QStringLiteral("--column"), QStringLiteral("2")} + a);
    QCOMPARE(bad.code, 2);
    QVERIFY2(bad.err.contains("use --axis"), bad.err.constData());
}

QTEST_GUILESS_MAIN(TstCliAdev)
#include "tst_cli_adev.moc"
