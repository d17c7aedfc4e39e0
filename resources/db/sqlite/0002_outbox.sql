-- imualign results store, schema version 2 (SQLite): the outbox that feeds
-- the line's central PostgreSQL database (store-and-forward).
-- The station always commits to this file first; a replicator (`imualign db
-- sync`) sends each finished run to the central server in one transaction,
-- keyed by the run uuid, and only then marks it sent here.

-- One row per finished run, queued by a trigger in the very transaction that
-- finishes (or, in crash recovery, aborts) the run, so no finished run can
-- miss the queue. sent_utc NULL = still to send (the backlog).
CREATE TABLE outbox (
    run_id            INTEGER PRIMARY KEY REFERENCES runs(id),
    queued_utc        TEXT NOT NULL,
    attempts          INTEGER NOT NULL DEFAULT 0,     -- failed sends so far
    last_attempt_utc  TEXT,
    last_error        TEXT NOT NULL DEFAULT '',       -- of the last failed send
    sent_utc          TEXT,                           -- when the central server committed it
    events_sent_through INTEGER                       -- largest event id sent with the run
);
CREATE INDEX outbox_pending ON outbox(run_id) WHERE sent_utc IS NULL;

-- Replication state of this file: its origin (a random id naming this
-- database's hash chain on the central server) and how far the station-level
-- and late events have been sent.
CREATE TABLE replication (
    key    TEXT PRIMARY KEY,     -- 'origin', 'events_sent_through'
    value  TEXT NOT NULL
);
INSERT INTO replication (key, value) VALUES ('origin', lower(hex(randomblob(16))));
INSERT INTO replication (key, value) VALUES ('events_sent_through', '0');

-- Runs finished before this migration are queued too.
INSERT INTO outbox (run_id, queued_utc)
SELECT id, COALESCE(ended_utc, started_utc) FROM runs WHERE status <> 'running' ORDER BY chain_seq;

CREATE TRIGGER runs_enqueue_finished AFTER UPDATE OF status ON runs
WHEN OLD.status = 'running' AND NEW.status <> 'running'
BEGIN INSERT INTO outbox (run_id, queued_utc) VALUES (NEW.id, strftime('%Y-%m-%dT%H:%M:%fZ', 'now')); END;

CREATE TRIGGER outbox_no_delete BEFORE DELETE ON outbox
BEGIN SELECT RAISE(ABORT, 'outbox: rows are never deleted (a sent run keeps its sent time)'); END;
CREATE TRIGGER outbox_sent_final BEFORE UPDATE ON outbox
WHEN OLD.sent_utc IS NOT NULL
BEGIN SELECT RAISE(ABORT, 'outbox: a sent run stays sent'); END;
