#pragma once
// Reading sample columns for the Allan engine: text/CSV, raw float64, NumPy
// .npy, each optionally gzip-compressed, from a file or stdin (docs/allan.md,
// "Input formats").

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace imualign {

struct SampleColumns {
    std::vector<std::vector<double>> columns;  // one vector per requested column, in request order
    std::int64_t rows = 0;                     // data rows read
    bool had_header = false;                   // a first non-numeric row was skipped as a header
};

enum class SampleFormat {
    Auto,     // .npy by its signature, otherwise text (gzip is always recognised by its signature)
    Text,     // text/CSV
    Float64,  // raw little-endian IEEE float64, `f64_columns` values per row
    Npy,      // NumPy .npy: <f8 or <f4, 1-D or 2-D (C or Fortran order)
};

// How a comma in text is read.
enum class DecimalMark {
    Detect,  // ',' separates fields; a comma that can only be a decimal comma is refused
    Comma,   // ',' is the decimal mark; fields are separated by ';', tabs or blanks
    Point,   // ',' separates fields, no check (integer columns that look like "0,25")
};

struct SampleReadOptions {
    std::vector<int> columns{1};  // 1-based; for .npy and f64 the column of a row
    SampleFormat format = SampleFormat::Auto;
    DecimalMark decimal = DecimalMark::Detect;
    int f64_columns = 1;           // raw float64: values per row (interleaved channels)
    std::size_t spare_capacity = 1;  // extra reserved slots per column (phaseFromRate's one)
    std::int64_t max_rows = std::int64_t{1} << 30;  // refuse more rows than this (a bounded read)
    std::size_t buffer_bytes = std::size_t{1} << 20;  // text: read buffer, also the longest line
    int threads = 1;  // text files of 16 MiB and more are parsed in parts on this many threads
};

// Reads the requested columns of `path` ("-" is stdin). Regular files, pipes
// and FIFOs (/dev/stdin, /dev/fd/N) are read in one pass; directories,
// sockets and devices other than stdin are refused.
// Text: fields separated by commas, semicolons, tabs or blanks; blank lines
// and lines starting with '#' skipped; a first row with no numeric field is a
// header; a UTF-8 byte-order mark is skipped; C-locale numbers. Lines end in
// LF or CRLF. Throws PreconditionError "<name>:<line>: ..." (text) or
// "<name>: ..." for bad input; messages never contain the input's bytes
// except a short printable ASCII field, quoted. <name> is the path ("stdin" for "-").
// Preconditions: columns non-empty, each >= 1 and given once; f64_columns >= 1.
SampleColumns readSamples(const std::string &path, const SampleReadOptions &options);

// The same reader over bytes in memory (the fuzz target and tests use it);
// `name` is used in messages.
SampleColumns readSampleBytes(std::string_view bytes, const SampleReadOptions &options,
                              const std::string &name);

// Text or CSV, auto-detected as readSamples does (kept for the planner and the noise page).
SampleColumns readSampleColumns(const std::string &path, const std::vector<int> &columns,
                                std::size_t spare_capacity = 1);

// `path` made safe to print: control and non-ASCII bytes as \xNN, "-" as "stdin".
std::string displayPath(const std::string &path);

}  // namespace imualign
