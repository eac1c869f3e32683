// Renders the viewer's frames (and draws their overlays) on a thread of its own, so that the
// window keeps handling input and presenting while the next image renders: a frame then costs
// the longer of rendering and presenting rather than their sum. One job at a time; the window
// submits the newest scene when the worker is idle, so a slider dragged faster than the renderer
// skips stale scenes.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "shadelab/image/image.h"
#include "shadelab/mesh/triangle_mesh.h"
#include "shadelab/render/renderer.h"
#include "shadelab/scene/scene.h"

namespace shadelab {

struct RenderJob {
    Scene scene;
    // The meshes of scene.objects. The caller keeps them alive and unchanged until the job is
    // done (wait() before replacing them).
    const std::vector<TriangleMesh>* meshes = nullptr;
    // Changes whenever the meshes are replaced: the worker's Renderer then forgets its cached
    // shading meshes (it recognises meshes by address, which a new mesh may reuse).
    std::uint64_t meshGeneration = 0;
    std::string key;  // the caller's name for what this image shows
    // Drawn over the image once rendered, on the worker (the overlays); may be empty.
    std::function<void(Image&)> overlay;
};

struct RenderResult {
    Image image;  // the render, with the job's overlay drawn over it
    RenderStats stats;
    double renderMs = 0;   // the renderer
    double overlayMs = 0;  // the overlay
    std::string key;       // the job's
    std::string error;     // non-empty when render() threw (the image is then empty)
};

class RenderWorker {
public:
    // onDone (optional) is called on the worker thread after each job, e.g. to wake the
    // window's event loop.
    explicit RenderWorker(std::function<void()> onDone = {});
    ~RenderWorker();
    RenderWorker(const RenderWorker&) = delete;
    RenderWorker& operator=(const RenderWorker&) = delete;

    // Starts job; the worker must be idle (busy() false).
    void submit(RenderJob job);
    bool busy() const;
    // The finished result, once; nothing while a job runs or after it was taken.
    std::optional<RenderResult> take();
    // Blocks until no job runs.
    void wait();

private:
    void loop();

    std::function<void()> onDone_;
    mutable std::mutex mutex_;
    std::condition_variable wake_, idle_;
    std::optional<RenderJob> job_;
    std::optional<RenderResult> result_;
    bool running_ = false, quit_ = false;
    Renderer renderer_;  // used by the worker thread only
    std::uint64_t renderedGeneration_ = ~std::uint64_t(0);
    std::thread thread_;  // last: started once everything above exists
};

}  // namespace shadelab
