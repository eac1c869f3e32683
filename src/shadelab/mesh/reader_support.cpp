// Located errors, number parsing and the text scanner shared by the mesh readers.
#include "shadelab/mesh/reader_support.h"

#include <sys/mman.h>

#include <charconv>
#include <cstdlib>
#include <cstring>
#include <system_error>

#include "shadelab/core/error.h"
#include "shadelab/core/text_encoding.h"
#include "shadelab/core/text_parse.h"

namespace shadelab::detail {

std::string quoteToken(std::string_view token) {
    constexpr std::size_t kMaxShown = 40;
    std::string out = "'";
    for (std::size_t i = 0; i < token.size() && i < kMaxShown; ++i) {
        auto c = static_cast<unsigned char>(token[i]);
        if (c >= 0x20 && c < 0x7f) {
            out += static_cast<char>(c);
        } else {
            constexpr char kHex[] = "0123456789abcdef";
            out += "\\x";
            out += kHex[c >> 4];
            out += kHex[c & 15];
        }
    }
    if (token.size() > kMaxShown) out += "...";
    out += "'";
    return out;
}

std::string countOf(std::int64_t count, const char* singular, const char* plural) {
    return std::to_string(count) + " " + (count == 1 ? singular : plural);
}

void throwAtLine(const std::string& path, long line, const std::string& message) {
    throwInputError(locate(path, line, message));
}

void throwAtByte(const std::string& path, std::size_t offset, const std::string& message) {
    throwInputError(locate(path, 0, "byte " + std::to_string(offset) + ": " + message));
}

void adviseHugePages(const void* data, std::size_t bytes) {
#ifdef MADV_HUGEPAGE
    constexpr std::uintptr_t kHugePage = std::uintptr_t(2) << 20;
    auto begin = reinterpret_cast<std::uintptr_t>(data);
    if (bytes >= 2 * kHugePage) {
        std::uintptr_t first = (begin + kHugePage - 1) & ~(kHugePage - 1);
        std::uintptr_t last = (begin + bytes) & ~(kHugePage - 1);
        // Only whole huge pages inside the buffer: the advice must not touch neighbouring memory.
        if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
    }
#else
    (void)data;
    (void)bytes;
#endif
}

namespace {

inline bool isBlank(char c) { return c != '\n' && isTokenDelimiter(c); }

// from_chars rejects the leading '+' that strtod (and so most writers' readers) accept.
const char* skipPlus(const char* first, const char* last) {
    if (first != last && *first == '+' && last - first > 1 && first[1] != '-' && first[1] != '+') {
        return first + 1;
    }
    return first;
}

}  // namespace

const char* scanFloatGeneral(const char* first, const char* last, float& value) {
    first = skipPlus(first, last);
    if (const char* end = scanFloatFast(first, last, value)) return end;
    auto [ptr, ec] = floatFromChars(first, last, value);
    if (ptr == first) return nullptr;
    if (ec == std::errc()) return ptr;
    if (ec != std::errc::result_out_of_range) return nullptr;
    // Out of float range (1e-50, 1e40) but well formed: let strtof round it to zero, a denormal
    // or infinity. The copy makes the buffer NUL-terminated; this path is rare.
    std::string copy(first, ptr);
    value = std::strtof(copy.c_str(), nullptr);
    return ptr;
}

const char* scanIntegerGeneral(const char* first, const char* last, std::int64_t& value) {
    first = skipPlus(first, last);
    // Up to 18 digits cannot overflow int64; longer numbers take the checked general path.
    const char* p = first;
    bool negative = p != last && *p == '-';
    if (negative) ++p;
    const char* digits = p;
    std::int64_t magnitude = 0;
    for (; p != last && isDigit(*p) && p - digits < 18; ++p)
        magnitude = magnitude * 10 + (*p - '0');
    if (p != digits && (p == last || !isDigit(*p))) {
        value = negative ? -magnitude : magnitude;
        return p;
    }
    auto [ptr, ec] = std::from_chars(first, last, value);
    return ec == std::errc() ? ptr : nullptr;
}

bool parseFloat(std::string_view token, float& value) {
    const char* last = token.data() + token.size();
    return scanFloat(token.data(), last, value) == last && !token.empty();
}

bool parseInteger(std::string_view token, std::int64_t& value) {
    const char* last = token.data() + token.size();
    return scanInteger(token.data(), last, value) == last && !token.empty();
}

TextScanner::TextScanner(std::string_view text, char commentChar, bool backslashContinuation)
    : begin_(text.data()),
      // Past a byte-order mark, which would otherwise glue itself to the first token; offsets
      // stay counted from the start of the file.
      p_(withoutUtf8ByteOrderMark(text).data()),
      end_(text.data() + text.size()),
      comment_(commentChar),
      continuation_(backslashContinuation) {}

void TextScanner::skipBlanks() {
    while (p_ != end_) {
        char c = *p_;
        if (isBlank(c)) {
            ++p_;
        } else if (c == '\\' && continuation_) {
            const char* q = p_ + 1;
            while (q != end_ && *q == '\r') ++q;
            if (q == end_ || *q != '\n') return;
            p_ = q + 1;
            ++line_;
        } else {
            return;
        }
    }
}

std::string_view TextScanner::nextToken() {
    skipBlanks();
    if (p_ == end_ || *p_ == '\n' || (comment_ != '\0' && *p_ == comment_)) return {};
    const char* start = p_;
    while (p_ != end_ && !isTokenDelimiter(*p_)) ++p_;
    return {start, static_cast<std::size_t>(p_ - start)};
}

std::string_view TextScanner::nextTokenOnAnyLine() {
    for (;;) {
        std::string_view token = nextToken();
        if (!token.empty() || p_ == end_) return token;
        skipLine();
    }
}

bool TextScanner::nextFloat(float& value) {
    skipBlanks();
    if (p_ == end_ || *p_ == '\n') return false;
    const char* end = scanFloat(p_, end_, value);
    if (end == nullptr || (end != end_ && !isTokenDelimiter(*end))) return false;
    p_ = end;
    return true;
}

bool TextScanner::atLineEnd() {
    skipBlanks();
    return p_ == end_ || *p_ == '\n' || (comment_ != '\0' && *p_ == comment_);
}

void TextScanner::skipLine() {
    // Continuations are honoured between tokens only: a comment ending in a backslash (a
    // Windows path, say) must not swallow the statement on the next line.
    if (p_ == end_) return;  // memchr must not see the null pointer of an empty view
    if (*p_ == '\n') {
        // Usually the statement was read up to its end: no need for a search.
        ++p_;
        ++line_;
        return;
    }
    const void* newline = std::memchr(p_, '\n', static_cast<std::size_t>(end_ - p_));
    if (newline == nullptr) {
        p_ = end_;
        return;
    }
    p_ = static_cast<const char*>(newline) + 1;
    ++line_;
}

bool TextScanner::skipEmptyLines() {
    while (p_ != end_) {
        if (!atLineEnd()) return true;
        skipLine();
    }
    return false;
}

}  // namespace shadelab::detail
