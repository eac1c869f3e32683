// Micro-benchmarks of the inner kernels, each instruction set side by side in one run (Google
// Benchmark): the illumination kernels (a batch of sixteen points, and a stream of a tile's 4096
// pixels lit where they lie; four point lights with distance attenuation, Phong specular with the
// default shininess, as the quad-phong scene), the tile kernels of Gouraud and Phong (one small
// and one tile-filling triangle), the tile encoder and the vertex stage's lanes. They say which
// variant is faster on this machine and what a kernel costs per pixel; bench/run.sh and
// shadelab_compare decide the targets.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "shadelab/core/cpu_features.h"
#include "shadelab/raster/tile_coverage.h"
#include "shadelab/raster/tile_encode.h"
#include "shadelab/render/geometry_stage.h"
#include "shadelab/render/vertex_lanes.h"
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

// A tile's 4096 pixels of a plane facing the eye, in row order (a large triangle's stream), lit
// where they lie and scattered to the tile's colour planes.
void illuminateStream(benchmark::State& state, IlluminateStreamFn fn, bool scattered) {
    const PreparedLighting lighting = prepareLighting(fourPointLights(), Material{});
    constexpr std::uint32_t kPixels = 64 * 64;
    std::vector<float> in(6 * kPixels, 0.0f), out(3 * kPixels);
    std::vector<std::uint32_t> target(kPixels);
    for (std::uint32_t i = 0; i < kPixels; ++i) {
        in[i] = -0.5f + static_cast<float>(i % 64) / 64.0f;
        in[kPixels + i] = -0.5f + static_cast<float>(i / 64) / 64.0f;
        in[2 * kPixels + i] = -1.0f;
        in[5 * kPixels + i] = 1.0f;
        // Scattered: a dense mesh's stream, a few pixels of each small triangle in turn.
        target[i] = scattered ? (i * 67) % kPixels : i;
    }
    const IlluminationStream stream{
        {in.data(), in.data() + kPixels, in.data() + 2 * kPixels},
        {in.data() + 3 * kPixels, in.data() + 4 * kPixels, in.data() + 5 * kPixels},
        target.data(),
        kPixels,
        {out.data(), out.data() + kPixels, out.data() + 2 * kPixels}};
    for (auto _ : state) {
        fn(lighting, stream);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * kPixels);  // pixels
}

