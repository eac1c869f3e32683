// Robustness of loadMesh: our corpus of broken files, the broken files of Debian's
// assimp-testmodels and openscad-testing-data, random corruptions of good files, and the
// loader's own checks (extensions, missing files, empty files, bounds).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "shadelab/core/error.h"
#include "shadelab/mesh/mesh_loader.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

const std::string kDataDir = SHADELAB_TEST_DATA_DIR;
bool hasMeshExtension(const fs::path& path) {
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension == ".obj" || extension == ".ply" || extension == ".stl" || extension == ".off";
}

std::vector<std::string> meshFilesIn(const fs::path& folder, bool recursive) {
    std::vector<std::string> files;
    auto add = [&](const fs::directory_entry& entry) {
        if (entry.is_regular_file() && hasMeshExtension(entry.path())) {
            files.push_back(entry.path().string());
        }
    };
    if (recursive) {
        for (const auto& entry : fs::recursive_directory_iterator(folder)) add(entry);
    } else {
        for (const auto& entry : fs::directory_iterator(folder)) add(entry);
    }
    std::sort(files.begin(), files.end());
    return files;
}

// What loading gave: the mesh's counts, or the error. Anything other than a shadelab::Error
// escaping loadMesh fails the test, as does an error that is not one line starting with the
// file's path.
struct Outcome {
    bool loaded = false;
    std::string message;
    std::size_t triangles = 0;
};

Outcome load(const std::string& path) {
    Outcome outcome;
    try {
        TriangleMesh mesh = loadMesh(path);
        outcome.loaded = true;
        outcome.triangles = mesh.triangles.size();
        for (const Triangle& t : mesh.triangles) {
            for (std::uint32_t index : t) EXPECT_LT(index, mesh.positions.size()) << path;
        }
    } catch (const Error& e) {
        outcome.message = e.what();
        EXPECT_EQ(e.kind(), ErrorKind::Input) << path;
        EXPECT_EQ(outcome.message.rfind(path + ":", 0), 0u) << outcome.message;
        EXPECT_EQ(outcome.message.find('\n'), std::string::npos) << outcome.message;
        EXPECT_GT(outcome.message.size(), path.size() + 3) << outcome.message;
    } catch (const std::exception& e) {
        ADD_FAILURE() << path << ": an exception that is not a shadelab::Error: " << e.what();
    }
    return outcome;
}

void expectFails(const std::string& path) {
    Outcome outcome = load(path);
    EXPECT_FALSE(outcome.loaded) << path << " loaded, " << outcome.triangles << " triangles";
    if (!outcome.loaded) std::printf("  %s\n", outcome.message.c_str());
}

TEST(BadInput, EveryFileInTheCorpusFailsWithItsPath) {
    std::vector<std::string> files = meshFilesIn(kDataDir + "/bad", false);
    ASSERT_GE(files.size(), 60u);
    std::set<std::string> extensions;
    for (const std::string& path : files) {
        extensions.insert(fs::path(path).extension().string());
        expectFails(path);
    }
    EXPECT_EQ(extensions, (std::set<std::string>{".obj", ".off", ".ply", ".stl"}));
}

TEST(BadInput, EveryGoodFileLoads) {
    for (const std::string& path : meshFilesIn(kDataDir + "/good", false)) {
        Outcome outcome = load(path);
        EXPECT_TRUE(outcome.loaded) << outcome.message;
    }
}

const fs::path kAssimpModels = "/usr/share/assimp/models";
const fs::path kOpenscadData = "/usr/share/openscad";

TEST(BadInput, AssimpInvalidModelsFail) {
    if (!fs::exists(kAssimpModels / "invalid")) GTEST_SKIP() << "assimp-testmodels not installed";
    std::vector<std::string> files = meshFilesIn(kAssimpModels / "invalid", false);
    files.push_back((kAssimpModels / "OFF/invalid.off").string());
    // empty.obj/.off/.ply, malformed.obj (index 0 and out of range), malformed2.obj (a face
    // without vertices), OutOfMemory.off (353535235358 vertices), OFF/invalid.off (a face of 0).
    EXPECT_GE(files.size(), 7u);
    for (const std::string& path : files) expectFails(path);
}

// Refused at the header's count, before anything of that size is allocated or read.
TEST(BadInput, AssimpOutOfMemoryOffIsRefusedAtItsVertexCount) {
    const std::string path = (kAssimpModels / "invalid/OutOfMemory.off").string();
    if (!fs::exists(path)) GTEST_SKIP() << "assimp-testmodels not installed";
    Outcome outcome = load(path);
    EXPECT_FALSE(outcome.loaded);
    EXPECT_EQ(outcome.message, path + ":2: 353535235358 vertices (the limit is 50000000)");
}

