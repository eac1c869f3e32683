// The interactive viewer's state without any window: the scene being edited, its meshes, the
// orbit camera, the overlays, and the pointer and key handling that turns mouse drags into
// camera moves and light moves. The window (apps/viewer/viewer_window.cpp) feeds it real
// events; the script mode (viewer_script.h) feeds it synthetic ones through the same functions;
// the tests drive it directly. toScene() is the one Scene the viewer renders and saves.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "shadelab/explain/pixel_explain.h"
#include "shadelab/image/image.h"
#include "shadelab/mesh/triangle_mesh.h"
#include "shadelab/render/renderer.h"
#include "shadelab/scene/framing.h"
#include "shadelab/scene/parameter_table.h"
#include "shadelab/scene/scene.h"
#include "shadelab/viewer/orbit_camera.h"
#include "shadelab/viewer/overlay_drawing.h"

namespace shadelab {

enum class PointerButton { Left, Middle, Right };
enum class DragMode { None, Orbit, Pan, Light };

class ViewerState {
public:
    // An empty state: no object, the default options, one light. open() fills it.
    ViewerState();
    // The state for scene, whose meshes (loadSceneMeshes(scene)) are given. The camera is the
    // scene's, else the one the renderer would frame; without lights the renderer's default
    // light (near the camera) is made explicit, so that it can be edited and dragged.
    ViewerState(Scene scene, std::vector<TriangleMesh> meshes);

    // Everything the panel edits. scene.camera is not used while viewing: the orbit is the
    // camera, and toScene() writes it out.
    Scene scene;
    std::vector<TriangleMesh> meshes;  // meshes[i] is scene.objects[i]'s
    OrbitCamera orbit;
    OverlayFlags overlays;
    std::size_t selectedObject = 0;  // whose material the panel edits
    std::string status;              // the last message for the panel (an error or what was done)
    bool statusIsError = false;
    // Counts every change of meshes (open()), for the caches of what is built from them.
    std::uint64_t meshGeneration = 0;

    // Counts every change that can alter the image, so that the window re-renders exactly when
    // it moves. The functions below count their own changes; code that edits scene, orbit or
    // overlays directly (the panel's widgets, the script's steps) calls touch().
    std::uint64_t revision() const { return revision_; }
    void touch() { ++revision_; }

    // The scene that is rendered and saved: scene with the orbit's camera, at the full image
    // size divided by `divisor` (1 = full resolution; 2 while the mouse drags), with the
    // same camera, so a reduced image shows the same view.
    Scene toScene(int divisor = 1) const;
    // The orbit's camera with the clip planes it leaves to the scene fitted (framing.h), so
    // that overlays, picking and dragging use the planes the renderer draws with.
    Camera camera() const { return fitClipPlanes(orbit.toCamera(), worldBox_); }
    int imageWidth() const { return scene.options.width; }
    int imageHeight() const { return scene.options.height; }

    // Renders toScene(divisor) with renderer (kept by the caller across frames).
    Image render(Renderer& renderer, int divisor = 1, RenderStats* stats = nullptr) const;
    // A copy of image (a render of toScene(d) for any d) with the enabled overlays drawn.
    Image withOverlays(const Image& image) const;
    // What drawing the overlays over a render of toScene(divisor) needs, copied (the vertex
    // normals are built here, on the caller's thread, when they are shown), for drawOverlays
    // on another thread.
    OverlaySnapshot overlaySnapshot(int divisor = 1) const;

    // The full-resolution image size (the window's image area). Keeps the camera.
    void setImageSize(int width, int height);
    // The camera the renderer would frame on the objects, as for a scene without a camera.
    void reframe();

    // Opens a mesh (.obj .ply .stl .off or a primitive such as sphere:16:32) in place of the
    // objects, keeping the options, the selected object's material and the lights (moved and
    // scaled with the object's bounds, so they light it as they lit the old one), or a scene
    // file (.toml) in place of everything. On failure nothing changes, status holds the
    // error and the result is false.
    bool open(const std::string& path);
    // Writes toScene() to path (saveSceneFile). Throws Error(Output).
    void saveScene(const std::string& path) const;

