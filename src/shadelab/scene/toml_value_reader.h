// Reading one typed value from a parsed TOML document, for the scene-file reader
// (scene_reader.cpp): numbers with their rule, colours, vectors, names, the parameter table's
// types, each failure an Error(Input) "PATH:LINE:COLUMN: 'key' in [table] must be ...". Included
// only by the reader, as toml++ is slow to compile.
#pragma once

#include <toml++/toml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "shadelab/core/error.h"
#include "shadelab/core/text_parse.h"
#include "shadelab/scene/parameter_table.h"
#include "shadelab/scene/scene_schema.h"

namespace shadelab::detail {

inline std::string_view typeName(toml::node_type type) {
    switch (type) {
        case toml::node_type::table:
            return "a table";
        case toml::node_type::array:
            return "an array";
        case toml::node_type::string:
            return "a string";
        case toml::node_type::integer:
            return "an integer";
        case toml::node_type::floating_point:
            return "a float";
        case toml::node_type::boolean:
            return "a boolean";
        case toml::node_type::date:
            return "a date";
        case toml::node_type::time:
            return "a time";
        case toml::node_type::date_time:
            return "a date-time";
        case toml::node_type::none:
            break;
    }
    return "nothing";
}

// A key or string from the file (or a toml++ message, which quotes the character it stopped at
// as it is) as it may appear inside a one-line message: cut to maxShown characters, with control
// characters (a quoted key may hold "\n") written as \xNN.
inline std::string shown(std::string_view text, std::size_t maxShown = 40) {
    std::string out;
    for (std::size_t i = 0; i < text.size() && i < maxShown; ++i) {
        auto c = static_cast<unsigned char>(text[i]);
        if (c < 0x20 || c == 0x7f) {
            char buffer[8];
            std::snprintf(buffer, sizeof buffer, "\\x%02x", c);
            out += buffer;
        } else {
            out += static_cast<char>(c);
        }
    }
    if (text.size() > maxShown) out += "...";
    return out;
}

inline bool isEarlier(const toml::source_position& a, const toml::source_position& b) {
    return a.line < b.line || (a.line == b.line && a.column < b.column);
}

// Where a value sits, for messages: its key and the table it is in ("" for the top level).
struct Field {
    std::string_view key;
    std::string_view table;

    std::string name() const {
        std::string text = "'" + std::string(key) + "'";
        if (!table.empty()) text += " in " + std::string(table);
        return text;
    }
};

// The values of one file: path names it in every message.
class TomlValueReader {
public:
    explicit TomlValueReader(const std::string& path) : path_(path) {}

    [[noreturn]] void fail(const toml::source_region& where, const std::string& message,
                           ErrorKind kind = ErrorKind::Input) const {
        throw Error(kind, place(where) + ": " + message);
    }

    // A relative path in a scene file is relative to the scene file's folder, wherever the
    // command runs, so that a scene, its meshes and its outputs move together.
    std::string relativeToThisFile(const std::string& path) const {
        std::filesystem::path given(path);
        std::filesystem::path folder = std::filesystem::path(path_).parent_path();
        if (given.is_absolute() || folder.empty()) return path;
        return (folder / given).lexically_normal().string();
    }

    // "path:line:column" of a place in the file (line and column when known).
    std::string place(const toml::source_region& where) const {
        std::string text = path_;
        if (where.begin.line > 0) {
            text += ":" + std::to_string(where.begin.line);
            if (where.begin.column > 0) text += ":" + std::to_string(where.begin.column);
        }
        return text;
    }

protected:
    const std::string& path_;

    // --- values ---------------------------------------------------------------------------

    [[noreturn]] void failType(const toml::node& node, const Field& field,
                               std::string_view expected) const {
        fail(node.source(), field.name() + " must be " + std::string(expected) + ", got " +
                                std::string(typeName(node.type())));
    }

    const toml::table& tableOf(const toml::node& node, const Field& field) const {
        if (const toml::table* table = node.as_table()) return *table;
        failType(node, field, "a table ([" + std::string(field.key) + "])");
    }

