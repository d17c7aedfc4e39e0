-- imualign results store, schema version 1 (SQLite).
-- Applied by the station software at open (PRAGMA user_version tracks the
-- version); never edit a released migration, add the next file instead.
-- Units are in the column names; times are UTC ISO 8601 with milliseconds.

-- A test station: one rate table with its fixture(s), on one line.
CREATE TABLE stations (
    id            TEXT PRIMARY KEY,            -- e.g. 'line1-st03'
    description   TEXT NOT NULL DEFAULT '',
    first_seen_utc TEXT NOT NULL
);

-- A fixture: the plate that holds 1..16 units on the table, each in a slot.
CREATE TABLE fixtures (
    id            TEXT PRIMARY KEY,
    station_id    TEXT NOT NULL REFERENCES stations(id),
    slots         INTEGER NOT NULL CHECK (slots BETWEEN 1 AND 16),
    description   TEXT NOT NULL DEFAULT ''
);

-- A unit under test, known by its serial number.
CREATE TABLE units (
    serial        TEXT PRIMARY KEY,
    part_number   TEXT NOT NULL DEFAULT '',
    model         TEXT NOT NULL DEFAULT '',
    first_seen_utc TEXT NOT NULL
);

-- One calibration run of a fixture: what produced it, who, when, and how it ended.
-- Written with status 'running' when the run starts; finished rows are immutable.
CREATE TABLE runs (
    id                    INTEGER PRIMARY KEY,
    uuid                  TEXT NOT NULL UNIQUE,
    station_id            TEXT NOT NULL REFERENCES stations(id),
    fixture_id            TEXT NOT NULL REFERENCES fixtures(id),
    operator              TEXT NOT NULL,
    software_version      TEXT NOT NULL,
    source_revision       TEXT NOT NULL,
    profile_name          TEXT NOT NULL,
    profile_version       TEXT NOT NULL,
    profile_sha256        TEXT NOT NULL,
    limits_version        TEXT NOT NULL,
    station_config_sha256 TEXT NOT NULL,
    sim_seed              INTEGER,             -- simulation seed; NULL on real hardware
    started_utc           TEXT NOT NULL,
    ended_utc             TEXT,
    status                TEXT NOT NULL CHECK (status IN ('running', 'passed', 'failed', 'aborted', 'error')),
    failure_codes         TEXT NOT NULL DEFAULT '',   -- comma-separated codes
    failure_message       TEXT NOT NULL DEFAULT '',
    writer_host           TEXT NOT NULL,       -- the process writing a running run,
    writer_pid            INTEGER NOT NULL,    -- so a later open can tell a crashed
    writer_start_ticks    INTEGER NOT NULL,    -- writer from a live one
    chain_seq             INTEGER UNIQUE,      -- order of finishing; NULL while running
    chain_hash            TEXT                 -- sha256(previous chain_hash || canonical run text)
);
CREATE INDEX runs_started ON runs(started_utc);
CREATE INDEX runs_station_started ON runs(station_id, started_utc);
CREATE INDEX runs_status ON runs(status) WHERE status = 'running';

-- The units of a run: which serial sat in which slot, and its verdict.
CREATE TABLE run_units (
    run_id          INTEGER NOT NULL REFERENCES runs(id),
    slot            INTEGER NOT NULL CHECK (slot BETWEEN 0 AND 15),
    serial          TEXT NOT NULL REFERENCES units(serial),
    verdict         TEXT NOT NULL DEFAULT 'pending' CHECK (verdict IN ('pending', 'pass', 'fail', 'error')),
    failure_reason  TEXT NOT NULL DEFAULT '',
    PRIMARY KEY (run_id, slot),
    UNIQUE (run_id, serial)
);
CREATE INDEX run_units_serial ON run_units(serial, run_id);

