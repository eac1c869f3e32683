// The viewer's overlays (overlay_drawing.h): a small depth-only rasterizer for the depth test,
// depth-tested lines, and light markers.
#include "shadelab/viewer/overlay_drawing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string_view>

#include "shadelab/gallery/bitmap_font.h"
#include "shadelab/gallery/canvas.h"
#include "shadelab/gallery/projection.h"
#include "shadelab/viewer/light_drag.h"

namespace shadelab {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

// A point on screen: pixel position (the renderer's viewport: y down, centres at +0.5) and the
// inverse of its view depth, which is affine in screen space (so it interpolates linearly
// along a screen line or over a screen triangle, unlike the depth itself).
struct ScreenPoint {
    float x = 0, y = 0, inverseDepth = 0;
    bool valid = false;  // in front of the near plane
};

struct Projector {
    Mat4 clipFromWorld;
    float width, height, nearPlane;

    Projector(const Camera& camera, int w, int h)
        : clipFromWorld(camera.clipFromView(static_cast<float>(w) / static_cast<float>(h)) *
                        camera.viewFromWorld()),
          width(static_cast<float>(w)),
          height(static_cast<float>(h)),
          nearPlane(camera.nearPlane) {}

    ScreenPoint operator()(Vec3 world) const {
        Vec4 clip = clipFromWorld * Vec4(world, 1.0f);
        ScreenPoint p;
        // OpenGL perspective: clip.w is the view depth.
        if (!(clip.w >= nearPlane) || !std::isfinite(clip.w)) return p;
        float invW = 1.0f / clip.w;
        p.x = (clip.x * invW + 1.0f) * 0.5f * width;
        p.y = (1.0f - clip.y * invW) * 0.5f * height;
        p.inverseDepth = invW;
        p.valid = std::isfinite(p.x) && std::isfinite(p.y);
        return p;
    }
};

float edge(const ScreenPoint& a, const ScreenPoint& b, float x, float y) {
    return (b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x);
}

void rasterizeDepth(std::vector<float>& inverseDepth, int width, int height, ScreenPoint a,
                    ScreenPoint b, ScreenPoint c) {
    float area = edge(a, b, c.x, c.y);
    if (!(std::fabs(area) > 0)) return;
    int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x, b.x, c.x}))));
    int x1 = std::min(width - 1, static_cast<int>(std::ceil(std::max({a.x, b.x, c.x}))));
    int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y, b.y, c.y}))));
    int y1 = std::min(height - 1, static_cast<int>(std::ceil(std::max({a.y, b.y, c.y}))));
    float invArea = 1.0f / area;
    for (int y = y0; y <= y1; ++y) {
        float py = static_cast<float>(y) + 0.5f;
        for (int x = x0; x <= x1; ++x) {
            float px = static_cast<float>(x) + 0.5f;
            float wa = edge(b, c, px, py) * invArea;
            float wb = edge(c, a, px, py) * invArea;
            float wc = 1.0f - wa - wb;
            if (wa < 0 || wb < 0 || wc < 0) continue;
            float z = wa * a.inverseDepth + wb * b.inverseDepth + wc * c.inverseDepth;
            float& stored = inverseDepth[static_cast<std::size_t>(y) * width + x];
            stored = std::max(stored, z);
        }
    }
}

// Draws a line whose every pixel passes the depth test: not behind the surface there by more
// than kDepthTolerance of its depth (the wireframe's edges lie on the surface itself).
class LineDrawer {
public:
    LineDrawer(Image& image, const std::vector<float>& depth) : image_(image), depth_(depth) {}

    void draw(ScreenPoint a, ScreenPoint b, Vec3 colour) {
        if (!a.valid || !b.valid) return;
        float dx = b.x - a.x, dy = b.y - a.y;
        float steps = std::ceil(std::max(std::fabs(dx), std::fabs(dy)));
        // A line mostly off screen (a vertex near the eye) is not worth walking pixel by pixel.
        if (!(steps < 8.0f * static_cast<float>(image_.width + image_.height))) return;
        int n = std::max(1, static_cast<int>(steps));
        for (int i = 0; i <= n; ++i) {
            float t = static_cast<float>(i) / static_cast<float>(n);
            int x = static_cast<int>(std::floor(a.x + dx * t));
            int y = static_cast<int>(std::floor(a.y + dy * t));
            if (x < 0 || y < 0 || x >= image_.width || y >= image_.height) continue;
            float inverseDepth = a.inverseDepth + (b.inverseDepth - a.inverseDepth) * t;
            float surface = depth_[static_cast<std::size_t>(y) * image_.width + x];
            if (1.0f / inverseDepth > surface * (1.0f + kDepthTolerance)) continue;
            setPixel(image_, x, y, colour);
        }
    }

private:
    static constexpr float kDepthTolerance = 0.01f;
    Image& image_;
    const std::vector<float>& depth_;
};

}  // namespace

