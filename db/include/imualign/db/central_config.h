#pragma once
// Where the line's central PostgreSQL database is and how to log in.
//
// Read from a JSON file that only its owner may read (mode 0600 or 0400: a
// file that its group or others can read, or that another user owns, is
// refused, since it holds a password), and/or from the environment:
//   IMUALIGN_CENTRAL_HOST, _PORT, _DATABASE, _USER, _PASSWORD, _SSLMODE,
//   _SSLROOTCERT, _SSLCERT, _SSLKEY, _CONNECT_TIMEOUT_S
// A variable that is set overrides the file's value. The password is never
// part of any message (describe() leaves it out).

#include <QString>

#include <map>
#include <optional>
#include <stdexcept>

namespace imualign::db {

// A central configuration that cannot be used (unreadable, unsafe mode, bad
// JSON, unknown key, missing value). The CLI maps it to exit code 2.
class ConfigError : public std::runtime_error {
public:
    explicit ConfigError(const QString &message) : std::runtime_error(message.toStdString()) {}
};

struct CentralConfig {
    QString host;
    int port = 5432;
    QString database = QStringLiteral("imualign");
    QString user;
    QString password;
    // libpq TLS keywords passed to the driver as connect options:
    // sslmode, sslrootcert, sslcert, sslkey, sslcrl, sslcompression ...
    std::map<QString, QString> tls;
    int connect_timeout_s = 5;
    // Create the database (CREATE DATABASE, through the 'postgres' maintenance
    // database) when it does not exist; the schema is always created/migrated.
    bool create_database = true;

    // "user@host:port/database (sslmode=...)" without the password.
    QString describe() const;
    // The QPSQL connect options: TLS keywords and timeouts, ';'-separated.
    QString connectOptions() const;
};

// The default file: <config dir>/imualign/central.json (~/.config/imualign/central.json).
QString defaultCentralConfigPath();

// Reads `path` (when not empty; a missing file is an error), then applies the
// environment (`env`, name -> value; the process environment when null).
// Throws ConfigError naming the file and key. Host and user are required.
CentralConfig loadCentralConfig(const QString &path, const std::map<QString, QString> *env = nullptr);

// File format (all keys but host and user optional):
// {"version": 1, "host": "central.line1", "port": 5432, "database": "imualign",
//  "user": "station", "password": "...", "connect_timeout_s": 5,
//  "create_database": true,
//  "tls": {"sslmode": "verify-full", "sslrootcert": "/etc/imualign/ca.pem"}}

}  // namespace imualign::db
