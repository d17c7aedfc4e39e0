// The station's refusals worded for the operator (ui/input_text.h): real
// InputErrors from station::prepareRun (the GUI's START goes through it)
// carry a code with parameters; the GUI's words name the slot from 1, say
// what to do, and never show the station's serial pattern (a regular
// expression) or a CLI option; the engineer's message (the CLI's) keeps it.
#include "imualign/station/station_session.h"
#include "imualign/ui/input_text.h"

#include <QRegularExpression>
#include <QtTest>

using namespace imualign;

namespace {

station::InputError refusalOf(const QStringList &serials)
{
    station::RunRequest rq;
    rq.profile = QStringLiteral("short");
    rq.serials = serials;
    try {
        station::prepareRun(rq);
    } catch (const station::InputError &e) {
        return e;
    }
    return station::InputError(station::RunInput::Units, QStringLiteral("(accepted)"));
}

const QRegularExpression kRegexLike(QStringLiteral("[\\[\\]\\\\^$*+{}|]|--units|--station|--profile"));

}  // namespace

class TstInputText : public QObject {
    Q_OBJECT

private slots:
    void serialRefusals_codedAndWordedWithoutThePattern_data()
    {
        QTest::addColumn<QStringList>("serials");
        QTest::addColumn<int>("problem");
        QTest::addColumn<int>("slot");
        QTest::addColumn<QString>("words");
        QTest::newRow("pattern") << QStringList{"A-1", "bad serial!"} << int(station::InputError::Problem::SerialPattern) << 1
                                 << "Slot 2: Refused: not a serial number of the units this station calibrates";
        QTest::newRow("duplicate") << QStringList{"A-1", "B-2", "A-1"} << int(station::InputError::Problem::SerialDuplicate) << 2
                                   << "Slot 3: Refused: this serial number is already in slot 1.";
        QTest::newRow("control character") << QStringList{QStringLiteral("A\x01")} << int(station::InputError::Problem::SerialNotAnId) << 0
                                           << "Slot 1: Refused: this is not a serial number";
        QTest::newRow("too many") << QStringList{"A-1", "A-2", "A-3", "A-4", "A-5"} << int(station::InputError::Problem::TooManySerials) << -1
                                  << "5 serial numbers, but the fixture has 4 slots";
    }
    void serialRefusals_codedAndWordedWithoutThePattern()
    {
        QFETCH(QStringList, serials);
        QFETCH(int, problem);
        QFETCH(int, slot);
        QFETCH(QString, words);
        const station::InputError e = refusalOf(serials);
        QCOMPARE(int(e.problem()), problem);
        QCOMPARE(e.slot(), slot);
        const QString gui = ui::inputRefusal(e);
        QVERIFY2(gui.startsWith(words), qPrintable(gui));
        QVERIFY2(!gui.contains(kRegexLike), qPrintable(gui));
        QCOMPARE(ui::refusalText(e), gui);  // the GUI's one entry for any exception
    }

    void engineerMessage_keepsThePattern()
    {
        const station::InputError e = refusalOf({"bad serial!"});
        QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("pattern")), e.what());
    }

    void stationFaults_namedForTheOperator()
    {
        const station::StationError port(QStringLiteral("slot 3: cannot open IMU port '/dev/ttyUSB2': No such file"),
                                         station::StationError::Problem::PortNotOpened, 2, QStringLiteral("cannot open IMU port '/dev/ttyUSB2'"));
        const QString t = ui::stationFault(port);
        QVERIFY2(t.startsWith(QStringLiteral("Slot 3: the unit's port did not open. Check the cable of slot 3")), qPrintable(t));
        QVERIFY(t.contains(QStringLiteral("/dev/ttyUSB2")));  // the engineer's detail, after the instruction
        QCOMPARE(ui::refusalText(port), t);
        const std::runtime_error other("something else");
        QCOMPARE(ui::refusalText(other), QStringLiteral("something else"));
    }
};

QTEST_MAIN(TstInputText)
#include "tst_input_text.moc"
