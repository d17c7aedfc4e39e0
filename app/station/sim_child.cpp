#include "imualign/station/sim_child.h"

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>

#include <cerrno>
#include <csignal>
#include <sys/prctl.h>
#include <unistd.h>

namespace imualign::station {

QString simExecutablePath()
{
    return QDir(QCoreApplication::applicationDirPath()).filePath(QStringLiteral("imualign-sim"));
}

SimChild::~SimChild() { stop(); }

void SimChild::stop()
{
    if (process_.state() != QProcess::NotRunning) {
        process_.terminate();
        if (!process_.waitForFinished(3000)) {
            process_.kill();
            process_.waitForFinished(3000);
        }
    }
    if (!dir_.isEmpty()) {
        QDir(dir_).removeRecursively();
        dir_.clear();
    }
}

QString SimChild::errorOutput()
{
    return QString::fromLocal8Bit(process_.readAllStandardError()).trimmed();
}

namespace {

// The ports' folders are named imualign-sim-<pid>-XXXXXX after the process
// that made them; one whose process is gone (a SIGKILLed run) is removed by
// the next simulated run, so none accumulate in the temporary directory.
void removeStalePortDirs()
{
    const QDir tmp = QDir::temp();
    const QRegularExpression name(QStringLiteral("^imualign-sim-(\\d+)-[A-Za-z0-9]{6}$"));
    for (const QFileInfo &fi : tmp.entryInfoList({QStringLiteral("imualign-sim-*")}, QDir::Dirs | QDir::NoDotAndDotDot)) {
        const auto m = name.match(fi.fileName());
        if (!m.hasMatch() || !fi.isDir() || fi.isSymLink() || fi.ownerId() != ::geteuid())
            continue;
        const pid_t pid = pid_t(m.captured(1).toLongLong());
        if (pid > 0 && pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH)
            QDir(fi.absoluteFilePath()).removeRecursively();
    }
}

}  // namespace

QString SimChild::start(const SimChildOptions &o)
{
    const QString exe = o.executable.isEmpty() ? simExecutablePath() : o.executable;
    if (!QFileInfo(exe).isExecutable())
        return QStringLiteral("--simulate: the simulator '%1' is not there (build the imualign-sim target)").arg(exe);
    removeStalePortDirs();
    QString tmpl = QDir::temp().filePath(QStringLiteral("imualign-sim-%1-XXXXXX").arg(::getpid()));
    QByteArray buf = tmpl.toLocal8Bit();
    if (!::mkdtemp(buf.data()))
        return QStringLiteral("--simulate: cannot create a directory for the simulated IMU ports in %1").arg(QDir::tempPath());
    dir_ = QString::fromLocal8Bit(buf);
    QStringList args{QStringLiteral("--modbus-tcp"), QStringLiteral("127.0.0.1:0"),
                     QStringLiteral("--imu-ports"), dir_,
                     QStringLiteral("--units"), QString::number(o.units),
                     QStringLiteral("--imu-seed"), QString::number(o.seed),
                     QStringLiteral("--seed"), QString::number(o.seed)};
    if (!o.truth_path.isEmpty())
        args << QStringLiteral("--truth") << o.truth_path;
    if (o.chamber)
        args << QStringLiteral("--chamber-tcp") << QStringLiteral("127.0.0.1:0");
    args << o.extra_args;
    process_.setProgram(exe);
    process_.setArguments(args);
    // The simulator must not outlive us, even after a SIGKILL.
    process_.setChildProcessModifier([] { ::prctl(PR_SET_PDEATHSIG, SIGTERM); });
    process_.start();
    if (!process_.waitForStarted(5000))
        return QStringLiteral("--simulate: cannot start '%1': %2").arg(exe, process_.errorString());
    const QRegularExpression listening(QStringLiteral("^listening on 127\\.0\\.0\\.1:(\\d+)$"));
    const QRegularExpression imu(QStringLiteral("^imu (\\d+) on (.+)$"));
    const QRegularExpression chamber(QStringLiteral("^chamber listening on 127\\.0\\.0\\.1:(\\d+) \\(time scale ([0-9.e+]+)\\)$"));
    QDeadlineTimer deadline(10000);
    QByteArray pending;
    while (port_ == 0 || int(imu_ports_.size()) < o.units || (o.chamber && chamber_port_ == 0)) {
        if (process_.state() == QProcess::NotRunning || deadline.hasExpired()) {
            const QString err = errorOutput();
            return QStringLiteral("--simulate: the simulator did not come up%1").arg(err.isEmpty() ? QString() : QStringLiteral(": ") + err);
        }
        process_.waitForReadyRead(int(std::max<qint64>(1, deadline.remainingTime())));
        pending += process_.readAllStandardOutput();
        qsizetype nl;
        while ((nl = pending.indexOf('\n')) >= 0) {
            const QString line = QString::fromLocal8Bit(pending.left(nl)).trimmed();
            pending.remove(0, nl + 1);
            if (const auto m = listening.match(line); m.hasMatch())
                port_ = m.captured(1).toInt();
            else if (const auto m2 = imu.match(line); m2.hasMatch())
                imu_ports_.push_back(m2.captured(2));
            else if (const auto m3 = chamber.match(line); m3.hasMatch()) {
                chamber_port_ = m3.captured(1).toInt();
                chamber_time_scale_ = m3.captured(2).toDouble();
            }
        }
    }
    return {};
}

}  // namespace imualign::station
