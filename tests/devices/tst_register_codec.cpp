// Value encoding, checked against itself (round trips, hand-computed words)
// and against an independent implementation: pymodbus' BinaryPayloadBuilder.
#include "imualign/devices/register_codec.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTest>

#include <cmath>

using namespace imualign::devices;

namespace {

RegisterSpec spec(DataType type, Order word, Order byte, double scale = 1.0)
{
    RegisterSpec s;
    s.function = "x";
    s.type = type;
    s.word_order = word;
    s.byte_order = byte;
    s.scale = scale;
    return s;
}

const char *typeName(DataType t)
{
    switch (t) {
    case DataType::U16: return "u16";
    case DataType::I16: return "i16";
    case DataType::U32: return "u32";
    case DataType::I32: return "i32";
    case DataType::F32: return "f32";
    default: return "?";
    }
}

// pymodbus encodes each case; returns its registers, one list per case.
const char *kPeerScript = R"PY(
import json, sys
from pymodbus.payload import BinaryPayloadBuilder
from pymodbus.constants import Endian
E = {"big": Endian.Big, "little": Endian.Little}
out = []
for c in json.load(sys.stdin):
    b = BinaryPayloadBuilder(byteorder=E[c["byte"]], wordorder=E[c["word"]])
    t, v = c["type"], c["raw"]
    {"u16": b.add_16bit_uint, "i16": b.add_16bit_int, "u32": b.add_32bit_uint,
     "i32": b.add_32bit_int, "f32": b.add_32bit_float}[t](v if t == "f32" else int(v))
    out.append(b.to_registers())
print(json.dumps(out))
)PY";

}  // namespace

