#pragma once
// The station's replication backlog for the devices panel: finished runs of
// the station's SQLite not yet on the central server (db::Outbox, opened
// read-only), polled on a thread of its own every few seconds, so a busy
// database never stalls the window. Results come back as a queued signal.

#include "imualign/db/outbox.h"

#include <QObject>
#include <QString>
#include <QThread>

namespace imualign::ui {

struct BacklogReading {
    bool available = false;      // the database could be read
    // A central database is set up for this station: the default central
    // configuration file exists, IMUALIGN_CENTRAL_HOST is set, or the outbox
    // shows a send (sent or tried). Otherwise there is no backlog to speak of.
    bool central_configured = false;
    QString problem;             // why not (missing file, busy, newer schema), for a person
    db::OutboxBacklog backlog;
    QDateTime read_utc;
};

// Whether a central database is configured for a station whose outbox shows `backlog`.
bool centralConfigured(const db::OutboxBacklog &backlog);

// Human text: "3 runs waiting, oldest 2 h 14 min" (seconds, minutes, hours, days).
QString describeBacklog(const db::OutboxBacklog &backlog, const QDateTime &now);
QString humanAge(double age_s);

class OutboxPoller;

class OutboxMonitor : public QObject {
    Q_OBJECT
public:
    explicit OutboxMonitor(QObject *parent = nullptr);
    ~OutboxMonitor() override;  // stops the poller and joins its thread

    // Polls `sqlite_path` every interval_ms from now on (the first poll at once).
    void watch(const QString &sqlite_path, int interval_ms = 3000);
    QString path() const { return path_; }

signals:
    void reading(const imualign::ui::BacklogReading &reading);

private:
    QThread thread_;
    OutboxPoller *poller_ = nullptr;  // lives on thread_
    QString path_;
};

}  // namespace imualign::ui

Q_DECLARE_METATYPE(imualign::ui::BacklogReading)
