// A minimal fork-join helper: runs task(i) for i in [0, taskCount) on up to threadCount threads.
// Tasks are handed out dynamically; callers that need deterministic output make each task's
// result independent of which thread ran it.
#pragma once

#include <functional>

namespace shadelab {

// Number of hardware threads (at least 1).
int hardwareThreads();

// threadCount <= 0 means hardwareThreads(). Exceptions thrown by a task are rethrown here.
void parallelFor(int taskCount, int threadCount, const std::function<void(int)>& task);

}  // namespace shadelab
