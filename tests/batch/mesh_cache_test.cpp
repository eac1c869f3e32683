// The batch's mesh cache: one load per mesh however many callers ask at once, a bound on the
// bytes it keeps (least recently used out first), and a mesh over the bound used and dropped.
#include "shadelab/batch/mesh_cache.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>

#include "shadelab/core/error.h"
#include "shadelab/mesh/mesh_loader.h"

namespace shadelab {
namespace {

TEST(MeshCache, ASecondCallerWaitsForTheFirstsLoad) {
    MeshCache cache(0);  // nothing is kept: only the shared load can give the second its mesh
    std::atomic<bool> release{false};
    std::atomic<int> loads{0};
    auto load = [&] {
        ++loads;
        while (!release) std::this_thread::yield();
        return loadMesh("cube");
    };
    std::shared_ptr<const CachedMesh> first, second;
    bool firstLoaded = false, secondLoaded = true;
    std::thread a([&] { first = cache.get("cube", load, firstLoaded); });
    while (loads == 0) std::this_thread::yield();
    std::thread b([&] { second = cache.get("cube", load, secondLoaded); });
    while (cache.waiting() == 0) std::this_thread::yield();
    release = true;
    a.join();
    b.join();
    EXPECT_EQ(loads, 1);
    EXPECT_TRUE(firstLoaded);
    EXPECT_FALSE(secondLoaded);
    EXPECT_EQ(first.get(), second.get());
    EXPECT_EQ(first->meshes.front().triangles.size(), 12u);
    // Over the bound: used, then not kept.
    EXPECT_EQ(cache.meshesKept(), 0u);
    EXPECT_EQ(cache.bytesKept(), 0u);
    EXPECT_EQ(cache.waiting(), 0u);
}

TEST(MeshCache, TheBoundIsKeptLeastRecentlyUsedFirstOut) {
    const std::size_t sphere = meshBytes(loadMesh("sphere:8:16"));
    MeshCache cache(2 * sphere);
    int loads = 0;
    auto get = [&](const std::string& key) {
        bool loaded = false;
        auto mesh = cache.get(
            key,
            [&] {
                ++loads;
                return loadMesh("sphere:8:16");
            },
            loaded);
        EXPECT_LE(cache.bytesKept(), 2 * sphere);
        return mesh;
    };
    get("a");
    get("b");
    get("a");  // a is now the most recent
    get("c");  // b goes
    EXPECT_EQ(loads, 3);
    EXPECT_EQ(cache.meshesKept(), 2u);
    get("a");
    EXPECT_EQ(loads, 3);
    get("b");
    EXPECT_EQ(loads, 4);
    EXPECT_EQ(cache.loads(), 4u);
}

TEST(MeshCache, AHeldMeshOutlivesItsEviction) {
    MeshCache cache(1);
    bool loaded = false;
    auto held = cache.get(
        "a", [] { return loadMesh("sphere:8:16"); }, loaded);
    cache.get(
        "b", [] { return loadMesh("cube"); }, loaded);
    EXPECT_EQ(cache.meshesKept(), 0u);
    EXPECT_FALSE(held->kept);
    EXPECT_EQ(held->meshes.front().triangles.size(), loadMesh("sphere:8:16").triangles.size());
}

TEST(MeshCache, AFailedLoadIsNotKeptAndEveryCallerGetsItsError) {
    MeshCache cache(std::size_t(1) << 30);
    int loads = 0;
    auto failing = [&]() -> TriangleMesh {
        ++loads;
        throw Error(ErrorKind::Input, "a.obj:3: bad face");
    };
    for (int i = 0; i < 2; ++i) {
        bool loaded = false;
        try {
            cache.get("a", failing, loaded);
            FAIL() << "no error";
        } catch (const Error& e) {
            EXPECT_EQ(std::string(e.what()), "a.obj:3: bad face");
        }
    }
    EXPECT_EQ(loads, 2);
    EXPECT_EQ(cache.meshesKept(), 0u);
}

}  // namespace
}  // namespace shadelab
