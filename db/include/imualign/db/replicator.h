#pragma once
// The station's replicator: drains the outbox into the central database.
//
// Each run goes in its own central transaction (PostgresStore::replicateRun)
// and is marked sent locally only after that commit, so a crash or a lost
// connection at any point either leaves the run unsent (sent again later, a
// no-op if the commit had landed) or sent: never half a run, never twice.
// Runs go in the station's finishing order, so the central copy of each
// station's hash chain is always a prefix. While the server is unreachable
// it retries with exponential backoff (bounded, with jitter so a line of
// stations does not reconnect in lockstep) and the station keeps writing
// locally. Blocking; run it on its own thread or process (`imualign db sync`).

#include "imualign/db/central_config.h"
#include "imualign/db/outbox.h"

#include <functional>
#include <memory>

namespace imualign::db {

class PostgresStore;

struct ReplicatorOptions {
    QString sqlite_path;          // the station's database
    CentralConfig central;
    int idle_poll_ms = 2000;      // look for new finished runs this often when the backlog is empty
    int backoff_initial_ms = 500; // first retry after a failure; doubles per failure ...
    int backoff_max_ms = 30000;   // ... up to this
    int events_batch = 500;
};

struct SyncReport {
    qint64 runs_sent = 0;             // inserted centrally by this drain
    qint64 runs_already_present = 0;  // found there (an earlier send had committed)
    qint64 events_sent = 0;
    bool failed = false;              // the drain stopped at an error
    QString error;                    // that error (never holds the password)
    OutboxBacklog backlog;            // after the drain
};

class Replicator {
public:
    explicit Replicator(ReplicatorOptions options);
    ~Replicator();

    // Sends everything pending now, run by run, then the pending events.
    // Stops at the first failure (recorded on the run in the outbox) or when
    // `stop` returns true between runs. Connects (and creates/migrates the
    // central schema) when not connected; drops the connection on a failure.
    SyncReport drain(const std::function<bool()> &stop = {});

    // Until `stop` returns true: drain; wait idle_poll_ms when all was sent,
    // the backoff delay after a failure. `on_drain` sees each drain's report.
    void run(const std::function<bool()> &stop, const std::function<void(const SyncReport &)> &on_drain = {});

    // Delay before retry number `failures` (1 = after the first failure),
    // without jitter: min(max, initial * 2^(failures-1)).
    static int backoffMs(int failures, int initial_ms, int max_ms);
    int consecutiveFailures() const { return failures_; }
    Outbox &outbox() { return *outbox_; }

private:
    ReplicatorOptions options_;
    std::unique_ptr<Outbox> outbox_;
    std::unique_ptr<PostgresStore> central_;
    int failures_ = 0;
    quint32 jitter_state_;
};

}  // namespace imualign::db
