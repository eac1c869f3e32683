// The exercise file reader (see exercise_file.h).
#include "shadelab/scene/exercise_file.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <utility>

#include "shadelab/core/error.h"
#include "shadelab/core/text_parse.h"
#include "shadelab/scene/parameter_table.h"
#include "shadelab/scene/render_fragment.h"
#include "shadelab/scene/toml_value_reader.h"

namespace fs = std::filesystem;

namespace shadelab {

namespace {

constexpr std::string_view kSuffix = ".exercise.toml";
constexpr std::array<std::string_view, 7> kKeys{"title",  "task", "hint",  "start",
                                                "target", "vary", "reveal"};

// One `name=value` of a fragment, decoded; hasValue false for a bare flag.
struct FragmentPart {
    std::string name, value;
    bool hasValue = false;
};

std::vector<FragmentPart> partsOf(std::string_view fragment) {
    std::vector<FragmentPart> parts;
    for (const std::string& arg : renderArgsFromFragment(fragment)) {
        FragmentPart part;
        if (arg.rfind("--", 0) != 0) {
            part = {"mesh", arg, true};
        } else {
            std::size_t equals = arg.find('=');
            part.name = arg.substr(2, equals == std::string::npos ? std::string::npos : equals - 2);
            part.hasValue = equals != std::string::npos;
            if (part.hasValue) part.value = arg.substr(equals + 1);
        }
        parts.push_back(std::move(part));
    }
    return parts;
}

std::string fragmentOf(const std::vector<FragmentPart>& parts) {
    std::string fragment;
    for (const FragmentPart& part : parts) {
        if (!fragment.empty()) fragment += '&';
        fragment += encodeFragmentValue(part.name);
        if (part.hasValue) fragment += "=" + encodeFragmentValue(part.value);
    }
    return fragment;
}

// The values a fragment gives one name, in order ("light" may repeat).
std::vector<std::string> valuesOf(const std::vector<FragmentPart>& parts, std::string_view name) {
    std::vector<std::string> values;
    for (const FragmentPart& part : parts)
        if (part.name == name) values.push_back(part.hasValue ? "=" + part.value : "");
    return values;
}

bool isOptionName(std::string_view name) {
    return name == "mesh" || name == "scene" || findParameterByFlag("--" + std::string(name));
}

std::string jsonQuoted(std::string_view text) {
    std::string out = "\"";
    for (char ch : text) {
        auto c = static_cast<unsigned char>(ch);
        if (ch == '"' || ch == '\\') {
            out += '\\';
            out += ch;
        } else if (ch == '\n') {
            out += "\\n";
        } else if (c < 0x20 || c == 0x7f) {
            char buffer[8];
            std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
            out += buffer;
        } else {
            out += ch;
        }
    }
    return out + "\"";
}

class ExerciseReader : public detail::TomlValueReader {
public:
    explicit ExerciseReader(const std::string& path) : TomlValueReader(path) {}

    Exercise read(const toml::table& root) {
        for (const auto& [key, value] : root) {
            if (std::find(kKeys.begin(), kKeys.end(), key.str()) == kKeys.end())
                fail(key.source(), "unknown key '" + detail::shown(key.str()) + "' in an exercise" +
                                       suggestion(key.str(), kKeys));
        }
        Exercise exercise;
        exercise.path = path_;
        std::string file = fs::path(path_).filename().string();
        exercise.name = file.size() > kSuffix.size() && file.ends_with(kSuffix)
                            ? file.substr(0, file.size() - kSuffix.size())
                            : fs::path(path_).stem().string();
        exercise.title = text(root, "title");
        exercise.task = text(root, "task");
        if (root.get("hint")) exercise.hint = text(root, "hint");
        exercise.start = fragment(root, "start");
        exercise.target = fragment(root, "target");
        exercise.reveal = text(root, "reveal");

        const toml::node& varyNode = required(root, "vary");
        const toml::array* vary = varyNode.as_array();
        if (!vary || vary->empty())
            fail(varyNode.source(), "'vary' must be an array of option names, at least one");
        std::vector<FragmentPart> start = partsOf(exercise.start);
        std::vector<FragmentPart> target = partsOf(exercise.target);
        for (const toml::node& element : *vary) {
            const auto* name = element.as_string();
            if (!name) failType(element, {"vary", ""}, "an array of strings");
            std::string n = name->get();
            if (std::find(exercise.vary.begin(), exercise.vary.end(), n) != exercise.vary.end())
                fail(element.source(), "'vary' lists '" + detail::shown(n) + "' twice");
            if (valuesOf(target, n).empty())
                fail(element.source(),
                     "'vary' lists '" + detail::shown(n) + "', which the target does not set");
            exercise.vary.push_back(n);
        }
        // Everything else must be the same, or no setting of the student's controls matches.
        std::vector<std::string> names;
        for (const auto* parts : {&start, &target})
            for (const FragmentPart& part : *parts)
                if (std::find(names.begin(), names.end(), part.name) == names.end())
                    names.push_back(part.name);
        for (const std::string& name : names) {
            if (std::find(exercise.vary.begin(), exercise.vary.end(), name) != exercise.vary.end())
                continue;
            if (valuesOf(start, name) != valuesOf(target, name))
                fail(root.get("target")->source(),
                     "the target sets '" + name +
                         "' differently from the start; list it in 'vary' or make them equal");
        }
        return exercise;
    }

private:
    const toml::node& required(const toml::table& root, std::string_view key) const {
        const toml::node* node = root.get(key);
        if (!node) {
            // No place in the file: the message names the file alone.
            fail(toml::source_region{}, "the exercise has no '" + std::string(key) + "'");
        }
        return *node;
    }

