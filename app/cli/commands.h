#pragma once
// The CLI's verbs. Each takes its arguments with args[0] = the verb name and
// returns a documented exit code; UsageError and PreconditionError escaping a
// verb become one line on stderr and exit code 2 (see main.cpp).

#include <QStringList>

namespace imualign::cli {

int budgetCommand(const QStringList &args);
int requirementCommand(const QStringList &args);
int planCommand(const QStringList &args);
int designProfileCommand(const QStringList &args);  // plan --design-profile
int dbCommand(const QStringList &args);
int adevCommand(const QStringList &args);
int tableCommand(const QStringList &args);
int recordCommand(const QStringList &args);
int runCommand(const QStringList &args);
int analyzeCommand(const QStringList &args);
int reportCommand(const QStringList &args);  // imualign-render only
// imualign: runs imualign-render (<dir of this program>/../libexec) in this
// process's place with the same arguments; returns (exit 3, one line on
// stderr) only when it cannot (render_exec.cpp).
int execRenderer(int argc, char *argv[]);

}  // namespace imualign::cli