-- One averaging window of one unit: a static capture, a rotation step or a
-- verification step, committed as soon as it completes.
CREATE TABLE steps (
    id                  INTEGER PRIMARY KEY,
    run_id              INTEGER NOT NULL,
    slot                INTEGER NOT NULL,
    seq                 INTEGER NOT NULL,      -- step number within the run
    kind                TEXT NOT NULL CHECK (kind IN ('static', 'rotation', 'verification')),
    unit_axis           TEXT NOT NULL,         -- '+x', '-y', ..., 'none' or 'skew'
    axis_x              REAL NOT NULL,         -- table axis in the unit frame (unit vector)
    axis_y              REAL NOT NULL,
    axis_z              REAL NOT NULL,
    commanded_rate_dps  REAL NOT NULL,
    measured_rate_dps   REAL NOT NULL,         -- table encoder over the same window
    window_start_s      REAL NOT NULL,         -- on the run's monotonic clock
    window_s            REAL NOT NULL,
    sample_count        INTEGER NOT NULL,
    dropped_frames      INTEGER NOT NULL,
    corrupt_frames      INTEGER NOT NULL,
    saturated_samples   INTEGER NOT NULL,
    gyro_mean_x_dps     REAL NOT NULL,
    gyro_mean_y_dps     REAL NOT NULL,
    gyro_mean_z_dps     REAL NOT NULL,
    gyro_std_x_dps      REAL NOT NULL,
    gyro_std_y_dps      REAL NOT NULL,
    gyro_std_z_dps      REAL NOT NULL,
    temperature_c       REAL,
    UNIQUE (run_id, slot, seq),
    FOREIGN KEY (run_id, slot) REFERENCES run_units(run_id, slot)
);

-- The outcome for one unit: M (reference/table frame -> unit outputs), its
-- inverse (the alignment matrix shipped to firmware), uncertainties, the
-- decomposition and the verification residuals. Row-major m11..m33.
CREATE TABLE results (
    run_id INTEGER NOT NULL,
    slot   INTEGER NOT NULL,
    m11 REAL NOT NULL, m12 REAL NOT NULL, m13 REAL NOT NULL,
    m21 REAL NOT NULL, m22 REAL NOT NULL, m23 REAL NOT NULL,
    m31 REAL NOT NULL, m32 REAL NOT NULL, m33 REAL NOT NULL,
    minv11 REAL NOT NULL, minv12 REAL NOT NULL, minv13 REAL NOT NULL,
    minv21 REAL NOT NULL, minv22 REAL NOT NULL, minv23 REAL NOT NULL,
    minv31 REAL NOT NULL, minv32 REAL NOT NULL, minv33 REAL NOT NULL,
    m_u11 REAL NOT NULL, m_u12 REAL NOT NULL, m_u13 REAL NOT NULL,   -- standard uncertainty
    m_u21 REAL NOT NULL, m_u22 REAL NOT NULL, m_u23 REAL NOT NULL,
    m_u31 REAL NOT NULL, m_u32 REAL NOT NULL, m_u33 REAL NOT NULL,
    bias_x_dps REAL NOT NULL, bias_y_dps REAL NOT NULL, bias_z_dps REAL NOT NULL,
    phi_xy_deg REAL NOT NULL, phi_xz_deg REAL NOT NULL,   -- gyro i toward axis j
    phi_yx_deg REAL NOT NULL, phi_yz_deg REAL NOT NULL,
    phi_zx_deg REAL NOT NULL, phi_zy_deg REAL NOT NULL,
    scale_error_x_ppm REAL NOT NULL, scale_error_y_ppm REAL NOT NULL, scale_error_z_ppm REAL NOT NULL,
    residual_misalignment_deg REAL,        -- worst verification axis; NULL without verification
    residual_scale_error_ppm REAL,
    arw_deg_per_rt_h REAL,                 -- Allan summary of the static capture
    bias_instability_dph REAL,
    averaging_time_s REAL,
    PRIMARY KEY (run_id, slot),
    FOREIGN KEY (run_id, slot) REFERENCES run_units(run_id, slot)
);

-- Where each unit's raw recording lives, and its SHA-256.
CREATE TABLE raw_data (
    run_id  INTEGER NOT NULL,
    slot    INTEGER NOT NULL,
    path    TEXT NOT NULL,
    sha256  TEXT NOT NULL,
    bytes   INTEGER NOT NULL,
    PRIMARY KEY (run_id, slot, path),
    FOREIGN KEY (run_id, slot) REFERENCES run_units(run_id, slot)
);

