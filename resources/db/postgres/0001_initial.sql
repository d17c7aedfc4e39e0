-- imualign central results database, schema version 1 (PostgreSQL 15).
-- Created and migrated by the station software (PostgresStore): the version
-- is the row of schema_version; never edit a released migration, add the next
-- file instead. The tables are the station schema's (resources/db/sqlite/),
-- column for column and in the same order, so a run copied here hashes to the
-- same chain hash as on its station; the differences are marked "central:".
-- Times stay ISO 8601 UTC text, as on the station, so the queries are shared.
-- Written only by the replicator, one transaction per run.

CREATE TABLE stations (
    id             TEXT PRIMARY KEY,
    description    TEXT NOT NULL DEFAULT '',
    first_seen_utc TEXT NOT NULL
);

CREATE TABLE fixtures (
    id          TEXT PRIMARY KEY,
    station_id  TEXT NOT NULL REFERENCES stations(id),
    slots       INTEGER NOT NULL CHECK (slots BETWEEN 1 AND 16),
    description TEXT NOT NULL DEFAULT ''
);

CREATE TABLE units (
    serial         TEXT PRIMARY KEY,
    part_number    TEXT NOT NULL DEFAULT '',
    model          TEXT NOT NULL DEFAULT '',
    first_seen_utc TEXT NOT NULL
);

