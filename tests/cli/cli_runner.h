#pragma once
// Runs the real `imualign` executable (path from the IMUALIGN_CLI compile
// definition) and captures its exit code, stdout and stderr.

#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QList>
#include <QProcess>
#include <QString>
#include <QStringList>

#include <algorithm>
#include <optional>

namespace imualign::test {

struct CliRun {
    int exit_code = -1;  // -1: crashed or timed out
    QString out;
    QString err;
};

// The CLI; with `input`, that on its stdin, then closed (without, stdin stays
// an open pipe, as before).
inline CliRun runCli(const QStringList &args, int timeout_ms = 30000, const std::optional<QByteArray> &input = std::nullopt)
{
    QProcess p;
    p.start(QStringLiteral(IMUALIGN_CLI), args);
    CliRun r;
    if (input && p.waitForStarted()) {
        p.write(*input);
        p.closeWriteChannel();
    }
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

// A PDF's text (pdftotext -layout), or a null string when it cannot be run.
inline QString pdfText(const QString &pdf)
{
    QProcess p;
    p.start(QStringLiteral("pdftotext"), {QStringLiteral("-layout"), pdf, QStringLiteral("-")});
    if (!p.waitForFinished(60000) || p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0)
        return {};
    return QString::fromUtf8(p.readAllStandardOutput());
}

// The simulated IMUs stream at a third of their 2460 Hz in the run tests: on a
// loaded 2-core CI machine a starved reader thread loses frames at the pty,
// which a run rightly fails on (dropped-frame limit); throughput at the full
// rate is bench_imu_stream's job. The estimates do not depend on the rate
// (white noise density is per sqrt(Hz)).
inline QString simRateArg() { return QStringLiteral("--sim-arg=--imu-rate-hz=820"); }

// The last line of an `imualign run --json` event stream, when it is the
// result event; empty otherwise.
inline QJsonObject resultEvent(const QString &out)
{
    const QStringList lines = out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    if (lines.isEmpty())
        return {};
    const QJsonObject o = QJsonDocument::fromJson(lines.last().toUtf8()).object();
    return o.value("event").toString() == QLatin1String("result") ? o : QJsonObject();
}

// `imualign run --json` (or any CLI verb with JSON lines) read event by event as
// it runs: the events so far, stderr so far, the process to write to.
struct EventStream {
    QProcess proc;
    QByteArray pending;
    QList<QJsonObject> events;
    QString err;

    void start(const QStringList &args)
    {
        proc.start(QStringLiteral(IMUALIGN_CLI), args);
    }
    // The next JSON event, waiting for it until the deadline (ms from now).
    std::optional<QJsonObject> next(int timeout_ms)
    {
        QElapsedTimer t;
        t.start();
        for (;;) {
            const qsizetype nl = pending.indexOf('\n');
            if (nl >= 0) {
                const QByteArray line = pending.left(nl);
                pending.remove(0, nl + 1);
                const QJsonObject o = QJsonDocument::fromJson(line).object();
                if (!o.isEmpty()) {
                    events << o;
                    return o;
                }
                continue;
            }
            if (t.elapsed() >= timeout_ms || proc.state() == QProcess::NotRunning) {
                pending += proc.readAllStandardOutput();
                if (pending.indexOf('\n') >= 0)
                    continue;
                return std::nullopt;
            }
            proc.waitForReadyRead(int(std::min<qint64>(500, timeout_ms - t.elapsed())));
            pending += proc.readAllStandardOutput();
            err += QString::fromUtf8(proc.readAllStandardError());
        }
    }
    // Events until one of this kind.
    std::optional<QJsonObject> until(const QString &kind, int timeout_ms)
    {
        QElapsedTimer t;
        t.start();
        while (t.elapsed() < timeout_ms) {
            const std::optional<QJsonObject> e = next(int(timeout_ms - t.elapsed()));
            if (!e)
                return std::nullopt;
            if (e->value("event").toString() == kind)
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
        pending += proc.readAllStandardOutput();
        err += QString::fromUtf8(proc.readAllStandardError());
        while (next(0)) {
        }
        return proc.exitStatus() == QProcess::NormalExit ? proc.exitCode() : -1;
    }
};

}  // namespace imualign::test
