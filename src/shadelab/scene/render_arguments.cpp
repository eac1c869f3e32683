// Parsing of the render command line (render_arguments.h). The scene file, the demo scene and
// the flags all meet here; the value rules come from scene_schema.h so that a flag and its
// scene-file key accept the same values.
#include "shadelab/scene/render_arguments.h"

#include <algorithm>
#include <array>
#include <optional>
#include <string_view>

#include "shadelab/core/error.h"
#include "shadelab/core/text_parse.h"
#include "shadelab/scene/demo_scene.h"
#include "shadelab/scene/framing.h"
#include "shadelab/scene/light_settings.h"
#include "shadelab/scene/parameter_table.h"
#include "shadelab/scene/scene_file.h"
#include "shadelab/scene/scene_schema.h"

namespace shadelab {

namespace {

enum class ValueKind {
    None,      // a switch: --stats
    Required,  // --scene FILE or --scene=FILE
};

// The options of the command itself; every other flag is a row of the parameter table.
struct CommandOption {
    std::string_view name;
    ValueKind value;
    std::string_view hint;  // what the value looks like, for "missing value" messages
};

constexpr std::array<CommandOption, 8> kCommandOptions{{
    {"--scene", ValueKind::Required, "FILE.toml"},
    {"--output", ValueKind::Required, "FILE.png"},
    {"-o", ValueKind::Required, "FILE.png"},
    {"--frames", ValueKind::Required, "N"},
    {"--script", ValueKind::Required, "FILE"},
    {"--stats", ValueKind::None, ""},
    {"--show-tjunctions", ValueKind::None, ""},
    {"--help", ValueKind::None, ""},
}};

const CommandOption* findCommandOption(std::string_view name) {
    for (const CommandOption& option : kCommandOptions)
        if (option.name == name) return &option;
    return nullptr;
}

// The long names without their dashes, for "did you mean".
std::vector<std::string_view> longOptionNames() {
    std::vector<std::string_view> names;
    for (const CommandOption& option : kCommandOptions)
        if (option.name.rfind("--", 0) == 0) names.push_back(option.name.substr(2));
    for (const Parameter& parameter : parameterTable())
        if (!parameter.flag.empty()) names.push_back(parameter.flag.substr(2));
    return names;
}

[[noreturn]] void usageError(std::string_view option, const std::string& message) {
    throw Error(ErrorKind::Usage, std::string(option) + ": " + message);
}

std::string quoted(std::string_view text) { return "'" + std::string(text) + "'"; }

// Everything the flags say, kept apart from the scene until the scene file (or the demo) is
// loaded, so that flags override it whatever order they come in.
struct Flags {
    std::optional<std::string> mesh, scenePath, output, script;
    std::optional<int> frames;
    // The table's flags in the order given; a later one wins.
    std::vector<std::pair<const Parameter*, ParamValue>> values;
    std::vector<Light> lights;
    std::vector<std::string> cameraFlags;  // in the order given, for messages
    bool stats = false;
    bool showTJunctions = false;
};

// --- values -------------------------------------------------------------------------------

ParamValue tableValue(std::string_view option, const Parameter& parameter, std::string_view text) {
    ParsedValue parsed = parseParamValue(parameter, text);
    if (!parsed.value) throw Error(parsed.kind, std::string(option) + ": " + parsed.problem);
    return *parsed.value;
}

int intValue(std::string_view option, std::string_view text, const NumberRule& rule) {
    std::optional<long long> value = parseInteger(text);
    if (!value) usageError(option, "expected a whole number, got " + quoted(text));
    std::string violation = ruleViolation(static_cast<double>(*value), rule);
    if (!violation.empty()) usageError(option, violation + ", got " + quoted(text));
    return static_cast<int>(*value);
}

bool isOnOff(std::string_view text) {
    return text == "on" || text == "off" || text == "true" || text == "false";
}

// "position=X,Y,Z diffuse=R,G,B ...": the [[light]] keys of the scene file, with the same
// rules, as space-separated key=value items.
Light lightValue(std::string_view text) {
    constexpr std::string_view kOption = "--light";
    std::string problem;
    std::vector<LightItem> items = splitLightText(text, problem);
    if (!problem.empty()) usageError(kOption, problem);
    std::vector<LightSetting> settings;
    for (const LightItem& item : items) {
        const Parameter* parameter = findParameter("light", item.key);
        settings.push_back(
            {parameter, tableValue("--light " + std::string(item.key), *parameter, item.text)});
    }
    Light light;
    LightProblem wrong = buildLight(settings, light);
    if (wrong.kind == LightProblem::Kind::NotForKind) usageError(kOption, wrong.notForKindText());
    if (wrong.kind == LightProblem::Kind::Missing)
        usageError(kOption,
                   "a " + wrong.kindName + " light needs " + std::string(wrong.key) + "=X,Y,Z");
    return light;
}

// --- the command line ---------------------------------------------------------------------

void applyCommandOption(Flags& flags, std::string_view name, const std::string& value) {
    if (name == "--scene") {
        if (flags.scenePath) usageError(name, "given twice; one scene file at a time");
        if (value.empty()) usageError(name, "expected a file name");
        flags.scenePath = value;
    } else if (name == "--output" || name == "-o") {
        if (value.empty()) usageError("-o/--output", "expected a file name");
        flags.output = value;
    } else if (name == "--frames") {
        flags.frames = intValue(name, value, NumberRule{1, kMaxBenchFrames});
    } else if (name == "--script") {
        if (value.empty()) usageError(name, "expected a file name");
        flags.script = value;
    } else if (name == "--stats") {
        flags.stats = true;
    } else if (name == "--show-tjunctions") {
        flags.showTJunctions = true;
    }
}

void applyParameter(Flags& flags, const Parameter& parameter, const std::string& value) {
    if (parameter.type == ParamType::Light) {
        flags.lights.push_back(lightValue(value));
        return;
    }
    flags.values.emplace_back(&parameter, tableValue(parameter.flag, parameter, value));
    if (parameter.table == "camera") flags.cameraFlags.emplace_back(parameter.flag);
}

// The value after option name: inline (--name=value), the next argument, or (for a flag that
// may stand alone) "on" unless an on|off follows.
std::string optionValue(std::string_view name, const std::optional<std::string>& inlineValue,
                        const std::vector<std::string>& args, std::size_t& i, bool bare,
                        std::string_view hint) {
    if (inlineValue) return *inlineValue;
    if (bare) {
        // `--srgb off` reads as meant rather than as a mesh called "off".
        if (i + 1 < args.size() && isOnOff(args[i + 1])) return args[++i];
        return "on";
    }
    if (i + 1 < args.size()) return args[++i];
    usageError(name, "missing value (" + std::string(hint) + ")");
}

Flags readFlags(const std::vector<std::string>& args, RenderCommandKind kind) {
    Flags flags;
    bool optionsEnded = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (!optionsEnded && arg == "--") {
            optionsEnded = true;
            continue;
        }
        if (optionsEnded || arg.empty() || arg[0] != '-') {
            if (arg.empty()) usageError("MESH", "an empty argument is not a mesh");
            if (flags.mesh)
                throw Error(ErrorKind::Usage, "unexpected argument " + quoted(arg) +
                                                  ": only one MESH can be given (after " +
                                                  quoted(*flags.mesh) + ")");
            flags.mesh = arg;
            continue;
        }
        std::string_view name = arg;
        std::optional<std::string> inlineValue;
        if (std::size_t equals = arg.find('='); equals != std::string::npos) {
            name = std::string_view(arg).substr(0, equals);
            inlineValue = arg.substr(equals + 1);
        }
        if (const Parameter* parameter = findParameterByFlag(name)) {
            std::string value =
                optionValue(name, inlineValue, args, i, parameter->bareFlag, parameter->hint);
            applyParameter(flags, *parameter, value);
            continue;
        }
        const CommandOption* option = findCommandOption(name);
        if (!option) {
            std::string_view bare = name.substr(std::min(name.find_first_not_of('-'), name.size()));
            std::vector<std::string_view> known = longOptionNames();
            throw Error(ErrorKind::Usage,
                        "unknown option " + quoted(name) + suggestion(bare, known, "--"));
        }
        if (option->name == "--frames" && kind != RenderCommandKind::Bench &&
            kind != RenderCommandKind::Library)
            usageError(name, "is only for 'shadelab bench'");
        if (option->name == "--script" && kind != RenderCommandKind::View &&
            kind != RenderCommandKind::Library)
            usageError(name, "is only for 'shadelab view'");
        if (kind == RenderCommandKind::View &&
            (option->name == "-o" || option->name == "--output" || option->name == "--stats" ||
             option->name == "--show-tjunctions"))
            usageError(name,
                       "is not for 'shadelab view' (save a screenshot or the scene from the "
                       "window, then 'shadelab render --scene')");
        // The Python package returns the image (and the data images) rather than writing it.
        if (kind == RenderCommandKind::Library && option->name != "--scene")
            usageError(name, "is an option of the shadelab command, not of the library");
        std::string value;
        if (option->value == ValueKind::None) {
            if (inlineValue) usageError(name, "takes no value");
        } else {
            value = optionValue(name, inlineValue, args, i, false, option->hint);
        }
        applyCommandOption(flags, name, value);
    }
    return flags;
}

// The camera flags go to the scene's explicit camera, which --eye or --target creates (with the
// scene's field of view); without one, only --fov means anything (to the framing).
void applyCamera(const Flags& flags, Scene& scene) {
    bool createsCamera = false;
    for (const auto& [parameter, value] : flags.values)
        if (parameter->flag == "--eye" || parameter->flag == "--target") createsCamera = true;
    if (createsCamera && !scene.camera) {
        Camera camera;
        camera.fovYDeg = scene.fovYDeg;
        camera.projection = scene.framing.projection;
        camera.orthoHeight = scene.framing.orthoHeight;
        scene.camera = camera;
    }
    if (!scene.camera) {
        for (const std::string& name : flags.cameraFlags)
            if (findParameterByFlag(name)->access.owner == ParamOwner::Camera)
                usageError(name,
                           "needs --eye or --target (or a scene file [camera] with eye or "
                           "target): without them the camera is framed on the objects");
        return;
    }
    for (const std::string& name : flags.cameraFlags)
        if (placesAutomaticCameraOnly(findParameterByFlag(name)->key))
            usageError(name,
                       "places the automatic camera, and this one is given (--eye, --target "
                       "or a scene file [camera] with eye or target)");
    Camera& camera = *scene.camera;
    for (const auto& [parameter, value] : flags.values) {
        if (parameter->access.owner == ParamOwner::Camera) setParam(*parameter, camera, value);
        // fov, projection and ortho_height: the scene's rows set the camera's as well.
        if (parameter->table == "camera" && parameter->access.owner == ParamOwner::Scene)
            setParam(*parameter, scene, value);
    }
    if (flags.cameraFlags.empty()) return;
    try {
        validateCamera(camera);
    } catch (const Error& e) {
        std::string names;
        for (const std::string& name : flags.cameraFlags)
            if (names.find(name) == std::string::npos) names += (names.empty() ? "" : "/") + name;
        std::string message = e.what();
        if (message.rfind("camera: ", 0) == 0) message.erase(0, 8);
        usageError(names, message);
    }
}

void applyFlags(const Flags& flags, Scene& scene) {
    for (const auto& [parameter, value] : flags.values) {
        if (parameter->access.owner == ParamOwner::Scene) {
            setParam(*parameter, scene, value);
        } else if (parameter->access.owner == ParamOwner::Material) {
            for (SceneObject& object : scene.objects) setParam(*parameter, object.material, value);
        }
    }
    if (!flags.lights.empty()) scene.lights = flags.lights;
    if (flags.output) scene.output = *flags.output;
    applyCamera(flags, scene);
}

}  // namespace

