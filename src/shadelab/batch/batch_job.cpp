// Opening a list of jobs by its extension (batch_job.h).
#include "shadelab/batch/batch_job.h"

#include <filesystem>

#include "shadelab/batch/jsonl_jobs.h"
#include "shadelab/batch/sweep.h"
#include "shadelab/core/error.h"

namespace shadelab {

std::unique_ptr<JobSource> openJobs(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (path == "-" || extension == ".jsonl") return std::make_unique<JsonlJobs>(path);
    if (extension == ".toml") return std::make_unique<SweepJobs>(loadSweep(path));
    throw Error(ErrorKind::Usage, "batch: '" + path +
                                      "': expected a .jsonl (JSON Lines) or .toml (sweep) file, "
                                      "or - for JSON Lines on standard input");
}

}  // namespace shadelab
