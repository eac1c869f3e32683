// The batch runner (batch_runner.h): windows of jobs read on demand, checked on the calling
// thread (their outputs, duplicates, what a rerun skips), rendered by worker threads that each
// keep a Renderer, with meshes from one shared cache, and reported in job order.
#include "shadelab/batch/batch_runner.h"

#include <fcntl.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>
#include <unordered_map>

#include "shadelab/batch/atomic_output.h"
#include "shadelab/batch/mesh_cache.h"
#include "shadelab/core/error.h"
#include "shadelab/core/output_file.h"
#include "shadelab/core/text_parse.h"
#include "shadelab/image/image_file.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/render/data_outputs.h"
#include "shadelab/scene/render_arguments.h"

namespace shadelab {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr const char* kReportName = "report.jsonl";
// Jobs read and checked at once, per worker: enough that grouping by mesh inside a window
// keeps a worker on one mesh, few enough that a window's jobs are little memory.
constexpr std::size_t kWindowPerWorker = 16;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Milliseconds to the hundredth, as the report shows them.
std::string msText(double ms) { return formatDouble(std::round(ms * 100.0) / 100.0); }

std::string jsonString(const std::string& text) {
    return nlohmann::json(text).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

struct JobProblem {
    std::string message;
};

// An output of a job: the option that names it ("output", "depth", ...), its path relative to
// DIR as normalised, and the full path.
struct OutputFile {
    std::string option, relative, path;
};

// What the calling thread decided about a job before any worker sees it.
struct PlannedJob {
    BatchJob job;
    JobReport report;
    std::vector<OutputFile> outputs;  // the image first, then the data images
    bool run = false;
};

std::string whatOf(const std::exception_ptr& error) {
    try {
        std::rethrow_exception(error);
    } catch (const Error& e) {
        return e.what();
    } catch (const std::bad_alloc&) {
        return "out of memory";
    } catch (const std::exception& e) {
        return std::string("internal error: ") + e.what();
    } catch (...) {
        return "internal error: an unknown exception";
    }
}

bool isUnder(const fs::path& path, const fs::path& folder) {
    auto [end, rest] = std::mismatch(folder.begin(), folder.end(), path.begin(), path.end());
    return end == folder.end() && rest != path.end();
}

// A worker keeps a Renderer for each of the last few mesh sets it drew, so that jobs
// alternating between meshes keep each one's normals and buffers.
constexpr std::size_t kRenderersPerWorker = 4;

struct RendererSlot {
    // The meshes this Renderer may remember, held for as long as it lives: a Renderer knows a
    // mesh by its address and size, so no other mesh may be given that address meanwhile.
    std::vector<std::shared_ptr<const CachedMesh>> meshes;
    std::vector<TriangleMesh> combined;  // a scene of several objects: copies of its meshes
    std::unique_ptr<Renderer> renderer = std::make_unique<Renderer>();
    std::uint64_t lastUse = 0;

    const std::vector<TriangleMesh>& sceneMeshes() const {
        return meshes.size() == 1 ? meshes.front()->meshes : combined;
    }
    // A mesh the cache let go: its memory belongs to the cache's bound only while kept there.
    bool holdsDropped() const {
        return std::any_of(meshes.begin(), meshes.end(),
                           [](const auto& mesh) { return !mesh->kept.load(); });
    }
};

struct Worker {
    Image image;  // reused: frames of one size touch no new pages
    std::vector<RendererSlot> slots;
    std::uint64_t uses = 0;

    RendererSlot& slotFor(const std::vector<std::shared_ptr<const CachedMesh>>& meshes) {
        ++uses;
        // Slots whose meshes the cache dropped go first, so that a worker holds no more than
        // the job's own meshes beyond the cache's bound.
        std::erase_if(slots, [&](const RendererSlot& slot) {
            return slot.meshes != meshes && slot.holdsDropped();
        });
        for (RendererSlot& slot : slots)
            if (slot.meshes == meshes) {
                slot.lastUse = uses;
                return slot;
            }
        if (slots.size() >= kRenderersPerWorker)
            slots.erase(std::min_element(slots.begin(), slots.end(),
                                         [](const RendererSlot& a, const RendererSlot& b) {
                                             return a.lastUse < b.lastUse;
                                         }));
        RendererSlot& slot = slots.emplace_back();
        slot.meshes = meshes;
        if (meshes.size() != 1)
            for (const auto& mesh : meshes) slot.combined.push_back(mesh->meshes.front());
        slot.lastUse = uses;
        return slot;
    }
};

}  // namespace

std::string reportLine(const JobReport& report) {
    static constexpr const char* kStatus[] = {"ok", "error", "skipped"};
    std::string line = "{\"job\": " + std::to_string(report.index) +
                       ", \"output\": " + jsonString(report.output) + ", \"status\": \"" +
                       kStatus[static_cast<int>(report.status)] + "\", \"error\": " +
                       (report.error.empty() ? std::string("null") : jsonString(report.error)) +
                       ", \"ms\": " + msText(report.ms);
    if (report.stats) {
        const JobStats& s = *report.stats;
        const RenderStats& c = s.counters;
        double overhead = std::max(0.0, report.ms - s.loadMs - s.renderMs - s.writeMs);
        line +=
            ", \"stats\": {\"load_ms\": " + msText(s.loadMs) +
            ", \"render_ms\": " + msText(s.renderMs) + ", \"write_ms\": " + msText(s.writeMs) +
            ", \"overhead_ms\": " + msText(overhead) + ", \"normals_ms\": " + msText(c.normalsMs) +
            ", \"vertex_ms\": " + msText(c.vertexMs) + ", \"setup_ms\": " + msText(c.setupMs) +
            ", \"raster_ms\": " + msText(c.rasterMs) + ", \"resolve_ms\": " + msText(c.resolveMs) +
            ", \"triangles\": " + std::to_string(c.trianglesIn) +
            ", \"triangles_culled\": " + std::to_string(c.trianglesCulled) +
            ", \"triangles_clipped\": " + std::to_string(c.trianglesClipped) +
            ", \"pixels_covered\": " + std::to_string(c.pixelsCovered) +
            ", \"pixels_shaded\": " + std::to_string(c.pixelsShaded) + "}";
    }
    return line + "}";
}

struct BatchRunner::State {
    BatchOptions options;
    MeshCache cache;
    std::vector<std::unique_ptr<Worker>> workers;
    fs::path dir;                            // DIR as given, for paths
    fs::path canonicalDir;                   // DIR with its links resolved, for the checks
    std::set<std::string> staleTemporaries;  // *.tmp.XXXXXX files found under DIR at the start

