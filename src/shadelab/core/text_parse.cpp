// Number, vector and name parsing shared by the command line and the scene file (text_parse.h).
#include "shadelab/core/text_parse.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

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

std::optional<float> parseFloat(std::string_view text) {
    text = stripPlus(text);
    if (text.empty()) return std::nullopt;
    float value = 0.0f;
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, value);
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
    auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    (void)ec;
    return std::string(buffer, end);
}

std::string formatFloat(float v) {
    if (v == 0.0f && std::signbit(v)) return "-0.0";  // "-0" would read back as the integer 0
    char buffer[64];
    auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    std::string text(buffer, end);
    if (ec != std::errc() || !std::isfinite(v)) return text;
    // The shortest float form is guaranteed to read back as v through a float parser. TOML
    // readers parse a double and then we round it to float; that double rounding can in
    // principle land on the other float when the decimal lies extremely close to a midpoint
    // between two floats, so check and fall back to the exact double spelling of v.
    double reread = 0.0;
    std::from_chars(text.data(), text.data() + text.size(), reread);
    if (static_cast<float>(reread) == v) return text;
    auto [wideEnd, wideEc] = std::to_chars(buffer, buffer + sizeof buffer, static_cast<double>(v));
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

}  // namespace shadelab