std::vector<float> overlayDepth(const Scene& scene, const std::vector<TriangleMesh>& meshes,
                                const Camera& camera, int width, int height) {
    std::vector<float> inverseDepth(static_cast<std::size_t>(width) * height, 0.0f);
    Projector project(camera, width, height);
    std::vector<ScreenPoint> points;
    for (std::size_t i = 0; i < scene.objects.size() && i < meshes.size(); ++i) {
        const TriangleMesh& mesh = meshes[i];
        points.clear();
        for (Vec3 p : mesh.positions)
            points.push_back(project(transformPoint(scene.objects[i].worldFromObject, p)));
        for (const Triangle& t : mesh.triangles) {
            const ScreenPoint &a = points[t[0]], &b = points[t[1]], &c = points[t[2]];
            if (a.valid && b.valid && c.valid) rasterizeDepth(inverseDepth, width, height, a, b, c);
        }
    }
    for (float& d : inverseDepth) d = d > 0 ? 1.0f / d : kInfinity;
    return inverseDepth;
}

void drawOverlays(Image& image, const Scene& scene, const std::vector<TriangleMesh>& meshes,
                  const std::vector<ShadingMesh>& geometry, const Camera& camera,
                  const OverlayFlags& flags, float normalLength, Vec3 lightCenter, float lightReach,
                  int highlightLight, const OverlayColours& colours,
                  const std::vector<float>* depth, const MeshEdges* edges) {
    if (image.width < 1 || image.height < 1) return;
    const bool lines = flags.wireframe || flags.faceNormals || flags.vertexNormals;
    if (lines) {
        std::vector<float> computed;
        if (!depth || depth->size() != static_cast<std::size_t>(image.width) * image.height) {
            computed = overlayDepth(scene, meshes, camera, image.width, image.height);
            depth = &computed;
        }
        LineDrawer drawer(image, *depth);
        Projector project(camera, image.width, image.height);
        std::vector<ScreenPoint> points;
        for (std::size_t i = 0; i < scene.objects.size() && i < meshes.size(); ++i) {
            const Mat4& worldFromObject = scene.objects[i].worldFromObject;
            const Mat4 normalFromObject = normalMatrix(worldFromObject);
            const TriangleMesh& mesh = meshes[i];
            auto world = [&](Vec3 p) { return transformPoint(worldFromObject, p); };
            auto worldNormal = [&](Vec3 n) {
                return normalizeOrZero(transformDirection(normalFromObject, n)) * normalLength;
            };
            if (flags.wireframe) {
                points.clear();
                for (Vec3 p : mesh.positions) points.push_back(project(world(p)));
                if (edges && i < edges->size()) {
                    for (const std::array<std::uint32_t, 2>& e : (*edges)[i])
                        drawer.draw(points[e[0]], points[e[1]], colours.wireframe);
                } else {
                    for (const Triangle& t : mesh.triangles)
                        for (int k = 0; k < 3; ++k)
                            drawer.draw(points[t[k]], points[t[(k + 1) % 3]], colours.wireframe);
                }
            }
            if (flags.faceNormals)
                for (const Triangle& t : mesh.triangles) {
                    Vec3 a = world(mesh.positions[t[0]]), b = world(mesh.positions[t[1]]),
                         c = world(mesh.positions[t[2]]);
                    Vec3 centroid = (a + b + c) / 3.0f;
                    Vec3 n = normalizeOrZero(cross(b - a, c - a)) * normalLength;
                    if (length(n) > 0)
                        drawer.draw(project(centroid), project(centroid + n), colours.faceNormal);
                }
            if (flags.vertexNormals && i < geometry.size()) {
                const ShadingMesh& shading = geometry[i];
                for (std::size_t v = 0; v < shading.positions.size(); ++v) {
                    Vec3 p = world(shading.positions[v]);
                    Vec3 n = worldNormal(shading.normals[v]);
                    if (length(n) > 0)
                        drawer.draw(project(p), project(p + n), colours.vertexNormal);
                }
            }
        }
    }
    if (flags.lightMarkers) {
        int radius = std::max(4, std::min(image.width, image.height) / 80);
        for (std::size_t i = 0; i < scene.lights.size(); ++i) {
            const Light& light = scene.lights[i];
            Vec3 at = lightMarkerWorld(lightInWorld(light, camera), lightCenter, lightReach);
            PixelPoint p = projectToPixel(camera, image.width, image.height, at);
            if (!(p.depth > 0 && p.depth < 1)) continue;
            Vec3 colour =
                static_cast<int>(i) == highlightLight ? colours.selectedLight : colours.light;
            int x = static_cast<int>(std::floor(p.x)), y = static_cast<int>(std::floor(p.y));
            if (light.kind != LightKind::Point) {
                // Directional and spot lights: a line the way the light travels.
                Vec3 towards = at + normalizeOrZero(light.direction) * (lightReach * 0.25f);
                PixelPoint q = projectToPixel(camera, image.width, image.height, towards);
                if (q.depth > 0 && q.depth < 1)
                    drawLine(image, x, y, static_cast<int>(std::floor(q.x)),
                             static_cast<int>(std::floor(q.y)), colour);
            }
            drawMarker(image, x, y, radius, colour);
        }
    }
}

