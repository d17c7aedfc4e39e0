-- imualign results store, schema version 6 (SQLite): a thermal run's chamber
-- totals (issue 21, docs/chamber.md "Times"; core RunReport): the chamber time
-- from the first set point's command to the table at rest after the last,
-- the sum of the soaks, and whether the chamber confirmed its safe state on
-- the way out. Written in the transaction that finishes the run, before its
-- chain hash, so they are part of it; NULL for every rate-only run (NULL
-- columns are not hashed: every older run hashes as before).
ALTER TABLE runs ADD COLUMN chamber_time_s REAL;
ALTER TABLE runs ADD COLUMN soak_time_s REAL;
ALTER TABLE runs ADD COLUMN chamber_safe INTEGER CHECK (chamber_safe IN (0, 1));
