// Binary sample inputs: raw float64, NumPy .npy, and gzip around any input.
#include "allan_io_detail.h"

#include "imualign/core/errors.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace imualign::detail {

namespace {

constexpr std::size_t kBlock = std::size_t{1} << 20;

// Values laid out as rows x fields of `item`-byte little-endian floats.
struct Layout {
    std::size_t item = 8;       // 8: float64, 4: float32
    std::size_t fields = 1;     // values per row
    std::int64_t rows = -1;     // -1: until the end of the input (raw float64)
    bool column_major = false;  // .npy fortran_order
};

double valueAt(const char *p, std::size_t item)
{
    if (item == 4) {
        float f;
        std::memcpy(&f, p, 4);
        return static_cast<double>(f);
    }
    double d;
    std::memcpy(&d, p, 8);
    return d;
}

class ValueSink {
public:
    ValueSink(const std::string &name, const SampleReadOptions &opt, const Layout &layout, SampleColumns &out)
        : name_(name), opt_(opt), layout_(layout), out_(out)
    {
        slot_.assign(layout.fields, -1);
        for (std::size_t k = 0; k < opt.columns.size(); ++k) {
            const auto c = static_cast<std::size_t>(opt.columns[k]);
            if (c > layout.fields)
                throw PreconditionError(name + ": column " + std::to_string(c) + " missing (the data has " +
                                        std::to_string(layout.fields) + " per row)");
            slot_[c - 1] = static_cast<int>(k);
        }
        out.columns.resize(opt.columns.size());
    }
    void reserve(std::int64_t rows)
    {
        for (auto &c : out_.columns)
            reserveColumn(c, static_cast<std::size_t>(std::clamp<std::int64_t>(rows, 0, opt_.max_rows)) + opt_.spare_capacity);
    }
    // n values of field `field`, starting at row `row0`.
    void put(std::size_t field, std::int64_t row0, const char *p, std::size_t n)
    {
        const int slot = slot_[field];
        if (slot < 0)
            return;
        auto &col = out_.columns[static_cast<std::size_t>(slot)];
        for (std::size_t i = 0; i < n; ++i) {
            const double v = valueAt(p + i * layout_.item, layout_.item);
            if (!std::isfinite(v))
                throw PreconditionError(name_ + ": the value at row " + std::to_string(row0 + static_cast<std::int64_t>(i) + 1) +
                                        ", column " + std::to_string(field + 1) + " is NaN or infinite");
            if (col.size() == col.capacity())
                reserveColumn(col, col.capacity() + col.capacity() / 2 + 4096);
            col.push_back(v);
        }
    }
    void rows(std::int64_t n)
    {
        out_.rows += n;
        if (out_.rows > opt_.max_rows)
            throw PreconditionError(name_ + ": more than " + std::to_string(opt_.max_rows) + " rows, the reader's limit");
    }

private:
    const std::string &name_;
    const SampleReadOptions &opt_;
    const Layout &layout_;
    SampleColumns &out_;
    std::vector<int> slot_;
};

void readRowMajor(ByteReader &in, const std::string &name, const Layout &l, ValueSink &sink)
{
    const std::size_t row_bytes = l.item * l.fields;
    const std::size_t block_rows = std::max<std::size_t>(1, kBlock / row_bytes);
    std::vector<char> buf(block_rows * row_bytes);
    std::int64_t row = 0;
    for (;;) {
        std::size_t want = block_rows;
        if (l.rows >= 0)
            want = static_cast<std::size_t>(std::min<std::int64_t>(static_cast<std::int64_t>(want), l.rows - row));
        if (want == 0)
            break;
        const std::size_t got = in.read(buf.data(), want * row_bytes);
        const std::size_t full = got / row_bytes;
        for (std::size_t r = 0; r < full; ++r)
            for (std::size_t f = 0; f < l.fields; ++f)
                sink.put(f, row + static_cast<std::int64_t>(r), buf.data() + r * row_bytes + f * l.item, 1);
        sink.rows(static_cast<std::int64_t>(full));
        row += static_cast<std::int64_t>(full);
        if (got % row_bytes != 0 || (l.rows >= 0 && got < want * row_bytes)) {
            if (l.rows >= 0)
                throw PreconditionError(name + ": truncated: " + std::to_string(l.rows) + " rows declared, " +
                                        std::to_string(row) + " complete");
            throw PreconditionError(name + ": " + std::to_string(got % row_bytes) + " bytes after the last complete row of " +
                                    std::to_string(l.fields) + " float64 values (truncated or not float64?)");
        }
        if (got < want * row_bytes)
            break;
    }
}

void readColumnMajor(ByteReader &in, const std::string &name, const Layout &l, ValueSink &sink)
{
    std::vector<char> buf(kBlock);
    const std::size_t block = kBlock / l.item;
    for (std::size_t f = 0; f < l.fields; ++f) {
        for (std::int64_t row = 0; row < l.rows;) {
            const auto n = static_cast<std::size_t>(std::min<std::int64_t>(static_cast<std::int64_t>(block), l.rows - row));
            if (in.read(buf.data(), n * l.item) != n * l.item)
                throw PreconditionError(name + ": truncated: the data ends in column " + std::to_string(f + 1));
            sink.put(f, row, buf.data(), n);
            row += static_cast<std::int64_t>(n);
        }
    }
    sink.rows(l.rows);
}

// The value of `key` in the .npy header dict (a Python literal), or empty.
std::string npyValue(const std::string &h, const std::string &key)
{
    std::size_t k = h.find("'" + key + "'");
    if (k == std::string::npos)
        return {};
    k = h.find(':', k);
    if (k == std::string::npos)
        return {};
    k = h.find_first_not_of(' ', k + 1);
    if (k == std::string::npos)
        return {};
    const char open = h[k];
    const char close = open == '(' ? ')' : open;
    if (open == '\'' || open == '"' || open == '(') {
        const std::size_t e = h.find(close, k + 1);
        return e == std::string::npos ? std::string() : h.substr(k + 1, e - k - 1);
    }
    const std::size_t e = h.find_first_of(",}", k);
    return h.substr(k, e == std::string::npos ? std::string::npos : e - k);
}

std::vector<std::int64_t> npyShape(const std::string &s, const std::string &name)
{
    std::vector<std::int64_t> dims;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && (s[i] == ' ' || s[i] == ','))
            ++i;
        if (i == s.size())
            break;
        std::size_t used = 0;
        long long v = -1;
        try {
            v = std::stoll(s.substr(i), &used);
        } catch (const std::exception &) {
            used = 0;
        }
        if (used == 0 || v < 0)
            throw PreconditionError(name + ": .npy header: the shape is not a list of sizes");
        dims.push_back(v);
        i += used;
    }
    return dims;
}

