// A big regular text file read in parallel into one set of columns: each
// part's lines are counted first (pread through a reused buffer), the output
// columns are sized once (their pages first touched in parallel, each part its
// own slice), and each part is parsed straight into its slice. Compared with
// parsing each part into columns of its own and appending them, this saves
// one first touch of the columns' pages (dear on the project's machines) and
// one copy of the values, for one more read of the text.
#include "allan_io_detail.h"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <thread>

#include "imualign/core/errors.h"

#include <cerrno>
#include <unistd.h>

namespace imualign::detail {

namespace {

// Runs fn(k) for k in [0, n) on up to `threads` threads.
template <class F>
void forParts(std::size_t n, int threads, F &&fn)
{
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t k; (k = next.fetch_add(1)) < n;)
            fn(k);
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads && static_cast<std::size_t>(t) < n; ++t)
        pool.emplace_back(work);
    work();
    for (auto &t : pool)
        t.join();
}

// Bytes [pos, end) of a file by pread (several readers share one descriptor).
class PreadSource : public Source {
public:
    PreadSource(int fd, std::int64_t pos, std::int64_t end) : fd_(fd), pos_(pos), end_(end) {}
    std::size_t read(char *dst, std::size_t n) override
    {
        n = static_cast<std::size_t>(std::min<std::int64_t>(static_cast<std::int64_t>(n), end_ - pos_));
        for (;;) {
            const ssize_t got = n ? ::pread(fd_, dst, n, pos_) : 0;
            if (got >= 0) {
                pos_ += got;
                return static_cast<std::size_t>(got);
            }
            if (errno != EINTR)
                throw PreconditionError(std::string("read error (") + std::strerror(errno) + ")");
        }
    }

private:
    int fd_;
    std::int64_t pos_, end_;
};

// One part of the file: bytes [pos, end), whole lines.
struct Part {
    std::int64_t pos = 0, end = 0;
    std::size_t lines = 0;   // '\n' in it (+1 for a last line without one): the most rows it can hold
    std::size_t offset = 0;  // its slice in the output columns
    SampleColumns rows;      // row count and header flag (values go to the slice)
    std::unique_ptr<TextParser> parser;
    bool ok = false;
};

// Parts at line starts near k/parts of [pos, size).
std::vector<Part> splitParts(int fd, std::int64_t pos, std::int64_t size, int parts)
{
    std::vector<Part> out;
    std::vector<char> buf(65536);
    for (int k = 1; k <= parts && pos < size; ++k) {
        std::int64_t cut = k == parts ? size : std::max(pos, size * k / parts);
        if (cut < size) {
            const ssize_t got = ::pread(fd, buf.data(), buf.size(), cut);
            const void *nl = got > 0 ? std::memchr(buf.data(), '\n', static_cast<std::size_t>(got)) : nullptr;
            cut = nl ? cut + (static_cast<const char *>(nl) - buf.data()) + 1 : size;
        }
        if (cut > pos) {
            out.emplace_back();
            out.back().pos = pos;
            out.back().end = cut;
        }
        pos = cut;
    }
    return out;
}

// The lines of [pos, end), read in 1 MiB pieces (a reused buffer: no new pages).
std::size_t countLines(int fd, std::int64_t pos, std::int64_t end, bool last)
{
    std::vector<char> buf(std::size_t{1} << 20);
    std::size_t n = 0;
    char tail = '\n';
    for (PreadSource src(fd, pos, end);;) {
        const std::size_t got = src.read(buf.data(), buf.size());
        if (got == 0)
            break;
        n += countNewlines(buf.data(), buf.data() + got);
        tail = buf[got - 1];
    }
    return n + (last && tail != '\n');  // the reader ends a last line without its line end
}

