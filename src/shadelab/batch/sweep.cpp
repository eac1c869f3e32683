// Reading a sweep file and expanding it lazily: loadSweep reads, checks and resolves everything
// once (the options' values, the meshes' globs, the template, every output name); SweepJobs then
// computes job i from its coordinates on the axes alone, so a sweep of any length costs memory
// only for its axes.
#include "shadelab/batch/sweep.h"

#include <fnmatch.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string_view>
#include <utility>

#include "shadelab/core/error.h"
#include "shadelab/core/text_parse.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/scene/light_settings.h"
#include "shadelab/scene/parameter_table.h"
#include "shadelab/scene/scene_file.h"
#include "shadelab/scene/toml_value_reader.h"

namespace shadelab {

namespace {

namespace fs = std::filesystem;

using detail::Field;
using detail::isEarlier;
using detail::shown;

// The expansion checks every output name at load, so the count is bounded to keep that quick.
constexpr std::size_t kMaxSweepJobs = 1'000'000;
constexpr int kMaxTurntableFrames = 3600;

constexpr std::array<std::string_view, 11> kTopLevelKeys{
    "scene",     "mesh",    "output", "depth", "normal", "object-id",
    "object_id", "options", "views",  "sweep", "sheet"};
// The data images (issue 8), named by templates as the image is.
constexpr std::array<std::string_view, 3> kDataOutputKeys{"depth", "normal", "object-id"};
constexpr std::array<std::string_view, 3> kValueTableKeys{"value", "label", "options"};

// The entries of a table in the order they are written (toml++ keeps tables sorted by key).
std::vector<std::pair<const toml::key*, const toml::node*>> inFileOrder(const toml::table& table) {
    std::vector<std::pair<const toml::key*, const toml::node*>> entries;
    for (auto&& [key, node] : table) entries.emplace_back(&key, &node);
    std::stable_sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
        return isEarlier(a.first->source().begin, b.first->source().begin);
    });
    return entries;
}

// The flags of the parameter table without their dashes, for "did you mean".
std::vector<std::string_view> optionNames() {
    std::vector<std::string_view> names;
    for (const Parameter& parameter : parameterTable())
        if (!parameter.flag.empty()) names.push_back(parameter.flag.substr(2));
    return names;
}

bool isDataOutput(const Parameter& parameter) { return parameter.type == ParamType::Path; }

// A template's pieces: literal text, or a field replaced by each job's value.
struct TemplatePart {
    std::string literal;
    std::string field;  // empty for literal text
    int width = 0;      // {index:04}: zero-padded to this many digits
    std::size_t axis = 0;
};

// FNV-1a: the duplicate check keeps 64-bit hashes of the names, not the names.
void hashText(std::string_view text, std::uint64_t& hash) {
    for (unsigned char c : text) hash = (hash ^ c) * 0x100000001b3ull;
}

// The value text as a file-name part: a '/' would start a folder the template did not ask for.
std::string asNamePart(std::string text) {
    std::replace(text.begin(), text.end(), '/', '_');
    return text;
}

// {mesh_path}: the mesh's path relative to the sweep file's folder, without its extension, its
// folders kept (meshes of one name in several folders, as data sets hold them); a primitive's
// text as {mesh}.
std::string meshPathText(const Sweep& sweep, const SweepValue& value) {
    const std::string& mesh = value.options.front().second;
    if (isPrimitiveSpec(mesh)) return value.text;
    fs::path path(mesh);
    path.replace_extension();
    fs::path folder = fs::path(sweep.baseDir).lexically_normal();
    if (!sweep.baseDir.empty() && path.is_absolute() == folder.is_absolute())
        path = path.lexically_relative(folder);
    return path.string();
}

class SweepReader : public detail::TomlValueReader {
public:
    explicit SweepReader(const std::string& path) : TomlValueReader(path) {}

