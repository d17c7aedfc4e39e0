// The "done when" of issue 15 against a controller and IMUs the project did not
// write: coil_table_peer.py (pymodbus, Modbus TCP unit 7, commands on coils,
// slow to report enabled, keeps its set point across a stop) streaming four
// text-line IMUs at 1000 Hz (coil_table_imus.py: rad/s, swapped axes, a counter
// and the temperature first) that sense its table about the mount the operator
// set. `imualign run` with only resources/stations/coil-table-peer.json and the
// map, no --simulate: this test is the operator, it remounts the fixture through
// the peer's mount register (holding 101, written with pymodbus) and answers the
// CLI's prompt on stdin, the first one after a minute. The peer's truth file
// gives the true M of each unit; its test registers count the enables, the
// enables that had a set point to resume, and the peak rate.
#include "station_banner.h"
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <Eigen/Dense>

#include <cmath>
#include <csignal>
#include <optional>

namespace {

const QString kPython = QStringLiteral("/usr/bin/python3");
constexpr int kUnits = 4;
constexpr double kRateHz = 1000;
constexpr int kFirstPromptWaitMs = 60000;

Eigen::Matrix3d matrix(const QJsonValue &v)
{
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            m(i, j) = v[i][j].toDouble(std::nan(""));
    return m;
}

// Largest off-diagonal of M_true * M^-1 - I, in degrees: the misalignment left
// after the correction the station computed.
double residualDeg(const Eigen::Matrix3d &M_true, const Eigen::Matrix3d &Minv)
{
    Eigen::Matrix3d e = M_true * Minv - Eigen::Matrix3d::Identity();
    e.diagonal().setZero();
    return e.cwiseAbs().maxCoeff() * 180.0 / M_PI;
}

// `imualign run --json` read event by event while it runs.
struct RunEvents {
    QProcess proc;
    QByteArray pending;
    QList<QJsonObject> events;
    QString err;

    // The next event, or nothing by the deadline (ms from now) or at the end.
    std::optional<QJsonObject> next(int timeout_ms)
    {
        QElapsedTimer t;
        t.start();
        for (;;) {
            pending += proc.readAllStandardOutput();
            err += QString::fromUtf8(proc.readAllStandardError());
            const qsizetype nl = pending.indexOf('\n');
            if (nl >= 0) {
                const QJsonObject o = QJsonDocument::fromJson(pending.left(nl)).object();
                pending.remove(0, nl + 1);
                if (!o.isEmpty())
                    events << o;
                if (!o.isEmpty())
                    return o;
                continue;
            }
            if (t.elapsed() >= timeout_ms || proc.state() == QProcess::NotRunning)
                return std::nullopt;
            proc.waitForReadyRead(int(std::min<qint64>(500, timeout_ms - t.elapsed())));
        }
    }
    std::optional<QJsonObject> until(const QString &kind, int timeout_ms)
    {
        QElapsedTimer t;
        t.start();
        while (t.elapsed() < timeout_ms) {
            const std::optional<QJsonObject> e = next(int(timeout_ms - t.elapsed()));
            if (!e || e->value("event").toString() == kind)
                return e;
        }
        return std::nullopt;
    }
    int finish(int timeout_ms)
    {
        if (!proc.waitForFinished(timeout_ms)) {
            proc.kill();
            proc.waitForFinished();
            return -1;
        }
        while (next(0)) {
        }
        return proc.exitStatus() == QProcess::NormalExit ? proc.exitCode() : -1;
    }
};

}  // namespace

