// Clip planes fitted to the scene, automatic framing and its orbit (scene/framing.h), checked on
// rendered pixels where a user sees the difference.
#include "shadelab/scene/framing.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <utility>

#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/mesh/mesh_writer.h"
#include "shadelab/render/renderer.h"
#include "shadelab/scene/parameter_table.h"
#include "support/test_meshes.h"

namespace shadelab {
namespace {

const std::string kAssimpStl = "/usr/share/assimp/models/STL/3DSMaxExport.STL";

Scene oneObject(int width = 200, int height = 150) {
    Scene s;
    s.objects.push_back({"", Mat4::identity(), Material{}});
    s.options.width = width;
    s.options.height = height;
    return s;
}

bool lit(const Image& image, int x, int y) {
    const std::uint8_t* p = image.at(x, y);
    return p[0] || p[1] || p[2];
}

double litFraction(const Image& image) {
    int count = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) count += lit(image, x, y);
    return static_cast<double>(count) / (image.width * image.height);
}

TEST(Framing, GivenEyeFarFromALargeMeshStillShowsIt) {
    // The mesh spans about 100 units and the eye is 125 away: a fixed far plane of 100 clipped
    // every triangle and left the image black. (The target is not its centre: part of it shows.)
    if (!std::filesystem::exists(kAssimpStl)) GTEST_SKIP() << kAssimpStl << " is not installed";
    Scene s = oneObject();
    Camera c;
    c.eye = {1, -110, 60};
    c.target = {0, 0, 0};
    s.camera = c;
    Image image = render(s, {loadMesh(kAssimpStl)});
    EXPECT_GT(litFraction(image), 0.01);  // the part of the skeleton in view: 2%
}

TEST(Framing, FittedPlanesHoldTheBoxTightly) {
    Bounds box;
    box.min = {-1, -1, -1};
    box.max = {1, 1, 1};
    box.empty = false;
    Camera c;
    c.eye = {0, 0, 10};
    Camera fitted = fitClipPlanes(c, box);
    EXPECT_GT(fitted.nearPlane, 8.8f);
    EXPECT_LT(fitted.nearPlane, 9.0f);
    EXPECT_GT(fitted.farPlane, 11.0f);
    EXPECT_LT(fitted.farPlane, 11.2f);
}

TEST(Framing, GivenPlanesAreKeptExactly) {
    Bounds box;
    box.min = {-1, -1, -1};
    box.max = {1, 1, 1};
    box.empty = false;
    Camera c;
    c.eye = {0, 0, 10};
    c.nearPlane = 0.37f;
    Camera nearGiven = fitClipPlanes(c, box);
    EXPECT_EQ(nearGiven.nearPlane, 0.37f);
    EXPECT_GT(nearGiven.farPlane, 11.0f);
    c.farPlane = 12.5f;
    Camera both = fitClipPlanes(c, box);
    EXPECT_EQ(both.nearPlane, 0.37f);
    EXPECT_EQ(both.farPlane, 12.5f);
}

TEST(Framing, EyeInsideTheBoxGetsASmallNearPlaneAndSeesTheWalls) {
    Bounds box;
    box.min = {-5, -5, -5};
    box.max = {5, 5, 5};
    box.empty = false;
    Camera c;
    c.eye = {0, 0, 0};
    c.target = {0, 0, -1};
    Camera fitted = fitClipPlanes(c, box);
    EXPECT_GT(fitted.farPlane, 5.0f);
    EXPECT_LE(fitted.nearPlane, fitted.farPlane * kMinNearOverFar * 1.001f);
    EXPECT_GT(fitted.nearPlane, 0.0f);
    EXPECT_NO_THROW(validateCamera(fitted));
}

Scene withMesh(const TriangleMesh&, Mat4 worldFromObject, int width = 200, int height = 150) {
    Scene s = oneObject(width, height);
    s.objects[0].worldFromObject = worldFromObject;
    Light light;
    light.kind = LightKind::Directional;
    light.direction = {-0.3f, -0.5f, -1.0f};
    s.lights = {light};
    s.ambient = {0.3f, 0.3f, 0.3f};
    s.options.twoSided = true;
    return s;
}

// Columns [first, last] that hold a lit pixel; (-1, -1) when none.
std::pair<int, int> litColumns(const Image& image) {
    int first = -1, last = -1;
    for (int x = 0; x < image.width; ++x)
        for (int y = 0; y < image.height; ++y)
            if (lit(image, x, y)) {
                if (first < 0) first = x;
                last = x;
                break;
            }
    return {first, last};
}

TEST(Framing, ALongThinBoxFillsMostOfTheWidth) {
    // The bounding sphere of a 20 x 1 x 1 box is as tall as it is wide, so it filled about a
    // fifth of the width; fitting the vertices lets the box's length span the image.
    TriangleMesh box = testing::cube();
    Scene s = withMesh(box, scaling({10, 0.5f, 0.5f}));
    Image image = render(s, {box});
    auto [first, last] = litColumns(image);
    ASSERT_GE(first, 0);
    EXPECT_GT(last - first + 1, image.width * 0.8) << first << ".." << last;
    // With the 5% margin nothing touches the border.
    EXPECT_GT(first, 0);
    EXPECT_LT(last, image.width - 1);
}

TEST(Framing, AFlatMeshIsNeverSeenEdgeOn) {
    // A square in each axis plane: in the XZ plane (a floor) and the YZ plane the default
    // three-quarter view looks at it from under 20 degrees; it is turned to 35 degrees.
    TriangleMesh quad = testing::gridQuad(1, 4);  // in the XY plane
    const Mat4 planes[] = {Mat4::identity(), rotation({1, 0, 0}, -90), rotation({0, 1, 0}, 90)};
    for (const Mat4& worldFromObject : planes) {
        Scene s = withMesh(quad, worldFromObject);
        Bounds box = sceneBounds(s, {quad});
        Vec3 back = framingDirection(s.framing, box);
        Vec3 sides = box.max - box.min;
        Vec3 normal = sides.x < 1e-3f   ? Vec3{1, 0, 0}
                      : sides.y < 1e-3f ? Vec3{0, 1, 0}
                                        : Vec3{0, 0, 1};
        EXPECT_GE(std::abs(dot(back, normal)), std::sin(radians(35.0f)) - 1e-5f);
        EXPECT_GT(litFraction(render(s, {quad})), 0.15);
    }
}

// Found by rendering assimp's OBJ/regr_3429812.obj: a flat sheet whose plane is not an axis
// plane has no thin side in its box, and the default view saw it nearly edge-on.
TEST(Framing, ATiltedFlatMeshIsNeverSeenEdgeOn) {
    TriangleMesh quad = testing::gridQuad(1, 4);  // in the XY plane
    // Tilted so that the default view direction lies in the sheet's plane, which is no axis
    // plane: its normal is perpendicular to the view and 30 degrees off the horizontal.
    const Vec3 view = framingDirection(Framing{}, Bounds{});
    const Vec3 side = normalizeOrZero(cross(view, {0, 1, 0}));
    const Vec3 normal = normalizeOrZero(transformDirection(rotation(view, 30), side));
    const Vec3 axis = normalizeOrZero(cross({0, 0, 1}, normal));
    const Mat4 worldFromObject = rotation(axis, degrees(std::acos(normal.z)));
    Scene s = withMesh(quad, worldFromObject);
    ASSERT_NEAR(dot(normalizeOrZero(transformDirection(worldFromObject, {0, 0, 1})), normal), 1,
                1e-5f);
    ASSERT_NEAR(dot(view, normal), 0, 1e-5f);
    Bounds box = sceneBounds(s, {quad});
    Vec3 plane = flatPlaneNormal(s, {quad}, box);
    EXPECT_NEAR(std::abs(dot(plane, normal)), 1, 1e-4f);
    Vec3 back = normalizeOrZero(resolveCamera(s, {quad}).eye - resolveCamera(s, {quad}).target);
    EXPECT_GE(std::abs(dot(back, normal)), std::sin(radians(35.0f)) - 1e-4f);
    EXPECT_GT(litFraction(render(s, {quad})), 0.15);
    // A closed mesh has no plane.
    TriangleMesh cube = testing::cube();
    Scene c = withMesh(cube, Mat4::identity());
    EXPECT_EQ(length(flatPlaneNormal(c, {cube}, sceneBounds(c, {cube}))), 0.0f);
}

TEST(Framing, AzimuthAndElevationTurnTheEyeAboutTheUpAxis) {
    TriangleMesh box = testing::cube();
    Scene s = withMesh(box, translation({5, 0, 0}));
    s.framing.azimuthDeg = 0;
    s.framing.elevationDeg = 0;
    Camera front = resolveCamera(s, {box});
    EXPECT_NEAR(front.target.x, 5, 1e-5f);
    Vec3 back = normalizeOrZero(front.eye - front.target);
    EXPECT_NEAR(back.z, 1, 1e-5f);  // Y up: the front is +Z
    s.framing.azimuthDeg = 90;      // towards the right, +X
    back = normalizeOrZero(resolveCamera(s, {box}).eye - front.target);
    EXPECT_NEAR(back.x, 1, 1e-5f);
    s.framing.elevationDeg = 90;  // straight above, the image's top pointing away from +X
    Camera top = resolveCamera(s, {box});
    back = normalizeOrZero(top.eye - top.target);
    EXPECT_NEAR(back.y, 1, 1e-5f);
    EXPECT_NEAR(top.up.x, -1, 1e-5f);
    EXPECT_NO_THROW(validateCamera(top));
}

TEST(Framing, UpAxisZLooksFromMinusYWithZUp) {
    TriangleMesh box = testing::cube();
    Scene s = withMesh(box, Mat4::identity());
    s.framing.upAxis = UpAxis::PosZ;
    s.framing.azimuthDeg = 0;
    s.framing.elevationDeg = 30;
    Camera c = resolveCamera(s, {box});
    Vec3 back = normalizeOrZero(c.eye - c.target);
    EXPECT_NEAR(back.x, 0, 1e-5f);
    EXPECT_NEAR(back.y, -std::cos(radians(30.0f)), 1e-5f);
    EXPECT_NEAR(back.z, std::sin(radians(30.0f)), 1e-5f);
    EXPECT_EQ(c.up, (Vec3{0, 0, 1}));
}

TEST(Framing, DistanceAndZoomPlaceTheEye) {
    TriangleMesh box = testing::cube();
    Scene s = withMesh(box, Mat4::identity());
    s.framing.distance = 7;
    Camera c = resolveCamera(s, {box});
    EXPECT_NEAR(length(c.eye - c.target), 7, 1e-4f);
    s.framing.zoom = 2;  // the same eye, half the tangent of the half field of view
    Camera zoomed = resolveCamera(s, {box});
    EXPECT_NEAR(length(zoomed.eye - zoomed.target), 7, 1e-4f);
    EXPECT_NEAR(std::tan(radians(zoomed.fovYDeg) * 0.5f),
                0.5f * std::tan(radians(c.fovYDeg) * 0.5f), 1e-5f);
}

TEST(Framing, AutomaticClipPlanesNeverCutTheMesh) {
    TriangleMesh sphere = testing::uvSphere(16, 32);
    Scene s = withMesh(sphere, scaling({30, 30, 30}));
    for (float zoom : {1.0f, 3.0f, 20.0f}) {
        s.framing.zoom = zoom;
        RenderStats stats;
        render(s, {sphere}, &stats);
        EXPECT_EQ(stats.trianglesClipped, 0u) << zoom;
    }
}

// An orthographic cube [-1, 1]^3 seen face-on, 4 units of view height over 100 pixels: it
// covers 50 x 50 pixels wherever the eye is.
Image faceOnOrthographicCube(float distance, RasterizerKind rasterizer) {
    TriangleMesh box = testing::cube();
    Scene s = withMesh(box, Mat4::identity(), 100, 100);
    Camera c;
    c.eye = {0, 0, distance};
    c.projection = Projection::Orthographic;
    c.orthoHeight = 4;
    s.camera = c;
    s.objects[0].material.ks = 0;
    s.options.rasterizer = rasterizer;
    return render(s, {box});
}

TEST(Framing, OrthographicSizeDoesNotDependOnDistance) {
    for (float distance : {1.5f, 4.0f, 400.0f}) {
        Image image = faceOnOrthographicCube(distance, RasterizerKind::Tiled);
        auto [first, last] = litColumns(image);
        EXPECT_EQ(first, 25) << distance;
        EXPECT_EQ(last, 74) << distance;
        EXPECT_NEAR(litFraction(image), 0.25, 1e-9) << distance;
    }
}

TEST(Framing, OrthographicEdgesStayParallel) {
    // A long box seen along its length from above: in perspective its far end is narrower,
    // orthographically both ends are as wide.
    TriangleMesh box = testing::cube();
    Scene s = withMesh(box, scaling({0.5f, 0.5f, 10}), 100, 100);
    Camera c;
    c.eye = {0, 4, 14};
    c.target = {0, 0, 0};
    c.projection = Projection::Orthographic;
    s.camera = c;
    Image image = render(s, {box});
    auto widthOfRow = [&](int y) {
        int n = 0;
        for (int x = 0; x < image.width; ++x) n += lit(image, x, y);
        return n;
    };
    int top = -1, bottom = -1;
    for (int y = 0; y < image.height; ++y)
        if (widthOfRow(y) > 0) {
            if (top < 0) top = y;
            bottom = y;
        }
    ASSERT_GT(bottom - top, 20);
    EXPECT_NEAR(widthOfRow(top + 3), widthOfRow(bottom - 3), 1);
}

TEST(Framing, OrthographicTiledAndReferenceAgreeToThePixel) {
    TriangleMesh sphere = testing::uvSphere(12, 24);
    Scene s = withMesh(sphere, Mat4::identity(), 160, 120);
    s.framing.projection = Projection::Orthographic;
    for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
        s.options.shading = mode;
        s.options.rasterizer = RasterizerKind::Tiled;
        Image tiled = render(s, {sphere});
        s.options.rasterizer = RasterizerKind::Reference;
        Image reference = render(s, {sphere});
        EXPECT_EQ(tiled.pixels, reference.pixels);
        EXPECT_GT(litFraction(tiled), 0.3);
    }
}

