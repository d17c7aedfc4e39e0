#pragma once
// One strict, bounded reader for every input file of the station (station,
// profile, register map, run manifest, central config; the raw recordings'
// type and size check). A FIFO, a device (/dev/zero), a directory or a socket
// is refused at once, never read; a file over the cap is refused before it is
// read; JSON must be one object with no key given twice in any object, and a
// syntax error names its line and column. docs/records.md, "Input files".
//
// Messages name no path: the caller puts its own ("station 'x.json': ...").

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace imualign {

inline constexpr std::int64_t kMaxJsonFileBytes = 16LL << 20;       // 16 MiB: station, profile, map, manifest
inline constexpr std::int64_t kMaxRecordingBytes = 16LL << 30;      // 16 GiB: a raw recording

class InputFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The size of `path` when it is a regular file (symlinks followed) of at most
// `max_bytes`; throws InputFileError ("is a FIFO, not a regular file", "is
// 20000000 bytes, more than the 16777216 an input file may have") otherwise.
// A Qt resource path (":/...") is accepted as it is.
std::int64_t checkInputFile(const std::string &path, std::int64_t max_bytes);

// The whole file, checked as by checkInputFile (on the opened descriptor, so
// the check and the read see the same file). Throws InputFileError.
std::string readInputFile(const std::string &path, std::int64_t max_bytes = kMaxJsonFileBytes);

// Empty when `text` is one JSON object in which no object gives a key twice;
// else "line L, column C: why" (a syntax error, "the top level is an array,
// not an object", "key \"max_rate_dps\" given twice in one object (first on
// line 3)").
std::string strictJsonProblem(std::string_view text);

// readInputFile, then strictJsonProblem: the checked text, ready for the
// loader's own QJsonDocument::fromJson. Throws InputFileError.
std::string readStrictJsonFile(const std::string &path, std::int64_t max_bytes = kMaxJsonFileBytes);

}  // namespace imualign
