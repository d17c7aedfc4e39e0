#pragma once
// Internals of the sample reader (allan_io*.cpp and the fuzz target): byte
// sources, the text parser and the number parser. Not a public header.

#include "imualign/core/allan_io.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace imualign::detail {

// Readable bytes the text parser may look at past the end of its input.
inline constexpr std::size_t kParsePad = 64;

// A stream of bytes: read() returns 0 only at the end.
class Source {
public:
    virtual ~Source() = default;
    virtual std::size_t read(char *dst, std::size_t n) = 0;
};

// Bytes in memory, handed out at most `chunk` at a time (tests use small chunks).
class MemorySource : public Source {
public:
    MemorySource(std::string_view bytes, std::size_t chunk) : bytes_(bytes), chunk_(chunk) {}
    std::size_t read(char *dst, std::size_t n) override;

private:
    std::string_view bytes_;
    std::size_t chunk_;
};

// A source with look-ahead: peek() buffers the first bytes for format
// detection, read() hands them out before reading on.
class ByteReader {
public:
    explicit ByteReader(Source &src) : src_(src) {}
    std::string_view peek(std::size_t n);
    // Reads until n bytes or the end; returns the count.
    std::size_t read(char *dst, std::size_t n);
    void skip(std::size_t n);

private:
    Source &src_;
    std::string head_;
    std::size_t pos_ = 0;
};

// Inflates gzip (one or more members) read from `in`; throws PreconditionError
// "<name>: ..." for corrupt or truncated data.
std::unique_ptr<Source> gunzip(ByteReader &in, const std::string &name);

bool isGzip(std::string_view head);

// The first number at p (std::from_chars' general format, plus one leading
// '+'), `mark` being the decimal mark. Needs kParsePad readable bytes past
// the number's end. ok is false when no number starts at p.
struct NumberParse {
    const char *end;
    bool ok;
    bool integer;  // digits only: no decimal mark, no exponent
};
NumberParse parseNumber(const char *p, const char *e, char mark, double &out);

// Text rows into columns, fed whole lines (each ending in '\n') with
// kParsePad readable bytes after each chunk.
class TextParser {
public:
    TextParser(const std::string &name, const SampleReadOptions &options, SampleColumns &out,
               std::int64_t expected_rows);
    void parse(const char *b, const char *e);
    // End-of-input checks (the decimal-comma rule, no rows). A part of a file
    // read in parallel (strict = false) only reports whether the
    // decimal-comma rule is undecided; the caller then reads sequentially.
    bool finish(bool strict = true);
    // This parser continues a file at a line start: no header row here.
    void continuation() { started_ = true; }
    // Values go into dst[c][0 .. cap) (one pointer per requested column, the
    // row index counted from this parser's first row) instead of growing
    // out.columns; a row beyond cap fails the parse. For a part of a file
    // whose lines were counted first (allan_io_mapped.cpp).
    void intoSlices(std::vector<double *> dst, std::size_t cap);
    // Parses the blank and comment lines and the header row at the start of
    // the input (stopping before the first data row); returns where it stops.
    const char *skipPrefix(const char *b, const char *e);

private:
    const char *line(const char *p, const char *e);
    template <bool Slices>
    const char *singleColumn(const char *b, const char *e);
    const char *firstRow(const char *p, const char *nl);
    bool numericRow(const char *p, const char *nl) const;
    void store(std::size_t slot, double v);
    const char *field(const char *q, std::size_t f, const char *line_start);
    const char *lineEnd(const char *q, const char *e, const char *line_start);
    void checkComma(const char *line_start, const char *e);
    [[noreturn]] void fieldError(const char *b, const char *line_start, std::size_t f, const char *why);
    [[noreturn]] void lineError(const std::string &what) const;
    std::string where() const;

    const std::string &name_;
    const SampleReadOptions &options_;
    SampleColumns &out_;
    char mark_;
    std::size_t max_field_ = 1;
    std::vector<int> slot_;  // per field (0-based): the output column it feeds, or -1
    const char *end_ = nullptr;  // end of the chunk being parsed
    std::int64_t line_no_ = 0;
    bool started_ = false;
    // Decimal-comma detection (DecimalMark::Detect).
    bool check_commas_ = true;   // still looking
    bool comma_line_seen_ = false;
    bool suspect_ = false;       // this line: a comma between two digits after an integer field
    std::int64_t comma_line_ = 0;
    std::vector<double *> slices_;  // intoSlices
    std::size_t slice_cap_ = 0;
};

// Raw float64 / .npy values into columns.
void readFloat64(ByteReader &in, const std::string &name, const SampleReadOptions &options,
                 std::int64_t size_hint, SampleColumns &out);
void readNpy(ByteReader &in, const std::string &name, const SampleReadOptions &options, SampleColumns &out);

// Makes room for more values in a column, with transparent huge pages asked for.
void reserveColumn(std::vector<double> &col, std::size_t capacity);

// The number of '\n' in [b, e) (SSE2 where the target has it).
std::size_t countNewlines(const char *b, const char *e);

// Text input's first bytes: refuses UTF-16 and binary data (a NUL byte).
void checkTextStart(std::string_view head, const std::string &name);

// Whole lines from `in` through the parser, in a buffer of opt.buffer_bytes;
// makes the parser at the first buffer unless it is given (size: the input's
// bytes when known, for the row estimate, else -1).
void parseStream(ByteReader &in, const std::string &name, const SampleReadOptions &opt, std::int64_t size,
                 SampleColumns &out, std::unique_ptr<TextParser> &parser, bool continuation);

// A big regular text file (descriptor fd, `size` bytes) parsed in parts on
// opt.threads threads straight into the output columns (the lines of each
// part counted first, so each part fills its own slice). False, with `out`
// untouched, when a part failed or left the decimal-comma rule undecided:
// the caller then reads it sequentially, which gives the exact message and line.
bool readTextParallel(int fd, std::int64_t size, const std::string &name, const SampleReadOptions &opt,
                      SampleColumns &out);

// A field of input described without echoing unsafe bytes: 'abc' for short
// printable ASCII, otherwise "binary data", "non-ASCII text", "an empty field", ...
std::string describeBytes(const char *b, const char *e);

}  // namespace imualign::detail
