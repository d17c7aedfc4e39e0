-- imualign central results database, schema version 3 (PostgreSQL 15): the
-- records of a thermal run, column for column as the station's
-- resources/db/sqlite/0005_thermal.sql (same names, same order), so a
-- replicated run hashes the same. Descriptions there.
ALTER TABLE steps ADD COLUMN thermal_step INTEGER;

CREATE TABLE thermal_steps (
    run_id       BIGINT NOT NULL REFERENCES runs(id),
    step_index   INTEGER NOT NULL,
    set_point_c  DOUBLE PRECISION NOT NULL,
    held_out     INTEGER NOT NULL CHECK (held_out IN (0, 1)),
    soak_s       DOUBLE PRECISION NOT NULL,
    chamber_c    DOUBLE PRECISION NOT NULL,
    measure_s    DOUBLE PRECISION NOT NULL,
    PRIMARY KEY (run_id, step_index)
);

CREATE TABLE thermal_points (
    run_id          BIGINT NOT NULL,
    slot            INTEGER NOT NULL,
    step_index      INTEGER NOT NULL,
    held_out        INTEGER NOT NULL CHECK (held_out IN (0, 1)),
    has_estimate    INTEGER NOT NULL CHECK (has_estimate IN (0, 1)),
    problem         TEXT NOT NULL DEFAULT '',
    temperature_c   DOUBLE PRECISION NOT NULL,
    chamber_c       DOUBLE PRECISION NOT NULL,
    sensor_flagged  INTEGER NOT NULL CHECK (sensor_flagged IN (0, 1)),
    m11 DOUBLE PRECISION, m12 DOUBLE PRECISION, m13 DOUBLE PRECISION,
    m21 DOUBLE PRECISION, m22 DOUBLE PRECISION, m23 DOUBLE PRECISION,
    m31 DOUBLE PRECISION, m32 DOUBLE PRECISION, m33 DOUBLE PRECISION,
    m_sigma11 DOUBLE PRECISION, m_sigma12 DOUBLE PRECISION, m_sigma13 DOUBLE PRECISION,
    m_sigma21 DOUBLE PRECISION, m_sigma22 DOUBLE PRECISION, m_sigma23 DOUBLE PRECISION,
    m_sigma31 DOUBLE PRECISION, m_sigma32 DOUBLE PRECISION, m_sigma33 DOUBLE PRECISION,
    bias_x_dps DOUBLE PRECISION, bias_y_dps DOUBLE PRECISION, bias_z_dps DOUBLE PRECISION,
    bias_sigma_x_dps DOUBLE PRECISION, bias_sigma_y_dps DOUBLE PRECISION, bias_sigma_z_dps DOUBLE PRECISION,
    PRIMARY KEY (run_id, slot, step_index),
    FOREIGN KEY (run_id, slot) REFERENCES run_units(run_id, slot),
    FOREIGN KEY (run_id, step_index) REFERENCES thermal_steps(run_id, step_index)
);

CREATE TABLE thermal_models (
    run_id                       BIGINT NOT NULL,
    slot                         INTEGER NOT NULL,
    model_order                  INTEGER CHECK (model_order BETWEEN 0 AND 3),
    t_ref_c                      DOUBLE PRECISION,
    t_scale_c                    DOUBLE PRECISION,
    t_min_c                      DOUBLE PRECISION,
    t_max_c                      DOUBLE PRECISION,
    model_problem                TEXT NOT NULL DEFAULT '',
    held_out_temperature_c       DOUBLE PRECISION,
    held_out_max_abs_normalized  DOUBLE PRECISION,
    held_out_extrapolated        INTEGER CHECK (held_out_extrapolated IN (0, 1)),
    held_out_residual_deg        DOUBLE PRECISION,
    held_out_residual_u_deg      DOUBLE PRECISION,
    PRIMARY KEY (run_id, slot),
    FOREIGN KEY (run_id, slot) REFERENCES run_units(run_id, slot)
);

