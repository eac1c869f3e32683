// The help text and the reference page of the parameter table (parameter_docs.h).
#include "shadelab/scene/parameter_docs.h"

#include <array>

#include "shadelab/scene/parameter_table.h"
#include "shadelab/scene/scene_schema.h"

namespace shadelab {

namespace {

// One heading of the help, and which rows it lists.
struct HelpSection {
    std::string_view title;
    std::string_view table;  // the rows of this scene-file table
    std::string_view note;   // a line under the title, or ""
};

constexpr std::array<HelpSection, 5> kHelpSections{{
    {"Output", "output", "An image has at most 8192 x 8192 samples (W x H x ssaa^2)."},
    {"Shading", "render", ""},
    {"Camera", "camera",
     "Without --eye or --target the camera is framed on the objects (every vertex in view), "
     "placed by --azimuth, --elevation, --distance, --zoom and --up-axis; --up, --near and "
     "--far need one of them (or a camera in the scene file). Near and far not given are "
     "fitted to the objects."},
    {"Lights", "",
     "Without any light: one white light near the camera. Lights are placed in world space; "
     "space=camera places one in eye space (x right, y up, looking down -z), a headlight."},
    {"Material", "material", "Material flags apply to every object."},
}};

static_assert(kMaxImageSamples == 8192LL * 8192LL, "the Output section's note gives the limit");

// "from 0 to 180", "at least 0": a number's rule as an attribute; "" for no rule.
std::string ruleText(const NumberRule& rule) {
    std::string text = ruleViolation(-kUnbounded, rule);
    if (text.empty()) text = ruleViolation(kUnbounded, rule);
    if (text.rfind("must be ", 0) == 0) return text.substr(8);
    return "";
}

// The default as the help shows it: what a default owner holds, or the row's note.
std::string defaultText(const Parameter& parameter) {
    if (!parameter.defaultNote.empty()) return std::string(parameter.defaultNote);
    if (parameter.type == ParamType::Light) return "";
    return formatParamValue(defaultParamValue(parameter));
}

// The help of a row with its rule ("split normals ..., 0 to 180").
std::string rowHelp(const Parameter& parameter) {
    std::string help(parameter.help);
    if (parameter.type == ParamType::Number || parameter.type == ParamType::WholeNumber ||
        parameter.type == ParamType::Size) {
        std::string rule = ruleText(parameter.rule);
        if (!rule.empty())
            help += (parameter.type == ParamType::Size ? ", per side " : ", ") + rule;
    }
    if (parameter.type == ParamType::Terms) {
        help += ", any of ";
        for (std::size_t i = 0; i < kTermNames.size(); ++i)
            help += (i ? "," : "") + std::string(kTermNames[i]);
    }
    return help;
}

// text after prefix, broken at spaces into lines of at most kHelpWidth characters, the
// following ones indented by indent spaces.
constexpr std::size_t kHelpWidth = 96;

void wrapped(std::string& out, std::string line, std::string_view text, std::size_t indent) {
    std::size_t at = 0;
    while (at < text.size()) {
        std::size_t end = text.find(' ', at);
        if (end == std::string_view::npos) end = text.size();
        std::string_view word = text.substr(at, end - at);
        bool fresh = line.size() <= indent;
        if (!fresh && line.size() + 1 + word.size() > kHelpWidth) {
            out += line + "\n";
            line = std::string(indent, ' ');
            fresh = true;
        }
        if (!fresh && line.back() != ' ') line += " ";
        line += word;
        at = end + 1;
    }
    out += line + "\n";
}

}  // namespace

void appendHelpLine(std::string& out, std::string_view indent, const std::string& left,
                    const std::string& help, const std::string& value) {
    constexpr std::size_t kHelpColumn = 27;
    std::string line = std::string(indent) + left;
    if (line.size() + 1 > kHelpColumn) {
        out += line + "\n";
        line.clear();
    }
    line.resize(kHelpColumn, ' ');
    wrapped(out, line, value.empty() ? help : help + " [" + value + "]", kHelpColumn);
}

namespace {

std::string flagText(const Parameter& parameter) {
    std::string text(parameter.flag);
    if (parameter.bareFlag) return text + "[=" + std::string(parameter.hint) + "]";
    return text + " " + std::string(parameter.hint);
}

std::string typeText(const Parameter& parameter) {
    switch (parameter.type) {
        case ParamType::Number:
            return "number" + (ruleText(parameter.rule).empty() ? std::string()
                                                                : ", " + ruleText(parameter.rule));
        case ParamType::WholeNumber:
            return "whole number, " + ruleText(parameter.rule);
        case ParamType::Choice: {
            std::string text;
            for (std::string_view name : parameter.choices)
                text += (text.empty() ? "" : " \\| ") + std::string(name);
            return text;
        }
        case ParamType::OnOff:
            return "on \\| off (true \\| false in the file)";
        case ParamType::Colour:
            return "colour R,G,B or grey (file: [r, g, b] or a number)";
        case ParamType::Path:
            return "file name, .npy or .png (file: a string)";
        case ParamType::ColourAlpha:
            return "colour R,G,B, grey or R,G,B,A, A from 0 to 1 (file: [r, g, b, a])";
        case ParamType::Vector:
            return "vector X,Y,Z (file: [x, y, z])";
        case ParamType::Direction:
            return "direction X,Y,Z, not zero";
        case ParamType::Attenuation:
            return "A,B,C, none negative, not all zero";
        case ParamType::Size:
            return "WxH (file: [W, H]), per side " + ruleText(parameter.rule);
        case ParamType::Terms:
            return "list of ambient, diffuse, specular, emission";
        case ParamType::Light:
            return "\"KEY=VALUE ...\" (file: [[light]] tables)";
    }
    return "";
}

std::string code(std::string_view text) {
    return text.empty() ? std::string() : "`" + std::string(text) + "`";
}

std::string sceneKey(const Parameter& parameter) {
    if (parameter.type == ParamType::Light) return "[[light]]";
    if (parameter.table.empty()) return std::string(parameter.key);
    if (parameter.table == "material") return "object.material." + std::string(parameter.key);
    return std::string(parameter.table) + "." + std::string(parameter.key);
}

std::string scriptText(const Parameter& parameter) {
    if (!parameter.viewer || parameter.type == ParamType::Light) return "";
    if (parameter.table == "material") return "set material " + std::string(scriptName(parameter));
    if (parameter.table == "light") return "set light N " + std::string(scriptName(parameter));
    return "set " + std::string(scriptName(parameter));
}

}  // namespace

std::string parameterHelpText() {
    std::string out;
    for (const HelpSection& section : kHelpSections) {
        out += "\n" + std::string(section.title) + "\n";
        if (!section.note.empty()) wrapped(out, "  ", section.note, 2);
        for (const Parameter* parameter : parametersOfTable(section.table)) {
            if (parameter->flag.empty()) continue;
            appendHelpLine(out, "  ", flagText(*parameter), rowHelp(*parameter),
                           defaultText(*parameter));
            if (parameter->type != ParamType::Light) continue;
            for (const Parameter* key : parametersOfTable("light"))
                appendHelpLine(out, "      ", std::string(key->key) + "=" + std::string(key->hint),
                               rowHelp(*key), defaultText(*key));
        }
    }
    return out;
}

std::string sceneFileKeysText(std::string_view objectKeys) {
    std::string out;
    auto keyList = [&](std::string_view heading, std::string_view table, std::string keys) {
        for (const Parameter* parameter : parametersOfTable(table))
            if (parameter->type != ParamType::Light)
                keys += (keys.empty() ? "" : ", ") + std::string(parameter->key);
        wrapped(out, "  " + std::string(heading), keys, 12);
    };
    keyList("top level: ", "", "");
    keyList("[output]  ", "output", "file");
    keyList("[render]  ", "render", "");
    keyList("[camera]  ", "camera", "");
    keyList("[[light]] ", "light", "");
    out += objectKeys;
    keyList("[object.material] ", "material", "");
    return out;
}

std::string parameterMarkdown() {
    std::string out;
    for (const HelpSection& section : kHelpSections) {
        out += "\n## " + std::string(section.title) + "\n\n";
        if (!section.note.empty()) {
            std::string note(section.note);
            out += note + "\n\n";
        }
        out += "| Flag | Scene-file key | Value | Default | Viewer script | Meaning |\n";
        out += "|---|---|---|---|---|---|\n";
        for (const Parameter* parameter : parametersOfTable(section.table)) {
            out += "| " + code(parameter->flag) + " | " + code(sceneKey(*parameter)) + " | " +
                   typeText(*parameter) + " | " + code(defaultText(*parameter)) + " | " +
                   code(scriptText(*parameter)) + " | " + std::string(parameter->help) + " |\n";
        }
    }
    out += R"(
## Light keys

A light is `--light "KEY=VALUE ..."` on the command line, a `[[light]]` table in the scene file
and `set light N KEY VALUE` in the viewer's script. A key that the light's type does not use is
an error; a point light needs `position`, a directional light `direction`, a spot light both.

| Key | Value | Default | Used by | Meaning |
|---|---|---|---|---|
)";
    for (const Parameter* parameter : parametersOfTable("light"))
        out += "| " + code(parameter->key) + " | " + typeText(*parameter) + " | " +
               code(defaultText(*parameter)) + " | " + lightKindsUsingKey(parameter->key) + " | " +
               std::string(parameter->help) + " |\n";
    return out;
}

}  // namespace shadelab