TEST(Framing, OrthographicFramingFitsTheProjectedExtent) {
    TriangleMesh box = testing::cube();
    Scene s = withMesh(box, scaling({10, 0.5f, 0.5f}));
    s.framing.projection = Projection::Orthographic;
    Image image = render(s, {box});
    auto [first, last] = litColumns(image);
    // 1 / 1.05 of the width, centred.
    EXPECT_NEAR(last - first + 1, image.width / 1.05, 2.0);
    EXPECT_NEAR(first + last, image.width - 1, 2.0);
}

// The centre pixel's grey level of a sphere seen from eye, lit only by light.
int centreGrey(Vec3 eye, const Light& light) {
    TriangleMesh sphere = testing::uvSphere(24, 48);
    Scene s = oneObject(64, 64);
    s.objects[0].material.ks = 0;
    Camera c;
    c.eye = eye;
    s.camera = c;
    s.lights = {light};
    Image image = render(s, {sphere});
    return image.at(32, 32)[0];
}

TEST(Framing, AHeadlightFollowsTheCamera) {
    Light head;
    head.space = LightSpace::Camera;
    head.position = {0, 0, 0};  // at the eye
    Light fixed = head;
    fixed.space = LightSpace::World;
    fixed.position = {0, 0, 4};
    const int lit = centreGrey({0, 0, 4}, fixed);
    EXPECT_GT(lit, 150);
    for (Vec3 eye : {Vec3{0, 0, 4}, Vec3{4, 0, 0}, Vec3{0, 0, -4}, Vec3{-2, 3, -2}})
        EXPECT_NEAR(centreGrey(eye, head), lit, 2) << eye.x << "," << eye.y << "," << eye.z;
    // The world light stays where it is: from the other side the centre has the ambient alone.
    EXPECT_LT(centreGrey({0, 0, -4}, fixed), 40);
}

