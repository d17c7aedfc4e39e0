-- imualign results store, schema version 3 (SQLite): the station's users,
-- the people who may change its settings from imualign-gui (the engineer
-- role; operators do not sign in). Local to the station: the replicator
-- copies runs and events to the central database, never this table, so no
-- password hash leaves the station. Provisioned with `imualign db user`.
-- Every change to a user is logged in `events` (kinds user-add, user-passwd)
-- in the same transaction.

CREATE TABLE users (
    name                  TEXT PRIMARY KEY COLLATE NOCASE,    -- sign-in name; "Alice" and "alice" are one user
    role                  TEXT NOT NULL CHECK (role IN ('engineer')),
    algorithm             TEXT NOT NULL CHECK (algorithm = 'pbkdf2-hmac-sha256'),
    iterations            INTEGER NOT NULL CHECK (iterations >= 100000),   -- PBKDF2 iteration count of this hash
    salt                  BLOB NOT NULL CHECK (length(salt) >= 16),        -- random, per password
    hash                  BLOB NOT NULL CHECK (length(hash) = 32),         -- PBKDF2-HMAC-SHA256(NFC UTF-8 password, salt)
    created_utc           TEXT NOT NULL,
    password_changed_utc  TEXT NOT NULL
);
