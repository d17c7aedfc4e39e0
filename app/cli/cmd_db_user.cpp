// imualign db user: the station's users (engineers who may change its
// settings in imualign-gui). Passwords come from stdin only: never on the
// command line (visible in ps and shell history), never echoed on a terminal,
// never printed or logged.
#include "cli_common.h"
#include "cmd_db_user.h"

#include "imualign/db/sqlite_store.h"
#include "imualign/db/station_audit.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>
#include <QRegularExpression>

#include <cstdio>
#include <string>

#include <termios.h>
#include <unistd.h>

namespace imualign::cli {
namespace {

using namespace imualign::db;

QString dbPath(const VerbParser &p) { return p.isSet(QStringLiteral("db")) ? p.text(QStringLiteral("db")) : defaultDatabasePath(); }

void addDbOption(VerbParser &p, bool creates)
{
    p.addValueOption(QStringLiteral("db"),
                     QStringLiteral("The station's results database (default %1)%2.")
                         .arg(defaultDatabasePath(), creates ? QStringLiteral("; created when missing") : QString()),
                     QStringLiteral("file"));
}

// Who provisions: the login of the shell that ran the command.
QString actor()
{
    const QString user = qEnvironmentVariable("USER", qEnvironmentVariable("LOGNAME"));
    return user.isEmpty() ? QStringLiteral("uid %1 (imualign db user)").arg(::getuid()) : user;
}

// One line from stdin without its line end; false at end of input.
bool readLine(std::string &line)
{
    line.clear();
    int c;
    while ((c = std::fgetc(stdin)) != EOF && c != '\n')
        line.push_back(char(c));
    if (!line.empty() && line.back() == '\r')
        line.pop_back();
    return c != EOF || !line.empty();
}

// A password from a terminal (asked twice, without echo) or the first line of
// piped stdin. Throws UsageError naming what is wrong.
QString readPassword(const QString &user_name)
{
    const bool tty = ::isatty(STDIN_FILENO) == 1;
    auto ask = [&](const char *prompt) {
        std::string line;
        termios saved {};
        if (tty) {
            std::fprintf(stderr, "%s", prompt);
            std::fflush(stderr);
            ::tcgetattr(STDIN_FILENO, &saved);
            termios quiet = saved;
            quiet.c_lflag &= tcflag_t(~ECHO);
            quiet.c_lflag |= ECHONL;
            ::tcsetattr(STDIN_FILENO, TCSAFLUSH, &quiet);
        }
        const bool got = readLine(line);
        if (tty)
            ::tcsetattr(STDIN_FILENO, TCSAFLUSH, &saved);
        if (!got)
            throw UsageError(QStringLiteral("no password on stdin for user '%1' (type it, or pipe one line)").arg(user_name));
        QString text = QString::fromUtf8(line.data(), qsizetype(line.size()));
        std::fill(line.begin(), line.end(), '\0');
        return text;
    };
    const QByteArray first_prompt = QStringLiteral("Password for %1: ").arg(user_name).toUtf8();
    const QString password = ask(first_prompt.constData());
    if (const QString why = passwordProblem(password); !why.isEmpty())
        throw UsageError(QStringLiteral("stdin: %1").arg(why));
    if (tty && ask("Repeat the password: ") != password)
        throw UsageError(QStringLiteral("stdin: the two passwords differ; nothing was changed"));
    return password;
}

// Bad input (name, role, password, an existing or unknown user) is exit 2.
template <typename F>
void asUsage(F &&f)
{
    try {
        f();
    } catch (const UserInputError &e) {
        throw UsageError(QString::fromUtf8(e.what()));
    }
}

int runAdd(const QStringList &args)
{
    VerbParser p(QStringLiteral("db user add"),
                 QStringLiteral("Add a user who may sign in to imualign-gui. The password is read from stdin\n"
                                "(asked twice without echo on a terminal; else the first line)."));
    p.addPositional(QStringLiteral("NAME"), QStringLiteral("The sign-in name."));
    p.addValueOption(QStringLiteral("role"), QStringLiteral("The user's role: engineer."), QStringLiteral("role"));
    addDbOption(p, true);
    if (!p.parse(args))
        return kExitOk;
    const QString name = p.positional(0);
    if (!p.isSet(QStringLiteral("role")))
        throw UsageError(QStringLiteral("missing required option --role (engineer)"));
    const QString role = p.text(QStringLiteral("role"));
    if (role != kRoleEngineer)
        throw UsageError(QStringLiteral("--role: '%1' is not a role (engineer)").arg(role));
    if (!QRegularExpression(QRegularExpression::anchoredPattern(kUserNamePattern)).match(name).hasMatch())
        throw UsageError(QStringLiteral("NAME: '%1' is not allowed (a letter, then letters, digits, '.', '_' or '-'; at most 64)").arg(name.left(80)));
    // Refuse a taken name before asking for a password (the store checks again in its transaction).
    const QString path = dbPath(p);
    if (QFileInfo::exists(path) && StationAudit(path).user(name))
        throw UsageError(QStringLiteral("user '%1' exists already in %2 (imualign db user passwd changes the password)").arg(name, path));
    const QString password = readPassword(name);
    StationAudit audit(path);
    asUsage([&] { audit.addUser(name, role, password, actor()); });
    if (p.json())
        printJson(QJsonObject{{"user", name}, {"role", role}, {"database", path}, {"added", true}});
    else
        printText(QStringLiteral("User %1 (%2) added to %3\n").arg(name, role, path));
    return kExitOk;
}

int runPasswd(const QStringList &args)
{
    VerbParser p(QStringLiteral("db user passwd"),
                 QStringLiteral("Set a user's password, read from stdin (asked twice without echo on a terminal;\n"
                                "else the first line)."));
    p.addPositional(QStringLiteral("NAME"), QStringLiteral("The sign-in name."));
    addDbOption(p, false);
    if (!p.parse(args))
        return kExitOk;
    const QString name = p.positional(0);
    const QString path = dbPath(p);
    if (!QFileInfo::exists(path))
        throw StoreError(QStringLiteral("database '%1' does not exist").arg(path));
    StationAudit audit(path);
    if (!audit.user(name))
        throw UsageError(QStringLiteral("no user '%1' in %2 (imualign db user add creates one)").arg(name.left(80), path));
    const QString password = readPassword(name);
    asUsage([&] { audit.setPassword(name, password, actor()); });
    if (p.json())
        printJson(QJsonObject{{"user", name}, {"database", path}, {"password_changed", true}});
    else
        printText(QStringLiteral("Password of %1 changed in %2\n").arg(name, path));
    return kExitOk;
}

int runList(const QStringList &args)
{
    VerbParser p(QStringLiteral("db user list"), QStringLiteral("The station's users (never their password hashes)."));
    addDbOption(p, false);
    if (!p.parse(args))
        return kExitOk;
    const QString path = dbPath(p);
    const StationAudit audit(path, StationAudit::Open::ExistingReadOnly);
    const auto users = audit.users();
    auto time = [](const QDateTime &t) { return t.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss")); };
    if (p.json()) {
        QJsonArray a;
        for (const UserRecord &u : users)
            a.append(QJsonObject{{"name", u.name}, {"role", u.role}, {"created_utc", u.created_utc.toString(Qt::ISODateWithMs)},
                                 {"password_changed_utc", u.password_changed_utc.toString(Qt::ISODateWithMs)},
                                 {"algorithm", u.algorithm}, {"iterations", u.password.iterations}});
        printJson(QJsonObject{{"database", path}, {"users", a}});
        return kExitOk;
    }
    QString out = QStringLiteral("Users of %1: %2\n").arg(path).arg(users.size());
    if (!users.empty())
        out += QStringLiteral("  %1 %2 %3 %4\n").arg(QStringLiteral("name"), -24).arg(QStringLiteral("role"), -10)
                   .arg(QStringLiteral("created (UTC)"), -20).arg(QStringLiteral("password changed (UTC)"));
    for (const UserRecord &u : users)
        out += QStringLiteral("  %1 %2 %3 %4\n").arg(u.name, -24).arg(u.role, -10).arg(time(u.created_utc), -20).arg(time(u.password_changed_utc));
    printText(out);
    return kExitOk;
}

}  // namespace

int runDbUser(const QStringList &args)
{
    // args[0] is "user"; args[1] the sub-verb.
    static const QStringList kSub = {QStringLiteral("add"), QStringLiteral("passwd"), QStringLiteral("list")};
    const QString sub = args.value(1);
    if (sub.isEmpty())
        throw UsageError(QStringLiteral("missing db user command (add, passwd, list)"));
    if (sub == QLatin1String("--help") || sub == QLatin1String("-h")) {
        printText(QStringLiteral("Usage: imualign db user <add|passwd|list> [options]   (imualign db user <command> --help)\n"));
        return kExitOk;
    }
    if (!kSub.contains(sub))
        throw UsageError(QStringLiteral("unknown db user command '%1' (add, passwd, list)").arg(sub));
    const QStringList rest = args.mid(1);
    if (sub == QLatin1String("add"))
        return runAdd(rest);
    if (sub == QLatin1String("passwd"))
        return runPasswd(rest);
    return runList(rest);
}

}  // namespace imualign::cli
