// Renders a list of jobs in one process: a Renderer per worker thread, meshes loaded once into a
// bounded cache shared by every job that names them, outputs written atomically under the
// batch's folder, and DIR/report.jsonl with one line per job. `shadelab batch`, Python's
// shadelab.batch and each Dask worker run jobs through this.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "shadelab/batch/batch_job.h"
#include "shadelab/image/image.h"
#include "shadelab/render/renderer.h"

namespace shadelab {

struct JobReport;

struct BatchOptions {
    std::string outputDir;  // DIR: created if missing; outputs and report.jsonl go here
    bool force = false;     // redo jobs whose outputs exist (else they are skipped)
    int workers = 0;        // jobs rendered at once, 0 = one per core
    std::size_t shardIndex = 0, shardCount = 1;         // --shard I/N: jobs with index % N == I
    std::size_t meshCacheBytes = std::size_t(1) << 30;  // --mesh-cache-mb: meshes kept loaded
    bool stats = false;                                 // --stats: counters per job in the report
    // Called on the calling thread after each job, with the counts so far (progress lines).
    std::function<void(std::size_t done, std::size_t total)> progress;
    // Called for each rendered image of a job with no output (a contact sheet's panels), from a
    // worker thread; the image is the job's own to keep.
    std::function<void(std::size_t index, Image image)> onImage;
    // Called on the calling thread with each job's report as it is written, in report order
    // (the CLI prints the errors).
    std::function<void(const JobReport& report)> onReport;
};

// Where a job's time went, in milliseconds (--stats).
struct JobStats {
    double loadMs = 0;    // reading its meshes (0 when cached) and freeing what they evict
    double renderMs = 0;  // the frame
    double writeMs = 0;   // encoding and writing its files
    RenderStats counters;
};

enum class JobStatus { Ok, Error, Skipped };

struct JobReport {
    std::size_t index = 0;
    std::string output;
    JobStatus status = JobStatus::Ok;
    std::string error;  // the message, as `shadelab render` would print it after "error: "
    double ms = 0;      // wall time of the job
    std::optional<JobStats> stats;
};

// One line of report.jsonl: {"job": 3, "output": "a.png", "status": "ok", "error": null,
// "ms": 2.41, "stats": {...}} (stats only with --stats).
std::string reportLine(const JobReport& report);

struct BatchSummary {
    std::size_t ok = 0, failed = 0, skipped = 0;
};

// Keeps what jobs share from one call to the next: the mesh cache and each worker's Renderer. A
// Dask worker keeps one for its lifetime.
class BatchRunner {
public:
    explicit BatchRunner(BatchOptions options);
    ~BatchRunner();
    BatchRunner(const BatchRunner&) = delete;
    BatchRunner& operator=(const BatchRunner&) = delete;

    // Runs the jobs of this shard and appends a line per job to DIR/report.jsonl. A bad job is
    // reported and the rest go on; throws only when DIR cannot be made or written (Error(Output)).
    BatchSummary run(const JobSource& jobs);
    // Runs the given jobs and returns their reports, writing no report file (a Dask worker's
    // chunk: the client writes the report).
    std::vector<JobReport> runJobs(const std::vector<BatchJob>& jobs);
    // Meshes read from files or made from primitives since the runner was made (each load once,
    // however many jobs used it): what the Python tests check a Dask worker's cache by.
    std::size_t meshLoads() const;

private:
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace shadelab
