// The sample reader's entry points: opening the input (file, FIFO, stdin),
// recognising gzip and .npy by their signatures, and the text read loop.
#include "allan_io_detail.h"

#include "imualign/core/errors.h"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <set>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace imualign {

namespace detail {

std::size_t MemorySource::read(char *dst, std::size_t n)
{
    n = std::min({n, chunk_, bytes_.size()});
    std::memcpy(dst, bytes_.data(), n);
    bytes_.remove_prefix(n);
    return n;
}

std::string_view ByteReader::peek(std::size_t n)
{
    while (head_.size() - pos_ < n) {
        const std::size_t have = head_.size();
        head_.resize(pos_ + n);
        const std::size_t got = src_.read(head_.data() + have, head_.size() - have);
        head_.resize(have + got);
        if (got == 0)
            break;
    }
    return std::string_view(head_).substr(pos_, n);
}

std::size_t ByteReader::read(char *dst, std::size_t n)
{
    std::size_t done = std::min(n, head_.size() - pos_);
    std::memcpy(dst, head_.data() + pos_, done);
    pos_ += done;
    while (done < n) {
        const std::size_t got = src_.read(dst + done, n - done);
        if (got == 0)
            break;
        done += got;
    }
    return done;
}

void ByteReader::skip(std::size_t n) { pos_ += std::min(n, head_.size() - pos_); }

// First touch of fresh pages is expensive on the project's machines; ask for
// transparent huge pages on the 2 MiB-aligned interior of a big column buffer
// before it is filled (a hint only: failure is harmless).
void reserveColumn(std::vector<double> &col, std::size_t capacity)
{
    col.reserve(capacity);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
    const auto begin = reinterpret_cast<std::uintptr_t>(col.data() + col.size());
    const std::uintptr_t a = (begin + kHuge - 1) & ~(kHuge - 1);
    const std::uintptr_t e = reinterpret_cast<std::uintptr_t>(col.data() + col.capacity()) & ~(kHuge - 1);
    if (e > a)
        madvise(reinterpret_cast<void *>(a), e - a, MADV_HUGEPAGE);
#endif
}

void checkTextStart(std::string_view head, const std::string &name)
{
    if (head.size() >= 2 && (head.substr(0, 2) == "\xFF\xFE" || head.substr(0, 2) == "\xFE\xFF"))
        throw PreconditionError(name + ": UTF-16 text; save it as UTF-8 or ASCII");
    const std::size_t nul = head.find('\0');
    if (nul != std::string_view::npos)
        throw PreconditionError(name + ": binary data (a NUL byte at offset " + std::to_string(nul) +
                                "), not text; raw float64 needs --format f64 (.npy and gzip are recognised)");
}

// Whole lines from `in` through the parser, in a buffer of opt.buffer_bytes.
// size: the input's bytes when known (the row estimate), else -1.
void parseStream(ByteReader &in, const std::string &name, const SampleReadOptions &opt, std::int64_t size,
                 SampleColumns &out, std::unique_ptr<TextParser> &parser, bool continuation)
{
    const std::size_t cap = std::max<std::size_t>(opt.buffer_bytes, 16);
    std::vector<char> buf(cap + kParsePad + 1);
    std::size_t have = 0;
    for (bool eof = false; !eof;) {
        const std::size_t got = in.read(buf.data() + have, cap - have);
        eof = have + got < cap;
        const bool first = !parser;
        have += got;
        if (eof && have > 0 && buf[have - 1] != '\n')
            buf[have++] = '\n';  // the last line without its line end
        if (first) {
            const std::size_t lines = countNewlines(buf.data(), buf.data() + have);
            std::int64_t expected = static_cast<std::int64_t>(lines);
            if (!eof && size > 0 && have > 0)
                expected = static_cast<std::int64_t>(static_cast<double>(size) / static_cast<double>(have) *
                                                     static_cast<double>(lines) * 1.02) + 1024;
            parser = std::make_unique<TextParser>(name, opt, out, std::min(expected, opt.max_rows + 1));
            if (continuation)
                parser->continuation();
        }
        const char *last = static_cast<const char *>(memrchr(buf.data(), '\n', have));
        if (!last) {
            if (have == cap)
                throw PreconditionError(name + ": a line longer than " + std::to_string(cap) +
                                        " bytes (binary data? raw float64 needs --format f64)");
            continue;
        }
        const std::size_t done = static_cast<std::size_t>(last + 1 - buf.data());
        parser->parse(buf.data(), buf.data() + done);
        std::memmove(buf.data(), buf.data() + done, have - done);
        have -= done;
    }
}

}  // namespace detail

