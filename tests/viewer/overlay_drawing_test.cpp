// The viewer's overlays: lines are depth-tested against the objects, markers sit on the lights.
#include "shadelab/viewer/overlay_drawing.h"

#include <gtest/gtest.h>

#include <cmath>

#include "shadelab/gallery/canvas.h"
#include "shadelab/gallery/overlay.h"
#include "shadelab/gallery/projection.h"
#include "support/test_meshes.h"

namespace shadelab {
namespace {

Scene sphereScene() {
    Scene scene;
    scene.objects = {SceneObject{}};
    scene.objects[0].mesh = "sphere";
    return scene;
}

Camera frontCamera() {
    Camera c;
    c.eye = {0, 0, 4};
    c.nearPlane = 0.5f;
    c.farPlane = 10;
    return c;
}

int countColour(const Image& image, Vec3 colour) {
    int n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            Vec3 c = pixelColour(image, x, y);
            if (length(c - colour) < 0.02f) ++n;
        }
    return n;
}

TEST(OverlayDrawing, DepthIsTheViewDepthOfTheNearestSurface) {
    Scene scene = sphereScene();
    std::vector<TriangleMesh> meshes = {testing::uvSphere(24, 48)};
    std::vector<float> depth = overlayDepth(scene, meshes, frontCamera(), 64, 64);
    // The centre pixel sees the sphere's front pole at z = 1: depth 3 from the eye at z = 4.
    EXPECT_NEAR(depth[32 * 64 + 32], 3.0f, 0.02f);
    EXPECT_TRUE(std::isinf(depth[0]));  // the corner sees nothing
}

TEST(OverlayDrawing, WireframeBehindTheSurfaceIsHidden) {
    Scene scene = sphereScene();
    std::vector<TriangleMesh> meshes = {testing::uvSphere(12, 24)};
    OverlayFlags flags;
    flags.wireframe = true;
    flags.lightMarkers = false;
    OverlayColours colours;
    Image tested = filledImage(200, 200, {0, 0, 0});
    drawOverlays(tested, scene, meshes, {}, frontCamera(), flags, 0.1f, {}, 1, -1, colours);
    Image all = filledImage(200, 200, {0, 0, 0});
    drawWireframe(all, meshes[0], Mat4{}, frontCamera(), colours.wireframe);
    int front = countColour(tested, colours.wireframe);
    int both = countColour(all, colours.wireframe);
    // About half the sphere's edges face away; they are drawn without the depth test only.
    EXPECT_GT(front, 0);
    EXPECT_LT(front, both * 8 / 10);
}

TEST(OverlayDrawing, UniqueEdgesListEachSharedEdgeOnceAndDrawTheSameWireframe) {
    std::vector<TriangleMesh> meshes = {testing::gridQuad(1, 3)};
    MeshEdges edges = uniqueEdges(meshes);
    // A 3 x 3 grid of two triangles per cell: 4 x 3 edges each way plus 9 diagonals.
    ASSERT_EQ(edges.size(), 1u);
    EXPECT_EQ(edges[0].size(), 12u + 12u + 9u);
    Scene scene = sphereScene();
    OverlayFlags flags;
    flags.wireframe = true;
    flags.lightMarkers = false;
    Image perTriangle = filledImage(120, 120, {0, 0, 0});
    Image unique = perTriangle;
    drawOverlays(perTriangle, scene, meshes, {}, frontCamera(), flags, 0.1f, {}, 1);
    drawOverlays(unique, scene, meshes, {}, frontCamera(), flags, 0.1f, {}, 1, -1, {}, nullptr,
                 &edges);
    EXPECT_EQ(perTriangle.pixels, unique.pixels);
}

TEST(OverlayDrawing, VertexNormalsPointOutOfTheSurface) {
    Scene scene = sphereScene();
    std::vector<TriangleMesh> meshes = {testing::uvSphere(12, 24)};
    std::vector<ShadingMesh> geometry = {buildShadingMesh(meshes[0], NormalMethod::Mean, 180)};
    OverlayFlags flags;
    flags.vertexNormals = true;
    flags.lightMarkers = false;
    OverlayColours colours;
    Image image = filledImage(200, 200, {0, 0, 0});
    drawOverlays(image, scene, meshes, geometry, frontCamera(), flags, 0.3f, {}, 1, -1, colours);
    // Normals stick out past the silhouette (radius 1 at distance 4: about 52 pixels from the
    // centre), so some are drawn outside the disc.
    int outside = 0;
    for (int y = 0; y < 200; ++y)
        for (int x = 0; x < 200; ++x)
            if (std::hypot(x + 0.5f - 100, y + 0.5f - 100) > 60 &&
                length(pixelColour(image, x, y) - colours.vertexNormal) < 0.02f)
                ++outside;
    EXPECT_GT(outside, 20);
}

TEST(OverlayDrawing, LightMarkerIsDrawnWhereTheLightProjects) {
    Scene scene = sphereScene();
    Light light;
    light.position = {0.8f, 0.6f, 1};
    scene.lights = {light};
    OverlayFlags flags;
    OverlayColours colours;
    Image image = filledImage(200, 200, {0, 0, 0});
    drawOverlays(image, scene, {}, {}, frontCamera(), flags, 0.1f, {}, 1, -1, colours);
    PixelPoint p = projectToPixel(frontCamera(), 200, 200, light.position);
    int near = 0;
    for (int y = 0; y < 200; ++y)
        for (int x = 0; x < 200; ++x)
            if (length(pixelColour(image, x, y) - colours.light) < 0.02f) {
                EXPECT_LT(std::hypot(x + 0.5f - p.x, y + 0.5f - p.y), 12.0f);
                ++near;
            }
    EXPECT_GT(near, 4);
}

}  // namespace
}  // namespace shadelab
