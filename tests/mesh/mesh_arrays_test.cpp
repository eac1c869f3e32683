// Tests of meshFromArrays: every element type, layouts (C, Fortran, negative and zero strides,
// swapped bytes) giving the same mesh, each refusal with its kind and message, the limits before
// any allocation, and equality with the mesh the readers give for the same data.
#include "shadelab/mesh/mesh_arrays.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "shadelab/core/error.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/mesh/ply_reader.h"
#include "shadelab/render/renderer.h"
#include "support/test_scenes.h"

namespace shadelab {
namespace {

template <class T>
constexpr ElementType typeOf() {
    if constexpr (std::is_same_v<T, float>) return ElementType::Float32;
    if constexpr (std::is_same_v<T, double>) return ElementType::Float64;
    if constexpr (std::is_same_v<T, std::int8_t>) return ElementType::Int8;
    if constexpr (std::is_same_v<T, std::int16_t>) return ElementType::Int16;
    if constexpr (std::is_same_v<T, std::int32_t>) return ElementType::Int32;
    if constexpr (std::is_same_v<T, std::int64_t>) return ElementType::Int64;
    if constexpr (std::is_same_v<T, std::uint8_t>) return ElementType::UInt8;
    if constexpr (std::is_same_v<T, std::uint16_t>) return ElementType::UInt16;
    if constexpr (std::is_same_v<T, std::uint32_t>) return ElementType::UInt32;
    if constexpr (std::is_same_v<T, std::uint64_t>) return ElementType::UInt64;
    if constexpr (std::is_same_v<T, bool>) return ElementType::Bool;
}

// A C-order view of values as rows of `cols` (the vector must outlive the view).
template <class T>
ArrayView view(const std::vector<T>& values, std::int64_t cols = 3) {
    return ArrayView::matrix(values.data(), typeOf<T>(),
                             static_cast<std::int64_t>(values.size()) / cols, cols);
}

template <class T>
std::vector<T> convert(const std::vector<double>& values) {
    std::vector<T> out;
    for (double v : values) out.push_back(static_cast<T>(v));
    return out;
}

// A tetrahedron: integer coordinates, exact in every element type.
const std::vector<double> kVertices = {0, 0, 0, 2, 0, 0, 0, 3, 0, 0, 0, 1};
const std::vector<double> kFaces = {0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2};
const std::vector<double> kNormals = {-1, -1, -1, 1, 0, 0, 0, 1, 0, 0, 0, 1};
const std::vector<double> kColours = {0, 0.25, 0.5, 1, 0, 0, 0, 1, 0, 0.75, 0.75, 0.75};

const std::vector<Vec3> kExpectedPositions = {{0, 0, 0}, {2, 0, 0}, {0, 3, 0}, {0, 0, 1}};
const std::vector<Triangle> kExpectedTriangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};

MeshArrays tetrahedron(const std::vector<float>& vertices, const std::vector<std::int32_t>& faces) {
    MeshArrays arrays;
    arrays.vertices = view(vertices);
    arrays.faces = view(faces);
    return arrays;
}

template <class A, class B>
void expectSameElements(const A& actual, const B& expected) {
    ASSERT_EQ(actual.size(), expected.size());
    for (std::size_t i = 0; i < actual.size(); ++i) EXPECT_EQ(actual[i], expected[i]) << i;
}

void expectSameMesh(const TriangleMesh& a, const TriangleMesh& b) {
    expectSameElements(a.positions, b.positions);
    expectSameElements(a.triangles, b.triangles);
    expectSameElements(a.normals, b.normals);
    expectSameElements(a.normalTriangles, b.normalTriangles);
    expectSameElements(a.colors, b.colors);
    expectSameElements(a.colorTriangles, b.colorTriangles);
    EXPECT_EQ(a.faceColors, b.faceColors);
}

// The message of the Error meshFromArrays throws, after checking its kind.
std::string failure(const MeshArrays& arrays, ErrorKind kind) {
    try {
        meshFromArrays(arrays);
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), kind) << e.what();
        return e.what();
    }
    ADD_FAILURE() << "no error";
    return {};
}

const std::vector<float> kVerticesF = convert<float>(kVertices);
const std::vector<std::int32_t> kFacesI = convert<std::int32_t>(kFaces);

