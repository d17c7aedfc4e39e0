// The noise page and its Allan plot (offscreen): a seeded synthetic static
// capture of known angle random walk, characterised by core
// characteriseStatic and shown through showRun() with the default profile's
// averaging decision; the no-data state; raw recordings opened from disk.
#include "pseudo_translation.h"
#include "synthetic_capture.h"

#include "imualign/core/profile.h"
#include "imualign/core/run_analysis.h"
#include "imualign/core/run_engine.h"
#include "imualign/devices/recording.h"
#include "imualign/devices/run_manifest.h"
#include "imualign/ui/allan_plot.h"
#include "imualign/ui/noise_page.h"

#include <QFile>
#include <QImage>
#include <QLabel>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QLocale>
#include <QTest>

using imualign::StaticNoise;
using imualign::ui::AllanPlot;
using imualign::ui::NoisePage;

namespace {

StaticNoise syntheticNoise(std::uint64_t seed, double arw = 0.3)
{
    imualign::test::SyntheticNoise o;
    o.seed = seed;
    o.arw_deg_per_rt_h = arw;
    const auto samples = imualign::test::syntheticCapture(o);
    return imualign::characteriseStatic(samples);
}

imualign::Profile defaultProfile()
{
    QFile f(QStringLiteral(":/imualign/profiles/default.json"));  // compiled into station
    if (!f.open(QIODevice::ReadOnly))
        qFatal("default profile resource missing");
    return imualign::parseProfile(f.readAll().toStdString(), "default.json");
}

int countNear(const QImage &img, const QColor &c, int x0 = 0, int x1 = -1, int tol = 40)
{
    if (x1 < 0)
        x1 = img.width() - 1;
    int n = 0;
    for (int y = 0; y < img.height(); ++y)
        for (int x = std::max(0, x0); x <= std::min(x1, img.width() - 1); ++x) {
            const QColor p = img.pixelColor(x, y);
            if (std::abs(p.red() - c.red()) + std::abs(p.green() - c.green()) + std::abs(p.blue() - c.blue()) <= tol)
                ++n;
        }
    return n;
}

QString cell(NoisePage &page, const char *table, int row, int col)
{
    auto *t = page.findChild<QTableWidget *>(QString::fromLatin1(table));
    return t && t->item(row, col) ? t->item(row, col)->text() : QString();
}

void writeText(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(bytes);
}

QByteArray textLines(const std::vector<imualign::ImuSample> &samples)
{
    QByteArray out = "# gx,gy,gz deg/s\n";
    for (const auto &s : samples)
        out += QByteArray::number(s.gyro_dps[0], 'g', 17) + ',' + QByteArray::number(s.gyro_dps[1], 'g', 17) + ',' +
               QByteArray::number(s.gyro_dps[2], 'g', 17) + '\n';
    return out;
}

}  // namespace

class TstNoisePage : public QObject {
    Q_OBJECT

private slots:
    void noData_showsItsMessage()
    {
        NoisePage page;
        page.resize(1280, 800);
        page.show();
        QVERIFY(!page.plot()->hasData());
        QCOMPARE(page.plot()->emptyMessage(), QStringLiteral("No static capture yet"));
        const QImage img = page.plot()->grab().toImage();
        for (int g = 0; g < 3; ++g)
            QCOMPARE(countNear(img, AllanPlot::gyroColor(g), 0, -1, 6), 0);
        // A run that ended before any static capture: the same state.
        page.showRun(imualign::RunReport{});
        QVERIFY(!page.plot()->hasData());
        QCOMPARE(page.plot()->emptyMessage(), QStringLiteral("No static capture yet"));
        QCOMPARE(cell(page, "noiseTerms", 0, 0), QStringLiteral("\u2014"));
    }