TEST(BadInput, OpenscadBrokenStlFilesFail) {
    const fs::path folder = kOpenscadData / "testdata/stl";
    if (!fs::exists(folder)) GTEST_SKIP() << "openscad-testing-data not installed";
    // OpenSCAD's own tests expect these to be rejected: an empty file, a solid without facets,
    // a coordinate "blah", a facet loop of 4 vertices, and a control byte inside a number.
    for (const char* name : {"empty.stl", "empty2.stl", "invalidvertex.stl", "toomanyvertices.stl",
                             "unparseable.stl"}) {
        expectFails((folder / name).string());
    }
}

TEST(BadInput, OpenscadBadStlFilesAreValidAndLoad) {
    // "bad" only for CGAL (intersecting constraints, an ASCII and two binary files, one of
    // them starting "solid"): as meshes they are fine.
    const fs::path misc = kOpenscadData / "testdata/scad/misc";
    if (!fs::exists(misc)) GTEST_SKIP() << "openscad-testing-data not installed";
    const std::pair<const char*, std::size_t> files[] = {
        {"bad-stl-pcbvicebar.stl", 260},
        {"bad-stl-tardis.stl", 3636},
        {"bad-stl-wing.stl", 842},
    };
    for (const auto& [name, triangles] : files) {
        Outcome outcome = load((misc / name).string());
        EXPECT_TRUE(outcome.loaded) << outcome.message;
        EXPECT_EQ(outcome.triangles, triangles) << name;
    }
    const fs::path features = kOpenscadData / "testdata/scad/3D/features";
    // The same solid as ASCII, binary, and binary with a header starting "solid".
    for (const char* name : {"import.stl", "import_bin.stl", "import_bin_solid.stl"}) {
        Outcome outcome = load((features / name).string());
        EXPECT_TRUE(outcome.loaded) << outcome.message;
        EXPECT_EQ(outcome.triangles, 46u) << name;
    }
}

TEST(BadInput, EveryPackagedModelLoadsOrFailsCleanly) {
    std::vector<std::string> files;
    for (const fs::path& folder : {kAssimpModels, kOpenscadData}) {
        if (!fs::exists(folder)) continue;
        std::vector<std::string> found = meshFilesIn(folder, true);
        files.insert(files.end(), found.begin(), found.end());
    }
    if (files.empty()) GTEST_SKIP() << "neither assimp-testmodels nor openscad-testing-data";
    int loaded = 0;
    for (const std::string& path : files) loaded += load(path).loaded;
    std::printf("%d of %zu packaged models loaded, the rest failed cleanly\n", loaded,
                files.size());
    EXPECT_GT(loaded, 0);
}

TEST(BadInput, KnownGoodPackagedModelsLoadWithTheirCounts) {
    if (!fs::exists(kAssimpModels)) GTEST_SKIP() << "assimp-testmodels not installed";
    const std::pair<const char*, std::size_t> files[] = {
        {"PLY/cube_binary.ply", 12},
        {"PLY/cube.ply", 12},
        {"PLY/Wuson.ply", 3732},
        {"OFF/Cube.off", 12},
        {"OFF/Wuson.off", 3732},
        {"STL/Wuson.stl", 3732},
        {"STL/Spider_ascii.stl", 1368},
        {"STL/Spider_binary.stl", 1368},
        {"STL/3DSMaxExport.STL", 2000},
        {"STL/triangle_with_two_solids.stl", 2},
        {"OBJ/box.obj", 12},
        {"OBJ/WusonOBJ.obj", 3732},
    };
    for (const auto& [name, triangles] : files) {
        Outcome outcome = load((kAssimpModels / name).string());
        EXPECT_TRUE(outcome.loaded) << outcome.message;
        EXPECT_EQ(outcome.triangles, triangles) << name;
    }
    // The same spider as ASCII and binary STL welds to the same vertices.
    TriangleMesh ascii = loadMesh((kAssimpModels / "STL/Spider_ascii.stl").string());
    TriangleMesh binary = loadMesh((kAssimpModels / "STL/Spider_binary.stl").string());
    EXPECT_EQ(ascii.positions.size(), binary.positions.size());
}

