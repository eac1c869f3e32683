// Jobs as JSON Lines: one JSON object a line, its keys the parameter table's option names (the
// flag without "--": "size", "shading", "two-sided"; "two_sided" is accepted too), plus "mesh"
// (the MESH argument), "scene" (--scene), "output" (the image, under the batch's folder), "light"
// (a string, an object or a list of them) and the data images ("depth", "normal", "object-id").
// Values are the CLI's text, or JSON numbers, booleans (on/off) and arrays (joined by ',', a size
// as WxH). Blank lines are skipped. Paths are relative to the jobs file's folder.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "shadelab/batch/batch_job.h"

namespace shadelab {

// One job from one line of JSON. A line that is not a JSON object, or holds a key that no job
// takes, gives a job with error set (the message names source); nothing throws.
BatchJob jobFromJson(std::string_view line, std::size_t index, const std::string& source,
                     const std::string& baseDir);

// The job as one JSON line (what `shadelab batch --list` prints): its arguments back as keys.
std::string jobToJson(const BatchJob& job);

// A JSON Lines file, indexed once (the offset of each job's line), each job parsed when asked.
class JsonlJobs final : public JobSource {
public:
    explicit JsonlJobs(const std::string& path);  // throws Error(Input) naming the file
    // Jobs held in memory (Python's shadelab.batch with a list of dicts): one JSON text each.
    JsonlJobs(std::vector<std::string> lines, std::string baseDir);
    std::size_t size() const override;
    BatchJob job(std::size_t i) const override;

private:
    std::string path_, baseDir_;
    std::vector<std::string> lines_;        // in-memory jobs
    std::vector<std::size_t> offsets_;      // file jobs: where each line starts
    std::vector<std::size_t> lineNumbers_;  // file jobs: its 1-based line number
};

}  // namespace shadelab
