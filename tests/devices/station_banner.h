#pragma once
// Reads the banner a simulated station prints on start (imualign-sim and the
// tests' Python peers alike): "listening on HOST:PORT" and one
// "imu K on PATH" line per unit. Polls with a deadline; never sleeps to wait.

#include <QElapsedTimer>
#include <QProcess>
#include <QString>
#include <QStringList>

namespace imualign::test {

// True once the port and `units` IMU paths were read within `timeout_ms`.
inline bool readStationBanner(QProcess &proc, int units, int timeout_ms, int &port, QStringList &imus)
{
    QElapsedTimer t;
    t.start();
    while ((port == 0 || imus.size() < units) && t.elapsed() < timeout_ms) {
        if (!proc.canReadLine() && !proc.waitForReadyRead(500))
            continue;
        const QString line = QString::fromUtf8(proc.readLine()).trimmed();
        if (line.startsWith(QLatin1String("listening on ")))
            port = line.section(QLatin1Char(':'), -1).toInt();
        else if (line.startsWith(QLatin1String("imu ")))
            imus << line.section(QLatin1String(" on "), 1);
    }
    return port > 0 && imus.size() == units;
}

}  // namespace imualign::test