// Random bit flips, byte overwrites and truncations of every good file: each corrupted copy
// either loads or fails cleanly (never another exception, a crash, or a long time).
TEST(BadInput, RandomCorruptionsOfGoodFilesNeverEscapeAsAnythingButErrors) {
    fs::path folder =
        fs::temp_directory_path() / ("shadelab_corrupt_" + std::to_string(::getpid()));
    fs::create_directories(folder);
    std::mt19937 random(2024);
    int failures = 0, loads = 0;
    for (const std::string& source : meshFilesIn(kDataDir + "/good", false)) {
        std::ifstream in(source, std::ios::binary);
        std::string original((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
        ASSERT_FALSE(original.empty());
        for (int round = 0; round < 60; ++round) {
            std::string bytes = original;
            switch (round % 3) {
                case 0:
                    for (int flips = 1 + static_cast<int>(random() % 4); flips > 0; --flips) {
                        bytes[random() % bytes.size()] ^= static_cast<char>(1 << (random() % 8));
                    }
                    break;
                case 1:
                    bytes[random() % bytes.size()] = static_cast<char>(random() % 256);
                    bytes[random() % bytes.size()] = "-9.e/ \n#"[random() % 8];
                    break;
                default:
                    bytes.resize(random() % bytes.size());
                    break;
            }
            fs::path path =
                folder / (std::to_string(round) + "_" + fs::path(source).filename().string());
            std::ofstream(path, std::ios::binary)
                .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
            Outcome outcome = load(path.string());
            (outcome.loaded ? loads : failures) += 1;
            fs::remove(path);
        }
    }
    fs::remove_all(folder);
    std::printf("corrupted copies: %d loaded, %d failed cleanly\n", loads, failures);
    EXPECT_GT(failures, 0);
}

TEST(BadInput, NonFiniteCoordinatesLoadAndStayOutOfTheBounds) {
    for (const char* name : {"/good/nan_coordinates.obj", "/good/nan_coordinates.stl"}) {
        TriangleMesh mesh = loadMesh(kDataDir + name);
        bool anyNonFinite = false;
        for (const Vec3& p : mesh.positions) anyNonFinite |= !isFinite(p);
        EXPECT_TRUE(anyNonFinite) << name;
        Bounds bounds = computeBounds(mesh);
        EXPECT_FALSE(bounds.empty);
        EXPECT_TRUE(isFinite(bounds.min) && isFinite(bounds.max)) << name;
    }
}

std::string loadError(const std::string& path) {
    try {
        loadMesh(path);
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Input);
        return e.what();
    }
    ADD_FAILURE() << path << " loaded";
    return {};
}

TEST(MeshLoader, UnknownExtensionsAreRejectedBeforeReading) {
    EXPECT_EQ(loadError(kDataDir + "/make_mesh_files.py"),
              kDataDir +
                  "/make_mesh_files.py: unknown mesh format '.py' (expected .obj, .ply, "
                  ".stl or .off)");
    EXPECT_EQ(loadError("/dev/null"),
              "/dev/null: unknown mesh format '' (expected .obj, .ply, .stl or .off)");
}

TEST(MeshLoader, MissingFilesAndDirectoriesAreErrors) {
    EXPECT_EQ(loadError("/nonexistent/mesh.obj"),
              "/nonexistent/mesh.obj: cannot open: No such file or directory");
    // A bare word that is neither a file nor a primitive: say so, as it was probably a typo.
    EXPECT_EQ(loadError("sphre"),
              "sphre: cannot open: No such file or directory (and not a primitive: sphere, cube, "
              "plane or torus)");
    EXPECT_EQ(loadError(kDataDir + "/good"), kDataDir + "/good: cannot open: Is a directory");
    EXPECT_EQ(loadError(kDataDir + "/bad/empty.obj"), kDataDir + "/bad/empty.obj: empty file");
    EXPECT_EQ(loadError(kDataDir + "/bad/comments_only.obj"),
              kDataDir + "/bad/comments_only.obj: no triangles");
}

TEST(MeshLoader, ExtensionsAreCaseInsensitive) {
    fs::path copy =
        fs::temp_directory_path() / ("shadelab_case_" + std::to_string(::getpid()) + ".OfF");
    fs::copy_file(kDataDir + "/good/tetrahedron.off", copy, fs::copy_options::overwrite_existing);
    EXPECT_EQ(loadMesh(copy.string()).triangles.size(), 4u);
    fs::remove(copy);
}

TEST(MeshLoader, BoundsCoverOnlyReferencedFiniteVertices) {
    TriangleMesh mesh;
    mesh.positions = {{0, 0, 0}, {2, 0, 0}, {0, 3, 0}, {100, 100, 100}, {NAN, 0, 0}};
    mesh.triangles = {{0, 1, 2}, {0, 4, 2}};
    Bounds bounds = computeBounds(mesh);
    EXPECT_FALSE(bounds.empty);
    EXPECT_EQ(bounds.min, Vec3(0, 0, 0));
    EXPECT_EQ(bounds.max, Vec3(2, 3, 0));
    EXPECT_TRUE(computeBounds(TriangleMesh{}).empty);
}

}  // namespace
}  // namespace shadelab
