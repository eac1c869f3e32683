// The reference rasterizer: exact integer edge functions, pixel centres at +0.5, the top-left
// fill rule and a depth test. Deliberately simple (one pixel at a time); it is the yardstick that
// faster rasterizers are tested against. It knows nothing of lighting: it hands each visible
// pixel's interpolation weights to a caller-supplied shading function.
#pragma once

#include <cstdint>
#include <vector>

#include "shadelab/core/huge_page_allocator.h"
#include "shadelab/raster/triangle_setup.h"

namespace shadelab {

struct DepthBuffer {
    int width = 0, height = 0;
    HugeVector<float> depth;  // window depth in [0, 1], row 0 at the top

    DepthBuffer(int w, int h) : width(w), height(h), depth(static_cast<std::size_t>(w) * h, 1.0f) {}
    float& at(int x, int y) { return depth[static_cast<std::size_t>(y) * width + x]; }
};

enum class WeightMode {
    Perspective,  // weights of attributes linear in eye space (divided by w, renormalised)
    Screen,       // weights linear in screen space: the artifact the lecture notes describe
};

namespace detail {

// Top-left rule: a pixel centre exactly on an edge belongs to the triangle only if the edge is a
// top or a left edge, so a pixel on an edge shared by two triangles is drawn exactly once. With
// y down and a positive area, an edge a->b is a left edge when it goes up (dy < 0) and a top edge
// when it is horizontal and goes right (dy == 0, dx > 0).
inline std::int64_t fillRuleBias(std::int64_t dx, std::int64_t dy) {
    return (dy < 0 || (dy == 0 && dx > 0)) ? 0 : -1;
}

}  // namespace detail

// Edge values of t at the centre of pixel (x, y): exact, the same integers the incremental
// walk of rasterizeTriangle reaches.
inline void edgeValuesAt(const TriangleSetup& t, int x, int y, std::int64_t e[3]) {
    const std::int64_t half = kSubpixelScale / 2;
    std::int64_t px = std::int64_t{x} * kSubpixelScale + half;
    std::int64_t py = std::int64_t{y} * kSubpixelScale + half;
    for (int k = 0; k < 3; ++k) {
        int a = (k + 1) % 3, b = (k + 2) % 3;
        e[k] = std::int64_t{t.x[b] - t.x[a]} * (py - t.y[a]) -
               std::int64_t{t.y[b] - t.y[a]} * (px - t.x[a]);
    }
}

// How the value of edge k (opposite vertex k, from vertex k+1 to vertex k+2) changes from one
// pixel centre to the next one to the right, and to the next one down.
inline std::int64_t edgeStepX(const TriangleSetup& t, int k) {
    return -std::int64_t{t.y[(k + 2) % 3] - t.y[(k + 1) % 3]} * kSubpixelScale;
}
inline std::int64_t edgeStepY(const TriangleSetup& t, int k) {
    return std::int64_t{t.x[(k + 2) % 3] - t.x[(k + 1) % 3]} * kSubpixelScale;
}

// Screen-space barycentrics from edge values. Float with a fixed order of operations (and no
// FMA contraction, see the build flags), so that every rasterizer reproduces them bit for bit.
inline void screenBarycentrics(const TriangleSetup& t, const std::int64_t e[3], float b[3]) {
    for (int k = 0; k < 3; ++k) b[k] = static_cast<float>(e[k]) * t.invDoubleArea;
}

// Depth is affine in screen space (z/w), whatever the attribute weights.
inline float depthAt(const TriangleSetup& t, const float b[3]) {
    return b[0] * t.z[0] + b[1] * t.z[1] + b[2] * t.z[2];
}

// Interpolation weights of the input vertices (t.source order) from screen barycentrics.
inline void interpolationWeights(const TriangleSetup& t, const float screen[3], WeightMode mode,
                                 float weights[3]) {
    float b[3] = {screen[0], screen[1], screen[2]};
    if (mode == WeightMode::Perspective) {
        // Attributes are affine in eye space: weight by 1/w and renormalise.
        for (int k = 0; k < 3; ++k) b[k] *= t.invW[k];
        float invSum = 1.0f / (b[0] + b[1] + b[2]);
        for (float& v : b) v *= invSum;
    }
    // Set-up either keeps the input order or swaps vertices 1 and 2 (triangle_setup.cpp). A
    // select instead of weights[t.source[k]] = b[k]: stores through computed indices followed
    // by whole-array loads stall store forwarding, per pixel.
    const bool swapped = t.source[1] == 2;
    weights[0] = b[0];
    weights[1] = swapped ? b[2] : b[1];
    weights[2] = swapped ? b[1] : b[2];
}

// Rasterizes t within clipRect. For each pixel whose centre is covered and whose depth is less
// than the one stored in depthBuffer (a DepthBuffer, or any type with float& at(x, y) valid
// within clipRect, such as one tile's), stores the depth and calls shade(x, y, weights), with
// weights[i] the interpolation weight of input vertex i (they sum to 1); with kWeights false
// (coverage and depth only, for a visibility buffer) weights is null. Returns the number of pixels
// that passed the depth test.
template <bool kWeights = true, class DepthTarget, class ShadeFn>
std::uint64_t rasterizeTriangle(const TriangleSetup& t, const PixelRect& clipRect,
                                DepthTarget& depthBuffer, WeightMode mode, ShadeFn&& shade) {
    int x0 = std::max(t.bounds.x0, clipRect.x0), x1 = std::min(t.bounds.x1, clipRect.x1);
    int y0 = std::max(t.bounds.y0, clipRect.y0), y1 = std::min(t.bounds.y1, clipRect.y1);
    if (x0 >= x1 || y0 >= y1) return 0;

    // Edge k is the one opposite vertex k, from vertex k+1 to vertex k+2; its edge function is
    // the doubled area of the triangle (a, b, p), so at vertex k it equals t.doubleArea.
    std::int64_t rowStart[3], stepX[3], stepY[3], bias[3];
    edgeValuesAt(t, x0, y0, rowStart);
    for (int k = 0; k < 3; ++k) {
        int a = (k + 1) % 3, b = (k + 2) % 3;
        stepX[k] = edgeStepX(t, k);
        stepY[k] = edgeStepY(t, k);
        bias[k] = detail::fillRuleBias(t.x[b] - t.x[a], t.y[b] - t.y[a]);
    }

    std::uint64_t shaded = 0;
    for (int y = y0; y < y1; ++y) {
        std::int64_t e[3] = {rowStart[0], rowStart[1], rowStart[2]};
        for (int x = x0; x < x1; ++x) {
            if (e[0] + bias[0] >= 0 && e[1] + bias[1] >= 0 && e[2] + bias[2] >= 0) {
                float b[3];
                screenBarycentrics(t, e, b);
                float z = depthAt(t, b);
                float& stored = depthBuffer.at(x, y);
                if (z < stored) {
                    stored = z;
                    if constexpr (kWeights) {
                        float weights[3];
                        interpolationWeights(t, b, mode, weights);
                        shade(x, y, weights);
                    } else {
                        shade(x, y, nullptr);
                    }
                    ++shaded;
                }
            }
            for (int k = 0; k < 3; ++k) e[k] += stepX[k];
        }
        for (int k = 0; k < 3; ++k) rowStart[k] += stepY[k];
    }
    return shaded;
}

}  // namespace shadelab