// A finished 64x64 tile, three quarters drawn, to 8-bit RGB.
void encodeTile(benchmark::State& state, TileEncodeFn fn) {
    std::vector<float> depth(64 * 64), colour(3 * 64 * 64);
    for (std::size_t i = 0; i < depth.size(); ++i) {
        depth[i] = i % 4 == 3 ? 1.0f : 0.5f;
        for (int c = 0; c < 3; ++c)
            colour[c * 4096 + i] = static_cast<float>((i * (c + 3)) % 97) / 90.0f;
    }
    std::vector<std::uint8_t> bytes(64 * 64 * 3 + 16);
    const TilePlanes planes{
        depth.data(), {colour.data(), colour.data() + 4096, colour.data() + 8192}, 64};
    for (auto _ : state) {
        fn(planes, 64, 64, 0x102030, bytes.data(), 64 * 3);
        benchmark::DoNotOptimize(bytes.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * 64 * 64);  // pixels
}

// The vertex stage of 4096 vertices of a sphere in front of the eye, with Phong's varyings.
void vertexStage(benchmark::State& state, VertexLanesFn fn) {
    constexpr std::size_t kVertices = 4096;
    std::vector<Vec3> positions(kVertices), normals(kVertices);
    for (std::size_t i = 0; i < kVertices; ++i) {
        const float a = static_cast<float>(i) * 0.37f, b = static_cast<float>(i) * 0.011f;
        normals[i] = {std::cos(a) * std::sin(b), std::cos(b), std::sin(a) * std::sin(b)};
        positions[i] = normals[i];
    }
    std::vector<std::uint8_t> outcodes(kVertices);
    std::vector<FixedVertex> screen(kVertices);
    std::vector<float> varyings(6 * kVertices);
    const Mat4 view = lookAt({0, 0, 3}, {0, 0, 0}, {0, 1, 0});
    const VertexLanesJob job{positions.data(),
                             normals.data(),
                             view,
                             perspective(45.0f, 16.0f / 9.0f, 1.5f, 4.5f),
                             normalMatrix(view),
                             detail::guardBandPlanes(1920, 1080),
                             1920,
                             1080,
                             outcodes.data(),
                             screen.data(),
                             nullptr,
                             varyings.data()};
    for (auto _ : state) {
        benchmark::DoNotOptimize(fn(job, 0, kVertices));
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * kVertices);  // vertices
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

// A 64x64 tile of a dense mesh: a grid of cells `size` pixels wide, each split into two
// triangles, the vertices jittered (by a generator seeded with seed); the triangles in row
// order, as a bin holds them.
std::vector<TriangleSetup> denseTile(float size, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> jitter(-0.3f * size, 0.3f * size);
    const int cells = static_cast<int>(64.0f / size);
    std::vector<RasterVertex> grid((cells + 1) * (cells + 1));
    for (int j = 0; j <= cells; ++j)
        for (int i = 0; i <= cells; ++i) {
            const float x = static_cast<float>(i) * size, y = static_cast<float>(j) * size;
            const bool edge = i == 0 || j == 0 || i == cells || j == cells;
            grid[j * (cells + 1) + i] = {edge ? x : x + jitter(rng), edge ? y : y + jitter(rng),
                                         0.5f + 0.001f * static_cast<float>(i + j), 0.5f};
        }
    std::vector<TriangleSetup> out;
    for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i) {
            const RasterVertex& a = grid[j * (cells + 1) + i];
            const RasterVertex& b = grid[j * (cells + 1) + i + 1];
            const RasterVertex& c = grid[(j + 1) * (cells + 1) + i];
            const RasterVertex& d = grid[(j + 1) * (cells + 1) + i + 1];
            RasterVertex first[3] = {a, c, b}, second[3] = {b, c, d};
            TriangleSetup t;
            if (setupTriangle(first, PixelRect{0, 0, 64, 64}, t)) out.push_back(t);
            if (setupTriangle(second, PixelRect{0, 0, 64, 64}, t)) out.push_back(t);
        }
    return out;
}

// A tile's depth and colour planes and a triangle's vertex colours, for Gouraud's kernel.
struct ColourTile {
    std::vector<float> depth = std::vector<float>(64 * 64), planes = std::vector<float>(3 * 4096);
    const float vertexColour[3][3] = {{0.1f, 0.2f, 0.3f}, {0.4f, 0.5f, 0.6f}, {0.7f, 0.8f, 0.9f}};
    TriangleColours colours;
    TileColourTarget target{
        depth.data(), {planes.data(), planes.data() + 4096, planes.data() + 8192}, 0, 0, 64};
    ColourTile() {
        for (int i = 0; i < 3; ++i) colours.vertex[i] = vertexColour[i];
    }
    void restart() {}
    std::uint64_t draw(TileColourFn fn, const TriangleSetup& t) const {
        return fn(t, PixelRect{0, 0, 64, 64}, target, colours);
    }
};

// A tile's depth and stream and a triangle's vertex varyings, for Phong's kernel.
struct VaryingsTile {
    std::vector<float> depth = std::vector<float>(64 * 64), planes = std::vector<float>(6 * 4112);
    std::vector<std::uint32_t> pixelIds = std::vector<std::uint32_t>(4112);
    const float vertexVaryings[3][6] = {{0.1f, 0.2f, -1.0f, 0.0f, 0.0f, 1.0f},
                                        {0.15f, 0.2f, -1.1f, 0.1f, 0.0f, 1.0f},
                                        {0.1f, 0.25f, -1.0f, 0.0f, 0.1f, 1.0f}};
    TriangleVaryings varyings;
    PixelStream<6> stream{pixelIds.data(), {}, 0};
    TileStreamTarget<6> target{depth.data(), 0, 0, 64, &stream};
    VaryingsTile() {
        for (int i = 0; i < 3; ++i) varyings.vertex[i] = vertexVaryings[i];
        for (int k = 0; k < 6; ++k) stream.varyings[k] = planes.data() + k * 4112;
    }
    void restart() { stream.count = 0; }  // the stream's room is for one tile
    std::uint64_t draw(TileVaryingsFn<6, 3> fn, const TriangleSetup& t) const {
        return fn(t, PixelRect{0, 0, 64, 64}, target, varyings);
    }
};

// A tile kernel on one triangle of the given size (Tile: ColourTile or VaryingsTile), pixels
// per second; only the depth rows the triangle can reach are reset between iterations.
template <class Tile, class Fn>
void oneTriangle(benchmark::State& state, Fn fn, float size) {
    const TriangleSetup t = cornerTriangle(size);
    Tile tile;
    std::uint64_t pixels = 0;
    const auto resetEnd = tile.depth.begin() + 64 * std::min(64, t.bounds.y1);
    for (auto _ : state) {
        std::fill(tile.depth.begin(), resetEnd, 1.0f);
        tile.restart();
        pixels += tile.draw(fn, t);
        benchmark::DoNotOptimize(tile.planes.data());
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(pixels));
}

// A tile kernel over the triangles of `tiles` dense tiles (denseTile) in turn, triangles per
// second; the depth reset once per tile. One tile drawn again and again lets the branch
// predictor learn its triangles' sequence, which no frame's tiles repeat: with 64 different
// ones it cannot, as in a frame, so mispredicted branches in the kernel show here.
template <class Tile, class Fn>
void denseTriangles(benchmark::State& state, Fn fn, float size, unsigned tiles) {
    std::vector<std::vector<TriangleSetup>> triangles;
    std::size_t perPass = 0;
    for (unsigned seed = 0; seed < tiles; ++seed) {
        triangles.push_back(denseTile(size, 5 + seed));
        perPass += triangles.back().size();
    }
    Tile tile;
    for (auto _ : state) {
        for (const std::vector<TriangleSetup>& inTile : triangles) {
            std::fill(tile.depth.begin(), tile.depth.end(), 1.0f);
            tile.restart();
            for (const TriangleSetup& t : inTile) tile.draw(fn, t);
        }
        benchmark::DoNotOptimize(tile.planes.data());
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(perPass));
}

// Gouraud's kernel: coverage, depth and the interpolated colour of each pixel that passes.
void colour(benchmark::State& state, TileColourFn fn, float size) {
    oneTriangle<ColourTile>(state, fn, size);
}
void colourDense(benchmark::State& state, TileColourFn fn, float size, unsigned tiles) {
    denseTriangles<ColourTile>(state, fn, size, tiles);
}

// Phong's kernel: coverage, depth and each passing pixel streamed with its six varyings.
void varyings(benchmark::State& state, TileVaryingsFn<6, 3> fn, float size) {
    oneTriangle<VaryingsTile>(state, fn, size);
}
void varyingsDense(benchmark::State& state, TileVaryingsFn<6, 3> fn, float size, unsigned tiles) {
    denseTriangles<VaryingsTile>(state, fn, size, tiles);
}

BENCHMARK_CAPTURE(illuminate, sse2, detail::illuminateBatchSse2);
BENCHMARK_CAPTURE(illuminate, avx2, detail::illuminateBatchAvx2);
BENCHMARK_CAPTURE(illuminate, avx512, detail::illuminateBatchAvx512);
BENCHMARK_CAPTURE(illuminateStream, sse2, detail::illuminateStreamSse2, false);
BENCHMARK_CAPTURE(illuminateStream, avx2, detail::illuminateStreamAvx2, false);
BENCHMARK_CAPTURE(illuminateStream, avx512, detail::illuminateStreamAvx512, false);
BENCHMARK_CAPTURE(illuminateStream, sse2_scattered, detail::illuminateStreamSse2, true);
BENCHMARK_CAPTURE(illuminateStream, avx2_scattered, detail::illuminateStreamAvx2, true);
BENCHMARK_CAPTURE(illuminateStream, avx512_scattered, detail::illuminateStreamAvx512, true);
BENCHMARK_CAPTURE(encodeTile, sse2, detail::encodeTileLinear8Sse2);
BENCHMARK_CAPTURE(encodeTile, avx2, detail::encodeTileLinear8Avx2);
BENCHMARK_CAPTURE(vertexStage, sse2, detail::vertexLanesSse2);
BENCHMARK_CAPTURE(vertexStage, avx2, detail::vertexLanesAvx2);
BENCHMARK_CAPTURE(vertexStage, avx512, detail::vertexLanesAvx512);
BENCHMARK_CAPTURE(colour, sse2_small, detail::rasterizeColourInTileSse2, 3.0f);
BENCHMARK_CAPTURE(colour, avx2_small, detail::rasterizeColourInTileAvx2, 3.0f);
BENCHMARK_CAPTURE(colour, avx512_small, detail::rasterizeColourInTileAvx512, 3.0f);
BENCHMARK_CAPTURE(colour, sse2_tile, detail::rasterizeColourInTileSse2, 200.0f);
BENCHMARK_CAPTURE(colour, avx2_tile, detail::rasterizeColourInTileAvx2, 200.0f);
BENCHMARK_CAPTURE(colour, avx512_tile, detail::rasterizeColourInTileAvx512, 200.0f);
BENCHMARK_CAPTURE(colourDense, sse2_4px, detail::rasterizeColourInTileSse2, 4.0f, 1);
BENCHMARK_CAPTURE(colourDense, sse2_4px_64tiles, detail::rasterizeColourInTileSse2, 4.0f, 64);
BENCHMARK_CAPTURE(colourDense, avx2_4px, detail::rasterizeColourInTileAvx2, 4.0f, 1);
BENCHMARK_CAPTURE(colourDense, avx2_4px_64tiles, detail::rasterizeColourInTileAvx2, 4.0f, 64);
BENCHMARK_CAPTURE(colourDense, avx512_4px, detail::rasterizeColourInTileAvx512, 4.0f, 1);
BENCHMARK_CAPTURE(colourDense, avx512_4px_64tiles, detail::rasterizeColourInTileAvx512, 4.0f, 64);
BENCHMARK_CAPTURE(colourDense, sse2_2px, detail::rasterizeColourInTileSse2, 2.0f, 1);
BENCHMARK_CAPTURE(colourDense, avx2_2px, detail::rasterizeColourInTileAvx2, 2.0f, 1);
BENCHMARK_CAPTURE(colourDense, avx512_2px, detail::rasterizeColourInTileAvx512, 2.0f, 1);
BENCHMARK_CAPTURE(varyingsDense, sse2_4px, detail::rasterizeVaryingsInTileSse2<6, 3>, 4.0f, 1);
BENCHMARK_CAPTURE(varyingsDense, sse2_4px_64tiles, detail::rasterizeVaryingsInTileSse2<6, 3>, 4.0f,
                  64);
BENCHMARK_CAPTURE(varyingsDense, avx2_4px, detail::rasterizeVaryingsInTileAvx2<6, 3>, 4.0f, 1);
BENCHMARK_CAPTURE(varyingsDense, avx2_4px_64tiles, detail::rasterizeVaryingsInTileAvx2<6, 3>, 4.0f,
                  64);
BENCHMARK_CAPTURE(varyingsDense, avx512_4px, detail::rasterizeVaryingsInTileAvx512<6, 3>, 4.0f, 1);
BENCHMARK_CAPTURE(varyingsDense, avx512_4px_64tiles, detail::rasterizeVaryingsInTileAvx512<6, 3>,
                  4.0f, 64);
BENCHMARK_CAPTURE(varyingsDense, sse2_2px, detail::rasterizeVaryingsInTileSse2<6, 3>, 2.0f, 1);
BENCHMARK_CAPTURE(varyingsDense, avx2_2px, detail::rasterizeVaryingsInTileAvx2<6, 3>, 2.0f, 1);
BENCHMARK_CAPTURE(varyingsDense, avx512_2px, detail::rasterizeVaryingsInTileAvx512<6, 3>, 2.0f, 1);
BENCHMARK_CAPTURE(varyings, sse2_small, detail::rasterizeVaryingsInTileSse2<6, 3>, 3.0f);
BENCHMARK_CAPTURE(varyings, avx2_small, detail::rasterizeVaryingsInTileAvx2<6, 3>, 3.0f);
BENCHMARK_CAPTURE(varyings, avx512_small, detail::rasterizeVaryingsInTileAvx512<6, 3>, 3.0f);
BENCHMARK_CAPTURE(varyings, sse2_tile, detail::rasterizeVaryingsInTileSse2<6, 3>, 200.0f);
BENCHMARK_CAPTURE(varyings, avx2_tile, detail::rasterizeVaryingsInTileAvx2<6, 3>, 200.0f);
BENCHMARK_CAPTURE(varyings, avx512_tile, detail::rasterizeVaryingsInTileAvx512<6, 3>, 200.0f);

}  // namespace
}  // namespace shadelab

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    // Skip the variants this CPU cannot run (the coverage kernels need AVX-512 BW, DQ and VL too).
    if (!shadelab::cpuHasAvx512Coverage()) benchmark::SetBenchmarkFilter("-.*avx512.*");
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
}
