// Reading sample columns from text/CSV files.
#include "imualign/core/allan_io.h"
#include "imualign/core/errors.h"

#include <QTemporaryDir>
#include <QTest>

#include <fstream>

using namespace imualign;

class TstAllanIo : public QObject {
    Q_OBJECT
private slots:
    void csvWithHeaderAndComments_readsColumns();
    void whitespaceSeparated_readsColumns();
    void longFile_crossesChunks();
    void badInput_throwsWithLine_data();
    void badInput_throwsWithLine();

private:
    std::string write(const QString &name, const std::string &text)
    {
        const std::string path = dir_.filePath(name).toStdString();
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }
    QTemporaryDir dir_;
};

void TstAllanIo::csvWithHeaderAndComments_readsColumns()
{
    const auto path = write("a.csv", "# gyro capture\ntime,gx,gy,gz\n0,1.5,2,3\n\n# pause\n0.1, -1e-3 ,2.5,3.5\r\n");
    const SampleColumns c = readSampleColumns(path, {2, 4});
    QVERIFY(c.had_header);
    QCOMPARE(c.rows, std::int64_t{2});
    QCOMPARE(c.columns[0], (std::vector<double>{1.5, -1e-3}));
    QCOMPARE(c.columns[1], (std::vector<double>{3, 3.5}));
    QVERIFY(c.columns[0].capacity() > c.columns[0].size());  // spare slot for the phase conversion
}

void TstAllanIo::whitespaceSeparated_readsColumns()
{
    const auto path = write("b.txt", "1 2\n3\t4\n  5   6\n+7E-001 8");  // no final newline; '+' and E exponent
    const SampleColumns c = readSampleColumns(path, {1});
    QCOMPARE(c.columns[0], (std::vector<double>{1, 3, 5, 0.7}));
}

void TstAllanIo::longFile_crossesChunks()
{
    std::string text;
    for (int i = 0; i < 300000; ++i)
        text += std::to_string(i) + ".25\n";  // ~2.6 MB: several 1 MiB chunks
    const SampleColumns c = readSampleColumns(write("c.txt", text), {1});
    QCOMPARE(c.rows, std::int64_t{300000});
    for (int i = 0; i < 300000; i += 997)
        QCOMPARE(c.columns[0][static_cast<std::size_t>(i)], i + 0.25);
}

void TstAllanIo::badInput_throwsWithLine_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("expected");
    QTest::newRow("empty") << "" << "no data rows";
    QTest::newRow("only comments") << "# nothing\n\n" << "no data rows";
    QTest::newRow("word in data") << "1\n2\nabc\n" << ":3: 'abc' in column 1 is not a number";
    QTest::newRow("nan") << "# c\n1\nnan\n" << ":3: 'nan' in column 1 is not a finite number";
    QTest::newRow("inf") << "1\n-inf\n" << ":2: '-inf' in column 1 is not a finite number";
    QTest::newRow("double sign") << "1\n+-2\n" << ":2: '+-2' in column 1 is not a number";
    QTest::newRow("missing column") << "1,2\n3\n" << ":2: column 2 missing";
}

void TstAllanIo::badInput_throwsWithLine()
{
    QFETCH(QString, text);
    QFETCH(QString, expected);
    const auto path = write("bad.txt", text.toStdString());
    const std::vector<int> cols = expected.contains(QStringLiteral("column 2")) ? std::vector<int>{2} : std::vector<int>{1};
    try {
        readSampleColumns(path, cols);
        QFAIL("no exception");
    } catch (const PreconditionError &e) {
        QVERIFY2(QString::fromUtf8(e.what()).contains(expected), e.what());
    }
}

QTEST_APPLESS_MAIN(TstAllanIo)
#include "tst_allan_io.moc"