    explicit State(BatchOptions o) : options(std::move(o)), cache(options.meshCacheBytes) {
#ifdef __GLIBC__
        // glibc raises its mmap threshold to the largest block freed so far (up to 32 MiB), so
        // after the first mesh is freed every later mesh-sized block comes from the heaps, which
        // keep what is freed: the peak of a long batch grew with its number of jobs. A fixed
        // threshold (which also fixes the trim threshold) gives blocks of 1 MiB and more back to
        // the system when freed, and a long batch peaks where a short one does.
        mallopt(M_MMAP_THRESHOLD, 1 << 20);
#endif
        int count = options.workers > 0 ? options.workers
                                        : static_cast<int>(std::thread::hardware_concurrency());
        count = std::max(count, 1);
        for (int i = 0; i < count; ++i) workers.push_back(std::make_unique<Worker>());
    }

    void prepareDir();
    std::string checkedRelative(const std::string& option, const std::string& path) const;
    void plan(PlannedJob& planned, const std::string& duplicateOf);
    void execute(Worker& worker, PlannedJob& planned);
    void removeStaleTemporaries(const std::string& path);
    std::vector<JobReport> runList(std::size_t count,
                                   const std::function<BatchJob(std::size_t)>& fetch,
                                   const std::function<std::string(const BatchJob&)>& duplicate,
                                   const std::function<void(const JobReport&)>& sink);
};

// --- the folder ---------------------------------------------------------------------------

void BatchRunner::State::prepareDir() {
    if (options.outputDir.empty()) throw Error(ErrorKind::Usage, "batch: give the folder: -o DIR");
    dir = options.outputDir;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir))
        throw Error(ErrorKind::Output, options.outputDir + ": cannot make the batch folder: " +
                                           (ec ? ec.message() : "not a folder"));
    canonicalDir = fs::canonical(dir, ec);
    if (ec)
        throw Error(ErrorKind::Output,
                    options.outputDir + ": cannot read the batch folder: " + ec.message());
    // Temporary files that a killed run left (writeOutputFile's fallback, or a replacement
    // between its link and its rename): removed when their job comes up in this run.
    staleTemporaries.clear();
    for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
         it.increment(ec)) {
        std::string name = it->path().filename().string();
        if (name.find(".tmp.") != std::string::npos && !it->is_directory(ec))
            staleTemporaries.insert(it->path().lexically_normal().string());
    }
}

