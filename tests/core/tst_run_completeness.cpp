// A verdict only for what was measured: the recorded windows against the
// profile's plan, and a unit of an incomplete run never passes.
#include "imualign/core/run_completeness.h"

#include <QFile>
#include <QTest>

using namespace imualign;

namespace {

std::vector<PlannedWindow> plan()
{
    QFile f(QStringLiteral(IMUALIGN_PROFILE_DIR "/default.json"));
    if (!f.open(QIODevice::ReadOnly))
        qFatal("no default profile");
    return expandProfile(parseProfile(f.readAll().toStdString(), "default.json"));
}

// The windows a full run records for `p`.
std::vector<WindowStats> recorded(const std::vector<PlannedWindow> &p)
{
    std::vector<WindowStats> out;
    for (std::size_t i = 0; i < p.size(); ++i) {
        WindowStats w;
        w.window = int(i);
        w.step = p[i].step;
        w.phase = p[i].phase;
        w.axis = p[i].axis;
        w.commanded_rate_dps = p[i].rate_dps;
        w.t_start_ns = std::int64_t(i) * 10'000'000'000;
        w.t_end_ns = w.t_start_ns + 5'000'000'000;
        out.push_back(w);
    }
    return out;
}

}  // namespace

class TstRunCompleteness : public QObject {
    Q_OBJECT

private slots:
    void fullRun_complete()
    {
        const auto p = plan();
        QVERIFY(p.size() >= 12);
        const RunCompleteness c = checkCompleteness(p, recorded(p), true);
        QVERIFY(c.complete());
        QCOMPARE(QString::fromStdString(c.text()), QString());
        UnitAnalysis a;
        a.pass = true;
        requireComplete(a, c);
        QVERIFY(a.pass);
        QVERIFY(a.reasons.empty());
    }

    void killedRun_missingWindowsNamed()
    {
        const auto p = plan();
        auto w = recorded(p);
        w.resize(13);  // SIGKILLed 13 windows in
        const RunCompleteness c = checkCompleteness(p, w, true);
        QVERIFY(!c.complete());
        QCOMPARE(c.missing.size(), p.size() - 13);
        const QString text = QString::fromStdString(c.text());
        QVERIFY2(text.contains(QStringLiteral("%1 of %2 windows missing").arg(p.size() - 13).arg(p.size())), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("window 14 (")), qPrintable(text));  // the 14th, index 13
        QVERIFY2(text.contains(QString::fromStdString(p.back().axis)), qPrintable(text));
        UnitAnalysis a;
        a.pass = true;
        requireComplete(a, c);
        QVERIFY(!a.pass);
        QCOMPARE(QString::fromStdString(a.reasonText()), text);
    }

    void noStaticCapture_incomplete()
    {
        const auto p = plan();
        const RunCompleteness c = checkCompleteness(p, recorded(p), false);
        QVERIFY(!c.complete());
        QVERIFY(QString::fromStdString(c.text()).contains(QStringLiteral("no static capture")));
    }

    void mismatchedOrRepeatedWindows_countAsMissing()
    {
        const auto p = plan();
        auto w = recorded(p);
        w[2].commanded_rate_dps = -w[2].commanded_rate_dps;  // another rate than planned
        w[4].t_end_ns = w[4].t_start_ns;                     // zero length
        w[6] = w[5];                                         // window 5 twice, 6 never
        const RunCompleteness c = checkCompleteness(p, w, true);
        QCOMPARE(c.missing.size(), std::size_t(4));  // 2, 4, 5 (twice) and 6
        QVERIFY(QString::fromStdString(c.missing[0]).startsWith(QStringLiteral("window 3 (")));  // index 2, counted from 1
    }
};

QTEST_GUILESS_MAIN(TstRunCompleteness)
#include "tst_run_completeness.moc"
