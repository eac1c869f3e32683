// Number, vector and name parsing shared by the command line and the scene file (text_parse.h).
#include "shadelab/core/text_parse.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <system_error>
#include <type_traits>

namespace shadelab {

namespace {

std::string_view trimSpaces(std::string_view text) {
    while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
    while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
    return text;
}

char lowerAscii(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

// std::from_chars refuses a leading '+', which people write ("+1.5"); allow exactly one, not
// followed by another sign.
std::string_view stripPlus(std::string_view text) {
    if (text.size() > 1 && text.front() == '+' && text[1] != '-' && text[1] != '+')
        text.remove_prefix(1);
    return text;
}

}  // namespace

// libc++ has floating-point to_chars from version 14 and from_chars from version 20.
#if defined(_LIBCPP_VERSION) && _LIBCPP_VERSION < 14000
#define SHADELAB_PORTABLE_TO_CHARS 1
#endif
#if defined(_LIBCPP_VERSION) && _LIBCPP_VERSION < 200000
#define SHADELAB_PORTABLE_FROM_CHARS 1
#endif

namespace detail {
namespace {

template <class T>
T readBack(const char* text) {
    if constexpr (std::is_same_v<T, float>) {
        return std::strtof(text, nullptr);
    } else {
        return std::strtod(text, nullptr);
    }
}

// A decimal of count significant digits, d.ddd times 10^exponent.
struct Decimal {
    char digits[24];
    int count;
    int exponent;
};

// magnitude rounded correctly to count significant digits.
Decimal roundedDecimal(double magnitude, int count) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*e", count - 1, magnitude);
    Decimal d{};
    d.count = count;
    const char* p = text;
    int n = 0;
    for (; *p != 'e'; ++p)
        if (*p != '.') d.digits[n++] = *p;
    d.exponent = std::atoi(p + 1);
    return d;
}

// The next decimal of the same count of digits above (step 1) or below (step -1).
Decimal neighbour(Decimal d, int step) {
    int i = d.count - 1;
    if (step > 0) {
        while (i >= 0 && d.digits[i] == '9') d.digits[i--] = '0';
        if (i < 0) {
            d.digits[0] = '1';
            ++d.exponent;
        } else {
            ++d.digits[i];
        }
    } else {
        while (i >= 0 && d.digits[i] == '0') d.digits[i--] = '9';
        --d.digits[i];  // the first digit is never 0
        if (d.digits[0] == '0') {
            std::memset(d.digits, '9', static_cast<std::size_t>(d.count));
            --d.exponent;
        }
    }
    return d;
}

template <class T>
bool readsBackAs(const Decimal& d, T magnitude) {
    char text[64];
    std::snprintf(text, sizeof text, "%c.%.*se%d", d.digits[0], d.count - 1, d.digits + 1,
                  d.exponent);
    return readBack<T>(text) == magnitude;
}

// The fewest digits that read back as magnitude (finite, > 0); of several, the nearest.
template <class T>
Decimal shortestDecimal(T magnitude) {
    constexpr int kMaxDigits = std::is_same_v<T, float> ? 9 : 17;
    for (int count = 1;; ++count) {
        const Decimal nearest = roundedDecimal(static_cast<double>(magnitude), count);
        if (count == kMaxDigits || readsBackAs(nearest, magnitude)) return nearest;
        // Only the neighbour on the other side of the value can still read back as it (one
        // side of the rounding interval is shorter at a power of two).
        for (int step : {1, -1}) {
            const Decimal other = neighbour(nearest, step);
            if (readsBackAs(other, magnitude)) return other;
        }
    }
}

template <class T>
std::to_chars_result portableToCharsOf(char* first, char* last, T v) {
    char text[400];  // the exact digits of the largest double's integer part fit
    int length = 0;
    const char* sign = std::signbit(v) ? "-" : "";
    const T magnitude = std::fabs(v);
    if (std::isnan(v)) {
        length = std::snprintf(text, sizeof text, "%snan", sign);
    } else if (std::isinf(v)) {
        length = std::snprintf(text, sizeof text, "%sinf", sign);
    } else if (magnitude == 0) {
        length = std::snprintf(text, sizeof text, "%s0", sign);
    } else {
        const Decimal d = shortestDecimal(magnitude);
        const int p = d.count, e = d.exponent;
        const int scientificLength = p + (p > 1 ? 1 : 0) + 2 + (e >= 100 || e <= -100 ? 3 : 2);
        const int fixedLength = e >= p - 1 ? e + 1 : (e >= 0 ? p + 1 : p + 1 - e);
        if (fixedLength > scientificLength) {
            length = std::snprintf(text, sizeof text, "%s%c%s%.*se%c%02d", sign, d.digits[0],
                                   p > 1 ? "." : "", p - 1, d.digits + 1, e < 0 ? '-' : '+',
                                   e < 0 ? -e : e);
        } else if (e >= p - 1) {
            // An integer: to_chars prints its exact digits, as printf does.
            length =
                std::snprintf(text, sizeof text, "%s%.0f", sign, static_cast<double>(magnitude));
        } else if (e >= 0) {
            length = std::snprintf(text, sizeof text, "%s%.*s.%.*s", sign, e + 1, d.digits,
                                   p - e - 1, d.digits + e + 1);
        } else {
            const std::string zeros(static_cast<std::size_t>(-e - 1), '0');
            length =
                std::snprintf(text, sizeof text, "%s0.%s%.*s", sign, zeros.c_str(), p, d.digits);
        }
    }
    if (last - first < length) return {last, std::errc::value_too_large};
    std::memcpy(first, text, static_cast<std::size_t>(length));
    return {first + length, std::errc()};
}

bool startsWithIgnoringCase(const char* first, const char* last, const char* word) {
    for (; *word; ++word, ++first)
        if (first == last || lowerAscii(*first) != *word) return false;
    return true;
}

// The end of the longest prefix that from_chars' general format takes as a number, or first.
const char* scanNumber(const char* first, const char* last, bool& nonZeroDigit, bool& special) {
    const char* p = first;
    if (p != last && *p == '-') ++p;
    nonZeroDigit = false;
    special = false;
    if (startsWithIgnoringCase(p, last, "inf")) {
        special = true;
        return startsWithIgnoringCase(p, last, "infinity") ? p + 8 : p + 3;
    }
    if (startsWithIgnoringCase(p, last, "nan")) {
        special = true;
        p += 3;
        // "nan(chars)" with letters, digits and underscores.
        const char* q = p;
        if (q != last && *q == '(') {
            ++q;
            while (q != last && (std::isalnum(static_cast<unsigned char>(*q)) || *q == '_')) ++q;
            if (q != last && *q == ')') return q + 1;
        }
        return p;
    }
    int digits = 0;
    for (; p != last && *p >= '0' && *p <= '9'; ++p, ++digits) nonZeroDigit |= *p != '0';
    if (p != last && *p == '.') {
        ++p;
        for (; p != last && *p >= '0' && *p <= '9'; ++p, ++digits) nonZeroDigit |= *p != '0';
    }
    if (digits == 0) return first;
    if (p != last && (*p == 'e' || *p == 'E')) {
        const char* q = p + 1;
        if (q != last && (*q == '+' || *q == '-')) ++q;
        if (q != last && *q >= '0' && *q <= '9') {
            while (q != last && *q >= '0' && *q <= '9') ++q;
            p = q;
        }
    }
    return p;
}

template <class T>
std::from_chars_result portableFromCharsOf(const char* first, const char* last, T& value) {
    bool nonZeroDigit = false, special = false;
    const char* end = scanNumber(first, last, nonZeroDigit, special);
    if (end == first) return {first, std::errc::invalid_argument};
    // strtod reads a NUL-terminated copy, in the "C" locale the library runs in.
    std::string copy(first, end);
    const T parsed = readBack<T>(copy.c_str());
    // Too large becomes infinity and too small zero; from_chars leaves value as it was then.
    if (!special && (std::isinf(parsed) || (parsed == 0 && nonZeroDigit)))
        return {end, std::errc::result_out_of_range};
    value = parsed;
    return {end, std::errc()};
}

}  // namespace

std::to_chars_result portableToChars(char* first, char* last, float v) {
    return portableToCharsOf(first, last, v);
}
std::to_chars_result portableToChars(char* first, char* last, double v) {
    return portableToCharsOf(first, last, v);
}
std::from_chars_result portableFromChars(const char* first, const char* last, float& value) {
    return portableFromCharsOf(first, last, value);
}
std::from_chars_result portableFromChars(const char* first, const char* last, double& value) {
    return portableFromCharsOf(first, last, value);
}

}  // namespace detail

std::to_chars_result floatToChars(char* first, char* last, float v) {
#if defined(SHADELAB_PORTABLE_TO_CHARS)
    return detail::portableToChars(first, last, v);
#else
    return std::to_chars(first, last, v);
#endif
}
std::to_chars_result floatToChars(char* first, char* last, double v) {
#if defined(SHADELAB_PORTABLE_TO_CHARS)
    return detail::portableToChars(first, last, v);
#else
    return std::to_chars(first, last, v);
#endif
}
std::from_chars_result floatFromChars(const char* first, const char* last, float& value) {
#if defined(SHADELAB_PORTABLE_FROM_CHARS)
    return detail::portableFromChars(first, last, value);
#else
    return std::from_chars(first, last, value);
#endif
}
std::from_chars_result floatFromChars(const char* first, const char* last, double& value) {
#if defined(SHADELAB_PORTABLE_FROM_CHARS)
    return detail::portableFromChars(first, last, value);
#else
    return std::from_chars(first, last, value);
#endif
}

std::optional<float> parseFloat(std::string_view text) {
    text = stripPlus(text);
    if (text.empty()) return std::nullopt;
    float value = 0.0f;
    const char* end = text.data() + text.size();
    auto [ptr, ec] = floatFromChars(text.data(), end, value);
    if (ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
    return value;
}

std::optional<long long> parseInteger(std::string_view text) {
    text = stripPlus(text);
    if (text.empty()) return std::nullopt;
    long long value = 0;
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec != std::errc() || ptr != end) return std::nullopt;
    return value;
}

std::vector<std::string_view> splitList(std::string_view text, char separator) {
    std::vector<std::string_view> pieces;
    std::size_t start = 0;
    while (true) {
        std::size_t at = text.find(separator, start);
        if (at == std::string_view::npos) {
            pieces.push_back(text.substr(start));
            return pieces;
        }
        pieces.push_back(text.substr(start, at - start));
        start = at + 1;
    }
}

std::optional<Vec3> parseVec3(std::string_view text) {
    std::vector<std::string_view> pieces = splitList(text, ',');
    if (pieces.size() != 3) return std::nullopt;
    Vec3 v;
    for (int i = 0; i < 3; ++i) {
        std::optional<float> component = parseFloat(trimSpaces(pieces[i]));
        if (!component) return std::nullopt;
        v[i] = *component;
    }
    return v;
}

std::optional<Vec3> parseVec3OrGrey(std::string_view text) {
    if (text.find(',') == std::string_view::npos) {
        std::optional<float> grey = parseFloat(trimSpaces(text));
        if (!grey) return std::nullopt;
        return Vec3(*grey);
    }
    return parseVec3(text);
}

std::string formatDouble(double v) {
    char buffer[64];  // holds any double's shortest form, so to_chars cannot fail
    auto [end, ec] = floatToChars(buffer, buffer + sizeof buffer, v);
    (void)ec;
    return std::string(buffer, end);
}

std::string formatFloat(float v) {
    if (v == 0.0f && std::signbit(v)) return "-0.0";  // "-0" would read back as the integer 0
    char buffer[64];
    auto [end, ec] = floatToChars(buffer, buffer + sizeof buffer, v);
    std::string text(buffer, end);
    if (ec != std::errc() || !std::isfinite(v)) return text;
    // The shortest float form is guaranteed to read back as v through a float parser. TOML
    // readers parse a double and then we round it to float; that double rounding can in
    // principle land on the other float when the decimal lies extremely close to a midpoint
    // between two floats, so check and fall back to the exact double spelling of v.
    double reread = 0.0;
    floatFromChars(text.data(), text.data() + text.size(), reread);
    if (static_cast<float>(reread) == v) return text;
    auto [wideEnd, wideEc] = floatToChars(buffer, buffer + sizeof buffer, static_cast<double>(v));
    (void)wideEc;
    return std::string(buffer, wideEnd);
}

std::string formatVec3(Vec3 v) {
    return formatFloat(v.x) + "," + formatFloat(v.y) + "," + formatFloat(v.z);
}

int editDistance(std::string_view a, std::string_view b) {
    // Three rows of the dynamic programme suffice: the transposition step looks two rows back.
    const std::size_t n = b.size();
    std::vector<int> previous2(n + 1), previous(n + 1), current(n + 1);
    for (std::size_t j = 0; j <= n; ++j) previous[j] = static_cast<int>(j);
    for (std::size_t i = 1; i <= a.size(); ++i) {
        current[0] = static_cast<int>(i);
        for (std::size_t j = 1; j <= n; ++j) {
            char ca = lowerAscii(a[i - 1]), cb = lowerAscii(b[j - 1]);
            int cost = ca == cb ? 0 : 1;
            int best = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
            if (i > 1 && j > 1 && ca == lowerAscii(b[j - 2]) && lowerAscii(a[i - 2]) == cb)
                best = std::min(best, previous2[j - 2] + 1);
            current[j] = best;
        }
        std::swap(previous2, previous);
        std::swap(previous, current);
    }
    return previous[n];
}

std::string nearestName(std::string_view name, std::span<const std::string_view> candidates) {
    std::string_view best;
    int bestDistance = std::numeric_limits<int>::max();
    for (std::string_view candidate : candidates) {
        std::size_t allowed = std::max<std::size_t>(1, std::max(name.size(), candidate.size()) / 3);
        // The distance is at least the difference in length: a key of megabytes is no typo,
        // and the edit distance's work grows with the product of the two lengths.
        std::size_t longer = std::max(name.size(), candidate.size());
        std::size_t shorter = std::min(name.size(), candidate.size());
        if (longer - shorter > allowed) continue;
        int distance = editDistance(name, candidate);
        if (distance <= static_cast<int>(allowed) && distance < bestDistance) {
            best = candidate;
            bestDistance = distance;
        }
    }
    return std::string(best);
}

std::string suggestion(std::string_view name, std::span<const std::string_view> candidates,
                       std::string_view prefix) {
    std::string nearest = nearestName(name, candidates);
    if (nearest.empty()) return "";
    return " (did you mean '" + std::string(prefix) + nearest + "'?)";
}

std::string jsonString(std::string_view text) {
    std::string out = "\"";
    for (char c : text) {
        switch (c) {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\t':
                out += "\\t";
                break;
            default:
                if (static_cast<unsigned char>(c) < 0x20) {
                    static constexpr char kHex[] = "0123456789abcdef";
                    out += "\\u00";
                    out += kHex[(c >> 4) & 0xf];
                    out += kHex[c & 0xf];
                } else {
                    out += c;
                }
        }
    }
    return out + "\"";
}

}  // namespace shadelab