    void allanPlot_degenerateData_showsTheMessage()
    {
        AllanPlot plot;
        plot.resize(800, 500);
        plot.setStaticNoise(StaticNoise{});  // no curve points at all
        QVERIFY(!plot.hasData());
        QVERIFY(!plot.grab().isNull());
        imualign::ui::AllanSeries s;
        s.label = "degenerate";
        s.color = Qt::black;
        imualign::DevPoint zero;
        zero.tau_s = 1;
        zero.dev = 0;
        zero.n = 10;
        imualign::DevPoint nan = zero;
        nan.dev = std::nan("");
        imualign::DevPoint one_term = zero;
        one_term.dev = 0.01;
        one_term.n = 1;  // fewer than 2 terms: not an estimate
        s.points = {zero, nan, one_term};
        plot.setSeries({s});
        QVERIFY(!plot.hasData());
        plot.setMarkers({{-1, "negative"}, {std::nan(""), "nan"}});
        QVERIFY(plot.markers().empty());
        // One good point: a one-decade frame around it, marker inside.
        imualign::DevPoint good = zero;
        good.dev = 0.01;
        s.points = {good};
        plot.setSeries({s});
        plot.setMarkers({{2.0, "2 s"}});
        QVERIFY(plot.hasData());
        QCOMPARE(plot.log10TauMax() - plot.log10TauMin(), 1.0);
        QVERIFY(plot.markerXs()[0] > plot.plotRect().left() && plot.markerXs()[0] < plot.plotRect().right());
        QVERIFY(!plot.grab().isNull());
        plot.clear();
        QVERIFY(!plot.hasData());
        QVERIFY(plot.markers().empty());
        QCOMPARE(plot.emptyMessage(), QStringLiteral("No static capture yet"));
    }

    void showRun_arwInTableAndMarkersAtTheDecision_data()
    {
        QTest::addColumn<quint64>("seed");
        QTest::addColumn<double>("arw");
        QTest::newRow("seed 11, 0.3 deg/sqrt(h)") << quint64(11) << 0.3;
        QTest::newRow("seed 12, 0.3 deg/sqrt(h)") << quint64(12) << 0.3;
        QTest::newRow("seed 13, 0.6 deg/sqrt(h)") << quint64(13) << 0.6;
    }
    void showRun_arwInTableAndMarkersAtTheDecision()
    {
        QFETCH(quint64, seed);
        QFETCH(double, arw);
        const StaticNoise n = syntheticNoise(seed, arw);
        const imualign::Profile profile = defaultProfile();
        imualign::RunReport r;
        r.run_id = "run-under-test";
        imualign::UnitRunData a;
        a.slot = 1;
        a.serial = "SYN-0001";
        a.noise = n;
        imualign::UnitRunData b;
        b.slot = 2;
        b.serial = "SYN-0002";
        b.failure = "stream stopped at 3.0 s";
        r.data = {a, b};
        r.averaging = imualign::decideAveraging(profile, imualign::expandProfile(profile), {&n, nullptr});
        QCOMPARE(r.averaging.time_s.size(), std::size_t(2));  // 180 and 120 deg/s

        NoisePage page;
        page.resize(1280, 800);
        page.show();
        page.showRun(r);
        QCOMPARE(page.unitCount(), 2);
        QVERIFY(page.plot()->hasData());
        QCOMPARE(page.plot()->series().size(), std::size_t(3));

        // ARW per gyro: within the estimator's expected scatter of the known
        // value. The read-off's 1-sigma relative scatter is the curve's
        // relative confidence half-width where the -1/2 line touches; allow 3
        // of those (and the 1.5 % the touch-from-below read-off runs low).
        for (int g = 0; g < 3; ++g) {
            const imualign::TermReadOff &t = n.terms[std::size_t(g)].arw_deg_per_rt_h;
            QVERIFY(t.on_slope);
            double rel = 0;
            for (const imualign::DevPoint &p : n.curves[std::size_t(g)].points)
                if (std::abs(p.tau_s - t.tau_s) < 1e-12)
                    rel = (p.ci_hi - p.ci_lo) / (2 * p.dev);
            qInfo("gyro %d: ARW read off at tau %.4g s, relative CI half-width %.4f, value %.5f (known %.3f)", g, t.tau_s, rel,
                  t.value, arw);
            QVERIFY2(rel > 0 && rel < 0.1, qPrintable(QStringLiteral("gyro %1: rel %2 at tau %3").arg(g).arg(rel).arg(t.tau_s)));
            const QString shown = cell(page, "noiseTerms", g, 0);
            bool ok = false;
            const double v = shown.toDouble(&ok);
            QVERIFY2(ok, qPrintable(shown));
            QVERIFY2(std::abs(v - arw) <= arw * (3 * rel + 0.015),
                     qPrintable(QStringLiteral("gyro %1: shown %2, known %3, tolerance %4 %").arg(g).arg(shown).arg(arw).arg(100 * (3 * rel + 0.015))));
        }

        // The decision's times as markers, drawn where a log axis puts them.
        const auto &markers = page.plot()->markers();
        QCOMPARE(markers.size(), r.averaging.time_s.size());
        const std::vector<double> xs = page.plot()->markerXs();
        const double x1 = page.plot()->xForTau(1), x10 = page.plot()->xForTau(10);
        const QRectF plot = page.plot()->plotRect();
        const QImage img = page.plot()->grab().toImage();
        for (std::size_t i = 0; i < markers.size(); ++i) {
            QCOMPARE(markers[i].tau_s, r.averaging.time_s[i]);
            QVERIFY(markers[i].label.contains(QString::number(r.averaging.rates_dps[i], 'g', 6) + " deg/s"));
            QCOMPARE_LE(std::abs(xs[i] - (x1 + std::log10(markers[i].tau_s) * (x10 - x1))), 1e-6);
            QVERIFY(xs[i] > plot.left() && xs[i] < plot.right());
            // The dashed line is painted in that column (a third of the height at least).
            const int col = int(std::lround(xs[i]));
            QVERIFY2(countNear(img, AllanPlot::markerColor(), col - 1, col + 1) > plot.height() / 3,
                     qPrintable(QStringLiteral("marker %1 at x %2").arg(i).arg(xs[i])));
            QCOMPARE(cell(page, "averaging", int(i), 1), QString::number(r.averaging.time_s[i], 'f', 3));
        }
        // The curves are drawn, each gyro in its colour.
        for (int g = 0; g < 3; ++g)
            QVERIFY2(countNear(img, AllanPlot::gyroColor(g), int(plot.left()), int(plot.right())) > 150, qPrintable(QString::number(g)));

        // The unit that failed before its capture: the no-data state, with why.
        page.selectUnit(1);
        QVERIFY(!page.plot()->hasData());
        QVERIFY(page.plot()->emptyMessage().contains("stream stopped"));
        QVERIFY(page.plot()->markers().empty());
        QCOMPARE(cell(page, "noiseTerms", 0, 0), QStringLiteral("\u2014"));
        page.selectUnit(0);
        QVERIFY(page.plot()->hasData());
    }

