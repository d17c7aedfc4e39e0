// The text/CSV sample parser: one pass over whole lines, numbers by a
// branch-light fast path (exact) with std::from_chars behind it, no
// allocation per line.
#include "allan_io_detail.h"

#include "imualign/core/errors.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace imualign::detail {

namespace {

constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
constexpr std::uint64_t kU10[] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};

bool isDigit(char c) { return static_cast<unsigned char>(c - '0') < 10; }
bool isBlank(char c) { return c == ' ' || c == '\t'; }

// Bit i set when p[i] is a decimal digit, i < 16.
unsigned digitMask(const char *p)
{
#if defined(__SSE2__)
    const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i *>(p));
    const __m128i ge = _mm_cmpgt_epi8(x, _mm_set1_epi8('0' - 1));
    const __m128i le = _mm_cmplt_epi8(x, _mm_set1_epi8('9' + 1));
    return static_cast<unsigned>(_mm_movemask_epi8(_mm_and_si128(ge, le)));
#else
    unsigned m = 0;
    for (unsigned i = 0; i < 16; ++i)
        m |= unsigned(isDigit(p[i])) << i;
    return m;
#endif
}

// Bit i set when p[i] is '\n', i < 64.
std::uint64_t newlineMask(const char *p)
{
#if defined(__SSE2__)
    const __m128i nl = _mm_set1_epi8('\n');
    std::uint64_t m = 0;
    for (int i = 0; i < 4; ++i) {
        const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i *>(p + 16 * i));
        m |= std::uint64_t(static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(x, nl)))) << (16 * i);
    }
    return m;
#else
    std::uint64_t m = 0;
    for (unsigned i = 0; i < 64; ++i)
        m |= std::uint64_t(p[i] == '\n') << i;
    return m;
#endif
}

}  // namespace

std::size_t countNewlines(const char *b, const char *e)
{
    std::size_t n = 0;
#if defined(__SSE2__)
    const __m128i nl = _mm_set1_epi8('\n');
    while (e - b >= 16) {
        // Up to 255 blocks of 16 bytes into byte counters (each compare is 0 or -1), then summed.
        const std::size_t blocks = std::min<std::size_t>(255, static_cast<std::size_t>(e - b) / 16);
        __m128i acc = _mm_setzero_si128();
        for (std::size_t i = 0; i < blocks; ++i, b += 16)
            acc = _mm_sub_epi8(acc, _mm_cmpeq_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i *>(b)), nl));
        const __m128i sums = _mm_sad_epu8(acc, _mm_setzero_si128());
        n += static_cast<std::size_t>(_mm_cvtsi128_si64(sums)) +
             static_cast<std::size_t>(_mm_cvtsi128_si64(_mm_unpackhi_epi64(sums, sums)));
    }
#endif
    for (; b < e; ++b)
        n += *b == '\n';
    return n;
}

namespace {

unsigned leadingDigits(const char *p) { return static_cast<unsigned>(__builtin_ctz(~digitMask(p))); }

// The value of the n (0..8) digits at p; reads 8 bytes (little-endian SWAR).
std::uint64_t digitsValue(const char *p, unsigned n)
{
    if (n == 0)
        return 0;
    std::uint64_t v;
    std::memcpy(&v, p, 8);
#if __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
    v = __builtin_bswap64(v);
#endif
    v = (v - 0x3030303030303030ULL) << (8 * (8 - n));  // borrows only leave through the discarded bytes
    v = v * 10 + (v >> 8);
    constexpr std::uint64_t mask = 0x000000FF000000FFULL, mul1 = 0x000F424000000064ULL, mul2 = 0x0000271000000001ULL;
    return (((v & mask) * mul1) + (((v >> 16) & mask) * mul2)) >> 32;
}

NumberParse fromChars(const char *p, const char *e, char mark, double &out)
{
    const char *b = p;
    if (e - p > 1 && *p == '+' && p[1] != '-' && p[1] != '+')
        ++p;
    char tmp[64];
    const char *q = p;
    if (mark != '.') {  // from_chars knows only '.': copy the field with the mark replaced
        std::size_t n = 0;
        while (q + n < e && n < sizeof tmp && !isBlank(q[n]) && q[n] != ';' && q[n] != '\n' && q[n] != '\r' &&
               q[n] != '.')
            ++n;  // a '.' ends the copy: with a decimal comma it is not part of a number
        std::memcpy(tmp, q, n);
        std::replace(tmp, tmp + n, mark, '.');
        q = tmp;
        e = tmp + n;
    }
    const auto r = std::from_chars(q, e, out);
    if (r.ec != std::errc())
        return {b, false, false};
    const bool integer = std::all_of(q, r.ptr, [](char c) { return isDigit(c) || c == '-'; });
    return {p + (r.ptr - q), true, integer};
}

// parseNumber's body, inlined into the per-line loops.
__attribute__((always_inline)) inline NumberParse parseFast(const char *p, const char *e, char mark, double &out)
{
    const char *b = p;
    const bool neg = *p == '-';
    p += neg || *p == '+';
    const unsigned n1 = leadingDigits(p);
    if (n1 <= 8) {
        std::uint64_t m = digitsValue(p, n1);
        const char *q = p + n1;
        if (*q == mark) {
            const char *f = q + 1;
            const unsigned n2 = leadingDigits(f);
            if (n2 <= 15 && n1 + n2 > 0 && n1 + n2 <= 19) {
                if (n2 > 8)
                    m = (m * kU10[8] + digitsValue(f, 8)) * kU10[n2 - 8] + digitsValue(f + 8, n2 - 8);
                else
                    m = m * kU10[n2] + digitsValue(f, n2);
                q = f + n2;
                // Exact: m and 10^n2 are exact doubles, one correctly rounded division.
                if (*q != 'e' && *q != 'E' && m <= (std::uint64_t{1} << 53)) {
                    const double d = static_cast<double>(m) / kPow10[n2];
                    out = neg ? -d : d;
                    return {q, true, false};
                }
            }
        } else if (n1 > 0 && *q != 'e' && *q != 'E') {
            const double d = static_cast<double>(m);
            out = neg ? -d : d;
            return {q, true, true};
        }
    }
    return fromChars(b, e, mark, out);
}

}  // namespace

