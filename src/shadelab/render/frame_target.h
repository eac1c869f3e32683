// The sample buffers of one frame and the counters a frame gathers.
#pragma once

#include <vector>

#include "shadelab/raster/rasterizer.h"
#include "shadelab/render/geometry_stage.h"
#include "shadelab/render/renderer.h"

namespace shadelab::detail {

// Colour and depth per sample (ssaa times the image size in each direction).
struct FrameTarget {
    int width, height;
    std::vector<Vec3> colour;
    DepthBuffer depth;
    int threads;
    WeightMode weights;
    RenderStats stats;

    FrameTarget(int w, int h, Vec3 background, int threadCount, WeightMode mode)
        : width(w),
          height(h),
          colour(static_cast<std::size_t>(w) * h, background),
          depth(w, h),
          threads(threadCount),
          weights(mode) {}

    void addCounters(const SetupCounters& c) {
        stats.trianglesCulled += c.culled;
        stats.trianglesClipped += c.clipped;
        stats.trianglesSkipped += c.skipped;
        stats.trianglesOutside += c.outside;
    }
};

// What a pipeline needs to draw one object.
struct DrawParams {
    Mat4 viewFromObject;
    Mat4 clipFromView;
    CullMode cull = CullMode::None;
    bool screenSpaceVaryings = false;
};

}  // namespace shadelab::detail