    void loadRecording_textAndImr_thenMalformedKeepsThePlot()
    {
        QTemporaryDir dir;
        imualign::test::SyntheticNoise o;
        o.seconds = 20;
        o.seed = 21;
        const auto samples = imualign::test::syntheticCapture(o);
        NoisePage page;
        page.resize(1280, 800);
        page.show();

        const QString good = dir.filePath("static.csv");
        writeText(good, textLines(samples));
        QCOMPARE(page.loadRecording(good, o.rate_hz), QString());
        QVERIFY(page.plot()->hasData());
        QCOMPARE(page.unitCount(), 1);
        QVERIFY(!page.decision());
        QVERIFY(page.plot()->markers().empty());
        const auto before = page.plot()->series();
        QVERIFY(!before.empty() && !before[0].points.empty());
        // The same numbers characteriseStatic gives for these samples.
        const StaticNoise direct = imualign::characteriseStatic(samples);
        QCOMPARE(cell(page, "noiseTerms", 0, 0), QString::number(direct.terms[0].arw_deg_per_rt_h.value, 'f', 4));

        const QString bad = dir.filePath("bad.csv");
        writeText(bad, "# gx,gy,gz\n0.1,0.2,0.3\n0.1,0.2,0.3\n0.1,0.2,0.3\n0.1,abc,0.3\n");
        const QString err = page.loadRecording(bad, o.rate_hz);
        QVERIFY2(err.contains(bad + ":5"), qPrintable(err));
        QVERIFY(page.findChild<QLabel *>("recordingError")->isVisibleTo(&page));
        QVERIFY(page.findChild<QLabel *>("recordingError")->text().contains(bad + ":5"));
        QVERIFY(page.plot()->hasData());
        QCOMPARE(page.plot()->series().size(), before.size());
        QCOMPARE(page.plot()->series()[0].points.size(), before[0].points.size());
        QCOMPARE(page.plot()->series()[0].points[0].dev, before[0].points[0].dev);

        const QString short_file = dir.filePath("short.csv");
        writeText(short_file, "0.1,0.2,0.3\n0.1,0.2,0.3\n");
        QVERIFY(page.loadRecording(short_file, o.rate_hz).contains("only 2 samples"));
        const QString missing = dir.filePath("nope.imr");
        QVERIFY(page.loadRecording(missing).contains(missing));
        const QString broken = dir.filePath("broken.imr");
        writeText(broken, QByteArray("IMUREC\0\1", 8) + QByteArray(40, '\x7f'));
        QVERIFY(page.loadRecording(broken).contains("broken.imr"));
        QCOMPARE(page.plot()->series()[0].points[0].dev, before[0].points[0].dev);

        // A station recording (.imr): the whole file is the capture (no run.json beside it).
        const QString imr = dir.filePath("slot1.imr");
        {
            imualign::devices::RecordingWriter w(imr, QJsonObject{{"serial", "SYN-0001"}});
            QVERIFY2(w.ok(), qPrintable(w.error()));
            QVERIFY(w.append(samples, imualign::DecodeCounters{}));
            w.close();
        }
        QCOMPARE(page.loadRecording(imr), QString());
        QVERIFY(!page.findChild<QLabel *>("recordingError")->isVisibleTo(&page));
        QVERIFY(page.findChild<QLabel *>("pageSubtitle")->text().contains("whole recording"));
        QCOMPARE(cell(page, "noiseTerms", 0, 0), QString::number(direct.terms[0].arw_deg_per_rt_h.value, 'f', 4));

        // In a run directory (run.json beside it): only the static capture's
        // window, as `imualign analyze` takes it (the first 10 s here).
        imualign::devices::RunManifest m;
        m.run_uuid = QStringLiteral("0b7f6d1e-run");
        QFile profile(QStringLiteral(":/imualign/profiles/short.json"));
        QVERIFY(profile.open(QIODevice::ReadOnly));
        m.profile_json = QString::fromUtf8(profile.readAll());
        m.static_start_ns = 0;
        m.static_end_ns = 10'000'000'000;
        imualign::devices::ManifestUnit mu;
        mu.slot = 1;
        mu.serial = QStringLiteral("SYN-0001");
        mu.recording = QStringLiteral("slot1.imr");
        m.units = {mu};
        QString error;
        QVERIFY2(imualign::devices::writeManifest(dir.filePath("run.json"), m, &error), qPrintable(error));
        QCOMPARE(page.loadRecording(imr), QString());
        const QString subtitle = page.findChild<QLabel *>("pageSubtitle")->text();
        QVERIFY2(subtitle.contains("static capture window of run 0b7f6d1e-run") && subtitle.contains("4000 samples"),
                 qPrintable(subtitle));
        const std::vector<imualign::ImuSample> first(samples.begin(), samples.begin() + 4000);
        QCOMPARE(cell(page, "noiseTerms", 0, 0),
                 QString::number(imualign::characteriseStatic(first).terms[0].arw_deg_per_rt_h.value, 'f', 4));
    }

