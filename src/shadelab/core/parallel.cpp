// Fork-join on a pool of threads kept for the life of the process (see parallel.h).
//
// A frame calls parallelFor several times (vertex stage, set-up, tiles, PNG strips); starting and
// joining threads for each call cost tens of microseconds apiece and gave every call cold
// thread-local buffers, a few percent of a small frame. The pool's threads are started on demand
// (up to the largest thread count asked for) and wait on a condition variable between calls.
//
// Waking a thread that sleeps on a condition variable takes 25-50 microseconds on the machines
// of bench/results (a futex wake through the hypervisor), a tenth of a small frame's set-up, and
// a frame makes three or four calls in a row with short serial gaps between them. So a pool
// thread that runs out of work, and a caller waiting for its helpers, first spin for a short
// while (kSpin) on an atomic before sleeping: a call that follows soon finds its helpers awake.
//
// The caller always runs tasks itself, claiming indices from the same atomic counter as the
// helpers, so a call completes even when every pool thread is busy elsewhere (concurrent callers,
// or a task that itself calls parallelFor): helpers only ever speed it up.
#include "shadelab/core/parallel.h"

#include <immintrin.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace shadelab {

int hardwareThreads() { return std::max(1u, std::thread::hardware_concurrency()); }

namespace {

// One parallelFor call: its tasks, handed out by an atomic counter.
struct Job {
    const std::function<void(int)>* task;
    int taskCount;
    int helpersWanted;  // pool threads that may join (the caller is the other one)
    std::atomic<int> next{0};
    int helpersJoined = 0;  // under the pool's mutex
    // Changed under the pool's mutex, read without it by the caller's spin.
    std::atomic<int> helpersActive{0};
    std::exception_ptr failure;
    std::mutex failureMutex;

    void runTasks() {
        for (int i; (i = next.fetch_add(1, std::memory_order_relaxed)) < taskCount;) {
            try {
                (*task)(i);
            } catch (...) {
                std::lock_guard<std::mutex> lock(failureMutex);
                if (!failure) failure = std::current_exception();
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
        job.runTasks();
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
            if (++job->helpersJoined >= job->helpersWanted) {
                queue_.pop_front();
                queued_.store(static_cast<int>(queue_.size()), std::memory_order_release);
            }
            lock.unlock();
            job->runTasks();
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
    pool().run(job);
    if (job.failure) std::rethrow_exception(job.failure);
}

}  // namespace shadelab