void BatchRunner::State::removeStaleTemporaries(const std::string& path) {
    if (staleTemporaries.empty()) return;
    std::string folder = fs::path(path).parent_path().lexically_normal().string();
    for (auto it = staleTemporaries.lower_bound(folder); it != staleTemporaries.end();) {
        fs::path candidate(*it);
        if (candidate.parent_path().string() != folder) {
            if (it->compare(0, folder.size(), folder) != 0) break;
            ++it;
            continue;
        }
        if (isTemporarySibling(path, candidate.filename().string())) {
            ::unlink(it->c_str());
            it = staleTemporaries.erase(it);
        } else {
            ++it;
        }
    }
}

// path (relative to DIR) normalised, or a problem: absolute, leaving DIR by "..", through a
// symbolic link inside DIR that leads out, or naming the report.
std::string BatchRunner::State::checkedRelative(const std::string& option,
                                                const std::string& path) const {
    auto leaves = [&] {
        return JobProblem{option + " '" + path + "' leaves the batch folder " + options.outputDir};
    };
    if (path.empty()) throw JobProblem{option + ": expected a file name under the batch folder"};
    fs::path given(path);
    if (given.is_absolute()) throw leaves();
    fs::path normal = given.lexically_normal();
    if (normal.empty() || normal == "." || *normal.begin() == "..") throw leaves();
    if (!normal.has_filename())
        throw JobProblem{option + " '" + path + "' names a folder, not a file"};
    if (normal == kReportName)
        throw JobProblem{option + " '" + path + "' is the batch's own report"};
    // Each existing component in turn, following links as the kernel would: a link inside DIR
    // to a folder outside, even one that does not exist yet, would put the file outside.
    fs::path at = canonicalDir;
    for (const fs::path& component : normal) {
        fs::path next = at / component;
        std::error_code ec;
        fs::file_status status = fs::symlink_status(next, ec);
        if (ec || !fs::exists(status)) {
            at = next;
            continue;
        }
        if (fs::is_symlink(status)) {
            for (int hops = 0; fs::is_symlink(fs::symlink_status(next, ec)); ++hops) {
                fs::path target = fs::read_symlink(next, ec);
                if (ec || hops > 40) throw leaves();
                next = target.is_absolute() ? target : next.parent_path() / target;
            }
            next = fs::weakly_canonical(next, ec);
            if (ec || !isUnder(next, canonicalDir)) throw leaves();
        }
        at = next;
    }
    return normal.string();
}

// --- planning -----------------------------------------------------------------------------

