// The viewer's display-free state (viewer_state.h).
#include "shadelab/viewer/viewer_state.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "shadelab/core/error.h"
#include "shadelab/gallery/projection.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/scene/crease_default.h"
#include "shadelab/scene/scene_file.h"
#include "shadelab/viewer/light_drag.h"

namespace shadelab {
namespace {

bool isSceneFile(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return ext == ".toml";
}

}  // namespace

ViewerState::ViewerState() {
    measureScene();
    reframe();
    scene.lights = {defaultLight()};
}

ViewerState::ViewerState(Scene s, std::vector<TriangleMesh> m)
    : scene(std::move(s)), meshes(std::move(m)) {
    measureScene();
    if (scene.camera)
        orbit = OrbitCamera::fromCamera(*scene.camera);
    else
        reframe();
    if (scene.lights.empty()) scene.lights = {defaultLight()};
}

void ViewerState::measureScene() {
    // The same sphere as resolveCamera frames: the centre of the world-space box of every
    // vertex, and the largest distance from it.
    Bounds world;
    auto forEachWorldVertex = [&](auto&& visit) {
        for (std::size_t i = 0; i < scene.objects.size() && i < meshes.size(); ++i)
            for (Vec3 p : meshes[i].positions) {
                Vec3 w = transformPoint(scene.objects[i].worldFromObject, p);
                if (isFinite(w)) visit(w);
            }
    };
    forEachWorldVertex([&](Vec3 w) {
        world.min = world.empty ? w : minComponents(world.min, w);
        world.max = world.empty ? w : maxComponents(world.max, w);
        world.empty = false;
    });
    worldBox_ = world;
    center_ = world.empty ? Vec3{} : world.center();
    float radiusSquared = 0;
    forEachWorldVertex(
        [&](Vec3 w) { radiusSquared = std::max(radiusSquared, dot(w - center_, w - center_)); });
    radius_ = radiusSquared > 0 ? std::sqrt(radiusSquared) : 1.0f;
}

Light ViewerState::defaultLight() const {
    // The renderer's default light (render/renderer.cpp): above and to the right of the eye,
    // so that a scene without lights looks the same in the viewer and in `shadelab render`.
    Camera c = camera();
    Vec3 forward = normalizeOrZero(c.target - c.eye);
    Vec3 right = normalizeOrZero(cross(forward, c.up));
    Vec3 up = cross(right, forward);
    Light light;
    light.position = c.eye + (right + up) * (0.3f * length(c.target - c.eye));
    return light;
}

Scene ViewerState::toScene(int divisor) const {
    Scene out = scene;
    out.camera = camera();
    out.fovYDeg = orbit.fovYDeg;
    divisor = std::max(1, divisor);
    out.options.width = std::max(1, scene.options.width / divisor);
    out.options.height = std::max(1, scene.options.height / divisor);
    return out;
}

Image ViewerState::render(Renderer& renderer, int divisor, RenderStats* stats) const {
    return renderer.render(toScene(divisor), meshes, stats);
}

OverlayGeometry ViewerState::overlayGeometry() const {
    if (!overlayGeometry_ || geometryGeneration_ != meshGeneration ||
        geometryNormals_ != scene.options.normals ||
        geometryCreaseDeg_ != scene.options.creaseDeg ||
        overlayGeometry_->size() != meshes.size()) {
        auto built = std::make_shared<std::vector<ShadingMesh>>();
        for (std::size_t i = 0; i < meshes.size(); ++i)
            built->push_back(buildShadingMesh(meshes[i], scene.options.normals,
                                              i < scene.objects.size()
                                                  ? objectCreaseDeg(scene.objects[i], scene.options)
                                                  : scene.options.creaseDeg));
        overlayGeometry_ = std::move(built);
        geometryGeneration_ = meshGeneration;
        geometryNormals_ = scene.options.normals;
        geometryCreaseDeg_ = scene.options.creaseDeg;
    }
    return overlayGeometry_;
}

OverlaySnapshot ViewerState::overlaySnapshot(int divisor) const {
    OverlaySnapshot snapshot;
    snapshot.scene = toScene(divisor);
    snapshot.flags = overlays;
    if (overlays.vertexNormals) snapshot.geometry = overlayGeometry();
    snapshot.normalLength = radius_ * 0.04f;
    snapshot.lightCenter = center_;
    snapshot.lightReach = radius_ * 1.5f;
    snapshot.highlightLight = drag_ == DragMode::Light ? dragLightIndex_ : -1;
    snapshot.meshGeneration = meshGeneration;
    if (const PixelExplanation* e = explanation())
        snapshot.explain = explainOverlay(*e, *snapshot.scene.camera, snapshot.scene.options.width,
                                          snapshot.scene.options.height);
    return snapshot;
}

Image ViewerState::withOverlays(const Image& image) const {
    Image out = image;
    drawOverlays(out, overlaySnapshot(), meshes, nullptr);
    return out;
}

void ViewerState::setImageSize(int width, int height) {
    scene.options.width = std::clamp(width, 1, kMaxImageSide);
    scene.options.height = std::clamp(height, 1, kMaxImageSide);
    touch();
}

void ViewerState::reframe() {
    // The renderer's automatic camera, so that the viewer opens on what `shadelab render` shows.
    orbit = OrbitCamera::fromCamera(frameScene(scene, meshes, sceneBounds(scene, meshes)));
    touch();
}

bool ViewerState::open(const std::string& path) {
    try {
        if (isSceneFile(path)) {
            Scene loaded = loadSceneFile(path);
            std::vector<TriangleMesh> loadedMeshes = loadSceneMeshes(loaded);
            // The window decides the image size; everything else comes from the file.
            loaded.options.width = scene.options.width;
            loaded.options.height = scene.options.height;
            OverlayFlags keptOverlays = overlays;
            std::uint64_t generation = meshGeneration, revision = revision_;
            *this = ViewerState(std::move(loaded), std::move(loadedMeshes));
            overlays = keptOverlays;
            meshGeneration = generation + 1;
            revision_ = revision;
        } else {
            TriangleMesh mesh = loadMesh(path);
            SceneObject object;
            object.mesh = path;
            if (selectedObject < scene.objects.size())
                object.material = scene.objects[selectedObject].material;
            Vec3 oldCenter = center_;
            float oldRadius = radius_;
            scene.objects = {object};
            meshes.clear();
            meshes.push_back(std::move(mesh));
            clearExplanation();  // another object: the pinned pixel's surface is gone
            selectedObject = 0;
            ++meshGeneration;
            measureScene();
            reframe();
            // The lights keep their place relative to the object's bounding sphere.
            float scale = radius_ / oldRadius;
            for (Light& light : scene.lights)
                light.position = center_ + (light.position - oldCenter) * scale;
        }
        status = "opened " + path;
        statusIsError = false;
        touch();
        return true;
    } catch (const std::exception& e) {
        status = e.what();
        statusIsError = true;
        return false;
    }
}

void ViewerState::saveScene(const std::string& path) const { saveSceneFile(toScene(), path); }

void ViewerState::addLight(LightKind kind) {
    Light light = defaultLight();
    light.kind = kind;
    light.direction = normalizeOrZero(center_ - light.position);
    if (kind == LightKind::Spot) {
        // Spot lights at the default light's place would sit in the eye's plane; put it in
        // front, between the eye and the object, pointing at the object.
        Camera c = camera();
        light.position = c.eye + (center_ - c.eye) * 0.5f +
                         normalizeOrZero(cross(c.target - c.eye, c.up)) * radius_;
        light.direction = normalizeOrZero(center_ - light.position);
    }
    scene.lights.push_back(light);
    touch();
}

bool ViewerState::removeLight(std::size_t index) {
    if (index >= scene.lights.size()) return false;
    scene.lights.erase(scene.lights.begin() + static_cast<std::ptrdiff_t>(index));
    if (drag_ == DragMode::Light) pointerUp();
    touch();
    return true;
}

bool ViewerState::lightMarkerPixel(std::size_t index, float& x, float& y) const {
    if (index >= scene.lights.size()) return false;
    Vec3 at =
        lightMarkerWorld(lightInWorld(scene.lights[index], camera()), center_, radius_ * 1.5f);
    PixelPoint p = projectToPixel(camera(), imageWidth(), imageHeight(), at);
    x = p.x;
    y = p.y;
    return p.depth > 0 && p.depth < 1;
}

int ViewerState::pickLight(float x, float y) const {
    int best = -1;
    float bestDistance = kPickRadius;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        float lx = 0, ly = 0;
        if (!lightMarkerPixel(i, lx, ly)) continue;
        float d = std::hypot(lx - x, ly - y);
        if (d <= bestDistance) {
            bestDistance = d;
            best = static_cast<int>(i);
        }
    }
    return best;
}