// Parses part 0's leading comments, blank lines and header (and a byte-order
// mark) before the lines are counted, so that a header leaves no gap to close.
void parsePrefix(int fd, Part &p, const std::string &name, const SampleReadOptions &opt)
{
    std::string head(static_cast<std::size_t>(std::min<std::int64_t>(p.end - p.pos, 1 << 20)) + kParsePad, '\0');
    const std::size_t got = PreadSource(fd, p.pos, p.end).read(head.data(), head.size() - kParsePad);
    checkTextStart(std::string_view(head.data(), std::min<std::size_t>(got, 4096)), name);
    std::size_t skip = std::string_view(head.data(), std::min<std::size_t>(got, 3)) == "\xEF\xBB\xBF" ? 3 : 0;
    p.parser = std::make_unique<TextParser>(name, opt, p.rows, 0);
    const char *b = head.data() + skip;
    const auto *last = static_cast<const char *>(memrchr(b, '\n', got - skip));
    if (last)
        skip = static_cast<std::size_t>(p.parser->skipPrefix(b, last + 1) - head.data());
    p.pos += static_cast<std::int64_t>(skip);
}

// Sizes the output columns for every part's lines and touches their pages
// in parallel (the kernel's zeroing of fresh pages is the dear part), then
// gives each part its parser and slice.
void prepareSlices(std::vector<Part> &parts, const std::string &name, const SampleReadOptions &opt, SampleColumns &out)
{
    std::size_t total = 0;
    for (auto &p : parts) {
        p.offset = total;
        total += p.lines;
    }
    out.columns.resize(opt.columns.size());
    for (auto &c : out.columns)
        reserveColumn(c, total + opt.spare_capacity);
    forParts(parts.size(), opt.threads, [&](std::size_t k) {
        for (auto &c : out.columns)
            std::memset(static_cast<void *>(c.data() + parts[k].offset), 0, parts[k].lines * sizeof(double));
    });
    for (auto &c : out.columns)
        c.resize(total);  // the pages are there: only the zeroing in user space is left
    for (std::size_t k = 0; k < parts.size(); ++k) {
        auto &p = parts[k];
        if (!p.parser) {
            p.parser = std::make_unique<TextParser>(name, opt, p.rows, 0);
            if (k > 0)
                p.parser->continuation();
        }
        std::vector<double *> dst;
        for (auto &c : out.columns)
            dst.push_back(c.data() + p.offset);
        p.parser->intoSlices(std::move(dst), p.lines);
    }
}

// Closes the gaps that lines without a row (comments, blank lines) left at
// the end of each part's slice; sets the row count.
void closeGaps(const std::vector<Part> &parts, SampleColumns &out)
{
    std::size_t rows = 0;
    for (const auto &p : parts) {
        const auto n = static_cast<std::size_t>(p.rows.rows);
        if (rows != p.offset)
            for (auto &c : out.columns)
                std::memmove(c.data() + rows, c.data() + p.offset, n * sizeof(double));
        rows += n;
    }
    for (auto &c : out.columns)
        c.resize(rows);
    out.rows = static_cast<std::int64_t>(rows);
    out.had_header = parts.front().rows.had_header;
}

}  // namespace

bool readTextParallel(int fd, std::int64_t size, const std::string &name, const SampleReadOptions &opt,
                      SampleColumns &out)
{
    try {
        auto parts = splitParts(fd, 0, size, 2 * opt.threads);
        if (parts.empty())
            return false;
        parsePrefix(fd, parts.front(), name, opt);
        forParts(parts.size(), opt.threads, [&](std::size_t k) {
            parts[k].lines = countLines(fd, parts[k].pos, parts[k].end, k + 1 == parts.size());
        });
        SampleColumns cols;
        prepareSlices(parts, name, opt, cols);
        forParts(parts.size(), opt.threads, [&](std::size_t k) {
            try {
                PreadSource src(fd, parts[k].pos, parts[k].end);
                ByteReader in(src);
                parseStream(in, name, opt, -1, parts[k].rows, parts[k].parser, true);
                parts[k].ok = parts[k].parser->finish(false);
            } catch (const std::exception &) {
                parts[k].ok = false;  // read again sequentially for the message
            }
        });
        std::int64_t rows = 0;
        for (const auto &p : parts) {
            if (!p.ok)
                return false;
            rows += p.rows.rows;
        }
        if (rows == 0 || rows > opt.max_rows)
            return false;
        closeGaps(parts, cols);
        out = std::move(cols);
        return true;
    } catch (const std::exception &) {
        return false;  // read again sequentially for the message
    }
}

}  // namespace imualign::detail