class TstCoilPeerRun : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QProcess peer_;
    int port_ = 0;
    QStringList imus_;
    QString station_;
    QString peer_map_;

    // The peer's registers through an independent pymodbus client
    // (modbus_peer.py) and a map of its test registers; nullopt if it failed.
    std::optional<QJsonObject> peerIo(const QStringList &read, const QJsonArray &write = {})
    {
        const QJsonObject cfg{{"transport", "tcp"}, {"host", "127.0.0.1"}, {"port", port_}, {"unit", 7},
                              {"map", peer_map_}, {"read", QJsonArray::fromStringList(read)}, {"write", write}};
        QProcess p;
        p.start(kPython, {QStringLiteral(IMUALIGN_TESTS_DIR "/modbus_peer.py"),
                          QString::fromUtf8(QJsonDocument(cfg).toJson(QJsonDocument::Compact))});
        if (!p.waitForFinished(30000) || p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0) {
            qWarning("modbus_peer.py: %s", p.readAllStandardError().constData());
            return std::nullopt;
        }
        const QJsonObject o = QJsonDocument::fromJson(p.readAllStandardOutput()).object();
        QJsonObject values;
        for (const QString &name : read)
            values[name] = o.value(name).toObject().value("value");
        return values;
    }
    double peerValue(const QString &name)
    {
        const std::optional<QJsonObject> v = peerIo({name});
        return v ? v->value(name).toDouble(std::nan("")) : std::nan("");
    }
    bool mount(const QString &axis)
    {
        static const QStringList codes{"+x", "-x", "+y", "-y", "+z", "-z"};
        const int code = int(codes.indexOf(axis)) + 1;
        return code > 0 && peerIo({QStringLiteral("mount")}, QJsonArray{QJsonArray{"mount", code}})
                               .value_or(QJsonObject())
                               .value("mount")
                               .toInt() == code;
    }
    QJsonArray truthUnits()
    {
        QFile f(QDir(dir_.path()).filePath(QStringLiteral("truth.json")));
        return f.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(f.readAll()).object().value("units").toArray() : QJsonArray();
    }
    void startRun(RunEvents &run, const QString &serial_prefix, const QString &db)
    {
        QStringList serials;
        for (int k = 0; k < kUnits; ++k)
            serials << QStringLiteral("%1%2").arg(serial_prefix).arg(k + 1);
        run.proc.start(QStringLiteral(IMUALIGN_CLI), {"run", "--station", station_, "--profile", "short", "--units", serials.join(','),
                                                      "--json", "--db", dir_.filePath(db)});
    }
    void writeStation();
    void writePeerMap();

private slots:
    void initTestCase();
    void cleanupTestCase()
    {
        peer_.terminate();
        if (!peer_.waitForFinished(5000))
            peer_.kill();
    }
    void operatorWaitsAMinute_runPassesWithTheTrueM();
    void sigtermMidWindow_stoppedAndEnableDoesNotTurn();
};

void TstCoilPeerRun::initTestCase()
{
    QVERIFY(dir_.isValid());
    peer_.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    peer_.start(kPython, {QStringLiteral(IMUALIGN_TESTS_DIR "/coil_table_peer.py"), "--port", "0", "--enable-delay-ms", "400",
                          "--imus", QString::number(kUnits), "--imu-dir", dir_.path(), "--imu-rate-hz", QString::number(kRateHz),
                          "--imu-seed", "15", "--latitude", "48.1"});
    QVERIFY(peer_.waitForStarted(10000));
    const bool banner = imualign::test::readStationBanner(peer_, kUnits, 60000, port_, imus_);
    QVERIFY2(banner && port_ > 0 && imus_.size() == kUnits, qPrintable(QStringLiteral("port %1, %2 IMUs").arg(port_).arg(imus_.size())));
    QCOMPARE(truthUnits().size(), kUnits);
    writeStation();
    if (QTest::currentTestFailed())
        return;
    writePeerMap();
}

// The example station (only a map and slot keys), pointed at this peer's port and ptys.
void TstCoilPeerRun::writeStation()
{
    QFile in(QStringLiteral(IMUALIGN_RESOURCES_DIR "/stations/coil-table-peer.json"));
    QVERIFY(in.open(QIODevice::ReadOnly));
    QJsonObject s = QJsonDocument::fromJson(in.readAll()).object();
    QJsonObject table = s.value("table").toObject();
    QJsonObject tcp = table.value("tcp").toObject();
    tcp["port"] = port_;
    table["tcp"] = tcp;
    table["register_map"] = QStringLiteral(IMUALIGN_RESOURCES_DIR "/maps/coil-table-example.json");
    s["table"] = table;
    QJsonObject fixture = s.value("fixture").toObject();
    QJsonArray slot_list = fixture.value("slots").toArray();
    QCOMPARE(slot_list.size(), kUnits);
    for (int k = 0; k < kUnits; ++k) {
        QJsonObject slot = slot_list[k].toObject();
        slot["port"] = imus_[k];
        slot_list[k] = slot;
    }
    fixture["slots"] = slot_list;
    s["fixture"] = fixture;
    station_ = dir_.filePath(QStringLiteral("station.json"));
    QFile out(station_);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(QJsonDocument(s).toJson());
}

