// Fork-join on a pool of threads kept for the life of the process (see parallel.h).
//
// A frame calls parallelFor several times (vertex stage, set-up, tiles, PNG strips); starting and
// joining threads for each call would cost a thread start per call and give every call cold
// thread-local buffers. The pool's threads are started on demand
// (up to the largest thread count asked for) and wait on a condition variable between calls.
//
// Waking a thread that sleeps on a condition variable (a futex wake, through the hypervisor on
// a virtual machine) is slow next to a small frame's stages, and a frame makes three or four
// calls in a row with short serial gaps between them. So a pool
// thread that runs out of work, and a caller waiting for its helpers, first spin for a short
// while (kSpin) on an atomic before sleeping: a call that follows soon finds its helpers awake.
//
// Tasks are dealt in contiguous blocks, one per thread (the caller takes the first), each taken
// from its front by its owner, and from its back by a thread that has finished its own block.
// A frame's stages share their partition that way: the vertex stage's chunk i, the set-up's range
// i and the back end's tile i fall to the same thread whenever their indices run in the same
// order (a mesh's triangles near its vertices, their tiles near each other), so each thread
// mostly reads what it wrote itself, from its own cache. Handing tasks out from one shared
// counter would interleave them between the threads, and every stage would read half its input
// from the other core's cache.
//
// The caller always runs tasks itself, and steals from every block, so a call completes even when
// every pool thread is busy elsewhere (concurrent callers, or a task that itself calls
// parallelFor): helpers only ever speed it up.
#include "shadelab/core/parallel.h"

#include <immintrin.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace shadelab {

int hardwareThreads() { return std::max(1u, std::thread::hardware_concurrency()); }

namespace {

// A block of task indices [front, back), taken from either end: both ends in one atomic word,
// so that the owner and a thief never take the same index.
class alignas(64) TaskBlock {
public:
    void assign(int front, int back) { ends_.store(pack(front, back), std::memory_order_relaxed); }
    // The next index from the front (the owner's) or the back (a thief's); false once empty.
    bool take(bool fromFront, int& index) {
        std::uint64_t ends = ends_.load(std::memory_order_relaxed);
        for (;;) {
            const int front = static_cast<int>(ends & 0xffffffffu),
                      back = static_cast<int>(ends >> 32);
            if (front >= back) return false;
            const std::uint64_t next = fromFront ? pack(front + 1, back) : pack(front, back - 1);
            if (ends_.compare_exchange_weak(ends, next, std::memory_order_relaxed)) {
                index = fromFront ? front : back - 1;
                return true;
            }
        }
    }

private:
    static std::uint64_t pack(int front, int back) {
        return static_cast<std::uint32_t>(front) | std::uint64_t{static_cast<std::uint32_t>(back)}
                                                       << 32;
    }
    std::atomic<std::uint64_t> ends_{0};
};

// One parallelFor call: its tasks, in one block per thread that may run them.
struct Job {
    const std::function<void(int)>* task;
    int taskCount;
    int helpersWanted;      // pool threads that may join (the caller is the other one)
    int helpersJoined = 0;  // under the pool's mutex
    // Changed under the pool's mutex, read without it by the caller's spin.
    std::atomic<int> helpersActive{0};
    std::unique_ptr<TaskBlock[]> blocks;  // blockCount() of them
    std::exception_ptr failure;
    std::mutex failureMutex;