    Sweep read(const toml::table& root) {
        checkTopLevelKeys(root);
        Sweep sweep;
        sweep.path = path_;
        sweep.baseDir = fs::path(path_).parent_path().string();
        if (const toml::node* node = root.get("scene")) {
            sweep.baseArgs.push_back("--scene=" +
                                     relativeToThisFile(readName(*node, {"scene", ""})));
        }
        if (const toml::node* node = root.get("mesh")) sweep.axes.push_back(readMeshes(*node));
        if (const toml::node* node = root.get("options")) {
            const toml::table& table = tableOf(*node, {"options", ""});
            for (const auto& [key, value] : inFileOrder(table)) {
                for (const auto& [flag, text] : optionValues(*key, *value, "[options]")) {
                    sweep.baseArgs.push_back("--" + flag + "=" + text);
                    fixedKeys_.emplace_back(flag, key);
                }
            }
        }
        if (const toml::node* node = root.get("views"))
            readAxes(tableOf(*node, {"views", ""}), "[views]", sweep.axes);
        if (const toml::node* node = root.get("sweep"))
            readAxes(tableOf(*node, {"sweep", ""}), "[sweep]", sweep.axes);
        if (const toml::node* node = root.get("sheet")) sweep.sheet = tableOf(*node, {"sheet", ""});
        const toml::node* output = root.get("output");
        if (output) {
            sweep.outputTemplate = readString(*output, {"output", ""});
        } else if (!sweep.sheet) {
            throw Error(ErrorKind::Input,
                        path_ +
                            ": a sweep needs 'output', the name template of its images (such as "
                            "\"{mesh}/{azimuth}.png\"), or a [sheet]");
        }
        checkJobCount(root, sweep);
        std::vector<std::pair<std::string_view, const toml::node*>> templates;
        if (output) templates.emplace_back("output", output);
        for (std::string_view key : kDataOutputKeys) {
            const toml::node* node = root.get(key);
            if (!node && key == "object-id") node = root.get("object_id");
            if (!node) continue;
            sweep.dataTemplates.emplace_back(key, readString(*node, {key, ""}));
            templates.emplace_back(key, node);
        }
        checkOutputs(templates, sweep);
        return sweep;
    }

private:
    // Options set by [options], for refusing an axis over the same option.
    std::vector<std::pair<std::string, const toml::key*>> fixedKeys_;

    void checkTopLevelKeys(const toml::table& root) const {
        const toml::key* first = nullptr;
        for (auto&& [key, node] : root) {
            (void)node;
            if (std::find(kTopLevelKeys.begin(), kTopLevelKeys.end(), key.str()) !=
                kTopLevelKeys.end())
                continue;
            if (!first || isEarlier(key.source().begin, first->source().begin)) first = &key;
        }
        if (!first) return;
        bool table = root.get(first->str())->is_table();
        std::string open = table ? "[" : "'", close = table ? "]" : "'";
        std::string message = "unknown " + std::string(table ? "table " : "key ") + open +
                              shown(first->str()) + close + " in a sweep";
        std::string nearest = nearestName(first->str(), kTopLevelKeys);
        if (!nearest.empty()) {
            bool nearestTable = nearest == "options" || nearest == "views" || nearest == "sweep" ||
                                nearest == "sheet";
            message += nearestTable ? " (did you mean [" + nearest + "]?)"
                                    : " (did you mean '" + nearest + "'?)";
        } else if (const Parameter* parameter = findParameterByFlag("--" + flagName(first->str()));
                   parameter && !table) {
            message += " (options go in [options], or in [sweep] to vary them)";
        }
        fail(first->source(), message);
    }

    // A file name or label: a string, not empty, without the NUL that no file name holds.
    std::string readName(const toml::node& node, const Field& field) const {
        std::string text = readString(node, field);
        if (text.find('\0') != std::string::npos)
            fail(node.source(), field.name() + " holds a NUL character");
        return text;
    }

    static std::string flagName(std::string_view key) {
        std::string name(key);
        std::replace(name.begin(), name.end(), '_', '-');
        return name;
    }

    // The row of an option key ("two_sided" and "two-sided" alike); an error at the key for a
    // key that is not a render option or that a sweep gives elsewhere.
    const Parameter& optionOf(const toml::key& key, std::string_view tableName) const {
        std::string name = flagName(key.str());
        if (name == "mesh" || name == "scene")
            fail(key.source(), "'" + name + "' in " + std::string(tableName) + ": give the " +
                                   name + " at the top of the sweep file");
        if (name == "output" || name == "o")
            fail(key.source(), "'" + name + "' in " + std::string(tableName) +
                                   ": the output name template is the top-level 'output'");
        const Parameter* parameter = findParameterByFlag("--" + name);
        if (!parameter) {
            std::vector<std::string_view> names = optionNames();
            fail(key.source(), "unknown option '" + shown(key.str()) + "' in " +
                                   std::string(tableName) + suggestion(name, names));
        }
        if (isDataOutput(*parameter))
            fail(key.source(), "'" + name + "' in " + std::string(tableName) +
                                   ": a data image is named by a template, as 'output' is: give "
                                   "it at the top of the sweep file");
        return *parameter;
    }