// The product map's functions plus the peer's test registers, for modbus_peer.py.
void TstCoilPeerRun::writePeerMap()
{
    QFile in(QStringLiteral(IMUALIGN_RESOURCES_DIR "/maps/coil-table-example.json"));
    QVERIFY(in.open(QIODevice::ReadOnly));
    QJsonObject functions = QJsonDocument::fromJson(in.readAll()).object().value("functions").toObject();
    functions["mount"] = QJsonObject{{"kind", "holding"}, {"address", 101}, {"type", "u16"}};
    functions["peak_reset"] = QJsonObject{{"kind", "holding"}, {"address", 102}, {"type", "u16"}};
    functions["enables"] = QJsonObject{{"kind", "input"}, {"address", 6}, {"type", "u16"}};
    functions["stale_enables"] = QJsonObject{{"kind", "input"}, {"address", 7}, {"type", "u16"}};
    functions["peak_rate"] = QJsonObject{{"kind", "input"}, {"address", 8}, {"type", "u32"}, {"word_order", "little"}, {"scale", 0.001}};
    peer_map_ = dir_.filePath(QStringLiteral("peer-registers.json"));
    QFile out(peer_map_);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(QJsonDocument(QJsonObject{{"functions", functions}}).toJson());
}

// A minute at the first mount prompt, the others answered at once; the run
// enables the slow drive itself, passes every unit, and its correction leaves
// at most 0.01 deg of true misalignment.
void TstCoilPeerRun::operatorWaitsAMinute_runPassesWithTheTrueM()
{
    const std::optional<QJsonObject> before = peerIo({"status", "enables", "stale_enables"});
    QVERIFY(before);
    QCOMPARE(int(before->value("status").toDouble()) & 1, 0);  // disabled: nobody ran `table enable`
    RunEvents run;
    startRun(run, QStringLiteral("CP"), QStringLiteral("wait.sqlite"));
    int prompts = 0;
    qint64 first_wait_ms = 0;
    for (;;) {
        const std::optional<QJsonObject> e = run.next(180000);
        QVERIFY2(e, qPrintable(run.err));
        const QString kind = e->value("event").toString();
        if (kind == QLatin1String("result"))
            break;
        if (kind != QLatin1String("prompt"))
            continue;
        const QString axis = e->value("fixture_axis_up").toString();
        QVERIFY2(mount(axis), qPrintable(axis));
        if (++prompts == 1) {
            QCOMPARE(axis, QStringLiteral("+z"));
            QElapsedTimer waited;
            waited.start();
            while (waited.elapsed() < kFirstPromptWaitMs) {  // the run waits: no event comes, it keeps running
                const std::optional<QJsonObject> more = run.next(int(kFirstPromptWaitMs - waited.elapsed()));
                QVERIFY2(!more, more ? QJsonDocument(*more).toJson().constData() : "");
                QVERIFY2(run.proc.state() == QProcess::Running, qPrintable(run.err));
            }
            first_wait_ms = waited.elapsed();
        }
        run.proc.write("\n");
    }
    const int rc = run.finish(60000);
    const QJsonObject result = run.events.last();
    QVERIFY2(rc == 0, qPrintable(QStringLiteral("exit %1: %2 %3").arg(rc).arg(result.value("message").toString(), run.err)));
    QCOMPARE(prompts, 3);
    QCOMPARE(result.value("status").toString(), QStringLiteral("passed"));
    QVERIFY(result.value("table_stopped").toBool());

    // The streams: a minute drained at the prompt, nothing lost in a window.
    const QJsonArray streams = result.value("streams").toArray();
    QCOMPARE(streams.size(), kUnits);
    for (const QJsonValue &s : streams) {
        const double drained = s["samples_drained_in_prompts"].toDouble(), lost = s["samples_lost"].toDouble();
        qInfo("stream slot %d: %.0f lines, %.0f drained during the prompts (first prompt %lld ms), %.0f lost, %.0f dropped, "
              "measured %.1f Hz",
              s["slot"].toInt(), s["frames_ok"].toDouble(), drained, first_wait_ms, lost, s["dropped_frames"].toDouble(),
              s["measured_rate_hz"].toDouble());
        QVERIFY2(drained >= 0.95 * kRateHz * kFirstPromptWaitMs / 1000.0, qPrintable(QString::number(drained)));
        QCOMPARE(lost, 0.0);
        QCOMPARE(s["dropped_frames"].toDouble(), 0.0);
        QVERIFY(std::abs(s["measured_rate_hz"].toDouble() - kRateHz) < 0.02 * kRateHz);
    }

    // Every unit against the truth: verdict, residual of the correction, coverage of the 95 % intervals.
    const QJsonArray units = result.value("units").toArray(), truth = truthUnits();
    QCOMPARE(units.size(), kUnits);
    int inside = 0;
    double worst = 0;
    for (int k = 0; k < kUnits; ++k) {
        const QJsonObject u = units[k].toObject();
        QCOMPARE(u.value("slot").toInt(), truth[k]["slot"].toInt());
        QCOMPARE(u.value("verdict").toString(), QStringLiteral("pass"));
        const Eigen::Matrix3d Mt = matrix(truth[k]["M_true"]), M = matrix(u.value("M")), Mu = matrix(u.value("M_u"));
        const double r = residualDeg(Mt, matrix(u.value("Minv")));
        worst = std::max(worst, r);
        int in = 0;
        double worst_z = 0;  // the largest |M - M_true| in standard uncertainties
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                in += std::abs(M(i, j) - Mt(i, j)) <= 1.96 * Mu(i, j) ? 1 : 0;
                worst_z = std::max(worst_z, std::abs(M(i, j) - Mt(i, j)) / Mu(i, j));
            }
        inside += in;
        qInfo("unit %s: true residual misalignment %.5f deg, %d of 9 true M elements inside the 95 %% intervals "
              "(largest error %.2f u)",
              qPrintable(u.value("serial").toString()), r, in, worst_z);
        QVERIFY2(r <= 0.01, qPrintable(QString::number(r)));
    }
    qInfo("worst true residual %.5f deg; %d of %d elements inside their 95 %% intervals", worst, inside, 9 * kUnits);
    QVERIFY2(inside >= 28, qPrintable(QString::number(inside)));  // of 36; 95 % expects 34.2

    // The run enabled the drive itself, never with a set point to resume, and left it stopped.
    const std::optional<QJsonObject> after = peerIo({"status", "enables", "stale_enables", "measured_rate", "rate_command"});
    QVERIFY(after);
    QVERIFY(after->value("enables").toInt() > before->value("enables").toInt());
    QCOMPARE(after->value("stale_enables").toInt(), before->value("stale_enables").toInt());
    QCOMPARE(int(after->value("status").toDouble()) & 1, 0);
    QVERIFY(std::abs(after->value("measured_rate").toDouble()) <= 0.05);
    QCOMPARE(after->value("rate_command").toDouble(), 0.0);
}

