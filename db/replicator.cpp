#include "imualign/db/replicator.h"

#include "imualign/db/postgres_store.h"

#include <QDeadlineTimer>
#include <QThread>

#include <algorithm>

namespace imualign::db {

Replicator::Replicator(ReplicatorOptions options)
    : options_(std::move(options)), outbox_(std::make_unique<Outbox>(options_.sqlite_path))
{
    // Jitter seeded by the station database's origin: stations differ, a
    // station's sequence is reproducible.
    jitter_state_ = qHash(outbox_->origin()) | 1u;
}

Replicator::~Replicator() = default;

int Replicator::backoffMs(int failures, int initial_ms, int max_ms)
{
    if (failures <= 0)
        return 0;
    qint64 d = initial_ms;
    for (int i = 1; i < failures && d < max_ms; ++i)
        d *= 2;
    return int(std::min<qint64>(d, max_ms));
}

SyncReport Replicator::drain(const std::function<bool()> &stop)
{
    SyncReport r;
    qint64 current_run = 0;
    try {
        if (!central_)
            central_ = std::make_unique<PostgresStore>(options_.central);
        while (!(stop && stop())) {
            auto payload = outbox_->nextPending();
            if (!payload)
                break;
            current_run = payload->local_run_id;
            const auto result = central_->replicateRun(*payload);
            qint64 events_through = 0;
            for (const QSqlRecord &e : payload->events)
                events_through = std::max(events_through, e.value(QStringLiteral("id")).toLongLong());
            outbox_->markSent(payload->local_run_id, events_through);
            current_run = 0;
            if (result == PostgresStore::Replicated::Inserted)
                ++r.runs_sent;
            else
                ++r.runs_already_present;
        }
        while (!(stop && stop())) {
            const Outbox::PendingEvents pending = outbox_->pendingEvents(options_.events_batch);
            if (pending.through == 0)
                break;
            central_->replicateEvents(outbox_->origin(), pending.events);
            outbox_->markEventsSentThrough(pending.through);
            r.events_sent += qint64(pending.events.size());
        }
        failures_ = 0;
    } catch (const StoreError &e) {
        r.failed = true;
        r.error = QString::fromStdString(e.what());
        ++failures_;
        central_.reset();  // reconnect next time
        if (current_run == 0) {
            // Could not connect, or the event pass failed: charge the oldest pending run.
            try {
                if (auto next = outbox_->nextPending())
                    current_run = next->local_run_id;
            } catch (const StoreError &) {
            }
        }
        if (current_run != 0) {
            try {
                outbox_->markFailed(current_run, r.error);
            } catch (const StoreError &) {
                // the local database is busy or gone; the error is still reported
            }
        }
    }
    try {
        r.backlog = outbox_->backlog();
    } catch (const StoreError &e) {
        if (!r.failed) {
            r.failed = true;
            r.error = QString::fromStdString(e.what());
        }
    }
    return r;
}

void Replicator::run(const std::function<bool()> &stop, const std::function<void(const SyncReport &)> &on_drain)
{
    while (!stop()) {
        const SyncReport r = drain(stop);
        if (on_drain)
            on_drain(r);
        int wait_ms = options_.idle_poll_ms;
        if (r.failed) {
            wait_ms = backoffMs(failures_, options_.backoff_initial_ms, options_.backoff_max_ms);
            // +-20 % jitter, still within the bound.
            jitter_state_ = jitter_state_ * 1103515245u + 12345u;
            const double f = 0.8 + 0.4 * double((jitter_state_ >> 8) & 0xffff) / 65535.0;
            wait_ms = std::min(options_.backoff_max_ms, int(wait_ms * f));
        } else if (r.backlog.pending > 0) {
            wait_ms = 0;  // stopped between runs with more to send
        }
        const QDeadlineTimer until(wait_ms);
        while (!stop() && !until.hasExpired())
            QThread::msleep(std::min<qint64>(50, std::max<qint64>(1, until.remainingTime())));
    }
}

}  // namespace imualign::db
