// Micro-benchmarks of the back end's inner kernels, each instruction set side by side in one run
// (Google Benchmark): the illumination kernel (sixteen points, four point lights with distance
// attenuation, Phong specular with the default shininess, as the quad-phong scene) and the tile
// kernels of Gouraud and Phong (one small and one tile-filling triangle). They say which variant is
// faster on this machine and what a kernel costs per pixel; bench/run.sh and shadelab_compare
// decide the targets.
#include <benchmark/benchmark.h>

#include <vector>

#include "shadelab/raster/tile_coverage.h"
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
    const PreparedLighting lighting = prepareLighting(fourPointLights(), Material{});
    IlluminationBatch batch = planeBatch();
    for (auto _ : state) {
        fn(lighting, batch);
        benchmark::DoNotOptimize(batch.colour);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * kBatchLanes);  // pixels
}

// A triangle of the given size in pixels at the corner of a 64x64 tile at the origin.
TriangleSetup cornerTriangle(float size) {
    RasterVertex v[3] = {{10.3f, 10.6f, 0.4f, 0.5f},
                         {10.3f + size, 11.1f, 0.5f, 0.6f},
                         {10.9f, 10.6f + size, 0.6f, 0.7f}};
    TriangleSetup t;
    setupTriangle(v, PixelRect{0, 0, 64, 64}, t);
    return t;
}

// Gouraud's kernel: coverage, depth and the interpolated colour of each pixel that passes.
void colour(benchmark::State& state, TileColourFn fn, float size) {
    const TriangleSetup t = cornerTriangle(size);
    std::vector<float> depth(64 * 64), planes(3 * 64 * 64);
    const float vertexColour[3][3] = {{0.1f, 0.2f, 0.3f}, {0.4f, 0.5f, 0.6f}, {0.7f, 0.8f, 0.9f}};
    TriangleColours colours;
    for (int i = 0; i < 3; ++i) colours.vertex[i] = vertexColour[i];
    const TileColourTarget target{
        depth.data(), {planes.data(), planes.data() + 4096, planes.data() + 8192}, 0, 0, 64};
    std::uint64_t pixels = 0;
    // Only the rows the triangle can reach are reset between iterations.
    const auto resetEnd = depth.begin() + 64 * std::min(64, t.bounds.y1);
    for (auto _ : state) {
        std::fill(depth.begin(), resetEnd, 1.0f);
        pixels += fn(t, PixelRect{0, 0, 64, 64}, target, colours);
        benchmark::DoNotOptimize(planes.data());
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(pixels));
}

// Phong's kernel: coverage, depth and each passing pixel streamed with its six varyings.
void varyings(benchmark::State& state, TileVaryingsFn fn, float size) {
    const TriangleSetup t = cornerTriangle(size);
    std::vector<float> depth(64 * 64), planes(6 * 4112);
    std::vector<std::uint32_t> pixelIds(4112);
    const float vertexVaryings[3][6] = {{0.1f, 0.2f, -1.0f, 0.0f, 0.0f, 1.0f},
                                        {0.15f, 0.2f, -1.1f, 0.1f, 0.0f, 1.0f},
                                        {0.1f, 0.25f, -1.0f, 0.0f, 0.1f, 1.0f}};
    TriangleVaryings v;
    for (int i = 0; i < 3; ++i) v.vertex[i] = vertexVaryings[i];
    PixelStream stream{pixelIds.data(), {}, 0};
    for (int k = 0; k < 6; ++k) stream.varyings[k] = planes.data() + k * 4112;
    const TileStreamTarget target{depth.data(), 0, 0, 64, &stream};
    std::uint64_t pixels = 0;
    const auto resetEnd = depth.begin() + 64 * std::min(64, t.bounds.y1);
    for (auto _ : state) {
        std::fill(depth.begin(), resetEnd, 1.0f);
        stream.count = 0;
        pixels += fn(t, PixelRect{0, 0, 64, 64}, target, v);
        benchmark::DoNotOptimize(planes.data());
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(pixels));
}

BENCHMARK_CAPTURE(illuminate, sse2, detail::illuminateBatchSse2);
BENCHMARK_CAPTURE(illuminate, avx2, detail::illuminateBatchAvx2);
BENCHMARK_CAPTURE(illuminate, avx512, detail::illuminateBatchAvx512);
BENCHMARK_CAPTURE(colour, sse2_small, detail::rasterizeColourInTileSse2, 3.0f);
BENCHMARK_CAPTURE(colour, avx2_small, detail::rasterizeColourInTileAvx2, 3.0f);
BENCHMARK_CAPTURE(colour, sse2_tile, detail::rasterizeColourInTileSse2, 200.0f);
BENCHMARK_CAPTURE(colour, avx2_tile, detail::rasterizeColourInTileAvx2, 200.0f);
BENCHMARK_CAPTURE(varyings, sse2_small, detail::rasterizeVaryingsInTileSse2, 3.0f);
BENCHMARK_CAPTURE(varyings, avx2_small, detail::rasterizeVaryingsInTileAvx2, 3.0f);
BENCHMARK_CAPTURE(varyings, sse2_tile, detail::rasterizeVaryingsInTileSse2, 200.0f);
BENCHMARK_CAPTURE(varyings, avx2_tile, detail::rasterizeVaryingsInTileAvx2, 200.0f);

}  // namespace
}  // namespace shadelab

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    // Skip the variants this CPU cannot run.
    if (!__builtin_cpu_supports("avx512f")) benchmark::SetBenchmarkFilter("-.*avx512.*");
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
}
