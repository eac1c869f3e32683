// Reading and writing the TOML scene file (schema in scene_file.h). toml++ is included only
// here: it is slow to compile, and no other file needs to know the format.
#include "shadelab/scene/scene_file.h"

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <span>
#include <sstream>
#include <vector>

#include "shadelab/core/error.h"
#include "shadelab/core/text_parse.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/scene/scene_schema.h"

namespace shadelab {

namespace {

namespace fs = std::filesystem;

using KeyList = std::span<const std::string_view>;

constexpr std::array<std::string_view, 6> kTopLevelKeys{"ambient", "output", "render",
                                                        "camera",  "light",  "object"};
constexpr std::array<std::string_view, 7> kOutputKeys{"file", "size", "width",     "height",
                                                      "ssaa", "srgb", "background"};
constexpr std::array<std::string_view, 10> kRenderKeys{
    "shading",   "interpolation", "normals", "crease",  "specular",
    "two_sided", "cull",          "terms",   "threads", "rasterizer"};
constexpr std::array<std::string_view, 6> kCameraKeys{"eye", "target", "up", "fov", "near", "far"};
constexpr std::array<std::string_view, 6> kObjectKeys{"mesh",  "translate", "rotate",
                                                      "scale", "matrix",    "material"};
constexpr std::array<std::string_view, 7> kMaterialKeys{
    "ka", "kd", "ks", "shininess", "color", "specular_color", "emission"};

std::vector<std::string_view> termNames() { return {kTermNames.begin(), kTermNames.end()}; }

std::string_view typeName(toml::node_type type) {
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

std::string formatDouble(double v) {
    char buffer[64];
    auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    (void)ec;
    return std::string(buffer, end);
}

// A key or string from the file (or a toml++ message, which quotes the character it stopped at
// as it is) as it may appear inside a one-line message: cut to maxShown characters, with control
// characters (a quoted key may hold "\n") written as \xNN.
std::string shown(std::string_view text, std::size_t maxShown = 40) {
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

bool isEarlier(const toml::source_position& a, const toml::source_position& b) {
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

// Reads one parsed document into a Scene. Every error names the file, the position toml++
// recorded for the offending key or value, and the key.
class SceneReader {
public:
    explicit SceneReader(const std::string& path) : path_(path) {}

    Scene read(const toml::table& root) const {
        checkTopLevelKeys(root);
        Scene scene;
        if (const toml::node* node = root.get("ambient"))
            scene.ambient = readColour(*node, {"ambient", ""});
        if (const toml::node* node = root.get("output"))
            readOutput(tableOf(*node, {"output", ""}), scene);
        if (const toml::node* node = root.get("render"))
            readRender(tableOf(*node, {"render", ""}), scene.options);
        if (const toml::node* node = root.get("camera"))
            readCamera(tableOf(*node, {"camera", ""}), scene);
        if (const toml::node* node = root.get("light"))
            for (const toml::table* light : tablesOf(*node, "light"))
                scene.lights.push_back(readLight(*light));
        if (const toml::node* node = root.get("object"))
            for (const toml::table* object : tablesOf(*node, "object"))
                scene.objects.push_back(readObject(*object));
        if (scene.objects.empty())
            throw Error(ErrorKind::Input, path_ + ": no [[object]] in the scene");
        return scene;
    }

    [[noreturn]] void fail(const toml::source_region& where, const std::string& message,
                           ErrorKind kind = ErrorKind::Input) const {
        std::string text = path_;
        if (where.begin.line > 0) {
            text += ":" + std::to_string(where.begin.line);
            if (where.begin.column > 0) text += ":" + std::to_string(where.begin.column);
        }
        throw Error(kind, text + ": " + message);
    }

private:
    const std::string& path_;

    // --- keys -----------------------------------------------------------------------------

    // The unknown key that comes first in the file, so that fixing errors top to bottom works.
    static const toml::key* firstUnknownKey(const toml::table& table, KeyList known) {
        const toml::key* first = nullptr;
        for (auto&& [key, node] : table) {
            (void)node;
            if (std::find(known.begin(), known.end(), key.str()) != known.end()) continue;
            if (!first || isEarlier(key.source().begin, first->source().begin)) first = &key;
        }
        return first;
    }

    void checkKeys(const toml::table& table, KeyList known, std::string_view tableName) const {
        const toml::key* unknown = firstUnknownKey(table, known);
        if (!unknown) return;
        fail(unknown->source(), "unknown key '" + shown(unknown->str()) + "' in " +
                                    std::string(tableName) + suggestion(unknown->str(), known));
    }

    // At the top level a mistyped name is usually a table header ([outptu], [[lights]]), so
    // the message and the suggestion are spelled the way the header is.
    void checkTopLevelKeys(const toml::table& root) const {
        const toml::key* unknown = firstUnknownKey(root, kTopLevelKeys);
        if (!unknown) return;
        const toml::node* node = root.get(unknown->str());
        std::string open = "'", close = "'", what = "key";
        if (node->is_table()) {
            open = "[", close = "]", what = "table";
        } else if (node->is_array_of_tables()) {
            open = "[[", close = "]]", what = "table";
        }
        std::string message = "unknown " + what + " " + open + shown(unknown->str()) + close;
        std::string nearest = nearestName(unknown->str(), kTopLevelKeys);
        if (!nearest.empty()) {
            if (nearest == "light" || nearest == "object")
                open = "[[", close = "]]";
            else if (nearest == "ambient")
                open = "'", close = "'";
            else
                open = "[", close = "]";
            message += " (did you mean " + open + nearest + close + "?)";
        }
        fail(unknown->source(), message);
    }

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

    template <class E, std::size_t N>
    E readName(const toml::node& node, const Field& field,
               const std::array<NamedValue<E>, N>& names) const {
        const auto* value = node.as_string();
        if (!value) failType(node, field, "a string: " + choiceList(names));
        if (std::optional<E> result = valueFromName(names, value->get())) return *result;
        std::array<std::string_view, N> known = namesOf(names);
        fail(node.source(), field.name() + " must be " + choiceList(names) + ", got '" +
                                shown(value->get()) + "'" + suggestion(value->get(), known));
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

    // --- tables ---------------------------------------------------------------------------

    void readOutput(const toml::table& table, Scene& scene) const {
        constexpr std::string_view kName = "[output]";
        checkKeys(table, kOutputKeys, kName);
        RenderOptions& options = scene.options;
        if (const toml::node* node = table.get("file"))
            scene.output = readString(*node, {"file", kName});
        if (const toml::node* node = table.get("size")) {
            if (table.contains("width") || table.contains("height"))
                fail(node->source(),
                     "'size' in [output] and 'width'/'height' say the same thing: "
                     "give one of them");
            const toml::array* array = node->as_array();
            if (!array || array->size() != 2)
                fail(node->source(), "'size' in [output] must be [width, height]");
            options.width = readInt(*array->get(0), {"size", kName}, kImageSideRule);
            options.height = readInt(*array->get(1), {"size", kName}, kImageSideRule);
        }
        if (const toml::node* node = table.get("width"))
            options.width = readInt(*node, {"width", kName}, kImageSideRule);
        if (const toml::node* node = table.get("height"))
            options.height = readInt(*node, {"height", kName}, kImageSideRule);
        if (const toml::node* node = table.get("ssaa"))
            options.ssaa = readInt(*node, {"ssaa", kName}, kSsaaRule);
        if (const toml::node* node = table.get("srgb"))
            options.srgb = readBool(*node, {"srgb", kName});
        if (const toml::node* node = table.get("background"))
            options.background = readColour(*node, {"background", kName});
        std::string violation = imageSamplesViolation(options.width, options.height, options.ssaa);
        if (!violation.empty()) fail(table.source(), violation, ErrorKind::Limit);
    }

    void readRender(const toml::table& table, RenderOptions& options) const {
        constexpr std::string_view kName = "[render]";
        checkKeys(table, kRenderKeys, kName);
        if (const toml::node* node = table.get("shading"))
            options.shading = readName(*node, {"shading", kName}, kShadingNames);
        if (const toml::node* node = table.get("interpolation"))
            options.interpolation = readName(*node, {"interpolation", kName}, kInterpolationNames);
        if (const toml::node* node = table.get("normals"))
            options.normals = readName(*node, {"normals", kName}, kNormalMethodNames);
        if (const toml::node* node = table.get("crease"))
            options.creaseDeg = readFloat(*node, {"crease", kName}, kCreaseRule);
        if (const toml::node* node = table.get("specular"))
            options.specular = readName(*node, {"specular", kName}, kSpecularModelNames);
        if (const toml::node* node = table.get("two_sided"))
            options.twoSided = readBool(*node, {"two_sided", kName});
        if (const toml::node* node = table.get("cull"))
            options.cull = readName(*node, {"cull", kName}, kCullModeNames);
        if (const toml::node* node = table.get("rasterizer"))
            options.rasterizer = readName(*node, {"rasterizer", kName}, kRasterizerNames);
        if (const toml::node* node = table.get("terms")) options.terms = readTerms(*node);
        if (const toml::node* node = table.get("threads"))
            options.threads = readInt(*node, {"threads", kName}, kThreadsRule);
    }

    TermMask readTerms(const toml::node& node) const {
        const Field field{"terms", "[render]"};
        const toml::array* array = node.as_array();
        if (!array) failType(node, field, "an array of term names");
        TermMask terms{false, false, false, false};
        for (const toml::node& element : *array) {
            const auto* name = element.as_string();
            if (!name) failType(element, field, "an array of strings");
            if (!enableTerm(terms, name->get()))
                fail(element.source(), "'terms' in [render] lists '" + shown(name->get()) +
                                           "', which is not " + choiceList(termNames()) +
                                           suggestion(name->get(), kTermNames));
        }
        return terms;
    }

    void readCamera(const toml::table& table, Scene& scene) const {
        constexpr std::string_view kName = "[camera]";
        checkKeys(table, kCameraKeys, kName);
        if (const toml::node* node = table.get("fov"))
            scene.fovYDeg = readFloat(*node, {"fov", kName}, kFovRule);
        // Without eye or target the camera is framed on the objects at render time, which
        // chooses its own up and clip planes; only the field of view carries over.
        if (!table.contains("eye") && !table.contains("target")) {
            for (std::string_view key : {"up", "near", "far"})
                if (const toml::node* node = table.get(key))
                    fail(node->source(), "'" + std::string(key) +
                                             "' in [camera] needs 'eye' or 'target' (without "
                                             "them the camera is framed on the objects)");
            return;
        }
        Camera camera;
        camera.fovYDeg = scene.fovYDeg;
        if (const toml::node* node = table.get("eye")) camera.eye = readVec3(*node, {"eye", kName});
        if (const toml::node* node = table.get("target"))
            camera.target = readVec3(*node, {"target", kName});
        if (const toml::node* node = table.get("up")) camera.up = readVec3(*node, {"up", kName});
        if (const toml::node* node = table.get("near"))
            camera.nearPlane = readFloat(*node, {"near", kName}, kNearRule);
        if (const toml::node* node = table.get("far"))
            camera.farPlane = readFloat(*node, {"far", kName});
        try {
            validateCamera(camera);
        } catch (const Error& e) {
            std::string message = e.what();
            if (message.rfind("camera: ", 0) == 0) message.erase(0, 8);
            fail(table.source(), std::string(kName) + ": " + message);
        }
        scene.camera = camera;
    }

    Light readLight(const toml::table& table) const {
        constexpr std::string_view kName = "[[light]]";
        checkKeys(table, kLightKeys, kName);
        Light light;
        if (const toml::node* node = table.get("type"))
            light.kind = readName(*node, {"type", kName}, kLightKindNames);
        std::string kindName(nameOf(kLightKindNames, light.kind));
        for (std::string_view key : kLightKeys) {
            const toml::node* node = table.get(key);
            if (node && !lightKindUsesKey(light.kind, key))
                fail(node->source(), "'" + std::string(key) + "' in [[light]] applies only to " +
                                         lightKindsUsingKey(key) + ", and this is a " + kindName +
                                         " light");
        }
        for (std::string_view key : requiredLightKeys(light.kind))
            if (!table.contains(key))
                fail(table.source(),
                     "[[light]] of type " + kindName + " needs '" + std::string(key) + "'");
        if (const toml::node* node = table.get("intensity"))
            light.diffuse = light.specular = readColour(*node, {"intensity", kName});
        if (const toml::node* node = table.get("diffuse"))
            light.diffuse = readColour(*node, {"diffuse", kName});
        if (const toml::node* node = table.get("specular"))
            light.specular = readColour(*node, {"specular", kName});
        if (const toml::node* node = table.get("position"))
            light.position = readVec3(*node, {"position", kName});
        if (const toml::node* node = table.get("direction")) {
            light.direction = readVec3(*node, {"direction", kName});
            std::string violation = directionViolation(light.direction);
            if (!violation.empty()) fail(node->source(), "'direction' in [[light]] " + violation);
        }
        if (const toml::node* node = table.get("attenuation")) {
            light.attenuation = readVec3(*node, {"attenuation", kName});
            std::string violation = attenuationViolation(light.attenuation);
            if (!violation.empty())
                fail(node->source(), "'attenuation' in [[light]] " + violation + ", got [" +
                                         formatVec3(light.attenuation) + "]");
        }
        if (const toml::node* node = table.get("cutoff"))
            light.spotCutoffDeg = readFloat(*node, {"cutoff", kName}, kSpotCutoffRule);
        if (const toml::node* node = table.get("exponent"))
            light.spotExponent = readFloat(*node, {"exponent", kName}, kSpotExponentRule);
        return light;
    }

    std::string resolveMeshPath(const std::string& mesh) const {
        if (isPrimitiveSpec(mesh)) return mesh;
        fs::path meshPath(mesh);
        fs::path folder = fs::path(path_).parent_path();
        if (meshPath.is_absolute() || folder.empty()) return mesh;
        return (folder / meshPath).lexically_normal().string();
    }

    SceneObject readObject(const toml::table& table) const {
        constexpr std::string_view kName = "[[object]]";
        checkKeys(table, kObjectKeys, kName);
        SceneObject object;
        const toml::node* mesh = table.get("mesh");
        if (!mesh)
            fail(table.source(),
                 "[[object]] needs 'mesh' (a file or a primitive such as "
                 "\"sphere:32:64\")");
        object.mesh = resolveMeshPath(readString(*mesh, {"mesh", kName}));
        object.worldFromObject = readTransform(table);
        if (const toml::node* node = table.get("material"))
            object.material = readMaterial(tableOf(*node, {"material", kName}));
        return object;
    }

    Mat4 readTransform(const toml::table& table) const {
        constexpr std::string_view kName = "[[object]]";
        if (const toml::node* node = table.get("matrix")) {
            for (std::string_view key : {"translate", "rotate", "scale"})
                if (table.contains(key))
                    fail(node->source(),
                         "'matrix' in [[object]] replaces translate, rotate and "
                         "scale: give either the matrix or those");
            return readMatrix(*node);
        }
        // translate * rotate * scale, each multiplied in only when given, so that a file with
        // a translate alone reads back the exact matrix sceneToToml wrote.
        Mat4 worldFromObject;
        if (const toml::node* node = table.get("translate"))
            worldFromObject = translation(readVec3(*node, {"translate", kName}));
        if (const toml::node* node = table.get("rotate"))
            worldFromObject = worldFromObject * readRotation(*node);
        if (const toml::node* node = table.get("scale")) {
            Vec3 scale;
            const Field field{"scale", kName};
            if (node->is_number())
                scale = Vec3(readFloat(*node, field));
            else if (node->is_array())
                scale = readVec3(*node, field);
            else
                failType(*node, field, "a number or [sx, sy, sz]");
            if (scale.x == 0.0f || scale.y == 0.0f || scale.z == 0.0f)
                fail(node->source(), "'scale' in [[object]] must not have a zero component");
            worldFromObject = worldFromObject * scaling(scale);
        }
        return worldFromObject;
    }

    Mat4 axisAngle(const toml::node& node, const Field& field) const {
        std::vector<float> v = readNumbers(node, field, 4, "[axis_x, axis_y, axis_z, degrees]");
        Vec3 axis{v[0], v[1], v[2]};
        if (!(length(axis) > 0.0f))
            fail(node.source(), field.name() + ": the rotation axis must not be the zero vector");
        return rotation(axis, v[3]);
    }

    Mat4 readRotation(const toml::node& node) const {
        const Field field{"rotate", "[[object]]"};
        constexpr std::string_view kShapes =
            "[x_deg, y_deg, z_deg], [axis_x, axis_y, axis_z, deg] or a list of "
            "[axis_x, axis_y, axis_z, deg]";
        const toml::array* array = node.as_array();
        if (!array || array->empty()) failType(node, field, kShapes);
        if (array->get(0)->is_array()) {
            // Listed rotations apply in order: the first listed is applied to the object first.
            Mat4 r;
            for (const toml::node& element : *array) r = axisAngle(element, field) * r;
            return r;
        }
        if (array->size() == 4) return axisAngle(node, field);
        if (array->size() != 3)
            fail(node.source(), field.name() + " must be " + std::string(kShapes));
        std::vector<float> deg = readNumbers(node, field, 3, kShapes);
        // About x first, then y, then z, all about the fixed world axes.
        return rotation({0, 0, 1}, deg[2]) * rotation({0, 1, 0}, deg[1]) *
               rotation({1, 0, 0}, deg[0]);
    }

    Mat4 readMatrix(const toml::node& node) const {
        const Field field{"matrix", "[[object]]"};
        constexpr std::string_view kShape = "4 rows of 4 numbers [[...], [...], [...], [...]]";
        const toml::array* rows = node.as_array();
        if (!rows) failType(node, field, kShape);
        if (rows->size() != 4)
            fail(node.source(), field.name() + " must be " + std::string(kShape));
        Mat4 m;
        for (int row = 0; row < 4; ++row) {
            std::vector<float> v = readNumbers(*rows->get(row), field, 4, "a row of 4 numbers");
            for (int column = 0; column < 4; ++column) m.at(row, column) = v[column];
        }
        // The renderer transforms normals by the inverse transpose of the 3x3 part and points
        // without a perspective divide, so only affine, invertible matrices mean anything.
        if (m.at(3, 0) != 0.0f || m.at(3, 1) != 0.0f || m.at(3, 2) != 0.0f || m.at(3, 3) != 1.0f)
            fail(node.source(), field.name() + ": the last row must be [0, 0, 0, 1]");
        Mat4 inverse;
        if (!invert(m, inverse)) fail(node.source(), field.name() + " is singular");
        return m;
    }

    Material readMaterial(const toml::table& table) const {
        constexpr std::string_view kName = "[object.material]";
        checkKeys(table, kMaterialKeys, kName);
        Material material;
        if (const toml::node* node = table.get("ka"))
            material.ka = readFloat(*node, {"ka", kName}, kCoefficientRule);
        if (const toml::node* node = table.get("kd"))
            material.kd = readFloat(*node, {"kd", kName}, kCoefficientRule);
        if (const toml::node* node = table.get("ks"))
            material.ks = readFloat(*node, {"ks", kName}, kCoefficientRule);
        if (const toml::node* node = table.get("shininess"))
            material.shininess = readFloat(*node, {"shininess", kName}, kShininessRule);
        if (const toml::node* node = table.get("color"))
            material.color = readColour(*node, {"color", kName});
        if (const toml::node* node = table.get("specular_color"))
            material.specularColor = readColour(*node, {"specular_color", kName});
        if (const toml::node* node = table.get("emission"))
            material.emission = readColour(*node, {"emission", kName});
        return material;
    }
};

// --- before toml++ ---------------------------------------------------------------------------

// toml++ 3.3 (Debian 12's) reaches __builtin_unreachable, undefined behaviour, when it asks
// whether certain non-ASCII characters are whitespace: U+00A1 to U+0499 among them, as in
// "fov = 45°" (toml++ issues 190 and 295, fixed upstream after 3.3). It asks that only outside
// strings and comments, where TOML allows nothing but ASCII anyway, and of the first character
// after a line-ending backslash in a multi-line string. This scan refuses such characters there
// first, with their position, so that toml++ never meets them.
class NonAsciiScan {
public:
    NonAsciiScan(std::string_view text, const std::string& path) : text_(text), path_(path) {}

    void run() {
        // A quote starts a string only where TOML can have one: not inside a bare token (a
        // number, a word, a key), which toml++ reads as one through anything that does not end
        // a value (44['x' or [0a="x"), testing each of its characters for whitespace on the
        // way. What ends a bare token depends on whether a key or a value is being read: '='
        // ends a key, while in a value only blanks, ',', ']', '}' and comments do.
        bool inBareToken = false;
        bool inValue = false;  // after the '=' of a key = value pair
        std::string nesting;   // the '[' and '{' open in the value
        while (i_ < text_.size()) {
            unsigned char c = byte(i_);
            if (c == '#') {
                while (i_ < text_.size() && text_[i_] != '\n') step();
                inBareToken = false;
                continue;
            }
            if ((c == '"' || c == '\'') && !inBareToken) {
                skipString(static_cast<char>(c));
                inBareToken = true;  // a quote right after a string starts none either
                continue;
            }
            if (c >= 0x80)
                fail("is not allowed here: outside strings and comments a TOML file is ASCII");
            if (c == '\n' && nesting.empty()) {
                inValue = false;
                inBareToken = false;
            } else if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
                inBareToken = false;
            } else if (!inValue) {
                // A key, or a [table] header.
                if (c == '=') inValue = true;
                inBareToken = !(c == '=' || c == '.' || c == '[' || c == ']' || c == ',' ||
                                c == '{' || c == '}');
                if (c == '}' && !nesting.empty()) {  // an empty inline table
                    nesting.pop_back();
                    inValue = true;
                }
            } else if (c == ',') {
                inBareToken = false;
                if (!nesting.empty() && nesting.back() == '{') inValue = false;
            } else if (c == ']' || c == '}') {
                inBareToken = false;
                if (!nesting.empty()) nesting.pop_back();
            } else if ((c == '[' || c == '{') && !inBareToken) {
                nesting.push_back(static_cast<char>(c));
                if (c == '{') inValue = false;  // keys first inside an inline table
            } else {
                inBareToken = true;
            }
            step();
        }
    }

private:
    unsigned char byte(std::size_t i) const { return static_cast<unsigned char>(text_[i]); }
    bool startsWith(std::string_view s) const { return text_.substr(i_, s.size()) == s; }

    // One byte on, keeping the line and the column (in characters, as toml++ counts them).
    void step() {
        unsigned char c = byte(i_++);
        if (c == '\n') {
            ++line_;
            column_ = 1;
        } else if ((c & 0xC0) != 0x80) {
            ++column_;
        }
    }

    void skipString(char quote) {
        const std::string triple(3, quote);
        bool multiLine = startsWith(triple);
        for (int k = multiLine ? 3 : 1; k > 0; --k) step();
        while (i_ < text_.size()) {
            char c = text_[i_];
            if (multiLine && startsWith(triple)) {
                // Up to two more quotes belong to the string: """a""""" ends in a"".
                for (int k = 0; k < 5 && i_ < text_.size() && text_[i_] == quote; ++k) step();
                return;
            }
            if (!multiLine && (c == quote || c == '\n')) {
                step();  // the end, or a line break toml++ will refuse
                return;
            }
            if (quote == '"' && c == '\\') {
                step();
                skipAfterBackslash(multiLine);
                continue;
            }
            step();
        }
    }

    // After a backslash in a basic string. toml++ tests the escaped character for whitespace,
    // and in a multi-line string so it does the blanks after it and, past a line-ending
    // backslash, every character up to the next one that is not whitespace. A valid escape
    // is ASCII, so a non-ASCII character at any of those places is refused.
    void skipAfterBackslash(bool multiLine) {
        auto isBlank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
        auto checkAscii = [&] {
            if (i_ < text_.size() && byte(i_) >= 0x80)
                fail("after a backslash in a string is not supported (and no escape)");
        };
        checkAscii();
        if (!multiLine) {
            if (i_ < text_.size() && text_[i_] != '\n') step();  // the escaped character
            return;
        }
        std::size_t j = i_;
        while (j < text_.size() && isBlank(text_[j])) ++j;
        if (j == text_.size() || text_[j] != '\n') {
            // An ordinary escape, or blanks that toml++ will refuse: one more character is
            // tested after the blanks.
            bool blanks = j > i_;
            while (i_ < j) step();
            checkAscii();
            if (!blanks && i_ < text_.size() && text_[i_] != '\n') step();  // the escaped one
            return;
        }
        while (i_ < text_.size() && (isBlank(text_[i_]) || text_[i_] == '\n')) step();
        checkAscii();
    }

    [[noreturn]] void fail(const std::string& what) const {
        throw Error(ErrorKind::Input, path_ + ":" + std::to_string(line_) + ":" +
                                          std::to_string(column_) + ": " + describe() + " " + what);
    }

    // "the character U+00B0", or "the byte 0xFF" where the text is not UTF-8 there.
    std::string describe() const {
        unsigned char lead = byte(i_);
        int extra = lead >= 0xF0 ? 3 : lead >= 0xE0 ? 2 : lead >= 0xC0 ? 1 : -1;
        char buffer[32];
        std::uint32_t codePoint = lead & (0x3F >> std::max(extra, 0));
        bool valid = extra > 0 && lead < 0xF8 && i_ + extra < text_.size();
        for (int k = 1; valid && k <= extra; ++k) {
            unsigned char next = byte(i_ + static_cast<std::size_t>(k));
            valid = (next & 0xC0) == 0x80;
            codePoint = (codePoint << 6) | (next & 0x3F);
        }
        if (valid) {
            std::snprintf(buffer, sizeof buffer, "the character U+%04X", codePoint);
        } else {
            std::snprintf(buffer, sizeof buffer, "the byte 0x%02X", lead);
        }
        return buffer;
    }

    std::string_view text_;
    const std::string& path_;
    std::size_t i_ = 0;
    long line_ = 1, column_ = 1;
};

// --- writing ------------------------------------------------------------------------------

std::string tomlString(std::string_view text) {
    std::string out = "\"";
    for (char c : text) {
        auto byte = static_cast<unsigned char>(c);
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
            case '\r':
                out += "\\r";
                break;
            default:
                if (byte < 0x20 || byte == 0x7f) {
                    char buffer[8];
                    std::snprintf(buffer, sizeof buffer, "\\u%04x", byte);
                    out += buffer;
                } else {
                    out += c;
                }
        }
    }
    return out + "\"";
}

std::string tomlVec3(Vec3 v) {
    return "[" + formatFloat(v.x) + ", " + formatFloat(v.y) + ", " + formatFloat(v.z) + "]";
}

// One number for a grey (or a uniform scale), as a person would write it.
std::string tomlColour(Vec3 v) {
    if (v.x == v.y && v.y == v.z) return formatFloat(v.x);
    return tomlVec3(v);
}

// translate * scale with no rotation: the 3x3 part diagonal with a non-zero diagonal, and the
// last row (0, 0, 0, 1). Reading translate and scale back multiplies T by S, which reproduces
// every element exactly (each is one product with 1 plus zeros), except that a -0 translation
// would come back as +0; such a matrix is written as a matrix instead.
bool isTranslateScale(const Mat4& m) {
    for (int row = 0; row < 4; ++row)
        for (int column = 0; column < 3; ++column) {
            float value = m.at(row, column);
            if (row == column ? (value == 0.0f || !std::isfinite(value)) : value != 0.0f)
                return false;
        }
    for (int row = 0; row < 3; ++row)
        if (m.at(row, 3) == 0.0f && std::signbit(m.at(row, 3))) return false;
    return m.at(3, 3) == 1.0f;
}

void writeLight(std::ostringstream& out, const Light& light) {
    out << "\n[[light]]\n";
    out << "type = " << tomlString(nameOf(kLightKindNames, light.kind)) << "\n";
    if (lightKindUsesKey(light.kind, "position"))
        out << "position = " << tomlVec3(light.position) << "\n";
    if (lightKindUsesKey(light.kind, "direction"))
        out << "direction = " << tomlVec3(light.direction) << "\n";
    out << "diffuse = " << tomlColour(light.diffuse) << "\n";
    out << "specular = " << tomlColour(light.specular) << "\n";
    if (lightKindUsesKey(light.kind, "attenuation"))
        out << "attenuation = " << tomlVec3(light.attenuation) << "\n";
    if (lightKindUsesKey(light.kind, "cutoff"))
        out << "cutoff = " << formatFloat(light.spotCutoffDeg) << "\n";
    if (lightKindUsesKey(light.kind, "exponent"))
        out << "exponent = " << formatFloat(light.spotExponent) << "\n";
}

void writeObject(std::ostringstream& out, const SceneObject& object) {
    out << "\n[[object]]\n";
    out << "mesh = " << tomlString(object.mesh) << "\n";
    const Mat4& m = object.worldFromObject;
    if (isTranslateScale(m)) {
        Vec3 t{m.at(0, 3), m.at(1, 3), m.at(2, 3)};
        Vec3 scale{m.at(0, 0), m.at(1, 1), m.at(2, 2)};
        if (!(t == Vec3{0, 0, 0})) out << "translate = " << tomlVec3(t) << "\n";
        if (!(scale == Vec3{1, 1, 1})) out << "scale = " << tomlColour(scale) << "\n";
    } else {
        out << "matrix = [\n";
        for (int row = 0; row < 4; ++row) {
            out << "    [";
            for (int column = 0; column < 4; ++column)
                out << (column ? ", " : "") << formatFloat(m.at(row, column));
            out << "],\n";
        }
        out << "]\n";
    }
    const Material& material = object.material;
    out << "[object.material]\n";
    out << "ka = " << formatFloat(material.ka) << "\n";
    out << "kd = " << formatFloat(material.kd) << "\n";
    out << "ks = " << formatFloat(material.ks) << "\n";
    out << "shininess = " << formatFloat(material.shininess) << "\n";
    out << "color = " << tomlColour(material.color) << "\n";
    out << "specular_color = " << tomlColour(material.specularColor) << "\n";
    out << "emission = " << tomlColour(material.emission) << "\n";
}

}  // namespace

Scene parseSceneToml(std::string_view text, const std::string& pathForMessages) {
    SceneReader reader(pathForMessages);
    NonAsciiScan(text, pathForMessages).run();
    toml::table root;
    try {
        root = toml::parse(text, pathForMessages);
    } catch (const toml::parse_error& e) {
        // toml++ quotes the character it stopped at as it is, a line break included.
        reader.fail(e.source(), shown(e.description(), 200));
    }
    return reader.read(root);
}

Scene loadSceneFile(const std::string& path) {
    std::error_code ec;
    // Checked before reading so that a huge file given by mistake is refused, not read whole.
    std::uintmax_t size = fs::file_size(path, ec);
    if (!ec && size > kMaxSceneFileBytes)
        throw Error(ErrorKind::Limit, path + ": the scene file is " + std::to_string(size) +
                                          " bytes, over the limit of " +
                                          std::to_string(kMaxSceneFileBytes));
    if (fs::is_directory(path, ec))
        throw Error(ErrorKind::Input, path + ": cannot read the scene file: it is a folder");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw Error(ErrorKind::Input,
                    path + ": cannot read the scene file: " + std::strerror(errno));
    // Read with the limit in force, as the size above is unknown for a pipe or a device
    // (`--scene /dev/zero` would otherwise read until memory runs out).
    std::string text;
    char chunk[1 << 16];
    while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
        text.append(chunk, static_cast<std::size_t>(in.gcount()));
        if (text.size() > kMaxSceneFileBytes)
            throw Error(ErrorKind::Limit, path + ": the scene file is over the limit of " +
                                              std::to_string(kMaxSceneFileBytes) + " bytes");
    }
    if (in.bad()) throw Error(ErrorKind::Input, path + ": cannot read the scene file");
    return parseSceneToml(text, path);
}

std::string sceneToToml(const Scene& scene) {
    const RenderOptions& options = scene.options;
    std::ostringstream out;
    out << "# Shadelab scene\n";
    out << "ambient = " << tomlColour(scene.ambient) << "\n";

    out << "\n[output]\n";
    if (!scene.output.empty()) out << "file = " << tomlString(scene.output) << "\n";
    out << "size = [" << options.width << ", " << options.height << "]\n";
    out << "ssaa = " << options.ssaa << "\n";
    out << "srgb = " << (options.srgb ? "true" : "false") << "\n";
    out << "background = " << tomlColour(options.background) << "\n";

    out << "\n[render]\n";
    out << "shading = " << tomlString(nameOf(kShadingNames, options.shading)) << "\n";
    out << "interpolation = " << tomlString(nameOf(kInterpolationNames, options.interpolation))
        << "\n";
    out << "normals = " << tomlString(nameOf(kNormalMethodNames, options.normals)) << "\n";
    out << "crease = " << formatFloat(options.creaseDeg) << "\n";
    out << "specular = " << tomlString(nameOf(kSpecularModelNames, options.specular)) << "\n";
    out << "two_sided = " << (options.twoSided ? "true" : "false") << "\n";
    out << "cull = " << tomlString(nameOf(kCullModeNames, options.cull)) << "\n";
    out << "rasterizer = " << tomlString(nameOf(kRasterizerNames, options.rasterizer)) << "\n";
    out << "terms = [";
    std::vector<std::string_view> terms = enabledTerms(options.terms);
    for (std::size_t i = 0; i < terms.size(); ++i) out << (i ? ", " : "") << tomlString(terms[i]);
    out << "]\n";
    out << "threads = " << options.threads << "\n";

    out << "\n[camera]\n";
    if (scene.camera) {
        const Camera& camera = *scene.camera;
        out << "eye = " << tomlVec3(camera.eye) << "\n";
        out << "target = " << tomlVec3(camera.target) << "\n";
        out << "up = " << tomlVec3(camera.up) << "\n";
        out << "fov = " << formatFloat(camera.fovYDeg) << "\n";
        out << "near = " << formatFloat(camera.nearPlane) << "\n";
        out << "far = " << formatFloat(camera.farPlane) << "\n";
    } else {
        out << "fov = " << formatFloat(scene.fovYDeg) << "\n";
    }

    for (const Light& light : scene.lights) writeLight(out, light);
    for (const SceneObject& object : scene.objects) writeObject(out, object);
    return out.str();
}

void saveSceneFile(const Scene& scene, const std::string& path) {
    Scene copy = scene;
    std::error_code folderError;
    fs::path folder = fs::absolute(fs::path(path), folderError).parent_path();
    for (SceneObject& object : copy.objects) {
        if (folderError || isPrimitiveSpec(object.mesh) || fs::path(object.mesh).is_absolute())
            continue;
        std::error_code meshError;
        fs::path relative = fs::absolute(object.mesh, meshError).lexically_relative(folder);
        if (!meshError && !relative.empty()) object.mesh = relative.generic_string();
    }
    std::string text = sceneToToml(copy);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw Error(ErrorKind::Output, path + ": cannot write the scene file");
}

}  // namespace shadelab
