// Run-time choice of the illumination kernel (see illumination_batch.h).
#include "shadelab/shading/illumination_batch.h"

#include "shadelab/core/cpu_features.h"

namespace shadelab {

namespace {

enum class Isa { Sse2, Avx2, Avx512 };

// The AVX-512 kernel is built, tested bit for bit, and chosen by SHADELAB_ISA=avx512, but not by
// default: the kernel is bound by the latency of its chains of dependent operations more than by
// width, and the AVX2 build, whose two 8-lane halves of a batch are independent chains the CPU
// overlaps, was the faster on the machine the benchmarks ran on (AMD EPYC, family 26: quad-phong
// frames 38-39 ms against 42-59 with AVX-512, one thread). Timing both at start-up was tried and
// dropped: on a shared machine the choice flipped from one process to the next.
// SHADELAB_ISA=sse2 forces the portable kernel (to compare them on one machine).
Isa chosenIsa() {
    static const Isa chosen = [] {
#if defined(__x86_64__) || defined(__i386__)
        if (forcedIsa() == "avx512" && __builtin_cpu_supports("avx512f")) return Isa::Avx512;
#endif
        return useAvx2Kernels() ? Isa::Avx2 : Isa::Sse2;
    }();
    return chosen;
}

}  // namespace

IlluminateBatchFn illuminateBatchForThisCpu() {
    switch (chosenIsa()) {
        case Isa::Avx512:
            return detail::illuminateBatchAvx512;
        case Isa::Avx2:
            return detail::illuminateBatchAvx2;
        case Isa::Sse2:
            break;
    }
    return detail::illuminateBatchSse2;
}

IlluminateStreamFn illuminateStreamForThisCpu() {
    switch (chosenIsa()) {
        case Isa::Avx512:
            return detail::illuminateStreamAvx512;
        case Isa::Avx2:
            return detail::illuminateStreamAvx2;
        case Isa::Sse2:
            break;
    }
    return detail::illuminateStreamSse2;
}

const char* illuminationBatchIsa() {
    switch (chosenIsa()) {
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
