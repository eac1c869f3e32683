// The CPU's features and SHADELAB_ISA (see cpu_features.h).
#include "shadelab/core/cpu_features.h"

#include <cstdlib>

namespace shadelab {

std::string_view forcedIsa() {
    const char* forced = std::getenv("SHADELAB_ISA");
    return forced ? forced : "";
}

bool useAvx2Kernels() {
#if defined(__x86_64__) || defined(__i386__)
    return forcedIsa() != "sse2" && __builtin_cpu_supports("avx2");
#else
    return false;
#endif
}

bool cpuHasAvx512Coverage() {
#if defined(__x86_64__) || defined(__i386__)
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
           __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
#else
    return false;
#endif
}

namespace {
bool avx512NotRefused() {
    const std::string_view forced = forcedIsa();
    return forced != "sse2" && forced != "avx2";
}
}  // namespace

bool useAvx512CoverageKernels() { return avx512NotRefused() && cpuHasAvx512Coverage(); }

bool useAvx512Kernels() {
#if defined(__x86_64__) || defined(__i386__)
    return avx512NotRefused() && __builtin_cpu_supports("avx512f");
#else
    return false;
#endif
}

}  // namespace shadelab