    void everyText_goesThroughTr()
    {
        imualign::test::PseudoTranslator pseudo;
        QVERIFY(QCoreApplication::installTranslator(&pseudo));
        const StaticNoise n = syntheticNoise(31);
        const imualign::Profile profile = defaultProfile();
        imualign::RunReport r;
        r.run_id = "run-texts";
        imualign::UnitRunData a;
        a.slot = 1;
        a.serial = "SYN-0001";
        a.noise = n;
        imualign::UnitRunData b = a;
        b.slot = 2;
        b.noise.reset();
        r.data = {a, b};
        r.averaging = imualign::decideAveraging(profile, imualign::expandProfile(profile), {&n, nullptr});
        NoisePage page;
        page.resize(1280, 800);
        page.show();
        int checked = 0;
        QStringList bad = imualign::test::untranslatedTexts(&page, &checked);
        page.showRun(r);
        bad += imualign::test::untranslatedTexts(&page, &checked);
        page.selectUnit(1);
        bad += imualign::test::untranslatedTexts(&page, &checked);
        QTemporaryDir dir;
        QVERIFY(!page.loadRecording(dir.filePath("missing.imr")).isEmpty());
        bad += imualign::test::untranslatedTexts(&page, &checked);
        QCoreApplication::removeTranslator(&pseudo);
        QVERIFY2(checked > 30, qPrintable(QString::number(checked)));
        QVERIFY2(bad.isEmpty(), qPrintable(bad.join('\n')));
    }

    // '.' is the decimal point whatever the locale (a German station types 0.2, not 0,2).
    void numbers_localeIndependent()
    {
        QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
        imualign::test::SyntheticNoise o;
        o.seconds = 2;
        QTemporaryDir dir;
        const QString path = dir.filePath("static.csv");
        writeText(path, textLines(imualign::test::syntheticCapture(o)));
        NoisePage page;
        QCOMPARE(page.loadRecording(path, 400.0), QString());
        QVERIFY(cell(page, "noiseTerms", 0, 0).contains('.'));
        QLocale::setDefault(QLocale::c());
    }
};

QTEST_MAIN(TstNoisePage)
#include "tst_noise_page.moc"
