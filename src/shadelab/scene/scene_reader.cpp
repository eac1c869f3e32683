// Reading the TOML scene file (schema in scene_file.h): the keys of each table are the rows of
// the parameter table, read by their type. toml++ is included only here and in
// toml_value_reader.h: it is slow to compile, and no other file needs to know the format.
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
#include "shadelab/core/text_encoding.h"
#include "shadelab/core/text_parse.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/scene/framing.h"
#include "shadelab/scene/light_settings.h"
#include "shadelab/scene/parameter_table.h"
#include "shadelab/scene/scene_file.h"
#include "shadelab/scene/scene_prescan.h"
#include "shadelab/scene/scene_schema.h"
#include "shadelab/scene/toml_value_reader.h"

namespace shadelab {

namespace {

using detail::Field;
using detail::isEarlier;
using detail::shown;

namespace fs = std::filesystem;

using KeyList = std::span<const std::string_view>;

constexpr std::array<std::string_view, 6> kObjectKeys{"mesh",  "translate", "rotate",
                                                      "scale", "matrix",    "material"};

// The keys of a scene-file table: its rows of the parameter table, and the keys that are not
// parameters ([output] file, the tables at the top level).
std::vector<std::string_view> keysOf(std::string_view table) {
    std::vector<std::string_view> keys;
    if (table == "output") keys.push_back("file");
    for (const Parameter* parameter : parametersOfTable(table)) keys.push_back(parameter->key);
    if (table.empty())
        for (std::string_view name : {"output", "render", "camera", "object"}) keys.push_back(name);
    return keys;
}

// Reads one parsed document into a Scene. Every error names the file, the position toml++
// recorded for the offending key or value, and the key.
class SceneReader : public detail::TomlValueReader {
public:
    explicit SceneReader(const std::string& path) : TomlValueReader(path) {}

