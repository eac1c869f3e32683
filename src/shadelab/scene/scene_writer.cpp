// Writing the TOML scene file (scene_file.h): every parameter of the table under its key, then
// the lights and the objects.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "shadelab/core/error.h"
#include "shadelab/core/output_file.h"
#include "shadelab/core/text_parse.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/scene/framing.h"
#include "shadelab/scene/parameter_table.h"
#include "shadelab/scene/scene_file.h"
#include "shadelab/scene/scene_schema.h"

namespace shadelab {

namespace {

namespace fs = std::filesystem;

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

// The value as a TOML value: "[1, 0.5, 0]", "\"phong\"", "true", "[800, 600]".
std::string tomlValue(const Parameter& parameter, const ParamValue& value) {
    switch (parameter.type) {
        case ParamType::Number:
            return formatFloat(std::get<float>(value));
        case ParamType::WholeNumber:
            return std::to_string(std::get<int>(value));
        case ParamType::Choice:
            return tomlString(std::get<std::string_view>(value));
        case ParamType::OnOff:
            return std::get<bool>(value) ? "true" : "false";
        case ParamType::Colour:
            return tomlColour(std::get<Vec3>(value));
        case ParamType::Path:
            return tomlString(std::get<FilePath>(value).path);
        case ParamType::ColourAlpha: {
            const ColourAlpha& c = std::get<ColourAlpha>(value);
            if (c.alpha == 1.0f) return tomlColour(c.colour);
            return "[" + formatFloat(c.colour.x) + ", " + formatFloat(c.colour.y) + ", " +
                   formatFloat(c.colour.z) + ", " + formatFloat(c.alpha) + "]";
        }
        case ParamType::Vector:
        case ParamType::Direction:
        case ParamType::Attenuation:
            return tomlVec3(std::get<Vec3>(value));
        case ParamType::Size: {
            ImageSize size = std::get<ImageSize>(value);
            return "[" + std::to_string(size.width) + ", " + std::to_string(size.height) + "]";
        }
        case ParamType::Terms: {
            std::string text = "[";
            for (std::string_view name : enabledTerms(std::get<TermMask>(value)))
                text += (text.size() > 1 ? ", " : "") + tomlString(name);
            return text + "]";
        }
        case ParamType::Light:
            break;
    }
    return "";
}

// "key = value" for every row of table that owner holds, but shorthands (written through the
// rows they stand for) and rows the filter refuses.
template <class Owner, class Filter>
void writeRows(std::ostringstream& out, std::string_view table, const Owner& owner,
               ParamOwner ownerKind, Filter keep) {
    for (const Parameter* parameter : parametersOfTable(table)) {
        if (parameter->shorthand || parameter->type == ParamType::Light ||
            parameter->access.owner != ownerKind || !keep(*parameter))
            continue;
        const ParamValue value = getParam(*parameter, owner);
        if (parameter->type == ParamType::Path && std::get<FilePath>(value).path.empty()) continue;
        out << parameter->key << " = " << tomlValue(*parameter, value) << "\n";
    }
}

template <class Owner>
void writeRows(std::ostringstream& out, std::string_view table, const Owner& owner,
               ParamOwner ownerKind) {
    writeRows(out, table, owner, ownerKind, [](const Parameter&) { return true; });
}

void writeLight(std::ostringstream& out, const Light& light) {
    out << "\n[[light]]\n";
    writeRows(out, "light", light, ParamOwner::Light, [&](const Parameter& parameter) {
        return lightKindUsesKey(light.kind, parameter.key);
    });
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
    out << "[object.material]\n";
    // A material key that a mesh file's own material could supply is written only when it was
    // given (or is not the default), so that reading the file back leaves the mesh file's
    // materials and colours in charge where they were: the viewer's Save scene of a coloured
    // OBJ renders as the viewer showed it.
    const Material& material = object.material;
    writeRows(out, "material", material, ParamOwner::Material, [&](const Parameter& parameter) {
        const std::uint8_t bit = givenBitOfKey(parameter.key);
        return bit == 0 || (material.given & bit) ||
               !(getParam(parameter, material) == defaultParamValue(parameter));
    });
}

}  // namespace

std::string sceneToToml(const Scene& scene) {
    std::ostringstream out;
    out << "# Shadelab scene\n";
    writeRows(out, "", scene, ParamOwner::Scene);
    out << "\n[output]\n";
    if (!scene.output.empty()) out << "file = " << tomlString(scene.output) << "\n";
    writeRows(out, "output", scene, ParamOwner::Scene);
    out << "\n[render]\n";
    // crease only when given (or not the default), so that reading the file back keeps an STL
    // file's own crease angle (crease_default.h) where it applied.
    const bool writeCrease =
        scene.options.creaseGiven || scene.options.creaseDeg != RenderOptions{}.creaseDeg;
    writeRows(out, "render", scene, ParamOwner::Scene,
              [&](const Parameter& parameter) { return parameter.key != "crease" || writeCrease; });
    out << "\n[camera]\n";
    // fov is the scene's row (the camera's when there is one, else the framing's).
    writeRows(out, "camera", scene, ParamOwner::Scene, [&](const Parameter& parameter) {
        return !scene.camera || !placesAutomaticCameraOnly(parameter.key);
    });
    if (scene.camera) writeRows(out, "camera", *scene.camera, ParamOwner::Camera);
    for (const Light& light : scene.lights) writeLight(out, light);
    for (const SceneObject& object : scene.objects) writeObject(out, object);
    return out.str();
}

void saveSceneFile(const Scene& scene, const std::string& path) {
    // Paths are written relative to the scene file, as the reader reads them.
    Scene copy = scene;
    std::error_code folderError;
    fs::path folder = fs::absolute(fs::path(path), folderError).parent_path();
    auto makeRelative = [&](std::string& file) {
        if (folderError || fs::path(file).is_absolute()) return;
        std::error_code fileError;
        fs::path relative = fs::absolute(file, fileError).lexically_relative(folder);
        if (!fileError && !relative.empty()) file = relative.generic_string();
    };
    for (SceneObject& object : copy.objects)
        if (!isPrimitiveSpec(object.mesh)) makeRelative(object.mesh);
    if (!copy.output.empty() && copy.output != "-") makeRelative(copy.output);
    for (const Parameter& parameter : parameterTable()) {
        if (parameter.type != ParamType::Path || parameter.access.owner != ParamOwner::Scene)
            continue;
        FilePath file = std::get<FilePath>(getParam(parameter, copy));
        if (file.path.empty()) continue;
        makeRelative(file.path);
        setParam(parameter, copy, file);
    }
    std::string text = sceneToToml(copy);
    writeOutputFile(path, text.data(), text.size());
}

}  // namespace shadelab