    // --- values as the command line's text ---------------------------------------------

    // A scalar as the CLI's text: integers in decimal, other numbers as the shortest text that
    // reads back to the same double, booleans as on/off (the JSON jobs' rules).
    std::string scalarText(const toml::node& node, const Field& field) const {
        if (const auto* text = node.as_string()) {
            // A command-line argument cannot hold one.
            if (text->get().find('\0') != std::string::npos)
                fail(node.source(), field.name() + " holds a NUL character");
            return text->get();
        }
        if (const auto* integer = node.as_integer()) return std::to_string(integer->get());
        if (const auto* real = node.as_floating_point()) return formatDouble(real->get());
        if (const auto* flag = node.as_boolean()) return flag->get() ? "on" : "off";
        failType(node, field, "a string, a number or a boolean");
    }

    // A value as the CLI's text: a scalar, or an array of scalars joined by ',' (a size as WxH).
    std::string valueText(const toml::node& node, const Parameter& parameter,
                          const Field& field) const {
        const toml::array* array = node.as_array();
        if (!array) return scalarText(node, field);
        std::string separator = parameter.type == ParamType::Size ? "x" : ",";
        if (parameter.type == ParamType::Size && array->size() != 2)
            fail(node.source(), field.name() + " must be [width, height]");
        std::string text;
        for (const toml::node& element : *array) {
            if (element.is_array() || element.is_table())
                failType(element, field, "a value or an array of values (not nested)");
            text += (text.empty() ? "" : separator) + scalarText(element, field);
        }
        return text;
    }

    // One light: its text "position=1,2,3 type=spot", or a table of the same keys.
    std::string lightText(const toml::node& node, const Field& field) const {
        if (node.is_string()) return scalarText(node, field);
        const toml::table* table = node.as_table();
        if (!table)
            failType(node, field, "a light: \"position=X,Y,Z ...\" or { position = [x, y, z] }");
        std::string text;
        for (const auto& [key, value] : inFileOrder(*table)) {
            const Parameter* parameter = findParameter("light", key->str());
            if (!parameter) {
                std::vector<std::string_view> keys;
                for (const Parameter* row : parametersOfTable("light")) keys.push_back(row->key);
                fail(key->source(), "unknown light key '" + shown(key->str()) + "' in " +
                                        field.name() + suggestion(key->str(), keys));
            }
            text += (text.empty() ? "" : " ") + std::string(key->str()) + "=" +
                    valueText(*value, *parameter, field);
        }
        return text;
    }

    // Checks a value's text as the command line reads it, so that a mistake is reported at its
    // line once, not by every job.
    void checkText(const toml::node& node, const Parameter& parameter, const Field& field,
                   const std::string& text) const {
        if (parameter.type != ParamType::Light) {
            ParsedValue parsed = parseParamValue(parameter, text);
            if (!parsed.value)
                fail(node.source(), field.name() + ": " + parsed.problem, kindOf(parsed));
            return;
        }
        std::string problem;
        std::vector<LightItem> items = splitLightText(text, problem);
        if (!problem.empty()) fail(node.source(), field.name() + ": " + problem);
        std::vector<LightSetting> settings;
        for (const LightItem& item : items) {
            const Parameter* row = findParameter("light", item.key);
            ParsedValue parsed = parseParamValue(*row, item.text);
            if (!parsed.value)
                fail(node.source(),
                     field.name() + ": " + std::string(item.key) + ": " + parsed.problem,
                     kindOf(parsed));
            settings.push_back({row, *parsed.value});
        }
        Light light;
        LightProblem wrong = buildLight(settings, light);
        if (wrong.kind == LightProblem::Kind::NotForKind)
            fail(node.source(), field.name() + ": " + wrong.notForKindText());
        if (wrong.kind == LightProblem::Kind::Missing)
            fail(node.source(), field.name() + ": a " + wrong.kindName + " light needs " +
                                    std::string(wrong.key) + "=X,Y,Z");
    }

    // A bad value in a file is an input error (on the command line it is a usage error); a
    // size over the limit stays a limit error.
    static ErrorKind kindOf(const ParsedValue& parsed) {
        return parsed.kind == ErrorKind::Limit ? ErrorKind::Limit : ErrorKind::Input;
    }

