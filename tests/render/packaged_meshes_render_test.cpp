// Every mesh of Debian's assimp-testmodels and openscad-testing-data that the readers accept,
// rendered as a new user would, with no camera or light given: it is in view and not clipped,
// it is lit, it is not seen edge-on, and a mesh that carries materials or colours shows them.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "shadelab/core/error.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/render/data_images.h"
#include "shadelab/render/renderer.h"
#include "shadelab/scene/scene.h"
#include "support/packaged_meshes.h"

namespace shadelab {
namespace {

using testing::packagedMeshFiles;

constexpr int kWidth = 96, kHeight = 72;

struct Coverage {
    int covered = 0, onBorder = 0, lit = 0;
};

Coverage coverageOf(const Image& image, const DataImages& data) {
    Coverage c;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            if (data.objectId[static_cast<std::size_t>(y) * kWidth + x] < 0) continue;
            ++c.covered;
            c.onBorder += x == 0 || y == 0 || x == kWidth - 1 || y == kHeight - 1;
            const std::uint8_t* p = image.at(x, y);
            c.lit += p[0] + p[1] + p[2] > 0;
        }
    return c;
}

TEST(PackagedMeshes, EveryReadableMeshIsFramedLitAndShowsItsColours) {
    std::vector<std::filesystem::path> files = packagedMeshFiles();
    if (files.empty()) GTEST_SKIP() << "neither assimp-testmodels nor openscad-testing-data";
    int rendered = 0, refused = 0, coloured = 0;
    for (const std::filesystem::path& path : files) {
        SCOPED_TRACE(path.string());
        std::vector<TriangleMesh> meshes;
        try {
            meshes.push_back(loadMesh(path.string()));
        } catch (const Error& error) {
            ++refused;  // the readers' refusals have their own tests; each names its file
            EXPECT_NE(std::string(error.what()).find(path.filename().string()), std::string::npos)
                << error.what();
            continue;
        }
        ++rendered;
        Scene scene;
        scene.objects = {SceneObject(path.string())};
        scene.options.width = kWidth;
        scene.options.height = kHeight;
        DataImages data;
        Image image = render(scene, meshes, nullptr, &data);
        Coverage c = coverageOf(image, data);
        // In view, with the framing's margin: nothing touches the image's edge.
        EXPECT_EQ(c.onBorder, 0) << c.covered << " pixels covered";
        // Not edge-on and not lost in the distance: a good share of the image.
        EXPECT_GE(c.covered, kWidth * kHeight / 30);
        // The default light reaches the side that is seen.
        EXPECT_GE(c.lit, c.covered / 2);

        const TriangleMesh& mesh = meshes[0];
        if (mesh.hasFileColors() || mesh.hasFileMaterials()) {
            ++coloured;
            Scene plain = scene;
            plain.options.fileColors = false;
            EXPECT_NE(render(plain, meshes).pixels, image.pixels)
                << "the file's colours are not shown";
        }
    }
    std::printf("rendered %d packaged meshes (%d with materials or colours), %d refused\n",
                rendered, coloured, refused);
    EXPECT_GT(rendered, 30);
    EXPECT_GT(coloured, 3);
}

}  // namespace
}  // namespace shadelab
