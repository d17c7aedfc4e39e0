// The one rule for ids (serials, operators, station ids): printable text on
// one line, at most 256 characters; and messages that quote an id safely.
#include "imualign/core/id_text.h"

#include <QTest>

using namespace imualign;

class TstIdText : public QObject {
    Q_OBJECT

private slots:
    void printableIds_accepted_data()
    {
        QTest::addColumn<QByteArray>("id");
        QTest::newRow("plain") << QByteArray("SN-0001");
        QTest::newRow("spaces and punctuation") << QByteArray("Z */ int pwned(void) { return 42; } /*");
        QTest::newRow("formula-like") << QByteArray("=cmd|' /C calc'!A0");
        QTest::newRow("utf-8") << QByteArray("J\xc3\xb6rg M\xc3\xbcller");
        QTest::newRow("256 characters") << QByteArray(256, 'x');
        QTest::newRow("256 two-byte characters") << QByteArray(512, '\0').replace(QByteArray(2, '\0'), "\xc3\xa9");
    }
    void printableIds_accepted()
    {
        QFETCH(QByteArray, id);
        QCOMPARE(QString::fromStdString(idProblem(id.toStdString(), "serial")), QString());
    }

    void badIds_refused_data()
    {
        QTest::addColumn<QByteArray>("id");
        QTest::addColumn<QString>("why");
        QTest::newRow("newline") << QByteArray("SN1\noperator=x") << "control character";
        QTest::newRow("carriage return") << QByteArray("SN1\r") << "control character";
        QTest::newRow("escape") << QByteArray("SN\x1b[31m") << "control character";
        QTest::newRow("tab") << QByteArray("SN\t1") << "control character";
        QTest::newRow("NUL") << QByteArray("SN\0" "1", 4) << "control character";
        QTest::newRow("DEL") << QByteArray("SN\x7f") << "control character";
        QTest::newRow("C1 (U+0085)") << QByteArray("SN\xc2\x85") << "control character";
        QTest::newRow("line separator") << QByteArray("SN\xe2\x80\xa8x") << "line separator";
        QTest::newRow("bidi override") << QByteArray("SN\xe2\x80\xaex") << "bidirectional";
        QTest::newRow("invalid UTF-8") << QByteArray("SN\xff") << "UTF-8";
        QTest::newRow("overlong slash") << QByteArray("SN\xc0\xaf") << "UTF-8";
        QTest::newRow("257 characters") << QByteArray(257, 'x') << "longer than 256";
        QTest::newRow("10k characters") << QByteArray(10000, 'x') << "longer than 256";
        QTest::newRow("empty") << QByteArray() << "empty";
        QTest::newRow("blank") << QByteArray("   ") << "empty";
    }
    void badIds_refused()
    {
        QFETCH(QByteArray, id);
        QFETCH(QString, why);
        const QString msg = QString::fromStdString(idProblem(id.toStdString(), "--units: serial"));
        QVERIFY2(msg.contains(why), qPrintable(msg));
        QVERIFY(msg.startsWith(QStringLiteral("--units: serial")));
        // The message is one printable line of bounded length.
        QVERIFY2(msg.size() < 200, qPrintable(msg));
        for (const QChar c : msg)
            QVERIFY2(c.unicode() >= 0x20 && c.unicode() != 0x7f && c.unicode() != 0x2028 && c.unicode() != 0x202e, qPrintable(msg));
    }

    void quotedForMessage_escapesAndCuts()
    {
        QCOMPARE(QString::fromStdString(quotedForMessage("a\nb\x1b")), QStringLiteral("a\\x0Ab\\x1B"));
        QCOMPARE(QString::fromStdString(quotedForMessage("back\\slash")), QStringLiteral("back\\\\slash"));
        QCOMPARE(QString::fromStdString(quotedForMessage(std::string(10000, 'y'), 5)), QStringLiteral("yyyyy... (10000 characters)"));
        QCOMPARE(QString::fromStdString(quotedForMessage("\xc3\xa9t\xc3\xa9")), QString::fromUtf8("\xc3\xa9t\xc3\xa9"));
        QCOMPARE(QString::fromStdString(quotedForMessage("x\xff")), QStringLiteral("x\\xFF"));
    }
};

QTEST_APPLESS_MAIN(TstIdText)
#include "tst_id_text.moc"
