#pragma once
// What the operator reads about a run, worded here (translatable, tr()) from
// the engine's codes and numbers: the run's FailureCodes, each unit's typed
// LimitChecks, a unit's UnitProblem (why it failed during the run, with its
// numbers), its fit's condition number, the run state. Nothing here parses an
// English sentence; numbers are in the GUI's locale (QLocale()). Where the
// engine gives no code (a prompt without a fixture axis, a run problem of a
// unit without its run data) its own sentence is shown.
// Slots are 1-based here, as everywhere a person reads them.

#include "imualign/core/run_engine.h"
#include "imualign/ui/orientation_drawing.h"

#include <QCoreApplication>
#include <QStringList>
#include <QTime>

#include <vector>

namespace imualign::ui {

class OperatorText {
    Q_DECLARE_TR_FUNCTIONS(OperatorText)
public:
    // The run's headline, one wording for header and state: "Run passed",
    // "Run failed", "Run aborted by the operator", "Run stopped: emergency stop".
    static QString runHeadline(const RunReport &report, bool opened);
    // The fault banner's headline for a run that stopped ("EMERGENCY STOP" ...).
    static QString faultHeadline(const std::vector<FailureCode> &codes);
    // The fault band's text for a run that stopped: what each code means, and whether the table is stopped.
    static QString stopText(const std::vector<FailureCode> &codes, bool table_stopped);
    // A mount prompt worded from its fixture axis ("Mount the fixture with +Y along ...").
    static QString promptText(const EngineEvent &prompt);
    // The mount picture (a resource path) for a fixture axis ("+x" ... "-z"); empty when there is none.
    static QString orientationPicture(const std::string &axis);
    // What a run-level code means and what to do.
    static QString failureCodeText(FailureCode code);
    // One failed check in plain words ("Misalignment φxy −3.69° is beyond ±2°").
    static QString checkText(const LimitCheck &check);
    // Why a unit failed during the run, from its code ("" for Kind::None).
    static QString unitProblemText(const UnitProblem &problem);
    // The same, or the engine's sentence when the problem has no code.
    static QString problemOrSentence(const UnitProblem &problem, const std::string &sentence);
    // Every reason a unit failed or was not judged, most important first:
    // unit is the engine's analysis (null when the run ended before it), data
    // the unit's run data (null when the station did not open).
    static QStringList unitReasons(const UnitAnalysis *unit, const UnitRunData *data, const RunReport &report, bool opened);
    // "Put IMU0023 in the reject bin"; for more than one unit, by their
    // 0-based slots (shown 1-based): "Put the 2 FAIL units in the reject bin (slots 1, 3)".
    static QString rejectInstruction(const QStringList &serials, const QList<int> &slot_list = {});
    // The band while loading: `filled` of `n` slots scanned ("Scan 4 serials, then START").
    static QString loadInstruction(int filled, int n);
    // The band during a run: the hands-off state, with the table time left when
    // known (>= 0); on a two-axis table Orient is a positioning move, no prompt.
    static QString handsOffText(RunState state, double left_s, bool two_axis = false);
    // A two-axis table's pose for the window (EngineEvent::pose), in words:
    // "The outer axis turns the fixture about +X, the inner axis held at 0°".
    static QString poseText(const PoseView &pose);
    // The pose picture's words: "about +X", "outer axis", "inner axis 315°".
    static drawing::PoseLabels poseLabels(const PoseView &pose);
    // A fixture direction: "+X" along an axis, else its vector "[0.707, 0.707, 0.000]".
    static QString directionText(const Eigen::Vector3d &direction);
    // The band after a run: the reject bin, the retests, or all passed.
    static QString resultInstruction(const QStringList &rejects, const QList<int> &reject_slots, const QStringList &retests, int passed);
    // A thermal run's soak (EngineEvent::Kind::Soak): set point, chamber, the units' range, stable time, timeout.
    static QString soakText(const EngineEvent &e);
    // The engine's state as the operator reads it ("Table turning", "Waiting for the operator").
    static QString stateText(RunState state, bool two_axis = false);
    // A time of day in the GUI's locale, with seconds, without the time zone (14:03:27; 2:03:27 PM).
    static QString clockTime(const QTime &time);
    // 0:27, 1:05 (minutes:seconds) of a duration in seconds.
    static QString minutesSeconds(double seconds);
};

}  // namespace imualign::ui
