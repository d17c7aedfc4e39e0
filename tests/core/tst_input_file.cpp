// The strict, bounded reader of every input file: special files refused at
// once, a size cap, JSON syntax errors with line and column, a top-level
// array named, duplicate keys refused with the key and the line.
#include "imualign/core/input_file.h"

#include <QDeadlineTimer>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <sys/stat.h>
#include <unistd.h>

using namespace imualign;

namespace {

QString problem(const char *json) { return QString::fromStdString(strictJsonProblem(json)); }

QString readError(const QString &path, std::int64_t cap = kMaxJsonFileBytes)
{
    try {
        readStrictJsonFile(path.toStdString(), cap);
    } catch (const InputFileError &e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

}  // namespace

class TstInputFile : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

    QString write(const QString &name, const QByteArray &bytes)
    {
        QFile f(dir_.filePath(name));
        if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size())
            qFatal("cannot write %s", qPrintable(f.fileName()));
        return f.fileName();
    }

private slots:
    void duplicateKey_refusedWithKeyAndLine()
    {
        const QString why = problem("{\n  \"table\": {\n    \"max_rate_dps\": 50,\n    \"max_rate_dps\": 300\n  }\n}");
        QVERIFY2(why.contains(QStringLiteral("\"max_rate_dps\" given twice")), qPrintable(why));
        QVERIFY2(why.startsWith(QStringLiteral("line 4, column 5")), qPrintable(why));
        QVERIFY2(why.contains(QStringLiteral("first on line 3")), qPrintable(why));
    }

    void duplicateKey_escapedSpellingCaught()
    {
        const QString why = problem("{\"a\": 1, \"\\u0061\": 2}");
        QVERIFY2(why.contains(QStringLiteral("\"a\" given twice")), qPrintable(why));
    }

    void sameKeyInDifferentObjects_accepted()
    {
        QCOMPARE(problem("{\"a\": {\"k\": 1}, \"b\": {\"k\": 2}, \"c\": [{\"k\": 1}, {\"k\": 2}], \"d\": \"k\", \"k\": \"a\"}"), QString());
        QCOMPARE(problem("{\"list\": [\"a\", \"a\"], \"s\": \"{\\\"a\\\":1,\\\"a\\\":2}\"}"), QString());
    }

    void syntaxError_namesLineAndColumn()
    {
        const QString why = problem("{\n  \"a\": 1,\n  \"b\": [1 2],\n  \"c\": 3\n}");
        QVERIFY2(why.startsWith(QStringLiteral("line 3, column")), qPrintable(why));
        QVERIFY2(why.contains(QStringLiteral("not valid JSON")), qPrintable(why));
    }

    void topLevelArray_saysSo()
    {
        const QString why = problem("[1, 2]");
        QVERIFY2(why.contains(QStringLiteral("the top level is an array, not an object")), qPrintable(why));
        QVERIFY(!why.contains(QStringLiteral("no error occurred")));
    }

    void fifo_refusedAtOnce()
    {
        const QString fifo = dir_.filePath(QStringLiteral("station.json"));
        QCOMPARE(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
        const QDeadlineTimer t(5000);
        const QString why = readError(fifo);  // no writer: a blocking open would hang here
        QVERIFY(!t.hasExpired());
        QVERIFY2(why.contains(QStringLiteral("is a FIFO, not a regular file")), qPrintable(why));
    }

    void devZeroSymlink_refused()
    {
        const QString link = dir_.filePath(QStringLiteral("zero.json"));
        QCOMPARE(::symlink("/dev/zero", QFile::encodeName(link).constData()), 0);
        const QString why = readError(link);
        QVERIFY2(why.contains(QStringLiteral("character device, not a regular file")), qPrintable(why));
        QVERIFY2(QString::fromStdString([&] {
                     try {
                         checkInputFile(link.toStdString(), kMaxRecordingBytes);
                     } catch (const InputFileError &e) {
                         return std::string(e.what());
                     }
                     return std::string();
                 }()).contains(QStringLiteral("character device")),
                 "checkInputFile lets /dev/zero through");
    }

    void directory_refused() { QVERIFY(readError(dir_.path()).contains(QStringLiteral("a directory"))); }

    void oversizedFile_refusedBeforeReading()
    {
        const QString big = write(QStringLiteral("big.json"), "{\"a\": \"" + QByteArray(2000, 'x') + "\"}");
        const QString why = readError(big, 1000);
        QVERIFY2(why.contains(QStringLiteral("more than the 1000")), qPrintable(why));
        QCOMPARE(readError(big, 1 << 20), QString());
    }

    void missingFile_saysWhy() { QVERIFY(readError(dir_.filePath(QStringLiteral("nope.json"))).contains(QStringLiteral("No such file"))); }

    void regularFile_readWhole()
    {
        const QString f = write(QStringLiteral("ok.json"), "{\"k\": [1, 2, 3]}");
        QCOMPARE(QString::fromStdString(readStrictJsonFile(f.toStdString())), QStringLiteral("{\"k\": [1, 2, 3]}"));
    }
};

QTEST_GUILESS_MAIN(TstInputFile)
#include "tst_input_file.moc"
