// What every mesh reader needs: one-line located errors, strict whole-token number parsing and a
// line-aware scanner over text held in memory. Internal to the mesh layer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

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
// nullptr if no number starts there. The caller decides what may follow.
const char* scanFloat(const char* first, const char* last, float& value);
const char* scanInteger(const char* first, const char* last, std::int64_t& value);

// What separates tokens: blanks and the end of a line.
inline bool isTokenDelimiter(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

// Asks the kernel to back a large buffer with 2 MiB pages (a hint; a no-op for small buffers and
// where unsupported; the contents are unaffected). Page faults dominate the time to load a big
// mesh on virtual machines, where each 4 KiB fault was measured at 6-11 us: a million-triangle
// PLY faults in 37 MB, which took twice as long as parsing it.
void adviseHugePages(const void* data, std::size_t bytes);

// v.reserve(count), then adviseHugePages on the new storage.
template <typename T>
void reserveLarge(std::vector<T>& v, std::size_t count) {
    v.reserve(count);
    adviseHugePages(v.data(), v.capacity() * sizeof(T));
}

// Walks a text token by token, one line at a time, counting lines for error messages. Blanks
// are space, tab, CR, VT and FF; a line ends at '\n'. The text must outlive the scanner.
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