NumberParse parseNumber(const char *p, const char *e, char mark, double &out) { return parseFast(p, e, mark, out); }

std::string describeBytes(const char *b, const char *e)
{
    if (b == e)
        return "an empty field";
    const auto n = static_cast<std::size_t>(e - b);
    bool control = false, high = false;
    for (const char *p = b; p < e; ++p) {
        const auto c = static_cast<unsigned char>(*p);
        control = control || c < 0x20 || c == 0x7f;
        high = high || c >= 0x80;
    }
    if (control)
        return "binary data (a " + std::to_string(n) + "-byte field with control bytes)";
    if (high)
        return "non-ASCII text (a " + std::to_string(n) + "-byte field)";
    if (n > 32)
        return "a " + std::to_string(n) + "-byte field";
    std::string quoted(1, '\'');
    quoted.append(b, e);
    quoted += '\'';
    return quoted;
}

TextParser::TextParser(const std::string &name, const SampleReadOptions &options, SampleColumns &out,
                       std::int64_t expected_rows)
    : name_(name), options_(options), out_(out), mark_(options.decimal == DecimalMark::Comma ? ',' : '.'),
      check_commas_(options.decimal == DecimalMark::Detect)
{
    max_field_ = static_cast<std::size_t>(*std::max_element(options.columns.begin(), options.columns.end()));
    slot_.assign(max_field_, -1);
    for (std::size_t k = 0; k < options.columns.size(); ++k)
        slot_[static_cast<std::size_t>(options.columns[k] - 1)] = static_cast<int>(k);
    out_.columns.resize(options.columns.size());
    for (auto &c : out_.columns)
        reserveColumn(c, static_cast<std::size_t>(std::max<std::int64_t>(expected_rows, 1024)) + options.spare_capacity);
}

void TextParser::intoSlices(std::vector<double *> dst, std::size_t cap)
{
    slices_ = std::move(dst);
    slice_cap_ = cap;
}

void TextParser::parse(const char *b, const char *e)
{
    end_ = e;
    while (b < e && !started_)
        b = line(b, e);
    if (max_field_ == 1)
        b = slices_.empty() ? singleColumn<false>(b, e) : singleColumn<true>(b, e);
    while (b < e)
        b = line(b, e);
}

const char *TextParser::skipPrefix(const char *b, const char *e)
{
    end_ = e;
    while (b < e) {
        const char *q = b;
        while (isBlank(*q))
            ++q;
        const bool empty = *q == '\n' || *q == '#' || (*q == '\r' && q[1] == '\n');
        if (!empty && (started_ || numericRow(b, static_cast<const char *>(
                                                     std::memchr(q, '\n', static_cast<std::size_t>(e - q))))))
            break;
        b = line(b, e);
    }
    return b;
}

