#pragma once
// Shared by the screenshot renderers (not tests): offscreen unless
// QT_QPA_PLATFORM says otherwise, the output directory from the command
// line, and a wait on the GUI's own event loop with a deadline.
#include <QByteArray>
#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QDir>

#include <cstdio>
#include <functional>
#include <optional>

namespace imualign::test {

// Before the QApplication exists.
inline void renderOffscreenByDefault()
{
    if (qgetenv("QT_QPA_PLATFORM").isEmpty())
        qputenv("QT_QPA_PLATFORM", "offscreen");
}

// OUT_DIR (created), or none after printing the usage.
inline std::optional<QDir> renderOutputDir(int argc, char **argv, const char *program)
{
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s OUT_DIR\n", program);
        return std::nullopt;
    }
    const QDir out(QString::fromLocal8Bit(argv[1]));
    QDir().mkpath(out.path());
    return out;
}

inline bool waitFor(const std::function<bool()> &done, int ms)
{
    QDeadlineTimer deadline(ms);
    while (!done()) {
        if (deadline.hasExpired())
            return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    }
    return true;
}

}  // namespace imualign::test