namespace {

using namespace detail;

constexpr std::int64_t kParallelBytes = std::int64_t{16} << 20;  // smaller files: one thread is as fast

class FdSource : public Source {
public:
    FdSource(int fd, bool owned, std::string name) : fd_(fd), owned_(owned), name_(std::move(name)) {}
    ~FdSource() override
    {
        if (owned_)
            ::close(fd_);
    }
    FdSource(const FdSource &) = delete;
    FdSource &operator=(const FdSource &) = delete;
    std::size_t read(char *dst, std::size_t n) override
    {
        for (;;) {
            const ssize_t got = ::read(fd_, dst, n);
            if (got >= 0)
                return static_cast<std::size_t>(got);
            if (errno != EINTR)
                throw PreconditionError(name_ + ": read error (" + std::strerror(errno) + ")");
        }
    }

private:
    int fd_;
    bool owned_;
    std::string name_;
};

struct Opened {
    std::unique_ptr<Source> source;
    std::int64_t size = -1;  // bytes, for a regular file
    int fd = -1;
};

std::string kindOf(mode_t m)
{
    if (S_ISDIR(m))
        return "a directory";
    if (S_ISCHR(m) || S_ISBLK(m))
        return "a device";
    if (S_ISSOCK(m))
        return "a socket";
    return "not a regular file";
}

Opened openInput(const std::string &path, const std::string &name)
{
    Opened o;
    int fd = 0;
    const bool std_in = path == "-";
    if (!std_in) {
        // O_NONBLOCK: opening a FIFO must not wait for a writer; cleared below.
        fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
        if (fd < 0)
            throw PreconditionError(name + ": cannot open (" + std::strerror(errno) + ")");
    }
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !(S_ISREG(st.st_mode) || S_ISFIFO(st.st_mode) || (std_in && !S_ISDIR(st.st_mode)))) {
        const std::string what = kindOf(st.st_mode);
        if (!std_in)
            ::close(fd);
        throw PreconditionError(name + ": " + what + ", not a file or a pipe");
    }
    if (std_in && isatty(fd))
        throw PreconditionError("stdin is a terminal: pipe or redirect the data (imualign adev - < FILE)");
    if (!std_in)
        ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    if (S_ISREG(st.st_mode)) {
        o.size = static_cast<std::int64_t>(st.st_size);
        posix_fadvise(fd, 0, 0, POSIX_FADV_SEQUENTIAL);
    }
    o.source = std::make_unique<FdSource>(fd, !std_in, name);
    o.fd = fd;
    return o;
}



void readText(ByteReader &in, const std::string &name, const SampleReadOptions &opt, std::int64_t size,
              SampleColumns &out)
{
    checkTextStart(in.peek(4096), name);  // a fixed window: the verdict does not depend on the buffer size
    if (in.peek(3) == "\xEF\xBB\xBF")
        in.skip(3);  // UTF-8 byte-order mark
    std::unique_ptr<TextParser> parser;
    parseStream(in, name, opt, size, out, parser, false);
    if (!parser)
        parser = std::make_unique<TextParser>(name, opt, out, 0);
    parser->finish();
}

