// parallelFor: every task runs exactly once whatever the thread count, however the tasks are
// dealt out in blocks and stolen (core/parallel.cpp), a task's exception reaches the caller, and a
// task may call parallelFor itself.
#include "shadelab/core/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace shadelab {
namespace {

TEST(Parallel, EveryTaskRunsExactlyOnceForAnyTaskAndThreadCount) {
    for (int threads : {0, 1, 2, 3, 8})
        for (int tasks : {1, 2, 3, 5, 7, 8, 9, 64, 1000}) {
            SCOPED_TRACE(::testing::Message() << threads << " threads, " << tasks << " tasks");
            std::vector<std::atomic<int>> runs(static_cast<std::size_t>(tasks));
            parallelFor(tasks, threads, [&](int i) { runs[static_cast<std::size_t>(i)]++; });
            for (int i = 0; i < tasks; ++i) ASSERT_EQ(runs[static_cast<std::size_t>(i)], 1) << i;
        }
}

TEST(Parallel, UnevenTasksAreAllRunWhenOneBlockTakesLonger) {
    // The first block's tasks are slow: the other threads steal from its back.
    std::vector<std::atomic<int>> runs(64);
    parallelFor(64, 4, [&](int i) {
        if (i < 16) {
            volatile double x = 0;
            for (int k = 0; k < 200000; ++k) x = x + 1.0;
        }
        runs[static_cast<std::size_t>(i)]++;
    });
    for (int i = 0; i < 64; ++i) EXPECT_EQ(runs[static_cast<std::size_t>(i)], 1) << i;
}

TEST(Parallel, ATasksExceptionReachesTheCallerAfterTheOtherTasksRan) {
    std::vector<std::atomic<int>> runs(40);
    EXPECT_THROW(parallelFor(40, 3,
                             [&](int i) {
                                 runs[static_cast<std::size_t>(i)]++;
                                 if (i == 5) throw std::runtime_error("task 5");
                             }),
                 std::runtime_error);
    for (int i = 0; i < 40; ++i) EXPECT_EQ(runs[static_cast<std::size_t>(i)], 1) << i;
}

TEST(Parallel, ATaskMayCallParallelForItself) {
    std::atomic<int> inner{0};
    parallelFor(6, 2, [&](int) { parallelFor(10, 2, [&](int) { inner++; }); });
    EXPECT_EQ(inner, 60);
}

}  // namespace
}  // namespace shadelab