// SIGTERM while the table turns for a window: exit 3, the table stopped and its
// set point zeroed. Then the drive is given a stale 90 deg/s set point through
// its front panel (the peer's own register write); `imualign table enable`
// must not make it turn.
void TstCoilPeerRun::sigtermMidWindow_stoppedAndEnableDoesNotTurn()
{
    RunEvents run;
    startRun(run, QStringLiteral("CT"), QStringLiteral("abort.sqlite"));
    const std::optional<QJsonObject> p = run.until(QStringLiteral("prompt"), 120000);
    QVERIFY2(p, qPrintable(run.err));
    QVERIFY(mount(p->value("fixture_axis_up").toString()));
    run.proc.write("\n");
    QVERIFY2(run.until(QStringLiteral("progress"), 120000), qPrintable(run.err));  // the static capture and the first window
    QElapsedTimer t;
    t.start();
    double rate = 0;
    while (std::abs(rate) < 89.9 && t.elapsed() < 30000)  // the next window's rate
        rate = peerValue(QStringLiteral("measured_rate"));
    QVERIFY2(std::abs(rate) >= 89.9, qPrintable(QString::number(rate)));
    ::kill(pid_t(run.proc.processId()), SIGTERM);
    QCOMPARE(run.finish(60000), 3);
    QCOMPARE(run.events.last().value("status").toString(), QStringLiteral("aborted"));
    const std::optional<QJsonObject> stopped = peerIo({"status", "measured_rate", "rate_command", "stale_enables"});
    QVERIFY(stopped);
    QCOMPARE(int(stopped->value("status").toDouble()) & 1, 0);
    QVERIFY(std::abs(stopped->value("measured_rate").toDouble()) <= 0.05);
    const double left = stopped->value("rate_command").toDouble();
    qInfo("after SIGTERM at %.1f deg/s the drive holds the set point %.4f deg/s", rate, left);
    QCOMPARE(left, 0.0);  // the signal's stop path zeroed it
    // The stale 90 deg/s of issue 15 (left by another tool, or a station
    // killed outright), put on the drive through its front panel.
    // With an acceleration too: the drive recomputes it from holding 2-3 on
    // every set point write, and a 0 there would make it creep (0.001 deg/s^2).
    const std::optional<QJsonObject> stale =
        peerIo({"rate_command", "accel_limit"}, QJsonArray{QJsonArray{"accel_limit", 100.0}, QJsonArray{"rate_command", 90.0}});
    QVERIFY(stale);
    QCOMPARE(stale->value("rate_command").toDouble(), 90.0);
    QCOMPARE(stale->value("accel_limit").toDouble(), 100.0);
    QVERIFY(peerIo({"peak_rate"}, QJsonArray{QJsonArray{"peak_reset", 1}}));

    QProcess enable;
    enable.start(QStringLiteral(IMUALIGN_CLI), {"table", "--station", station_, "enable"});
    QVERIFY(enable.waitForFinished(30000));
    QVERIFY2(enable.exitCode() == 0, enable.readAllStandardError().constData());
    // Enabled, and for the next 1.5 s the measured rate stays at rest (a drive
    // that resumed the stale set point reaches 90 deg/s in 0.9 s at 100 deg/s^2;
    // by hand: 90.0 deg/s peak 2 s after such an enable).
    t.restart();
    double peak = 0;
    int polls = 0;
    do {
        peak = std::max(peak, peerValue(QStringLiteral("peak_rate")));
        ++polls;
    } while (t.elapsed() < 1500 || polls < 2);
    const std::optional<QJsonObject> now = peerIo({"status", "rate_command", "stale_enables", "peak_rate"});
    QVERIFY(now);
    peak = std::max(peak, now->value("peak_rate").toDouble());
    qInfo("after 'table enable': peak rate %.4f deg/s over %lld ms, set point %.4f deg/s", peak, t.elapsed(),
          now->value("rate_command").toDouble());
    QCOMPARE(int(now->value("status").toDouble()) & 1, 1);
    QVERIFY2(peak <= 0.05, qPrintable(QString::number(peak)));
    QCOMPARE(now->value("rate_command").toDouble(), 0.0);
    QCOMPARE(now->value("stale_enables").toInt(), stopped->value("stale_enables").toInt());
    QProcess disable;
    disable.start(QStringLiteral(IMUALIGN_CLI), {"table", "--station", station_, "disable"});
    QVERIFY(disable.waitForFinished(30000));
    QCOMPARE(disable.exitCode(), 0);
}

QTEST_GUILESS_MAIN(TstCoilPeerRun)
#include "tst_coil_peer_run.moc"