void checkOptions(const SampleReadOptions &opt)
{
    if (opt.columns.empty())
        throw PreconditionError("columns: need at least one");
    std::set<int> seen;
    for (int c : opt.columns) {
        require(c >= 1, "column", c, "must be >= 1 (columns count from 1)");
        if (!seen.insert(c).second)
            throw PreconditionError("column " + std::to_string(c) + " is given twice");
    }
    require(opt.f64_columns >= 1, "f64 columns", opt.f64_columns, "must be >= 1");
    require(opt.threads >= 1, "threads", opt.threads, "must be >= 1");
    require(opt.max_rows >= 1, "max rows", static_cast<double>(opt.max_rows), "must be >= 1");
}

SampleColumns readFrom(Source &raw, std::int64_t size, const SampleReadOptions &opt, const std::string &name)
{
    checkOptions(opt);
    ByteReader outer(raw);
    std::unique_ptr<Source> inflated;
    std::unique_ptr<ByteReader> inner;
    ByteReader *in = &outer;
    if (isGzip(outer.peek(3))) {
        inflated = gunzip(outer, name);
        inner = std::make_unique<ByteReader>(*inflated);
        in = inner.get();
        size = -1;
    }
    const std::string_view head = in->peek(8);
    if (head == std::string_view("IMUREC\0\1", 8))
        throw PreconditionError(name + ": a station recording (.imr): imualign adev reads it by its file name");
    SampleColumns out;
    const bool npy = head.substr(0, 6) == "\x93NUMPY";
    if (opt.format == SampleFormat::Npy || (opt.format == SampleFormat::Auto && npy))
        readNpy(*in, name, opt, out);
    else if (opt.format == SampleFormat::Float64)
        readFloat64(*in, name, opt, size, out);
    else if (npy)
        throw PreconditionError(name + ": a NumPy .npy file, not text (leave out --format text)");
    else
        readText(*in, name, opt, size, out);
    return out;
}

}  // namespace

std::string displayPath(const std::string &path)
{
    if (path == "-")
        return "stdin";
    std::string s;
    static const char hex[] = "0123456789abcdef";
    for (std::size_t i = 0; i < path.size(); ++i) {
        const auto c = static_cast<unsigned char>(path[i]);
        const bool c1 = c == 0xC2 && i + 1 < path.size() && static_cast<unsigned char>(path[i + 1]) < 0xA0 &&
                        static_cast<unsigned char>(path[i + 1]) >= 0x80;  // U+0080..U+009F
        if (c < 0x20 || c == 0x7f || c1) {
            const auto b = c1 ? static_cast<unsigned char>(path[++i]) : c;
            s += "\\x";
            s += hex[b >> 4];
            s += hex[b & 15];
        } else {
            s += static_cast<char>(c);
        }
    }
    return s;
}

SampleColumns readSamples(const std::string &path, const SampleReadOptions &options)
{
    const std::string name = displayPath(path);
    Opened o = openInput(path, name);
    // A big plain text file: in parts on several threads (from the file's
    // start, with pread: the descriptor's offset stays at 0 for the fallback).
    if (options.threads > 1 && o.size >= kParallelBytes &&
        (options.format == SampleFormat::Auto || options.format == SampleFormat::Text)) {
        checkOptions(options);
        char head[8] = {};
        const ssize_t got = ::pread(o.fd, head, sizeof head, 0);
        const std::string_view h(head, got > 0 ? static_cast<std::size_t>(got) : 0);
        SampleColumns out;
        if (!isGzip(h) && h.substr(0, 6) != "\x93NUMPY" && h != std::string_view("IMUREC\0\1", 8) &&
            readTextParallel(o.fd, o.size, name, options, out))
            return out;
    }
    return readFrom(*o.source, o.size, options, name);
}

SampleColumns readSampleBytes(std::string_view bytes, const SampleReadOptions &options, const std::string &name)
{
    MemorySource src(bytes, std::max<std::size_t>(options.buffer_bytes, 1));
    return readFrom(src, static_cast<std::int64_t>(bytes.size()), options, name);
}

SampleColumns readSampleColumns(const std::string &path, const std::vector<int> &columns, std::size_t spare_capacity)
{
    SampleReadOptions opt;
    opt.columns = columns;
    opt.spare_capacity = spare_capacity;
    return readSamples(path, opt);
}

}  // namespace imualign
