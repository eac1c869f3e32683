// The viewer's render thread (render_worker.h).
#include "shadelab/viewer/render_worker.h"

#include <chrono>

namespace shadelab {
namespace {

double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

}  // namespace

RenderWorker::RenderWorker(std::function<void()> onDone)
    : onDone_(std::move(onDone)), thread_([this] { loop(); }) {}

RenderWorker::~RenderWorker() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        quit_ = true;
    }
    wake_.notify_all();
    thread_.join();
}

void RenderWorker::submit(RenderJob job) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        job_ = std::move(job);
        running_ = true;
    }
    wake_.notify_all();
}

bool RenderWorker::busy() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return running_;
}

std::optional<RenderResult> RenderWorker::take() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::optional<RenderResult> result = std::move(result_);
    result_.reset();
    return result;
}

void RenderWorker::wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    idle_.wait(lock, [&] { return !running_; });
}

void RenderWorker::loop() {
    for (;;) {
        RenderJob job;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, [&] { return quit_ || job_.has_value(); });
            if (quit_) return;
            job = std::move(*job_);
            job_.reset();
        }
        RenderResult result;
        result.key = job.key;
        auto start = std::chrono::steady_clock::now();
        try {
            if (job.meshGeneration != renderedGeneration_) {
                renderer_.forget();
                renderedGeneration_ = job.meshGeneration;
            }
            static const std::vector<TriangleMesh> kNoMeshes;
            result.image =
                renderer_.render(job.scene, job.meshes ? *job.meshes : kNoMeshes, &result.stats);
            result.renderMs = millisecondsSince(start);
            start = std::chrono::steady_clock::now();
            if (job.overlay) job.overlay(result.image);
            result.overlayMs = millisecondsSince(start);
        } catch (const std::exception& e) {
            result.error = e.what();
            result.image = Image();
        }
        {
            std::lock_guard<std::mutex> lock(mutex_);
            result_ = std::move(result);
            running_ = false;
        }
        idle_.notify_all();
        if (onDone_) onDone_();
    }
}

}  // namespace shadelab