TEST(MeshArrays, BuildsPositionsAndTrianglesFromCOrderArrays) {
    TriangleMesh mesh = meshFromArrays(tetrahedron(kVerticesF, kFacesI));
    expectSameElements(mesh.positions, kExpectedPositions);
    expectSameElements(mesh.triangles, kExpectedTriangles);
    EXPECT_FALSE(mesh.hasFileNormals());
    EXPECT_FALSE(mesh.hasFileColors());
    EXPECT_FALSE(mesh.hasFileMaterials());
    EXPECT_TRUE(mesh.warnings.empty());
}

template <class T>
void expectVerticesOfType() {
    SCOPED_TRACE(elementTypeName(typeOf<T>()));
    std::vector<T> vertices = convert<T>(kVertices);
    MeshArrays arrays = tetrahedron(kVerticesF, kFacesI);
    arrays.vertices = view(vertices);
    arrays.normals = view(vertices);  // any values do as normals
    expectSameElements(meshFromArrays(arrays).positions, kExpectedPositions);
    expectSameElements(meshFromArrays(arrays).normals, kExpectedPositions);
}

TEST(MeshArrays, TakesVerticesAndNormalsOfEveryFloatAndIntegerType) {
    expectVerticesOfType<float>();
    expectVerticesOfType<double>();
    expectVerticesOfType<std::int8_t>();
    expectVerticesOfType<std::int16_t>();
    expectVerticesOfType<std::int32_t>();
    expectVerticesOfType<std::int64_t>();
    expectVerticesOfType<std::uint8_t>();
    expectVerticesOfType<std::uint16_t>();
    expectVerticesOfType<std::uint32_t>();
    expectVerticesOfType<std::uint64_t>();
}

template <class T>
void expectFacesOfType() {
    SCOPED_TRACE(elementTypeName(typeOf<T>()));
    std::vector<T> faces = convert<T>(kFaces);
    MeshArrays arrays = tetrahedron(kVerticesF, kFacesI);
    arrays.faces = view(faces);
    expectSameElements(meshFromArrays(arrays).triangles, kExpectedTriangles);
}

TEST(MeshArrays, TakesFacesOfEveryIntegerType) {
    expectFacesOfType<std::int8_t>();
    expectFacesOfType<std::int16_t>();
    expectFacesOfType<std::int32_t>();
    expectFacesOfType<std::int64_t>();
    expectFacesOfType<std::uint8_t>();
    expectFacesOfType<std::uint16_t>();
    expectFacesOfType<std::uint32_t>();
    expectFacesOfType<std::uint64_t>();
}

