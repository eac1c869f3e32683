// Micro-benchmarks of the back end's inner kernels, each instruction set side by side in one run
// (Google Benchmark): the illumination kernel (sixteen points, four point lights with distance
// attenuation, Phong specular with the default shininess, as the quad-phong scene) and the tile
// coverage (one small and one tile-filling triangle). They say which variant is faster on this
// machine and what a kernel costs per pixel; bench/run.sh and shadelab_compare decide the targets.
#include <benchmark/benchmark.h>

#include <vector>

#include "shadelab/raster/tile_coverage.h"
#include "shadelab/render/tiled_pipeline.h"
#include "shadelab/shading/illumination_batch.h"

namespace shadelab {
namespace {

LightingSetup fourPointLights() {
    LightingSetup setup;
    setup.ambient = {0.1f, 0.1f, 0.1f};
    const Vec3 positions[4] = {
        {-0.9f, 0.5f, 0.4f}, {0.9f, 0.5f, 0.4f}, {-0.9f, -0.5f, 0.4f}, {0.9f, -0.5f, 0.4f}};
    for (const Vec3& p : positions) {
        EyeLight light;
        light.positionView = p;
        light.diffuse = light.specular = {0.5f, 0.4f, 0.3f};
        light.attenuation = {1.0f, 0.3f, 0.3f};
        setup.lights.push_back(light);
    }
    return setup;
}

// Points of a plane one unit in front of the eye, facing it.
IlluminationBatch planeBatch() {
    IlluminationBatch batch{};
    for (int l = 0; l < kBatchLanes; ++l) {
        batch.positionView[0][l] = -0.5f + 0.06f * static_cast<float>(l);
        batch.positionView[1][l] = 0.1f;
        batch.positionView[2][l] = -1.0f;
        batch.normalView[2][l] = 1.0f;
    }
    return batch;
}

void illuminate(benchmark::State& state, IlluminateBatchFn fn) {
    const LightingSetup setup = fourPointLights();
    const Material material;
    IlluminationBatch batch = planeBatch();
    for (auto _ : state) {
        fn(setup, material, batch);
        benchmark::DoNotOptimize(batch.colour);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * kBatchLanes);  // pixels
}

void coverage(benchmark::State& state, TileCoverageFn fn, float size) {
    // A triangle of the given size in pixels at the corner of a 64x64 tile at the origin.
    RasterVertex v[3] = {
        {10.3f, 10.6f, 0.4f, 1}, {10.3f + size, 11.1f, 0.5f, 1}, {10.9f, 10.6f + size, 0.6f, 1}};
    TriangleSetup t;
    const PixelRect viewport{0, 0, 64, 64};
    setupTriangle(v, viewport, t);
    std::vector<float> depth(64 * 64);
    std::vector<std::uint32_t> owner(64 * 64);
    std::uint64_t pixels = 0;
    // Only the rows the triangle can reach are reset between iterations.
    const auto resetEnd = depth.begin() + 64 * std::min(64, t.bounds.y1);
    for (auto _ : state) {
        std::fill(depth.begin(), resetEnd, 1.0f);
        pixels += fn(t, viewport, {depth.data(), owner.data(), 0, 0, 64}, 1);
        benchmark::DoNotOptimize(depth.data());
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(pixels));
}

// Phong's varyings (eye-space position and normal) of a run of n pixels of a small triangle.
void interpolate(benchmark::State& state, int n) {
    RasterVertex v[3] = {
        {10.3f, 10.6f, 0.4f, 0.5f}, {16.1f, 11.1f, 0.5f, 0.6f}, {10.9f, 15.2f, 0.6f, 0.7f}};
    detail::TileTriangle t{};
    setupTriangle(v, PixelRect{0, 0, 64, 64}, t.setup);
    t.varyingOffset[0] = 0;
    t.varyingOffset[1] = 6;
    t.varyingOffset[2] = 12;
    const float varyings[18] = {0.1f, 0.2f, -1.0f, 0.0f, 0.0f,  1.0f,  0.15f, 0.2f, -1.1f,
                                0.1f, 0.0f, 1.0f,  0.1f, 0.25f, -1.0f, 0.0f,  0.1f, 1.0f};
    IlluminationBatch batch{};
    float* const rows[6] = {batch.positionView[0], batch.positionView[1], batch.positionView[2],
                            batch.normalView[0],   batch.normalView[1],   batch.normalView[2]};
    for (auto _ : state) {
        detail::interpolateRun<6>(t, varyings, WeightMode::Perspective, 11, 12, n, rows);
        benchmark::DoNotOptimize(batch.positionView);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * n);  // pixels
}

BENCHMARK_CAPTURE(interpolate, run1, 1);
BENCHMARK_CAPTURE(interpolate, run2, 2);
BENCHMARK_CAPTURE(interpolate, run3, 3);
BENCHMARK_CAPTURE(interpolate, run5, 5);
BENCHMARK_CAPTURE(interpolate, run16, 16);
BENCHMARK_CAPTURE(illuminate, sse2, detail::illuminateBatchSse2);
BENCHMARK_CAPTURE(illuminate, avx2, detail::illuminateBatchAvx2);
BENCHMARK_CAPTURE(illuminate, avx512, detail::illuminateBatchAvx512);
BENCHMARK_CAPTURE(coverage, sse2_small, detail::rasterizeCoverageInTileSse2, 3.0f);
BENCHMARK_CAPTURE(coverage, avx2_small, detail::rasterizeCoverageInTileAvx2, 3.0f);
BENCHMARK_CAPTURE(coverage, sse2_tile, detail::rasterizeCoverageInTileSse2, 200.0f);
BENCHMARK_CAPTURE(coverage, avx2_tile, detail::rasterizeCoverageInTileAvx2, 200.0f);

}  // namespace
}  // namespace shadelab

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    // Skip the variants this CPU cannot run.
    if (!__builtin_cpu_supports("avx512f")) benchmark::SetBenchmarkFilter("-.*avx512.*");
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
}