Layout npyLayout(ByteReader &in, const std::string &name)
{
    const std::string_view pre = in.peek(12);
    if (pre.size() < 10 || pre.substr(0, 6) != "\x93NUMPY")
        throw PreconditionError(name + ": not a NumPy .npy file (no \\x93NUMPY signature)");
    const auto major = static_cast<unsigned char>(pre[6]);
    std::size_t len = 0, at = 10;
    if (major == 1) {
        len = static_cast<unsigned char>(pre[8]) | std::size_t(static_cast<unsigned char>(pre[9])) << 8;
    } else if ((major == 2 || major == 3) && pre.size() == 12) {
        for (int b = 3; b >= 0; --b)
            len = len << 8 | static_cast<unsigned char>(pre[8 + b]);
        at = 12;
    } else {
        throw PreconditionError(name + ": .npy format version " + std::to_string(major) + " is not supported (1 to 3 are)");
    }
    if (len > 65536)
        throw PreconditionError(name + ": .npy header longer than 64 KiB");
    const std::string_view whole = in.peek(at + len);
    if (whole.size() < at + len)
        throw PreconditionError(name + ": truncated .npy header");
    const std::string h(whole.substr(at));
    in.skip(at + len);
    const std::string descr = npyValue(h, "descr");
    Layout l;
    if (descr == "<f8" || descr == "f8")
        l.item = 8;
    else if (descr == "<f4" || descr == "f4")
        l.item = 4;
    else
        throw PreconditionError(name + ": .npy dtype " + describeBytes(descr.data(), descr.data() + descr.size()) +
                                " is not supported (little-endian float64 '<f8' or float32 '<f4')");
    l.column_major = npyValue(h, "fortran_order") == "True";
    const std::vector<std::int64_t> dims = npyShape(npyValue(h, "shape"), name);
    if (dims.empty() || dims.size() > 2)
        throw PreconditionError(name + ": .npy array of " + std::to_string(dims.size()) + " dimensions (1 or 2 are read)");
    l.rows = dims[0];
    l.fields = dims.size() == 2 ? static_cast<std::size_t>(dims[1]) : 1;
    if (l.fields == 0 || l.fields > 4096)
        throw PreconditionError(name + ": .npy array with " + std::to_string(l.fields) + " columns (1 to 4096 are read)");
    return l;
}