MeshEdges uniqueEdges(const std::vector<TriangleMesh>& meshes) {
    MeshEdges all;
    for (const TriangleMesh& mesh : meshes) {
        std::vector<std::uint64_t> keys;
        keys.reserve(mesh.triangles.size() * 3);
        for (const Triangle& t : mesh.triangles)
            for (int k = 0; k < 3; ++k) {
                std::uint64_t a = t[k], b = t[(k + 1) % 3];
                keys.push_back(a < b ? a << 32 | b : b << 32 | a);
            }
        std::sort(keys.begin(), keys.end());
        keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
        std::vector<std::array<std::uint32_t, 2>>& edges = all.emplace_back();
        edges.reserve(keys.size());
        for (std::uint64_t key : keys)
            edges.push_back({static_cast<std::uint32_t>(key >> 32),
                             static_cast<std::uint32_t>(key & 0xffffffffu)});
    }
    return all;
}

const MeshEdges& OverlayDepthCache::edges(const std::vector<TriangleMesh>& meshes,
                                          std::uint64_t meshGeneration) {
    if (meshGeneration != edgesGeneration_ || edges_.size() != meshes.size()) {
        edges_ = uniqueEdges(meshes);
        edgesGeneration_ = meshGeneration;
    }
    return edges_;
}

const std::vector<float>& OverlayDepthCache::depth(const Scene& scene,
                                                   const std::vector<TriangleMesh>& meshes,
                                                   std::uint64_t meshGeneration,
                                                   const Camera& camera, int width, int height) {
    // The key: exactly what the depth depends on, as bytes.
    std::string key;
    auto append = [&](const void* data, std::size_t size) {
        key.append(static_cast<const char*>(data), size);
    };
    append(&meshGeneration, sizeof meshGeneration);
    append(&width, sizeof width);
    append(&height, sizeof height);
    append(&camera, sizeof camera);
    for (const SceneObject& object : scene.objects)
        append(&object.worldFromObject, sizeof object.worldFromObject);
    if (key != key_) {
        depth_ = overlayDepth(scene, meshes, camera, width, height);
        key_ = std::move(key);
    }
    return depth_;
}

void drawOverlays(Image& image, const OverlaySnapshot& snapshot,
                  const std::vector<TriangleMesh>& meshes, OverlayDepthCache* cache) {
    static const std::vector<ShadingMesh> kNoGeometry;
    const Camera camera = snapshot.scene.camera.value_or(Camera{});
    const OverlayFlags& flags = snapshot.flags;
    const std::vector<float>* depth = nullptr;
    const MeshEdges* edges = nullptr;
    if (cache && (flags.wireframe || flags.faceNormals || flags.vertexNormals))
        depth = &cache->depth(snapshot.scene, meshes, snapshot.meshGeneration, camera, image.width,
                              image.height);
    if (cache && flags.wireframe) edges = &cache->edges(meshes, snapshot.meshGeneration);
    drawOverlays(image, snapshot.scene, meshes,
                 snapshot.geometry ? *snapshot.geometry : kNoGeometry, camera, flags,
                 snapshot.normalLength, snapshot.lightCenter, snapshot.lightReach,
                 snapshot.highlightLight, OverlayColours{}, depth, edges);
    if (snapshot.explain) drawExplainOverlay(image, *snapshot.explain);
}

Vec3 arrowColour(const OverlayColours& colours, const std::string& name) {
    switch (name.empty() ? 'N' : name[0]) {
        case 'L':
            return colours.arrowL;
        case 'R':
            return colours.arrowR;
        case 'H':
            return colours.arrowH;
        case 'V':
            return colours.arrowV;
        default:
            return colours.arrowN;
    }
}

