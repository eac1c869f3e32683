// Parsing and printing of the small text values that the command line and the scene file share
// (numbers, "X,Y,Z" vectors, grey-or-RGB colours), and the "did you mean" suggestion for a
// mistyped name, so that both front ends accept the same spellings and word their errors alike.
#pragma once

#include <charconv>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "shadelab/core/vec_math.h"

namespace shadelab {

// A finite float spelled as the whole of text: "1", "-0.5", "+2", ".5", "1e-3". Leading or
// trailing spaces, nan, inf and values beyond the float range give nullopt.
std::optional<float> parseFloat(std::string_view text);

// A whole number (optional sign, decimal digits only) that fits a long long; nullopt otherwise.
std::optional<long long> parseInteger(std::string_view text);

// "X,Y,Z": three parseFloat numbers separated by commas, spaces allowed around the commas.
std::optional<Vec3> parseVec3(std::string_view text);

// "R,G,B" as parseVec3, or a single number V meaning the grey (V, V, V).
std::optional<Vec3> parseVec3OrGrey(std::string_view text);

// text cut at every separator; empty pieces are kept so that "a,,b" can be refused.
std::vector<std::string_view> splitList(std::string_view text, char separator);

// The shortest decimal that reads back (as a float, or as a double rounded to float, the way
// TOML readers do) as exactly v: std::to_chars' shortest form, widened only in the rare case
// where going through a double would round differently. Negative zero prints as "-0.0".
std::string formatFloat(float v);

// The shortest decimal that reads back as exactly v (std::to_chars' shortest form): "0.1",
// "255", "1e+300", "nan", "inf".
std::string formatDouble(double v);

// text as a quoted JSON string: '"', '\\' and the control characters escaped, other bytes as
// they are (the JSON the library writes by hand: explanations, the web module's tables).
std::string jsonString(std::string_view text);

// std::to_chars(first, last, v) (the shortest form) and std::from_chars(first, last, v) (the
// general format) of a float or double: the one way the library prints and reads them, so that
// standard libraries without them (Emscripten's libc++ 13) get the same text and values from
// the portable versions below.
std::to_chars_result floatToChars(char* first, char* last, float v);
std::to_chars_result floatToChars(char* first, char* last, double v);
std::from_chars_result floatFromChars(const char* first, const char* last, float& value);
std::from_chars_result floatFromChars(const char* first, const char* last, double& value);

namespace detail {
// The portable versions, built everywhere so that the tests compare them with std's: the
// shortest digits that read back by strtod/strtof (the correctly rounded ones, else their
// neighbour), in fixed or scientific form as to_chars chooses; from_chars' grammar scanned here
// and the number converted by strtod/strtof.
std::to_chars_result portableToChars(char* first, char* last, float v);
std::to_chars_result portableToChars(char* first, char* last, double v);
std::from_chars_result portableFromChars(const char* first, const char* last, float& value);
std::from_chars_result portableFromChars(const char* first, const char* last, double& value);
}  // namespace detail

// "X,Y,Z" with formatFloat.
std::string formatVec3(Vec3 v);

// Optimal string alignment distance, ignoring ASCII case: inserting, deleting or substituting
// a character, or swapping two neighbours, each cost 1 ("shinyness" -> "shininess" is 1).
int editDistance(std::string_view a, std::string_view b);

// The candidate nearest to name when it is close enough to be a plausible typo (at most a third
// of the longer word's characters differ, and always allowing one), else an empty string.
// Ties go to the earlier candidate.
std::string nearestName(std::string_view name, std::span<const std::string_view> candidates);

// " (did you mean 'X'?)" for nearestName, or "" when no candidate is close; appended to errors.
// prefix is put in front of the suggested name (e.g. "--" for options).
std::string suggestion(std::string_view name, std::span<const std::string_view> candidates,
                       std::string_view prefix = "");

}  // namespace shadelab