RenderCommand parseRenderArgs(const std::vector<std::string>& args, RenderCommandKind kind,
                              const RenderBase& base) {
    RenderCommand command;
    // --help wins over everything else on the line, including mistakes in it.
    for (const std::string& arg : args) {
        if (arg == "--") break;
        if (arg == "--help" || arg == "-h") {
            command.help = true;
            return command;
        }
    }
    // Every flag is checked before the scene file is read, so a typo is reported at once.
    Flags flags = readFlags(args, kind);
    if (flags.script) command.scriptPath = *flags.script;
    command.stats = flags.stats;
    command.showTJunctions = flags.showTJunctions;
    if (flags.frames) command.benchFrames = *flags.frames;
    if (base.scene && flags.scenePath) usageError("--scene", "given with a scene already");
    if (base.meshName && flags.mesh)
        throw Error(ErrorKind::Usage, "unexpected argument " + quoted(*flags.mesh) +
                                          ": only one MESH can be given (a mesh is given)");
    if (base.meshName) flags.mesh = base.meshName;
    if (flags.scenePath) {
        command.scenePath = *flags.scenePath;
        command.scene = loadSceneFile(*flags.scenePath);
    } else if (base.scene) {
        command.scene = *base.scene;
    } else if (!flags.mesh) {
        command.scene = demoScene();
    }
    Scene& scene = command.scene;
    if (flags.mesh) {
        SceneObject object;
        object.mesh = *flags.mesh;
        scene.objects = {object};
    }
    applyFlags(flags, scene);

    command.outputPath = scene.output;
    if (kind == RenderCommandKind::Render && command.outputPath.empty())
        usageError("-o/--output", "missing: give -o FILE.png (or output.file in the scene file)");
    const RenderOptions& options = scene.options;
    std::string violation = imageSamplesViolation(options.width, options.height, options.ssaa);
    if (!violation.empty()) throw Error(ErrorKind::Limit, "--size/--ssaa: " + violation);
    return command;
}

}  // namespace shadelab