void BatchRunner::State::plan(PlannedJob& planned, const std::string& duplicateOf) {
    BatchJob& job = planned.job;
    JobReport& report = planned.report;
    report.index = job.index;
    report.output = job.output;
    auto start = Clock::now();
    auto fail = [&](const std::string& message) {
        report.status = JobStatus::Error;
        report.error = message;
        report.ms = millisecondsSince(start);
    };
    if (!job.error.empty()) return fail(job.error);
    try {
        if (!job.output.empty()) {
            std::string relative = checkedRelative("output", job.output);
            report.output = relative;
            planned.outputs.push_back({"output", relative, (dir / relative).string()});
        }
        for (std::size_t i = 0; i + 1 < job.dataOutputs.size(); i += 2) {
            std::string option = job.dataOutputs[i].substr(2);
            std::string relative = checkedRelative(option, job.dataOutputs[i + 1]);
            planned.outputs.push_back({option, relative, (dir / relative).string()});
        }
    } catch (const JobProblem& problem) {
        return fail(job.source + ": " + problem.message);
    }
    if (!duplicateOf.empty()) return fail(job.source + ": " + duplicateOf);
    for (const OutputFile& output : planned.outputs) removeStaleTemporaries(output.path);
    bool allExist = !planned.outputs.empty();
    for (const OutputFile& output : planned.outputs) {
        struct stat info;
        if (::stat(output.path.c_str(), &info) != 0 || !S_ISREG(info.st_mode)) allExist = false;
    }
    if (allExist && !options.force) {
        report.status = JobStatus::Skipped;
        report.ms = millisecondsSince(start);
        return;
    }
    planned.run = true;
}

// The jobs of a list whose outputs an earlier job of the list already has: the message for each,
// by position. Only a hash of each output is kept (a job is read again to tell a real duplicate
// from a collision), so a list of any length costs 16 bytes an output here.
std::map<std::size_t, std::string> findDuplicates(
    std::size_t count, const std::function<BatchJob(std::size_t)>& fetch,
    const std::function<std::vector<std::string>(const BatchJob&)>& outputsOf) {
    std::hash<std::string> hash;
    std::vector<std::pair<std::size_t, std::size_t>> seen;  // (hash of an output, position)
    for (std::size_t i = 0; i < count; ++i) {
        BatchJob job = fetch(i);
        if (!job.error.empty()) continue;
        for (const std::string& output : outputsOf(job)) seen.emplace_back(hash(output), i);
    }
    std::sort(seen.begin(), seen.end());
    std::map<std::size_t, std::string> duplicates;
    for (std::size_t begin = 0, end = 0; begin < seen.size(); begin = end) {
        end = begin + 1;
        while (end < seen.size() && seen[end].first == seen[begin].first) ++end;
        if (seen[end - 1].second == seen[begin].second) continue;  // one job's only
        // Positions ascending: the first job with each output keeps it.
        std::map<std::string, BatchJob> first;
        for (std::size_t k = begin; k < end; ++k) {
            if (k > begin && seen[k].second == seen[k - 1].second) continue;
            BatchJob job = fetch(seen[k].second);
            for (const std::string& output : outputsOf(job)) {
                if (hash(output) != seen[k].first) continue;
                auto [earlier, inserted] = first.emplace(output, job);
                if (inserted || earlier->second.index == job.index) continue;
                duplicates.emplace(seen[k].second, "output '" + output +
                                                       "' is also the output of " +
                                                       earlier->second.source + " (job " +
                                                       std::to_string(earlier->second.index) + ")");
            }
        }
    }
    return duplicates;
}

// --- running ------------------------------------------------------------------------------

