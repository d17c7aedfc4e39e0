#include "imualign/devices/register_map.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

using namespace imualign::devices;

namespace {

QJsonObject defaultObject() { return QJsonDocument::fromJson(defaultRegisterMapJson()).object(); }

QJsonObject withFunction(QJsonObject map, const QString &name, const QJsonValue &entry)
{
    QJsonObject f = map.value(QStringLiteral("functions")).toObject();
    if (entry.isUndefined())
        f.remove(name);
    else
        f[name] = entry;
    map[QStringLiteral("functions")] = f;
    return map;
}

QJsonObject entry(const QJsonObject &map, const QString &name)
{
    return map.value(QStringLiteral("functions")).toObject().value(name).toObject();
}

QByteArray bytes(const QJsonObject &o) { return QJsonDocument(o).toJson(); }

}  // namespace

class TstRegisterMap : public QObject {
    Q_OBJECT
private slots:
    void defaultMap_loadsWithEveryFunction()
    {
        const Outcome<RegisterMap> m = parseRegisterMap(defaultRegisterMapJson(), QStringLiteral("default"));
        QVERIFY2(m.ok(), m.ok() ? "" : m.error().message().c_str());
        QCOMPARE(m.value().axes, 1);
        const RegisterSpec &rate = m.value().at(fn::kRateCommand);
        QCOMPARE(rate.kind, RegisterKind::Holding);
        QCOMPARE(rate.address, 12);
        QCOMPARE(rate.type, DataType::F32);
        QCOMPARE(rate.words(), 2);
        QCOMPARE(m.value().at(fn::kMeasuredRate).word_order, Order::Little);
        QCOMPARE(m.value().at(fn::kPosition).scale, 0.0001);
        QCOMPARE(m.value().at(fn::kStatus).bits.at("at_rate"), 2);
        QCOMPARE(m.value().at(fn::kServoEnable).kind, RegisterKind::Coil);
    }
    void defaultMap_impliesTheClassicActions()
    {
        const RegisterMap m = defaultRegisterMap();
        for (const std::string &a : actionNames())
            QVERIFY2(m.action(a), a.c_str());
        const ActionStep &stop = m.action(act::kStop)->front();
        QCOMPARE(stop.function, std::string("command"));
        QCOMPARE(stop.value, 3.0);
        QCOMPARE(m.action(act::kDisable)->front().value, 0.0);
        QVERIFY(m.action(act::kHeartbeat)->front().counter);
    }
    void coilMap_loadsWithItsActionsAndWithoutTheOptionalFunctions()
    {
        const Outcome<RegisterMap> m = loadRegisterMap(QStringLiteral(IMUALIGN_RESOURCES_DIR "/maps/coil-table-example.json"));
        QVERIFY2(m.ok(), m.ok() ? "" : m.error().message().c_str());
        const RegisterMap &r = m.value();
        QVERIFY(!r.find(fn::kModelId) && !r.find(fn::kCommand) && !r.find(fn::kPositionCommand));
        QVERIFY(r.action(act::kRate) && r.action(act::kRate)->empty());
        QCOMPARE(r.action(act::kReset)->size(), std::size_t(2));
        QCOMPARE(r.action(act::kReset)->at(1).function, std::string("fault_reset"));
        QCOMPARE(r.at("stop_request").kind, RegisterKind::Coil);
        QCOMPARE(r.action(act::kEnable)->front().function, std::string("servo_enable"));
        QVERIFY(!r.action(act::kEStop) && !r.action(act::kPosition));
        QCOMPARE(r.missing(act::kEStop), std::string("the register map 'coil-commanded rate table (example)' has no 'estop' action "
                                                     "(neither actions.estop nor a 'command' value 'estop')"));
        QVERIFY(!r.hasStatusBit("in_motion") && r.hasStatusBit("enabled"));
    }
    void resourceFile_matchesCompiledInMap()
    {
        QFile f(QStringLiteral(IMUALIGN_RESOURCES_DIR "/maps/imualign-sim.json"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), defaultRegisterMapJson());
    }
    void multiAxis_addressesUseStride()
    {
        QJsonObject o = defaultObject();
        o[QStringLiteral("axes")] = 3;
        const Outcome<RegisterMap> m = parseRegisterMap(bytes(o), QStringLiteral("x"));
        QVERIFY(m.ok());
        QCOMPARE(m.value().address(m.value().at(fn::kRateCommand), 2), 212);
        QCOMPARE(m.value().address(m.value().at(fn::kHeartbeat), 2), 1);  // global
    }
    void badMap_isRefusedNamingTheEntry_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("message");
        const QJsonObject d = defaultObject();
        QJsonObject e;

