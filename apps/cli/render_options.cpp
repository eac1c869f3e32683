// Parsing of the `shadelab render` / `shadelab bench` command line (render_options.h). The
// scene file, the demo scene and the flags all meet here; the value rules come from
// scene_schema.h so that a flag and its scene-file key accept the same values.
#include "render_options.h"

#include <algorithm>
#include <array>
#include <optional>
#include <string_view>

#include "shadelab/core/error.h"
#include "shadelab/core/text_parse.h"
#include "shadelab/scene/demo_scene.h"
#include "shadelab/scene/scene_file.h"
#include "shadelab/scene/scene_schema.h"

namespace shadelab {

namespace {

enum class ValueKind {
    None,      // a switch: --stats
    Required,  // --size 800x600 or --size=800x600
    Switch,    // --srgb, or --srgb=on|off (or a following on|off)
};

struct OptionSpec {
    std::string_view name;
    ValueKind value;
    std::string_view hint;  // what the value looks like, for "missing value" messages
};

constexpr std::array<OptionSpec, 37> kOptions{{
    {"--scene", ValueKind::Required, "FILE.toml"},
    {"--output", ValueKind::Required, "FILE.png"},
    {"--size", ValueKind::Required, "WxH"},
    {"--shading", ValueKind::Required, "flat|gouraud|phong"},
    {"--interpolation", ValueKind::Required, "perspective|screen"},
    {"--normals", ValueKind::Required, "auto|mean|area|angle"},
    {"--crease", ValueKind::Required, "DEG"},
    {"--eye", ValueKind::Required, "X,Y,Z"},
    {"--target", ValueKind::Required, "X,Y,Z"},
    {"--up", ValueKind::Required, "X,Y,Z"},
    {"--fov", ValueKind::Required, "DEG"},
    {"--near", ValueKind::Required, "N"},
    {"--far", ValueKind::Required, "F"},
    {"--ambient", ValueKind::Required, "R,G,B"},
    {"--light", ValueKind::Required, "\"position=X,Y,Z ...\""},
    {"--ka", ValueKind::Required, "K"},
    {"--kd", ValueKind::Required, "K"},
    {"--ks", ValueKind::Required, "K"},
    {"--shininess", ValueKind::Required, "N"},
    {"--color", ValueKind::Required, "R,G,B"},
    {"--specular-color", ValueKind::Required, "R,G,B"},
    {"--emission", ValueKind::Required, "R,G,B"},
    {"--specular", ValueKind::Required, "phong|blinn"},
    {"--two-sided", ValueKind::Required, "on|off"},
    {"--cull", ValueKind::Required, "none|back|front"},
    {"--rasterizer", ValueKind::Required, "tiled|reference"},
    {"--background", ValueKind::Required, "R,G,B"},
    {"--ssaa", ValueKind::Required, "N"},
    {"--srgb", ValueKind::Switch, ""},
    {"--threads", ValueKind::Required, "N"},
    {"--terms", ValueKind::Required, "ambient,diffuse,specular,emission"},
    {"--frames", ValueKind::Required, "N"},
    {"--script", ValueKind::Required, "FILE"},
    {"--stats", ValueKind::None, ""},
    {"--show-tjunctions", ValueKind::None, ""},
    {"--help", ValueKind::None, ""},
    {"-o", ValueKind::Required, "FILE.png"},
}};

// The long names without their dashes, for "did you mean".
std::vector<std::string_view> longOptionNames() {
    std::vector<std::string_view> names;
    for (const OptionSpec& spec : kOptions)
        if (spec.name.rfind("--", 0) == 0) names.push_back(spec.name.substr(2));
    return names;
}

const OptionSpec* findOption(std::string_view name) {
    for (const OptionSpec& spec : kOptions)
        if (spec.name == name) return &spec;
    return nullptr;
}

[[noreturn]] void usageError(std::string_view option, const std::string& message) {
    throw Error(ErrorKind::Usage, std::string(option) + ": " + message);
}

std::string quoted(std::string_view text) { return "'" + std::string(text) + "'"; }

// Everything the flags say, kept apart from the scene until the scene file (or the demo) is
// loaded, so that flags override it whatever order they come in.
struct Flags {
    std::optional<std::string> mesh, scenePath, output, script;
    std::optional<int> width, height, ssaa, threads, frames;
    std::optional<ShadingMode> shading;
    std::optional<Interpolation> interpolation;
    std::optional<NormalMethod> normals;
    std::optional<SpecularModel> specular;
    std::optional<CullMode> cull;
    std::optional<RasterizerKind> rasterizer;
    std::optional<bool> twoSided, srgb;
    std::optional<TermMask> terms;
    std::optional<float> crease, fov, nearPlane, farPlane;
    std::optional<float> ka, kd, ks, shininess;
    std::optional<Vec3> eye, target, up;
    std::optional<Vec3> ambient, background, color, specularColor, emission;
    std::vector<Light> lights;
    std::vector<std::string> cameraFlags;  // in the order given, for messages
    bool stats = false;
    bool showTJunctions = false;
};

// --- values -------------------------------------------------------------------------------

float floatValue(std::string_view option, std::string_view text,
                 const NumberRule& rule = NumberRule{}) {
    std::optional<float> value = parseFloat(text);
    if (!value) usageError(option, "expected a number, got " + quoted(text));
    std::string violation = ruleViolation(static_cast<double>(*value), rule);
    if (!violation.empty()) usageError(option, violation + ", got " + quoted(text));
    return *value;
}

int intValue(std::string_view option, std::string_view text, const NumberRule& rule) {
    std::optional<long long> value = parseInteger(text);
    if (!value) usageError(option, "expected a whole number, got " + quoted(text));
    std::string violation = ruleViolation(static_cast<double>(*value), rule);
    if (!violation.empty()) usageError(option, violation + ", got " + quoted(text));
    return static_cast<int>(*value);
}

Vec3 vectorValue(std::string_view option, std::string_view text) {
    std::optional<Vec3> value = parseVec3(text);
    if (!value)
        usageError(option,
                   "expected X,Y,Z (three numbers separated by commas), got " + quoted(text));
    return *value;
}

Vec3 colourValue(std::string_view option, std::string_view text) {
    std::optional<Vec3> value = parseVec3OrGrey(text);
    if (!value) usageError(option, "expected R,G,B or a single grey number, got " + quoted(text));
    std::string violation = colourViolation(*value);
    if (!violation.empty()) usageError(option, violation + ", got " + quoted(text));
    return *value;
}

template <class E, std::size_t N>
E nameValue(std::string_view option, std::string_view text,
            const std::array<NamedValue<E>, N>& names) {
    if (std::optional<E> value = valueFromName(names, text)) return *value;
    std::array<std::string_view, N> known = namesOf(names);
    usageError(option,
               "expected " + choiceList(names) + ", got " + quoted(text) + suggestion(text, known));
}

bool onOffValue(std::string_view option, std::string_view text) {
    if (text == "on" || text == "true") return true;
    if (text == "off" || text == "false") return false;
    usageError(option, "expected on or off, got " + quoted(text));
}

bool isOnOff(std::string_view text) {
    return text == "on" || text == "off" || text == "true" || text == "false";
}

// "WxH". A malformed size is a usage error; a well-formed one beyond kMaxImageSide is over a
// limit (exit 5), refused here before anything is sized by it.
std::pair<int, int> sizeValue(std::string_view text) {
    auto malformed = [&] {
        usageError("--size", "expected WxH with whole numbers from 1 to " +
                                 std::to_string(kMaxImageSide) + ", got " + quoted(text));
    };
    std::size_t x = text.find_first_of("xX");
    if (x == std::string_view::npos) malformed();
    std::string_view sides[2] = {text.substr(0, x), text.substr(x + 1)};
    long long values[2] = {0, 0};
    bool tooLarge = false;
    for (int i = 0; i < 2; ++i) {
        std::string_view side = sides[i];
        if (side.empty() ||
            !std::all_of(side.begin(), side.end(), [](char c) { return c >= '0' && c <= '9'; }))
            malformed();
        // Long digit strings overflow any integer; they are certainly over the limit.
        std::optional<long long> value = side.size() > 12 ? std::nullopt : parseInteger(side);
        if (!value) {
            tooLarge = true;
            continue;
        }
        values[i] = *value;
        if (*value > kMaxImageSide) tooLarge = true;
    }
    if (!tooLarge && (values[0] < 1 || values[1] < 1)) malformed();
    if (tooLarge)
        throw Error(ErrorKind::Limit, "--size: " + std::string(text) + " is over the limit of " +
                                          std::to_string(kMaxImageSide) + " pixels per side");
    return {static_cast<int>(values[0]), static_cast<int>(values[1])};
}

TermMask termsValue(std::string_view text) {
    TermMask terms{false, false, false, false};
    for (std::string_view name : splitList(text, ',')) {
        if (enableTerm(terms, name)) continue;
        std::vector<std::string_view> known(kTermNames.begin(), kTermNames.end());
        usageError("--terms", "expected a comma-separated list of " + choiceList(known) + ", got " +
                                  quoted(name) + suggestion(name, kTermNames));
    }
    return terms;
}

// "position=X,Y,Z diffuse=R,G,B ...": the [[light]] keys of the scene file, with the same
// rules, as space-separated key=value items.
Light lightValue(std::string_view text) {
    constexpr std::string_view kOption = "--light";
    std::vector<std::pair<std::string_view, std::string_view>> items;
    std::size_t at = 0;
    while (at < text.size()) {
        if (text[at] == ' ' || text[at] == '\t') {
            ++at;
            continue;
        }
        std::size_t end = text.find_first_of(" \t", at);
        if (end == std::string_view::npos) end = text.size();
        std::string_view item = text.substr(at, end - at);
        at = end;
        std::size_t equals = item.find('=');
        if (equals == std::string_view::npos || equals == 0)
            usageError(kOption,
                       "expected key=value items separated by spaces, got " + quoted(item));
        std::string_view key = item.substr(0, equals);
        if (std::find(kLightKeys.begin(), kLightKeys.end(), key) == kLightKeys.end())
            usageError(kOption, "unknown key " + quoted(key) + suggestion(key, kLightKeys));
        for (const auto& earlier : items)
            if (earlier.first == key) usageError(kOption, quoted(key) + " is given twice");
        items.emplace_back(key, item.substr(equals + 1));
    }
    if (items.empty())
        usageError(kOption, "expected key=value items such as \"position=X,Y,Z diffuse=R,G,B\"");
    auto find = [&](std::string_view key) -> std::optional<std::string_view> {
        for (const auto& item : items)
            if (item.first == key) return item.second;
        return std::nullopt;
    };

    Light light;
    if (auto type = find("type")) light.kind = nameValue("--light type", *type, kLightKindNames);
    std::string kindName(nameOf(kLightKindNames, light.kind));
    for (const auto& item : items)
        if (!lightKindUsesKey(light.kind, item.first))
            usageError(kOption, quoted(item.first) + " applies only to " +
                                    lightKindsUsingKey(item.first) + ", and this is a " + kindName +
                                    " light");
    for (std::string_view key : requiredLightKeys(light.kind))
        if (!find(key))
            usageError(kOption, "a " + kindName + " light needs " + std::string(key) + "=X,Y,Z");

    // intensity first, so that diffuse= or specular= given as well win over it.
    if (auto value = find("intensity"))
        light.diffuse = light.specular = colourValue("--light intensity", *value);
    if (auto value = find("diffuse")) light.diffuse = colourValue("--light diffuse", *value);
    if (auto value = find("specular")) light.specular = colourValue("--light specular", *value);
    if (auto value = find("position")) light.position = vectorValue("--light position", *value);
    if (auto value = find("direction")) {
        light.direction = vectorValue("--light direction", *value);
        std::string violation = directionViolation(light.direction);
        if (!violation.empty()) usageError("--light direction", violation);
    }
    if (auto value = find("attenuation")) {
        light.attenuation = vectorValue("--light attenuation", *value);
        std::string violation = attenuationViolation(light.attenuation);
        if (!violation.empty())
            usageError("--light attenuation", violation + ", got " + quoted(*value));
    }
    if (auto value = find("cutoff"))
        light.spotCutoffDeg = floatValue("--light cutoff", *value, kSpotCutoffRule);
    if (auto value = find("exponent"))
        light.spotExponent = floatValue("--light exponent", *value, kSpotExponentRule);
    return light;
}

// --- the command line ---------------------------------------------------------------------

void applyOption(Flags& flags, std::string_view name, const std::string& value) {
    if (name == "--scene") {
        if (flags.scenePath) usageError(name, "given twice; one scene file at a time");
        if (value.empty()) usageError(name, "expected a file name");
        flags.scenePath = value;
    } else if (name == "--output" || name == "-o") {
        if (value.empty()) usageError("-o/--output", "expected a file name");
        flags.output = value;
    } else if (name == "--size") {
        auto [width, height] = sizeValue(value);
        flags.width = width;
        flags.height = height;
    } else if (name == "--shading") {
        flags.shading = nameValue(name, value, kShadingNames);
    } else if (name == "--interpolation") {
        flags.interpolation = nameValue(name, value, kInterpolationNames);
    } else if (name == "--normals") {
        flags.normals = nameValue(name, value, kNormalMethodNames);
    } else if (name == "--crease") {
        flags.crease = floatValue(name, value, kCreaseRule);
    } else if (name == "--eye" || name == "--target" || name == "--up") {
        Vec3 v = vectorValue(name, value);
        (name == "--eye" ? flags.eye : name == "--target" ? flags.target : flags.up) = v;
        flags.cameraFlags.emplace_back(name);
    } else if (name == "--fov") {
        flags.fov = floatValue(name, value, kFovRule);
        flags.cameraFlags.emplace_back(name);
    } else if (name == "--near") {
        flags.nearPlane = floatValue(name, value, kNearRule);
        flags.cameraFlags.emplace_back(name);
    } else if (name == "--far") {
        flags.farPlane = floatValue(name, value);
        flags.cameraFlags.emplace_back(name);
    } else if (name == "--ambient") {
        flags.ambient = colourValue(name, value);
    } else if (name == "--light") {
        flags.lights.push_back(lightValue(value));
    } else if (name == "--ka") {
        flags.ka = floatValue(name, value, kCoefficientRule);
    } else if (name == "--kd") {
        flags.kd = floatValue(name, value, kCoefficientRule);
    } else if (name == "--ks") {
        flags.ks = floatValue(name, value, kCoefficientRule);
    } else if (name == "--shininess") {
        flags.shininess = floatValue(name, value, kShininessRule);
    } else if (name == "--color") {
        flags.color = colourValue(name, value);
    } else if (name == "--specular-color") {
        flags.specularColor = colourValue(name, value);
    } else if (name == "--emission") {
        flags.emission = colourValue(name, value);
    } else if (name == "--specular") {
        flags.specular = nameValue(name, value, kSpecularModelNames);
    } else if (name == "--two-sided") {
        flags.twoSided = onOffValue(name, value);
    } else if (name == "--cull") {
        flags.cull = nameValue(name, value, kCullModeNames);
    } else if (name == "--rasterizer") {
        flags.rasterizer = nameValue(name, value, kRasterizerNames);
    } else if (name == "--background") {
        flags.background = colourValue(name, value);
    } else if (name == "--ssaa") {
        flags.ssaa = intValue(name, value, kSsaaRule);
    } else if (name == "--srgb") {
        flags.srgb = onOffValue(name, value);
    } else if (name == "--threads") {
        flags.threads = intValue(name, value, kThreadsRule);
    } else if (name == "--terms") {
        flags.terms = termsValue(value);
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
        const OptionSpec* spec = findOption(name);
        if (!spec) {
            std::string_view bare = name.substr(std::min(name.find_first_not_of('-'), name.size()));
            std::vector<std::string_view> known = longOptionNames();
            throw Error(ErrorKind::Usage,
                        "unknown option " + quoted(name) + suggestion(bare, known, "--"));
        }
        if (spec->name == "--frames" && kind != RenderCommandKind::Bench)
            usageError(name, "is only for 'shadelab bench'");
        if (spec->name == "--script" && kind != RenderCommandKind::View)
            usageError(name, "is only for 'shadelab view'");
        if (kind == RenderCommandKind::View &&
            (spec->name == "-o" || spec->name == "--output" || spec->name == "--stats" ||
             spec->name == "--show-tjunctions"))
            usageError(name,
                       "is not for 'shadelab view' (save a screenshot or the scene from the "
                       "window, then 'shadelab render --scene')");
        std::string value;
        switch (spec->value) {
            case ValueKind::None:
                if (inlineValue) usageError(name, "takes no value");
                break;
            case ValueKind::Required:
                if (inlineValue) {
                    value = *inlineValue;
                } else if (i + 1 < args.size()) {
                    value = args[++i];
                } else {
                    usageError(name, "missing value (" + std::string(spec->hint) + ")");
                }
                break;
            case ValueKind::Switch:
                // `--srgb off` reads as meant rather than as a mesh called "off".
                if (inlineValue)
                    value = *inlineValue;
                else if (i + 1 < args.size() && isOnOff(args[i + 1]))
                    value = args[++i];
                else
                    value = "on";
                break;
        }
        applyOption(flags, name, value);
    }
    return flags;
}

void applyCamera(const Flags& flags, Scene& scene) {
    if (flags.fov) scene.fovYDeg = *flags.fov;
    if ((flags.eye || flags.target) && !scene.camera) {
        Camera camera;
        camera.fovYDeg = scene.fovYDeg;
        scene.camera = camera;
    }
    if (!scene.camera) {
        for (const std::string& name : flags.cameraFlags)
            if (name != "--fov")
                usageError(name,
                           "needs --eye or --target (or a scene file [camera] with eye or "
                           "target): without them the camera is framed on the objects");
        return;
    }
    Camera& camera = *scene.camera;
    if (flags.fov) camera.fovYDeg = *flags.fov;
    if (flags.eye) camera.eye = *flags.eye;
    if (flags.target) camera.target = *flags.target;
    if (flags.up) camera.up = *flags.up;
    if (flags.nearPlane) camera.nearPlane = *flags.nearPlane;
    if (flags.farPlane) camera.farPlane = *flags.farPlane;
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
    RenderOptions& options = scene.options;
    if (flags.width) options.width = *flags.width;
    if (flags.height) options.height = *flags.height;
    if (flags.ssaa) options.ssaa = *flags.ssaa;
    if (flags.threads) options.threads = *flags.threads;
    if (flags.shading) options.shading = *flags.shading;
    if (flags.interpolation) options.interpolation = *flags.interpolation;
    if (flags.normals) options.normals = *flags.normals;
    if (flags.crease) options.creaseDeg = *flags.crease;
    if (flags.specular) options.specular = *flags.specular;
    if (flags.twoSided) options.twoSided = *flags.twoSided;
    if (flags.cull) options.cull = *flags.cull;
    if (flags.rasterizer) options.rasterizer = *flags.rasterizer;
    if (flags.background) options.background = *flags.background;
    if (flags.srgb) options.srgb = *flags.srgb;
    if (flags.terms) options.terms = *flags.terms;
    if (flags.ambient) scene.ambient = *flags.ambient;
    if (!flags.lights.empty()) scene.lights = flags.lights;
    if (flags.output) scene.output = *flags.output;
    for (SceneObject& object : scene.objects) {
        Material& material = object.material;
        if (flags.ka) material.ka = *flags.ka;
        if (flags.kd) material.kd = *flags.kd;
        if (flags.ks) material.ks = *flags.ks;
        if (flags.shininess) material.shininess = *flags.shininess;
        if (flags.color) material.color = *flags.color;
        if (flags.specularColor) material.specularColor = *flags.specularColor;
        if (flags.emission) material.emission = *flags.emission;
    }
    applyCamera(flags, scene);
}

}  // namespace

RenderCommand parseRenderArgs(const std::vector<std::string>& args, RenderCommandKind kind) {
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
    if (flags.scenePath) {
        command.scenePath = *flags.scenePath;
        command.scene = loadSceneFile(*flags.scenePath);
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

std::string renderHelpText() {
    return std::string(R"(Usage: shadelab render [MESH] [--scene FILE.toml] [options] -o OUT.png
       shadelab bench  [MESH] [--scene FILE.toml] [options] [--frames N]

Renders MESH (a .obj .ply .stl .off file, or a primitive such as sphere:32:64, cube,
plane:8, torus:1:0.3) or the scene file with the classic local illumination model
  I = E + k_a I_a O_d + sum over lights of f_att (k_d I_d (N.L) O_d + k_s I_s (R.V)^n O_s)
With neither MESH nor --scene it renders a built-in demo scene. The scene file is applied
first and every flag overrides it; MESH replaces the scene's objects with that one mesh.
Each option takes its value as `--opt value` or `--opt=value`. A colour R,G,B may also be
one grey number.

Input and output
  --scene FILE.toml        scene file (schema below)
  -o, --output FILE.png    image to write; required for render unless the scene file
                           sets output.file
  --size WxH               image size in pixels, 1 to 16384 per side      [800x600]
  --ssaa N                 N x N samples per pixel, box filtered, 1 to 16  [1]
                           (W x H x N^2 at most )") +
           std::to_string(kMaxImageSamples) + R"( samples)
  --srgb                   encode the image as sRGB (also --srgb=on|off)   [off: linear]
  --background R,G,B       background colour                              [0,0,0]
  --threads N              worker threads, 0 = all cores                   [0]
  --stats                  print the render counters afterwards
  --show-tjunctions        mark the meshes' T-junction vertices in the image (see
                           'shadelab mesh check')
  --frames N               bench only: frames to time                      [10]

Shading
  --shading flat|gouraud|phong           per face, vertex or pixel        [phong]
  --interpolation perspective|screen     attribute interpolation   [perspective]
  --normals auto|mean|area|angle         vertex normals; auto = the file's if it has
                                         them, else mean                  [auto]
  --crease DEG                           split normals across edges sharper than DEG,
                                         0 to 180 (180 = never)          [180]
  --specular phong|blinn                 (R.V)^n or (N.H)^n              [phong]
  --two-sided on|off                     light back faces by the flipped normal  [on]
  --cull none|back|front                 face culling                     [none]
  --rasterizer tiled|reference           the fast tiled rasterizer, or the simple
                                         reference it is tested against (same image)
                                                                          [tiled]
  --terms LIST                           show only these terms, any of
                                         ambient,diffuse,specular,emission
                                                                          [all]

Camera (default: framed on the objects' bounds)
  --eye X,Y,Z  --target X,Y,Z  --up X,Y,Z          [0,1,0 for up]
  --fov DEG                vertical field of view, between 0 and 180    [45]
  --near N  --far F        clip planes, 0 < N < F                       [0.1, 100]
  --up, --near and --far need --eye or --target (or a camera in the scene file).

Lights
  --ambient R,G,B          ambient intensity I_a                          [1,1,1]
  --light "KEY=VALUE ..."  a light; repeatable. The first --light replaces the scene's
                           lights. Without any light: one white light near the camera.
      type=point|directional|spot                                       [point]
      position=X,Y,Z       point and spot lights (required for them)
      direction=X,Y,Z      the way the light travels; directional and spot (required)
      diffuse=R,G,B  specular=R,G,B   I_d and I_s                        [1,1,1]
      intensity=R,G,B      sets diffuse and specular together
      attenuation=A,B,C    f_att = min(1, 1 / (A + B d + C d^2)); point, spot  [1,0,0]
      cutoff=DEG           spot cone half-angle, 0 to 90                  [30]
      exponent=E           spot falloff exponent, >= 0                    [0]

Material (applies to every object)
  --ka K  --kd K  --ks K   ambient, diffuse, specular coefficients   [0.1, 0.7, 0.5]
  --shininess N            specular exponent n                            [32]
  --color R,G,B            object colour O_d                              [1,1,1]
  --specular-color R,G,B   specular colour O_s                            [1,1,1]
  --emission R,G,B         emitted colour, added unlit                    [0,0,0]

Scene file (TOML; every key optional except object.mesh)
  ambient = [1, 1, 1]
  [output]  file, size = [W, H] (or width, height), ssaa, srgb, background
  [render]  shading, interpolation, normals, crease, specular, two_sided (true|false),
            cull, terms = ["ambient", ...], threads
  [camera]  eye, target, up, fov, near, far   (fov alone keeps the automatic framing)
  [[light]] type, position, direction, diffuse, specular, intensity, attenuation,
            cutoff, exponent
  [[object]] mesh (relative to the scene file), translate = [x, y, z],
            rotate = [x_deg, y_deg, z_deg] or [[ax, ay, az, deg], ...],
            scale = s or [x, y, z]; or matrix = 4 rows of 4 numbers instead
  [object.material] ka, kd, ks, shininess, color, specular_color, emission
  Colours are [r, g, b] or one grey number.

Exit codes
  0 success   1 internal error   2 usage error   3 unreadable or invalid input
  4 the output could not be written   5 over a limit (image size, mesh size)

Example
  shadelab render bunny.obj --shading gouraud --size 1024x768 --ssaa 2 \
      --light "position=2,3,4 diffuse=1,0.9,0.8 attenuation=1,0.05,0" \
      --ks 0.8 --shininess 64 --color 0.8,0.2,0.2 -o bunny.png
)";
}

}  // namespace shadelab