namespace {

// A scene object's mesh through the cache: a file by its resolved path, size and time (so that
// an edited file is read again), a primitive by its spec.
std::shared_ptr<const CachedMesh> meshOf(MeshCache& cache, const SceneObject& object) {
    auto load = [&object] {
        try {
            TriangleMesh mesh = loadMesh(object.mesh);
            for (const std::string& warning : mesh.warnings)
                std::fprintf(stderr, "warning: %s\n", warning.c_str());
            return mesh;
        } catch (const Error& error) {
            // As `shadelab render` says it: the scene file's line before the reader's message.
            if (object.meshSource.empty() || error.kind() != ErrorKind::Input) throw;
            throw Error(ErrorKind::Input, object.meshSource + ": mesh: " + error.what());
        }
    };
    std::string key;
    if (isPrimitiveSpec(object.mesh)) {
        key = "primitive:" + object.mesh;
    } else {
        struct stat info;
        if (::stat(object.mesh.c_str(), &info) != 0) {
            // Not cached: the reader gives the message, and a later job may find the file.
            auto mesh = std::make_shared<CachedMesh>();
            mesh->meshes.push_back(load());
            mesh->kept = false;
            return mesh;
        }
        key = "file:" + fs::absolute(object.mesh).lexically_normal().string() + "\n" +
              std::to_string(info.st_size) + "\n" + std::to_string(info.st_mtim.tv_sec) + "." +
              std::to_string(info.st_mtim.tv_nsec) + "\n" + std::to_string(info.st_ino);
    }
    bool loaded = false;
    return cache.get(key, load, loaded);
}

}  // namespace

void BatchRunner::State::execute(Worker& worker, PlannedJob& planned) {
    const BatchJob& job = planned.job;
    JobReport& report = planned.report;
    auto start = Clock::now();
    JobStats stats;
    try {
        // -o and the data images under DIR first: after the job's "--" every word is the mesh.
        std::vector<std::string> args;
        bool threads = std::any_of(job.args.begin(), job.args.end(), [](const std::string& a) {
            return a == "--threads" || a.rfind("--threads=", 0) == 0;
        });
        // One thread per job unless it asks for more: the workers are the batch's parallelism
        // (images do not depend on the thread count).
        if (!threads) args.push_back("--threads=1");
        const bool toFile = !planned.outputs.empty() && planned.outputs.front().option == "output";
        // A sheet's panel has no file: a stream path satisfies the parser and is never written.
        args.push_back("--output=" + (toFile ? planned.outputs.front().path : "/dev/null"));
        for (const OutputFile& output : planned.outputs)
            if (output.option != "output") args.push_back("--" + output.option + "=" + output.path);
        args.insert(args.end(), job.args.begin(), job.args.end());
        RenderCommand command = parseRenderArgs(args, RenderCommandKind::Render);
        RenderOutputs outputs = checkRenderOutputs(command);
        // A scene file's own data images must stay under DIR too.
        for (DataOutputs::File* file :
             {outputs.data.depth ? &*outputs.data.depth : nullptr,
              outputs.data.normal ? &*outputs.data.normal : nullptr,
              outputs.data.objectId ? &*outputs.data.objectId : nullptr}) {
            if (!file) continue;
            std::error_code ec;
            fs::path resolved = fs::weakly_canonical(file->path, ec);
            if (ec || !isUnder(resolved, canonicalDir))
                throw Error(ErrorKind::Usage, "data image '" + file->path +
                                                  "' leaves the batch folder " + options.outputDir);
        }

        auto stage = Clock::now();
        std::vector<std::shared_ptr<const CachedMesh>> meshes;
        for (const SceneObject& object : command.scene.objects)
            meshes.push_back(meshOf(cache, object));
        // Making room for them counts as loading: slotFor may free an evicted renderer and the
        // meshes only it held.
        RendererSlot& slot = worker.slotFor(meshes);
        meshes.clear();
        stats.loadMs = millisecondsSince(stage);

        stage = Clock::now();
        DataImages data;
        slot.renderer->render(command.scene, slot.sceneMeshes(), worker.image, &stats.counters,
                              outputs.data.any() ? &data : nullptr);
        stats.renderMs = millisecondsSince(stage);

        stage = Clock::now();
        if (!toFile && options.onImage) options.onImage(job.index, worker.image);
        // Every file through an unnamed temporary: the image, then each data image (the job's
        // and any its scene file names, already checked to be under DIR).
        std::vector<std::string*> paths;
        RenderOutputs written = outputs;
        if (toFile) paths.push_back(&command.outputPath);
        for (auto* file : {&written.data.depth, &written.data.normal, &written.data.objectId})
            if (*file) paths.push_back(&(*file)->path);
        std::vector<std::unique_ptr<PendingOutput>> pending;
        for (std::string* path : paths) {
            std::error_code ec;
            fs::create_directories(fs::path(*path).parent_path(), ec);
            if (ec)
                throw Error(ErrorKind::Output, *path + ": cannot make its folder: " + ec.message());
            pending.push_back(std::make_unique<PendingOutput>(*path));
        }
        try {
            std::size_t k = 0;
            if (toFile)
                writeImage(worker.image, pending[k++]->writePath(), outputs.format,
                           command.scene.options.jpegQuality, 1);
            for (auto* file : {&written.data.depth, &written.data.normal, &written.data.objectId})
                if (*file) (*file)->path = pending[k++]->writePath();
            writeDataOutputs(written.data, data);
        } catch (const Error& error) {
            std::string message = error.what();
            for (const auto& p : pending) message = p->renamed(message);
            throw Error(error.kind(), message);
        }
        // The data images first: a job is skipped on a rerun only when every file is there, and
        // the image is the file a user looks for.
        for (std::size_t k = pending.size(); k-- > 0;) pending[k]->commit();
        stats.writeMs = millisecondsSince(stage);
        report.status = JobStatus::Ok;
    } catch (...) {
        report.status = JobStatus::Error;
        report.error = job.source + ": " + whatOf(std::current_exception());
    }
    report.ms = millisecondsSince(start);
    if (options.stats && report.status == JobStatus::Ok) report.stats = stats;
}