        QTest::newRow("not json") << QByteArray("{nope") << "not valid JSON";
        QTest::newRow("duplicate key") << QByteArray("{\"version\": 1,\n \"version\": 1}") << "line 2, column 2: key \"version\" given twice";
        QJsonObject o = d;
        o[QStringLiteral("version")] = 2;
        QTest::newRow("version") << bytes(o) << "version 2 is not supported";
        o = d;
        o[QStringLiteral("colour")] = 1;
        QTest::newRow("unknown top key") << bytes(o) << "top level: unknown key 'colour'";
        e = entry(d, QStringLiteral("rate_command"));
        e[QStringLiteral("type")] = QStringLiteral("f64");
        QTest::newRow("unknown type") << bytes(withFunction(d, QStringLiteral("rate_command"), e))
                                      << "function 'rate_command': unknown type 'f64'";
        e = entry(d, QStringLiteral("rate_command"));
        e[QStringLiteral("kind")] = QStringLiteral("register");
        QTest::newRow("unknown kind") << bytes(withFunction(d, QStringLiteral("rate_command"), e))
                                      << "function 'rate_command': kind must be holding, input, coil or discrete";
        e = entry(d, QStringLiteral("rate_command"));
        e[QStringLiteral("word_order")] = QStringLiteral("middle");
        QTest::newRow("bad order") << bytes(withFunction(d, QStringLiteral("rate_command"), e))
                                   << "function 'rate_command': word_order must be \"big\" or \"little\"";
        e = entry(d, QStringLiteral("accel_limit"));
        e[QStringLiteral("address")] = 13;
        QTest::newRow("overlap") << bytes(withFunction(d, QStringLiteral("accel_limit"), e))
                                 << "functions 'accel_limit' and 'rate_command' overlap at holding address 13";
        o = d;
        o[QStringLiteral("axes")] = 2;
        o[QStringLiteral("axis_stride")] = 2;
        QTest::newRow("stride overlap") << bytes(o) << "overlap at";
        QTest::newRow("missing function") << bytes(withFunction(d, QStringLiteral("measured_rate"), QJsonValue::Undefined))
                                          << "missing required function 'measured_rate'";
        e = entry(d, QStringLiteral("rate_command"));
        e[QStringLiteral("kind")] = QStringLiteral("input");
        QTest::newRow("read-only command") << bytes(withFunction(d, QStringLiteral("rate_command"), e))
                                           << "function 'rate_command' is written by the driver: kind must be holding or coil, got input";
        e = entry(d, QStringLiteral("status"));
        QJsonObject bits = e.value(QStringLiteral("bits")).toObject();
        bits.remove(QStringLiteral("enabled"));
        e[QStringLiteral("bits")] = bits;
        QTest::newRow("missing bit") << bytes(withFunction(d, QStringLiteral("status"), e)) << "function 'status': missing bit 'enabled'";
        bits[QStringLiteral("enabled")] = 0;
        bits[QStringLiteral("ready")] = 9;
        e[QStringLiteral("bits")] = bits;
        QTest::newRow("unknown bit") << bytes(withFunction(d, QStringLiteral("status"), e)) << "function 'status': unknown bit 'ready'";
        bits.remove(QStringLiteral("ready"));
        bits.remove(QStringLiteral("estop"));
        bits[QStringLiteral("estop")] = 0;
        e[QStringLiteral("bits")] = bits;
        QTest::newRow("bit twice") << bytes(withFunction(d, QStringLiteral("status"), e)) << "function 'status': bit 0 is used twice";
        bits[QStringLiteral("estop")] = 16;
        e[QStringLiteral("bits")] = bits;
        QTest::newRow("bit range") << bytes(withFunction(d, QStringLiteral("status"), e))
                                   << "function 'status': bits.estop must be an integer in [0, 15]";
        e = entry(d, QStringLiteral("command"));
        e[QStringLiteral("values")] = QJsonObject{{QStringLiteral("rate"), 1}, {QStringLiteral("stpo"), 3}};
        QTest::newRow("unknown value") << bytes(withFunction(d, QStringLiteral("command"), e))
                                       << "function 'command': unknown value 'stpo' (rate, position, stop, estop, reset)";
        e[QStringLiteral("values")] = QJsonObject{{QStringLiteral("stop"), 3}};
        QTest::newRow("no way to start a rate") << bytes(withFunction(d, QStringLiteral("command"), e))
                                                << "missing action 'rate' (neither actions.rate nor a 'command' value 'rate'), which the station needs";
        QTest::newRow("no enable") << bytes(withFunction(d, QStringLiteral("servo_enable"), QJsonValue::Undefined))
                                   << "missing action 'enable' (neither actions.enable nor a 'servo_enable' function)";
        auto withActions = [&](const QJsonValue &actions) {
            QJsonObject m = d;
            m[QStringLiteral("actions")] = actions;
            return bytes(m);
        };
        auto one = [](const QString &action, const QJsonObject &step) { return QJsonObject{{action, QJsonArray{step}}}; };
        QTest::newRow("action: unknown name") << withActions(one(QStringLiteral("halt"), {{"write", "command"}, {"value", 3}}))
                                              << "action 'halt' is not one of enable, disable, rate, position, stop, estop, reset, heartbeat";
        QTest::newRow("action: unknown function") << withActions(one(QStringLiteral("stop"), {{"write", "stop_coil"}, {"value", 1}}))
                                                  << "action 'stop' step 1: writes 'stop_coil', which is not in 'functions'";
        QTest::newRow("action: read-only") << withActions(one(QStringLiteral("stop"), {{"write", "status"}, {"value", 1}}))
                                           << "action 'stop' step 1: writes 'status', which is read-only (input)";
        QTest::newRow("action: coil value") << withActions(one(QStringLiteral("enable"), {{"write", "servo_enable"}, {"value", 2}}))
                                            << "action 'enable' step 1: value of coil 'servo_enable' must be 0 or 1";
        QTest::newRow("action: no value") << withActions(one(QStringLiteral("stop"), {{"write", "command"}}))
                                          << "action 'stop' step 1: value must be a number or \"counter\"";
        QTest::newRow("action: unknown key") << withActions(one(QStringLiteral("stop"), {{"write", "command"}, {"value", 3}, {"wait", 1}}))
                                             << "action 'stop' step 1: unknown key 'wait'";
        QTest::newRow("action: empty") << withActions(QJsonObject{{"stop", QJsonArray{}}})
                                       << "action 'stop' is empty (only 'rate' may be";
        QTest::newRow("action: not a list") << withActions(QJsonObject{{"stop", 3}}) << "action 'stop' must be a list of at most 8 writes";
        e = entry(d, QStringLiteral("fault_code"));
        e[QStringLiteral("adress")] = 3;
        QTest::newRow("unknown entry key") << bytes(withFunction(d, QStringLiteral("fault_code"), e))
                                           << "function 'fault_code': unknown key 'adress'";
        e = entry(d, QStringLiteral("fault_code"));
        e[QStringLiteral("scale")] = 0;
        QTest::newRow("zero scale") << bytes(withFunction(d, QStringLiteral("fault_code"), e)) << "function 'fault_code': scale must be a non-zero number";
        e = entry(d, QStringLiteral("servo_enable"));
        e[QStringLiteral("type")] = QStringLiteral("f32");
        QTest::newRow("float coil") << bytes(withFunction(d, QStringLiteral("servo_enable"), e))
                                    << "function 'servo_enable': type 'f32' does not fit kind 'coil'";
        e = entry(d, QStringLiteral("fault_code"));
        e[QStringLiteral("address")] = 70000;
        QTest::newRow("address range") << bytes(withFunction(d, QStringLiteral("fault_code"), e))
                                       << "function 'fault_code': address must be an integer in [0, 65535]";
    }
    void badMap_isRefusedNamingTheEntry()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, message);
        const Outcome<RegisterMap> m = parseRegisterMap(json, QStringLiteral("bad.json"));
        QVERIFY(!m.ok());
        QCOMPARE(m.error().code, DeviceError::Code::Config);
        const QString text = QString::fromStdString(m.error().message());
        QVERIFY2(text.startsWith(QStringLiteral("register map bad.json: ")), qPrintable(text));
        QVERIFY2(text.contains(message), qPrintable(text));
    }
    void missingFile_isConfigError()
    {
        const Outcome<RegisterMap> m = loadRegisterMap(QStringLiteral("/nonexistent/map.json"));
        QVERIFY(!m.ok());
        QVERIFY(QString::fromStdString(m.error().text).contains(QStringLiteral("/nonexistent/map.json: cannot read")));
    }
};

QTEST_APPLESS_MAIN(TstRegisterMap)
#include "tst_register_map.moc"