    // A light of kind between the camera and the object (above right of the eye, as the
    // renderer's default light), pointing at the object's centre.
    void addLight(LightKind kind);
    // false (and nothing removed) when index is out of range.
    bool removeLight(std::size_t index);

    // The pointer, in full-resolution image pixels (x right, y down). Left on a light's marker
    // drags that light, left elsewhere orbits, right, middle or shift + left pans. The orbit
    // starts once the pointer is more than kClickSlop pixels from where it was pressed (then by
    // the whole way from there); a left press released before that is a click, which explains
    // the pixel under it (explainAt).
    void pointerDown(PointerButton button, float x, float y, bool shift = false);
    // Starts dragging light index from (x, y) whether or not its marker is there (a light
    // behind the eye, such as the default one, has no marker on screen): the panel's "left
    // drag moves light N" and the script's `drag light N`. pointerMove and pointerUp follow.
    void pointerDownOnLight(std::size_t index, float x, float y);
    void pointerMove(float x, float y);
    void pointerUp();
    DragMode dragMode() const { return drag_; }
    int draggedLight() const { return dragLightIndex_; }
    // Mouse wheel: positive steps zoom in.
    void wheel(float steps);
    // A key: r reframes, w wireframe, n vertex normals, f face normals, l light markers,
    // 1 2 3 flat / Gouraud / Phong. Returns false for a key that does nothing.
    bool key(char key);

    // Every pixel explained. explainAt(x, y) pins pixel (x, y) of the full-resolution image:
    // explanation() is explainPixel(toScene(), meshes, x, y), computed again whenever the state
    // changes (a slider moved, the camera turned), so the numbers follow the edits, until
    // clearExplanation(), open() or another click. A pixel that shows no surface (the
    // background) or lies outside the image clears it instead; returns whether one is pinned.
    bool explainAt(int x, int y);
    void clearExplanation();
    // The pinned pixel's explanation for the current state; null when none is pinned.
    const PixelExplanation* explanation() const;
    // explanationText / explanationJson of explanation(); "" when none is pinned.
    std::string explanationText() const;
    std::string explanationJson() const;

    // The light whose marker is within kPickRadius pixels of (x, y), nearest first; -1 if none.
    int pickLight(float x, float y) const;
    // Where light i's marker is in the full-resolution image; visible false when off screen.
    bool lightMarkerPixel(std::size_t index, float& x, float& y) const;

    // The world-space sphere around the objects (as the renderer frames it).
    Vec3 sceneCenter() const { return center_; }
    float sceneRadius() const { return radius_; }

    static constexpr float kPickRadius = 12.0f;
    static constexpr float kClickSlop = 3.0f;

private:
    void measureScene();
    OverlayGeometry overlayGeometry() const;
    Light defaultLight() const;

    std::uint64_t revision_ = 0;
    Vec3 center_{0, 0, 0};
    float radius_ = 1;
    Bounds worldBox_;
    DragMode drag_ = DragMode::None;
    int dragLightIndex_ = -1;
    float lastX_ = 0, lastY_ = 0;
    float pressX_ = 0, pressY_ = 0;
    bool orbitStarted_ = false;  // the left press moved past kClickSlop: it is not a click
    // The pinned pixel, and its explanation for the state of revision explainedRevision_.
    std::optional<std::array<int, 2>> explainedPixel_;
    mutable std::shared_ptr<const PixelExplanation> explanation_;
    mutable std::uint64_t explainedRevision_ = ~std::uint64_t(0);
    mutable std::string explainError_;  // why the last explainPixel failed, if it did
    // Vertex normals for the overlay, rebuilt when the meshes or the normal settings change.
    mutable OverlayGeometry overlayGeometry_;
    mutable std::uint64_t geometryGeneration_ = ~std::uint64_t(0);
    mutable NormalMethod geometryNormals_ = NormalMethod::Auto;
    mutable float geometryCreaseDeg_ = -1;
};

// The image size, in pixels, of a window that shows the image beside a panel panelWidth wide
// within boundsWidth x boundsHeight (a display's usable area): width x height where that fits,
// else both sides scaled down by one factor, so that the view keeps its aspect ratio. At least
// 1 x 1.
ImageSize imageSizeWithinBounds(int width, int height, int panelWidth, int boundsWidth,
                                int boundsHeight);

}  // namespace shadelab
