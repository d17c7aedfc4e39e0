#pragma once
// The numbering rule for people: slots and steps are counted from 1 in every
// text a person reads (GUI, CLI text output, certificates, reports, fault and
// prompt messages); 0-based indices stay in data only (the JSON `slot` and
// `seq` fields, the database columns, file keys like fixture.slots[0]).
// A message that names a data entry gives both: "slot 2 (fixture.slots[1])".

#include <string>

namespace imualign {

// The person's number of the fixture slot with 0-based index `slot`.
constexpr int slotNumber(int slot) { return slot + 1; }
// The person's number of the step (table window) with 0-based `seq`.
constexpr int stepNumber(int seq) { return seq + 1; }
// "slot 2" for index 1.
inline std::string slotText(int slot) { return "slot " + std::to_string(slotNumber(slot)); }

}  // namespace imualign
