// Tau grids and their limits.
#include "imualign/core/allan.h"
#include "imualign/core/errors.h"

#include <QTest>

using namespace imualign;
using Ms = std::vector<std::int64_t>;

class TstAllanTaus : public QObject {
    Q_OBJECT
private slots:
    void grids_giveExpectedFactors_data();
    void grids_giveExpectedFactors();
    void badGridText_throws_data();
    void badGridText_throws();
    void listBeyondData_throwsTooFewSamples();
    void allTooLarge_refusedWithReason();
    void tooFewSamples_throws();
};

Q_DECLARE_METATYPE(Ms)

void TstAllanTaus::grids_giveExpectedFactors_data()
{
    QTest::addColumn<QString>("grid");
    QTest::addColumn<int>("kind");
    QTest::addColumn<qint64>("n_phase");
    QTest::addColumn<double>("rate");
    QTest::addColumn<Ms>("expected");
    const int oadev = static_cast<int>(DevKind::OverlappingAllan);
    const int mdev = static_cast<int>(DevKind::ModifiedAllan);
    QTest::newRow("octave oadev 1001") << "octave" << oadev << qint64(1001) << 1.0 << Ms{1, 2, 4, 8, 16, 32, 64, 128, 256};
    QTest::newRow("octave mdev 1001") << "octave" << mdev << qint64(1001) << 1.0 << Ms{1, 2, 4, 8, 16, 32, 64, 128, 256};
    QTest::newRow("octave mdev 700") << "octave" << mdev << qint64(700) << 1.0 << Ms{1, 2, 4, 8, 16, 32, 64, 128};
    QTest::newRow("decade oadev 1001") << "decade" << oadev << qint64(1001) << 1.0 << Ms{1, 2, 4, 10, 20, 40, 100, 200, 400};
    QTest::newRow("per-decade:3") << "per-decade:3" << oadev << qint64(1001) << 1.0 << Ms{1, 2, 5, 10, 22, 46, 100, 215, 464};
    QTest::newRow("list at 100 Hz") << "list:0.01,0.1,1.5" << oadev << qint64(1001) << 100.0 << Ms{1, 10, 150};
    QTest::newRow("all oadev 11") << "all" << oadev << qint64(11) << 1.0 << Ms{1, 2, 3, 4, 5};
}

void TstAllanTaus::grids_giveExpectedFactors()
{
    QFETCH(QString, grid);
    QFETCH(int, kind);
    QFETCH(qint64, n_phase);
    QFETCH(double, rate);
    QFETCH(Ms, expected);
    QCOMPARE(tauGridFactors(parseTauGrid(grid.toStdString()), static_cast<DevKind>(kind), n_phase, rate), expected);
}

void TstAllanTaus::badGridText_throws_data()
{
    QTest::addColumn<QString>("text");
    QTest::newRow("unknown") << "octaves";
    QTest::newRow("per-decade zero") << "per-decade:0";
    QTest::newRow("per-decade fraction") << "per-decade:2.5";
    QTest::newRow("list negative") << "list:1,-2";
    QTest::newRow("list word") << "list:1,x";
    QTest::newRow("list empty") << "list:";
}

void TstAllanTaus::badGridText_throws()
{
    QFETCH(QString, text);
    QVERIFY_THROWS_EXCEPTION(PreconditionError, parseTauGrid(text.toStdString()));
}

void TstAllanTaus::listBeyondData_throwsTooFewSamples()
{
    try {
        tauGridFactors(parseTauGrid("list:600"), DevKind::OverlappingAllan, 1001, 1.0);
        QFAIL("no exception");
    } catch (const PreconditionError &e) {
        QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("too few samples")), e.what());
    }
    QVERIFY_THROWS_EXCEPTION(PreconditionError, tauGridFactors(parseTauGrid("list:0.001"), DevKind::OverlappingAllan, 1001, 100.0));
}

void TstAllanTaus::allTooLarge_refusedWithReason()
{
    try {
        tauGridFactors(parseTauGrid("all"), DevKind::OverlappingAllan, 10000001, 2460.0);
        QFAIL("no exception");
    } catch (const PreconditionError &e) {
        QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("over a minute")), e.what());
    }
    // Under the cap it is allowed; the slower estimators reach the cap sooner.
    QCOMPARE(tauGridFactors(parseTauGrid("all"), DevKind::OverlappingAllan, 300001, 1.0).size(), std::size_t{150000});
    QVERIFY(allTauSecondsEstimate(DevKind::OverlappingAllan, 300001) < kAllTauMaxSeconds);
    QVERIFY(allTauSecondsEstimate(DevKind::ModifiedAllan, 300001) > kAllTauMaxSeconds);
    QVERIFY_THROWS_EXCEPTION(PreconditionError, tauGridFactors(parseTauGrid("all"), DevKind::ModifiedAllan, 300001, 1.0));
}

void TstAllanTaus::tooFewSamples_throws()
{
    QVERIFY_THROWS_EXCEPTION(PreconditionError, tauGridFactors(parseTauGrid("octave"), DevKind::OverlappingAllan, 2, 1.0));
    QVERIFY_THROWS_EXCEPTION(PreconditionError, tauGridFactors(parseTauGrid("octave"), DevKind::OverlappingHadamard, 3, 1.0));
}

QTEST_APPLESS_MAIN(TstAllanTaus)
#include "tst_allan_taus.moc"
