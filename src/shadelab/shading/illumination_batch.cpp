// Run-time choice of the illumination kernel (see illumination_batch.h).
#include "shadelab/shading/illumination_batch.h"

namespace shadelab {

namespace {
bool cpuHasAvx2() {
#if defined(__x86_64__) || defined(__i386__)
    return __builtin_cpu_supports("avx2");
#else
    return false;
#endif
}
}  // namespace

IlluminateBatchFn illuminateBatchForThisCpu() {
    static const IlluminateBatchFn chosen =
        cpuHasAvx2() ? detail::illuminateBatchAvx2 : detail::illuminateBatchSse2;
    return chosen;
}

const char* illuminationBatchIsa() { return cpuHasAvx2() ? "avx2" : "sse2"; }

}  // namespace shadelab