    // The (flag, text) pairs that key = node sets: one, or one per light of a list of lights.
    std::vector<std::pair<std::string, std::string>> optionValues(
        const toml::key& key, const toml::node& node, std::string_view tableName) const {
        const Parameter& parameter = optionOf(key, tableName);
        std::string flag(parameter.flag.substr(2));
        const Field field{key.str(), tableName};
        std::vector<std::pair<std::string, std::string>> values;
        if (parameter.type == ParamType::Light) {
            // A list of lights: the first replaces the scene's lights, as repeated --light.
            if (const toml::array* array = node.as_array()) {
                if (array->empty()) fail(node.source(), field.name() + " must list a light");
                for (const toml::node& element : *array) {
                    std::string text = lightText(element, field);
                    checkText(element, parameter, field, text);
                    values.emplace_back(flag, text);
                }
                return values;
            }
            std::string text = lightText(node, field);
            checkText(node, parameter, field, text);
            values.emplace_back(flag, text);
            return values;
        }
        if (node.is_table())
            failType(node, field, "a value, or a table { value = ..., label = \"...\" }");
        std::string text = valueText(node, parameter, field);
        checkText(node, parameter, field, text);
        values.emplace_back(flag, text);
        return values;
    }

    // --- axes ---------------------------------------------------------------------------

    SweepAxis readMeshes(const toml::node& node) const {
        const Field field{"mesh", ""};
        SweepAxis axis{"mesh", {}};
        std::vector<const toml::node*> entries;
        if (const toml::array* array = node.as_array()) {
            for (const toml::node& element : *array) entries.push_back(&element);
            if (entries.empty()) fail(node.source(), "'mesh' must list at least one mesh");
        } else {
            entries.push_back(&node);
        }
        for (const toml::node* entry : entries) {
            std::string name = readName(*entry, field);
            if (isPrimitiveSpec(name)) {
                std::string stem = name;
                std::replace(stem.begin(), stem.end(), ':', '-');
                axis.values.push_back({stem, stem, {{"mesh", name}}});
            } else if (name.find_first_of("*?[") != std::string::npos) {
                std::vector<std::string> files = expandGlob(name);
                if (files.empty())
                    fail(entry->source(),
                         "'mesh' pattern '" + shown(name, 200) + "' matches no file");
                for (const std::string& file : files) axis.values.push_back(meshValue(file));
            } else {
                axis.values.push_back(meshValue(relativeToThisFile(name)));
            }
        }
        return axis;
    }

    static SweepValue meshValue(const std::string& path) {
        std::string stem = fs::path(path).stem().string();
        return {stem, stem, {{"mesh", path}}};
    }

    // The files a pattern matches, relative to this file's folder, sorted by name (bytes, not
    // the locale's order). Each part of the pattern between '/' matches one name as the shell's
    // does (a leading '.' only explicitly); "**" matches any number of folders. Folders are
    // left out, and "**" does not follow symbolic links to folders (they may loop).
    std::vector<std::string> expandGlob(const std::string& pattern) const {
        fs::path given(pattern);
        fs::path start = given.is_absolute() ? given.root_path() : fs::path(path_).parent_path();
        std::vector<std::string> parts;
        for (const fs::path& part : given.relative_path())
            if (!part.empty() && part != ".") parts.push_back(part.string());
        std::vector<std::string> files;
        matchParts(start, parts, 0, files);
        std::sort(files.begin(), files.end());
        files.erase(std::unique(files.begin(), files.end()), files.end());
        return files;
    }

    static void matchParts(const fs::path& at, const std::vector<std::string>& parts, std::size_t i,
                           std::vector<std::string>& files) {
        std::error_code ec;
        if (i == parts.size()) {
            if (fs::exists(at, ec) && !fs::is_directory(at, ec))
                files.push_back(at.lexically_normal().string());
            return;
        }
        const fs::path folder = at.empty() ? fs::path(".") : at;
        const std::string& part = parts[i];
        if (part == "**") {
            matchParts(at, parts, i + 1, files);  // no folder at all
            for (const fs::directory_entry& entry : fs::directory_iterator(folder, ec)) {
                std::string name = entry.path().filename().string();
                if (name[0] != '.' && entry.is_directory(ec) && !entry.is_symlink(ec))
                    matchParts(at / name, parts, i, files);
            }
            return;
        }
        if (part.find_first_of("*?[\\") == std::string::npos) {
            matchParts(at / part, parts, i + 1, files);
            return;
        }
        for (const fs::directory_entry& entry : fs::directory_iterator(folder, ec)) {
            std::string name = entry.path().filename().string();
            if (fnmatch(part.c_str(), name.c_str(), FNM_PERIOD) == 0)
                matchParts(at / name, parts, i + 1, files);
        }
    }