    std::string text(const toml::table& root, std::string_view key) const {
        return readString(required(root, key), {key, ""});
    }

    // A fragment whose names are all options of `shadelab render`.
    std::string fragment(const toml::table& root, std::string_view key) const {
        const toml::node& node = required(root, key);
        std::string value = readString(node, {key, ""});
        if (!value.empty() && value.front() == '#') value.erase(0, 1);
        std::vector<FragmentPart> parts;
        try {
            parts = partsOf(value);
        } catch (const Error& error) {
            fail(node.source(), "'" + std::string(key) + "': " + error.what());
        }
        for (const FragmentPart& part : parts) {
            if (!isOptionName(part.name))
                fail(node.source(), "'" + std::string(key) + "' sets '" + detail::shown(part.name) +
                                        "', which is not an option of shadelab render");
        }
        return value;
    }
};

}  // namespace

Exercise parseExerciseToml(std::string_view text, const std::string& pathForMessages) {
    ExerciseReader reader(pathForMessages);
    return reader.read(detail::parseTomlText(text, reader, pathForMessages));
}

Exercise loadExerciseFile(const std::string& path) {
    return parseExerciseToml(detail::readTomlFile(path, "exercise"), path);
}

std::vector<std::string> exerciseFiles(const std::string& dir) {
    std::error_code ec;
    fs::directory_iterator it(dir, ec);
    if (ec) throw Error(ErrorKind::Input, dir + ": cannot list the exercises: " + ec.message());
    std::vector<std::string> files;
    for (const fs::directory_entry& entry : it) {
        std::string name = entry.path().filename().string();
        if (name.size() > kSuffix.size() && name.ends_with(kSuffix))
            files.push_back(entry.path().string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

std::vector<std::string> startArgs(const Exercise& exercise) {
    return renderArgsFromFragment(exercise.start);
}

std::vector<std::string> targetArgs(const Exercise& exercise) {
    return renderArgsFromFragment(exercise.target);
}

static std::vector<FragmentPart> solutionParts(const Exercise& exercise) {
    std::vector<FragmentPart> start = partsOf(exercise.start);
    std::vector<FragmentPart> target = partsOf(exercise.target);
    auto varied = [&](const std::string& name) {
        return std::find(exercise.vary.begin(), exercise.vary.end(), name) != exercise.vary.end();
    };
    auto targetsOf = [&](const std::string& name) {
        std::vector<FragmentPart> parts;
        for (const FragmentPart& part : target)
            if (part.name == name) parts.push_back(part);
        return parts;
    };
    std::vector<FragmentPart> solution;
    std::vector<std::string> placed;
    for (const FragmentPart& part : start) {
        if (!varied(part.name)) {
            solution.push_back(part);
        } else if (std::find(placed.begin(), placed.end(), part.name) == placed.end()) {
            placed.push_back(part.name);
            for (FragmentPart& hidden : targetsOf(part.name)) solution.push_back(hidden);
        }
    }
    for (const std::string& name : exercise.vary)
        if (std::find(placed.begin(), placed.end(), name) == placed.end())
            for (FragmentPart& hidden : targetsOf(name)) solution.push_back(hidden);
    return solution;
}

std::vector<std::string> solutionArgs(const Exercise& exercise) {
    return renderArgsFromFragment(fragmentOf(solutionParts(exercise)));
}

std::string hiddenFragment(const Exercise& exercise) {
    std::vector<FragmentPart> hidden;
    for (const std::string& name : exercise.vary)
        for (const FragmentPart& part : partsOf(exercise.target))
            if (part.name == name) hidden.push_back(part);
    return fragmentOf(hidden);
}

std::string exerciseJson(const Exercise& exercise) {
    std::string vary;
    for (const std::string& name : exercise.vary)
        vary += (vary.empty() ? "" : ",") + jsonQuoted(name);
    return "{\"name\":" + jsonQuoted(exercise.name) + ",\"title\":" + jsonQuoted(exercise.title) +
           ",\"task\":" + jsonQuoted(exercise.task) + ",\"hint\":" + jsonQuoted(exercise.hint) +
           ",\"start\":" + jsonQuoted(exercise.start) +
           ",\"target\":" + jsonQuoted(exercise.target) +
           ",\"solution\":" + jsonQuoted(fragmentOf(solutionParts(exercise))) +
           ",\"hidden\":" + jsonQuoted(hiddenFragment(exercise)) + ",\"vary\":[" + vary +
           "],\"reveal\":" + jsonQuoted(exercise.reveal) + "}";
}

}  // namespace shadelab
