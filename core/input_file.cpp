#include "imualign/core/input_file.h"

#include "imualign/core/id_text.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>

#include <cerrno>
#include <cstring>
#include <map>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace imualign {
namespace {

bool isResource(const std::string &path) { return path.size() > 1 && path[0] == ':' && path[1] == '/'; }

std::string typeName(mode_t mode)
{
    if (S_ISFIFO(mode))
        return "a FIFO";
    if (S_ISCHR(mode))
        return "a character device";
    if (S_ISBLK(mode))
        return "a block device";
    if (S_ISDIR(mode))
        return "a directory";
    if (S_ISSOCK(mode))
        return "a socket";
    return "not a plain file";
}

void checkStat(const struct stat &st, std::int64_t max_bytes)
{
    if (!S_ISREG(st.st_mode))
        throw InputFileError("is " + typeName(st.st_mode) + ", not a regular file: refused");
    if (std::int64_t(st.st_size) > max_bytes)
        throw InputFileError("is " + std::to_string(st.st_size) + " bytes, more than the " + std::to_string(max_bytes) +
                             " such an input file may have");
}

std::string readResource(const std::string &path, std::int64_t max_bytes)
{
    QFile f(QString::fromStdString(path));
    if (!f.open(QIODevice::ReadOnly))
        throw InputFileError("cannot read: " + f.errorString().toStdString());
    if (f.size() > max_bytes)
        throw InputFileError("is larger than " + std::to_string(max_bytes) + " bytes");
    return f.readAll().toStdString();
}

// 1-based line and column of byte `offset` in `text`.
std::pair<int, int> lineColumn(std::string_view text, std::size_t offset)
{
    int line = 1, col = 1;
    for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            col = 1;
        } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
            ++col;
        }
    }
    return {line, col};
}

// The JSON string starting at text[i] == '"' (already valid JSON): its end
// (one past the closing quote) and its decoded value.
std::size_t scanString(std::string_view text, std::size_t i, std::string *value)
{
    const std::size_t start = i++;
    bool escaped = false;
    while (i < text.size() && text[i] != '"') {
        if (text[i] == '\\') {
            escaped = true;
            ++i;
        }
        ++i;
    }
    const std::size_t end = i + 1;
    if (!escaped) {
        *value = std::string(text.substr(start + 1, end - start - 2));
    } else {
        const QByteArray array = "[" + QByteArray(text.data() + start, qsizetype(end - start)) + "]";
        *value = QJsonDocument::fromJson(array).array().at(0).toString().toStdString();
    }
    return end;
}

struct Level {
    bool object = false;
    bool expect_key = false;
    std::map<std::string, int> keys;  // key -> line of its first occurrence
};

// The first key given twice in one object of the (valid) JSON `text`.
std::string duplicateKeyProblem(std::string_view text)
{
    std::vector<Level> stack;
    int line = 1;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '\n') {
            ++line;
        } else if (c == '{' || c == '[') {
            stack.push_back(Level{c == '{', c == '{', {}});
        } else if (c == '}' || c == ']') {
            stack.pop_back();
        } else if (c == ':' && !stack.empty()) {
            stack.back().expect_key = false;
        } else if (c == ',' && !stack.empty() && stack.back().object) {
            stack.back().expect_key = true;
        } else if (c == '"') {
            std::string value;
            const std::size_t end = scanString(text, i, &value);
            if (!stack.empty() && stack.back().object && stack.back().expect_key) {
                const auto [it, fresh] = stack.back().keys.emplace(value, line);
                if (!fresh) {
                    const auto [l, col] = lineColumn(text, i);
                    return "line " + std::to_string(l) + ", column " + std::to_string(col) + ": key \"" + quotedForMessage(value) +
                           "\" given twice in one object (first on line " + std::to_string(it->second) +
                           "); a reader would see only one of them";
                }
            }
            i = end - 1;
        }
    }
    return {};
}

}  // namespace

std::int64_t checkInputFile(const std::string &path, std::int64_t max_bytes)
{
    if (isResource(path))
        return QFile(QString::fromStdString(path)).size();
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0)
        throw InputFileError(std::string("cannot read: ") + std::strerror(errno));
    checkStat(st, max_bytes);
    return std::int64_t(st.st_size);
}

std::string readInputFile(const std::string &path, std::int64_t max_bytes)
{
    if (isResource(path))
        return readResource(path, max_bytes);
    // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused below.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        throw InputFileError(std::string("cannot read: ") + std::strerror(errno));
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    struct stat st {};
    if (::fstat(fd, &st) != 0)
        throw InputFileError(std::string("cannot read: ") + std::strerror(errno));
    checkStat(st, max_bytes);
    std::string out;
    out.resize(std::size_t(st.st_size));
    std::size_t got = 0;
    while (got < out.size()) {
        const ssize_t n = ::read(fd, out.data() + got, out.size() - got);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0)
            throw InputFileError(std::string("cannot read: ") + std::strerror(errno));
        if (n == 0)
            break;  // shrank while read: take what is there
        got += std::size_t(n);
    }
    out.resize(got);
    return out;
}

std::string strictJsonProblem(std::string_view text)
{
    QJsonParseError err{};
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray(text.data(), qsizetype(text.size())), &err);
    if (err.error != QJsonParseError::NoError) {
        const auto [line, col] = lineColumn(text, std::size_t(std::max(0, err.offset)));
        return "line " + std::to_string(line) + ", column " + std::to_string(col) + ": not valid JSON (" +
               err.errorString().toStdString() + ")";
    }
    if (doc.isArray())
        return "line 1, column 1: the top level is an array, not an object { ... }";
    if (!doc.isObject())
        return "line 1, column 1: the top level is not an object { ... }";
    return duplicateKeyProblem(text);
}

std::string readStrictJsonFile(const std::string &path, std::int64_t max_bytes)
{
    const std::string text = readInputFile(path, max_bytes);
    if (const std::string why = strictJsonProblem(text); !why.empty())
        throw InputFileError(why);
    return text;
}

}  // namespace imualign
