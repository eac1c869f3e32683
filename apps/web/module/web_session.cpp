// The web module's session (web_session.h).
#include "web/module/web_session.h"

#include <sys/stat.h>

#include <chrono>
#include <cmath>

#include "shadelab/core/error.h"
#include "shadelab/core/text_parse.h"
#include "shadelab/explain/pixel_explain.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/scene/framing.h"
#include "shadelab/scene/parameter_table.h"
#include "shadelab/scene/scene_file.h"
#include "shadelab/viewer/orbit_camera.h"

namespace shadelab {
namespace {

// A few scenes' meshes: the gallery's figures and a dropped file or two, not every mesh a
// long session has seen.
constexpr std::size_t kCachedScenes = 8;

// --- JSON, written by hand (the core library has no JSON dependency) ----------------------

// A finite number as its shortest text; JSON has no infinity, so an open end is null.
std::string jsonNumber(double value) { return std::isfinite(value) ? formatDouble(value) : "null"; }

const char* jsonBool(bool value) { return value ? "true" : "false"; }

const char* ownerName(ParamOwner owner) {
    switch (owner) {
        case ParamOwner::Scene:
            return "scene";
        case ParamOwner::Camera:
            return "camera";
        case ParamOwner::Material:
            return "material";
        case ParamOwner::Light:
            return "light";
    }
    return "";
}

std::string parameterJson(const Parameter& p) {
    std::string choices;
    for (std::string_view choice : p.choices)
        choices += (choices.empty() ? "" : ",") + jsonString(choice);
    // A light row's value is a whole light ("key=value ..."), which has no default of its own.
    std::string defaultText =
        p.type == ParamType::Light ? "" : formatParamValue(defaultParamValue(p));
    std::string out = "{";
    out += "\"table\":" + jsonString(p.table);
    out += ",\"key\":" + jsonString(p.key);
    out += ",\"flag\":" + jsonString(p.flag);
    out += ",\"type\":" + jsonString(paramTypeName(p.type));
    out += ",\"hint\":" + jsonString(p.hint);
    out += ",\"help\":" + jsonString(p.help);
    out += ",\"rule\":{\"min\":" + jsonNumber(p.rule.min) + ",\"max\":" + jsonNumber(p.rule.max) +
           ",\"minExclusive\":" + jsonBool(p.rule.minExclusive) +
           ",\"maxExclusive\":" + jsonBool(p.rule.maxExclusive) + "}";
    out += ",\"choices\":[" + choices + "]";
    out += ",\"slider\":{\"min\":" + jsonNumber(p.slider.min) +
           ",\"max\":" + jsonNumber(p.slider.max) + ",\"step\":" + jsonNumber(p.slider.step) +
           ",\"logarithmic\":" + jsonBool(p.slider.logarithmic) + "}";
    out += ",\"default\":" + jsonString(defaultText);
    out += ",\"defaultNote\":" + jsonString(p.defaultNote);
    out += ",\"owner\":" + jsonString(ownerName(p.access.owner));
    out += ",\"viewer\":" + std::string(jsonBool(p.viewer));
    out += ",\"bareFlag\":" + std::string(jsonBool(p.bareFlag));
    out += ",\"shorthand\":" + std::string(jsonBool(p.shorthand));
    return out + "}";
}

// The option name of a camera row as the state spells it: its flag without the dashes.
std::string optionName(std::string_view key) {
    const Parameter* parameter = findParameter("camera", key);
    return std::string(parameter->flag.substr(2));
}

}  // namespace

WebSession::WebSession() = default;
WebSession::~WebSession() = default;

RenderCommand WebSession::parse(const std::vector<std::string>& args) const {
    RenderCommand command = parseRenderArgs(args, RenderCommandKind::Library);
    if (command.help)
        throw Error(ErrorKind::Usage,
                    "--help: the page's panel shows every option (docs/cli.md lists them)");
    const Scene& scene = command.scene;
    // The page shows the image; it writes no files beside it.
    for (const auto& [flag, path] :
         {std::pair{"--depth", &scene.depthOutput}, std::pair{"--normal", &scene.normalOutput},
          std::pair{"--object-id", &scene.objectIdOutput}})
        if (!path->empty())
            throw Error(ErrorKind::Usage, std::string(flag) +
                                              ": data images are written by `shadelab render`, "
                                              "not by the web module");
    return command;
}

WebSession::MeshList WebSession::meshesOf(const Scene& scene) {
    std::string key = sceneMeshKey(scene);
    if (auto found = cache_.find(key); found != cache_.end()) return found->second;
    auto meshes = std::make_shared<const std::vector<TriangleMesh>>(loadSceneMeshes(scene));
    ++meshLoads_;
    if (cache_.size() >= kCachedScenes) cache_.clear();
    cache_.emplace(std::move(key), meshes);
    return meshes;
}

const WebFrame& WebSession::render(const std::vector<std::string>& args) {
    const auto start = std::chrono::steady_clock::now();
    RenderCommand command = parse(args);
    MeshList meshes = meshesOf(command.scene);
    // Kept until the next frame: the renderer recognises meshes by address, which a freed mesh
    // could hand to another.
    lastMeshes_ = meshes;
    renderer_.render(command.scene, *meshes, image_);
    const std::size_t n = static_cast<std::size_t>(image_.width) * image_.height;
    frame_.width = image_.width;
    frame_.height = image_.height;
    frame_.rgba.resize(n * 4);
    const std::uint8_t* rgb = image_.pixels.data();
    const bool hasAlpha = !image_.alpha.empty();
    std::uint8_t* out = frame_.rgba.data();
    for (std::size_t i = 0; i < n; ++i) {
        out[4 * i] = rgb[3 * i];
        out[4 * i + 1] = rgb[3 * i + 1];
        out[4 * i + 2] = rgb[3 * i + 2];
        out[4 * i + 3] = hasAlpha ? image_.alpha[i] : 255;
    }
    frame_.ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return frame_;
}

std::string WebSession::explainJson(const std::vector<std::string>& args, int x, int y) {
    RenderCommand command = parse(args);
    MeshList meshes = meshesOf(command.scene);
    return explanationJson(explainPixel(command.scene, *meshes, x, y));
}

std::string WebSession::sceneText(const std::vector<std::string>& args) {
    return sceneToToml(parse(args).scene);
}

std::string WebSession::moveCamera(const std::vector<std::string>& args, const std::string& op,
                                   float dx, float dy, int imageHeight) {
    RenderCommand command = parse(args);
    const Scene& scene = command.scene;
    MeshList meshes = meshesOf(scene);
    // The automatic camera before its clip planes are fitted: planes left at 0 stay fitted
    // (to the objects, as the renderer fits them) wherever the camera moves.
    Camera camera =
        scene.camera ? *scene.camera : frameScene(scene, *meshes, sceneBounds(scene, *meshes));
    OrbitCamera orbit = OrbitCamera::fromCamera(camera);
    if (op == "orbit")
        orbit.orbit(dx, dy);
    else if (op == "pan")
        orbit.pan(dx, dy, imageHeight);
    else if (op == "zoom")
        orbit.zoom(dy);
    else
        throw Error(ErrorKind::Usage,
                    "moveCamera: unknown operation '" + op + "' (expected orbit, pan or zoom)");
    const Camera moved = orbit.toCamera();
    std::string out = "{\"eye\":" + jsonString(formatVec3(moved.eye)) +
                      ",\"target\":" + jsonString(formatVec3(moved.target)) +
                      ",\"up\":" + jsonString(formatVec3(moved.up)) +
                      ",\"fov\":" + jsonString(formatFloat(moved.fovYDeg));
    if (moved.projection == Projection::Orthographic && moved.orthoHeight > 0)
        out += ",\"ortho-height\":" + jsonString(formatFloat(moved.orthoHeight));
    if (moved.nearPlane > 0) out += ",\"near\":" + jsonString(formatFloat(moved.nearPlane));
    if (moved.farPlane > 0) out += ",\"far\":" + jsonString(formatFloat(moved.farPlane));
    // With an explicit eye, the options that only place the automatic camera are refused.
    for (std::string_view key : {"azimuth", "elevation", "distance", "zoom", "up_axis"})
        if (placesAutomaticCameraOnly(key)) out += ",\"" + optionName(key) + "\":null";
    return out + "}";
}

std::string WebSession::parameterTableJson() {
    std::string out = "[";
    for (const Parameter& parameter : parameterTable())
        out += (out.size() > 1 ? ",\n" : "") + parameterJson(parameter);
    return out + "]";
}

}  // namespace shadelab
