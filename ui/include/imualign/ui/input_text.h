#pragma once
// The station's and the inputs' refusals worded for the person at the
// station: the station library hands them over as codes with parameters
// (station::SerialIssue, station::InputError, station::StationError); the
// wording is here, translatable (tr context "InputText"), with 1-based slot
// numbers, no regular expression and no CLI option name. The engineer's own
// message (what the CLI prints) is kept as a detail where it helps the
// engineer who is called, never instead of the instruction.

#include "imualign/station/station_session.h"

#include <QString>

#include <exception>

namespace imualign::ui {

// A serial field's refusal ("" for Kind::None); `slot_number` not needed: a
// duplicate names the earlier slot (1-based).
QString serialRefusal(const station::SerialIssue &issue);

// Why a run cannot start, for the operator.
QString inputRefusal(const station::InputError &e);
// What could not be opened, for the operator.
QString stationFault(const station::StationError &e);

// Any exception that reaches the GUI from the station: the two above for the
// station's errors, the exception's own text otherwise.
QString refusalText(const std::exception &e);

}  // namespace imualign::ui