// Row `out_.rows` (0-based, this parser's), column slot.
void TextParser::store(std::size_t slot, double v)
{
    if (!slices_.empty()) {
        if (static_cast<std::size_t>(out_.rows) >= slice_cap_)
            lineError("more rows than lines counted");
        slices_[slot][out_.rows] = v;
        return;
    }
    auto &col = out_.columns[slot];
    if (col.size() == col.capacity())
        reserveColumn(col, col.capacity() + col.capacity() / 2 + 4096);
    col.push_back(v);
}

// One number per line, the common case: the line ends are found 64 bytes at
// a time, so each line's number is parsed independently of the previous one
// (no chain of dependent loads from one line's end to the next line's start).
// Any line that is not exactly a number and its line end goes to line().
template <bool Slices>
const char *TextParser::singleColumn(const char *b, const char *e)
{
    auto &col = out_.columns[0];
    double *const slice = Slices ? slices_[0] : nullptr;
    const char *ls = b;
    // Counters in locals (not members) so they stay in registers.
    std::int64_t lines = line_no_, rows = out_.rows;
    bool integers = check_commas_;
    auto sync = [&] {
        line_no_ = lines;
        out_.rows = rows;
        check_commas_ = integers;
    };
    for (const char *base = b; base < e; base += 64) {
        std::uint64_t nl = newlineMask(base);
        if (e - base < 64)
            nl &= (std::uint64_t{1} << (e - base)) - 1;
        while (nl) {
            const char *end = base + __builtin_ctzll(nl);
            nl &= nl - 1;
            double v;
            const NumberParse r = parseFast(ls, e, mark_, v);
            if (r.end + (*r.end == '\r') != end || !r.ok || !std::isfinite(v)) {
                sync();
                line(ls, e);
                lines = line_no_;
                rows = out_.rows;
                integers = check_commas_;
            } else {
                ++lines;
                if (++rows > options_.max_rows) {
                    sync();
                    lineError("more than " + std::to_string(options_.max_rows) + " rows, the reader's limit");
                }
                if constexpr (Slices) {
                    if (static_cast<std::size_t>(rows) > slice_cap_) {
                        sync();
                        lineError("more rows than lines counted");
                    }
                    slice[rows - 1] = v;
                } else {
                    if (col.size() == col.capacity())
                        reserveColumn(col, col.capacity() + col.capacity() / 2 + 4096);
                    col.push_back(v);
                }
                integers = integers && r.integer;
            }
            ls = end + 1;
        }
    }
    sync();
    return ls;
}

const char *TextParser::line(const char *p, const char *e)
{
    ++line_no_;
    const char *q = p;
    while (isBlank(*q))
        ++q;
    if (*q == '\n')
        return q + 1;
    if (*q == '#' || (*q == '\r' && q[1] == '\n'))
        return static_cast<const char *>(std::memchr(q, '\n', static_cast<std::size_t>(e - q))) + 1;
    if (!started_)
        return firstRow(p, static_cast<const char *>(std::memchr(q, '\n', static_cast<std::size_t>(e - q))));
    suspect_ = false;
    for (std::size_t f = 0; f < max_field_; ++f)
        q = field(q, f, p);
    if (++out_.rows > options_.max_rows)
        lineError("more than " + std::to_string(options_.max_rows) + " rows, the reader's limit");
    return lineEnd(q, e, p);
}

// Parses (or skips) field f at q and the separator after it; returns the next field's start.
const char *TextParser::field(const char *q, std::size_t f, const char *line_start)
{
    const char *start = q;
    const int slot = slot_[f];
    if (slot >= 0) {
        double v;
        const NumberParse r = parseNumber(q, end_, mark_, v);
        q = r.end;
        const char c = *q;
        if (!r.ok || !(isBlank(c) || c == '\n' || c == '\r' || c == ';' || (c == ',' && mark_ != ',')))
            fieldError(start, line_start, f, "is not a number");
        if (!std::isfinite(v))
            fieldError(start, line_start, f, "is not a finite number");
        store(static_cast<std::size_t>(slot), v);
        check_commas_ = check_commas_ && r.integer;
    } else {
        while (!isBlank(*q) && *q != '\n' && *q != '\r' && *q != ';' && (*q != ',' || mark_ == ','))
            ++q;
    }
    suspect_ = suspect_ || (check_commas_ && *q == ',' && q > start && isDigit(q[-1]) && isDigit(q[1]));
    while (isBlank(*q))
        ++q;
    if (*q == ';' || (*q == ',' && mark_ != ',')) {
        ++q;
        while (isBlank(*q))
            ++q;
    }
    if (f + 1 < max_field_ && (*q == '\n' || (*q == '\r' && q[1] == '\n')))
        lineError("column " + std::to_string(f + 2) + " missing (the line has " + std::to_string(f + 1) + ")");
    return q;
}

