// The viewer's render thread gives the image render() gives, and reports errors as results.
#include "shadelab/viewer/render_worker.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "shadelab/mesh/mesh_loader.h"

namespace shadelab {
namespace {

Scene smallScene() {
    Scene scene;
    scene.objects = {SceneObject{}};
    scene.objects[0].mesh = "sphere:10:20";
    scene.options.width = 64;
    scene.options.height = 48;
    return scene;
}

TEST(RenderWorker, GivesTheImageRenderGives) {
    std::atomic<int> done{0};
    RenderWorker worker([&] { ++done; });
    Scene scene = smallScene();
    std::vector<TriangleMesh> meshes = loadSceneMeshes(scene);
    worker.submit(RenderJob{scene, &meshes, 1, "first", {}});
    worker.wait();
    EXPECT_FALSE(worker.busy());
    std::optional<RenderResult> result = worker.take();
    ASSERT_TRUE(result);
    EXPECT_EQ(result->key, "first");
    EXPECT_TRUE(result->error.empty());
    EXPECT_EQ(result->image.pixels, render(scene, meshes).pixels);
    EXPECT_EQ(result->stats.trianglesIn, meshes[0].triangles.size());
    // onDone runs on the worker after the job is marked done, so it may come just after
    // wait() returns.
    for (int i = 0; i < 2000 && done.load() == 0; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    EXPECT_EQ(done.load(), 1);
    EXPECT_FALSE(worker.take());  // taken once
}

TEST(RenderWorker, NewMeshesAtTheSameAddressAreNotMistakenForTheOldOnes) {
    RenderWorker worker;
    Scene scene = smallScene();
    std::vector<TriangleMesh> meshes = loadSceneMeshes(scene);
    worker.submit(RenderJob{scene, &meshes, 1, "", {}});
    worker.wait();
    worker.take();
    // Same vector, same sizes, other positions: a new generation makes the worker rebuild.
    for (Vec3& p : meshes[0].positions) p = p * 0.5f;
    worker.submit(RenderJob{scene, &meshes, 2, "", {}});
    worker.wait();
    EXPECT_EQ(worker.take()->image.pixels, render(scene, meshes).pixels);
}

TEST(RenderWorker, DrawsTheJobsOverlayOverTheImageItRendered) {
    RenderWorker worker;
    Scene scene = smallScene();
    std::vector<TriangleMesh> meshes = loadSceneMeshes(scene);
    RenderJob job{scene, &meshes, 1, "", {}};
    job.overlay = [](Image& image) {
        std::uint8_t* p = image.at(0, 0);
        p[0] = 255;
        p[1] = 0;
        p[2] = 7;
    };
    worker.submit(std::move(job));
    worker.wait();
    std::optional<RenderResult> result = worker.take();
    ASSERT_TRUE(result);
    EXPECT_EQ(result->image.at(0, 0)[2], 7);
    Image plain = render(scene, meshes);
    EXPECT_EQ(
        std::vector<std::uint8_t>(result->image.pixels.begin() + 3, result->image.pixels.end()),
        std::vector<std::uint8_t>(plain.pixels.begin() + 3, plain.pixels.end()));
}

TEST(RenderWorker, AFailedRenderIsAResultWithTheError) {
    RenderWorker worker;
    Scene scene = smallScene();
    Camera broken;
    broken.eye = broken.target;
    scene.camera = broken;
    std::vector<TriangleMesh> meshes = loadSceneMeshes(scene);
    worker.submit(RenderJob{scene, &meshes, 1, "", {}});
    worker.wait();
    std::optional<RenderResult> result = worker.take();
    ASSERT_TRUE(result);
    EXPECT_FALSE(result->error.empty());
    EXPECT_EQ(result->image.width, 0);
}

}  // namespace
}  // namespace shadelab
