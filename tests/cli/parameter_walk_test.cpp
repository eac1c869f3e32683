// The parameter table walked row by row: every parameter is given a value other than its
// default through each front end that offers it (the command-line flag, the scene-file key, the
// viewer script's `set`, the writer's round trip), and every front end must give the same value.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cli/render_options.h"
#include "shadelab/core/error.h"
#include "shadelab/core/text_parse.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/scene/parameter_table.h"
#include "shadelab/scene/scene_file.h"
#include "shadelab/viewer/viewer_script.h"

namespace shadelab {
namespace {

// A value of parameter's type that obeys its rule and differs from its default, as text.
std::string sampleText(const Parameter& parameter) {
    ParamValue fallback = defaultParamValue(parameter);
    switch (parameter.type) {
        case ParamType::Number:
        case ParamType::WholeNumber: {
            const NumberRule& rule = parameter.rule;
            double value = std::isfinite(rule.min) && std::isfinite(rule.max)
                               ? std::floor((rule.min + rule.max) / 2) + 1
                           : std::isfinite(rule.min) ? rule.min + 2.5
                                                     : 50.0;
            if (parameter.type == ParamType::WholeNumber)
                return std::to_string(static_cast<int>(value));
            return formatFloat(static_cast<float>(value));
        }
        case ParamType::Choice:
            for (auto it = parameter.choices.rbegin(); it != parameter.choices.rend(); ++it)
                if (ParamValue(*it) != fallback) return std::string(*it);
            break;
        case ParamType::OnOff:
            return std::get<bool>(fallback) ? "off" : "on";
        case ParamType::Colour:
            return "0.25,0.5,0.75";
        case ParamType::ColourAlpha:
            return "0.25,0.5,0.75,0.5";
        case ParamType::Path:
            return std::string(parameter.key) + ".npy";
        case ParamType::Vector:
        case ParamType::Direction:
        case ParamType::Attenuation:
            return "1,2,3";
        case ParamType::Size:
            return "320x240";
        case ParamType::Terms:
            return "diffuse,specular";
        case ParamType::Light:
            break;
    }
    return "";
}

// The same value as a TOML value.
std::string tomlText(const Parameter& parameter, const std::string& text) {
    switch (parameter.type) {
        case ParamType::Choice:
        case ParamType::Path:
            return "\"" + text + "\"";
        case ParamType::OnOff:
            return text == "on" ? "true" : "false";
        case ParamType::Colour:
        case ParamType::ColourAlpha:
        case ParamType::Vector:
        case ParamType::Direction:
        case ParamType::Attenuation: {
            std::string array = text;
            std::replace(array.begin(), array.end(), ',', ' ');
            std::istringstream in(array);
            std::string a, b, c, d;
            in >> a >> b >> c >> d;
            return "[" + a + ", " + b + ", " + c + (d.empty() ? "" : ", " + d) + "]";
        }
        case ParamType::Size:
            return "[" + text.substr(0, text.find('x')) + ", " + text.substr(text.find('x') + 1) +
                   "]";
        case ParamType::Terms:
            return "[\"diffuse\", \"specular\"]";
        default:
            return text;
    }
}

bool isWalked(const Parameter& parameter) { return parameter.type != ParamType::Light; }

// A spot light uses every key; its required keys are given unless they are the one walked.
std::string lightText(const Parameter& parameter, const std::string& text) {
    std::string items = std::string(parameter.key) + "=" + text;
    if (parameter.key != "type") items += " type=spot";
    if (parameter.key != "position") items += " position=0,2,0";
    if (parameter.key != "direction") items += " direction=0,-1,0";
    return items;
}

// The walked parameter's value in scene.
ParamValue valueIn(const Parameter& parameter, const Scene& scene) {
    switch (parameter.access.owner) {
        case ParamOwner::Scene:
            return getParam(parameter, scene);
        case ParamOwner::Camera:
            EXPECT_TRUE(scene.camera.has_value()) << parameter.key;
            return getParam(parameter, scene.camera.value_or(Camera{}));
        case ParamOwner::Material:
            EXPECT_FALSE(scene.objects.empty()) << parameter.key;
            return getParam(parameter, scene.objects.at(0).material);
        case ParamOwner::Light:
            break;
    }
    EXPECT_FALSE(scene.lights.empty()) << parameter.key;
    return getParam(parameter, scene.lights.at(0));
}

ParamValue fromText(const Parameter& parameter, const std::string& text) {
    ParsedValue parsed = parseParamValue(parameter, text);
    EXPECT_TRUE(parsed.value.has_value()) << parameter.key << ": " << parsed.problem;
    return parsed.value.value_or(defaultParamValue(parameter));
}

Scene fromFlag(const Parameter& parameter, const std::string& text) {
    std::vector<std::string> args{"cube", "-o", "x.png"};
    if (parameter.table == "light") {
        args.insert(args.end(), {"--light", lightText(parameter, text)});
    } else {
        args.insert(args.end(), {std::string(parameter.flag), text});
        // The explicit camera's rows need one; the scene's (fov, projection, the framing) not.
        if (parameter.access.owner == ParamOwner::Camera && parameter.key != "eye")
            args.insert(args.end(), {"--eye", "0,0,5"});
    }
    return parseRenderArgs(args, false).scene;
}

Scene fromSceneFile(const Parameter& parameter, const std::string& text) {
    std::string toml;
    std::string entry = std::string(parameter.key) + " = " + tomlText(parameter, text) + "\n";
    if (parameter.table.empty()) {
        toml = entry;
    } else if (parameter.table == "light") {
        toml = "[[light]]\n" + entry;
        if (parameter.key != "type") toml += "type = \"spot\"\n";
        if (parameter.key != "position") toml += "position = [0, 2, 0]\n";
        if (parameter.key != "direction") toml += "direction = [0, -1, 0]\n";
    } else if (parameter.table == "material") {
        toml = "[[object]]\nmesh = \"cube\"\n[object.material]\n" + entry;
        return parseSceneToml(toml, "walk.toml");
    } else {
        toml = "[" + std::string(parameter.table) + "]\n" + entry;
        if (parameter.access.owner == ParamOwner::Camera && parameter.key != "eye")
            toml += "eye = [0, 0, 5]\n";
    }
    return parseSceneToml(toml + "[[object]]\nmesh = \"cube\"\n", "walk.toml");
}

Scene fromScript(const Parameter& parameter, const std::string& text) {
    Scene scene;
    scene.objects = {SceneObject{}};
    scene.objects[0].mesh = "sphere:4:8";
    Light light;
    light.kind = LightKind::Spot;
    light.position = {0, 2, 0};
    light.direction = {0, -1, 0};
    scene.lights = {light};
    ViewerState state(scene, loadSceneMeshes(scene));
    std::string step = "set ";
    if (parameter.table == "material") step += "material ";
    if (parameter.table == "light") step += "light 0 ";
    step += std::string(scriptName(parameter)) + " " + text + "\n";
    Renderer renderer;
    Script script = parseScript(step, "walk.txt");
    for (const ScriptStep& s : script.steps) applyScriptStep(state, renderer, s, "walk.txt");
    return state.scene;
}

TEST(ParameterWalk, EveryParameterReadsTheSameInEveryFrontEnd) {
    int walked = 0;
    for (const Parameter& parameter : parameterTable()) {
        if (!isWalked(parameter)) continue;
        SCOPED_TRACE(std::string(parameter.table) + "." + std::string(parameter.key));
        std::string text = sampleText(parameter);
        ParamValue expected = fromText(parameter, text);
        EXPECT_NE(expected, defaultParamValue(parameter)) << text;
        EXPECT_EQ(formatParamValue(expected), text);
        EXPECT_EQ(fromText(parameter, formatParamValue(expected)), expected);

        if (!parameter.flag.empty() || parameter.table == "light") {
            EXPECT_EQ(valueIn(parameter, fromFlag(parameter, text)), expected) << "flag";
        }
        Scene read = fromSceneFile(parameter, text);
        EXPECT_EQ(valueIn(parameter, read), expected) << "scene file";
        if (!parameter.shorthand) {
            Scene again = parseSceneToml(sceneToToml(read), "again.toml");
            EXPECT_EQ(valueIn(parameter, again), expected) << "writer round trip";
        }
        if (parameter.viewer) {
            EXPECT_EQ(valueIn(parameter, fromScript(parameter, text)), expected) << "script";
            // A script gives a colour or a vector as R G B as well as R,G,B.
            std::string spaced = text;
            std::replace(spaced.begin(), spaced.end(), ',', ' ');
            if (text.find(',') != std::string::npos && parameter.type != ParamType::Terms) {
                EXPECT_EQ(valueIn(parameter, fromScript(parameter, spaced)), expected) << spaced;
            }
        }
        ++walked;
    }
    EXPECT_GT(walked, 30);
}

// The front ends offer exactly the table's parameters: every flag is in --help and parses, a
// name that is no row is refused by the flag parser, the scene file and the script alike.
TEST(ParameterWalk, FrontEndsOfferTheTableAndRefuseWhatIsNotInIt) {
    std::string help = renderHelpText();
    for (const Parameter& parameter : parameterTable()) {
        if (parameter.flag.empty()) continue;
        // At the start of a line, then its value: "  --ssaa N", "  --srgb[=on|off]".
        std::string line = "\n  " + std::string(parameter.flag);
        std::size_t at = help.find(line);
        ASSERT_NE(at, std::string::npos) << parameter.flag;
        EXPECT_NE(std::string_view(" [").find(help[at + line.size()]), std::string_view::npos)
            << parameter.flag;
    }
    EXPECT_THROW(parseRenderArgs({"cube", "-o", "x.png", "--glossiness", "3"}, false), Error);
    EXPECT_THROW(parseSceneToml("[render]\nglossiness = 3\n[[object]]\nmesh = \"cube\"\n", "a"),
                 Error);
    EXPECT_THROW(parseScript("set glossiness 3\n", "s.txt"), Error);
    EXPECT_THROW(parseScript("set material glossiness 3\n", "s.txt"), Error);
    EXPECT_THROW(parseScript("set light 0 glossiness 3\n", "s.txt"), Error);
    // The camera is the viewer's orbit: its rows are not script steps.
    EXPECT_THROW(parseScript("set eye 1,2,3\n", "s.txt"), Error);
}

}  // namespace
}  // namespace shadelab