TEST(Framing, ALightTakenToWorldAndBackIsTheSame) {
    Camera c;
    c.eye = {1, 2, 5};
    c.target = {0, 1, 0};
    Light head;
    head.space = LightSpace::Camera;
    head.position = {0.5f, -0.25f, -1};
    head.direction = {0, 0, -1};
    Light world = lightInWorld(head, c);
    EXPECT_EQ(world.space, LightSpace::World);
    Vec3 forward = normalizeOrZero(c.target - c.eye);
    EXPECT_NEAR(dot(world.direction, forward), 1, 1e-5f);
    Light back = lightInSpace(world, LightSpace::Camera, c);
    EXPECT_NEAR(back.position.x, 0.5f, 1e-5f);
    EXPECT_NEAR(back.position.y, -0.25f, 1e-5f);
    EXPECT_NEAR(back.position.z, -1, 1e-5f);
}

// mesh as an ASCII STL file: one facet per triangle, its corners repeated.
std::string asciiStl(const TriangleMesh& mesh) {
    std::ostringstream out;
    out << "solid test\n";
    for (const Triangle& t : mesh.triangles) {
        Vec3 n = normalizeOrZero(faceNormalScaled(mesh, t));
        out << "facet normal " << n.x << " " << n.y << " " << n.z << "\nouter loop\n";
        for (std::uint32_t v : t)
            out << "vertex " << mesh.positions[v].x << " " << mesh.positions[v].y << " "
                << mesh.positions[v].z << "\n";
        out << "endloop\nendfacet\n";
    }
    out << "endsolid test\n";
    return out.str();
}