void ViewerState::pointerDown(PointerButton button, float x, float y, bool shift) {
    lastX_ = x;
    lastY_ = y;
    dragLightIndex_ = -1;
    pressX_ = x;
    pressY_ = y;
    orbitStarted_ = false;
    if (button == PointerButton::Left && !shift) {
        int light = overlays.lightMarkers ? pickLight(x, y) : -1;
        if (light >= 0) {
            drag_ = DragMode::Light;
            dragLightIndex_ = light;
        } else {
            drag_ = DragMode::Orbit;
        }
    } else {
        drag_ = DragMode::Pan;
    }
    touch();  // a grabbed light's marker is drawn highlighted
}

void ViewerState::pointerDownOnLight(std::size_t index, float x, float y) {
    if (index >= scene.lights.size()) return;
    lastX_ = x;
    lastY_ = y;
    drag_ = DragMode::Light;
    dragLightIndex_ = static_cast<int>(index);
    touch();
}

void ViewerState::pointerMove(float x, float y) {
    // A left press stays a click (and the camera still) until the pointer leaves the slop
    // around the press; lastX_ and lastY_ stay at the press, so the orbit then makes up for
    // the whole way.
    if (drag_ == DragMode::Orbit && !orbitStarted_) {
        if (std::hypot(x - pressX_, y - pressY_) <= kClickSlop) return;
        orbitStarted_ = true;
    }
    float dx = x - lastX_, dy = y - lastY_;
    lastX_ = x;
    lastY_ = y;
    if (drag_ != DragMode::None) touch();
    switch (drag_) {
        case DragMode::None:
            break;
        case DragMode::Orbit:
            orbit.orbit(dx, dy);
            break;
        case DragMode::Pan:
            orbit.pan(dx, dy, imageHeight());
            break;
        case DragMode::Light:
            if (dragLightIndex_ >= 0 &&
                static_cast<std::size_t>(dragLightIndex_) < scene.lights.size())
                dragLight(scene.lights[static_cast<std::size_t>(dragLightIndex_)], camera(),
                          imageHeight(), dx, dy);
            break;
    }
}