std::vector<JobReport> BatchRunner::State::runList(
    std::size_t count, const std::function<BatchJob(std::size_t)>& fetch,
    const std::function<std::string(const BatchJob&)>& duplicate,
    const std::function<void(const JobReport&)>& sink) {
    const std::size_t workerCount = workers.size();
    const std::size_t windowSize = kWindowPerWorker * workerCount;

    // A window: jobs read and checked together, reported together once all are done. Two are
    // in flight, so that the workers render one while this thread reads and checks the next.
    struct Window {
        std::vector<PlannedJob> jobs;
        std::size_t toRun = 0, finished = 0;  // finished: under mutex
    };
    std::mutex mutex;
    std::condition_variable workReady, jobDone;
    std::deque<std::pair<PlannedJob*, Window*>> queue;
    std::size_t finishedTotal = 0;
    bool stop = false;
    auto work = [&](Worker& worker) {
        std::unique_lock lock(mutex);
        for (;;) {
            workReady.wait(lock, [&] { return stop || !queue.empty(); });
            if (stop) return;
            auto [planned, window] = queue.front();
            queue.pop_front();
            lock.unlock();
            execute(worker, *planned);
            lock.lock();
            ++window->finished;
            ++finishedTotal;
            jobDone.notify_one();
        }
    };
    std::vector<std::thread> threads;
    auto stopWorkers = [&] {
        {
            std::lock_guard lock(mutex);
            stop = true;
        }
        workReady.notify_all();
        for (std::thread& thread : threads) thread.join();
    };

    std::size_t plannedDone = 0;  // jobs decided without a worker: errors, skips
    std::size_t shown = 0;        // progress calls so far
    auto showProgress = [&](std::size_t now) {
        if (!options.progress) return;
        while (shown < now) options.progress(++shown, count);
    };
    std::size_t nextBegin = 0;
    auto planWindow = [&]() {
        auto window = std::make_unique<Window>();
        std::size_t end = std::min(count, nextBegin + windowSize);
        window->jobs.resize(end - nextBegin);
        std::vector<PlannedJob*> runnable;
        for (std::size_t k = nextBegin; k < end; ++k) {
            PlannedJob& p = window->jobs[k - nextBegin];
            p.job = fetch(k);
            plan(p, duplicate(p.job));
            if (p.run)
                runnable.push_back(&p);
            else
                ++plannedDone;
        }
        nextBegin = end;
        // Jobs of one mesh or scene together, so that a worker keeps drawing one.
        std::stable_sort(runnable.begin(), runnable.end(),
                         [](const PlannedJob* a, const PlannedJob* b) {
                             return a->job.groupKey < b->job.groupKey;
                         });
        window->toRun = runnable.size();
        {
            std::lock_guard lock(mutex);
            for (PlannedJob* p : runnable) queue.emplace_back(p, window.get());
        }
        workReady.notify_all();
        return window;
    };

    std::vector<JobReport> kept;
    // Outlives the workers: a job still running when an error stops the batch writes to its
    // window.
    std::deque<std::unique_ptr<Window>> inFlight;
    try {
        for (std::size_t w = 0; w < workerCount; ++w)
            threads.emplace_back(work, std::ref(*workers[w]));
        while (nextBegin < count || !inFlight.empty()) {
            while (inFlight.size() < 2 && nextBegin < count) inFlight.push_back(planWindow());
            Window& front = *inFlight.front();
            {
                std::unique_lock lock(mutex);
                for (;;) {
                    std::size_t now = plannedDone + finishedTotal;
                    bool done = front.finished == front.toRun;
                    lock.unlock();
                    showProgress(now);
                    lock.lock();
                    if (done) break;
                    jobDone.wait(lock, [&] {
                        return plannedDone + finishedTotal > now || front.finished == front.toRun;
                    });
                }
            }
            for (PlannedJob& p : front.jobs) {
                if (sink)
                    sink(p.report);
                else
                    kept.push_back(std::move(p.report));
            }
            inFlight.pop_front();
        }
    } catch (...) {
        stopWorkers();
        throw;
    }
    stopWorkers();
    showProgress(count);
    return kept;
}

