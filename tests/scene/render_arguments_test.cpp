// Tests of what the library's command-line parser offers front ends beyond the CLI
// (render_arguments.h): flags over a Scene the caller holds, a mesh in memory, and the Library
// kind, which needs no output and refuses the command's own options.
#include "shadelab/scene/render_arguments.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "shadelab/core/error.h"
#include "shadelab/scene/demo_scene.h"

namespace shadelab {
namespace {

using Args = std::vector<std::string>;

std::string usageMessage(const Args& args, const RenderBase& base = {}) {
    try {
        parseRenderArgs(args, RenderCommandKind::Library, base);
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Usage);
        return e.what();
    }
    return "(no error)";
}

TEST(RenderArguments, LibraryNeedsNoOutputAndRendersTheDemoWithoutAMesh) {
    RenderCommand command = parseRenderArgs({"--shading=flat"}, RenderCommandKind::Library);
    EXPECT_TRUE(command.outputPath.empty());
    EXPECT_EQ(command.scene.options.shading, ShadingMode::Flat);
    EXPECT_EQ(command.scene.objects.size(), demoScene().objects.size());
}

TEST(RenderArguments, FlagsApplyOverTheGivenSceneAsOverASceneFile) {
    Scene scene = demoScene();
    scene.options.width = 320;
    scene.objects.resize(2);
    scene.objects[1].material.ks = 0.1f;
    RenderBase base;
    base.scene = &scene;
    RenderCommand command = parseRenderArgs({"--ks", "0.7"}, RenderCommandKind::Library, base);
    EXPECT_EQ(command.scene.options.width, 320);
    ASSERT_EQ(command.scene.objects.size(), 2u);
    EXPECT_EQ(command.scene.objects[0].material.ks, 0.7f);
    EXPECT_EQ(command.scene.objects[1].material.ks, 0.7f);
    EXPECT_EQ(scene.objects[1].material.ks, 0.1f);  // the caller's scene is not changed
}

TEST(RenderArguments, AMeshInMemoryIsTheOneObjectNamedAsGiven) {
    RenderBase base;
    base.meshName = "bunny.stl";
    RenderCommand command = parseRenderArgs({"--color", "1,0,0"}, RenderCommandKind::Library, base);
    ASSERT_EQ(command.scene.objects.size(), 1u);
    EXPECT_EQ(command.scene.objects[0].mesh, "bunny.stl");
    EXPECT_EQ(command.scene.objects[0].material.color, Vec3(1, 0, 0));
    EXPECT_EQ(usageMessage({"cube"}, base),
              "unexpected argument 'cube': only one MESH can be given (a mesh is given)");
}

TEST(RenderArguments, LibraryRefusesTheCommandsOwnOptions) {
    for (const char* option : {"-o", "--output", "--frames", "--script"})
        EXPECT_EQ(
            usageMessage({option, "x"}),
            std::string(option) + ": is an option of the shadelab command, not of the library");
    for (const char* option : {"--stats", "--show-tjunctions"})
        EXPECT_EQ(
            usageMessage({option}),
            std::string(option) + ": is an option of the shadelab command, not of the library");
    Scene scene = demoScene();
    RenderBase base;
    base.scene = &scene;
    EXPECT_EQ(usageMessage({"--scene", "a.toml"}, base), "--scene: given with a scene already");
}

}  // namespace
}  // namespace shadelab