    Scene read(const toml::table& root) const {
        checkTopLevelKeys(root);
        Scene scene;
        readRows(root, "", "", scene);  // ambient
        if (const toml::node* node = root.get("output"))
            readOutput(tableOf(*node, {"output", ""}), scene);
        if (const toml::node* node = root.get("render"))
            readRender(tableOf(*node, {"render", ""}), scene);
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

private:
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

    void checkKeys(const toml::table& table, std::string_view tableName,
                   std::string_view parameterTable) const {
        checkKeys(table, keysOf(parameterTable), tableName);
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
        std::vector<std::string_view> topLevelKeys = keysOf("");
        const toml::key* unknown = firstUnknownKey(root, topLevelKeys);
        if (!unknown) return;
        const toml::node* node = root.get(unknown->str());
        std::string open = "'", close = "'", what = "key";
        if (node->is_table()) {
            open = "[", close = "]", what = "table";
        } else if (node->is_array_of_tables()) {
            open = "[[", close = "]]", what = "table";
        }
        std::string message = "unknown " + what + " " + open + shown(unknown->str()) + close;
        std::string nearest = nearestName(unknown->str(), topLevelKeys);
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

    // --- tables ---------------------------------------------------------------------------

    // Every row of parameterTable whose owner is Owner that table gives, in row order.
    template <class Owner>
    void readRows(const toml::table& table, std::string_view tableName,
                  std::string_view parameterTable, Owner& owner) const {
        for (const Parameter* parameter : parametersOfTable(parameterTable)) {
            const toml::node* node = table.get(parameter->key);
            if (!node || parameter->type == ParamType::Light ||
                parameter->access.owner != detail::ownerOf<Owner>())
                continue;
            setParam(*parameter, owner, readValue(*node, *parameter, {parameter->key, tableName}));
        }
    }

    void readOutput(const toml::table& table, Scene& scene) const {
        constexpr std::string_view kName = "[output]";
        checkKeys(table, kName, "output");
        if (const toml::node* node = table.get("file"))
            scene.output = resolveOutputPath(readString(*node, {"file", kName}));
        if (const toml::node* node = table.get("size"))
            if (table.contains("width") || table.contains("height"))
                fail(node->source(),
                     "'size' in [output] and 'width'/'height' say the same thing: "
                     "give one of them");
        readRows(table, kName, "output", scene);
        const RenderOptions& options = scene.options;
        std::string violation = imageSamplesViolation(options.width, options.height, options.ssaa);
        if (!violation.empty()) fail(table.source(), violation, ErrorKind::Limit);
    }

    void readRender(const toml::table& table, Scene& scene) const {
        constexpr std::string_view kName = "[render]";
        checkKeys(table, kName, "render");
        readRows(table, kName, "render", scene);
    }

    void readCamera(const toml::table& table, Scene& scene) const {
        constexpr std::string_view kName = "[camera]";
        checkKeys(table, kName, "camera");
        readRows(table, kName, "camera", scene);  // fov, which the framing uses as well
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
        for (const auto& [key, node] : table)
            if (placesAutomaticCameraOnly(key.str()))
                fail(node.source(), "'" + std::string(key.str()) +
                                        "' in [camera] places the automatic camera, and this "
                                        "one has 'eye' or 'target'");
        Camera camera;
        camera.fovYDeg = scene.fovYDeg;
        camera.projection = scene.framing.projection;
        camera.orthoHeight = scene.framing.orthoHeight;
        readRows(table, kName, "camera", camera);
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
        checkKeys(table, kName, "light");
        std::vector<LightSetting> settings;
        std::vector<const toml::node*> nodes;
        for (const Parameter* parameter : parametersOfTable("light")) {
            const toml::node* node = table.get(parameter->key);
            if (!node) continue;
            settings.push_back({parameter, readValue(*node, *parameter, {parameter->key, kName})});
            nodes.push_back(node);
        }
        Light light;
        LightProblem problem = buildLight(settings, light);
        if (problem.kind == LightProblem::Kind::NotForKind)
            fail(nodes[problem.index]->source(), problem.notForKindText(" in [[light]]"));
        if (problem.kind == LightProblem::Kind::Missing)
            fail(table.source(), "[[light]] of type " + problem.kindName + " needs '" +
                                     std::string(problem.key) + "'");
        return light;
    }

    std::string resolveMeshPath(const std::string& mesh) const {
        return isPrimitiveSpec(mesh) ? mesh : relativeToThisFile(mesh);
    }

    // "-" is standard output, as for -o.
    std::string resolveOutputPath(const std::string& output) const {
        return output == "-" ? output : relativeToThisFile(output);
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
        object.meshSource = place(mesh->source());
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
        checkKeys(table, kName, "material");
        Material material;
        readRows(table, kName, "material", material);
        return material;
    }
};

}  // namespace

Scene parseSceneToml(std::string_view text, const std::string& pathForMessages) {
    SceneReader reader(pathForMessages);
    return reader.read(detail::parseTomlText(text, reader, pathForMessages));
}

Scene loadSceneFile(const std::string& path) {
    return parseSceneToml(detail::readTomlFile(path, "scene"), path);
}

namespace detail {

std::string readTomlFile(const std::string& path, std::string_view kind) {
    const std::string what = "the " + std::string(kind) + " file";
    std::error_code ec;
    // Checked before reading so that a huge file given by mistake is refused, not read whole.
    std::uintmax_t size = fs::file_size(path, ec);
    if (!ec && size > kMaxSceneFileBytes)
        throw Error(ErrorKind::Limit, path + ": " + what + " is " + std::to_string(size) +
                                          " bytes, over the limit of " +
                                          std::to_string(kMaxSceneFileBytes));
    if (fs::is_directory(path, ec))
        throw Error(ErrorKind::Input, path + ": cannot read " + what + ": it is a folder");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw Error(ErrorKind::Input, path + ": cannot read " + what + ": " + std::strerror(errno));
    // Read with the limit in force, as the size above is unknown for a pipe or a device
    // (`--scene /dev/zero` would otherwise read until memory runs out).
    std::string text;
    char chunk[1 << 16];
    while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
        text.append(chunk, static_cast<std::size_t>(in.gcount()));
        if (text.size() > kMaxSceneFileBytes)
            throw Error(ErrorKind::Limit, path + ": " + what + " is over the limit of " +
                                              std::to_string(kMaxSceneFileBytes) + " bytes");
    }
    if (in.bad()) throw Error(ErrorKind::Input, path + ": cannot read " + what);
    return text;
}

toml::table parseTomlText(std::string_view text, const TomlValueReader& reader,
                          const std::string& pathForMessages) {
    rejectUtf16(text, pathForMessages);
    // The pre-scan would refuse a byte-order mark as a non-ASCII character outside a string.
    text = withoutUtf8ByteOrderMark(text);
    preScanToml(text, pathForMessages);
    try {
        return toml::parse(text, pathForMessages);
    } catch (const toml::parse_error& e) {
        // toml++ quotes the character it stopped at as it is, a line break included.
        reader.fail(e.source(), shown(e.description(), 200));
    }
}

}  // namespace detail

}  // namespace shadelab
