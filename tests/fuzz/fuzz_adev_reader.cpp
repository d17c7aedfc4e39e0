// libFuzzer target for the Allan sample reader (text, raw float64, .npy,
// gzip). Invariants checked on every input (a violation traps, which
// libFuzzer reports with the input):
// - no crash, no sanitizer report, no other exception than PreconditionError;
// - an error message is one line of printable ASCII (no input bytes echoed
//   beyond a short quoted printable field);
// - a result has `rows` values in every column, all finite;
// - the values do not depend on the read buffer's size (chunk boundaries);
// - the fast number parser gives std::from_chars' answer, bit for bit.
#include "../../core/allan_io_detail.h"
#include "imualign/core/errors.h"

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

using namespace imualign;

namespace {

void check(bool ok)
{
    if (!ok)
        __builtin_trap();
}

bool printableLine(const std::string &m)
{
    for (char c : m)
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f)
            return false;
    return !m.empty();
}

struct Outcome {
    std::optional<SampleColumns> result;
    std::string error;
};

Outcome read(std::string_view bytes, const SampleReadOptions &o)
{
    Outcome out;
    try {
        out.result = readSampleBytes(bytes, o, "fuzz");
    } catch (const PreconditionError &e) {
        out.error = e.what();
        check(printableLine(out.error));
    }
    if (out.result) {
        for (const auto &c : out.result->columns) {
            check(static_cast<std::int64_t>(c.size()) == out.result->rows);
            for (double v : c)
                check(std::isfinite(v));
        }
    }
    return out;
}

// parseNumber against std::from_chars (with the reader's one leading '+').
void checkNumber(const std::uint8_t *data, std::size_t size)
{
    std::vector<char> buf(data, data + std::min<std::size_t>(size, 64));
    const std::size_t n = buf.size();
    buf.resize(n + 1 + detail::kParsePad, '\n');
    const char *b = buf.data(), *e = buf.data() + n + 1;
    double fast = 0, ref = 0;
    const detail::NumberParse r = detail::parseNumber(b, e, '.', fast);
    const char *p = b;
    if (e - p > 1 && *p == '+' && p[1] != '-' && p[1] != '+')
        ++p;
    const auto fc = std::from_chars(p, e, ref);
    const bool ok = fc.ec == std::errc();
    check(r.ok == ok);
    if (ok) {
        check(r.end == fc.ptr);
        check(std::memcmp(&fast, &ref, sizeof fast) == 0 || (std::isnan(fast) && std::isnan(ref)));
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    checkNumber(data, size);
    if (size < 2)
        return 0;
    // The first two bytes choose the options, the rest is the input.
    SampleReadOptions o;
    const std::uint8_t a = data[0], b = data[1];
    o.format = static_cast<SampleFormat>(a & 3);
    o.decimal = static_cast<DecimalMark>((a >> 2) % 3);
    o.columns = (a & 0x20) ? std::vector<int>{2, 1} : std::vector<int>{1 + ((a >> 6) & 1)};
    o.f64_columns = 1 + b % 3;
    o.max_rows = 100000;
    o.buffer_bytes = 8192;  // holds any input (-max_len=4096): the one-buffer read
    const std::string_view bytes(reinterpret_cast<const char *>(data) + 2, size - 2);
    const Outcome whole = read(bytes, o);
    o.buffer_bytes = 16 + b % 97;
    const Outcome pieces = read(bytes, o);
    if (pieces.result) {  // a smaller buffer may only add "line too long"
        check(whole.result.has_value());
        check(whole.result->rows == pieces.result->rows && whole.result->had_header == pieces.result->had_header);
        for (std::size_t k = 0; k < whole.result->columns.size(); ++k)
            check(std::memcmp(whole.result->columns[k].data(), pieces.result->columns[k].data(),
                              whole.result->columns[k].size() * sizeof(double)) == 0);
    } else if (pieces.error.find("a line longer than") == std::string::npos) {
        check(!whole.result && whole.error == pieces.error);
    }
    return 0;
}
