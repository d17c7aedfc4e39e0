#pragma once
// The station's durable outbox: finished runs of the local SQLite store that
// still have to reach the central database (store-and-forward).
//
// A run is queued by a trigger in the same transaction that finishes it (or
// aborts it in crash recovery), so every finished run is queued exactly once;
// it leaves the backlog only when markSent() records that the central server
// committed it. Reads the run as stored (rows of runs, run_units, steps,
// results, raw_data, unit_checks, the thermal tables and its events) in one read transaction. Opens its own
// connection to the file (WAL, busy timeout, synchronous=FULL): it may run in
// another process or thread than the station's writer. Not thread-safe.

#include "imualign/db/results_store.h"

#include <QDateTime>
#include <QSqlRecord>
#include <QString>

#include <memory>
#include <optional>
#include <vector>

namespace imualign::db {

struct OutboxBacklog {
    qint64 pending = 0;                // finished runs not yet on the central server
    qint64 sent = 0;
    QDateTime oldest_pending_utc;      // queue time of the oldest unsent run; invalid when none
    qint64 pending_events = 0;         // events not yet sent (station-level or later than their run)
    QDateTime last_attempt_utc;        // of the last failed send, if any is pending
    QString last_error;                // of that failure
    qint64 failed_attempts = 0;        // failed sends of the pending runs so far
    // Age of the oldest unsent run at `now`, seconds (0 when none is pending).
    double oldestAgeS(const QDateTime &now = QDateTime::currentDateTimeUtc()) const
    {
        return oldest_pending_utc.isValid() ? double(oldest_pending_utc.msecsTo(now)) / 1000.0 : 0.0;
    }
};

// One finished run as stored on the station, ready to send. Rows keep the
// station's column names; ids are the station's.
struct RunPayload {
    QString origin;                    // the station database's origin id
    qint64 local_run_id = 0;
    QString uuid;
    QSqlRecord station;                // stations row
    QSqlRecord fixture;                // fixtures row
    std::vector<QSqlRecord> units;     // units rows of the run's serials
    QSqlRecord run;                    // runs row
    std::vector<QSqlRecord> run_units, steps, results, raw_data, unit_checks, events;
    std::vector<QSqlRecord> thermal_steps, thermal_points, thermal_models, thermal_fits;  // a thermal run (schema 5)
};

// An event to send on its own (station-level, or logged after its run was sent).
struct EventPayload {
    QSqlRecord row;      // events row (station's id)
    QString run_uuid;    // empty for a station-level event
};

class Outbox {
public:
    // Opens the station's database. A writer (read_only false) migrates a file
    // of an older schema first (through SqliteStore); a reader needs the
    // current schema. Throws StoreError.
    explicit Outbox(const QString &sqlite_path, bool read_only = false);
    ~Outbox();
    Outbox(const Outbox &) = delete;
    Outbox &operator=(const Outbox &) = delete;

    QString origin() const;
    OutboxBacklog backlog() const;
    // The oldest unsent run in finishing (hash-chain) order, or none.
    std::optional<RunPayload> nextPending() const;
    // `events_through`: the largest event id sent with the run (its events in
    // the payload), so the event pass does not send them again.
    void markSent(qint64 local_run_id, qint64 events_through);
    void markFailed(qint64 local_run_id, const QString &error);
    // Events after the sent watermark, in id order, stopping before the first
    // one whose run is not on the central server yet; at most `limit`.
    struct PendingEvents {
        std::vector<EventPayload> events;  // to send
        qint64 through = 0;                // watermark once they are sent (0: nothing to do)
    };
    PendingEvents pendingEvents(int limit) const;
    void markEventsSentThrough(qint64 event_id);
    QString path() const { return path_; }

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    QString path_;
};

}  // namespace imualign::db
