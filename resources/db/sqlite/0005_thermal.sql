-- imualign results store, schema version 5 (SQLite): the records of a thermal
-- run (issue 21, docs/chamber.md, docs/records.md "Thermal records"): the set
-- points of the run, and per unit the estimate at each set point, the model
-- M(T), bias(T) fitted across them and the check at the held-out temperature
-- (core/thermal_result.h, core/thermal_model.h). Written in the transaction
-- that finishes the run, immutable after, and part of the run's chain hash (a
-- run without thermal rows, such as every run before this version, hashes as
-- before). Temperatures deg C, times s, bias deg/s, M dimensionless.

-- The set point of each window of a thermal run; NULL for every other window
-- (so a rate-only run's steps hash as before: NULL columns are not hashed).
ALTER TABLE steps ADD COLUMN thermal_step INTEGER;

-- The set points of a thermal run, for the whole station.
CREATE TABLE thermal_steps (
    run_id       INTEGER NOT NULL REFERENCES runs(id),
    step_index   INTEGER NOT NULL,           -- in the thermal profile's order, from 0
    set_point_c  REAL NOT NULL,
    held_out     INTEGER NOT NULL CHECK (held_out IN (0, 1)),  -- measured, not fitted: the verification temperature
    soak_s       REAL NOT NULL,              -- from the step's start until the soak rule settled
    chamber_c    REAL NOT NULL,              -- chamber air when it settled
    measure_s    REAL NOT NULL,              -- table time of the rate profile at this set point
    PRIMARY KEY (run_id, step_index)
);

-- One unit at one set point: its estimate of M and bias with 1-sigma
-- uncertainties (NULL when has_estimate = 0; problem says why).
CREATE TABLE thermal_points (
    run_id          INTEGER NOT NULL,
    slot            INTEGER NOT NULL,
    step_index      INTEGER NOT NULL,
    held_out        INTEGER NOT NULL CHECK (held_out IN (0, 1)),
    has_estimate    INTEGER NOT NULL CHECK (has_estimate IN (0, 1)),
    problem         TEXT NOT NULL DEFAULT '',
    temperature_c   REAL NOT NULL,           -- the unit's own sensor over the windows
    chamber_c       REAL NOT NULL,           -- chamber air over the same windows
    sensor_flagged  INTEGER NOT NULL CHECK (sensor_flagged IN (0, 1)),  -- |unit - chamber| beyond the soak rule's limit
    m11 REAL, m12 REAL, m13 REAL, m21 REAL, m22 REAL, m23 REAL, m31 REAL, m32 REAL, m33 REAL,
    m_sigma11 REAL, m_sigma12 REAL, m_sigma13 REAL, m_sigma21 REAL, m_sigma22 REAL, m_sigma23 REAL,
    m_sigma31 REAL, m_sigma32 REAL, m_sigma33 REAL,
    bias_x_dps REAL, bias_y_dps REAL, bias_z_dps REAL,
    bias_sigma_x_dps REAL, bias_sigma_y_dps REAL, bias_sigma_z_dps REAL,
    PRIMARY KEY (run_id, slot, step_index),
    FOREIGN KEY (run_id, slot) REFERENCES run_units(run_id, slot),
    FOREIGN KEY (run_id, step_index) REFERENCES thermal_steps(run_id, step_index)
);

-- One unit's model and held-out check. The model columns are NULL when there
-- is no model (model_problem says why), the held-out ones when there was no
-- held-out check.
CREATE TABLE thermal_models (
    run_id                       INTEGER NOT NULL,
    slot                         INTEGER NOT NULL,
    model_order                  INTEGER CHECK (model_order BETWEEN 0 AND 3),
    t_ref_c                      REAL,   -- x = (T - t_ref_c) / t_scale_c
    t_scale_c                    REAL,
    t_min_c                      REAL,   -- the fitted range
    t_max_c                      REAL,
    model_problem                TEXT NOT NULL DEFAULT '',
    held_out_temperature_c       REAL,
    held_out_max_abs_normalized  REAL,   -- max |difference / sigma| over the 12 quantities
    held_out_extrapolated        INTEGER CHECK (held_out_extrapolated IN (0, 1)),
    held_out_residual_deg        REAL,   -- compensated with M(T)^-1 at the held-out temperature
    held_out_residual_u_deg      REAL,
    PRIMARY KEY (run_id, slot),
    FOREIGN KEY (run_id, slot) REFERENCES run_units(run_id, slot)
);

-- One quantity of a unit's model: quantity 0..8 is M row-major (m11 .. m33),
-- 9..11 the bias x, y, z (deg/s). value(x) = sum_j coef_j x^j; coefficients
-- and covariance above the model's order are NULL. cov_ij is the coefficient
-- covariance, every element as fitted (its rounding is not symmetrised). held_out_difference
-- (estimate - model) and held_out_sigma are the held-out check's.
CREATE TABLE thermal_fits (
    run_id     INTEGER NOT NULL,
    slot       INTEGER NOT NULL,
    quantity   INTEGER NOT NULL CHECK (quantity BETWEEN 0 AND 11),
    coef_0 REAL NOT NULL, coef_1 REAL, coef_2 REAL, coef_3 REAL,
    cov_00 REAL NOT NULL, cov_01 REAL, cov_02 REAL, cov_03 REAL,
    cov_10 REAL, cov_11 REAL, cov_12 REAL, cov_13 REAL,
    cov_20 REAL, cov_21 REAL, cov_22 REAL, cov_23 REAL,
    cov_30 REAL, cov_31 REAL, cov_32 REAL, cov_33 REAL,
    chi2       REAL NOT NULL,
    dof        INTEGER NOT NULL,
    held_out_difference REAL,
    held_out_sigma      REAL,
    PRIMARY KEY (run_id, slot, quantity),
    FOREIGN KEY (run_id, slot) REFERENCES thermal_models(run_id, slot)
);

CREATE TRIGGER thermal_steps_no_update BEFORE UPDATE ON thermal_steps
BEGIN SELECT RAISE(ABORT, 'thermal_steps: a finished run''s set points are immutable'); END;
CREATE TRIGGER thermal_steps_no_delete BEFORE DELETE ON thermal_steps
BEGIN SELECT RAISE(ABORT, 'thermal_steps: rows are never deleted'); END;
CREATE TRIGGER thermal_steps_insert_running BEFORE INSERT ON thermal_steps
WHEN (SELECT status FROM runs WHERE id = NEW.run_id) <> 'running'
BEGIN SELECT RAISE(ABORT, 'thermal_steps: the run is finished'); END;
CREATE TRIGGER thermal_points_no_update BEFORE UPDATE ON thermal_points
BEGIN SELECT RAISE(ABORT, 'thermal_points: finished estimates are immutable (retest with a new run)'); END;
CREATE TRIGGER thermal_points_no_delete BEFORE DELETE ON thermal_points
BEGIN SELECT RAISE(ABORT, 'thermal_points: rows are never deleted'); END;
CREATE TRIGGER thermal_points_insert_running BEFORE INSERT ON thermal_points
WHEN (SELECT status FROM runs WHERE id = NEW.run_id) <> 'running'
BEGIN SELECT RAISE(ABORT, 'thermal_points: the run is finished'); END;
CREATE TRIGGER thermal_models_no_update BEFORE UPDATE ON thermal_models
BEGIN SELECT RAISE(ABORT, 'thermal_models: finished models are immutable (retest with a new run)'); END;
CREATE TRIGGER thermal_models_no_delete BEFORE DELETE ON thermal_models
BEGIN SELECT RAISE(ABORT, 'thermal_models: rows are never deleted'); END;
CREATE TRIGGER thermal_models_insert_running BEFORE INSERT ON thermal_models
WHEN (SELECT status FROM runs WHERE id = NEW.run_id) <> 'running'
BEGIN SELECT RAISE(ABORT, 'thermal_models: the run is finished'); END;
CREATE TRIGGER thermal_fits_no_update BEFORE UPDATE ON thermal_fits
BEGIN SELECT RAISE(ABORT, 'thermal_fits: finished coefficients are immutable (retest with a new run)'); END;
CREATE TRIGGER thermal_fits_no_delete BEFORE DELETE ON thermal_fits
BEGIN SELECT RAISE(ABORT, 'thermal_fits: rows are never deleted'); END;
CREATE TRIGGER thermal_fits_insert_running BEFORE INSERT ON thermal_fits
WHEN (SELECT status FROM runs WHERE id = NEW.run_id) <> 'running'
BEGIN SELECT RAISE(ABORT, 'thermal_fits: the run is finished'); END;