// --- BatchRunner --------------------------------------------------------------------------

namespace {

// The normalised outputs of a job (for duplicates), or none for one whose outputs are wrong
// (that job reports its own error).
std::vector<std::string> normalisedOutputs(const BatchJob& job) {
    std::vector<std::string> outputs;
    auto add = [&](const std::string& path) {
        if (path.empty()) return;
        fs::path normal = fs::path(path).lexically_normal();
        outputs.push_back(normal.string());
    };
    add(job.output);
    for (std::size_t i = 0; i + 1 < job.dataOutputs.size(); i += 2) add(job.dataOutputs[i + 1]);
    return outputs;
}

class DirLock {
public:
    DirLock(const std::string& dir, bool exclusive) {
        fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (fd_ < 0)
            throw Error(ErrorKind::Output,
                        dir + ": cannot open the batch folder: " + std::strerror(errno));
        if (::flock(fd_, (exclusive ? LOCK_EX : LOCK_SH) | LOCK_NB) != 0) {
            ::close(fd_);
            throw Error(ErrorKind::Usage,
                        dir + ": another shadelab batch is running in this folder" +
                            (exclusive ? std::string(" (only sharded runs, --shard I/N, can "
                                                     "share a folder)")
                                       : std::string(" without --shard")));
        }
    }
    ~DirLock() { ::close(fd_); }
    DirLock(const DirLock&) = delete;
    DirLock& operator=(const DirLock&) = delete;

private:
    int fd_ = -1;
};

void writeLine(int fd, const std::string& path, std::string line) {
    line += '\n';
    // One write(2) of the whole line on an O_APPEND descriptor: a line is never partial, and
    // lines of shards appending at once never interleave.
    const char* data = line.data();
    std::size_t left = line.size();
    while (left > 0) {
        ssize_t written = ::write(fd, data, left);
        if (written < 0) {
            if (errno == EINTR) continue;
            throw Error(ErrorKind::Output, path + ": cannot write: " + std::strerror(errno));
        }
        data += written;
        left -= static_cast<std::size_t>(written);
    }
}

// The report with one line per job (the last of each), in job order, written atomically.
void rewriteReport(const std::string& path, std::size_t jobCount) {
    std::ifstream in(path, std::ios::binary);
    std::map<std::size_t, std::string> last;
    std::string line;
    while (std::getline(in, line)) {
        nlohmann::json parsed = nlohmann::json::parse(line, nullptr, false);
        if (!parsed.is_object() || !parsed.contains("job") || !parsed["job"].is_number_unsigned())
            continue;
        std::size_t index = parsed["job"].get<std::size_t>();
        if (index < jobCount) last[index] = line;
    }
    std::string text;
    for (const auto& [index, kept] : last) text += kept + "\n";
    PendingOutput pending(path);
    writeOutputFile(pending.writePath(), text.data(), text.size());
    pending.commit();
}

}  // namespace

