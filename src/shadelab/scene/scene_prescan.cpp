// The toml++ pre-scan (scene_prescan.h).
#include "shadelab/scene/scene_prescan.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>

#include "shadelab/core/error.h"

namespace shadelab::detail {

namespace {

// toml++ 3.3 (Debian 12's) reaches __builtin_unreachable, undefined behaviour, when it asks
// whether certain non-ASCII characters are whitespace: U+00A1 to U+0499 among them, as in
// "fov = 45°" (toml++ issues 190 and 295, fixed upstream after 3.3). It asks that only outside
// strings and comments, where TOML allows nothing but ASCII anyway, and of the first character
// after a line-ending backslash in a multi-line string. This scan refuses such characters there
// first, with their position, so that toml++ never meets them.
class NonAsciiScan {
public:
    NonAsciiScan(std::string_view text, const std::string& path) : text_(text), path_(path) {}

    void run() {
        // A quote starts a string only where TOML can have one: not inside a bare token (a
        // number, a word, a key), which toml++ reads as one through anything that does not end
        // a value (44['x' or [0a="x"), testing each of its characters for whitespace on the
        // way. What ends a bare token depends on whether a key or a value is being read: '='
        // ends a key, while in a value only blanks, ',', ']', '}' and comments do.
        bool inBareToken = false;
        bool inValue = false;  // after the '=' of a key = value pair
        std::string nesting;   // the '[' and '{' open in the value
        while (i_ < text_.size()) {
            unsigned char c = byte(i_);
            if (c == '#') {
                while (i_ < text_.size() && text_[i_] != '\n') step();
                inBareToken = false;
                continue;
            }
            if ((c == '"' || c == '\'') && !inBareToken) {
                skipString(static_cast<char>(c));
                inBareToken = true;  // a quote right after a string starts none either
                continue;
            }
            if (c >= 0x80)
                fail("is not allowed here: outside strings and comments a TOML file is ASCII");
            if (c == '\n' && nesting.empty()) {
                inValue = false;
                inBareToken = false;
            } else if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
                inBareToken = false;
            } else if (!inValue) {
                // A key, or a [table] header.
                if (c == '=') inValue = true;
                inBareToken = !(c == '=' || c == '.' || c == '[' || c == ']' || c == ',' ||
                                c == '{' || c == '}');
                if (c == '}' && !nesting.empty()) {  // an empty inline table
                    nesting.pop_back();
                    inValue = true;
                }
            } else if (c == ',') {
                inBareToken = false;
                if (!nesting.empty() && nesting.back() == '{') inValue = false;
            } else if (c == ']' || c == '}') {
                inBareToken = false;
                if (!nesting.empty()) nesting.pop_back();
            } else if ((c == '[' || c == '{') && !inBareToken) {
                nesting.push_back(static_cast<char>(c));
                if (c == '{') inValue = false;  // keys first inside an inline table
            } else {
                inBareToken = true;
            }
            step();
        }
    }

private:
    unsigned char byte(std::size_t i) const { return static_cast<unsigned char>(text_[i]); }
    bool startsWith(std::string_view s) const { return text_.substr(i_, s.size()) == s; }

    // One byte on, keeping the line and the column (in characters, as toml++ counts them).
    void step() {
        unsigned char c = byte(i_++);
        if (c == '\n') {
            ++line_;
            column_ = 1;
        } else if ((c & 0xC0) != 0x80) {
            ++column_;
        }
    }

    void skipString(char quote) {
        const std::string triple(3, quote);
        bool multiLine = startsWith(triple);
        for (int k = multiLine ? 3 : 1; k > 0; --k) step();
        while (i_ < text_.size()) {
            char c = text_[i_];
            if (multiLine && startsWith(triple)) {
                // Up to two more quotes belong to the string: """a""""" ends in a"".
                for (int k = 0; k < 5 && i_ < text_.size() && text_[i_] == quote; ++k) step();
                return;
            }
            if (!multiLine && (c == quote || c == '\n')) {
                step();  // the end, or a line break toml++ will refuse
                return;
            }
            if (quote == '"' && c == '\\') {
                step();
                skipAfterBackslash(multiLine);
                continue;
            }
            step();
        }
    }

    // After a backslash in a basic string. toml++ tests the escaped character for whitespace,
    // and in a multi-line string so it does the blanks after it and, past a line-ending
    // backslash, every character up to the next one that is not whitespace. A valid escape
    // is ASCII, so a non-ASCII character at any of those places is refused.
    void skipAfterBackslash(bool multiLine) {
        auto isBlank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
        auto checkAscii = [&] {
            if (i_ < text_.size() && byte(i_) >= 0x80)
                fail("after a backslash in a string is not supported (and no escape)");
        };
        checkAscii();
        if (!multiLine) {
            if (i_ < text_.size() && text_[i_] != '\n') step();  // the escaped character
            return;
        }
        std::size_t j = i_;
        while (j < text_.size() && isBlank(text_[j])) ++j;
        if (j == text_.size() || text_[j] != '\n') {
            // An ordinary escape, or blanks that toml++ will refuse: one more character is
            // tested after the blanks.
            bool blanks = j > i_;
            while (i_ < j) step();
            checkAscii();
            if (!blanks && i_ < text_.size() && text_[i_] != '\n') step();  // the escaped one
            return;
        }
        while (i_ < text_.size() && (isBlank(text_[i_]) || text_[i_] == '\n')) step();
        checkAscii();
    }

    [[noreturn]] void fail(const std::string& what) const {
        throw Error(ErrorKind::Input, path_ + ":" + std::to_string(line_) + ":" +
                                          std::to_string(column_) + ": " + describe() + " " + what);
    }

    // "the character U+00B0", or "the byte 0xFF" where the text is not UTF-8 there.
    std::string describe() const {
        unsigned char lead = byte(i_);
        int extra = lead >= 0xF0 ? 3 : lead >= 0xE0 ? 2 : lead >= 0xC0 ? 1 : -1;
        char buffer[32];
        std::uint32_t codePoint = lead & (0x3F >> std::max(extra, 0));
        bool valid = extra > 0 && lead < 0xF8 && i_ + extra < text_.size();
        for (int k = 1; valid && k <= extra; ++k) {
            unsigned char next = byte(i_ + static_cast<std::size_t>(k));
            valid = (next & 0xC0) == 0x80;
            codePoint = (codePoint << 6) | (next & 0x3F);
        }
        if (valid) {
            std::snprintf(buffer, sizeof buffer, "the character U+%04X", codePoint);
        } else {
            std::snprintf(buffer, sizeof buffer, "the byte 0x%02X", lead);
        }
        return buffer;
    }

    std::string_view text_;
    const std::string& path_;
    std::size_t i_ = 0;
    long line_ = 1, column_ = 1;
};

}  // namespace

void preScanToml(std::string_view text, const std::string& path) { NonAsciiScan(text, path).run(); }

}  // namespace shadelab::detail
