-- imualign results store, schema version 4 (SQLite): each unit's limit checks,
-- the typed measurements its verdict derives from (core/limit_check.h lists
-- the ids). Written with the unit's verdict when the run finishes, immutable
-- after, and part of the run's chain hash (a run without checks, such as every
-- run before this version, hashes as before).
CREATE TABLE unit_checks (
    run_id       INTEGER NOT NULL,
    slot         INTEGER NOT NULL,
    seq          INTEGER NOT NULL,          -- the check's place in the unit's analysis, from 0
    check_id     TEXT NOT NULL,             -- e.g. 'residual_misalignment_deg'
    value        REAL,                      -- in `unit`; NULL when not a number
    u            REAL,                      -- standard uncertainty of value; 0 where none is estimated
    limit_value  REAL,                      -- the profile's limit
    unit         TEXT NOT NULL,             -- 'deg', 'ppm', 'fraction', 'samples'
    passed       INTEGER NOT NULL CHECK (passed IN (0, 1)),
    PRIMARY KEY (run_id, slot, seq),
    UNIQUE (run_id, slot, check_id),
    FOREIGN KEY (run_id, slot) REFERENCES run_units(run_id, slot)
);

CREATE TRIGGER unit_checks_no_update BEFORE UPDATE ON unit_checks
BEGIN SELECT RAISE(ABORT, 'unit_checks: finished checks are immutable (retest with a new run)'); END;
CREATE TRIGGER unit_checks_no_delete BEFORE DELETE ON unit_checks
BEGIN SELECT RAISE(ABORT, 'unit_checks: rows are never deleted'); END;
CREATE TRIGGER unit_checks_insert_running BEFORE INSERT ON unit_checks
WHEN (SELECT status FROM runs WHERE id = NEW.run_id) <> 'running'
BEGIN SELECT RAISE(ABORT, 'unit_checks: the run is finished'); END;