const char *TextParser::lineEnd(const char *q, const char *e, const char *line_start)
{
    if (*q == '\n' || (*q == '\r' && q[1] == '\n')) {
        if (suspect_ && check_commas_)
            checkComma(line_start, q);
        return q + (*q == '\n' ? 1 : 2);
    }
    const auto *nl = static_cast<const char *>(std::memchr(q, '\n', static_cast<std::size_t>(e - q)));
    const auto *cr = static_cast<const char *>(std::memchr(q, '\r', static_cast<std::size_t>(nl - q)));
    if (cr && cr + 1 != nl)
        lineError("a carriage return inside the line (old Mac line ends? lines must end in LF or CRLF)");
    if (suspect_ && check_commas_)
        checkComma(line_start, nl);
    return nl + 1;
}

// The first non-comment line: a header when no field in it is a number.
const char *TextParser::firstRow(const char *p, const char *nl)
{
    started_ = true;
    if (!numericRow(p, nl)) {
        out_.had_header = true;
        // Names separated by commas ("gx,gy"): the commas are field separators.
        if (std::memchr(p, ',', static_cast<std::size_t>(nl - p)))
            check_commas_ = false;
        return nl + 1;
    }
    --line_no_;
    return line(p, end_);
}

// Whether some field of the line [p, nl) is a number.
bool TextParser::numericRow(const char *p, const char *nl) const
{
    bool numeric = false;
    for (const char *q = p; q < nl && !numeric;) {
        while (q < nl && (isBlank(*q) || *q == ';' || *q == '\r' || (*q == ',' && mark_ != ',')))
            ++q;
        if (q == nl)
            break;
        double v;
        const NumberParse r = parseNumber(q, nl, mark_, v);
        const char c = r.end < nl ? *r.end : '\n';
        numeric = r.ok && (isBlank(c) || c == '\n' || c == '\r' || c == ';' || (c == ',' && mark_ != ','));
        while (q < nl && !isBlank(*q) && *q != ';' && *q != '\r' && (*q != ',' || mark_ == ','))
            ++q;
    }
    return numeric;
}

// A line with a comma between digits after an integer field and (so far) no
// decimal point anywhere in the file: decide whether it is a decimal comma.
void TextParser::checkComma(const char *line_start, const char *e)
{
    const std::string_view s(line_start, static_cast<std::size_t>(e - line_start));
    if (s.find_first_of(".eE") != std::string_view::npos)
        return;
    bool other_separator = s.find_first_of(";\t") != std::string_view::npos;
    for (std::size_t i = 1; i + 1 < s.size() && !other_separator; ++i)
        other_separator = s[i] == ' ' && !isBlank(s[i - 1]) && s[i - 1] != ',' && !isBlank(s[i + 1]) && s[i + 1] != ',' &&
                          s[i + 1] != '\r';
    if (other_separator)
        lineError("a comma between digits while ';', tabs or blanks separate the fields: decimal commas? "
                  "(read them with --decimal-comma, or write numbers with a decimal point)");
    if (std::count(s.begin(), s.end(), ',') >= 2) {
        check_commas_ = false;  // integer columns separated by commas
        return;
    }
    if (!comma_line_seen_) {
        comma_line_seen_ = true;
        comma_line_ = line_no_;
    }
}

bool TextParser::finish(bool strict)
{
    if (!strict)
        return !(check_commas_ && comma_line_seen_);
    if (check_commas_ && comma_line_seen_) {
        line_no_ = comma_line_;
        lineError("one comma between digits on each line and no decimal point in the whole input: decimal commas? "
                  "(read \"0,25\" as 0.25 with --decimal-comma, or pass --decimal-point if the commas separate "
                  "two integer columns)");
    }
    if (out_.rows == 0)
        throw PreconditionError(name_ + ": no data rows (empty input, or only comments and a header)");
    return true;
}

std::string TextParser::where() const { return name_ + ":" + std::to_string(line_no_) + ": "; }

void TextParser::lineError(const std::string &what) const { throw PreconditionError(where() + what); }

void TextParser::fieldError(const char *b, const char *line_start, std::size_t f, const char *why)
{
    (void)line_start;
    const char *e = b;
    while (e < end_ && !isBlank(*e) && *e != '\n' && *e != '\r' && *e != ';' && (*e != ',' || mark_ == ','))
        ++e;
    const std::string what = describeBytes(b, e);
    const bool binary = what.rfind("binary", 0) == 0;
    lineError(what + " in column " + std::to_string(f + 1) + " " + why +
              (binary ? " (binary input? raw float64 needs --format f64)" : ""));
}

}  // namespace imualign::detail