class TstRegisterCodec : public QObject {
    Q_OBJECT
private slots:
    void f32_wordAndByteOrders_data()
    {
        QTest::addColumn<int>("word");
        QTest::addColumn<int>("byte");
        QTest::addColumn<int>("w0");
        QTest::addColumn<int>("w1");
        // 1.5f = 0x3FC00000: A=3F B=C0 C=00 D=00
        QTest::newRow("ABCD") << int(Order::Big) << int(Order::Big) << 0x3FC0 << 0x0000;
        QTest::newRow("CDAB") << int(Order::Little) << int(Order::Big) << 0x0000 << 0x3FC0;
        QTest::newRow("BADC") << int(Order::Big) << int(Order::Little) << 0xC03F << 0x0000;
        QTest::newRow("DCBA") << int(Order::Little) << int(Order::Little) << 0x0000 << 0xC03F;
    }
    void f32_wordAndByteOrders()
    {
        QFETCH(int, word);
        QFETCH(int, byte);
        QFETCH(int, w0);
        QFETCH(int, w1);
        const RegisterSpec s = spec(DataType::F32, Order(word), Order(byte));
        const auto words = encodeValue(s, 1.5);
        QVERIFY(words.ok());
        QCOMPARE(words.value(), (std::vector<std::uint16_t>{std::uint16_t(w0), std::uint16_t(w1)}));
        QCOMPARE(decodeValue(s, words.value()), 1.5);
    }
    void scaledInteger_roundsAndRoundTrips()
    {
        const RegisterSpec s = spec(DataType::I32, Order::Little, Order::Big, 0.0001);
        const auto words = encodeValue(s, -123.45678);
        QVERIFY(words.ok());
        // raw -1234568 = 0xFFED2978, low word first
        QCOMPARE(words.value(), (std::vector<std::uint16_t>{0x2978, 0xFFED}));
        QCOMPARE(decodeValue(s, words.value()), -1234568 * 0.0001);
    }
    void outOfRange_isRefused_data()
    {
        QTest::addColumn<int>("type");
        QTest::addColumn<double>("value");
        QTest::newRow("u16 negative") << int(DataType::U16) << -1.0;
        QTest::newRow("u16 big") << int(DataType::U16) << 65536.0;
        QTest::newRow("i16 big") << int(DataType::I16) << 32768.0;
        QTest::newRow("i32 big") << int(DataType::I32) << 3e9;
        QTest::newRow("f32 huge") << int(DataType::F32) << 1e39;
        QTest::newRow("nan") << int(DataType::F32) << std::nan("");
    }
    void outOfRange_isRefused()
    {
        QFETCH(int, type);
        QFETCH(double, value);
        const auto w = encodeValue(spec(DataType(type), Order::Big, Order::Big), value);
        QVERIFY(!w.ok());
        QCOMPARE(w.error().code, DeviceError::Code::Refused);
        QVERIFY(w.error().context.find("function 'x'") != std::string::npos);
    }
    void everyTypeAndOrder_matchesPymodbus()
    {
        QJsonArray cases;
        std::vector<RegisterSpec> specs;
        std::vector<double> values;
        const std::vector<std::pair<DataType, std::vector<double>>> table = {
            {DataType::U16, {0, 1, 258, 65535}},
            {DataType::I16, {-32768, -2, 0, 300, 32767}},
            {DataType::U32, {0, 70000, 4294967295.0}},
            {DataType::I32, {-2147483648.0, -1234568, -1, 5, 2147483647.0}},
            {DataType::F32, {0.0, 1.5, -100.25, 123.456, -1e-7, 3.0e38}},
        };
        for (const auto &[type, list] : table)
            for (Order word : {Order::Big, Order::Little})
                for (Order byte : {Order::Big, Order::Little})
                    for (double v : list) {
                        specs.push_back(spec(type, word, byte));
                        values.push_back(v);
                        cases.append(QJsonObject{{QStringLiteral("type"), QLatin1String(typeName(type))},
                                                 {QStringLiteral("word"), word == Order::Big ? QStringLiteral("big") : QStringLiteral("little")},
                                                 {QStringLiteral("byte"), byte == Order::Big ? QStringLiteral("big") : QStringLiteral("little")},
                                                 {QStringLiteral("raw"), v}});
                    }
        QProcess py;
        py.start(QStringLiteral("/usr/bin/python3"), {QStringLiteral("-c"), QString::fromLatin1(kPeerScript)});
        if (!py.waitForStarted(5000))
            QSKIP("/usr/bin/python3 not available (scripts/setup installs python3-pymodbus)");
        py.write(QJsonDocument(cases).toJson(QJsonDocument::Compact));
        py.closeWriteChannel();
        QVERIFY(py.waitForFinished(30000));
        const QByteArray err = py.readAllStandardError();
        if (py.exitCode() != 0 && err.contains("No module named 'pymodbus'"))
            QSKIP("pymodbus not installed (scripts/setup installs python3-pymodbus)");
        QVERIFY2(py.exitCode() == 0, err.constData());
        const QJsonArray peer = QJsonDocument::fromJson(py.readAllStandardOutput()).array();
        QCOMPARE(peer.size(), cases.size());
        for (qsizetype i = 0; i < peer.size(); ++i) {
            std::vector<std::uint16_t> theirs;
            for (const QJsonValue &w : peer[i].toArray())
                theirs.push_back(static_cast<std::uint16_t>(w.toInt()));
            const auto ours = encodeValue(specs[size_t(i)], values[size_t(i)]);
            QVERIFY(ours.ok());
            const QByteArray what = QJsonDocument(cases[i].toObject()).toJson(QJsonDocument::Compact);
            QVERIFY2(ours.value() == theirs, what.constData());
            const double back = decodeValue(specs[size_t(i)], theirs);
            const double want = specs[size_t(i)].type == DataType::F32 ? double(float(values[size_t(i)])) : values[size_t(i)];
            QVERIFY2(back == want, what.constData());
        }
    }
};

QTEST_APPLESS_MAIN(TstRegisterCodec)
#include "tst_register_codec.moc"