// How many different colours the image of mesh (written to a file named name) has, lit by a
// directional light without a highlight, so that a flat face is one colour.
std::size_t distinctColours(const TriangleMesh& mesh, const std::string& name,
                            NormalMethod normals = NormalMethod::Auto,
                            const char* crease = nullptr) {
    std::filesystem::path path = std::filesystem::temp_directory_path() /
                                 ("shadelab_framing_" + std::to_string(::getpid()) + "_" + name);
    {
        std::ofstream file(path);
        file << (name.ends_with(".stl") ? asciiStl(mesh) : formatObj(mesh));
    }
    Scene s = withMesh(mesh, Mat4::identity());
    s.objects[0].mesh = path.string();
    s.objects[0].material.ks = 0;
    s.options.normals = normals;
    if (crease) {  // as the flag, the scene file and the viewer set it
        const Parameter& row = *findParameter("render", "crease");
        setParam(row, s, *parseParamValue(row, crease).value);
    }
    Image image = render(s, {loadMesh(path.string())});
    std::filesystem::remove(path);
    std::set<std::array<std::uint8_t, 3>> colours;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            colours.insert({p[0], p[1], p[2]});
        }
    return colours.size();
}

TEST(Framing, AnStlCubeShowsFlatFacesByDefault) {
    // Three faces in view and the background: each face one colour.
    EXPECT_LE(distinctColours(testing::cube(), "cube.stl"), 4u);
    // The lecture's averaging is one flag away, and stays the default for other files.
    EXPECT_GT(distinctColours(testing::cube(), "cube.stl", NormalMethod::Mean), 20u);
    EXPECT_GT(distinctColours(testing::cube(), "cube.obj"), 20u);
    // --crease 180, given, is the lecture's averaging for an STL file too.
    EXPECT_GT(distinctColours(testing::cube(), "cube.stl", NormalMethod::Auto, "180"), 20u);
    EXPECT_LE(distinctColours(testing::cube(), "cube.obj", NormalMethod::Auto, "30"), 4u);
}

TEST(Framing, AFinelyTessellatedStlSurfaceStaysSmooth) {
    // Neighbouring facets of this sphere differ by under 8 degrees: no crease splits them.
    TriangleMesh sphere = testing::uvSphere(32, 64);
    std::size_t stl = distinctColours(sphere, "sphere.stl");
    EXPECT_GT(stl, 100u);
    EXPECT_EQ(stl, distinctColours(sphere, "sphere.stl", NormalMethod::Mean));
}

}  // namespace
}  // namespace shadelab