    void readAxes(const toml::table& table, std::string_view tableName,
                  std::vector<SweepAxis>& axes) const {
        for (const auto& [key, node] : inFileOrder(table)) {
            std::string name(key->str());
            if (tableName == "[views]" && name == "turntable") {
                axes.push_back(turntable(*key, *node, table));
            } else {
                axes.push_back(readAxis(*key, *node, tableName));
            }
            for (const SweepAxis& other : axes)
                if (&other != &axes.back() && other.name == axes.back().name)
                    fail(key->source(), "'" + axes.back().name + "' in " + std::string(tableName) +
                                            " is swept twice");
            for (const auto& [flag, fixedKey] : fixedKeys_)
                if (flag == axes.back().name && flag != "light")
                    fail(key->source(), "'" + axes.back().name + "' in " + std::string(tableName) +
                                            " is also in [options] (line " +
                                            std::to_string(fixedKey->source().begin.line) +
                                            "): give it in one place");
        }
    }

    SweepAxis turntable(const toml::key& key, const toml::node& node,
                        const toml::table& views) const {
        const Field field{"turntable", "[views]"};
        int frames = readInt(node, field, NumberRule{1, kMaxTurntableFrames});
        if (views.contains("azimuth"))
            fail(key.source(),
                 "'turntable' in [views] sets the azimuths: give it or 'azimuth', not both");
        SweepAxis axis{"azimuth", {}};
        for (int k = 0; k < frames; ++k) {
            std::string text = formatDouble(360.0 * k / frames);
            axis.values.push_back({text, text, {{"azimuth", text}}});
        }
        return axis;
    }

    SweepAxis readAxis(const toml::key& key, const toml::node& node,
                       std::string_view tableName) const {
        const Field field{key.str(), tableName};
        const toml::array* array = node.as_array();
        if (!array)
            fail(node.source(), field.name() +
                                    " must be a list of values, one a job (such as [4, 16, 64]), "
                                    "got " +
                                    std::string(detail::typeName(node.type())) +
                                    "; a fixed value goes in [options]");
        if (array->empty()) fail(node.source(), field.name() + " must list at least one value");
        SweepAxis axis;
        // A key whose values all set options of their own names no option itself ("lighting").
        bool free = std::all_of(array->begin(), array->end(), [](const toml::node& element) {
            const toml::table* table = element.as_table();
            return table && table->contains("options") && !table->contains("value");
        });
        axis.name =
            free ? std::string(key.str()) : std::string(optionOf(key, tableName).flag.substr(2));
        if (axis.name == "index" || axis.name == "mesh" || axis.name == "mesh_path")
            fail(key.source(), "'" + axis.name + "' in " + std::string(tableName) +
                                   " names a template field of its own: choose another name");
        for (const toml::node& element : *array)
            axis.values.push_back(readValue(key, element, tableName));
        return axis;
    }

    SweepValue readValue(const toml::key& key, const toml::node& element,
                         std::string_view tableName) const {
        const Field field{key.str(), tableName};
        const toml::table* table = element.as_table();
        bool valueTable =
            table && std::any_of(kValueTableKeys.begin(), kValueTableKeys.end(),
                                 [&](std::string_view k) { return table->contains(k); });
        if (!valueTable) {
            // A plain value (a light may be written as a table of its keys).
            auto pairs = optionValues(key, element, tableName);
            std::string text;
            for (const auto& pair : pairs) text += (text.empty() ? "" : " ") + pair.second;
            return {text, text, std::move(pairs)};
        }
        const toml::key* unknown = nullptr;
        for (auto&& [tableKey, node] : *table) {
            (void)node;
            if (std::find(kValueTableKeys.begin(), kValueTableKeys.end(), tableKey.str()) !=
                kValueTableKeys.end())
                continue;
            if (!unknown || isEarlier(tableKey.source().begin, unknown->source().begin))
                unknown = &tableKey;
        }
        if (unknown)
            fail(unknown->source(), "unknown key '" + shown(unknown->str()) + "' in a value of " +
                                        field.name() +
                                        " (a value table takes value, label "
                                        "and options)" +
                                        suggestion(unknown->str(), kValueTableKeys));
        const toml::node* value = table->get("value");
        const toml::node* options = table->get("options");
        const toml::node* label = table->get("label");
        if (value && options)
            fail(table->source(), "a value of " + field.name() +
                                      " gives both 'value' and 'options': give one of them");
        if (!value && !options)
            fail(table->source(),
                 "a value of " + field.name() + " written as a table needs 'value' or 'options'");
        SweepValue result;
        if (value) {
            result.options = optionValues(key, *value, tableName);
            for (const auto& pair : result.options)
                result.text += (result.text.empty() ? "" : " ") + pair.second;
        } else {
            if (!label)
                fail(table->source(), "a value of " + field.name() +
                                          " that sets 'options' needs a 'label' (its name in "
                                          "the output template and the sheet)");
            std::string where = "the options of a value of " + field.name();
            const toml::table& set = tableOf(*options, {"options", where});
            for (const auto& [optionKey, optionNode] : inFileOrder(set))
                for (auto& pair : optionValues(*optionKey, *optionNode, where))
                    result.options.push_back(std::move(pair));
            if (result.options.empty())
                fail(options->source(), where + " must set at least one option");
        }
        if (label) {
            result.label = readName(*label, {"label", "a value of " + field.name()});
            if (!value) result.text = result.label;
        } else {
            result.label = result.text;
        }
        return result;
    }