BatchRunner::BatchRunner(BatchOptions options)
    : state_(std::make_unique<State>(std::move(options))) {}

BatchRunner::~BatchRunner() = default;

BatchSummary BatchRunner::run(const JobSource& jobs) {
    BatchOptions& options = state_->options;
    if (options.shardCount == 0 || options.shardIndex >= options.shardCount)
        throw Error(ErrorKind::Usage, "--shard: expected I/N with 0 <= I < N");
    const bool sharded = options.shardCount > 1;
    state_->prepareDir();
    DirLock lock(options.outputDir, !sharded);
    const std::string reportPath = (state_->dir / kReportName).string();
    if (!sharded) {
        // A rewrite of the report that a killed run left half done.
        std::error_code ec;
        for (const auto& entry : fs::directory_iterator(state_->dir, ec))
            if (isTemporarySibling(reportPath, entry.path().filename().string()))
                fs::remove(entry.path(), ec);
    }
    const bool hadReport = fs::exists(reportPath);
    int reportFd = ::open(reportPath.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0666);
    if (reportFd < 0)
        throw Error(ErrorKind::Output, reportPath + ": cannot write: " + std::strerror(errno));
    struct CloseFd {
        int fd;
        ~CloseFd() { ::close(fd); }
    } closeReport{reportFd};

    const std::size_t total = jobs.size();
    const std::size_t count =
        total > options.shardIndex
            ? (total - options.shardIndex + options.shardCount - 1) / options.shardCount
            : 0;
    // Duplicates over the whole list, so that every shard refuses the jobs the unsharded run
    // would.
    std::map<std::size_t, std::string> duplicates = findDuplicates(
        total, [&](std::size_t i) { return jobs.job(i); }, normalisedOutputs);
    BatchSummary summary;
    state_->runList(
        count, [&](std::size_t k) { return jobs.job(options.shardIndex + k * options.shardCount); },
        [&](const BatchJob& job) {
            auto found = duplicates.find(job.index);
            return found == duplicates.end() ? std::string() : found->second;
        },
        [&](const JobReport& report) {
            writeLine(reportFd, reportPath, reportLine(report));
            if (report.status == JobStatus::Ok) ++summary.ok;
            if (report.status == JobStatus::Error) ++summary.failed;
            if (report.status == JobStatus::Skipped) ++summary.skipped;
            if (options.onReport) options.onReport(report);
        });
    // Another shard may be appending, so only an unsharded run tidies the report.
    if (!sharded && hadReport) rewriteReport(reportPath, total);
    return summary;
}

std::vector<JobReport> BatchRunner::runJobs(const std::vector<BatchJob>& jobs) {
    state_->prepareDir();
    std::map<std::size_t, std::string> duplicates = findDuplicates(
        jobs.size(), [&](std::size_t i) { return jobs[i]; }, normalisedOutputs);
    std::size_t position = 0;
    return state_->runList(
        jobs.size(),
        [&](std::size_t k) {
            position = k;
            return jobs[k];
        },
        [&](const BatchJob&) {
            auto found = duplicates.find(position);
            return found == duplicates.end() ? std::string() : found->second;
        },
        {});
}

std::size_t BatchRunner::meshLoads() const { return state_->cache.loads(); }

}  // namespace shadelab