ExplainOverlay explainOverlay(const PixelExplanation& e, const Camera& camera, int width,
                              int height) {
    ExplainOverlay overlay;
    const float sx = e.width > 0 ? static_cast<float>(width) / static_cast<float>(e.width) : 1;
    const float sy = e.height > 0 ? static_cast<float>(height) / static_cast<float>(e.height) : 1;
    auto scaled = [&](Vec2 p) { return Vec2{p.x * sx, p.y * sy}; };
    overlay.pixel = scaled(Vec2{static_cast<float>(e.x) + 0.5f, static_cast<float>(e.y) + 0.5f});
    for (const ExplainArrow& arrow : e.arrows)
        overlay.arrows.push_back({arrow.name, scaled(arrow.from), scaled(arrow.to)});
    if (e.mainSample >= 0 && static_cast<std::size_t>(e.mainSample) < e.samples.size())
        for (const ExplainedPoint& point :
             e.samples[static_cast<std::size_t>(e.mainSample)].points) {
            if (point.where == "pixel") continue;  // Phong: the pixel itself
            PixelPoint p = projectToPixel(camera, width, height, point.position);
            if (!(p.depth > 0 && p.depth < 1)) continue;
            overlay.points.push_back({Vec2{p.x, p.y}, point.weight});
        }
    return overlay;
}

// A label in colour over a black shadow, readable on a lit surface.
void drawLabel(Image& image, int x, int y, std::string_view text, Vec3 colour) {
    drawText(image, x + 1, y + 1, text, Vec3{0, 0, 0}, 1);
    drawText(image, x, y, text, colour, 1);
}

// Arrows shorter than kShortArrow pixels point (nearly) at the eye: drawn as a ring of radius
// kRing.
constexpr float kShortArrow = 4.0f, kRing = 5.0f;

void drawExplainOverlay(Image& image, const ExplainOverlay& overlay,
                        const OverlayColours& colours) {
    auto pixel = [](float v) { return static_cast<int>(std::floor(v)); };
    const int px = pixel(overlay.pixel.x), py = pixel(overlay.pixel.y);
    // Where the value was computed, joined to the pixel it was interpolated to.
    for (const ExplainOverlay::Point& point : overlay.points) {
        int x = pixel(point.at.x), y = pixel(point.at.y);
        drawLine(image, x, y, px, py, colours.evaluatedPoint);
        drawMarker(image, x, y, 4, colours.evaluatedPoint);
        char weight[16];
        std::snprintf(weight, sizeof weight, "%.2f", static_cast<double>(point.weight));
        drawLabel(image, x + 6, y + 4, weight, colours.evaluatedPoint);
    }
    for (const ExplainArrow& arrow : overlay.arrows) {
        Vec3 colour = arrowColour(colours, arrow.name);
        Vec2 d{arrow.to.x - arrow.from.x, arrow.to.y - arrow.from.y};
        float len = std::hypot(d.x, d.y);
        int x0 = pixel(arrow.from.x), y0 = pixel(arrow.from.y);
        if (!(len >= kShortArrow)) {
            // Along the line of sight (V always is: the pixel's ray runs from the eye to the
            // point): a ring around the point, the arrow seen end on, and its name.
            for (int i = 0; i < 24; ++i) {
                float a0 = 2 * kPi * static_cast<float>(i) / 24.0f;
                float a1 = 2 * kPi * static_cast<float>(i + 1) / 24.0f;
                drawLine(image, x0 + static_cast<int>(std::lround(kRing * std::cos(a0))),
                         y0 + static_cast<int>(std::lround(kRing * std::sin(a0))),
                         x0 + static_cast<int>(std::lround(kRing * std::cos(a1))),
                         y0 + static_cast<int>(std::lround(kRing * std::sin(a1))), colour);
            }
            drawLabel(image, x0 - static_cast<int>(kRing) - textWidth(arrow.name, 1),
                      y0 - static_cast<int>(kRing) - textHeight(arrow.name, 1) + 2, arrow.name,
                      colour);
            continue;
        }
        int x1 = pixel(arrow.to.x), y1 = pixel(arrow.to.y);
        drawLine(image, x0, y0, x1, y1, colour, 2);
        // The head: two strokes back from the tip, 25 degrees either side of the shaft.
        Vec2 u{d.x / len, d.y / len};
        float head = std::min(8.0f, 0.4f * len), c = std::cos(0.436f), s = std::sin(0.436f);
        for (float side : {-1.0f, 1.0f}) {
            Vec2 back{-(u.x * c - side * u.y * s), -(side * u.x * s + u.y * c)};
            drawLine(image, x1, y1, pixel(arrow.to.x + back.x * head),
                     pixel(arrow.to.y + back.y * head), colour, 2);
        }
        // The name just past the tip, centred on the shaft's line.
        int w = textWidth(arrow.name, 1), h = textHeight(arrow.name, 1);
        drawLabel(image, pixel(arrow.to.x + u.x * 8.0f) - w / 2,
                  pixel(arrow.to.y + u.y * 8.0f) - h / 2, arrow.name, colour);
    }
}

}  // namespace shadelab
