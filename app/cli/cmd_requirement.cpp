// imualign requirement: allowable misalignment for a maneuver (article
// Example 2), and the forward direction: the error a given M causes.
#include "cli_common.h"
#include "commands.h"

#include "imualign/core/maneuver.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>

namespace imualign::cli {
namespace {

constexpr const char *kAxes = "XYZ";

QString termName(int i, int j)
{
    return i == j ? QStringLiteral("Psi_%1").arg(QChar(kAxes[i]))
                  : QStringLiteral("phi_%1%2").arg(QChar(kAxes[i])).arg(QChar(kAxes[j]));
}

std::array<bool, 3> parseGyros(const QString &raw)
{
    std::array<bool, 3> used{false, false, false};
    for (const QString &part : raw.split(QLatin1Char(','))) {
        const QString t = part.trimmed().toLower();
        if (t == QLatin1String("x"))
            used[0] = true;
        else if (t == QLatin1String("y"))
            used[1] = true;
        else if (t == QLatin1String("z"))
            used[2] = true;
        else
            throw UsageError(QStringLiteral("--gyros: '%1' in '%2' is not x, y or z").arg(part, raw));
    }
    return used;
}

QJsonValue optionalJson(const std::optional<double> &v) { return v ? QJsonValue(*v) : QJsonValue(QJsonValue::Null); }

}  // namespace

int requirementCommand(const QStringList &args)
{
    VerbParser p(QStringLiteral("requirement"),
                 QStringLiteral("Largest misalignment each gyro tolerates in a maneuver (article eq. 5-13,\n"
                                "Example 2); with --matrix or --angles-deg, the angle error that response causes.\n"
                                "Exit code 1 when a given response breaks an allowed error."));
    p.addValueOption(QStringLiteral("maneuver-deg"), QStringLiteral("Rotation about global X,Y,Z during the maneuver."), QStringLiteral("X,Y,Z"));
    p.addValueOption(QStringLiteral("max-error-deg"), QStringLiteral("Allowed angle error: one value for every gyro, or X,Y,Z."), QStringLiteral("e|X,Y,Z"));
    p.addValueOption(QStringLiteral("gyros"), QStringLiteral("Gyros that carry a requirement (default x,y,z)."), QStringLiteral("list"));
    p.addValueOption(QStringLiteral("matrix"), QStringLiteral("Response matrix M, 9 values row-major (forward direction)."), QStringLiteral("m11,...,m33"));
    p.addValueOption(QStringLiteral("angles-deg"), QStringLiteral("Misalignment angles, 9 values row-major: Psi_i on the diagonal, phi_ij off it."), QStringLiteral("a11,...,a33"));
    if (!p.parse(args))
        return kExitOk;

    using D = VerbParser::Domain;
    const Eigen::Vector3d maneuver = toVector3(p.numberList(QStringLiteral("maneuver-deg"), {3}, D::Any));
    const Eigen::Vector3d max_error = toVector3(p.numberList(QStringLiteral("max-error-deg"), {1, 3}, D::Positive));
    const std::array<bool, 3> used =
        p.isSet(QStringLiteral("gyros")) ? parseGyros(p.text(QStringLiteral("gyros"))) : std::array<bool, 3>{true, true, true};
    if (p.isSet(QStringLiteral("matrix")) && p.isSet(QStringLiteral("angles-deg")))
        throw UsageError(QStringLiteral("--matrix and --angles-deg are alternatives; give one"));

    std::optional<Eigen::Matrix3d> response;
    if (p.isSet(QStringLiteral("matrix")) || p.isSet(QStringLiteral("angles-deg"))) {
        const bool is_matrix = p.isSet(QStringLiteral("matrix"));
        const auto v = p.numberList(is_matrix ? QStringLiteral("matrix") : QStringLiteral("angles-deg"), {9}, D::Any);
        Eigen::Matrix3d m;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                m(i, j) = v[3 * i + j];
        response = is_matrix ? m : responseFromAngles(m);
    }

    const AllowableMisalignment a = allowableMisalignment(maneuver, max_error, used);
    std::optional<Eigen::Vector3d> predicted;
    bool within = true;
    if (response) {
        predicted = predictedAngleErrorDeg(*response, maneuver);
        for (int i = 0; i < 3; ++i)
            if (used[i] && std::abs((*predicted)[i]) > max_error[i])
                within = false;
    }

    if (p.json()) {
        QJsonObject o;
        QJsonArray limits;
        for (int i = 0; i < 3; ++i) {
            QJsonObject g;
            g[QStringLiteral("gyro")] = QString(QChar(kAxes[i]));
            g[QStringLiteral("constrained")] = used[i];
            g[QStringLiteral("max_error_deg")] = used[i] ? QJsonValue(max_error[i]) : QJsonValue(QJsonValue::Null);
            QJsonObject terms;
            for (int j = 0; j < 3; ++j)
                terms[termName(i, j)] = optionalJson(a.term_limit_deg[i][j]);
            g[QStringLiteral("term_limit_deg")] = terms;
            g[QStringLiteral("joint_limit_deg")] = optionalJson(a.joint_limit_deg[i]);
            limits.append(g);
        }
        o[QStringLiteral("maneuver_deg")] = QJsonArray{maneuver[0], maneuver[1], maneuver[2]};
        o[QStringLiteral("gyros")] = limits;
        o[QStringLiteral("governing_deg")] = optionalJson(a.governing_deg);
        QJsonArray gov;
        for (const auto &t : a.governing_terms)
            gov.append(termName(t.gyro, t.axis));
        o[QStringLiteral("governing_terms")] = gov;
        if (predicted) {
            o[QStringLiteral("predicted_error_deg")] = QJsonArray{(*predicted)[0], (*predicted)[1], (*predicted)[2]};
            o[QStringLiteral("within_limits")] = within;
        }
        printJson(o);
        return within ? kExitOk : kExitNotMet;
    }

    auto cell = [](const std::optional<double> &v) {
        return v ? QStringLiteral("%1").arg(fixed(*v, 3), 12) : QStringLiteral("%1").arg(QStringLiteral("no limit"), 12);
    };
    QString out = QStringLiteral("Allowable misalignment (article eq. 5-13) for a maneuver of X %1, Y %2, Z %3 deg\n")
                      .arg(maneuver[0]).arg(maneuver[1]).arg(maneuver[2]);
    out += QStringLiteral("  term limits in deg: Psi_i on-axis, phi_ij gyro i toward axis j, each term alone\n");
    out += QStringLiteral("  %1 %2 %3 %4 %5 %6\n")
               .arg(QStringLiteral("gyro"), -6).arg(QStringLiteral("max err"), 9)
               .arg(QStringLiteral("about X"), 12).arg(QStringLiteral("about Y"), 12).arg(QStringLiteral("about Z"), 12)
               .arg(QStringLiteral("all at once"), 12);
    for (int i = 0; i < 3; ++i) {
        if (!used[i]) {
            out += QStringLiteral("  %1 %2\n").arg(QString(QChar(kAxes[i])), -6).arg(QStringLiteral("(no requirement)"));
            continue;
        }
        out += QStringLiteral("  %1 %2 %3 %4 %5 %6\n")
                   .arg(QString(QChar(kAxes[i])), -6).arg(fixed(max_error[i], 3), 9)
                   .arg(cell(a.term_limit_deg[i][0]), cell(a.term_limit_deg[i][1]), cell(a.term_limit_deg[i][2]),
                        cell(a.joint_limit_deg[i]));
    }
    if (a.governing_deg) {
        QStringList names;
        for (const auto &t : a.governing_terms)
            names << termName(t.gyro, t.axis);
        out += QStringLiteral("  governing requirement: %1 deg (%2)\n").arg(fixed(*a.governing_deg, 3), names.join(QStringLiteral(", ")));
    } else {
        out += QStringLiteral("  governing requirement: none (this maneuver cannot exceed the allowed errors)\n");
    }
    if (predicted) {
        out += QStringLiteral("Predicted angle error theta_G - theta_w (eq. 31) for the given response:\n");
        for (int i = 0; i < 3; ++i)
            out += QStringLiteral("  gyro %1 %2 deg%3\n")
                       .arg(QChar(kAxes[i])).arg(fixed((*predicted)[i], 4), 10)
                       .arg(!used[i] ? QString() : std::abs((*predicted)[i]) > max_error[i] ? QStringLiteral("  EXCEEDS the allowed error")
                                                                                        : QStringLiteral("  within the allowed error"));
    }
    printText(out);
    return within ? kExitOk : kExitNotMet;
}

}  // namespace imualign::cli