    // One block for the caller and one for each helper that may join.
    int blockCount() const { return helpersWanted + 1; }
    void dealBlocks() {
        const int parts = blockCount();
        blocks.reset(new TaskBlock[parts]);
        for (int b = 0; b < parts; ++b)
            blocks[b].assign(static_cast<int>(std::int64_t{b} * taskCount / parts),
                             static_cast<int>(std::int64_t{b + 1} * taskCount / parts));
    }
    // The tasks of block `slot` (the caller's 0, the helpers' 1, 2, ... in the order they
    // joined), then those left at the back of the others.
    void runTasks(int slot) {
        const int parts = blockCount();
        for (int k = 0; k < parts; ++k) {
            TaskBlock& block = blocks[(slot + k) % parts];
            for (int i; block.take(k == 0, i);) {
                try {
                    (*task)(i);
                } catch (...) {
                    std::lock_guard<std::mutex> lock(failureMutex);
                    if (!failure) failure = std::current_exception();
                }
            }
        }
    }
};

// How long an idle thread spins before it sleeps: longer than the serial gaps between a
// frame's parallel calls, short enough that an idle process soon stops using the cores.
constexpr auto kSpin = std::chrono::microseconds(200);

// Spins until done() holds or kSpin has passed; returns done().
template <class Done>
bool spinUntil(const Done& done) {
    const auto deadline = std::chrono::steady_clock::now() + kSpin;
    for (;;) {
        for (int i = 0; i < 64; ++i) {
            if (done()) return true;
            _mm_pause();
        }
        if (std::chrono::steady_clock::now() >= deadline) return done();
    }
}

class ThreadPool {
public:
    ~ThreadPool() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            stopping_ = true;
        }
        workAvailable_.notify_all();
        for (std::thread& t : threads_) t.join();
    }

    // Runs job on the calling thread and on up to job.helpersWanted pool threads.
    void run(Job& job) {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            // Without the memory for another thread's stack (a limit on address space, or
            // --threads 1024), go on with the threads there are: the tasks are independent, so
            // the result is the same.
            while (static_cast<int>(threads_.size()) < job.helpersWanted) {
                try {
                    threads_.emplace_back([this] { workerLoop(); });
                } catch (const std::system_error&) {
                    break;
                }
            }
            queue_.push_back(&job);
            queued_.store(static_cast<int>(queue_.size()), std::memory_order_release);
        }
        workAvailable_.notify_all();
        job.runTasks(0);
        // Every index is claimed: take the job off the queue so that no helper joins late, and
        // wait for the helpers still running its last tasks.
        std::unique_lock<std::mutex> lock(mutex_);
        auto queued = std::find(queue_.begin(), queue_.end(), &job);
        if (queued != queue_.end()) queue_.erase(queued);
        queued_.store(static_cast<int>(queue_.size()), std::memory_order_release);
        if (job.helpersActive != 0) {
            lock.unlock();
            spinUntil([&] { return job.helpersActive.load(std::memory_order_acquire) == 0; });
            lock.lock();
        }
        helperFinished_.wait(lock, [&] { return job.helpersActive == 0; });
    }

private:
    void workerLoop() {
        std::unique_lock<std::mutex> lock(mutex_);
        for (;;) {
            if (queue_.empty() && !stopping_) {
                lock.unlock();
                spinUntil([&] { return queued_.load(std::memory_order_acquire) != 0; });
                lock.lock();
            }
            workAvailable_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
            if (stopping_) return;
            Job* job = queue_.front();
            ++job->helpersActive;
            const int slot = ++job->helpersJoined;
            if (slot >= job->helpersWanted) {
                queue_.pop_front();
                queued_.store(static_cast<int>(queue_.size()), std::memory_order_release);
            }
            lock.unlock();
            job->runTasks(slot);
            lock.lock();
            if (--job->helpersActive == 0) helperFinished_.notify_all();
        }
    }

    std::mutex mutex_;
    std::condition_variable workAvailable_, helperFinished_;
    std::deque<Job*> queue_;
    std::atomic<int> queued_{0};  // queue_.size(), for the idle threads' spin
    std::vector<std::thread> threads_;
    bool stopping_ = false;
};

ThreadPool& pool() {
    static ThreadPool instance;
    return instance;
}

}  // namespace

void parallelFor(int taskCount, int threadCount, const std::function<void(int)>& task) {
    if (taskCount <= 0) return;
    if (threadCount <= 0) threadCount = hardwareThreads();
    threadCount = std::min(threadCount, taskCount);
    if (threadCount == 1) {
        for (int i = 0; i < taskCount; ++i) task(i);
        return;
    }
    Job job;
    job.task = &task;
    job.taskCount = taskCount;
    job.helpersWanted = threadCount - 1;
    job.dealBlocks();
    pool().run(job);
    if (job.failure) std::rethrow_exception(job.failure);
}

}  // namespace shadelab
