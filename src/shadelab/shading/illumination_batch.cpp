// Run-time choice of the illumination kernel (see illumination_batch.h).
#include "shadelab/shading/illumination_batch.h"

#include "shadelab/core/cpu_features.h"

namespace shadelab {

namespace {

enum class Isa { Sse2, Avx2, Avx512 };

// AVX-512 where the CPU has it, else AVX2, else SSE2 (cpu_features.h). Until the model
// normalised with Newton steps instead of square roots and divisions, AVX2 was the faster on the
// benchmarks' machine (AMD EPYC, family 26): those two instructions cost more than twice as much
// with sixteen lanes as with eight. Multiplications do not, and the AVX-512 stream now lights a
// tile's pixels in 15 us against AVX2's 28 (bench/README.md). Timing both at start-up was tried
// and dropped: on a shared machine the choice flipped from one process to the next.
Isa chosenIsa() {
    static const Isa chosen = [] {
        if (useAvx512Kernels()) return Isa::Avx512;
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
