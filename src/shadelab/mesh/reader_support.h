// What every mesh reader needs: one-line located errors, strict whole-token number parsing and a
// line-aware scanner over text held in memory. Internal to the mesh layer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "shadelab/core/bit_cast.h"

namespace shadelab::detail {

// The token as it may appear inside a one-line message: quoted, cut to a few dozen characters,
// control and non-ASCII bytes written as \xNN, so that binary garbage cannot break the line.
std::string quoteToken(std::string_view token);

// "1 vertex", "3 vertices": counts in messages read as English.
std::string countOf(std::int64_t count, const char* singular, const char* plural);

// Throw Error(ErrorKind::Input): "path:line: message" for text, "path: byte N: message" for
// binary data.
[[noreturn]] void throwAtLine(const std::string& path, long line, const std::string& message);
[[noreturn]] void throwAtByte(const std::string& path, std::size_t offset,
                              const std::string& message);

// Whole-token parses: "", "1.5x" and "+" fail. parseFloat takes decimal notation and inf / nan
// (kept: the renderer skips faces with non-finite corners); a value beyond float range becomes
// +-inf or zero, as strtod would give, instead of failing.
bool parseFloat(std::string_view token, float& value);
bool parseInteger(std::string_view token, std::int64_t& value);

// The in-place forms: parse a number starting at first, return the end of what was parsed, or
// nullptr if no number starts there. The caller decides what may follow. Inline, with the
// common spellings handled here and the rest by the general forms below: a large mesh file is
// mostly numbers, so these two calls are the readers' hot path.
inline const char* scanFloat(const char* first, const char* last, float& value);
inline const char* scanInteger(const char* first, const char* last, std::int64_t& value);

// The general forms: every spelling, '+' signs, out-of-range values and from_chars' rules.
const char* scanFloatGeneral(const char* first, const char* last, float& value);
const char* scanIntegerGeneral(const char* first, const char* last, std::int64_t& value);

inline bool isDigit(char c) { return static_cast<unsigned char>(c - '0') < 10; }

// Exactly representable powers of ten for the fast path below.
inline constexpr double kPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                          1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                          1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// The decimal numbers mesh files are made of ("0.296502", "-1.5e-3"), converted at a fraction of
// the cost of from_chars. Clinger's fast path: with at most 53 bits of digits and a power of ten
// up to 1e22, both exact in double, one multiplication or division gives the correctly rounded
// double. Rounding that to float is then correct too, unless the double sits exactly halfway
// between two floats (the true value may be on either side): that case, and anything else
// unusual (inf, nan, many digits, large exponents), returns nullptr for the general path.
inline const char* scanFloatFast(const char* p, const char* last, float& value) {
    const bool negative = p != last && *p == '-';
    if (negative) ++p;
    // Leading zeros are not significant; the digits after them are gathered in tight loops
    // (a test per digit for "still leading" cost a fifth of the time), and more than 19 of them,
    // which could overflow the mantissa, are counted afterwards and left to the general path.
    const char* const integerStart = p;
    while (p != last && *p == '0') ++p;
    const char* significantStart = p;
    std::uint64_t mantissa = 0;
    for (; p != last && isDigit(*p); ++p)
        mantissa = mantissa * 10 + static_cast<unsigned>(*p - '0');
    std::ptrdiff_t significantDigits = p - significantStart;
    bool anyDigit = p != integerStart;
    int exponent = 0;
    if (p != last && *p == '.') {
        const char* const fractionStart = ++p;
        if (mantissa == 0) {
            while (p != last && *p == '0') ++p;
        }
        significantStart = p;
        for (; p != last && isDigit(*p); ++p)
            mantissa = mantissa * 10 + static_cast<unsigned>(*p - '0');
        significantDigits += p - significantStart;
        anyDigit = anyDigit || p != fractionStart;
        if (p - fractionStart > 1000) return nullptr;
        exponent = -static_cast<int>(p - fractionStart);
    }
    if (!anyDigit || significantDigits > 19) return nullptr;
    if (p != last && (*p == 'e' || *p == 'E')) {
        const char* q = p + 1;
        bool negativeExponent = q != last && *q == '-';
        if (q != last && (*q == '-' || *q == '+')) ++q;
        // "1e" or "1e+" end the number before the 'e', as from_chars does.
        if (q != last && isDigit(*q)) {
            int written = 0;
            for (; q != last && isDigit(*q); ++q) {
                if (written > 1000) return nullptr;
                written = written * 10 + (*q - '0');
            }
            exponent += negativeExponent ? -written : written;
            p = q;
        }
    }
    if (mantissa == 0) {
        value = negative ? -0.0f : 0.0f;
        return p;
    }
    if (mantissa > (std::uint64_t(1) << 53) || exponent < -22 || exponent > 22) return nullptr;
    double exact = static_cast<double>(mantissa);
    exact = exponent < 0 ? exact / kPowersOfTen[-exponent] : exact * kPowersOfTen[exponent];
    // The result lies within [1e-22, 1e38], where floats are normal: a float keeps 24 of the
    // double's 53 significant bits, and a halfway double has exactly the top dropped bit set.
    std::uint64_t bits = bitCast<std::uint64_t>(exact);
    constexpr std::uint64_t kDroppedMask = (std::uint64_t(1) << 29) - 1;
    if ((bits & kDroppedMask) == (std::uint64_t(1) << 28)) return nullptr;
    float rounded = static_cast<float>(exact);
    value = negative ? -rounded : rounded;
    return p;
}

inline const char* scanFloat(const char* first, const char* last, float& value) {
    // A leading '+' is left to the general form, which strips it and comes back here.
    if (first != last && *first != '+') {
        if (const char* end = scanFloatFast(first, last, value)) return end;
    }
    return scanFloatGeneral(first, last, value);
}

inline const char* scanInteger(const char* first, const char* last, std::int64_t& value) {
    // Up to 9 plain digits, the indices of any mesh within the limits; the rest (signs, long
    // numbers, overflow) goes to the general form.
    const char* p = first;
    std::int64_t magnitude = 0;
    for (; p != last && isDigit(*p) && p - first < 9; ++p) magnitude = magnitude * 10 + (*p - '0');
    if (p != first && (p == last || !isDigit(*p))) {
        value = magnitude;
        return p;
    }
    return scanIntegerGeneral(first, last, value);
}

// What separates tokens: blanks and the end of a line.
inline bool isTokenDelimiter(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

// Asks the kernel to back a large buffer with 2 MiB pages (a hint; a no-op for small buffers and
// where unsupported; the contents are unaffected). Page faults, not parsing, dominate the time
// to load a big mesh on a virtual machine.
void adviseHugePages(const void* data, std::size_t bytes);

// Walks a text token by token, one line at a time, counting lines for error messages. Blanks
// are space, tab, CR, VT and FF; a line ends at '\n'. A UTF-8 byte-order mark at the start is
// skipped. The text must outlive the scanner.
class TextScanner {
public:
    // commentChar starts a comment that runs to the end of the line ('\0': the format has
    // none). With backslashContinuation, "\\\n" joins two lines (OBJ).
    TextScanner(std::string_view text, char commentChar, bool backslashContinuation = false);

    long line() const { return line_; }
    bool atEnd() const { return p_ == end_; }
    std::size_t offset() const { return static_cast<std::size_t>(p_ - begin_); }

    // Next token on the current line, or empty when only blanks or a comment remain.
    std::string_view nextToken();
    // Next token, moving on to later lines as needed; empty only at the end of the text.
    std::string_view nextTokenOnAnyLine();
    // Reads the next token on the line as a number (parseFloat rules) without copying it. On
    // failure nothing is consumed: nextToken() then gives the offending token, or is empty when
    // the line has ended.
    bool nextFloat(float& value);
    // True when only blanks or a comment remain on the current line.
    bool atLineEnd();
    // Raw access for a format's hot loop: the position after any blanks, the end of the text,
    // and moving the position (forward, within the current line) past what the caller parsed.
    const char* cursor() {
        skipBlanks();
        return p_;
    }
    const char* end() const { return end_; }
    void advanceTo(const char* p) { p_ = p; }
    // Moves to the start of the next line (the end of the text if there is none).
    void skipLine();
    // Skips lines holding only blanks or a comment; false at the end of the text.
    bool skipEmptyLines();

private:
    void skipBlanks();

    const char* begin_;
    const char* p_;
    const char* end_;
    long line_ = 1;
    char comment_;
    bool continuation_;
};

}  // namespace shadelab::detail
