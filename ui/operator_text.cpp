#include "imualign/ui/operator_text.h"

#include <QLocale>

#include <algorithm>
#include <cmath>

namespace imualign::ui {
namespace {

bool hasCode(const std::vector<FailureCode> &codes, FailureCode c) { return std::find(codes.begin(), codes.end(), c) != codes.end(); }

// The code that says most about why a run stopped: a safety stop before a
// comms fault before the operator's abort before the rest.
std::optional<FailureCode> leadingCode(const std::vector<FailureCode> &codes)
{
    for (FailureCode c : {FailureCode::Estop, FailureCode::Interlock, FailureCode::Watchdog, FailureCode::TableFault, FailureCode::TableComms,
                          FailureCode::SettleTimeout, FailureCode::UnitPort, FailureCode::OperatorAbort, FailureCode::Database,
                          FailureCode::Config, FailureCode::Internal, FailureCode::UnitFailed})
        if (hasCode(codes, c))
            return c;
    return std::nullopt;
}

// In the GUI's locale (3,69 in German), with a true minus sign.
QString number(double v, int decimals) { return QLocale().toString(v, 'f', decimals).replace(QLatin1Char('-'), QChar(0x2212)); }

// Decimals that show a value next to its limit without noise.
int decimalsFor(double limit) { return limit >= 100 ? 0 : limit >= 1 ? 2 : 3; }

}  // namespace

QString OperatorText::minutesSeconds(double seconds)
{
    const long s = std::max(0L, std::lround(seconds));
    return QStringLiteral("%1:%2").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'));
}

QString OperatorText::clockTime(const QTime &t)
{
    // The locale's long time format (seconds, 24 h or AM/PM as it has it) without its time zone.
    QString format = QLocale().timeFormat(QLocale::LongFormat);
    format.remove(QLatin1Char('t'));
    return QLocale().toString(t, format.trimmed());
}

QString OperatorText::runHeadline(const RunReport &r, bool opened)
{
    if (!opened)
        return tr("Run not started: the station could not start");
    if (r.status == RunStatus::Passed)
        return tr("Run passed");
    if (r.status == RunStatus::Failed)
        return tr("Run failed");
    switch (leadingCode(r.failure_codes).value_or(FailureCode::Internal)) {
    case FailureCode::OperatorAbort: return tr("Run aborted by the operator");
    case FailureCode::Estop: return tr("Run stopped: emergency stop");
    case FailureCode::Interlock: return tr("Run stopped: the door was opened");
    case FailureCode::TableComms: return tr("Run stopped: the rate table stopped answering");
    case FailureCode::Database: return tr("Run stopped: the results could not be stored");
    default: return tr("Run stopped by a station fault");
    }
}

QString OperatorText::faultHeadline(const std::vector<FailureCode> &codes)
{
    switch (leadingCode(codes).value_or(FailureCode::Internal)) {
    case FailureCode::Estop: return tr("EMERGENCY STOP");
    case FailureCode::Interlock: return tr("DOOR OPEN");
    case FailureCode::OperatorAbort: return tr("RUN ABORTED");
    case FailureCode::UnitFailed: return tr("EVERY UNIT FAILED");
    default: return tr("STATION FAULT");
    }
}

QString OperatorText::failureCodeText(FailureCode code)
{
    switch (code) {
    case FailureCode::Config: return tr("The run's setup does not fit this station: call the engineer.");
    case FailureCode::TableComms: return tr("The rate table does not answer: call the engineer.");
    case FailureCode::TableFault: return tr("The rate table reported a drive fault: call the engineer.");
    case FailureCode::Estop: return tr("The emergency stop was pressed. Release it when it is safe.");
    case FailureCode::Interlock: return tr("The door was opened. Close it before the next run.");
    case FailureCode::Watchdog: return tr("The table's watchdog stopped it: call the engineer.");
    case FailureCode::SettleTimeout: return tr("The table did not settle: call the engineer.");
    case FailureCode::UnitPort: return tr("A unit's cable or port failed: check the cables.");
    case FailureCode::OperatorAbort: return tr("Aborted by the operator.");
    case FailureCode::UnitFailed: return tr("Every unit on the fixture failed during the run.");
    case FailureCode::Database: return tr("The results could not be stored: call the engineer.");
    case FailureCode::Internal: return tr("An internal error stopped the run: call the engineer.");
    case FailureCode::SoakTimeout: return tr("The units did not settle at the chamber's temperature in time: call the engineer.");
    case FailureCode::ChamberAlarm: return tr("The temperature chamber raised an alarm or its door was opened: call the engineer.");
    case FailureCode::ChamberComms: return tr("The temperature chamber does not answer: call the engineer.");
    }
    return tr("The run stopped: call the engineer.");
}

QString OperatorText::checkText(const LimitCheck &c)
{
    const QString id = QString::fromStdString(c.id);
    const int d = decimalsFor(c.limit);
    if (id == QLatin1String("dropped_fraction"))
        return tr("Too many frames lost: %1 % (at most %2 %). Check the unit's cable.").arg(number(100 * c.value, 2), number(100 * c.limit, 2));
    if (id == QLatin1String("saturated_samples"))
        return c.value == 1 ? tr("The gyro saturated (1 sample beyond its range).")
                            : tr("The gyro saturated (%n samples beyond its range).", nullptr, int(std::min<double>(c.value, 1e9)));
    if (id.startsWith(QLatin1String("misalignment_")) && id.endsWith(QLatin1String("_deg")) && id.size() == int(sizeof("misalignment_xy_deg")) - 1)
        return tr("Misalignment φ%1 %2° is beyond ±%3°.").arg(id.mid(13, 2), number(c.value, std::max(d, 3)), number(c.limit, d));
    if (id.startsWith(QLatin1String("scale_error_")) && id.endsWith(QLatin1String("_ppm")))
        return tr("Scale error of gyro %1: %2 ppm is beyond ±%3 ppm.").arg(id.mid(12, 1), number(c.value, 0), number(c.limit, 0));
    if (id == QLatin1String("misalignment_uncertainty_deg"))
        return tr("The measurement is too uncertain (±%1°, at most %2°): keep the station still and test again.").arg(number(c.value, 4), number(c.limit, 4));
    if (id == QLatin1String("residual_misalignment_deg"))
        return tr("Verification: %1° left after correction, more than %2°.").arg(number(c.value, 4), number(c.limit, 4));
    if (id == QLatin1String("residual_scale_error_ppm"))
        return tr("Verification: scale error %1 ppm left after correction, beyond ±%2 ppm.").arg(number(c.value, 0), number(c.limit, 0));
    return tr("Check %1: %2 %3 is beyond %4 %3.").arg(id, number(c.value, 4), QString::fromStdString(c.unit), number(c.limit, 4));
}

QStringList OperatorText::unitReasons(const UnitAnalysis *a, const UnitRunData *data, const RunReport &r, bool opened)
{
    QStringList out;
    if (!a) {
        if (!opened)
            out << tr("Not tested: the station could not start.");
        else if (data && !data->failure.empty())
            out << problemOrSentence(data->problem, data->failure);
        else if (const auto code = leadingCode(r.failure_codes); code && *code != FailureCode::UnitFailed)
            out << tr("Not judged: the run ended first. %1").arg(failureCodeText(*code));
        else
            out << tr("Not judged: the run ended before the results.");
        return out;
    }
    if (a->pass)
        return {tr("All limits met")};
    if (data && !data->failure.empty())
        out << problemOrSentence(data->problem, data->failure);
    if (data && !data->averaging_failure.empty())
        out << problemOrSentence(data->averaging_problem, data->averaging_failure);
    if (!data)  // no codes to word: the engine's sentences
        for (const std::string &p : a->run_problems)
            out << tr("Failed during the run: %1").arg(QString::fromStdString(p));
    for (const LimitCheck &c : a->checks)
        if (!c.passed)
            out << checkText(c);
    if (a->fit_condition > 0)
        out << tr("The unit did not turn as the steps expect (M ill-conditioned, condition %1): check that the fixture was remounted "
                  "at every prompt, then test again.")
                   .arg(std::isfinite(a->fit_condition) ? QLocale().toString(a->fit_condition, 'f', 0) : tr("infinite"));
    else if (!a->fit_problem.empty())
        out << tr("No alignment matrix could be computed: call the engineer.");
    if (!a->incomplete.empty())
        out << (a->incomplete_missing > 0
                    ? tr("Not every step was measured (%n of %1 missing): test again.", nullptr, a->incomplete_missing).arg(a->incomplete_planned)
                    : tr("Not every step was measured (no measurement at rest): test again."));
    if (out.isEmpty())  // a verdict whose reason this view has no words for yet: the engine's own
        for (const std::string &s : a->reasons)
            out << QString::fromStdString(s);
    return out;
}

QString OperatorText::unitProblemText(const UnitProblem &p)
{
    using K = UnitProblem::Kind;
    static const char *gyro = "xyz";
    switch (p.kind) {
    case K::Vanished: return tr("The unit's port vanished during the run: check its cable and plug.");
    case K::PortClosed: return tr("The unit's port closed during the run: check its cable and plug.");
    case K::SamplesLost:
        return p.value == 1 ? tr("The station lost 1 sample of this unit (it read too slowly): test again.")
                            : tr("The station lost %n samples of this unit (it read too slowly): test again.", nullptr, int(std::min<double>(p.value, 1e9)));
    case K::Silent: return tr("The unit sent no data for %1 s: check its cable.").arg(number(p.value, 1));
    case K::NoSamplesAfterWindow: return tr("The unit sent no data after step %1: check its cable.").arg(p.window + 1);
    case K::StaticTooShort:
        return tr("Too little data at rest (%n samples): check the unit's cable, then test again.", nullptr, int(p.value));
    case K::NoiseAboveLimit:
        return tr("Gyro %1 is too noisy: %2 °/s at %3 s, the limit is %4 °/s at %5 °/s. Put the unit in the reject bin.")
            .arg(QLatin1Char(gyro[std::clamp(p.gyro, 0, 2)]))
            .arg(QLocale().toString(p.value, 'g', 3), number(p.tau_s, 2), QLocale().toString(p.limit, 'g', 3), QLocale().toString(p.rate_dps, 'g', 4));
    case K::None: break;
    }
    return {};
}

QString OperatorText::problemOrSentence(const UnitProblem &p, const std::string &sentence)
{
    const QString worded = unitProblemText(p);
    return worded.isEmpty() ? tr("Failed during the run: %1").arg(QString::fromStdString(sentence)) : worded;
}

QString OperatorText::rejectInstruction(const QStringList &serials, const QList<int> &slot_list)
{
    if (serials.size() == 1)
        return tr("Put %1 in the reject bin").arg(serials.front());
    QStringList numbers;
    for (int k : slot_list)
        numbers << QString::number(k + 1);
    return tr("Put the %n FAIL units in the reject bin (slots %1)", nullptr, int(serials.size())).arg(numbers.join(QStringLiteral(", ")));
}

QString OperatorText::loadInstruction(int filled, int n)
{
    if (filled == 0)
        return n == 1 ? tr("Scan the serial, then START") : tr("Scan %n serials, then START", nullptr, n);
    if (filled < n)
        return filled == 1 ? tr("Scan the next serial (slot %1), or START to test 1 unit").arg(filled + 1)
                           : tr("Scan the next serial (slot %1), or START to test %n units", nullptr, filled).arg(filled + 1);
    return filled == 1 ? tr("Press START (or Enter) to test the unit") : tr("Press START (or Enter) to test %n units", nullptr, filled);
}

QString OperatorText::handsOffText(RunState s, double left_s, bool two_axis)
{
    QString text;
    switch (s) {
    case RunState::Connect:
    case RunState::Preflight: text = tr("Hands off – starting: checking the table and the units"); break;
    case RunState::StaticCapture:
    case RunState::SizeAveraging: text = tr("Hands off – measuring at rest"); break;
    case RunState::Orient: text = two_axis ? tr("Hands off – table positioning the fixture") : tr("Hands off – table coming to rest"); break;
    case RunState::ComputeM:
    case RunState::Verify:
    case RunState::Judge:
    case RunState::Store: text = tr("Computing the results – hands off"); break;
    case RunState::SafeStop: return tr("Hands off – stopping the table");
    case RunState::Soak: text = tr("Hands off – the chamber is bringing the units to temperature"); break;
    default: text = tr("Hands off – table turning"); break;
    }
    if (left_s >= 0)
        text += tr(" – %L1 s").arg(std::lround(left_s));
    return text;
}

QString OperatorText::resultInstruction(const QStringList &rejects, const QList<int> &reject_slots, const QStringList &retests, int passed)
{
    QStringList todo;
    if (!rejects.isEmpty())
        todo << rejectInstruction(rejects, reject_slots);
    if (retests.size() == 1)
        todo << tr("Test %1 again").arg(retests.front());
    else if (!retests.isEmpty())
        todo << tr("Test the %n units again", nullptr, int(retests.size()));
    if (!todo.isEmpty())
        return todo.join(QStringLiteral(" · "));
    return passed == 1 ? tr("Passed – unload the fixture") : tr("All %n passed – unload the fixture", nullptr, passed);
}

QString OperatorText::stopText(const std::vector<FailureCode> &codes, bool table_stopped)
{
    QStringList what;
    for (FailureCode c : codes)
        if (!what.contains(failureCodeText(c)))
            what << failureCodeText(c);
    return what.join(QLatin1Char(' ')) + (table_stopped ? tr("  The table is stopped.") : QString());
}

QString OperatorText::promptText(const EngineEvent &prompt)
{
    const QString axis = QString::fromStdString(prompt.fixture_axis_up).toUpper();
    if (axis.isEmpty())
        return QString::fromStdString(prompt.text);  // a prompt this view has no words for: the engine's
    return tr("Mount the fixture with %1 along the table axis (pointing up), then press Continue").arg(axis);
}

QString OperatorText::orientationPicture(const std::string &axis)
{
    if (axis.size() != 2 || (axis[0] != '+' && axis[0] != '-') || axis[1] < 'x' || axis[1] > 'z')
        return {};
    return QStringLiteral(":/imualign/orientation/%1-%2.png").arg(axis[0] == '+' ? QLatin1String("plus") : QLatin1String("minus")).arg(QLatin1Char(axis[1]));
}

QString OperatorText::directionText(const Eigen::Vector3d &v)
{
    static const char *kAxes[3] = {"X", "Y", "Z"};
    for (int i = 0; i < 3; ++i)
        if (std::abs(std::abs(v[i]) - 1) < 1e-6)
            return (v[i] > 0 ? QStringLiteral("+") : QString(QChar(0x2212))) + QLatin1String(kAxes[i]);
    const auto c = [](double x) { return number(std::abs(x) < 5e-4 ? 0.0 : x, 3); };
    // "[0.707, 0.707, 0.000]"; with a decimal comma "[0,707; 0,707; 0,000]".
    const QString sep = QLocale().decimalPoint() == QLatin1String(",") ? QStringLiteral("; ") : QStringLiteral(", ");
    return QStringLiteral("[%1%4%2%4%3]").arg(c(v.x()), c(v.y()), c(v.z()), sep);
}

QString OperatorText::poseText(const PoseView &view)
{
    const QString about = directionText(view.pose.axis_fixture);
    if (view.pose.turning == 0)
        return tr("The outer axis turns the fixture about %1, the inner axis held at %2°").arg(about, number(view.pose.hold_deg[1], 1));
    return tr("The inner axis turns the fixture about %1, the outer axis held at %2°").arg(about, number(view.pose.hold_deg[0], 1));
}

drawing::PoseLabels OperatorText::poseLabels(const PoseView &view)
{
    drawing::PoseLabels l;
    l.caption = tr("about %1").arg(directionText(view.pose.axis_fixture));
    l.outer = view.pose.turning == 0 ? tr("outer axis") : tr("outer axis %1°").arg(number(view.pose.hold_deg[0], 1));
    l.inner = view.pose.turning == 1 ? tr("inner axis") : tr("inner axis %1°").arg(number(view.pose.hold_deg[1], 1));
    return l;
}

QString OperatorText::soakText(const EngineEvent &e)
{
    double lo = 0, hi = 0;
    int n = 0;
    for (double c : e.unit_c) {
        if (!std::isfinite(c))
            continue;
        lo = n ? std::min(lo, c) : c;
        hi = n ? std::max(hi, c) : c;
        ++n;
    }
    const QString units = n == 0 ? tr("no unit reading yet")
                                 : tr("units %1 to %2 °C").arg(number(lo, 1), number(hi, 1));
    return tr("Soak %1 of %2 at %3 °C: chamber %4 °C, %5; stable %6 of %7 s; %8 to the timeout")
        .arg(e.thermal_step + 1)
        .arg(e.thermal_steps)
        .arg(number(e.set_point_c, 1), number(e.chamber_c, 1), units, number(e.stable_s, 0), number(e.stable_for_s, 0),
             minutesSeconds(e.time_left_s));
}

QString OperatorText::stateText(RunState s, bool two_axis)
{
    if (s == RunState::Orient && two_axis)
        return tr("Positioning the table");
    switch (s) {
    case RunState::Idle: return tr("Ready");
    case RunState::Connect: return tr("Connecting");
    case RunState::Preflight: return tr("Checking the table and units");
    case RunState::StaticCapture:
    case RunState::SizeAveraging: return tr("Measuring at rest");
    case RunState::Orient: return tr("Table to rest, mount prompt");
    case RunState::Accelerate:
    case RunState::Settle:
    case RunState::Average: return tr("Table turning");
    case RunState::ComputeM:
    case RunState::Verify:
    case RunState::Judge: return tr("Computing the results");
    case RunState::Store: return tr("Storing the results");
    case RunState::SafeStop: return tr("Stopping the table");
    case RunState::Done: return tr("Done");
    case RunState::Aborted: return tr("Stopped");
    case RunState::Faulted: return tr("Stopped by a fault");
    case RunState::Soak: return tr("Chamber soaking");
    }
    return {};
}

}  // namespace imualign::ui