class GzipSource : public Source {
public:
    GzipSource(ByteReader &in, std::string name) : in_(in), name_(std::move(name)), buf_(std::size_t{1} << 18)
    {
        if (inflateInit2(&z_, 15 + 16) != Z_OK)
            throw PreconditionError(name_ + ": cannot start gzip decompression");
    }
    ~GzipSource() override { inflateEnd(&z_); }
    GzipSource(const GzipSource &) = delete;
    GzipSource &operator=(const GzipSource &) = delete;

    std::size_t read(char *dst, std::size_t n) override
    {
        z_.next_out = reinterpret_cast<Bytef *>(dst);
        z_.avail_out = static_cast<uInt>(std::min<std::size_t>(n, 1u << 30));
        const uInt asked = z_.avail_out;
        while (!done_ && z_.avail_out > 0) {
            if (z_.avail_in == 0 && !refill()) {
                if (!member_end_)
                    throw PreconditionError(name_ + ": truncated gzip data");
                done_ = true;
                break;
            }
            if (member_end_) {  // another gzip member follows
                if (static_cast<unsigned char>(*z_.next_in) != 0x1f)
                    throw PreconditionError(name_ + ": data after the end of the gzip stream");
                inflateReset(&z_);
                member_end_ = false;
            }
            const int r = inflate(&z_, Z_NO_FLUSH);
            if (r == Z_STREAM_END)
                member_end_ = true;
            else if (r != Z_OK && r != Z_BUF_ERROR)
                throw PreconditionError(name_ + ": corrupt gzip data (" + std::string(z_.msg ? z_.msg : "zlib error") + ")");
        }
        return asked - z_.avail_out;
    }

private:
    bool refill()
    {
        const std::size_t got = in_.read(buf_.data(), buf_.size());
        z_.next_in = reinterpret_cast<Bytef *>(buf_.data());
        z_.avail_in = static_cast<uInt>(got);
        return got > 0;
    }
    ByteReader &in_;
    std::string name_;
    std::vector<char> buf_;
    z_stream z_{};
    bool member_end_ = false;
    bool done_ = false;
};

}  // namespace

bool isGzip(std::string_view head) { return head.size() >= 3 && head.substr(0, 3) == "\x1f\x8b\x08"; }

std::unique_ptr<Source> gunzip(ByteReader &in, const std::string &name) { return std::make_unique<GzipSource>(in, name); }

void readFloat64(ByteReader &in, const std::string &name, const SampleReadOptions &options, std::int64_t size_hint,
                 SampleColumns &out)
{
    Layout l;
    l.fields = static_cast<std::size_t>(options.f64_columns);
    ValueSink sink(name, options, l, out);
    sink.reserve(size_hint > 0 ? size_hint / static_cast<std::int64_t>(8 * l.fields) : 4096);
    readRowMajor(in, name, l, sink);
    if (out.rows == 0)
        throw PreconditionError(name + ": no data (empty input)");
}

void readNpy(ByteReader &in, const std::string &name, const SampleReadOptions &options, SampleColumns &out)
{
    const Layout l = npyLayout(in, name);
    if (l.rows == 0)
        throw PreconditionError(name + ": no data (an empty .npy array)");
    if (l.rows > options.max_rows)
        throw PreconditionError(name + ": " + std::to_string(l.rows) + " rows, more than the reader's limit of " +
                                std::to_string(options.max_rows));
    ValueSink sink(name, options, l, out);
    sink.reserve(l.rows);
    if (l.column_major && l.fields > 1)
        readColumnMajor(in, name, l, sink);
    else
        readRowMajor(in, name, l, sink);
}

}  // namespace imualign::detail
