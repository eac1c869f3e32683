// Run-time choice of the illumination kernel (see illumination_batch.h).
#include "shadelab/shading/illumination_batch.h"

#include <cstdlib>
#include <string_view>

namespace shadelab {

namespace {

enum class Isa { Sse2, Avx2, Avx512 };

Isa isaOfThisCpu() {
#if defined(__x86_64__) || defined(__i386__)
    // SHADELAB_ISA=avx2 or sse2 forces a narrower kernel (to compare them on one machine).
    const char* forced = std::getenv("SHADELAB_ISA");
    std::string_view want = forced ? forced : "";
    if (want != "avx2" && want != "sse2" && __builtin_cpu_supports("avx512f")) return Isa::Avx512;
    if (want != "sse2" && __builtin_cpu_supports("avx2")) return Isa::Avx2;
#endif
    return Isa::Sse2;
}

}  // namespace

IlluminateBatchFn illuminateBatchForThisCpu() {
    static const IlluminateBatchFn chosen = [] {
        switch (isaOfThisCpu()) {
            case Isa::Avx512:
                return detail::illuminateBatchAvx512;
            case Isa::Avx2:
                return detail::illuminateBatchAvx2;
            case Isa::Sse2:
                break;
        }
        return detail::illuminateBatchSse2;
    }();
    return chosen;
}

const char* illuminationBatchIsa() {
    switch (isaOfThisCpu()) {
        case Isa::Avx512:
            return "avx512";
        case Isa::Avx2:
            return "avx2";
        case Isa::Sse2:
            break;
    }
    return "sse2";
}

}  // namespace shadelab
