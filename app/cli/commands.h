#pragma once
// The CLI's verbs. Each takes its arguments with args[0] = the verb name and
// returns a documented exit code; UsageError and PreconditionError escaping a
// verb become one line on stderr and exit code 2 (see main.cpp).

#include <QStringList>

namespace imualign::cli {

int runBudget(const QStringList &args);
int runRequirement(const QStringList &args);
int runPlan(const QStringList &args);
int runDb(const QStringList &args);
int runAdev(const QStringList &args);
int runTable(const QStringList &args);
int runRecord(const QStringList &args);
int runRun(const QStringList &args);
int runAnalyze(const QStringList &args);
int runReport(const QStringList &args);

}  // namespace imualign::cli
