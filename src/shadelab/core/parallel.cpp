// Fork-join with an atomic task counter (see parallel.h).
#include "shadelab/core/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace shadelab {

int hardwareThreads() { return std::max(1u, std::thread::hardware_concurrency()); }

void parallelFor(int taskCount, int threadCount, const std::function<void(int)>& task) {
    if (taskCount <= 0) return;
    if (threadCount <= 0) threadCount = hardwareThreads();
    threadCount = std::min(threadCount, taskCount);
    if (threadCount == 1) {
        for (int i = 0; i < taskCount; ++i) task(i);
        return;
    }
    std::atomic<int> next{0};
    std::exception_ptr failure;
    std::mutex failureMutex;
    auto worker = [&] {
        for (int i; (i = next.fetch_add(1)) < taskCount;) {
            try {
                task(i);
            } catch (...) {
                std::lock_guard<std::mutex> lock(failureMutex);
                if (!failure) failure = std::current_exception();
            }
        }
    };
    std::vector<std::thread> threads;
    threads.reserve(threadCount - 1);
    for (int t = 1; t < threadCount; ++t) {
        // Without the memory for another thread's stack (a limit on address space, or
        // --threads 1024), go on with the threads there are: the tasks are independent, so the
        // result is the same. Letting the exception unwind past joinable threads would abort.
        try {
            threads.emplace_back(worker);
        } catch (const std::system_error&) {
            break;
        }
    }
    worker();
    for (std::thread& t : threads) t.join();
    if (failure) std::rethrow_exception(failure);
}

}  // namespace shadelab