void ViewerState::pointerUp() {
    bool click = drag_ == DragMode::Orbit && !orbitStarted_;
    if (drag_ != DragMode::None) touch();
    drag_ = DragMode::None;
    dragLightIndex_ = -1;
    if (click)
        explainAt(static_cast<int>(std::floor(pressX_)), static_cast<int>(std::floor(pressY_)));
}

bool ViewerState::explainAt(int x, int y) {
    touch();  // the overlay's arrows change
    explanation_.reset();
    explainedPixel_.reset();
    if (x < 0 || y < 0 || x >= imageWidth() || y >= imageHeight()) return false;
    explainedPixel_ = std::array<int, 2>{x, y};
    const PixelExplanation* e = explanation();
    if (!e && !explainError_.empty()) {
        // An impossible camera, say: the message goes to the panel, as a failed render's.
        status = explainError_;
        statusIsError = true;
    }
    if (!e || !e->hit) {
        explanation_.reset();
        explainedPixel_.reset();
        return false;
    }
    return true;
}

void ViewerState::clearExplanation() {
    if (!explainedPixel_) return;
    explainedPixel_.reset();
    explanation_.reset();
    touch();
}

const PixelExplanation* ViewerState::explanation() const {
    if (!explainedPixel_) return nullptr;
    // Outside the image after a resize: nothing to explain until another click.
    auto [x, y] = *explainedPixel_;
    if (x >= imageWidth() || y >= imageHeight()) return nullptr;
    if (explainedRevision_ != revision_) {
        explainedRevision_ = revision_;
        explainError_.clear();
        try {
            explanation_ =
                std::make_shared<const PixelExplanation>(explainPixel(toScene(), meshes, x, y));
        } catch (const Error& error) {
            // What the scene cannot render, it cannot explain (the render reports it too).
            explanation_.reset();
            explainError_ = error.what();
        }
    }
    return explanation_.get();
}

std::string ViewerState::explanationText() const {
    const PixelExplanation* e = explanation();
    return e ? shadelab::explanationText(*e) : std::string();
}

std::string ViewerState::explanationJson() const {
    const PixelExplanation* e = explanation();
    return e ? shadelab::explanationJson(*e) : std::string();
}

void ViewerState::wheel(float steps) {
    orbit.zoom(steps);
    touch();
}

bool ViewerState::key(char key) {
    touch();
    switch (key) {
        case 'r':
            reframe();
            return true;
        case 'w':
            overlays.wireframe = !overlays.wireframe;
            return true;
        case 'n':
            overlays.vertexNormals = !overlays.vertexNormals;
            return true;
        case 'f':
            overlays.faceNormals = !overlays.faceNormals;
            return true;
        case 'l':
            overlays.lightMarkers = !overlays.lightMarkers;
            return true;
        case '1':
            scene.options.shading = ShadingMode::Flat;
            return true;
        case '2':
            scene.options.shading = ShadingMode::Gouraud;
            return true;
        case '3':
            scene.options.shading = ShadingMode::Phong;
            return true;
        default:
            return false;
    }
}

ImageSize imageSizeWithinBounds(int width, int height, int panelWidth, int boundsWidth,
                                int boundsHeight) {
    const double scale = std::min({1.0, static_cast<double>(boundsWidth - panelWidth) / width,
                                   static_cast<double>(boundsHeight) / height});
    if (scale >= 1.0) return {width, height};
    return {std::max(1, static_cast<int>(width * scale)),
            std::max(1, static_cast<int>(height * scale))};
}

}  // namespace shadelab