TEST(MeshArrays, FortranOrderNegativeStridesAndSwappedBytesGiveTheCOrderMesh) {
    std::vector<double> vertices = kVertices;
    for (std::size_t i = 0; i < vertices.size(); ++i) vertices[i] += 0.1 * double(i);
    std::vector<std::int64_t> faces = convert<std::int64_t>(kFaces);
    MeshArrays cOrder;
    cOrder.vertices = view(vertices);
    cOrder.faces = view(faces);
    const TriangleMesh expected = meshFromArrays(cOrder);
    const std::int64_t rows = 4;

    // Fortran order: column after column.
    std::vector<double> fortranVertices(12);
    std::vector<std::int64_t> fortranFaces(12);
    for (std::int64_t i = 0; i < rows; ++i)
        for (std::int64_t k = 0; k < 3; ++k) {
            fortranVertices[std::size_t(k * rows + i)] = vertices[std::size_t(i * 3 + k)];
            fortranFaces[std::size_t(k * rows + i)] = faces[std::size_t(i * 3 + k)];
        }
    MeshArrays fortran = cOrder;
    fortran.vertices.data = fortranVertices.data();
    fortran.vertices.strides = {8, 8 * rows};
    fortran.faces.data = fortranFaces.data();
    fortran.faces.strides = {8, 8 * rows};
    expectSameMesh(meshFromArrays(fortran), expected);

    // Rows stored last to first, read through a negative row stride (a[::-1] of the reversed
    // array), and columns likewise.
    std::vector<double> reversedRows(12), reversedColumns(12);
    for (std::int64_t i = 0; i < rows; ++i)
        for (std::int64_t k = 0; k < 3; ++k) {
            reversedRows[std::size_t((rows - 1 - i) * 3 + k)] = vertices[std::size_t(i * 3 + k)];
            reversedColumns[std::size_t(i * 3 + 2 - k)] = vertices[std::size_t(i * 3 + k)];
        }
    MeshArrays negativeRows = cOrder;
    negativeRows.vertices.data = reversedRows.data() + 9;
    negativeRows.vertices.strides = {-24, 8};
    expectSameMesh(meshFromArrays(negativeRows), expected);
    MeshArrays negativeColumns = cOrder;
    negativeColumns.vertices.data = reversedColumns.data() + 2;
    negativeColumns.vertices.strides = {24, -8};
    expectSameMesh(meshFromArrays(negativeColumns), expected);

    // Rows spaced apart with padding (a[::2]), at an odd address: no alignment is assumed.
    std::vector<unsigned char> padded(1 + 2 * 24 * rows);
    for (std::int64_t i = 0; i < rows; ++i)
        std::memcpy(padded.data() + 1 + i * 48, vertices.data() + i * 3, 24);
    MeshArrays spaced = cOrder;
    spaced.vertices.data = padded.data() + 1;
    spaced.vertices.strides = {48, 8};
    expectSameMesh(meshFromArrays(spaced), expected);

    // The other byte order (NumPy's '>f8' on this machine).
    std::vector<std::uint64_t> swappedVertices, swappedFaces;
    for (double v : vertices)
        swappedVertices.push_back(__builtin_bswap64(std::bit_cast<std::uint64_t>(v)));
    for (std::int64_t f : faces) swappedFaces.push_back(__builtin_bswap64(std::uint64_t(f)));
    MeshArrays swapped = cOrder;
    swapped.vertices.data = swappedVertices.data();
    swapped.vertices.byteSwapped = true;
    swapped.faces.data = swappedFaces.data();
    swapped.faces.byteSwapped = true;
    expectSameMesh(meshFromArrays(swapped), expected);
}

TEST(MeshArrays, ZeroStrideRepeatsARow) {
    const std::vector<float> row = {1, 2, 3};
    MeshArrays arrays = tetrahedron(kVerticesF, kFacesI);
    arrays.vertices = ArrayView::matrix(row.data(), ElementType::Float32, 4, 3);
    arrays.vertices.strides = {0, 4};
    TriangleMesh mesh = meshFromArrays(arrays);
    expectSameElements(mesh.positions, std::vector<Vec3>(4, Vec3{1, 2, 3}));
}

