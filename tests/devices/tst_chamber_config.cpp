// Chamber register maps (the shipped ones and broken ones) and the station
// file's "chamber" section, with the messages that name what is wrong.
#include "imualign/devices/chamber_map.h"
#include "imualign/devices/station_config.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace imualign::devices;

namespace {

QByteArray mapJson(const QByteArray &functions, const QByteArray &extra = {})
{
    return "{\"version\": 1, \"name\": \"m\", " + extra + "\"functions\": {" + functions + "}}";
}

const QByteArray kPvSp = "\"process_value\": {\"kind\": \"input\", \"address\": 100, \"type\": \"i16\", \"scale\": 0.1},"
                         "\"set_point\": {\"kind\": \"holding\", \"address\": 300, \"type\": \"i16\", \"scale\": 0.1}";

QByteArray station(const QByteArray &chamber)
{
    return R"({"version": 1, "name": "s",
      "table": {"transport": "tcp", "tcp": {"host": "127.0.0.1", "port": 1502}, "register_map": "builtin"},
      "limits": {"max_rate_dps": 300, "max_accel_dps2": 200, "imu_range_dps": 450},
      "chamber": )" + chamber + "}";
}

const QByteArray kChamber = R"({"transport": "tcp", "tcp": {"host": "127.0.0.1", "port": 1503}, "register_map": "builtin",
      "limits": {"min_set_point_c": -40, "max_set_point_c": 85, "max_ramp_c_per_min": 3, "safe_set_point_c": 25},
      "table_inside": true})";

}  // namespace