    // [[name]] entries: an array of tables. A single [name] table is the likely mistake.
    std::vector<const toml::table*> tablesOf(const toml::node& node, std::string_view name) const {
        std::string header = "[[" + std::string(name) + "]]";
        const toml::array* array = node.as_array();
        if (!array) {
            fail(node.source(), "'" + std::string(name) + "' must be " + header +
                                    " tables (an array of tables), got " +
                                    std::string(typeName(node.type())) + "; write " + header);
        }
        std::vector<const toml::table*> tables;
        for (const toml::node& element : *array) {
            const toml::table* table = element.as_table();
            if (!table) {
                fail(element.source(), "'" + std::string(name) + "' must be " + header +
                                           " tables, got an array holding " +
                                           std::string(typeName(element.type())));
            }
            tables.push_back(table);
        }
        return tables;
    }

    static std::optional<double> numberOf(const toml::node& node) {
        if (const auto* integer = node.as_integer()) return static_cast<double>(integer->get());
        if (const auto* real = node.as_floating_point()) return real->get();
        return std::nullopt;
    }

    static std::string valueText(const toml::node& node) {
        if (const auto* integer = node.as_integer()) return std::to_string(integer->get());
        if (const auto* real = node.as_floating_point()) return formatDouble(real->get());
        if (const auto* text = node.as_string()) return "'" + shown(text->get()) + "'";
        return std::string(typeName(node.type()));
    }

    float readFloat(const toml::node& node, const Field& field,
                    const NumberRule& rule = NumberRule{}) const {
        std::optional<double> number = numberOf(node);
        if (!number) failType(node, field, "a number");
        float value = static_cast<float>(*number);
        if (!std::isfinite(value))
            fail(node.source(), field.name() +
                                    " must be a finite number within the float range, "
                                    "got " +
                                    valueText(node));
        std::string violation = ruleViolation(static_cast<double>(value), rule);
        if (!violation.empty())
            fail(node.source(), field.name() + " " + violation + ", got " + valueText(node));
        return value;
    }

    int readInt(const toml::node& node, const Field& field, const NumberRule& rule) const {
        std::optional<double> number = numberOf(node);
        // A float with a whole value (ssaa = 2.0) means what it says; 2.5 does not.
        if (!number || *number != std::floor(*number)) failType(node, field, "a whole number");
        std::string violation = ruleViolation(*number, rule);
        if (!violation.empty())
            fail(node.source(), field.name() + " " + violation + ", got " + valueText(node));
        return static_cast<int>(*number);
    }

    bool readBool(const toml::node& node, const Field& field) const {
        if (const auto* value = node.as_boolean()) return value->get();
        failType(node, field, "true or false");
    }

    std::string readString(const toml::node& node, const Field& field) const {
        const auto* value = node.as_string();
        if (!value) failType(node, field, "a string");
        if (value->get().empty()) fail(node.source(), field.name() + " must not be empty");
        return value->get();
    }

    std::string_view readChoice(const toml::node& node, const Field& field,
                                std::span<const std::string_view> choices) const {
        std::string names = choiceList({choices.begin(), choices.end()});
        const auto* value = node.as_string();
        if (!value) failType(node, field, "a string: " + names);
        for (std::string_view choice : choices)
            if (choice == value->get()) return choice;
        fail(node.source(), field.name() + " must be " + names + ", got '" + shown(value->get()) +
                                "'" + suggestion(value->get(), choices));
    }

    // The numbers of an array of exactly count numbers, each finite as a float.
    std::vector<float> readNumbers(const toml::node& node, const Field& field, std::size_t count,
                                   std::string_view shape) const {
        const toml::array* array = node.as_array();
        if (!array) failType(node, field, shape);
        if (array->size() != count)
            fail(node.source(), field.name() + " must be " + std::string(shape) + ", got " +
                                    std::to_string(array->size()) + " values");
        std::vector<float> values;
        for (const toml::node& element : *array) values.push_back(readFloat(element, field));
        return values;
    }

    Vec3 readVec3(const toml::node& node, const Field& field) const {
        std::vector<float> v = readNumbers(node, field, 3, "an array of 3 numbers [x, y, z]");
        return {v[0], v[1], v[2]};
    }

