#include "imualign/db/records.h"

namespace imualign::db {
namespace {

template <typename E, std::size_t N>
std::optional<E> lookup(const QString &s, const std::array<std::pair<E, const char *>, N> &table)
{
    for (const auto &[e, name] : table)
        if (s == QLatin1String(name))
            return e;
    return std::nullopt;
}

template <typename E, std::size_t N>
QString name(E e, const std::array<std::pair<E, const char *>, N> &table)
{
    for (const auto &[k, n] : table)
        if (k == e)
            return QString::fromLatin1(n);
    return {};
}

constexpr std::array<std::pair<RunStatus, const char *>, 5> kStatus = {{{RunStatus::Running, "running"},
                                                                         {RunStatus::Passed, "passed"},
                                                                         {RunStatus::Failed, "failed"},
                                                                         {RunStatus::Aborted, "aborted"},
                                                                         {RunStatus::Error, "error"}}};
constexpr std::array<std::pair<Verdict, const char *>, 4> kVerdict = {
    {{Verdict::Pending, "pending"}, {Verdict::Pass, "pass"}, {Verdict::Fail, "fail"}, {Verdict::Error, "error"}}};
constexpr std::array<std::pair<StepKind, const char *>, 3> kKind = {
    {{StepKind::Static, "static"}, {StepKind::Rotation, "rotation"}, {StepKind::Verification, "verification"}}};

}  // namespace

QString toString(RunStatus s) { return name(s, kStatus); }
QString toString(Verdict v) { return name(v, kVerdict); }
QString toString(StepKind k) { return name(k, kKind); }
std::optional<RunStatus> runStatusFromString(const QString &s) { return lookup(s, kStatus); }
std::optional<Verdict> verdictFromString(const QString &s) { return lookup(s, kVerdict); }
std::optional<StepKind> stepKindFromString(const QString &s) { return lookup(s, kKind); }

}  // namespace imualign::db