    // --- the jobs -----------------------------------------------------------------------

    void checkJobCount(const toml::table& root, const Sweep& sweep) const {
        std::size_t count = 1;
        for (const SweepAxis& axis : sweep.axes) {
            if (count > kMaxSweepJobs / axis.values.size())
                fail(root.source(),
                     "the sweep has over " + std::to_string(kMaxSweepJobs) +
                         " jobs (the product of its lists' lengths); split it into several files",
                     ErrorKind::Limit);
            count *= axis.values.size();
        }
    }

    // Every job's output name: under the batch's folder, and no two the same.
    // Every job's output names (its image and data images): under the batch's folder, and no
    // two the same.
    void checkOutputs(const std::vector<std::pair<std::string_view, const toml::node*>>& templates,
                      const Sweep& sweep) const {
        if (templates.empty()) return;
        std::vector<std::vector<TemplatePart>> parts;
        for (const auto& [key, node] : templates)
            parts.push_back(parseTemplate(*node, key, *node->value<std::string>(), sweep));
        std::size_t count = 1;
        for (const SweepAxis& axis : sweep.axes) count *= axis.values.size();
        // Name n is template n % T of job n / T, so that names sort in job order.
        const std::size_t t = templates.size();
        auto nameOf = [&](std::size_t n, std::uint64_t* hash) {
            return expandTemplate(parts[n % t], sweep, n / t, hash);
        };
        std::vector<std::pair<std::uint64_t, std::size_t>> hashes;
        hashes.reserve(count * t);
        for (std::size_t n = 0; n < count * t; ++n) {
            std::uint64_t hash = 0xcbf29ce484222325ull;
            std::string name = nameOf(n, &hash);
            std::string problem = outputProblem(name);
            if (!problem.empty())
                fail(templates[n % t].second->source(),
                     "'" + std::string(templates[n % t].first) + "' gives job " +
                         std::to_string(n / t) + " (" + describeJob(sweep, n / t) + ") the name '" +
                         shown(name, 200) + "', which " + problem);
            hashes.emplace_back(hash, n);
        }
        std::sort(hashes.begin(), hashes.end());
        // Of the names an earlier one has, the first in job order is reported, with that
        // earlier one, as a JSON Lines file's later duplicate is.
        const std::size_t none = count * t;
        std::size_t first = none, earliest = none;
        for (std::size_t k = 1; k < hashes.size(); ++k) {
            if (hashes[k].first != hashes[k - 1].first || hashes[k].second > first) continue;
            // Equal hashes: the names are compared, as two names may share a hash.
            std::string later = nameOf(hashes[k].second, nullptr);
            for (std::size_t j = k; j-- > 0 && hashes[j].first == hashes[k].first;) {
                if (nameOf(hashes[j].second, nullptr) != later) continue;
                first = hashes[k].second;
                earliest = hashes[j].second;  // the lowest of the name: the pairs are sorted
            }
        }
        if (first == none) return;
        std::string name = shown(nameOf(first, nullptr), 200);
        std::string a = std::to_string(earliest / t), b = std::to_string(first / t);
        std::string_view keyA = templates[earliest % t].first, keyB = templates[first % t].first;
        const toml::node& where = *templates[first % t].second;
        if (keyA == keyB)
            fail(where.source(), "'" + std::string(keyB) + "' gives job " + a + " (" +
                                     describeJob(sweep, earliest / t) + ") and job " + b + " (" +
                                     describeJob(sweep, first / t) + ") the same name '" + name +
                                     "': put the fields that tell them apart in it");
        fail(where.source(), "'" + std::string(keyB) + "' gives job " + b + " (" +
                                 describeJob(sweep, first / t) + ") the name '" + name +
                                 "', which '" + std::string(keyA) + "' gives job " + a);
    }