    // A colour or light intensity: [r, g, b] or one grey number; never negative.
    Vec3 readColour(const toml::node& node, const Field& field) const {
        Vec3 colour;
        if (node.is_number()) {
            colour = Vec3(readFloat(node, field));
        } else if (node.is_array()) {
            std::vector<float> v = readNumbers(node, field, 3, "[r, g, b] or a single number");
            colour = {v[0], v[1], v[2]};
        } else {
            failType(node, field, "[r, g, b] or a single number");
        }
        std::string violation = colourViolation(colour);
        if (!violation.empty()) fail(node.source(), field.name() + " " + violation);
        return colour;
    }

    // A colour with opacity: what readColour reads (opaque), or [r, g, b, a] with a from
    // 0 to 1.
    ColourAlpha readColourAlpha(const toml::node& node, const Field& field) const {
        const toml::array* array = node.as_array();
        if (!array || array->size() != 4) return {readColour(node, field), 1.0f};
        std::vector<float> v = readNumbers(node, field, 4, "[r, g, b, a]");
        ColourAlpha value{{v[0], v[1], v[2]}, v[3]};
        std::string violation = colourViolation(value.colour);
        if (violation.empty() && !(value.alpha >= 0.0f && value.alpha <= 1.0f))
            violation = "must have an opacity a from 0 to 1";
        if (!violation.empty()) fail(node.source(), field.name() + " " + violation);
        return value;
    }

    // The value of parameter at node, by its type and rule; field names it in messages.
    ParamValue readValue(const toml::node& node, const Parameter& parameter,
                         const Field& field) const {
        switch (parameter.type) {
            case ParamType::Number:
                return readFloat(node, field, parameter.rule);
            case ParamType::WholeNumber:
                return readInt(node, field, parameter.rule);
            case ParamType::Choice:
                return readChoice(node, field, parameter.choices);
            case ParamType::OnOff:
                return readBool(node, field);
            case ParamType::Colour:
                return readColour(node, field);
            case ParamType::ColourAlpha:
                return readColourAlpha(node, field);
            case ParamType::Path:
                return FilePath{relativeToThisFile(readString(node, field))};
            case ParamType::Vector:
                return readVec3(node, field);
            case ParamType::Direction: {
                Vec3 direction = readVec3(node, field);
                std::string violation = directionViolation(direction);
                if (!violation.empty()) fail(node.source(), field.name() + " " + violation);
                return direction;
            }
            case ParamType::Attenuation: {
                Vec3 attenuation = readVec3(node, field);
                std::string violation = attenuationViolation(attenuation);
                if (!violation.empty())
                    fail(node.source(), field.name() + " " + violation + ", got [" +
                                            formatVec3(attenuation) + "]");
                return attenuation;
            }
            case ParamType::Size: {
                const toml::array* array = node.as_array();
                if (!array || array->size() != 2)
                    fail(node.source(), field.name() + " must be [width, height]");
                return ImageSize{readInt(*array->get(0), field, parameter.rule),
                                 readInt(*array->get(1), field, parameter.rule)};
            }
            case ParamType::Terms:
                return readTerms(node, field);
            case ParamType::Light:
                break;
        }
        fail(node.source(), field.name() + " cannot be read here");
    }

    TermMask readTerms(const toml::node& node, const Field& field) const {
        const toml::array* array = node.as_array();
        if (!array) failType(node, field, "an array of term names");
        TermMask terms{false, false, false, false};
        std::vector<std::string_view> names(kTermNames.begin(), kTermNames.end());
        for (const toml::node& element : *array) {
            const auto* name = element.as_string();
            if (!name) failType(element, field, "an array of strings");
            if (!enableTerm(terms, name->get()))
                fail(element.source(), field.name() + " lists '" + shown(name->get()) +
                                           "', which is not " + choiceList(names) +
                                           suggestion(name->get(), kTermNames));
        }
        return terms;
    }
};

// The text of a TOML file (kind names it in messages: "scene", "sweep"), read with
// kMaxSceneFileBytes in force: a file over it is Error(Limit) before it is read, and a pipe or
// device is read no further than the limit. Error(Input) for a folder or an unreadable file.
std::string readTomlFile(const std::string& path, std::string_view kind);

// The table of a TOML text: UTF-16 refused, a UTF-8 byte-order mark skipped, pre-scanned
// (scene_prescan.h), and a syntax error reported through reader's fail, at its place.
toml::table parseTomlText(std::string_view text, const TomlValueReader& reader,
                          const std::string& pathForMessages);

}  // namespace shadelab::detail
