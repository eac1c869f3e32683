// A job of a batch: one `shadelab render` command line (its arguments, without -o) and where its
// outputs go under the batch's folder. Jobs come from a JSON Lines file (jsonl_jobs.h) or a
// TOML sweep (sweep.h); both give BatchJobs, and the runner (batch_runner.h) renders them.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace shadelab {

struct BatchJob {
    std::size_t index = 0;  // position in the whole list (0-based, before --shard)
    std::string source;     // where it was written, for messages: "jobs.jsonl:12", "a.toml: job 7"
    // shadelab render's arguments (MESH, --scene FILE, flags), without -o: what the job would be
    // on the command line, with paths already resolved against the jobs file's folder.
    std::vector<std::string> args;
    std::string output;  // the image, relative to the batch's folder; "" for a sheet's panel
    // Data images (--depth, --normal, --object-id), relative to the batch's folder, as args.
    std::vector<std::string> dataOutputs;
    // Why the job could not be read (a malformed line, an unknown key): such a job is reported
    // as an error and not run. Empty for a good job.
    std::string error;
    // Jobs with the same key (the mesh or scene they read) are run together, so that a worker
    // loads and prepares it once.
    std::string groupKey;
};

// A list of jobs, read or expanded on demand: a list of any length costs memory only for the
// jobs in flight.
class JobSource {
public:
    virtual ~JobSource() = default;
    // The number of jobs in the whole list, before sharding.
    virtual std::size_t size() const = 0;
    // Job i, 0 <= i < size(). A job that cannot be read comes back with error set; only a list
    // that cannot be read at all throws (Error(Input), naming the file).
    virtual BatchJob job(std::size_t i) const = 0;
};

// Opens JOBS by its extension: .jsonl (JSON Lines, jsonl_jobs.h) or .toml (a sweep, sweep.h).
// Throws Error(Input) naming the file when it cannot be read, Error(Usage) for another extension.
std::unique_ptr<JobSource> openJobs(const std::string& path);

}  // namespace shadelab