    // "mesh bunny, shininess 16": the job's value on each axis, for messages.
    static std::string describeJob(const Sweep& sweep, std::size_t index) {
        std::vector<std::size_t> at = sweepCoordinates(sweep, index);
        std::string text;
        for (std::size_t a = 0; a < sweep.axes.size(); ++a)
            text += (text.empty() ? "" : ", ") + sweep.axes[a].name + " " +
                    shown(sweep.axes[a].values[at[a]].text, 60);
        return text.empty() ? "the only job" : text;
    }

    std::vector<TemplatePart> parseTemplate(const toml::node& node, std::string_view key,
                                            const std::string& text, const Sweep& sweep) const {
        const std::string what = "'" + std::string(key) + "'";
        std::vector<TemplatePart> parts;
        std::vector<std::string> fields{"index"};
        for (const SweepAxis& axis : sweep.axes) fields.push_back(axis.name);
        bool hasMesh = !sweep.axes.empty() && sweep.axes.front().name == "mesh";
        if (hasMesh) fields.push_back("mesh_path");
        std::string literal;
        for (std::size_t i = 0; i < text.size(); ++i) {
            char c = text[i];
            if ((c == '{' || c == '}') && i + 1 < text.size() && text[i + 1] == c) {
                literal += c;  // "{{" and "}}" are the braces themselves
                ++i;
                continue;
            }
            if (c == '}')
                fail(node.source(), what +
                                        ": a '}' without its '{' (write '}}' for the "
                                        "character itself)");
            if (c != '{') {
                literal += c;
                continue;
            }
            std::size_t close = text.find('}', i);
            if (close == std::string::npos)
                fail(node.source(), what +
                                        ": a '{' without its '}' (write '{{' for the "
                                        "character itself)");
            std::string field = text.substr(i + 1, close - i - 1);
            TemplatePart part;
            if (std::size_t colon = field.find(':'); colon != std::string::npos) {
                std::string format = field.substr(colon + 1);
                field.resize(colon);
                bool digits = format.size() >= 2 && format.size() <= 3 && format[0] == '0' &&
                              std::all_of(format.begin() + 1, format.end(),
                                          [](char d) { return d >= '0' && d <= '9'; });
                if (field != "index" || !digits)
                    fail(node.source(), what + ": '{" + shown(text.substr(i + 1, close - i - 1)) +
                                            "}': only {index} takes a width, as {index:04}");
                part.width = std::stoi(format.substr(1));
            }
            auto found = std::find(fields.begin(), fields.end(), field);
            // {two_sided} for the axis of two_sided or two-sided, as the keys are read.
            if (found == fields.end())
                found = std::find(fields.begin(), fields.end(), flagName(field));
            if (found == fields.end()) {
                std::vector<std::string_view> names(fields.begin(), fields.end());
                std::string list;
                for (const std::string& name : fields)
                    list += (list.empty() ? "{" : ", {") + name + "}";
                std::string nearest = nearestName(field, names);
                fail(node.source(),
                     what + ": unknown field '{" + shown(field) + "}'" +
                         (nearest.empty() ? "" : " (did you mean '{" + nearest + "}'?)") +
                         (field == "mesh" ? " (this sweep has no 'mesh' list)" : "") +
                         "; this sweep's fields are " + list);
            }
            if (!literal.empty()) parts.push_back({std::move(literal), "", 0, 0});
            literal.clear();
            part.field = field;
            // The axis of the field ({index}: none; {mesh_path}: the mesh, the first axis).
            part.axis =
                field == "mesh_path" ? 0 : static_cast<std::size_t>(found - fields.begin()) - 1;
            parts.push_back(std::move(part));
            i = close;
        }
        if (!literal.empty()) parts.push_back({std::move(literal), "", 0, 0});
        return parts;
    }

public:
    static std::string expandTemplate(const std::vector<TemplatePart>& parts, const Sweep& sweep,
                                      std::size_t index, std::uint64_t* hash) {
        std::vector<std::size_t> at = sweepCoordinates(sweep, index);
        std::string name;
        for (const TemplatePart& part : parts) {
            if (part.field.empty()) {
                name += part.literal;
            } else if (part.field == "index") {
                std::string digits = std::to_string(index);
                if (digits.size() < static_cast<std::size_t>(part.width))
                    digits.insert(0, static_cast<std::size_t>(part.width) - digits.size(), '0');
                name += digits;
            } else if (part.field == "mesh_path") {
                name += meshPathText(sweep, sweep.axes[0].values[at[0]]);
            } else {
                name += asNamePart(sweep.axes[part.axis].values[at[part.axis]].text);
            }
        }
        name = fs::path(name).lexically_normal().string();
        if (hash) hashText(name, *hash);
        return name;
    }

