-- imualign central results database, schema version 4 (PostgreSQL 15): a
-- thermal run's chamber totals, column for column as the station's
-- resources/db/sqlite/0006_chamber_times.sql (same names, same order after
-- the station's columns), so a replicated run hashes the same. Descriptions there.
ALTER TABLE runs ADD COLUMN chamber_time_s DOUBLE PRECISION;
ALTER TABLE runs ADD COLUMN soak_time_s DOUBLE PRECISION;
ALTER TABLE runs ADD COLUMN chamber_safe INTEGER CHECK (chamber_safe IN (0, 1));