TEST(MeshArrays, PerVertexNormalsAndColoursIndexLikeTheTriangles) {
    std::vector<float> normals = convert<float>(kNormals), colours = convert<float>(kColours);
    MeshArrays arrays = tetrahedron(kVerticesF, kFacesI);
    arrays.normals = view(normals);
    arrays.colors = view(colours);
    TriangleMesh mesh = meshFromArrays(arrays);
    expectSameElements(mesh.normals,
                       std::vector<Vec3>{{-1, -1, -1}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
    expectSameElements(mesh.normalTriangles, kExpectedTriangles);
    expectSameElements(
        mesh.colors,
        std::vector<Vec3>{{0, 0.25f, 0.5f}, {1, 0, 0}, {0, 1, 0}, {0.75f, 0.75f, 0.75f}});
    expectSameElements(mesh.colorTriangles, kExpectedTriangles);
    EXPECT_FALSE(mesh.faceColors);
}

TEST(MeshArrays, DegenerateTrianglesAreKeptAsTheReadersKeepThem) {
    std::vector<std::int32_t> faces = {0, 0, 1, 2, 2, 2};
    TriangleMesh mesh = meshFromArrays(tetrahedron(kVerticesF, faces));
    expectSameElements(mesh.triangles, std::vector<Triangle>{{0, 0, 1}, {2, 2, 2}});
}

TEST(MeshArrays, AMeshFromArraysEqualsTheSameMeshReadFromAnObjFile) {
    // Values that are not round in binary, written with enough digits to read back exactly.
    std::vector<float> vertices, normals, colours;
    for (std::size_t i = 0; i < kVertices.size(); ++i) {
        vertices.push_back(float(kVertices[i] * 0.37 + 0.011 * double(i)));
        normals.push_back(float(kNormals[i] * 0.71 - 0.003 * double(i)));
        colours.push_back(float(kColours[i] * 0.9 + 0.01));
    }
    std::string obj;
    char line[200];
    for (std::size_t v = 0; v < 4; ++v) {
        std::snprintf(
            line, sizeof line, "v %.9g %.9g %.9g %.9g %.9g %.9g\nvn %.9g %.9g %.9g\n",
            double(vertices[3 * v]), double(vertices[3 * v + 1]), double(vertices[3 * v + 2]),
            double(colours[3 * v]), double(colours[3 * v + 1]), double(colours[3 * v + 2]),
            double(normals[3 * v]), double(normals[3 * v + 1]), double(normals[3 * v + 2]));
        obj += line;
    }
    for (std::size_t f = 0; f < 4; ++f) {
        int a = kFacesI[3 * f] + 1, b = kFacesI[3 * f + 1] + 1, c = kFacesI[3 * f + 2] + 1;
        std::snprintf(line, sizeof line, "f %d//%d %d//%d %d//%d\n", a, a, b, b, c, c);
        obj += line;
    }
    const std::string path = (std::filesystem::temp_directory_path() /
                              ("shadelab_mesh_arrays_" + std::to_string(::getpid()) + ".obj"))
                                 .string();
    std::ofstream(path) << obj;
    TriangleMesh fromFile = loadMesh(path);
    std::filesystem::remove(path);

    MeshArrays arrays = tetrahedron(vertices, kFacesI);
    arrays.normals = view(normals);
    arrays.colors = view(colours);
    TriangleMesh fromArrays = meshFromArrays(arrays);
    ASSERT_TRUE(fromFile.hasFileNormals());
    ASSERT_TRUE(fromFile.hasFileColors());
    expectSameMesh(fromArrays, fromFile);

    // And so the same image, pixel for pixel, in every shading mode.
    Scene scene = testing::frontViewScene(64, 48, 2.5f);
    for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
        scene.options.shading = mode;
        std::vector<TriangleMesh> arrayMeshes, fileMeshes;
        arrayMeshes.push_back(fromArrays);
        fileMeshes.push_back(fromFile);
        const Image fromArraysImage = render(scene, arrayMeshes);
        const Image fromFileImage = render(scene, fileMeshes);
        ASSERT_EQ(fromArraysImage.pixels.size(), 64u * 48u * 3u);
        EXPECT_TRUE(fromArraysImage.pixels == fromFileImage.pixels) << int(mode);
        // Not a blank frame: the tetrahedron covers pixels in more than one shade.
        std::size_t lit = 0;
        for (std::uint8_t value : fromArraysImage.pixels) lit += value != fromArraysImage.pixels[0];
        EXPECT_GT(lit, 300u) << int(mode);
    }
}

TEST(MeshArrays, IntegerColoursAreScaledAsThePlyReaderScalesThem) {
    const std::string ply =
        "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
        "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
        "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
        "0 0 0 0 64 128\n2 0 0 255 0 0\n0 3 0 0 255 0\n0 0 1 191 191 1\n"
        "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";
    TriangleMesh fromFile = readPly(ply, "mem.ply");
    std::vector<std::uint8_t> colours = {0, 64, 128, 255, 0, 0, 0, 255, 0, 191, 191, 1};
    MeshArrays arrays = tetrahedron(kVerticesF, kFacesI);
    arrays.colors = view(colours);
    expectSameMesh(meshFromArrays(arrays), fromFile);

    // Wider integer types are 0..255 too, but for uint16, 0..65535 (the PLY reader's ushort).
    std::vector<std::int64_t> wide(colours.begin(), colours.end());
    arrays.colors = view(wide);
    expectSameElements(meshFromArrays(arrays).colors, fromFile.colors);
    std::vector<std::uint16_t> sixteen(12, 65535);
    sixteen[0] = 0;
    arrays.colors = view(sixteen);
    TriangleMesh mesh = meshFromArrays(arrays);
    EXPECT_EQ(mesh.colors[0], (Vec3{0, 1, 1}));
    EXPECT_EQ(mesh.colors[3], (Vec3{1, 1, 1}));
}

TEST(MeshArrays, RefusesArraysOfTheWrongShape) {
    MeshArrays arrays = tetrahedron(kVerticesF, kFacesI);
    ArrayView& v = arrays.vertices;
    v.shape = {};
    v.strides = {};
    EXPECT_EQ(failure(arrays, ErrorKind::Usage),
              "vertices: expected an array of shape (V, 3), got shape ()");
    v.shape = {4};
    v.strides = {4};
    EXPECT_EQ(failure(arrays, ErrorKind::Usage),
              "vertices: expected an array of shape (V, 3), got shape (4,)");
    v = ArrayView::matrix(kVerticesF.data(), ElementType::Float32, 6, 2);
    EXPECT_EQ(failure(arrays, ErrorKind::Usage),
              "vertices: expected an array of shape (V, 3), got shape (6, 2)");
    v = ArrayView::matrix(kVerticesF.data(), ElementType::Float32, 3, 4);
    EXPECT_EQ(failure(arrays, ErrorKind::Usage),
              "vertices: expected an array of shape (V, 3), got shape (3, 4)");
    v.shape = {2, 2, 3};
    v.strides = {24, 12, 4};
    EXPECT_EQ(failure(arrays, ErrorKind::Usage),
              "vertices: expected an array of shape (V, 3), got shape (2, 2, 3)");

    arrays = tetrahedron(kVerticesF, kFacesI);
    arrays.faces = ArrayView::matrix(kFacesI.data(), ElementType::Int32, 3, 4);
    EXPECT_EQ(failure(arrays, ErrorKind::Usage),
              "faces: expected an array of shape (F, 3), got shape (3, 4)");

    arrays = tetrahedron(kVerticesF, kFacesI);
    arrays.normals = ArrayView::matrix(kVerticesF.data(), ElementType::Float32, 3, 3);
    EXPECT_EQ(failure(arrays, ErrorKind::Usage),
              "normals: expected an array of shape (4, 3), one row per vertex, got shape (3, 3)");
    arrays.normals.reset();
    std::vector<std::uint8_t> rgba(16, 255);
    arrays.colors = view(rgba, 4);
    EXPECT_EQ(failure(arrays, ErrorKind::Usage),
              "colors: expected an array of shape (4, 3), one row per vertex, got shape (4, 4) "
              "(colours have no alpha here: pass the first three columns)");
}

TEST(MeshArrays, RefusesElementTypesWithoutAMeaningHere) {
    MeshArrays arrays = tetrahedron(kVerticesF, kFacesI);
    const std::uint8_t truths[12] = {1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0};
    arrays.vertices = ArrayView::matrix(truths, ElementType::Bool, 4, 3);
    EXPECT_EQ(failure(arrays, ErrorKind::Usage),
              "vertices: expected a float or integer array, got bool");
    arrays.vertices.type = ElementType::Other;
    arrays.vertices.otherTypeName = "complex128";
    EXPECT_EQ(failure(arrays, ErrorKind::Usage),
              "vertices: expected a float or integer array, got complex128");

    arrays = tetrahedron(kVerticesF, kFacesI);
    std::vector<double> floatFaces = kFaces;
    arrays.faces = view(floatFaces);
    EXPECT_EQ(failure(arrays, ErrorKind::Usage), "faces: expected an integer array, got float64");
    arrays.faces = ArrayView::matrix(truths, ElementType::Bool, 4, 3);
    EXPECT_EQ(failure(arrays, ErrorKind::Usage), "faces: expected an integer array, got bool");

    arrays = tetrahedron(kVerticesF, kFacesI);
    arrays.colors = ArrayView::matrix(truths, ElementType::Bool, 4, 3);
    EXPECT_EQ(failure(arrays, ErrorKind::Usage),
              "colors: expected a float or integer array, got bool");
    arrays.colors.reset();
    arrays.normals = ArrayView::matrix(kVerticesF.data(), ElementType::Other, 4, 3);
    arrays.normals->otherTypeName = "float16";
    EXPECT_EQ(failure(arrays, ErrorKind::Usage),
              "normals: expected a float or integer array, got float16");
}

TEST(MeshArrays, RefusesNonFiniteValuesNamingTheRowAndColumn) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    std::vector<float> vertices = kVerticesF;
    vertices[3 * 3 + 1] = nan;
    EXPECT_EQ(failure(tetrahedron(vertices, kFacesI), ErrorKind::Input),
              "vertices[3]: coordinate 1 is not finite (nan)");
    vertices[3 * 3 + 1] = -inf;
    EXPECT_EQ(failure(tetrahedron(vertices, kFacesI), ErrorKind::Input),
              "vertices[3]: coordinate 1 is not finite (-inf)");

    std::vector<double> wide = kVertices;
    wide[2] = 1e300;  // finite, but no float is
    MeshArrays arrays = tetrahedron(kVerticesF, kFacesI);
    arrays.vertices = view(wide);
    EXPECT_EQ(failure(arrays, ErrorKind::Input),
              "vertices[0]: coordinate 2 (1e+300) is beyond the float32 range");

    arrays = tetrahedron(kVerticesF, kFacesI);
    std::vector<float> normals = convert<float>(kNormals);
    normals[4] = inf;
    arrays.normals = view(normals);
    EXPECT_EQ(failure(arrays, ErrorKind::Input), "normals[1]: component 1 is not finite (inf)");
}

