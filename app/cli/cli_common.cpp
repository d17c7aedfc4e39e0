#include "cli_common.h"

#include <QJsonDocument>
#include <QTextStream>

#include <cmath>
#include <cstdio>

namespace imualign::cli {

VerbParser::VerbParser(const QString &verb, const QString &description) : verb_(verb)
{
    parser_.setApplicationDescription(description);
    parser_.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
    parser_.addHelpOption();
    addFlag(QStringLiteral("json"), QStringLiteral("Print the result as JSON instead of a table."));
}

void VerbParser::addValueOption(const QString &name, const QString &description, const QString &value_name)
{
    parser_.addOption(QCommandLineOption(name, description, value_name));
}

void VerbParser::addFlag(const QString &name, const QString &description)
{
    parser_.addOption(QCommandLineOption(name, description));
}

void VerbParser::addPositional(const QString &name, const QString &description)
{
    parser_.addPositionalArgument(name, description);
    positional_names_ << name;
}

bool VerbParser::parse(const QStringList &args)
{
    // args[0] is the (possibly two-word) verb, already matched by the caller.
    QStringList full = args;
    full[0] = QStringLiteral("imualign ") + verb_;
    if (!parser_.parse(full))
        throw UsageError(parser_.errorText());
    if (parser_.isSet(QStringLiteral("help"))) {
        // The parser names argv[0]; show the verb the user typed instead.
        QString help = parser_.helpText();
        const qsizetype eol = help.indexOf(QLatin1Char('\n'));
        help.replace(0, eol, QStringLiteral("Usage: imualign %1 [options] %2").arg(verb_, positional_names_.join(QLatin1Char(' '))).trimmed());
        printText(help);
        return false;
    }
    const QStringList pos = parser_.positionalArguments();
    if (pos.size() > positional_names_.size())
        throw UsageError(QStringLiteral("unexpected argument '%1'").arg(pos.at(positional_names_.size())));
    if (pos.size() < positional_names_.size())
        throw UsageError(QStringLiteral("missing argument %1").arg(positional_names_.at(pos.size())));
    return true;
}

namespace {

double parseNumber(const QString &name, const QString &raw, VerbParser::Domain domain)
{
    bool ok = false;
    const double v = raw.trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(v))
        throw UsageError(QStringLiteral("--%1: '%2' is not a finite number").arg(name, raw));
    if (domain == VerbParser::Domain::Positive && !(v > 0))
        throw UsageError(QStringLiteral("--%1: '%2' must be > 0").arg(name, raw));
    if (domain == VerbParser::Domain::NonNegative && !(v >= 0))
        throw UsageError(QStringLiteral("--%1: '%2' must be >= 0").arg(name, raw));
    return v;
}

}  // namespace

double VerbParser::number(const QString &name, Domain domain) const
{
    if (!parser_.isSet(name))
        throw UsageError(QStringLiteral("missing required option --%1").arg(name));
    return parseNumber(name, parser_.value(name), domain);
}

std::optional<double> VerbParser::optionalNumber(const QString &name, Domain domain) const
{
    if (!parser_.isSet(name))
        return std::nullopt;
    return parseNumber(name, parser_.value(name), domain);
}

std::vector<double> VerbParser::numberList(const QString &name, std::initializer_list<int> counts,
                                           Domain domain) const
{
    if (!parser_.isSet(name))
        throw UsageError(QStringLiteral("missing required option --%1").arg(name));
    const QString raw = parser_.value(name);
    const QStringList parts = raw.split(QLatin1Char(','));
    bool count_ok = false;
    QStringList allowed;
    for (int c : counts) {
        count_ok = count_ok || parts.size() == c;
        allowed << QString::number(c);
    }
    if (!count_ok)
        throw UsageError(QStringLiteral("--%1: '%2' has %3 value(s), expected %4 (comma-separated)")
                             .arg(name, raw)
                             .arg(parts.size())
                             .arg(allowed.join(QStringLiteral(" or "))));
    std::vector<double> out;
    for (const QString &p : parts) {
        bool ok = false;
        const double v = p.trimmed().toDouble(&ok);
        if (!ok || !std::isfinite(v))
            throw UsageError(QStringLiteral("--%1: '%2' in '%3' is not a finite number").arg(name, p, raw));
        if (domain == Domain::Positive && !(v > 0))
            throw UsageError(QStringLiteral("--%1: '%2' in '%3' must be > 0").arg(name, p, raw));
        if (domain == Domain::NonNegative && !(v >= 0))
            throw UsageError(QStringLiteral("--%1: '%2' in '%3' must be >= 0").arg(name, p, raw));
        out.push_back(v);
    }
    return out;
}

QString VerbParser::text(const QString &name) const
{
    if (!parser_.isSet(name))
        throw UsageError(QStringLiteral("missing required option --%1").arg(name));
    return parser_.value(name);
}

Eigen::Vector3d toVector3(const std::vector<double> &v)
{
    if (v.size() == 1)
        return Eigen::Vector3d::Constant(v[0]);
    return Eigen::Vector3d(v.at(0), v.at(1), v.at(2));
}

void printJson(const QJsonObject &object)
{
    const QByteArray bytes = QJsonDocument(object).toJson(QJsonDocument::Indented);
    std::fwrite(bytes.constData(), 1, static_cast<size_t>(bytes.size()), stdout);
    std::fflush(stdout);
}

void printText(const QString &text)
{
    const QByteArray bytes = text.toUtf8();
    std::fwrite(bytes.constData(), 1, static_cast<size_t>(bytes.size()), stdout);
    std::fflush(stdout);
}

QString fixed(double v, int decimals) { return QString::number(v, 'f', decimals); }

}  // namespace imualign::cli
