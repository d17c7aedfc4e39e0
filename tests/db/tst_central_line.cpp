// A line of stations: three stations (separate processes, each with its own
// SQLite file and station id) run simulated calibrations at the same time
// (`imualign run --simulate`, real transports), then replicate with
// `imualign db sync --once`; the central PostgreSQL database ends with
// exactly the union of their finished runs, and a second sync adds nothing.
#include "central_test_support.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

using namespace imualign::db;
using namespace imualign::db::test;

class TstCentralLine : public QObject {
    Q_OBJECT
private slots:
    void simulatedStations_replicateExactlyTheirRuns()
    {
        REQUIRE_PG();
        QTemporaryDir tmp;
        const CentralConfig c = serverConfig(freshDatabaseName(QStringLiteral("line")));
        QFile sim(QStringLiteral(IMUALIGN_STATIONS "/sim.json"));
        QVERIFY(sim.open(QIODevice::ReadOnly));
        const QJsonObject base = QJsonDocument::fromJson(sim.readAll()).object();
        constexpr int kStations = 3;
        QStringList dbs;
        std::vector<std::unique_ptr<QProcess>> runs;
        for (int s = 0; s < kStations; ++s) {
            QJsonObject st = base;
            st["id"] = QStringLiteral("line-st%1").arg(s);
            QJsonObject table = st["table"].toObject();
            table["register_map"] = QStringLiteral("builtin");
            st["table"] = table;
            const QString station = tmp.filePath(QStringLiteral("station%1.json").arg(s));
            QFile f(station);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(QJsonDocument(st).toJson());
            f.close();
            dbs << tmp.filePath(QStringLiteral("station%1.sqlite").arg(s));
            auto p = std::make_unique<QProcess>();
            p->start(QStringLiteral(IMUALIGN_CLI),
                     {"run", "--simulate", "--station", station, "--profile", "short", "--seed", QString::number(10 + s),
                      "--units", QStringLiteral("L%1-A,L%1-B").arg(s), "--db", dbs.last(), "--json", "--sim-arg=--imu-rate-hz=820"});
            QVERIFY(p->waitForStarted());
            runs.push_back(std::move(p));
        }
        for (int s = 0; s < kStations; ++s) {
            QVERIFY(runs[std::size_t(s)]->waitForFinished(240000));
            QVERIFY2(runs[std::size_t(s)]->exitCode() == 0,
                     runs[std::size_t(s)]->readAllStandardError().constData());
        }
        for (int round = 0; round < 2; ++round) {
            for (int s = 0; s < kStations; ++s) {
                QProcess sync;
                sync.setProcessEnvironment(centralEnv(c));
                sync.start(QStringLiteral(IMUALIGN_CLI), {"db", "sync", "--once", "--db", dbs[s]});
                QVERIFY(sync.waitForFinished(120000));
                QVERIFY2(sync.exitCode() == 0, sync.readAllStandardError().constData());
            }
            qint64 central_runs = 0;
            const QStringList problems = centralHoldsExactly(dbs, c, &central_runs);
            QVERIFY2(problems.isEmpty(), qPrintable(problems.join(QStringLiteral("; "))));
            QCOMPARE(central_runs, qint64(kStations));
        }
        // The line's view: one unit's history from the central database names its station.
        QProcess h;
        h.setProcessEnvironment(centralEnv(c));
        h.start(QStringLiteral(IMUALIGN_CLI), {"db", "history", "L2-B", "--central"});
        QVERIFY(h.waitForFinished(60000));
        QCOMPARE(h.exitCode(), 0);
        QVERIFY2(h.readAllStandardOutput().contains("line-st2"), "history --central does not show the station");
    }
};

QTEST_GUILESS_MAIN(TstCentralLine)
#include "tst_central_line.moc"
