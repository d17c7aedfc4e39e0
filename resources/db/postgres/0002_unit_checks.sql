-- imualign central results database, schema version 2 (PostgreSQL 15): each
-- unit's limit checks, column for column as the station's
-- resources/db/sqlite/0004_unit_checks.sql, so a replicated run hashes the same.
CREATE TABLE unit_checks (
    run_id       BIGINT NOT NULL,
    slot         INTEGER NOT NULL,
    seq          INTEGER NOT NULL,
    check_id     TEXT NOT NULL,
    value        DOUBLE PRECISION,
    u            DOUBLE PRECISION,
    limit_value  DOUBLE PRECISION,
    unit         TEXT NOT NULL,
    passed       INTEGER NOT NULL CHECK (passed IN (0, 1)),
    PRIMARY KEY (run_id, slot, seq),
    UNIQUE (run_id, slot, check_id),
    FOREIGN KEY (run_id, slot) REFERENCES run_units(run_id, slot)
);

CREATE TRIGGER unit_checks_no_update BEFORE UPDATE ON unit_checks FOR EACH ROW EXECUTE FUNCTION imualign_refuse('finished checks are immutable (retest with a new run)');
CREATE TRIGGER unit_checks_no_delete BEFORE DELETE ON unit_checks FOR EACH ROW EXECUTE FUNCTION imualign_refuse('rows are never deleted');
CREATE TRIGGER unit_checks_insert_running BEFORE INSERT ON unit_checks FOR EACH ROW EXECUTE FUNCTION imualign_same_transaction_as_run();
