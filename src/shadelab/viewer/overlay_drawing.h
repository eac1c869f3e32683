// What the viewer draws over the render: the wireframe, face and vertex normals as short lines,
// and a marker for each light. Lines are depth-tested against a depth buffer of the objects
// drawn here (the renderer keeps its own depth to itself), so hidden edges and normals on the
// far side do not show.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "shadelab/explain/pixel_explain.h"
#include "shadelab/image/image.h"
#include "shadelab/mesh/normals.h"
#include "shadelab/mesh/triangle_mesh.h"
#include "shadelab/scene/scene.h"

namespace shadelab {

// What is drawn over the render (never saved in the scene file, never in `screenshot image`).
struct OverlayFlags {
    bool wireframe = false;
    bool faceNormals = false;
    bool vertexNormals = false;
    bool lightMarkers = true;
};

// The shading meshes (vertex normals as the renderer computes them for the scene's normal
// settings) of each object, shared so that a frame being drawn on another thread keeps the
// ones it started with when the settings change.
using OverlayGeometry = std::shared_ptr<const std::vector<ShadingMesh>>;

struct OverlayColours {
    Vec3 wireframe{0.2f, 0.9f, 0.3f};
    Vec3 faceNormal{1.0f, 0.85f, 0.1f};
    Vec3 vertexNormal{0.2f, 0.6f, 1.0f};
    Vec3 light{1.0f, 0.2f, 0.8f};
    Vec3 selectedLight{1.0f, 1.0f, 1.0f};
    // The explained pixel's arrows (by the first letter of their name), in the page's colours
    // (apps/web/page/explain.js), and the points where flat and Gouraud shading evaluated the
    // model.
    Vec3 arrowN{255 / 255.0f, 213 / 255.0f, 74 / 255.0f};
    Vec3 arrowL{255 / 255.0f, 138 / 255.0f, 61 / 255.0f};
    Vec3 arrowR{79 / 255.0f, 195 / 255.0f, 247 / 255.0f};
    Vec3 arrowH{229 / 255.0f, 124 / 255.0f, 240 / 255.0f};
    Vec3 arrowV{126 / 255.0f, 224 / 255.0f, 126 / 255.0f};
    Vec3 evaluatedPoint{1.0f, 1.0f, 1.0f};
};

// The colour an arrow of PixelExplanation::arrows is drawn in, by its name ("N", "L0", ...).
Vec3 arrowColour(const OverlayColours& colours, const std::string& name);

// What the viewer draws for an explained pixel (ViewerState::explainAt), in the pixels of the
// image it is drawn over: the explanation's arrows N, V and each light's L, R (or H), and the
// points where the model was evaluated when that is not the pixel itself (flat: the centroid;
// Gouraud: the triangle's vertices, labelled with their interpolation weights).
struct ExplainOverlay {
    struct Point {
        Vec2 at;  // image pixels
        float weight = 1;
    };
    std::vector<ExplainArrow> arrows;
    std::vector<Point> points;
    Vec2 pixel{0, 0};  // the explained pixel's centre
};

// The overlay of explanation e for an image of width x height seen by camera (e's image scaled
// to that size: the viewer draws it over its half-size images while dragging too).
ExplainOverlay explainOverlay(const PixelExplanation& e, const Camera& camera, int width,
                              int height);
// Draws overlay over image: each arrow a line with a head and its name at the tip (one along
// the line of sight, as V always is, a ring around the point), each evaluated point a marker
// (joined to the pixel) with its weight.
void drawExplainOverlay(Image& image, const ExplainOverlay& overlay,
                        const OverlayColours& colours = {});

// Scene-space view depth of every pixel of a width x height image of the objects seen by
// camera (positive, world units along the view direction; +infinity where nothing is), with
// the renderer's pixel conventions. Triangles reaching behind the near plane are left out
// (the overlays only need it approximately there).
std::vector<float> overlayDepth(const Scene& scene, const std::vector<TriangleMesh>& meshes,
                                const Camera& camera, int width, int height);

// Each edge of each mesh once (a shared edge belongs to two triangles), as vertex pairs.
using MeshEdges = std::vector<std::vector<std::array<std::uint32_t, 2>>>;
MeshEdges uniqueEdges(const std::vector<TriangleMesh>& meshes);

// What the overlays keep between frames: overlayDepth, computed again only when the camera, the
// image size, the meshes or the objects' placement change, not for lighting or material (a
// light's slider dragged with the wireframe on); and the meshes' unique edges. Used by one
// thread at a time.
class OverlayDepthCache {
public:
    const std::vector<float>& depth(const Scene& scene, const std::vector<TriangleMesh>& meshes,
                                    std::uint64_t meshGeneration, const Camera& camera, int width,
                                    int height);
    const MeshEdges& edges(const std::vector<TriangleMesh>& meshes, std::uint64_t meshGeneration);

private:
    std::string key_;
    std::vector<float> depth_;
    std::uint64_t edgesGeneration_ = ~std::uint64_t(0);
    MeshEdges edges_;
};

// Draws the enabled overlays over image, a render of scene seen by camera (of any size: the
// overlays are drawn at the image's size). geometry[i] is the shading mesh of object i (for
// vertex normals); normal lines are normalLength world units long. The marker of light
// highlightLight (-1: none) is drawn in the selected colour. lightCenter and lightReach place
// directional lights' markers (lightMarkerWorld). depth, when given, is overlayDepth at the
// image's size; edges, when given, uniqueEdges(meshes) (else each triangle's edges are drawn,
// shared ones twice).
void drawOverlays(Image& image, const Scene& scene, const std::vector<TriangleMesh>& meshes,
                  const std::vector<ShadingMesh>& geometry, const Camera& camera,
                  const OverlayFlags& flags, float normalLength, Vec3 lightCenter, float lightReach,
                  int highlightLight = -1, const OverlayColours& colours = {},
                  const std::vector<float>* depth = nullptr, const MeshEdges* edges = nullptr);

// Everything drawing the overlays of one frame needs, copied from the viewer's state so that
// the render thread can draw them over the image it rendered, with the same camera.
struct OverlaySnapshot {
    Scene scene;  // with its camera
    OverlayFlags flags;
    OverlayGeometry geometry;  // null unless vertex normals are drawn
    float normalLength = 0;
    Vec3 lightCenter{0, 0, 0};
    float lightReach = 1;
    int highlightLight = -1;
    std::uint64_t meshGeneration = 0;
    std::optional<ExplainOverlay> explain;  // an explained pixel's arrows, drawn last
};

// drawOverlays for a snapshot; meshes are the snapshot scene's. cache may be null.
void drawOverlays(Image& image, const OverlaySnapshot& snapshot,
                  const std::vector<TriangleMesh>& meshes, OverlayDepthCache* cache);

}  // namespace shadelab
