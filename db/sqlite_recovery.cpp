// Crash recovery of the SQLite store: a run still 'running' whose writer is
// gone was interrupted. Its record is completed at the next writer's open,
// in one transaction per run: the recordings the station announced are
// linked in raw_data with their SHA-256 as on disk (finished runs are
// immutable, so this is the last chance), the units without a verdict get
// 'error' with the reason "interrupted", and the run is sealed as aborted.
#include "imualign/db/sqlite_store.h"

#include "sqlite_impl.h"

#include "imualign/core/input_file.h"

#include <QCryptographicHash>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSysInfo>

#include <set>

#include <signal.h>
#include <unistd.h>

namespace imualign::db::detail {
namespace {

// The kernel's start time of a process (clock ticks since boot, /proc/PID/stat
// field 22): with the pid it names a process unambiguously, even after pid reuse.
}  // namespace

std::optional<qint64> processStartTicks(qint64 pid)
{
    QFile f(QStringLiteral("/proc/%1/stat").arg(pid));
    if (!f.open(QIODevice::ReadOnly))
        return std::nullopt;
    const QByteArray stat = f.readAll();
    const int close = stat.lastIndexOf(')');  // the command name may hold spaces
    if (close < 0)
        return std::nullopt;
    const QList<QByteArray> fields = stat.mid(close + 2).split(' ');
    // fields[0] is field 3 (state); field 22 is fields[19].
    if (fields.size() < 20)
        return std::nullopt;
    bool ok = false;
    const qint64 ticks = fields[19].toLongLong(&ok);
    return ok ? std::optional<qint64>(ticks) : std::nullopt;
}

namespace {

bool processAlive(qint64 pid, qint64 start_ticks)
{
    if (pid <= 0 || (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH))
        return false;
    const auto ticks = processStartTicks(pid);
    return ticks && *ticks == start_ticks;
}

struct Link {
    int slot = 0;
    QString path;
};

// The recordings a run announced (raw-data events), in order, without repeats.
std::vector<Link> announcedRecordings(const QSqlDatabase &db, qint64 run_id)
{
    QSqlQuery q = run(db, QStringLiteral("recover run"),
                      QStringLiteral("SELECT message FROM events WHERE run_id = ? AND kind = 'raw-data' ORDER BY id"), {run_id});
    std::vector<Link> out;
    std::set<std::pair<int, QString>> seen;
    while (q.next()) {
        const QJsonObject o = QJsonDocument::fromJson(q.value(0).toString().toUtf8()).object();
        const Link l{o.value(QLatin1String("slot")).toInt(-1), o.value(QLatin1String("path")).toString()};
        if (l.slot >= 0 && !l.path.isEmpty() && seen.insert({l.slot, l.path}).second)
            out.push_back(l);
    }
    return out;
}

// Links each announced recording that is a regular file with its SHA-256;
// returns a note on the ones that are not there ("" when all are).
QString linkRecordings(const QSqlDatabase &db, qint64 run_id)
{
    QStringList missing;
    for (const Link &l : announcedRecordings(db, run_id)) {
        QFile f(l.path);
        try {
            checkInputFile(l.path.toStdString(), kMaxRecordingBytes);
        } catch (const InputFileError &e) {
            missing << QStringLiteral("%1 (%2)").arg(l.path, QString::fromStdString(e.what()));
            continue;
        }
        QCryptographicHash h(QCryptographicHash::Sha256);
        if (!f.open(QIODevice::ReadOnly) || !h.addData(&f)) {
            missing << QStringLiteral("%1 (%2)").arg(l.path, f.errorString());
            continue;
        }
        run(db, QStringLiteral("recover run"),
            QStringLiteral("INSERT INTO raw_data (run_id, slot, path, sha256, bytes) SELECT ?, ?, ?, ?, ? "
                           "WHERE EXISTS (SELECT 1 FROM run_units WHERE run_id = ? AND slot = ?)"),
            {run_id, l.slot, l.path, QString::fromLatin1(h.result().toHex()), f.size(), run_id, l.slot});
    }
    return missing.isEmpty() ? QString() : QStringLiteral("; recordings not linked: %1").arg(missing.join(QStringLiteral(", ")));
}

}  // namespace

std::vector<InterruptedRun> interruptedRuns(const QSqlDatabase &db)
{
    QSqlQuery running = run(db, QStringLiteral("find interrupted runs"),
                            QStringLiteral("SELECT id, uuid, writer_host, writer_pid, writer_start_ticks FROM runs "
                                           "WHERE status = 'running' ORDER BY id"));
    std::vector<InterruptedRun> out;
    const QString host = QSysInfo::machineHostName();
    while (running.next()) {
        const bool here = running.value(2).toString() == host;
        const qint64 pid = running.value(3).toLongLong();
        if (here && !processAlive(pid, running.value(4).toLongLong()))
            out.push_back({running.value(0).toLongLong(), running.value(1).toString(), pid});
    }
    return out;
}

QStringList recoverInterruptedRuns(QSqlDatabase &db)
{
    QStringList recovered;
    const QString host = QSysInfo::machineHostName();
    for (const InterruptedRun &o : interruptedRuns(db)) {
        Transaction t(db, QStringLiteral("recover run %1").arg(o.uuid));
        const QString not_linked = linkRecordings(db, o.id);
        run(db, QStringLiteral("recover run %1").arg(o.uuid),
            QStringLiteral("UPDATE run_units SET verdict = 'error', failure_reason = 'interrupted' "
                           "WHERE run_id = ? AND verdict = 'pending'"),
            {o.id});
        const QString message =
            QStringLiteral("the station process (pid %1 on %2) ended while the run was running; marked aborted at the "
                           "next open%3")
                .arg(o.pid)
                .arg(host, not_linked);
        sealRun(db, o.id, RunStatus::Aborted, QStringLiteral("interrupted"), message.left(65536), QDateTime::currentDateTimeUtc());
        addEventRow(db, o.id, QStringLiteral("recovered"), QStringLiteral("station"), message.left(65536));
        t.commit();
        recovered << o.uuid;
    }
    return recovered;
}

}  // namespace imualign::db::detail
