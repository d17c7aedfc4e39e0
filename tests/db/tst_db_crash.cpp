// Crash safety: a child process writing runs is killed with SIGKILL at many
// seeded points. After each kill the database opens, passes its integrity and
// chain check, holds every finished run unchanged, and shows the interrupted
// run as aborted with its committed steps.
#include "db_test_support.h"

#include "imualign/db/sqlite_store.h"

#include <QDeadlineTimer>
#include <QMap>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <random>

using namespace imualign::db;
using namespace imualign::db::test;

class TstDbCrash : public QObject {
    Q_OBJECT

private slots:
    void sigkillAtRandomPoints_nothingFinishedIsLost()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("crash.sqlite");
        std::mt19937 rng(4242);
        const int lines_per_run = kUnitsPerRun * kStepsPerUnit + 2;
        std::uniform_int_distribution<int> lines_before_kill(1, 3 * lines_per_run);

        QMap<QString, QString> finished_hash;  // uuid -> chain hash when first seen finished
        QMap<QString, int> finished_index;
        int next_index = 0;
        int kills_mid_run = 0;
        const int trials = 25;
        for (int trial = 0; trial < trials; ++trial) {
            QProcess writer;
            writer.setProcessChannelMode(QProcess::SeparateChannels);
            writer.start(QStringLiteral(DB_CRASH_WRITER), {path, QString::number(next_index)});
            QVERIFY2(writer.waitForStarted(10000), qPrintable(writer.errorString()));
            const int target = lines_before_kill(rng);
            QStringList lines;
            QByteArray pending;
            const QDeadlineTimer deadline(60000);
            while (lines.size() < target && !deadline.hasExpired()) {
                if (!writer.canReadLine() && !writer.waitForReadyRead(int(std::max<qint64>(1, deadline.remainingTime()))))
                    break;
                while (writer.canReadLine() && lines.size() < target)
                    lines << QString::fromUtf8(writer.readLine()).trimmed();
            }
            writer.kill();  // SIGKILL
            writer.waitForFinished(10000);
            while (writer.canReadLine())  // lines already written before the kill
                lines << QString::fromUtf8(writer.readLine()).trimmed();
            QVERIFY2(lines.size() >= target, qPrintable(QStringLiteral("trial %1: writer gave %2 lines: %3")
                                                            .arg(trial).arg(lines.size()).arg(QString::fromUtf8(writer.readAllStandardError()))));

            // What the writer reported as durable.
            QString open_uuid;
            int open_index = -1, open_steps = 0;
            for (const QString &line : lines) {
                const QStringList f = line.split(' ');
                if (f[0] == "begin") {
                    open_index = f[1].toInt();
                    open_uuid = f[2];
                    open_steps = 0;
                } else if (f[0] == "step") {
                    open_steps = f[2].toInt();
                } else if (f[0] == "finished") {
                    finished_index[f[2]] = f[1].toInt();
                    open_uuid.clear();
                }
            }

            SqliteStore store({path});
            const CheckReport c = store.check();
            QVERIFY2(c.ok(), qPrintable(QStringLiteral("trial %1: %2 %3").arg(trial).arg(c.integrity_message, c.problems.join("; "))));

            RawConnection raw(path);
            for (auto it = finished_index.constBegin(); it != finished_index.constEnd(); ++it) {
                const QString hash =
                    raw.scalar(QStringLiteral("SELECT chain_hash FROM runs WHERE uuid = '%1'").arg(it.key())).toString();
                QVERIFY2(hash.size() == 64, qPrintable(QStringLiteral("trial %1: finished run %2 lost").arg(trial).arg(it.key())));
                if (finished_hash.contains(it.key()))
                    QCOMPARE(hash, finished_hash[it.key()]);  // unchanged by later crashes and recoveries
                else
                    finished_hash[it.key()] = hash;
                // And its verdicts are what was written.
                for (int slot = 0; slot < kUnitsPerRun; ++slot) {
                    bool seen = false;
                    for (const HistoryRow &h : store.unitHistory(serialFor(it.value(), slot)))
                        if (h.run_uuid == it.key()) {
                            seen = true;
                            QVERIFY(h.verdict == resultFor(it.value(), slot).verdict);
                        }
                    QVERIFY(seen);
                }
            }
            if (!open_uuid.isEmpty()) {
                const QString status =
                    raw.scalar(QStringLiteral("SELECT status FROM runs WHERE uuid = '%1'").arg(open_uuid)).toString();
                const int steps = raw.scalar(QStringLiteral("SELECT COUNT(*) FROM steps s JOIN runs r ON r.id = s.run_id "
                                                            "WHERE r.uuid = '%1'").arg(open_uuid)).toInt();
                if (status == "aborted") {
                    ++kills_mid_run;
                    QVERIFY(store.recoveredRuns().contains(open_uuid));
                    // Every reported step is there; at most one more was committed before the kill.
                    QVERIFY2(steps >= open_steps && steps <= open_steps + 1,
                             qPrintable(QStringLiteral("trial %1: %2 steps stored, %3 reported").arg(trial).arg(steps).arg(open_steps)));
                } else {
                    // Killed after the finish committed but before it was reported.
                    QVERIFY2(status == "passed" || status == "failed", qPrintable(status));
                    QCOMPARE(steps, kUnitsPerRun * kStepsPerUnit);
                }
            }
            // Any run the writer began after its last report is recovered too.
            QCOMPARE(raw.scalar("SELECT COUNT(*) FROM runs WHERE status = 'running'").toInt(), 0);
            const int last_index = raw.scalar("SELECT MAX(sim_seed) FROM runs").toInt() - 1000;
            next_index = std::max(open_index, last_index) + 1;
        }
        QVERIFY2(kills_mid_run >= trials / 2, qPrintable(QStringLiteral("only %1 kills landed mid-run").arg(kills_mid_run)));
        QVERIFY(finished_hash.size() >= 5);
        qInfo("%d kills, %d mid-run, %d runs finished", trials, kills_mid_run, int(finished_hash.size()));
    }
};

QTEST_GUILESS_MAIN(TstDbCrash)
#include "tst_db_crash.moc"
