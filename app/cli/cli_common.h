#pragma once
// Shared plumbing of the CLI verbs: option parsing with messages that name
// the option and the value, and the documented exit codes.

#include <QCommandLineParser>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <Eigen/Core>

#include <optional>
#include <stdexcept>
#include <vector>

namespace imualign::cli {

// Exit codes (docs/cli.md, "Exit codes").
enum ExitCode : int {
    kExitOk = 0,
    kExitNotMet = 1,   // the answer is "no": e.g. no averaging time meets the limit
    kExitUsage = 2,    // bad usage or bad input; nothing written to stdout
    kExitStation = 3,  // a station fault (table, ports, database)
};

// Bad usage or input. The message is printed as one line on stderr,
// prefixed with "imualign <verb>: ".
class UsageError : public std::runtime_error {
public:
    explicit UsageError(const QString &message) : std::runtime_error(message.toStdString()) {}
};

// A verb's parser with the options every verb has (--help, --json).
class VerbParser {
public:
    VerbParser(const QString &verb, const QString &description);
    QCommandLineParser &parser() { return parser_; }
    void addValueOption(const QString &name, const QString &description, const QString &value_name);
    void addFlag(const QString &name, const QString &description);
    // A required positional argument (in order of declaration).
    void addPositional(const QString &name, const QString &description);

    // Parses args (args[0] is the verb). Returns false when --help was given
    // and printed (the caller exits 0). Throws UsageError otherwise on error.
    bool parse(const QStringList &args);

    bool json() const { return parser_.isSet(QStringLiteral("json")); }
    bool isSet(const QString &name) const { return parser_.isSet(name); }

    // A required number; domain checks name the option and the value.
    enum class Domain { Any, Positive, NonNegative };
    double number(const QString &name, Domain domain) const;
    std::optional<double> optionalNumber(const QString &name, Domain domain) const;
    // A comma-separated list of exactly one of the allowed counts.
    std::vector<double> numberList(const QString &name, std::initializer_list<int> counts, Domain domain) const;
    QString text(const QString &name) const;
    QString positional(int index) const { return parser_.positionalArguments().value(index); }

private:
    QString verb_;
    QCommandLineParser parser_;
    QStringList positional_names_;
};

// Parses "a,b,c" into an Eigen vector; helper for 3-vectors.
Eigen::Vector3d toVector3(const std::vector<double> &v);

// Prints a JSON object (indented) to stdout.
void printJson(const QJsonObject &object);
// Prints text to stdout as-is.
void printText(const QString &text);

// Fixed-point formatting for tables.
QString fixed(double v, int decimals);

}  // namespace imualign::cli
