// The reference rasterizer's coverage rules and the clipper.
#include "shadelab/raster/rasterizer.h"

#include <gtest/gtest.h>

#include <random>

#include "shadelab/raster/clipper.h"

namespace shadelab {
namespace {

// Counts how often each pixel is drawn.
struct CoverageCounter {
    int width, height;
    std::vector<int> hits;
    CoverageCounter(int w, int h) : width(w), height(h), hits(std::size_t(w) * h, 0) {}

    void draw(RasterVertex a, RasterVertex b, RasterVertex c) {
        RasterVertex v[3] = {a, b, c};
        TriangleSetup t;
        PixelRect viewport{0, 0, width, height};
        if (!setupTriangle(v, viewport, t)) return;
        // A fresh depth buffer per triangle: coverage alone is under test.
        DepthBuffer depth(width, height);
        rasterizeTriangle(t, viewport, depth, WeightMode::Screen,
                          [&](int x, int y, const float*) { ++hits[std::size_t(y) * width + x]; });
    }
    int at(int x, int y) const { return hits[std::size_t(y) * width + x]; }
};

RasterVertex rv(float x, float y) { return {x, y, 0.5f, 1.0f}; }

TEST(Rasterizer, PixelCentresAreAtHalfIntegers) {
    CoverageCounter c(4, 4);
    // Covers x in [0.6, 3.4): centres 1.5 and 2.5 only.
    c.draw(rv(0.6f, 0), rv(3.4f, 0), rv(3.4f, 4));
    c.draw(rv(0.6f, 0), rv(3.4f, 4), rv(0.6f, 4));
    for (int y = 0; y < 4; ++y) {
        EXPECT_EQ(c.at(0, y), 0);
        EXPECT_EQ(c.at(1, y), 1);
        EXPECT_EQ(c.at(2, y), 1);
        EXPECT_EQ(c.at(3, y), 0);
    }
}

TEST(Rasterizer, TopLeftRuleDrawsPixelsOnASharedEdgeOnce) {
    // Two triangles sharing a vertical and a diagonal edge through pixel centres.
    CoverageCounter c(8, 8);
    c.draw(rv(0.5f, 0.5f), rv(4.5f, 0.5f), rv(4.5f, 6.5f));
    c.draw(rv(0.5f, 0.5f), rv(4.5f, 6.5f), rv(0.5f, 6.5f));
    c.draw(rv(4.5f, 0.5f), rv(7.5f, 0.5f), rv(4.5f, 6.5f));
    for (int v : c.hits) EXPECT_LE(v, 1);
    // Centres on the left edge x = 0.5 and the top edge y = 0.5 are drawn; the right edge
    // x = 7.5 and bottom edge y = 6.5 are not.
    EXPECT_EQ(c.at(0, 3), 1);
    EXPECT_EQ(c.at(3, 0), 1);
    EXPECT_EQ(c.at(0, 6), 0);
    EXPECT_EQ(c.at(4, 3), 1);  // on the shared vertical edge: drawn by exactly one
}

TEST(Rasterizer, ManyTrianglesSharingEdgesCoverEveryPixelExactlyOnce) {
    // A jittered grid over (and beyond) the image, each cell split in two, in both windings.
    const int w = 97, h = 61, cells = 13;
    CoverageCounter c(w, h);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> jitter(-0.2f, 0.2f);  // keeps cells convex
    std::vector<RasterVertex> grid;
    for (int j = 0; j <= cells; ++j)
        for (int i = 0; i <= cells; ++i) {
            float x = -3.0f + (w + 6.0f) * i / cells, y = -3.0f + (h + 6.0f) * j / cells;
            bool border = i == 0 || j == 0 || i == cells || j == cells;
            grid.push_back(rv(x + (border ? 0 : jitter(rng) * w / cells),
                              y + (border ? 0 : jitter(rng) * h / cells)));
        }
    auto at = [&](int i, int j) { return grid[std::size_t(j) * (cells + 1) + i]; };
    for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i) {
            if ((i + j) % 2 == 0) {
                c.draw(at(i, j), at(i + 1, j), at(i + 1, j + 1));
                c.draw(at(i, j), at(i, j + 1), at(i + 1, j + 1));  // opposite winding
            } else {
                c.draw(at(i + 1, j), at(i, j + 1), at(i, j));
                c.draw(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            }
        }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) ASSERT_EQ(c.at(x, y), 1) << "pixel " << x << "," << y;
}

TEST(Rasterizer, FanAroundAVertexOnAPixelCentreCoversItOnce) {
    CoverageCounter c(9, 9);
    const float cx = 4.5f, cy = 4.5f;
    const float ring[8][2] = {{0, 0}, {4.5f, 0}, {9, 0}, {9, 4.5f},
                              {9, 9}, {4.5f, 9}, {0, 9}, {0, 4.5f}};
    for (int i = 0; i < 8; ++i) {
        const float* a = ring[i];
        const float* b = ring[(i + 1) % 8];
        c.draw(rv(cx, cy), rv(a[0], a[1]), rv(b[0], b[1]));
    }
    for (int v : c.hits) EXPECT_EQ(v, 1);
}

TEST(Rasterizer, ZeroAreaTrianglesAreRejectedAtSetup) {
    RasterVertex v[3] = {rv(1, 1), rv(5, 5), rv(3, 3)};
    TriangleSetup t;
    EXPECT_FALSE(setupTriangle(v, {0, 0, 8, 8}, t));
}

TEST(Rasterizer, SetupReportsFacingFromScreenWinding) {
    // Counter-clockwise as seen with y up = clockwise in y-down pixel coordinates.
    RasterVertex ccw[3] = {rv(1, 7), rv(7, 7), rv(4, 1)};
    RasterVertex cw[3] = {rv(1, 7), rv(4, 1), rv(7, 7)};
    TriangleSetup t;
    ASSERT_TRUE(setupTriangle(ccw, {0, 0, 8, 8}, t));
    EXPECT_TRUE(t.frontFacing);
    ASSERT_TRUE(setupTriangle(cw, {0, 0, 8, 8}, t));
    EXPECT_FALSE(t.frontFacing);
}

TEST(Rasterizer, DepthTestKeepsTheNearerTriangle) {
    DepthBuffer depth(4, 4);
    std::vector<int> owner(16, -1);
    for (int pass = 0; pass < 2; ++pass) {
        float z = pass == 0 ? 0.7f : 0.3f;
        RasterVertex v[3] = {{0, 0, z, 1}, {8, 0, z, 1}, {0, 8, z, 1}};
        TriangleSetup t;
        ASSERT_TRUE(setupTriangle(v, {0, 0, 4, 4}, t));
        rasterizeTriangle(t, {0, 0, 4, 4}, depth, WeightMode::Screen,
                          [&](int x, int y, const float*) { owner[y * 4 + x] = pass; });
    }
    EXPECT_EQ(owner[0], 1);
    // Drawing the far one again changes nothing.
    RasterVertex far[3] = {{0, 0, 0.7f, 1}, {8, 0, 0.7f, 1}, {0, 8, 0.7f, 1}};
    TriangleSetup t;
    ASSERT_TRUE(setupTriangle(far, {0, 0, 4, 4}, t));
    EXPECT_EQ(rasterizeTriangle(t, {0, 0, 4, 4}, depth, WeightMode::Screen,
                                [&](int, int, const float*) {}),
              0u);
}

TEST(Rasterizer, PerspectiveWeightsDifferFromScreenWeightsWhenDepthVaries) {
    // One vertex 4x farther (1/w = 0.25): the screen midpoint is nearer to the near vertices in
    // eye space, so its perspective weight for the far vertex is below the screen weight.
    RasterVertex v[3] = {{0, 0, 0.5f, 1}, {64, 0, 0.5f, 1}, {0, 64, 0.5f, 0.25f}};
    TriangleSetup t;
    ASSERT_TRUE(setupTriangle(v, {0, 0, 64, 64}, t));
    float screenW = 0, perspW = 0;
    for (WeightMode mode : {WeightMode::Screen, WeightMode::Perspective}) {
        DepthBuffer depth(64, 64);
        rasterizeTriangle(t, {0, 0, 64, 64}, depth, mode, [&](int x, int y, const float* w) {
            if (x == 10 && y == 31) (mode == WeightMode::Screen ? screenW : perspW) = w[2];
        });
    }
    EXPECT_NEAR(screenW, 31.5f / 64.0f, 1e-5f);
    // Perspective: (b2/4) / (b0 + b1 + b2/4).
    float b2 = 31.5f / 64.0f;
    EXPECT_NEAR(perspW, (b2 * 0.25f) / (1.0f - b2 + b2 * 0.25f), 1e-5f);
}

ClipVertex cv(float x, float y, float z, float w, float varying) {
    ClipVertex v{};
    v.position = {x, y, z, w};
    v.varyings[0] = varying;
    return v;
}

TEST(Clipper, TriangleInsideIsUnchanged) {
    ClipVertex in[3] = {cv(0, 0, 0, 1, 0), cv(0.5f, 0, 0, 1, 1), cv(0, 0.5f, 0, 1, 2)};
    ClipVertex out[kMaxClippedVertices];
    ClipResult r = clipTriangle(in, 1, makeClipPlanes(2, 2), false, out);
    EXPECT_EQ(r.vertexCount, 3);
    EXPECT_FALSE(r.clipped);
}

TEST(Clipper, TriangleBehindTheCameraIsRejected) {
    ClipVertex in[3] = {cv(0, 0, 2, -1, 0), cv(1, 0, 2, -1, 0), cv(0, 1, 2, -1, 0)};
    ClipVertex out[kMaxClippedVertices];
    EXPECT_EQ(clipTriangle(in, 1, makeClipPlanes(2, 2), false, out).vertexCount, 0);
}

TEST(Clipper, TriangleCrossingTheNearPlaneBecomesAQuadInFrontOfIt) {
    // One vertex behind the near plane (z < -w), two in front.
    ClipVertex in[3] = {cv(0, 0, -3, 2, 0), cv(0.5f, 0, 0.5f, 1, 1), cv(0, 0.5f, 0.5f, 1, 1)};
    ClipVertex out[kMaxClippedVertices];
    ClipResult r = clipTriangle(in, 1, makeClipPlanes(2, 2), false, out);
    EXPECT_TRUE(r.clipped);
    ASSERT_EQ(r.vertexCount, 4);
    for (int i = 0; i < r.vertexCount; ++i) {
        EXPECT_GE(out[i].position.z + out[i].position.w, -1e-6f);
        EXPECT_GT(out[i].position.w, 0.0f);
    }
    // The new vertex on the edge from (z+w = 1.5) to (z+w = -1): t = 1.5 / 2.5 = 0.6 from the
    // inside vertex, so the varying is 1 + (0 - 1) * 0.6 = 0.4.
    bool found = false;
    for (int i = 0; i < r.vertexCount; ++i)
        if (std::abs(out[i].varyings[0] - 0.4f) < 1e-5f) found = true;
    EXPECT_TRUE(found);
}

TEST(Clipper, SharedEdgeIsCutAtTheSamePointFromBothSides) {
    ClipVertex a = cv(0, 0, -3, 2, 0), b = cv(0.5f, 0.2f, 0.5f, 1, 1);
    ClipVertex left[3] = {a, b, cv(-0.5f, 0.5f, 0.5f, 1, 1)};
    ClipVertex right[3] = {b, a, cv(0.5f, -0.5f, 0.5f, 1, 1)};
    ClipVertex outL[kMaxClippedVertices], outR[kMaxClippedVertices];
    ClipResult rl = clipTriangle(left, 1, makeClipPlanes(2, 2), false, outL);
    ClipResult rr = clipTriangle(right, 1, makeClipPlanes(2, 2), false, outR);
    int matches = 0;
    for (int i = 0; i < rl.vertexCount; ++i)
        for (int j = 0; j < rr.vertexCount; ++j)
            if (outL[i].position.x == outR[j].position.x &&
                outL[i].position.y == outR[j].position.y &&
                outL[i].position.w == outR[j].position.w)
                ++matches;
    EXPECT_GE(matches, 2);  // the kept vertex b and the identical cut point
}

TEST(Clipper, ScreenSpaceVaryingsInterpolateAlongTheProjectedEdge) {
    // Edge from w = 1 (inside) to w = 3 crossing the near plane; in screen space the cut point
    // sits at s = t w_b / w_cut along the edge.
    ClipVertex in[3] = {cv(0, 0, 0, 1, 0), cv(0, 0, -4, 3, 1), cv(0.5f, 0.5f, 0, 1, 0)};
    ClipVertex persp[kMaxClippedVertices], screen[kMaxClippedVertices];
    ClipResult rp = clipTriangle(in, 1, makeClipPlanes(2, 2), false, persp);
    ClipResult rs = clipTriangle(in, 1, makeClipPlanes(2, 2), true, screen);
    ASSERT_EQ(rp.vertexCount, rs.vertexCount);
    // d(a) = 1, d(b) = -1: t = 0.5, w at the cut = 2, s = 0.5 * 3 / 2 = 0.75.
    bool foundP = false, foundS = false;
    for (int i = 0; i < rp.vertexCount; ++i) {
        if (std::abs(persp[i].varyings[0] - 0.5f) < 1e-6f) foundP = true;
        if (std::abs(screen[i].varyings[0] - 0.75f) < 1e-6f) foundS = true;
    }
    EXPECT_TRUE(foundP);
    EXPECT_TRUE(foundS);
}

}  // namespace
}  // namespace shadelab
