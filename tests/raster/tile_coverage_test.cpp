// The vectorised tile coverage against the reference rasterizer: the same pixels, the same depth
// bits and the same pass counts, on both of its paths (32-bit and double edge values); and the
// colour kernel: the same colour bits as the reference rasterizer's weights give.
#include "shadelab/raster/tile_coverage.h"

#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <random>
#include <vector>

namespace shadelab {
namespace {

constexpr int kTile = 64;

struct ReferenceTileDepth {
    float* data;
    int x0, y0;
    float& at(int x, int y) { return data[(y - y0) * kTile + (x - x0)]; }
};

// Draws triangles with the reference rasterizer and with coverage into one tile at (tx, ty) of a
// viewport and compares the buffers after each triangle.
void expectSameAsReferenceWith(TileCoverageFn coverage,
                               const std::vector<std::array<RasterVertex, 3>>& triangles, int tx,
                               int ty, const PixelRect& viewport, int* fastPathCount,
                               int* setUpCount) {
    std::vector<float> depthRef(kTile * kTile, 1.0f), depthFast(kTile * kTile, 1.0f);
    std::vector<std::uint32_t> ownerRef(kTile * kTile, 0), ownerFast(kTile * kTile, 0);
    const PixelRect rect{tx, ty, std::min(tx + kTile, viewport.x1),
                         std::min(ty + kTile, viewport.y1)};
    std::uint32_t number = 0;
    for (const auto& v : triangles) {
        TriangleSetup t;
        if (!setupTriangle(v.data(), viewport, t)) continue;
        ++number;
        if (setUpCount) ++*setUpCount;
        if (fastPathCount && edgeValuesFit32Bits(t)) ++*fastPathCount;
        ReferenceTileDepth ref{depthRef.data(), tx, ty};
        std::uint64_t expected = rasterizeTriangle<false>(
            t, rect, ref, WeightMode::Screen,
            [&](int x, int y, const float*) { ownerRef[(y - ty) * kTile + (x - tx)] = number; });
        std::uint64_t got =
            coverage(t, rect, {depthFast.data(), ownerFast.data(), tx, ty, kTile}, number);
        ASSERT_EQ(got, expected) << "triangle " << number;
        ASSERT_EQ(ownerFast, ownerRef) << "triangle " << number;
        ASSERT_EQ(std::memcmp(depthFast.data(), depthRef.data(), depthRef.size() * sizeof(float)),
                  0)
            << "triangle " << number;
    }
}

// Both implementations: four lanes (SSE2) and, where the CPU has AVX2, eight.
void expectSameAsReference(const std::vector<std::array<RasterVertex, 3>>& triangles, int tx,
                           int ty, const PixelRect& viewport, int* fastPathCount = nullptr,
                           int* setUpCount = nullptr) {
    std::vector<TileCoverageFn> implementations{detail::rasterizeCoverageInTileSse2};
    if (__builtin_cpu_supports("avx2"))
        implementations.push_back(detail::rasterizeCoverageInTileAvx2);
    for (TileCoverageFn coverage : implementations) {
        SCOPED_TRACE(coverage == detail::rasterizeCoverageInTileSse2 ? "sse2" : "avx2");
        int fast = 0, setUp = 0;
        expectSameAsReferenceWith(coverage, triangles, tx, ty, viewport, &fast, &setUp);
        if (fastPathCount) *fastPathCount = fast;
        if (setUpCount) *setUpCount = setUp;
    }
}

// Random triangles of sizes from a pixel to the guard band around the tile at (tx, ty).
std::vector<std::array<RasterVertex, 3>> randomTriangles(std::mt19937& rng, float size, int tx,
                                                         int ty) {
    std::uniform_real_distribution<float> centre(-20.0f, 320.0f), offset(-size, size),
        depth(0.0f, 1.0f), invW(0.2f, 3.0f);
    std::vector<std::array<RasterVertex, 3>> triangles;
    for (int i = 0; i < 300; ++i) {
        float cx = tx + 32 + offset(rng) * 0.5f, cy = ty + 32 + offset(rng) * 0.5f;
        if (i % 5 == 0) cx = centre(rng);
        std::array<RasterVertex, 3> v;
        for (RasterVertex& p : v) p = {cx + offset(rng), cy + offset(rng), depth(rng), invW(rng)};
        triangles.push_back(v);
    }
    return triangles;
}

TEST(TileCoverage, RandomSmallAndLargeTrianglesMatchTheReferenceRasterizer) {
    std::mt19937 rng(7);
    const PixelRect viewport{0, 0, 300, 200};
    for (int tile = 0; tile < 6; ++tile) {
        const int tx = (tile % 3) * kTile * 2, ty = (tile / 3) * kTile * 2;  // incl. edge tiles
        for (float size : {1.5f, 6.0f, 40.0f, 150.0f, 5000.0f}) {
            const std::vector<std::array<RasterVertex, 3>> triangles =
                randomTriangles(rng, size, tx, ty);
            int fast = 0, setUp = 0;
            expectSameAsReference(triangles, tx, ty, viewport, &fast, &setUp);
            if (size <= 6.0f) {
                EXPECT_EQ(fast, setUp) << "small triangles take the 32-bit path";
            }
            if (size >= 5000.0f) {
                EXPECT_LT(fast, 10) << "huge ones the double path";
            }
        }
    }
}

TEST(TileCoverage, EdgesThroughPixelCentresFollowTheTopLeftRule) {
    // A grid of triangles whose edges pass exactly through pixel centres, at depths that tie.
    std::vector<std::array<RasterVertex, 3>> triangles;
    for (int y = 0; y < 64; y += 4)
        for (int x = 0; x < 64; x += 4) {
            RasterVertex a{x + 0.5f, y + 0.5f, 0.5f, 1}, b{x + 4.5f, y + 0.5f, 0.5f, 1},
                c{x + 4.5f, y + 4.5f, 0.5f, 1}, d{x + 0.5f, y + 4.5f, 0.5f, 1};
            triangles.push_back({a, b, c});
            triangles.push_back({a, c, d});
        }
    expectSameAsReference(triangles, 0, 0, {0, 0, 64, 64});
    // A guard-band-sized triangle covering the whole tile.
    expectSameAsReference({{RasterVertex{-8000, -8000, 0.3f, 1}, RasterVertex{8000, -7000, 0.6f, 1},
                            RasterVertex{100, 9000, 0.9f, 1}}},
                          64, 0, {0, 0, 1920, 1080});
}

// The colour kernel against the reference rasterizer's weights, in one tile: colour planes,
// depth and pass counts after each triangle, for Gouraud colours in both weight modes and for
// constant (flat) colours.
void expectSameColoursAsReference(TileColourFn kernel,
                                  const std::vector<std::array<RasterVertex, 3>>& triangles, int tx,
                                  int ty, const PixelRect& viewport, WeightMode mode, bool constant,
                                  std::mt19937& rng) {
    std::vector<float> depthRef(kTile * kTile, 1.0f), depthFast(kTile * kTile, 1.0f);
    std::vector<float> colourRef(3 * kTile * kTile, -1.0f), colourFast(3 * kTile * kTile, -1.0f);
    const PixelRect rect{tx, ty, std::min(tx + kTile, viewport.x1),
                         std::min(ty + kTile, viewport.y1)};
    std::uniform_real_distribution<float> channel(0.0f, 1.5f);
    const TileColourTarget target{depthFast.data(),
                                  {colourFast.data(), colourFast.data() + kTile * kTile,
                                   colourFast.data() + 2 * kTile * kTile},
                                  tx,
                                  ty,
                                  kTile};
    int number = 0;
    for (const auto& v : triangles) {
        TriangleSetup t;
        if (!setupTriangle(v.data(), viewport, t)) continue;
        ++number;
        float vertexColour[3][3];
        for (auto& c : vertexColour)
            for (float& x : c) x = channel(rng);
        TriangleColours colours;
        colours.constant = constant;
        colours.mode = mode;
        for (int k = 0; k < 3; ++k) {
            colours.constantColour[k] = vertexColour[0][k];
            colours.vertex[k] = vertexColour[k];
        }
        ReferenceTileDepth ref{depthRef.data(), tx, ty};
        std::uint64_t expected =
            rasterizeTriangle(t, rect, ref, mode, [&](int x, int y, const float* w) {
                for (int k = 0; k < 3; ++k) {
                    float c = constant ? vertexColour[0][k]
                                       : w[0] * vertexColour[0][k] + w[1] * vertexColour[1][k] +
                                             w[2] * vertexColour[2][k];
                    colourRef[k * kTile * kTile + (y - ty) * kTile + (x - tx)] = c;
                }
            });
        std::uint64_t got = kernel(t, rect, target, colours);
        ASSERT_EQ(got, expected) << "triangle " << number;
        ASSERT_EQ(std::memcmp(depthFast.data(), depthRef.data(), depthRef.size() * sizeof(float)),
                  0)
            << "triangle " << number;
        ASSERT_EQ(
            std::memcmp(colourFast.data(), colourRef.data(), colourRef.size() * sizeof(float)), 0)
            << "triangle " << number;
    }
}

TEST(TileCoverage, ColourKernelGivesTheReferenceRasterizersColours) {
    std::vector<TileColourFn> implementations{detail::rasterizeColourInTileSse2};
    if (__builtin_cpu_supports("avx2"))
        implementations.push_back(detail::rasterizeColourInTileAvx2);
    const PixelRect viewport{0, 0, 300, 200};
    for (TileColourFn kernel : implementations) {
        SCOPED_TRACE(kernel == detail::rasterizeColourInTileSse2 ? "sse2" : "avx2");
        std::mt19937 rng(11);
        for (int tile : {0, 4}) {  // an inner tile and an edge tile
            const int tx = (tile % 3) * kTile * 2, ty = (tile / 3) * kTile * 2;
            for (float size : {1.5f, 6.0f, 40.0f, 5000.0f})
                for (WeightMode mode : {WeightMode::Perspective, WeightMode::Screen})
                    for (bool constant : {false, true}) {
                        SCOPED_TRACE(::testing::Message()
                                     << "size " << size << " mode " << static_cast<int>(mode)
                                     << " constant " << constant);
                        expectSameColoursAsReference(kernel, randomTriangles(rng, size, tx, ty), tx,
                                                     ty, viewport, mode, constant, rng);
                    }
        }
    }
}

}  // namespace
}  // namespace shadelab