TEST(MeshArrays, ZeroNormalsAreKeptForTheRendererToReplace) {
    std::vector<float> normals(12, 0.0f);
    MeshArrays arrays = tetrahedron(kVerticesF, kFacesI);
    arrays.normals = view(normals);
    expectSameElements(meshFromArrays(arrays).normals, std::vector<Vec3>(4, Vec3{}));
}

TEST(MeshArrays, RefusesColoursOutsideTheirRange) {
    MeshArrays arrays = tetrahedron(kVerticesF, kFacesI);
    std::vector<float> colours = convert<float>(kColours);
    colours[5] = 255;
    arrays.colors = view(colours);
    EXPECT_EQ(failure(arrays, ErrorKind::Input),
              "colors[1]: channel 2 is 255, outside 0..1 (float colours are linear 0..1; integer "
              "ones 0..255)");
    colours[5] = -0.5f;
    EXPECT_EQ(failure(arrays, ErrorKind::Input),
              "colors[1]: channel 2 is -0.5, outside 0..1 (float colours are linear 0..1; "
              "integer ones 0..255)");
    colours[5] = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(failure(arrays, ErrorKind::Input), "colors[1]: channel 2 is not finite (nan)");

    std::vector<std::int16_t> integers(12, 10);
    integers[11] = 256;
    arrays.colors = view(integers);
    EXPECT_EQ(failure(arrays, ErrorKind::Input), "colors[3]: channel 2 is 256, outside 0..255");
    integers[11] = -1;
    EXPECT_EQ(failure(arrays, ErrorKind::Input), "colors[3]: channel 2 is -1, outside 0..255");
    std::vector<std::uint64_t> huge(12, 0);
    huge[0] = std::uint64_t(1) << 63;
    arrays.colors = view(huge);
    EXPECT_EQ(failure(arrays, ErrorKind::Input),
              "colors[0]: channel 0 is 9223372036854775808, outside 0..255");
}

