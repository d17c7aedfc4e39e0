#pragma once
// Which characters an identifier may hold: a serial, an operator, a station,
// fixture or part id. One rule for the whole station, checked where the text
// comes in (the CLI's options, the station's serial check, the store), so no
// export, record or message ever meets a control character in an id,
// whatever a station's serial pattern allows. docs/records.md states it.

#include <cstddef>
#include <string>
#include <string_view>

namespace imualign {

inline constexpr std::size_t kMaxIdChars = 256;  // characters (code points), not bytes

// Empty when `utf8` may be an id: valid UTF-8, 1..kMaxIdChars characters,
// not only spaces, and no control character (C0, DEL, C1), no line or
// paragraph separator (U+2028, U+2029) and no bidirectional embedding,
// override or isolate (U+202A..U+202E, U+2066..U+2069), which would make the
// text read differently from what is stored. Otherwise why, starting with
// `what` ("serial 'SN\x0a...' (slot 0): ..."), with the text quoted by
// quotedForMessage().
std::string idProblem(std::string_view utf8, std::string_view what);

// `utf8` for one line of a message: control and invisible characters as
// \xNN or \u{NNNN}, invalid bytes as \xNN, cut after `max_chars` characters
// with "... (N characters)" appended. Never more than ~5 * max_chars bytes.
std::string quotedForMessage(std::string_view utf8, std::size_t max_chars = 40);

}  // namespace imualign