    // What is wrong with an output name, as the end of a sentence; "" when it is fine.
    static std::string outputProblem(const std::string& name) {
        fs::path path(name);
        if (name.empty() || name == ".") return "is empty";
        if (path.is_absolute()) return "is absolute: outputs go under the batch folder";
        if (name == ".." || name.rfind("../", 0) == 0) return "leaves the batch folder";
        if (name.back() == '/') return "names a folder";
        if (name == "report.jsonl") return "is the batch's own report";
        if (name.find('\0') != std::string::npos) return "holds a NUL character";
        return "";
    }

    static std::vector<TemplatePart> parsedTemplate(const Sweep& sweep, const std::string& text);
};

}  // namespace

// The templates were checked at load; parsing them again cannot fail.
std::vector<TemplatePart> SweepReader::parsedTemplate(const Sweep& sweep, const std::string& text) {
    SweepReader reader(sweep.path);
    toml::value<std::string> node(text);
    return reader.parseTemplate(node, "output", text, sweep);
}

struct SweepJobs::Templates {
    std::vector<TemplatePart> output;
    std::vector<std::pair<std::string, std::vector<TemplatePart>>> data;
};

SweepJobs::SweepJobs(Sweep sweep) : sweep_(std::move(sweep)) {
    auto templates = std::make_shared<Templates>();
    if (!sweep_.outputTemplate.empty())
        templates->output = SweepReader::parsedTemplate(sweep_, sweep_.outputTemplate);
    for (const auto& [key, text] : sweep_.dataTemplates)
        templates->data.emplace_back(key, SweepReader::parsedTemplate(sweep_, text));
    templates_ = std::move(templates);
}

SweepJobs::~SweepJobs() = default;

Sweep loadSweep(const std::string& path) {
    std::string text = detail::readTomlFile(path, "sweep");
    SweepReader reader(path);
    return reader.read(detail::parseTomlText(text, reader, path));
}

std::vector<std::size_t> sweepCoordinates(const Sweep& sweep, std::size_t index) {
    std::vector<std::size_t> at(sweep.axes.size());
    for (std::size_t a = sweep.axes.size(); a-- > 0;) {
        std::size_t n = sweep.axes[a].values.size();
        at[a] = index % n;
        index /= n;
    }
    return at;
}

std::size_t SweepJobs::size() const {
    std::size_t count = 1;
    for (const SweepAxis& axis : sweep_.axes) count *= axis.values.size();
    return count;
}

BatchJob SweepJobs::job(std::size_t i) const {
    BatchJob job;
    job.index = i;
    job.source = sweep_.path + ": job " + std::to_string(i);
    job.args = sweep_.baseArgs;
    // The arguments as a JSON Lines job's (jsonl_jobs.cpp): --key=value, the mesh last after
    // "--" so that a name starting with '-' is still the mesh.
    std::string mesh;
    std::vector<std::size_t> at = sweepCoordinates(sweep_, i);
    for (std::size_t a = 0; a < sweep_.axes.size(); ++a) {
        for (const auto& [key, text] : sweep_.axes[a].values[at[a]].options) {
            if (key == "mesh")
                mesh = text;
            else
                job.args.push_back("--" + key + "=" + text);
        }
    }
    if (!mesh.empty()) {
        job.args.push_back("--");
        job.args.push_back(mesh);
        job.groupKey = mesh;
    } else if (!sweep_.baseArgs.empty() && sweep_.baseArgs[0].rfind("--scene=", 0) == 0) {
        job.groupKey = sweep_.baseArgs[0].substr(8);
    }
    if (!sweep_.outputTemplate.empty())
        job.output = SweepReader::expandTemplate(templates_->output, sweep_, i, nullptr);
    for (const auto& [key, parts] : templates_->data) {
        job.dataOutputs.push_back("--" + key);
        job.dataOutputs.push_back(SweepReader::expandTemplate(parts, sweep_, i, nullptr));
    }
    return job;
}

}  // namespace shadelab