TEST(MeshArrays, RefusesIndicesOutOfRangeWithoutWrappingThem) {
    std::vector<std::int32_t> faces = kFacesI;
    faces[3 * 2 + 1] = 4;
    EXPECT_EQ(failure(tetrahedron(kVerticesF, faces), ErrorKind::Input),
              "faces[2]: index 4 is out of range (4 vertices)");
    faces[3 * 2 + 1] = -1;
    EXPECT_EQ(failure(tetrahedron(kVerticesF, faces), ErrorKind::Input),
              "faces[2]: index -1 is out of range (4 vertices)");

    MeshArrays arrays = tetrahedron(kVerticesF, kFacesI);
    // 2^32 would wrap to vertex 0 if narrowed to 32 bits first; 2^32 + 3 to vertex 3.
    std::vector<std::uint64_t> wide = convert<std::uint64_t>(kFaces);
    wide[11] = (std::uint64_t(1) << 32) + 3;
    arrays.faces = view(wide);
    EXPECT_EQ(failure(arrays, ErrorKind::Input),
              "faces[3]: index 4294967299 is out of range (4 vertices)");
    wide[11] = std::numeric_limits<std::uint64_t>::max();
    EXPECT_EQ(failure(arrays, ErrorKind::Input),
              "faces[3]: index 18446744073709551615 is out of range (4 vertices)");
    std::vector<std::int64_t> signedWide = convert<std::int64_t>(kFaces);
    signedWide[0] = std::numeric_limits<std::int64_t>::min();
    arrays.faces = view(signedWide);
    EXPECT_EQ(failure(arrays, ErrorKind::Input),
              "faces[0]: index -9223372036854775808 is out of range (4 vertices)");
    std::vector<std::int8_t> narrow = convert<std::int8_t>(kFaces);
    narrow[0] = -128;
    arrays.faces = view(narrow);
    EXPECT_EQ(failure(arrays, ErrorKind::Input),
              "faces[0]: index -128 is out of range (4 vertices)");

    // One vertex: the message counts it in the singular.
    const std::vector<float> one = {0, 0, 0};
    const std::vector<std::int32_t> face = {0, 0, 1};
    EXPECT_EQ(failure(tetrahedron(one, face), ErrorKind::Input),
              "faces[0]: index 1 is out of range (1 vertex)");
}

