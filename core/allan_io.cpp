#include "imualign/core/allan_io.h"

#include "imualign/core/errors.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <memory>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace imualign {

namespace {

constexpr std::size_t kChunk = std::size_t{1} << 20;

struct FileCloser {
    void operator()(std::FILE *f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

bool isSep(char c) { return c == ',' || c == ';' || c == ' ' || c == '\t' || c == '\r'; }

// std::from_chars over the whole field; also accepts a leading '+' ("+2.7E-007"),
// which from_chars does not.
bool parseField(const char *b, const char *e, double &v)
{
    if (e - b > 1 && *b == '+' && b[1] != '-' && b[1] != '+')
        ++b;
    const auto r = std::from_chars(b, e, v);
    return r.ec == std::errc() && r.ptr == e;
}

// First touch of fresh pages is expensive on the project's machines; ask for
// transparent huge pages on the 2 MiB-aligned interior of a big column buffer
// before it is filled (a hint only: failure is harmless).
void adviseHugePages(const double *data, std::size_t count)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
    const auto begin = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t a = (begin + kHuge - 1) & ~(kHuge - 1);
    const std::uintptr_t e = (begin + count * sizeof(double)) & ~(kHuge - 1);
    if (e > a)
        madvise(reinterpret_cast<void *>(a), e - a, MADV_HUGEPAGE);
#else
    (void)data;
    (void)count;
#endif
}

std::size_t countNewlines(std::FILE *f, std::vector<char> &buf)
{
    std::size_t lines = 0;
    std::size_t got;
    while ((got = std::fread(buf.data(), 1, buf.size(), f)) > 0)
        lines += static_cast<std::size_t>(std::count(buf.data(), buf.data() + got, '\n'));
    return lines + 1;
}

class LineParser {
public:
    LineParser(const std::string &path, const std::vector<int> &columns, SampleColumns &out)
        : path_(path), columns_(columns), out_(out)
    {
        max_col_ = *std::max_element(columns.begin(), columns.end());
        fields_.resize(static_cast<std::size_t>(max_col_));
    }

    void line(const char *b, const char *e, std::int64_t line_no)
    {
        while (b < e && (*b == ' ' || *b == '\t' || *b == '\r'))
            ++b;
        while (e > b && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\r'))
            --e;
        if (b == e || *b == '#')
            return;
        // Split into at most max_col_ fields; commas/semicolons separate, runs of blanks too.
        int nf = 0;
        const char *p = b;
        while (p < e && nf < max_col_) {
            const char *s = p;
            while (p < e && !isSep(*p))
                ++p;
            fields_[static_cast<std::size_t>(nf++)] = {s, p};
            // Skip one separator (plus surrounding blanks).
            while (p < e && (*p == ' ' || *p == '\t' || *p == '\r'))
                ++p;
            if (p < e && (*p == ',' || *p == ';')) {
                ++p;
                while (p < e && (*p == ' ' || *p == '\t'))
                    ++p;
            }
        }
        if (first_row_ && !anyNumeric(nf)) {
            first_row_ = false;
            out_.had_header = true;
            return;
        }
        first_row_ = false;
        for (std::size_t k = 0; k < columns_.size(); ++k) {
            const int c = columns_[k];
            if (c > nf)
                throw PreconditionError(path_ + ":" + std::to_string(line_no) + ": column " + std::to_string(c) +
                                        " missing (the line has " + std::to_string(nf) + ")");
            const auto [fb, fe] = fields_[static_cast<std::size_t>(c - 1)];
            double v = 0;
            if (!parseField(fb, fe, v))
                throw PreconditionError(path_ + ":" + std::to_string(line_no) + ": '" + std::string(fb, fe) +
                                        "' in column " + std::to_string(c) + " is not a number");
            if (!std::isfinite(v))
                throw PreconditionError(path_ + ":" + std::to_string(line_no) + ": '" + std::string(fb, fe) +
                                        "' in column " + std::to_string(c) + " is not a finite number");
            out_.columns[k].push_back(v);
        }
        ++out_.rows;
    }

private:
    bool anyNumeric(int nf) const
    {
        for (int i = 0; i < nf; ++i) {
            double v;
            const auto [fb, fe] = fields_[static_cast<std::size_t>(i)];
            if (parseField(fb, fe, v))
                return true;
        }
        return false;
    }

    const std::string &path_;
    const std::vector<int> &columns_;
    SampleColumns &out_;
    int max_col_ = 1;
    bool first_row_ = true;
    std::vector<std::pair<const char *, const char *>> fields_;
};

}  // namespace

SampleColumns readSampleColumns(const std::string &path, const std::vector<int> &columns, std::size_t spare_capacity)
{
    if (columns.empty())
        throw PreconditionError("columns: need at least one");
    for (int c : columns)
        require(c >= 1, "column", c, "must be >= 1 (columns count from 1)");
    File f(std::fopen(path.c_str(), "rb"));
    if (!f)
        throw PreconditionError(path + ": cannot open the file");
    std::vector<char> buf(kChunk);
    const std::size_t lines = countNewlines(f.get(), buf);
    std::rewind(f.get());

    SampleColumns out;
    out.columns.resize(columns.size());
    for (auto &c : out.columns) {
        c.reserve(lines + spare_capacity);
        adviseHugePages(c.data(), c.capacity());
    }
    LineParser parser(path, columns, out);

    std::string carry;  // a line split across chunks
    std::int64_t line_no = 1;
    std::size_t got;
    while ((got = std::fread(buf.data(), 1, buf.size(), f.get())) > 0) {
        const char *p = buf.data();
        const char *end = p + got;
        while (p < end) {
            const char *nl = static_cast<const char *>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
            if (!nl) {
                carry.append(p, end);
                break;
            }
            if (!carry.empty()) {
                carry.append(p, nl);
                parser.line(carry.data(), carry.data() + carry.size(), line_no);
                carry.clear();
            } else {
                parser.line(p, nl, line_no);
            }
            ++line_no;
            p = nl + 1;
        }
    }
    if (std::ferror(f.get()))
        throw PreconditionError(path + ": read error");
    if (!carry.empty())
        parser.line(carry.data(), carry.data() + carry.size(), line_no);
    if (out.rows == 0)
        throw PreconditionError(path + ": no data rows (empty file, or only comments and a header)");
    return out;
}

}  // namespace imualign