CREATE TABLE thermal_fits (
    run_id     BIGINT NOT NULL,
    slot       INTEGER NOT NULL,
    quantity   INTEGER NOT NULL CHECK (quantity BETWEEN 0 AND 11),
    coef_0 DOUBLE PRECISION NOT NULL, coef_1 DOUBLE PRECISION, coef_2 DOUBLE PRECISION, coef_3 DOUBLE PRECISION,
    cov_00 DOUBLE PRECISION NOT NULL, cov_01 DOUBLE PRECISION, cov_02 DOUBLE PRECISION, cov_03 DOUBLE PRECISION,
    cov_10 DOUBLE PRECISION, cov_11 DOUBLE PRECISION, cov_12 DOUBLE PRECISION, cov_13 DOUBLE PRECISION,
    cov_20 DOUBLE PRECISION, cov_21 DOUBLE PRECISION, cov_22 DOUBLE PRECISION, cov_23 DOUBLE PRECISION,
    cov_30 DOUBLE PRECISION, cov_31 DOUBLE PRECISION, cov_32 DOUBLE PRECISION, cov_33 DOUBLE PRECISION,
    chi2       DOUBLE PRECISION NOT NULL,
    dof        INTEGER NOT NULL,
    held_out_difference DOUBLE PRECISION,
    held_out_sigma      DOUBLE PRECISION,
    PRIMARY KEY (run_id, slot, quantity),
    FOREIGN KEY (run_id, slot) REFERENCES thermal_models(run_id, slot)
);

CREATE TRIGGER thermal_steps_no_update BEFORE UPDATE ON thermal_steps FOR EACH ROW EXECUTE FUNCTION imualign_refuse('a finished run''s set points are immutable');
CREATE TRIGGER thermal_steps_no_delete BEFORE DELETE ON thermal_steps FOR EACH ROW EXECUTE FUNCTION imualign_refuse('rows are never deleted');
CREATE TRIGGER thermal_steps_insert_running BEFORE INSERT ON thermal_steps FOR EACH ROW EXECUTE FUNCTION imualign_same_transaction_as_run();
CREATE TRIGGER thermal_points_no_update BEFORE UPDATE ON thermal_points FOR EACH ROW EXECUTE FUNCTION imualign_refuse('finished estimates are immutable (retest with a new run)');
CREATE TRIGGER thermal_points_no_delete BEFORE DELETE ON thermal_points FOR EACH ROW EXECUTE FUNCTION imualign_refuse('rows are never deleted');
CREATE TRIGGER thermal_points_insert_running BEFORE INSERT ON thermal_points FOR EACH ROW EXECUTE FUNCTION imualign_same_transaction_as_run();
CREATE TRIGGER thermal_models_no_update BEFORE UPDATE ON thermal_models FOR EACH ROW EXECUTE FUNCTION imualign_refuse('finished models are immutable (retest with a new run)');
CREATE TRIGGER thermal_models_no_delete BEFORE DELETE ON thermal_models FOR EACH ROW EXECUTE FUNCTION imualign_refuse('rows are never deleted');
CREATE TRIGGER thermal_models_insert_running BEFORE INSERT ON thermal_models FOR EACH ROW EXECUTE FUNCTION imualign_same_transaction_as_run();
CREATE TRIGGER thermal_fits_no_update BEFORE UPDATE ON thermal_fits FOR EACH ROW EXECUTE FUNCTION imualign_refuse('finished coefficients are immutable (retest with a new run)');
CREATE TRIGGER thermal_fits_no_delete BEFORE DELETE ON thermal_fits FOR EACH ROW EXECUTE FUNCTION imualign_refuse('rows are never deleted');
CREATE TRIGGER thermal_fits_insert_running BEFORE INSERT ON thermal_fits FOR EACH ROW EXECUTE FUNCTION imualign_same_transaction_as_run();
