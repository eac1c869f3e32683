// The batch layer for Python (batch_bindings.h). Python's shadelab.batch() turns its arguments
// into a JobSource (a file, or JSON texts of its dicts) and runs it through the same BatchRunner
// as `shadelab batch`, so that both write the same files and the same report.
#include "batch_bindings.h"

#include <pybind11/stl.h>

#include <cstddef>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "shadelab/batch/atomic_output.h"
#include "shadelab/batch/batch_job.h"
#include "shadelab/batch/batch_runner.h"
#include "shadelab/batch/contact_sheet.h"
#include "shadelab/batch/jsonl_jobs.h"
#include "shadelab/batch/sweep.h"
#include "shadelab/core/error.h"
#include "shadelab/core/output_file.h"

namespace py = pybind11;

namespace shadelab::python {

namespace {

// Jobs given as dicts, each one JSON text: named "jobs[i]" in messages, as the Python list
// names them (a file's jobs are named by its line).
class DictJobs final : public JobSource {
public:
    DictJobs(std::vector<std::string> texts, std::string baseDir)
        : texts_(std::move(texts)), baseDir_(std::move(baseDir)) {}
    std::size_t size() const override { return texts_.size(); }
    BatchJob job(std::size_t i) const override {
        return jobFromJson(texts_.at(i), i, "jobs[" + std::to_string(i) + "]", baseDir_);
    }

private:
    std::vector<std::string> texts_;
    std::string baseDir_;
};

// A job as a plain tuple, so that it pickles: a Dask client sends jobs to its workers.
py::tuple jobState(const BatchJob& job) {
    return py::make_tuple(job.index, job.source, job.args, job.output, job.dataOutputs, job.error,
                          job.groupKey);
}

BatchJob jobFromState(const py::tuple& state) {
    if (state.size() != 7) throw std::runtime_error("_BatchJob: a state of 7 fields expected");
    BatchJob job;
    job.index = state[0].cast<std::size_t>();
    job.source = state[1].cast<std::string>();
    job.args = state[2].cast<std::vector<std::string>>();
    job.output = state[3].cast<std::string>();
    job.dataOutputs = state[4].cast<std::vector<std::string>>();
    job.error = state[5].cast<std::string>();
    job.groupKey = state[6].cast<std::string>();
    return job;
}

// Whether a job's output would be refused by the runner for its own sake (absolute, or leaving
// the folder by ".."): the runner reports that before a duplicate.
bool plainlyOutside(const std::filesystem::path& normal) {
    return normal.is_absolute() || normal.empty() || *normal.begin() == "..";
}

// The jobs of a whole list that repeat an earlier job's output, marked with the message the
// runner gives them when it sees the whole list (BatchRunner::run): a Dask worker sees only its
// chunk, so the client marks them before the chunks are sent.
void markDuplicates(std::vector<BatchJob>& jobs) {
    std::map<std::string, std::size_t> first;  // normalised output -> position in jobs
    for (std::size_t i = 0; i < jobs.size(); ++i) {
        BatchJob& job = jobs[i];
        if (!job.error.empty()) continue;
        std::vector<std::string> outputs;
        bool outside = false;
        auto add = [&](const std::string& path) {
            if (path.empty()) return;
            std::filesystem::path normal = std::filesystem::path(path).lexically_normal();
            outside = outside || plainlyOutside(normal);
            outputs.push_back(normal.string());
        };
        add(job.output);
        for (std::size_t k = 0; k + 1 < job.dataOutputs.size(); k += 2) add(job.dataOutputs[k + 1]);
        bool duplicate = false;
        for (const std::string& output : outputs) {
            auto found = first.find(output);
            if (found == first.end()) continue;
            if (!outside) {
                // As the runner reports it: the output normalised, as its checks leave it.
                if (!job.output.empty())
                    job.output = std::filesystem::path(job.output).lexically_normal().string();
                const BatchJob& earlier = jobs[found->second];
                job.error = job.source + ": output '" + output + "' is also the output of " +
                            earlier.source + " (job " + std::to_string(earlier.index) + ")";
            }
            duplicate = true;
            break;
        }
        if (duplicate) continue;
        for (const std::string& output : outputs) first.emplace(output, i);
    }
}

std::vector<std::string> reportLines(const std::vector<JobReport>& reports) {
    std::vector<std::string> lines;
    lines.reserve(reports.size());
    for (const JobReport& report : reports) lines.push_back(reportLine(report));
    return lines;
}

BatchOptions optionsOf(std::string outputDir, bool force, int workers, std::size_t shardIndex,
                       std::size_t shardCount, std::size_t meshCacheBytes, bool stats) {
    BatchOptions options;
    options.outputDir = std::move(outputDir);
    options.force = force;
    options.workers = workers;
    options.shardIndex = shardIndex;
    options.shardCount = shardCount;
    options.meshCacheBytes = meshCacheBytes;
    options.stats = stats;
    return options;
}

}  // namespace

void bindBatch(py::module_& module) {
    py::class_<BatchJob>(module, "_BatchJob",
                         "One job of a batch: shadelab render's arguments and its outputs.")
        .def_readonly("index", &BatchJob::index)
        .def_readonly("source", &BatchJob::source)
        .def_readonly("args", &BatchJob::args)
        .def_readonly("output", &BatchJob::output)
        .def_readonly("data_outputs", &BatchJob::dataOutputs)
        .def_readonly("error", &BatchJob::error)
        .def_readonly("group_key", &BatchJob::groupKey)
        .def(py::pickle(&jobState, &jobFromState))
        .def("__repr__", [](const BatchJob& job) {
            return "<shadelab._BatchJob " + std::to_string(job.index) + " " + job.output + ">";
        });

    py::class_<JobSource>(module, "_JobSource", "A list of jobs, read or expanded on demand.")
        .def("__len__", &JobSource::size)
        .def(
            "jobs",
            [](const JobSource& source) {
                std::vector<BatchJob> jobs;
                py::gil_scoped_release release;
                jobs.reserve(source.size());
                for (std::size_t i = 0; i < source.size(); ++i) jobs.push_back(source.job(i));
                markDuplicates(jobs);
                return jobs;
            },
            "Every job, read or expanded now, those repeating an earlier job's output marked "
            "with the runner's error.")
        .def(
            "has_sheet",
            [](const JobSource& source) {
                const auto* sweep = dynamic_cast<const SweepJobs*>(&source);
                return sweep != nullptr && sweep->sweep().sheet.has_value();
            },
            "Whether the list is a sweep with a [sheet] table (a contact sheet).");

    module.def(
        "_open_jobs",
        [](const std::string& path) {
            py::gil_scoped_release release;
            return openJobs(path);
        },
        py::arg("path"), "The jobs of a .jsonl or .toml file (paths relative to its folder).");
    module.def(
        "_dict_jobs",
        [](std::vector<std::string> texts, std::string baseDir) -> std::unique_ptr<JobSource> {
            return std::make_unique<DictJobs>(std::move(texts), std::move(baseDir));
        },
        py::arg("texts"), py::arg("base_dir"),
        "Jobs from JSON texts, one job each, named jobs[i] (paths relative to base_dir).");

    module.def(
        "_write_report",
        [](const std::string& path, const std::string& text) {
            py::gil_scoped_release release;
            // As the runner rewrites its report: through an unnamed file linked over the old one,
            // so that a kill leaves the old report or the new, and no temporary file.
            PendingOutput pending(path);
            writeOutputFile(pending.writePath(), text.data(), text.size());
            pending.commit();
        },
        py::arg("path"), py::arg("text"), "Writes a batch's report.jsonl atomically.");

    py::class_<BatchRunner>(module, "_BatchRunner",
                            "The C++ runner behind shadelab.batch (kept per Dask worker).")
        .def(py::init([](std::string outputDir, bool force, int workers, std::size_t shardIndex,
                         std::size_t shardCount, std::size_t meshCacheBytes, bool stats) {
                 return std::make_unique<BatchRunner>(optionsOf(std::move(outputDir), force,
                                                                workers, shardIndex, shardCount,
                                                                meshCacheBytes, stats));
             }),
             py::arg("output_dir"), py::arg("force"), py::arg("workers"), py::arg("shard_index"),
             py::arg("shard_count"), py::arg("mesh_cache_bytes"), py::arg("stats"))
        .def(
            "run_jobs",
            [](BatchRunner& runner, const std::vector<BatchJob>& jobs) {
                py::gil_scoped_release release;
                return reportLines(runner.runJobs(jobs));
            },
            py::arg("jobs"), "Runs the jobs and returns their report lines, writing no report.")
        .def("mesh_loads", &BatchRunner::meshLoads,
             "Meshes the runner has loaded (each once, however many jobs used it).");

    module.def(
        "_run_batch",
        [](const JobSource& source, std::string outputDir, bool force, int workers,
           std::size_t shardIndex, std::size_t shardCount, std::size_t meshCacheBytes, bool stats) {
            BatchOptions options = optionsOf(std::move(outputDir), force, workers, shardIndex,
                                             shardCount, meshCacheBytes, stats);
            std::vector<std::string> lines;
            options.onReport = [&](const JobReport& report) {
                lines.push_back(reportLine(report));
            };
            // Called on this thread between jobs: Ctrl-C stops the batch there (the runner
            // stops its workers and rethrows; the jobs done so far are in report.jsonl).
            options.progress = [](std::size_t, std::size_t) {
                py::gil_scoped_acquire acquire;
                if (PyErr_CheckSignals() != 0) throw py::error_already_set();
            };
            {
                py::gil_scoped_release release;
                // A sweep with a [sheet] also makes its contact sheet, as `shadelab batch` does
                // (the sheet takes the panels through options.onImage, so it comes first).
                std::optional<ContactSheetRun> sheet;
                if (const auto* sweep = dynamic_cast<const SweepJobs*>(&source);
                    sweep && sweep->sweep().sheet)
                    sheet.emplace(sweep->sweep(), options);
                BatchSummary summary;
                if (sheet && sheet->skipsJobs()) {
                    summary.skipped = source.size();
                } else {
                    BatchRunner runner(std::move(options));
                    summary = runner.run(source);
                }
                if (sheet) {
                    ContactSheetRun::Result made = sheet->finish(summary);
                    // The CLI's exit 3 when every panel was rendered and still no sheet was
                    // made (a panel file unreadable); with a failed job the report says why.
                    if (made.outcome == ContactSheetRun::Outcome::NotMade && summary.failed == 0 &&
                        shardCount == 1)
                        throw Error(ErrorKind::Input, made.message);
                }
            }
            return lines;
        },
        py::arg("source"), py::arg("output_dir"), py::arg("force"), py::arg("workers"),
        py::arg("shard_index"), py::arg("shard_count"), py::arg("mesh_cache_bytes"),
        py::arg("stats"),
        "Runs the shard's jobs as `shadelab batch` does (report.jsonl appended to and rewritten) "
        "and returns this run's report lines in job order.");
}

}  // namespace shadelab::python
