#pragma once
// Runs the real `imualign` executable (path from the IMUALIGN_CLI compile
// definition) and captures its exit code, stdout and stderr.

#include <QProcess>
#include <QString>
#include <QStringList>

namespace imualign::test {

struct CliRun {
    int exit_code = -1;  // -1: crashed or timed out
    QString out;
    QString err;
};

inline CliRun runCli(const QStringList &args, int timeout_ms = 30000)
{
    QProcess p;
    p.start(QStringLiteral(IMUALIGN_CLI), args);
    CliRun r;
    if (!p.waitForFinished(timeout_ms)) {
        p.kill();
        p.waitForFinished();
        r.err = QStringLiteral("timed out");
        return r;
    }
    r.exit_code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

}  // namespace imualign::test