TEST(MeshArrays, RefusesFacesThatDrawNothingAsLoadMeshRefusesAFileWithoutFaces) {
    const std::vector<std::int32_t> noFaces;
    EXPECT_EQ(failure(tetrahedron(kVerticesF, noFaces), ErrorKind::Input), "faces: no triangles");
    const std::vector<float> noVertices;
    EXPECT_EQ(failure(tetrahedron(noVertices, noFaces), ErrorKind::Input), "faces: no triangles");
    EXPECT_EQ(failure(tetrahedron(noVertices, kFacesI), ErrorKind::Input),
              "faces[0]: index 0 is out of range (0 vertices)");
}

TEST(MeshArrays, RefusesCountsOverTheLimitsBeforeReadingOrAllocating) {
    // A broadcast view: a billion rows over one row of memory holding NaN. Reading it would
    // report the NaN, and allocating for it would take 12 GB: the limit comes first.
    const float row[3] = {std::numeric_limits<float>::quiet_NaN(), 0, 0};
    MeshArrays arrays = tetrahedron(kVerticesF, kFacesI);
    arrays.vertices = ArrayView::matrix(row, ElementType::Float32, 1'000'000'000, 3);
    arrays.vertices.strides = {0, 4};
    EXPECT_EQ(failure(arrays, ErrorKind::Limit),
              "vertices: 1000000000 vertices (the limit is 50000000)");
    arrays.vertices.shape[0] = std::int64_t(kMaxMeshVertices) + 1;
    EXPECT_EQ(failure(arrays, ErrorKind::Limit),
              "vertices: 50000001 vertices (the limit is 50000000)");

    arrays = tetrahedron(kVerticesF, kFacesI);
    const std::int64_t badFace[3] = {-1, -1, -1};
    arrays.faces = ArrayView::matrix(badFace, ElementType::Int64, std::int64_t(1) << 40, 3);
    arrays.faces.strides = {0, 8};
    EXPECT_EQ(failure(arrays, ErrorKind::Limit),
              "faces: 1099511627776 triangles (the limit is 50000000)");
}

TEST(MeshArrays, ChecksShapesBeforeLimitsBeforeContents) {
    // Every array wrong at once: the first shape problem is reported.
    const float row[3] = {std::numeric_limits<float>::quiet_NaN(), 0, 0};
    MeshArrays arrays;
    arrays.vertices = ArrayView::matrix(row, ElementType::Float32, 1'000'000'000, 3);
    arrays.vertices.strides = {0, 4};
    arrays.faces = ArrayView::matrix(row, ElementType::Float32, 1, 3);
    EXPECT_EQ(failure(arrays, ErrorKind::Usage), "faces: expected an integer array, got float32");
}

}  // namespace
}  // namespace shadelab
