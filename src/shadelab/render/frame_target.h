// The sample buffers of one frame and the counters a frame gathers.
#pragma once

#include <algorithm>
#include <chrono>
#include <vector>

#include "shadelab/raster/rasterizer.h"
#include "shadelab/render/geometry_stage.h"
#include "shadelab/render/renderer.h"

namespace shadelab::detail {

// Colour and depth per sample (ssaa times the image size in each direction). The reference
// pipeline draws into both; the tiled one keeps depth per tile and writes colour here only to
// be resolved (with SSAA), each sample once, so it needs neither buffer cleared.
struct FrameTarget {
    int width, height;
    HugeVector<Vec3> colour;
    DepthBuffer depth;
    int threads;
    WeightMode weights;
    RenderStats stats;

    FrameTarget() : depth(0, 0) {}

    enum class Buffers { Cleared, ColourUncleared, None };

    // Prepares the buffers for a new frame, keeping their memory when the size allows.
    void reset(int w, int h, Vec3 background, int threadCount, WeightMode mode, Buffers buffers) {
        width = depth.width = w;
        height = depth.height = h;
        threads = threadCount;
        weights = mode;
        stats = {};
        std::size_t n = static_cast<std::size_t>(w) * h;
        if (buffers == Buffers::None) return;
        colour.resize(n);
        if (buffers == Buffers::ColourUncleared) return;
        depth.depth.resize(n);
        parallelFor(h, threads, [&](int y) {
            std::size_t row = static_cast<std::size_t>(y) * w;
            std::fill_n(colour.begin() + row, w, background);
            std::fill_n(depth.depth.begin() + row, w, 1.0f);
        });
    }

    void addCounters(const SetupCounters& c) {
        stats.trianglesCulled += c.culled;
        stats.trianglesClipped += c.clipped;
        stats.trianglesSkipped += c.skipped;
        stats.trianglesOutside += c.outside;
    }
};

// Adds the wall time of its scope to a stage counter.
class StageTimer {
public:
    explicit StageTimer(double& milliseconds)
        : milliseconds_(milliseconds), start_(std::chrono::steady_clock::now()) {}
    ~StageTimer() { stop(); }
    // Adds the time so far, once (a stage that ends before its scope does).
    void stop() {
        if (stopped_) return;
        stopped_ = true;
        milliseconds_ +=
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
                .count();
    }

private:
    double& milliseconds_;
    std::chrono::steady_clock::time_point start_;
    bool stopped_ = false;
};

// What a pipeline needs to draw one object.
struct DrawParams {
    Mat4 viewFromObject;
    Mat4 clipFromView;
    CullMode cull = CullMode::None;
    bool screenSpaceVaryings = false;
};

}  // namespace shadelab::detail
