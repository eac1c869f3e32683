// Micro-benchmarks of the mesh work whose speed the unit tests no longer assert (Google
// Benchmark): the check and the repair of the Stanford bunny, and the two shading-mesh builds
// that were once quadratic (crease normals of a huge fan, a file normal per corner around one
// vertex), and the scene file's size limit reached on an endless device. A regression to
// quadratic work shows here as a time that grows with the square of the input.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <filesystem>

#include "shadelab/core/error.h"
#include "shadelab/core/vec_math.h"
#include "shadelab/mesh/mesh_check.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/mesh/mesh_repair.h"
#include "shadelab/mesh/normals.h"
#include "shadelab/mesh/triangle_mesh.h"
#include "shadelab/scene/scene_file.h"
#include "support/test_meshes.h"

namespace shadelab {
namespace {

constexpr const char* kBunnyPath = "/usr/share/glmark2/models/bunny.obj";

// The bunny, or an error on the benchmark's state when glmark2-data is not installed.
const TriangleMesh* bunny(benchmark::State& state) {
    static const TriangleMesh mesh =
        std::filesystem::exists(kBunnyPath) ? loadMesh(kBunnyPath) : TriangleMesh{};
    if (mesh.triangles.empty()) {
        state.SkipWithError("the bunny is not installed (glmark2-data)");
        return nullptr;
    }
    return &mesh;
}

void checkBunny(benchmark::State& state) {
    const TriangleMesh* mesh = bunny(state);
    if (mesh == nullptr) return;
    for (auto _ : state) benchmark::DoNotOptimize(checkMesh(*mesh));
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(mesh->triangles.size()));
}

void repairBunny(benchmark::State& state) {
    const TriangleMesh* mesh = bunny(state);
    if (mesh == nullptr) return;
    for (auto _ : state) benchmark::DoNotOptimize(repairMesh(*mesh));
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(mesh->triangles.size()));
}

// A polygon of `corners` corners split into a fan around the first: every triangle shares it.
TriangleMesh fan(int corners) {
    TriangleMesh m;
    m.positions.push_back({0, 0, 0});
    for (int i = 0; i < corners; ++i) {
        float a = 6.2831853f * static_cast<float>(i) / static_cast<float>(corners);
        m.positions.push_back({std::cos(a), std::sin(a), 0});
    }
    for (std::uint32_t i = 1; i < static_cast<std::uint32_t>(corners); ++i)
        m.triangles.push_back({0, i, i + 1});
    return m;
}

void creaseNormalsOfAFan(benchmark::State& state) {
    TriangleMesh m = fan(static_cast<int>(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(buildShadingMesh(m, NormalMethod::Mean, 30.0f));
    state.SetComplexityN(state.range(0));
}

void fileNormalPerCornerAroundOneVertex(benchmark::State& state) {
    TriangleMesh m =
        testing::normalPerCornerAroundOneVertex(static_cast<std::uint32_t>(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(buildShadingMesh(m, NormalMethod::Auto, 180.0f));
    state.SetComplexityN(state.range(0));
}

// `--scene /dev/zero`: read up to the size limit, then refused.
void endlessSceneFileIsRefused(benchmark::State& state) {
    for (auto _ : state) {
        try {
            loadSceneFile("/dev/zero");
            state.SkipWithError("/dev/zero was accepted as a scene file");
            return;
        } catch (const Error&) {
        }
    }
}

BENCHMARK(checkBunny)->Unit(benchmark::kMillisecond);
BENCHMARK(repairBunny)->Unit(benchmark::kMillisecond);
BENCHMARK(creaseNormalsOfAFan)
    ->Unit(benchmark::kMillisecond)
    ->RangeMultiplier(4)
    ->Range(6250, 100000)
    ->Complexity();
BENCHMARK(fileNormalPerCornerAroundOneVertex)
    ->Unit(benchmark::kMillisecond)
    ->RangeMultiplier(4)
    ->Range(6250, 100000)
    ->Complexity();
BENCHMARK(endlessSceneFileIsRefused)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace shadelab

BENCHMARK_MAIN();