-- Daily yield per station, fixture and slot, kept in step with run_units by
-- the store when a run finishes (same transaction), so yield over a year reads
-- a few thousand rows instead of millions. `imualign db check` recomputes it.
CREATE TABLE yield_daily (
    day         TEXT NOT NULL,                 -- UTC date the run started, YYYY-MM-DD
    station_id  TEXT NOT NULL,
    fixture_id  TEXT NOT NULL,
    slot        INTEGER NOT NULL,
    tested      INTEGER NOT NULL,
    passed      INTEGER NOT NULL,
    PRIMARY KEY (day, station_id, fixture_id, slot)
);

-- Event and audit log: what happened, who did it. Append-only.
CREATE TABLE events (
    id        INTEGER PRIMARY KEY,
    run_id    INTEGER REFERENCES runs(id),     -- NULL for station-level events
    time_utc  TEXT NOT NULL,
    kind      TEXT NOT NULL,                   -- e.g. 'run-start', 'fault', 'prompt', 'recovered'
    actor     TEXT NOT NULL,                   -- operator name or 'station'
    message   TEXT NOT NULL
);
CREATE INDEX events_run ON events(run_id);

-- Immutability: a finished run and everything under it can no longer change.
CREATE TRIGGER runs_immutable_update BEFORE UPDATE ON runs
WHEN OLD.status <> 'running'
BEGIN SELECT RAISE(ABORT, 'runs: a finished run is immutable (retest with a new run)'); END;
CREATE TRIGGER runs_no_delete BEFORE DELETE ON runs
BEGIN SELECT RAISE(ABORT, 'runs: rows are never deleted'); END;

CREATE TRIGGER run_units_immutable_update BEFORE UPDATE ON run_units
WHEN (SELECT status FROM runs WHERE id = OLD.run_id) <> 'running'
BEGIN SELECT RAISE(ABORT, 'run_units: the units of a finished run are immutable'); END;
CREATE TRIGGER run_units_no_delete BEFORE DELETE ON run_units
BEGIN SELECT RAISE(ABORT, 'run_units: rows are never deleted'); END;
CREATE TRIGGER run_units_insert_running BEFORE INSERT ON run_units
WHEN (SELECT status FROM runs WHERE id = NEW.run_id) <> 'running'
BEGIN SELECT RAISE(ABORT, 'run_units: the run is finished'); END;

CREATE TRIGGER steps_no_update BEFORE UPDATE ON steps
BEGIN SELECT RAISE(ABORT, 'steps: committed steps are immutable'); END;
CREATE TRIGGER steps_no_delete BEFORE DELETE ON steps
BEGIN SELECT RAISE(ABORT, 'steps: rows are never deleted'); END;
CREATE TRIGGER steps_insert_running BEFORE INSERT ON steps
WHEN (SELECT status FROM runs WHERE id = NEW.run_id) <> 'running'
BEGIN SELECT RAISE(ABORT, 'steps: the run is finished'); END;

CREATE TRIGGER results_no_update BEFORE UPDATE ON results
BEGIN SELECT RAISE(ABORT, 'results: finished results are immutable (retest with a new run)'); END;
CREATE TRIGGER results_no_delete BEFORE DELETE ON results
BEGIN SELECT RAISE(ABORT, 'results: rows are never deleted'); END;
CREATE TRIGGER results_insert_running BEFORE INSERT ON results
WHEN (SELECT status FROM runs WHERE id = NEW.run_id) <> 'running'
BEGIN SELECT RAISE(ABORT, 'results: the run is finished'); END;

CREATE TRIGGER raw_data_no_update BEFORE UPDATE ON raw_data
BEGIN SELECT RAISE(ABORT, 'raw_data: rows are immutable'); END;
CREATE TRIGGER raw_data_no_delete BEFORE DELETE ON raw_data
BEGIN SELECT RAISE(ABORT, 'raw_data: rows are never deleted'); END;

CREATE TRIGGER events_no_update BEFORE UPDATE ON events
BEGIN SELECT RAISE(ABORT, 'events: the audit log is append-only'); END;
CREATE TRIGGER events_no_delete BEFORE DELETE ON events
BEGIN SELECT RAISE(ABORT, 'events: the audit log is append-only'); END;