class TstChamberConfig : public QObject {
    Q_OBJECT
private slots:
    void shippedMaps_parse()
    {
        const Outcome<ChamberMap> f4 = loadChamberMap(QStringLiteral(IMUALIGN_RESOURCES_DIR "/maps/watlow-f4.json"));
        QVERIFY2(f4.ok(), f4.ok() ? "" : f4.error().message().c_str());
        QVERIFY(!f4.value().verified);
        const RegisterSpec *pv = f4.value().find(chamber_fn::kProcessValue);
        const RegisterSpec *sp = f4.value().find(chamber_fn::kSetPoint);
        QVERIFY(pv && sp);
        QCOMPARE(pv->address, 100);
        QCOMPARE(sp->address, 300);
        QVERIFY(pv->type == DataType::I16 && sp->type == DataType::I16);
        QCOMPARE(sp->scale, 0.1);
        QVERIFY(!f4.value().find(chamber_fn::kRampRate) && !f4.value().find(chamber_fn::kRun));
        QCOMPARE(f4.value().expect.at("decimal_point"), 1u);
        const ChamberMap sim = defaultChamberMap();
        QVERIFY(sim.verified && sim.hasStatusBit("door_open") && sim.find(chamber_fn::kRampRate));
    }
    void brokenMap_isRefusedNamingTheEntry_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("text");
        QTest::newRow("no set point") << mapJson("\"process_value\": {\"kind\": \"input\", \"address\": 1, \"type\": \"u16\"}")
                                      << "missing required function 'set_point'";
        QTest::newRow("unknown function") << mapJson(kPvSp + ", \"humidity\": {\"kind\": \"input\", \"address\": 5, \"type\": \"u16\"}")
                                          << "function 'humidity' is neither one the chamber driver uses nor named in 'expect'";
        QTest::newRow("read-only set point")
            << mapJson("\"process_value\": {\"kind\": \"input\", \"address\": 100, \"type\": \"i16\"}, \"set_point\": {\"kind\": \"input\", \"address\": 300, \"type\": \"i16\"}")
            << "function 'set_point' is written by the driver: kind must be holding, got input";
        QTest::newRow("run on an input") << mapJson(kPvSp + ", \"run\": {\"kind\": \"discrete\", \"address\": 0}")
                                         << "function 'run' is written by the driver: kind must be coil or holding, got discrete";
        QTest::newRow("unknown bit") << mapJson(kPvSp + ", \"status\": {\"kind\": \"input\", \"address\": 1, \"type\": \"u16\", \"bits\": {\"smoke\": 3}}")
                                     << "function 'status': unknown bit 'smoke'";
        QTest::newRow("overlap") << mapJson(kPvSp + ", \"ramp_rate\": {\"kind\": \"holding\", \"address\": 300, \"type\": \"u16\"}")
                                 << "functions 'ramp_rate' and 'set_point' overlap at holding address 300";
        QTest::newRow("expect nothing") << mapJson(kPvSp, "\"expect\": {\"units\": 0}, ") << "expect.units names no entry of 'functions'";
        QTest::newRow("bad entry key") << mapJson(kPvSp + ", \"alarm_code\": {\"kind\": \"input\", \"adress\": 1}")
                                       << "function 'alarm_code': unknown key 'adress'";
        QTest::newRow("top key") << mapJson(kPvSp, "\"axes\": 2, ") << "top level: unknown key 'axes'";
    }
    void brokenMap_isRefusedNamingTheEntry()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, text);
        const Outcome<ChamberMap> m = parseChamberMap(json, QStringLiteral("m.json"));
        QVERIFY(!m.ok());
        QCOMPARE(m.error().code, DeviceError::Code::Config);
        QVERIFY2(QString::fromStdString(m.error().text).startsWith("chamber map m.json: " + text), m.error().text.c_str());
    }
    void stationChamberSection_parses()
    {
        const Outcome<StationConfig> c = parseStationConfig(station(kChamber), QStringLiteral("s.json"), QStringLiteral("/tmp"));
        QVERIFY2(c.ok(), c.ok() ? "" : c.error().message().c_str());
        QVERIFY(c.value().chamber);
        const ChamberStation &ch = *c.value().chamber;
        QCOMPARE(ch.chamber.link.port, 1503);
        QCOMPARE(ch.chamber.link.response_timeout_ms, 500);
        QCOMPARE(ch.chamber.limits.max_ramp_c_per_min, 3.0);
        QCOMPARE(ch.chamber.limits.safe_set_point_c, 25.0);
        QVERIFY(ch.table_inside);
        QCOMPARE(ch.register_map_path, QStringLiteral("builtin"));
        const Outcome<StationConfig> none = parseStationConfig(station("{}").replace(",\n      \"chamber\": {}", ""),
                                                               QStringLiteral("s.json"), QStringLiteral("/tmp"));
        QVERIFY(none.ok() && !none.value().chamber);
    }
    void shippedThermalStation_becomesTheChambersCapabilities()
    {
        const Outcome<StationConfig> c = loadStationConfig(QStringLiteral(IMUALIGN_RESOURCES_DIR "/stations/sim-thermal.json"));
        QVERIFY2(c.ok(), c.ok() ? "" : c.error().message().c_str());
        QVERIFY(c.value().chamber);
        const ChamberStation &ch = *c.value().chamber;
        QVERIFY(ch.register_map_path.endsWith(QStringLiteral("maps/imualign-sim-chamber.json")));
        QCOMPARE(QString::fromStdString(ch.chamber.map.name), QStringLiteral("imualign-sim chamber controller"));
        QCOMPARE(ch.sim_time_scale, 60.0);
        const imualign::StationCapabilities::Chamber caps = chamberCapabilities(ch);
        QCOMPARE(caps.min_set_point_c, -40.0);
        QCOMPARE(caps.max_set_point_c, 85.0);
        QCOMPARE(caps.max_ramp_c_per_min, 5.0);
        QVERIFY(caps.table_inside);
        // The same station without the chamber is resources/stations/sim.json.
        const Outcome<StationConfig> plain = loadStationConfig(QStringLiteral(IMUALIGN_RESOURCES_DIR "/stations/sim.json"));
        QVERIFY(plain.ok() && !plain.value().chamber);
        QCOMPARE(plain.value().fixture_slots.size(), c.value().fixture_slots.size());
    }
    void chamberWithoutRampRegister_offersNoRamp()
    {
        // The Watlow F4 map has no ramp_rate register: the station's ramp limit cannot be used.
        QByteArray chamber = kChamber;
        chamber.replace("\"register_map\": \"builtin\"", "\"register_map\": \"" IMUALIGN_RESOURCES_DIR "/maps/watlow-f4.json\"");
        const Outcome<StationConfig> c = parseStationConfig(station(chamber), QStringLiteral("s.json"), QStringLiteral("/tmp"));
        QVERIFY2(c.ok(), c.ok() ? "" : c.error().message().c_str());
        QCOMPARE(chamberCapabilities(*c.value().chamber).max_ramp_c_per_min, 0.0);
        QCOMPARE(c.value().chamber->sim_time_scale, 1.0);  // the default
    }
    void stationChamberSection_errorsNameTheKey_data()
    {
        QTest::addColumn<QByteArray>("from");
        QTest::addColumn<QByteArray>("to");
        QTest::addColumn<QString>("text");
        QTest::newRow("unknown key") << QByteArray("\"table_inside\": true") << QByteArray("\"inside\": true")
                                     << "unknown key 'chamber.inside'";
        QTest::newRow("transport") << QByteArray("\"transport\": \"tcp\"") << QByteArray("\"transport\": \"can\"")
                                   << "'chamber.transport' must be \"tcp\" or \"rtu\"";
        QTest::newRow("port") << QByteArray("\"port\": 1503") << QByteArray("\"port\": 0")
                              << "'chamber.tcp.port' must be an integer in [1, 65535]";
        QTest::newRow("safe outside") << QByteArray("\"safe_set_point_c\": 25") << QByteArray("\"safe_set_point_c\": 90")
                                      << "'chamber.limits.safe_set_point_c' (90.0) must lie within min_set_point_c .. max_set_point_c";
        QTest::newRow("min above max") << QByteArray("\"min_set_point_c\": -40") << QByteArray("\"min_set_point_c\": 85")
                                       << "'chamber.limits.min_set_point_c' must be below 'chamber.limits.max_set_point_c'";
        QTest::newRow("no ramp limit") << QByteArray("\"max_ramp_c_per_min\": 3, ") << QByteArray()
                                       << "missing key 'chamber.limits.max_ramp_c_per_min'";
        QTest::newRow("limit key") << QByteArray("\"max_ramp_c_per_min\"") << QByteArray("\"ramp\"")
                                   << "unknown key 'chamber.limits.ramp'";
        QTest::newRow("map file") << QByteArray("\"register_map\": \"builtin\"") << QByteArray("\"register_map\": \"nowhere.json\"")
                                  << "chamber.register_map: chamber map /tmp/nowhere.json: ";
        QTest::newRow("time scale") << QByteArray("\"table_inside\": true") << QByteArray("\"table_inside\": true, \"sim_time_scale\": 0.5")
                                    << "'chamber.sim_time_scale' must be a number in [1, 100000]";
    }
    void stationChamberSection_errorsNameTheKey()
    {
        QFETCH(QByteArray, from);
        QFETCH(QByteArray, to);
        QFETCH(QString, text);
        QByteArray chamber = kChamber;
        QVERIFY(chamber.contains(from));
        chamber.replace(from, to);
        const Outcome<StationConfig> c = parseStationConfig(station(chamber), QStringLiteral("s.json"), QStringLiteral("/tmp"));
        QVERIFY(!c.ok());
        QVERIFY2(QString::fromStdString(c.error().text).startsWith("station s.json: " + text), c.error().text.c_str());
    }
    void limitBeyondTheMapsRegister_isRefused()
    {
        // An unsigned set point register cannot hold -40 C.
        QTemporaryDir dir;
        QFile f(dir.filePath(QStringLiteral("u16.json")));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(mapJson("\"process_value\": {\"kind\": \"input\", \"address\": 100, \"type\": \"i16\", \"scale\": 0.1},"
                        "\"set_point\": {\"kind\": \"holding\", \"address\": 300, \"type\": \"u16\", \"scale\": 0.1}"));
        f.close();
        QByteArray chamber = kChamber;
        chamber.replace("\"register_map\": \"builtin\"", "\"register_map\": \"u16.json\"");
        const Outcome<StationConfig> c = parseStationConfig(station(chamber), QStringLiteral("s.json"), dir.path());
        QVERIFY(!c.ok());
        QCOMPARE(QString::fromStdString(c.error().text),
                 QStringLiteral("station s.json: 'chamber.limits.min_set_point_c' (-40.0) does not fit the map's set_point register"));
    }
};

QTEST_APPLESS_MAIN(TstChamberConfig)
#include "tst_chamber_config.moc"
