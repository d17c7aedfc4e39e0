#include "imualign/core/id_text.h"

#include <cstdint>
#include <cstdio>

namespace imualign {
namespace {

constexpr char32_t kInvalid = 0xFFFFFFFF;

// Decodes one UTF-8 character at s[i], advancing i; kInvalid (one byte
// consumed) for a malformed, overlong or surrogate sequence.
char32_t nextChar(std::string_view s, std::size_t &i)
{
    const auto b0 = static_cast<unsigned char>(s[i]);
    if (b0 < 0x80) {
        ++i;
        return b0;
    }
    int len = 0;
    char32_t c = 0;
    if ((b0 & 0xE0) == 0xC0) {
        len = 2;
        c = b0 & 0x1F;
    } else if ((b0 & 0xF0) == 0xE0) {
        len = 3;
        c = b0 & 0x0F;
    } else if ((b0 & 0xF8) == 0xF0) {
        len = 4;
        c = b0 & 0x07;
    } else {
        ++i;
        return kInvalid;
    }
    if (i + std::size_t(len) > s.size()) {
        ++i;
        return kInvalid;
    }
    for (int k = 1; k < len; ++k) {
        const auto b = static_cast<unsigned char>(s[i + std::size_t(k)]);
        if ((b & 0xC0) != 0x80) {
            ++i;
            return kInvalid;
        }
        c = (c << 6) | (b & 0x3F);
    }
    static constexpr char32_t kMin[] = {0, 0, 0x80, 0x800, 0x10000};
    if (c < kMin[len] || c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF)) {
        ++i;
        return kInvalid;
    }
    i += std::size_t(len);
    return c;
}

bool isControl(char32_t c) { return c < 0x20 || (c >= 0x7F && c <= 0x9F); }

bool isInvisibleFormat(char32_t c)
{
    return c == 0x2028 || c == 0x2029 || (c >= 0x202A && c <= 0x202E) || (c >= 0x2066 && c <= 0x2069) || c == 0xFEFF;
}

}  // namespace

std::string quotedForMessage(std::string_view s, std::size_t max_chars)
{
    std::string out;
    std::size_t i = 0, n = 0, total = 0;
    while (i < s.size()) {
        const std::size_t at = i;
        const char32_t c = nextChar(s, i);
        ++total;
        if (n >= max_chars)
            continue;
        ++n;
        char buf[16];
        if (c == kInvalid) {
            std::snprintf(buf, sizeof buf, "\\x%02X", unsigned(static_cast<unsigned char>(s[at])));
            out += buf;
        } else if (isControl(c) || isInvisibleFormat(c)) {
            std::snprintf(buf, sizeof buf, c < 0x100 ? "\\x%02X" : "\\u{%04X}", unsigned(c));
            out += buf;
        } else if (c == '\\') {
            out += "\\\\";
        } else {
            out.append(s.substr(at, i - at));
        }
    }
    if (total > n)
        out += "... (" + std::to_string(total) + " characters)";
    return out;
}

std::string idProblem(std::string_view s, std::string_view what)
{
    const std::string head = std::string(what) + " '" + quotedForMessage(s) + "'";
    std::size_t i = 0, n = 0;
    bool only_spaces = true;
    while (i < s.size()) {
        const char32_t c = nextChar(s, i);
        ++n;
        if (c == kInvalid)
            return head + ": not valid UTF-8";
        if (isControl(c))
            return head + ": holds a control character (an id is printable text on one line)";
        if (isInvisibleFormat(c))
            return head + ": holds a line separator or a bidirectional control character";
        only_spaces = only_spaces && c == ' ';
    }
    if (n == 0 || only_spaces)
        return std::string(what) + " is empty";
    if (n > kMaxIdChars)
        return head + ": longer than " + std::to_string(kMaxIdChars) + " characters";
    return {};
}

}  // namespace imualign
