// The vectorised tile kernels against the reference rasterizer: the same pixels, the same depth
// bits and the same pass counts, on both of the coverage's paths (32-bit and double edge values);
// the same colour bits (flat, Gouraud) and the same streamed pixels and varyings (Phong) as the
// reference rasterizer's weights give.
#include "shadelab/raster/tile_coverage.h"

#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <new>
#include <random>
#include <vector>

#include "shadelab/core/cpu_features.h"

namespace shadelab {
namespace {

constexpr int kTile = 64;

struct ReferenceTileDepth {
    float* data;
    int x0, y0;
    float& at(int x, int y) { return data[(y - y0) * kTile + (x - x0)]; }
};

// n floats (a multiple of a page) between two pages that may not be touched, so that a kernel
// reading or writing outside a tile's buffers crashes the test instead of passing unseen: the
// kernels write back what they read wherever their lanes are masked off, so values alone would
// not show it.
class GuardedFloats {
public:
    GuardedFloats(std::size_t n, float value) : n_(n) {
        const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
        bytes_ = n * sizeof(float) + 2 * page;
        void* p = mmap(nullptr, bytes_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (p == MAP_FAILED) throw std::bad_alloc();
        base_ = static_cast<char*>(p);
        mprotect(base_, page, PROT_NONE);
        mprotect(base_ + page + n * sizeof(float), page, PROT_NONE);
        data_ = reinterpret_cast<float*>(base_ + page);
        std::fill_n(data_, n, value);
    }
    GuardedFloats(const GuardedFloats&) = delete;
    GuardedFloats& operator=(const GuardedFloats&) = delete;
    ~GuardedFloats() { munmap(base_, bytes_); }
    float* data() { return data_; }
    float* begin() { return data_; }
    std::size_t size() const { return n_; }

private:
    std::size_t n_, bytes_;
    char* base_;
    float* data_;
};

// The tile at (tx, ty), clipped to the viewport.
PixelRect tileRect(int tx, int ty, const PixelRect& viewport) {
    return {tx, ty, std::min(tx + kTile, viewport.x1), std::min(ty + kTile, viewport.y1)};
}

// A tile's colour target over depth and three planes in colour (3 kTile x kTile floats).
TileColourTarget colourTarget(GuardedFloats& depth, GuardedFloats& colour, int tx, int ty) {
    return {depth.data(),
            {colour.data(), colour.data() + kTile * kTile, colour.data() + 2 * kTile * kTile},
            tx,
            ty,
            kTile};
}

// Draws triangles with the reference rasterizer and with the colour kernel into one tile at
// (tx, ty) of a viewport, each triangle in a constant colour that numbers it, and compares the
// depth, the pass counts and which triangle each pixel shows after each triangle.
void expectSameAsReferenceWith(TileColourFn kernel,
                               const std::vector<std::array<RasterVertex, 3>>& triangles, int tx,
                               int ty, const PixelRect& viewport, int* fastPathCount,
                               int* setUpCount) {
    std::vector<float> depthRef(kTile * kTile, 1.0f), ownerRef(kTile * kTile, 0);
    GuardedFloats depthFast(kTile * kTile, 1.0f), colourFast(3 * kTile * kTile, 0);
    const PixelRect rect = tileRect(tx, ty, viewport);
    const TileColourTarget target = colourTarget(depthFast, colourFast, tx, ty);
    int number = 0;
    for (const auto& v : triangles) {
        TriangleSetup t;
        if (!setupTriangle(v.data(), viewport, t)) continue;
        ++number;
        if (setUpCount) ++*setUpCount;
        if (fastPathCount && edgeValuesFit32Bits(t)) ++*fastPathCount;
        ReferenceTileDepth ref{depthRef.data(), tx, ty};
        std::uint64_t expected = rasterizeTriangle<false>(
            t, rect, ref, WeightMode::Screen, [&](int x, int y, const float*) {
                ownerRef[(y - ty) * kTile + (x - tx)] = static_cast<float>(number);
            });
        TriangleColours colours;
        colours.constant = true;
        colours.constantColour[0] = static_cast<float>(number);
        std::uint64_t got = kernel(t, rect, target, colours);
        ASSERT_EQ(got, expected) << "triangle " << number;
        ASSERT_TRUE(std::equal(ownerRef.begin(), ownerRef.end(), colourFast.begin()))
            << "triangle " << number;
        ASSERT_EQ(std::memcmp(depthFast.data(), depthRef.data(), depthRef.size() * sizeof(float)),
                  0)
            << "triangle " << number;
    }
}

// The colour kernel's implementations: four lanes (SSE2) and, where the CPU has them, eight
// (AVX2) and sixteen (AVX-512).
std::vector<TileColourFn> colourKernels() {
    std::vector<TileColourFn> kernels{detail::rasterizeColourInTileSse2};
    if (__builtin_cpu_supports("avx2")) kernels.push_back(detail::rasterizeColourInTileAvx2);
    if (cpuHasAvx512Coverage()) kernels.push_back(detail::rasterizeColourInTileAvx512);
    return kernels;
}

const char* nameOf(TileColourFn kernel) {
    if (kernel == detail::rasterizeColourInTileSse2) return "sse2";
    return kernel == detail::rasterizeColourInTileAvx2 ? "avx2" : "avx512";
}
const char* nameOf(TileVaryingsFn<6, 3> kernel) {
    if (kernel == detail::rasterizeVaryingsInTileSse2<6, 3>) return "sse2";
    return kernel == detail::rasterizeVaryingsInTileAvx2<6, 3> ? "avx2" : "avx512";
}

// Both implementations (colourKernels).
void expectSameAsReference(const std::vector<std::array<RasterVertex, 3>>& triangles, int tx,
                           int ty, const PixelRect& viewport, int* fastPathCount = nullptr,
                           int* setUpCount = nullptr) {
    for (TileColourFn kernel : colourKernels()) {
        SCOPED_TRACE(nameOf(kernel));
        int fast = 0, setUp = 0;
        expectSameAsReferenceWith(kernel, triangles, tx, ty, viewport, &fast, &setUp);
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
    std::vector<float> depthRef(kTile * kTile, 1.0f), colourRef(3 * kTile * kTile, -1.0f);
    GuardedFloats depthFast(kTile * kTile, 1.0f), colourFast(3 * kTile * kTile, -1.0f);
    const PixelRect rect = tileRect(tx, ty, viewport);
    std::uniform_real_distribution<float> channel(0.0f, 1.5f);
    const TileColourTarget target = colourTarget(depthFast, colourFast, tx, ty);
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
    const PixelRect viewport{0, 0, 300, 200};
    for (TileColourFn kernel : colourKernels()) {
        SCOPED_TRACE(nameOf(kernel));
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

// Triangles up to eight pixels wide and two or more rows tall take 4x2 stamps (AVX2) or 4x4
// (AVX-512), which are moved to stay inside the tile's buffers at its right and bottom edges. This
// draws triangles of vertices within `spread` pixels of a point near the right or bottom edge (of
// the tile or of the viewport) or a corner of two tiles, in a whole tile and in one cut by the
// viewport, against the reference; it returns, per tile, how many of them (bounds within the tile)
// isCase(x0, x1, y0, y1, tile) counts as the case under test.
template <class IsCase>
std::vector<int> expectTrianglesAlongTileEdgesMatch(float spread, unsigned seed, IsCase&& isCase) {
    std::vector<int> casesPerTile;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> along(0.0f, 64.0f), across(-3.0f, 1.5f),
        offset(-spread, spread), depth(0.0f, 1.0f), invW(0.2f, 3.0f);
    const PixelRect viewport{0, 0, 300, 200};
    for (const auto& [tx, ty] : {std::pair{64, 64}, std::pair{256, 128}}) {
        const PixelRect rect = tileRect(tx, ty, viewport);
        std::vector<std::array<RasterVertex, 3>> triangles;
        for (int i = 0; i < 600; ++i) {
            float cx = tx + along(rng), cy = ty + along(rng);
            if (i % 3 != 1) cx = static_cast<float>(rect.x1) + across(rng);
            if (i % 3 != 0) cy = static_cast<float>(rect.y1) + across(rng);
            std::array<RasterVertex, 3> v;
            for (RasterVertex& p : v)
                p = {cx + offset(rng), cy + offset(rng), depth(rng), invW(rng)};
            triangles.push_back(v);
        }
        int cases = 0;
        for (const auto& v : triangles) {
            TriangleSetup t;
            if (!setupTriangle(v.data(), viewport, t)) continue;
            const int x0 = std::max(t.bounds.x0, rect.x0), x1 = std::min(t.bounds.x1, rect.x1);
            const int y0 = std::max(t.bounds.y0, rect.y0), y1 = std::min(t.bounds.y1, rect.y1);
            if (x1 > x0 && y1 > y0 &&
                isCase(x0, x1, y0, y1, PixelRect{tx, ty, tx + kTile, ty + kTile}))
                ++cases;
        }
        casesPerTile.push_back(cases);
        expectSameAsReference(triangles, tx, ty, viewport);
        for (WeightMode mode : {WeightMode::Perspective, WeightMode::Screen}) {
            for (TileColourFn kernel : colourKernels())
                expectSameColoursAsReference(kernel, triangles, tx, ty, viewport, mode, false, rng);
        }
    }
    return casesPerTile;
}

TEST(TileCoverage, TinyTrianglesAlongTheTileEdgesMatchTheReferenceRasterizer) {
    // Stamps (at most four pixels wide, two rows or more) that end at the tile's bottom row:
    // moved up by a row when their rows are odd.
    const std::vector<int> cases = expectTrianglesAlongTileEdgesMatch(
        2.2f, 17, [](int x0, int x1, int y0, int y1, const PixelRect& tile) {
            return x1 - x0 <= 4 && y1 - y0 >= 2 && y1 == tile.y1;
        });
    for (int n : cases) EXPECT_GT(n, 20);  // both tiles end at a full tile's bottom row
}

TEST(TileCoverage, TwoStampsWideTrianglesAlongTheTileEdgesMatchTheReferenceRasterizer) {
    // Five to eight pixels wide, two stamps side by side, the second moved left over the first
    // at the tile's right edge (its lanes over the first stamp masked off).
    const std::vector<int> cases = expectTrianglesAlongTileEdgesMatch(
        4.5f, 23, [](int x0, int x1, int y0, int y1, const PixelRect& tile) {
            return x1 - x0 >= 5 && x1 - x0 <= 8 && y1 - y0 >= 2 && x0 + 4 > tile.x1 - 4;
        });
    EXPECT_GT(cases[0], 20);  // the tile at (64, 64); the other ends at the viewport's edge
}

TEST(TileCoverage, TallStampsAlongTheTileBottomMatchTheReferenceRasterizer) {
    // 4x4 stamps (AVX-512) whose last would reach below the tile's bottom row: all of them moved
    // up by one to three rows, the rows above the bounds masked off.
    const std::vector<int> cases = expectTrianglesAlongTileEdgesMatch(
        4.5f, 29, [](int x0, int x1, int y0, int y1, const PixelRect& tile) {
            const int rows = y1 - y0;
            return x1 - x0 <= 8 && rows >= 2 && rows % 4 != 0 && y0 + (rows + 3) / 4 * 4 > tile.y1;
        });
    for (int n : cases) EXPECT_GT(n, 20);
}

// The positions 0 .. count - 1 of ids, sorted by their ids.
std::vector<std::uint32_t> orderOfIds(const std::vector<std::uint32_t>& ids, std::size_t count) {
    std::vector<std::uint32_t> order(count);
    for (std::uint32_t i = 0; i < count; ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](std::uint32_t a, std::uint32_t b) { return ids[a] < ids[b]; });
    return order;
}

// The Phong kernel against the reference rasterizer's weights: after each triangle, the stream
// holds exactly the pixels that passed, in order, each with the varyings the reference pipeline
// sums from the weights (the normal negated when asked), and the depth is the reference's.
TEST(TileCoverage, VaryingsKernelStreamsThePixelsThatPassWithTheReferencesVaryings) {
    std::vector<TileVaryingsFn<6, 3>> implementations{detail::rasterizeVaryingsInTileSse2<6, 3>};
    if (__builtin_cpu_supports("avx2"))
        implementations.push_back(detail::rasterizeVaryingsInTileAvx2<6, 3>);
    if (cpuHasAvx512Coverage())
        implementations.push_back(detail::rasterizeVaryingsInTileAvx512<6, 3>);
    const PixelRect viewport{0, 0, 300, 200};
    constexpr int K = 6;  // Phong's, the count the kernels are built for
    constexpr std::size_t kRoom = kTile * kTile + 16;
    for (TileVaryingsFn<K, 3> kernel : implementations) {
        SCOPED_TRACE(nameOf(kernel));
        std::mt19937 rng(13);
        std::uniform_real_distribution<float> value(-2.0f, 2.0f);
        for (int tile : {0, 4}) {
            const int tx = (tile % 3) * kTile * 2, ty = (tile / 3) * kTile * 2;
            const PixelRect rect = tileRect(tx, ty, viewport);
            for (float size : {1.5f, 6.0f, 40.0f, 5000.0f})
                for (WeightMode mode : {WeightMode::Perspective, WeightMode::Screen}) {
                    SCOPED_TRACE(::testing::Message()
                                 << "size " << size << " mode " << static_cast<int>(mode));
                    std::vector<float> depthRef(kTile * kTile, 1.0f);
                    GuardedFloats depthFast(kTile * kTile, 1.0f);
                    std::vector<std::uint32_t> pixels(kRoom);
                    std::vector<std::vector<float>> planes(K, std::vector<float>(kRoom));
                    PixelStream<K> stream{pixels.data(), {}, 0};
                    for (int k = 0; k < K; ++k) stream.varyings[k] = planes[k].data();
                    const TileStreamTarget<K> target{depthFast.data(), tx, ty, kTile, &stream};
                    int number = 0;
                    for (const auto& v : randomTriangles(rng, size, tx, ty)) {
                        TriangleSetup t;
                        if (!setupTriangle(v.data(), viewport, t)) continue;
                        ++number;
                        float vertexVaryings[3][K];
                        for (auto& vertex : vertexVaryings)
                            for (float& x : vertex) x = value(rng);
                        TriangleVaryings varyings;
                        for (int i = 0; i < 3; ++i) varyings.vertex[i] = vertexVaryings[i];
                        varyings.mode = mode;
                        varyings.negate = number % 3 == 0;
                        // The reference's pixels, row by row.
                        std::vector<std::uint32_t> expectedPixels;
                        std::vector<std::array<float, K>> expectedVaryings;
                        ReferenceTileDepth ref{depthRef.data(), tx, ty};
                        const std::uint64_t expected = rasterizeTriangle(
                            t, rect, ref, mode, [&](int x, int y, const float* w) {
                                expectedPixels.push_back(
                                    static_cast<std::uint32_t>((y - ty) * kTile + (x - tx)));
                                std::array<float, K> out;
                                for (int k = 0; k < K; ++k) {
                                    out[k] = w[0] * vertexVaryings[0][k] +
                                             w[1] * vertexVaryings[1][k] +
                                             w[2] * vertexVaryings[2][k];
                                    if (k >= 3 && varyings.negate) out[k] = -out[k];
                                }
                                expectedVaryings.push_back(out);
                            });
                        stream.count = 0;
                        ASSERT_EQ(kernel(t, rect, target, varyings), expected)
                            << "triangle " << number;
                        ASSERT_EQ(stream.count, expected) << "triangle " << number;
                        // A triangle's pixels may come in an order of the kernel's own (two
                        // stamps side by side give each pair of rows stamp by stamp): each
                        // once, matched to the reference's by index.
                        const std::vector<std::uint32_t> order = orderOfIds(pixels, stream.count),
                                                         expectedOrder = orderOfIds(
                                                             expectedPixels, expectedPixels.size());
                        for (std::uint32_t n = 0; n < stream.count; ++n) {
                            const std::uint32_t i = order[n], j = expectedOrder[n];
                            ASSERT_EQ(pixels[i], expectedPixels[j]) << "triangle " << number;
                            for (int k = 0; k < K; ++k)
                                ASSERT_EQ(std::memcmp(&planes[k][i], &expectedVaryings[j][k],
                                                      sizeof(float)),
                                          0)
                                    << "triangle " << number << " pixel " << pixels[i]
                                    << " varying " << k;
                        }
                        ASSERT_EQ(std::memcmp(depthFast.data(), depthRef.data(),
                                              depthRef.size() * sizeof(float)),
                                  0)
                            << "triangle " << number;
                    }
                }
        }
    }
}

}  // namespace
}  // namespace shadelab