-- central: only finished runs arrive; origin names the station database whose
-- hash chain the run belongs to (chain_seq and chain_hash are the station's).
CREATE TABLE runs (
    id                    BIGINT GENERATED ALWAYS AS IDENTITY PRIMARY KEY,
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
    sim_seed              BIGINT,
    started_utc           TEXT NOT NULL,
    ended_utc             TEXT,
    status                TEXT NOT NULL CHECK (status IN ('passed', 'failed', 'aborted', 'error')),
    failure_codes         TEXT NOT NULL DEFAULT '',
    failure_message       TEXT NOT NULL DEFAULT '',
    writer_host           TEXT NOT NULL,
    writer_pid            BIGINT NOT NULL,
    writer_start_ticks    BIGINT NOT NULL,
    chain_seq             BIGINT NOT NULL,
    chain_hash            TEXT NOT NULL,
    origin                TEXT NOT NULL,       -- central: the station database's origin id
    replicated_utc        TEXT NOT NULL,       -- central: when it arrived
    UNIQUE (origin, chain_seq)
);
CREATE INDEX runs_started ON runs(started_utc);
CREATE INDEX runs_station_started ON runs(station_id, started_utc);

CREATE TABLE run_units (
    run_id          BIGINT NOT NULL REFERENCES runs(id),
    slot            INTEGER NOT NULL CHECK (slot BETWEEN 0 AND 15),
    serial          TEXT NOT NULL REFERENCES units(serial),
    verdict         TEXT NOT NULL DEFAULT 'pending' CHECK (verdict IN ('pending', 'pass', 'fail', 'error')),
    failure_reason  TEXT NOT NULL DEFAULT '',
    PRIMARY KEY (run_id, slot),
    UNIQUE (run_id, serial)
);
CREATE INDEX run_units_serial ON run_units(serial, run_id);

CREATE TABLE steps (
    id                  BIGINT GENERATED ALWAYS AS IDENTITY PRIMARY KEY,
    run_id              BIGINT NOT NULL,
    slot                INTEGER NOT NULL,
    seq                 INTEGER NOT NULL,
    kind                TEXT NOT NULL CHECK (kind IN ('static', 'rotation', 'verification')),
    unit_axis           TEXT NOT NULL,
    axis_x              DOUBLE PRECISION NOT NULL,
    axis_y              DOUBLE PRECISION NOT NULL,
    axis_z              DOUBLE PRECISION NOT NULL,
    commanded_rate_dps  DOUBLE PRECISION NOT NULL,
    measured_rate_dps   DOUBLE PRECISION NOT NULL,
    window_start_s      DOUBLE PRECISION NOT NULL,
    window_s            DOUBLE PRECISION NOT NULL,
    sample_count        BIGINT NOT NULL,
    dropped_frames      BIGINT NOT NULL,
    corrupt_frames      BIGINT NOT NULL,
    saturated_samples   BIGINT NOT NULL,
    gyro_mean_x_dps     DOUBLE PRECISION NOT NULL,
    gyro_mean_y_dps     DOUBLE PRECISION NOT NULL,
    gyro_mean_z_dps     DOUBLE PRECISION NOT NULL,
    gyro_std_x_dps      DOUBLE PRECISION NOT NULL,
    gyro_std_y_dps      DOUBLE PRECISION NOT NULL,
    gyro_std_z_dps      DOUBLE PRECISION NOT NULL,
    temperature_c       DOUBLE PRECISION,
    UNIQUE (run_id, slot, seq),
    FOREIGN KEY (run_id, slot) REFERENCES run_units(run_id, slot)
);

CREATE TABLE results (
    run_id BIGINT NOT NULL,
    slot   INTEGER NOT NULL,
    m11 DOUBLE PRECISION NOT NULL, m12 DOUBLE PRECISION NOT NULL, m13 DOUBLE PRECISION NOT NULL,
    m21 DOUBLE PRECISION NOT NULL, m22 DOUBLE PRECISION NOT NULL, m23 DOUBLE PRECISION NOT NULL,
    m31 DOUBLE PRECISION NOT NULL, m32 DOUBLE PRECISION NOT NULL, m33 DOUBLE PRECISION NOT NULL,
    minv11 DOUBLE PRECISION NOT NULL, minv12 DOUBLE PRECISION NOT NULL, minv13 DOUBLE PRECISION NOT NULL,
    minv21 DOUBLE PRECISION NOT NULL, minv22 DOUBLE PRECISION NOT NULL, minv23 DOUBLE PRECISION NOT NULL,
    minv31 DOUBLE PRECISION NOT NULL, minv32 DOUBLE PRECISION NOT NULL, minv33 DOUBLE PRECISION NOT NULL,
    m_u11 DOUBLE PRECISION NOT NULL, m_u12 DOUBLE PRECISION NOT NULL, m_u13 DOUBLE PRECISION NOT NULL,
    m_u21 DOUBLE PRECISION NOT NULL, m_u22 DOUBLE PRECISION NOT NULL, m_u23 DOUBLE PRECISION NOT NULL,
    m_u31 DOUBLE PRECISION NOT NULL, m_u32 DOUBLE PRECISION NOT NULL, m_u33 DOUBLE PRECISION NOT NULL,
    bias_x_dps DOUBLE PRECISION NOT NULL, bias_y_dps DOUBLE PRECISION NOT NULL, bias_z_dps DOUBLE PRECISION NOT NULL,
    phi_xy_deg DOUBLE PRECISION NOT NULL, phi_xz_deg DOUBLE PRECISION NOT NULL,
    phi_yx_deg DOUBLE PRECISION NOT NULL, phi_yz_deg DOUBLE PRECISION NOT NULL,
    phi_zx_deg DOUBLE PRECISION NOT NULL, phi_zy_deg DOUBLE PRECISION NOT NULL,
    scale_error_x_ppm DOUBLE PRECISION NOT NULL, scale_error_y_ppm DOUBLE PRECISION NOT NULL,
    scale_error_z_ppm DOUBLE PRECISION NOT NULL,
    residual_misalignment_deg DOUBLE PRECISION,
    residual_scale_error_ppm DOUBLE PRECISION,
    arw_deg_per_rt_h DOUBLE PRECISION,
    bias_instability_dph DOUBLE PRECISION,
    averaging_time_s DOUBLE PRECISION,
    PRIMARY KEY (run_id, slot),
    FOREIGN KEY (run_id, slot) REFERENCES run_units(run_id, slot)
);

-- The raw recordings stay on the station: this is where (path on the station
-- named by the run) and their SHA-256.
CREATE TABLE raw_data (
    run_id  BIGINT NOT NULL,
    slot    INTEGER NOT NULL,
    path    TEXT NOT NULL,
    sha256  TEXT NOT NULL,
    bytes   BIGINT NOT NULL,
    PRIMARY KEY (run_id, slot, path),
    FOREIGN KEY (run_id, slot) REFERENCES run_units(run_id, slot)
);

CREATE TABLE yield_daily (
    day         TEXT NOT NULL,
    station_id  TEXT NOT NULL,
    fixture_id  TEXT NOT NULL,
    slot        INTEGER NOT NULL,
    tested      BIGINT NOT NULL,
    passed      BIGINT NOT NULL,
    PRIMARY KEY (day, station_id, fixture_id, slot)
);

-- central: origin and origin_event_id (the station's event id) make a resend idempotent.
CREATE TABLE events (
    id               BIGINT GENERATED ALWAYS AS IDENTITY PRIMARY KEY,
    run_id           BIGINT REFERENCES runs(id),
    time_utc         TEXT NOT NULL,
    kind             TEXT NOT NULL,
    actor            TEXT NOT NULL,
    message          TEXT NOT NULL,
    origin           TEXT NOT NULL,
    origin_event_id  BIGINT NOT NULL,
    UNIQUE (origin, origin_event_id)
);
CREATE INDEX events_run ON events(run_id);

-- Immutability, as on the station: a run and everything under it never
-- changes once here; rows under a run may only be added in the transaction
-- that added the run (so a run is visible whole or not at all).
CREATE FUNCTION imualign_refuse() RETURNS trigger LANGUAGE plpgsql AS $$
BEGIN
    RAISE EXCEPTION '%: %', TG_TABLE_NAME, TG_ARGV[0] USING ERRCODE = 'integrity_constraint_violation';
END;
$$;

CREATE FUNCTION imualign_same_transaction_as_run() RETURNS trigger LANGUAGE plpgsql AS $$
BEGIN
    IF NOT EXISTS (SELECT 1 FROM runs WHERE id = NEW.run_id AND xmin = pg_current_xact_id()::xid) THEN
        RAISE EXCEPTION '%: the run is already stored; its rows cannot grow', TG_TABLE_NAME
            USING ERRCODE = 'integrity_constraint_violation';
    END IF;
    RETURN NEW;
END;
$$;

CREATE TRIGGER runs_immutable_update BEFORE UPDATE ON runs FOR EACH ROW EXECUTE FUNCTION imualign_refuse('a finished run is immutable (retest with a new run)');
CREATE TRIGGER runs_no_delete BEFORE DELETE ON runs FOR EACH ROW EXECUTE FUNCTION imualign_refuse('rows are never deleted');
CREATE TRIGGER run_units_immutable_update BEFORE UPDATE ON run_units FOR EACH ROW EXECUTE FUNCTION imualign_refuse('the units of a finished run are immutable');
CREATE TRIGGER run_units_no_delete BEFORE DELETE ON run_units FOR EACH ROW EXECUTE FUNCTION imualign_refuse('rows are never deleted');
CREATE TRIGGER run_units_insert_running BEFORE INSERT ON run_units FOR EACH ROW EXECUTE FUNCTION imualign_same_transaction_as_run();
CREATE TRIGGER steps_no_update BEFORE UPDATE ON steps FOR EACH ROW EXECUTE FUNCTION imualign_refuse('committed steps are immutable');
CREATE TRIGGER steps_no_delete BEFORE DELETE ON steps FOR EACH ROW EXECUTE FUNCTION imualign_refuse('rows are never deleted');
CREATE TRIGGER steps_insert_running BEFORE INSERT ON steps FOR EACH ROW EXECUTE FUNCTION imualign_same_transaction_as_run();
CREATE TRIGGER results_no_update BEFORE UPDATE ON results FOR EACH ROW EXECUTE FUNCTION imualign_refuse('finished results are immutable (retest with a new run)');
CREATE TRIGGER results_no_delete BEFORE DELETE ON results FOR EACH ROW EXECUTE FUNCTION imualign_refuse('rows are never deleted');
CREATE TRIGGER results_insert_running BEFORE INSERT ON results FOR EACH ROW EXECUTE FUNCTION imualign_same_transaction_as_run();
CREATE TRIGGER raw_data_no_update BEFORE UPDATE ON raw_data FOR EACH ROW EXECUTE FUNCTION imualign_refuse('rows are immutable');
CREATE TRIGGER raw_data_no_delete BEFORE DELETE ON raw_data FOR EACH ROW EXECUTE FUNCTION imualign_refuse('rows are never deleted');
CREATE TRIGGER raw_data_insert_running BEFORE INSERT ON raw_data FOR EACH ROW EXECUTE FUNCTION imualign_same_transaction_as_run();
CREATE TRIGGER events_no_update BEFORE UPDATE ON events FOR EACH ROW EXECUTE FUNCTION imualign_refuse('the audit log is append-only');
CREATE TRIGGER events_no_delete BEFORE DELETE ON events FOR EACH ROW EXECUTE FUNCTION imualign_refuse('the audit log is append-only');
