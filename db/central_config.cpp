#include "imualign/db/central_config.h"

#include <QDir>
#include "imualign/core/input_file.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcessEnvironment>
#include <QSet>
#include <QStandardPaths>

#include <optional>

#include <sys/stat.h>
#include <unistd.h>

namespace imualign::db {
namespace {

const QSet<QString> kTlsKeys = {QStringLiteral("sslmode"),     QStringLiteral("sslrootcert"),
                                QStringLiteral("sslcert"),     QStringLiteral("sslkey"),
                                QStringLiteral("sslcrl"),      QStringLiteral("sslcompression"),
                                QStringLiteral("sslpassword"), QStringLiteral("ssl_min_protocol_version")};
const QSet<QString> kSslModes = {QStringLiteral("disable"), QStringLiteral("allow"), QStringLiteral("prefer"),
                                 QStringLiteral("require"), QStringLiteral("verify-ca"), QStringLiteral("verify-full")};

// A connect-option value goes into "key=value;..." : refuse what would split it.
void checkOptionValue(const QString &where, const QString &key, const QString &value)
{
    if (value.contains(QLatin1Char(';')) || value.contains(QLatin1Char('=')) || value.contains(QLatin1Char('\n')))
        throw ConfigError(QStringLiteral("%1: %2 must not contain ';', '=' or a newline").arg(where, key));
}

void checkPort(const QString &where, qint64 port)
{
    if (port < 1 || port > 65535)
        throw ConfigError(QStringLiteral("%1: port %2 out of range 1..65535").arg(where).arg(port));
}

void readFile(const QString &path, CentralConfig &c)
{
    const QByteArray native = QFile::encodeName(path);
    struct stat st {};
    if (::stat(native.constData(), &st) != 0)
        throw ConfigError(QStringLiteral("central config '%1' does not exist or cannot be read").arg(path));
    if (!S_ISREG(st.st_mode))
        throw ConfigError(QStringLiteral("central config '%1' is not a regular file").arg(path));
    if (st.st_uid != ::geteuid())
        throw ConfigError(QStringLiteral("central config '%1' belongs to another user (uid %2); it holds a password, "
                                         "so it must be owned by the user running imualign")
                              .arg(path).arg(st.st_uid));
    if (st.st_mode & (S_IRWXG | S_IRWXO))
        throw ConfigError(QStringLiteral("central config '%1' is accessible by group or others (mode %2); it holds a "
                                         "password: chmod 600 '%1'")
                              .arg(path).arg(st.st_mode & 0777, 4, 8, QLatin1Char('0')));
    QByteArray bytes;
    try {
        bytes = QByteArray::fromStdString(readStrictJsonFile(path.toStdString()));
    } catch (const InputFileError &e) {
        throw ConfigError(QStringLiteral("central config '%1': %2").arg(path, QString::fromStdString(e.what())));
    }
    const QJsonObject o = QJsonDocument::fromJson(bytes).object();
    static const QSet<QString> known = {"version", "host", "port", "database", "user", "password",
                                        "connect_timeout_s", "create_database", "tls"};
    for (auto it = o.begin(); it != o.end(); ++it)
        if (!known.contains(it.key()))
            throw ConfigError(QStringLiteral("central config '%1': unknown key '%2'").arg(path, it.key()));
    if (o.value("version").toInt(1) != 1)
        throw ConfigError(QStringLiteral("central config '%1': version %2 is not supported (1)").arg(path).arg(o.value("version").toInt()));
    auto text = [&](const char *key, QString &out) {
        if (!o.contains(QLatin1String(key)))
            return;
        if (!o.value(QLatin1String(key)).isString())
            throw ConfigError(QStringLiteral("central config '%1': %2 must be a string").arg(path, QLatin1String(key)));
        out = o.value(QLatin1String(key)).toString();
    };
    text("host", c.host);
    text("database", c.database);
    text("user", c.user);
    text("password", c.password);
    if (o.contains("port")) {
        if (!o.value("port").isDouble())
            throw ConfigError(QStringLiteral("central config '%1': port must be a number").arg(path));
        c.port = o.value("port").toInt();
        checkPort(QStringLiteral("central config '%1'").arg(path), o.value("port").toInteger());
    }
    if (o.contains("connect_timeout_s")) {
        c.connect_timeout_s = o.value("connect_timeout_s").toInt(-1);
        if (c.connect_timeout_s < 1 || c.connect_timeout_s > 600)
            throw ConfigError(QStringLiteral("central config '%1': connect_timeout_s must be 1..600").arg(path));
    }
    if (o.contains("create_database")) {
        if (!o.value("create_database").isBool())
            throw ConfigError(QStringLiteral("central config '%1': create_database must be true or false").arg(path));
        c.create_database = o.value("create_database").toBool();
    }
    if (o.contains("tls")) {
        if (!o.value("tls").isObject())
            throw ConfigError(QStringLiteral("central config '%1': tls must be an object").arg(path));
        const QJsonObject tls = o.value("tls").toObject();
        for (auto it = tls.begin(); it != tls.end(); ++it) {
            if (!kTlsKeys.contains(it.key()))
                throw ConfigError(QStringLiteral("central config '%1': unknown tls option '%2'").arg(path, it.key()));
            if (!it.value().isString())
                throw ConfigError(QStringLiteral("central config '%1': tls.%2 must be a string").arg(path, it.key()));
            c.tls[it.key()] = it.value().toString();
        }
    }
}

}  // namespace

QString CentralConfig::describe() const
{
    QString s = QStringLiteral("%1@%2:%3/%4").arg(user, host).arg(port).arg(database);
    const auto mode = tls.find(QStringLiteral("sslmode"));
    if (mode != tls.end())
        s += QStringLiteral(" (sslmode=%1)").arg(mode->second);
    return s;
}

QString CentralConfig::connectOptions() const
{
    QStringList parts;
    parts << QStringLiteral("connect_timeout=%1").arg(connect_timeout_s);
    // A server that vanishes without closing the connection is noticed within
    // about 20 s instead of the kernel's two hours.
    parts << QStringLiteral("keepalives=1") << QStringLiteral("keepalives_idle=10")
          << QStringLiteral("keepalives_interval=5") << QStringLiteral("keepalives_count=2");
    // Unacknowledged data (a stalled link mid-send) fails after 20 s too,
    // instead of the kernel's retransmission limit (~15 min).
    parts << QStringLiteral("tcp_user_timeout=20000");
    parts << QStringLiteral("application_name=imualign");
    for (const auto &[k, v] : tls)
        parts << k + QLatin1Char('=') + v;
    return parts.join(QLatin1Char(';'));
}

QString defaultCentralConfigPath()
{
    return QDir(QStandardPaths::writableLocation(QStandardPaths::GenericConfigLocation))
        .filePath(QStringLiteral("imualign/central.json"));
}

CentralConfig loadCentralConfig(const QString &path, const std::map<QString, QString> *env)
{
    CentralConfig c;
    if (!path.isEmpty())
        readFile(path, c);
    std::map<QString, QString> process_env;
    if (!env) {
        const QProcessEnvironment pe = QProcessEnvironment::systemEnvironment();
        for (const QString &k : pe.keys())
            if (k.startsWith(QLatin1String("IMUALIGN_CENTRAL_")))
                process_env[k] = pe.value(k);
        env = &process_env;
    }
    auto get = [&](const char *name) -> std::optional<QString> {
        const auto it = env->find(QStringLiteral("IMUALIGN_CENTRAL_") + QLatin1String(name));
        if (it == env->end())
            return std::nullopt;
        return it->second;
    };
    if (auto v = get("HOST"))
        c.host = *v;
    if (auto v = get("DATABASE"))
        c.database = *v;
    if (auto v = get("USER"))
        c.user = *v;
    if (auto v = get("PASSWORD"))
        c.password = *v;
    if (auto v = get("PORT")) {
        bool ok = false;
        const int port = v->toInt(&ok);
        if (!ok)
            throw ConfigError(QStringLiteral("IMUALIGN_CENTRAL_PORT: '%1' is not a port number").arg(*v));
        checkPort(QStringLiteral("IMUALIGN_CENTRAL_PORT"), port);
        c.port = port;
    }
    if (auto v = get("CONNECT_TIMEOUT_S")) {
        bool ok = false;
        c.connect_timeout_s = v->toInt(&ok);
        if (!ok || c.connect_timeout_s < 1 || c.connect_timeout_s > 600)
            throw ConfigError(QStringLiteral("IMUALIGN_CENTRAL_CONNECT_TIMEOUT_S: '%1' is not 1..600").arg(*v));
    }
    for (const char *k : {"SSLMODE", "SSLROOTCERT", "SSLCERT", "SSLKEY"})
        if (auto v = get(k))
            c.tls[QString::fromLatin1(k).toLower()] = *v;

    const QString where = path.isEmpty() ? QStringLiteral("central config (environment)")
                                         : QStringLiteral("central config '%1'").arg(path);
    if (c.host.trimmed().isEmpty())
        throw ConfigError(QStringLiteral("%1: no host (set \"host\" or IMUALIGN_CENTRAL_HOST)").arg(where));
    if (c.user.trimmed().isEmpty())
        throw ConfigError(QStringLiteral("%1: no user (set \"user\" or IMUALIGN_CENTRAL_USER)").arg(where));
    if (c.database.trimmed().isEmpty())
        throw ConfigError(QStringLiteral("%1: empty database name").arg(where));
    for (const auto &[k, v] : c.tls)
        checkOptionValue(where, k, v);
    const auto mode = c.tls.find(QStringLiteral("sslmode"));
    if (mode != c.tls.end() && !kSslModes.contains(mode->second))
        throw ConfigError(QStringLiteral("%1: sslmode '%2' is not one of disable, allow, prefer, require, verify-ca, "
                                         "verify-full")
                              .arg(where, mode->second));
    return c;
}

}  // namespace imualign::db
