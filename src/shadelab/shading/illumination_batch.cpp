// Run-time choice of the illumination kernel (see illumination_batch.h).
#include "shadelab/shading/illumination_batch.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string_view>

namespace shadelab {

namespace {

enum class Isa { Sse2, Avx2, Avx512 };

Isa isaOfThisCpu() {
#if defined(__x86_64__) || defined(__i386__)
    // SHADELAB_ISA=avx2 or sse2 forces a narrower kernel (to compare them on one machine), and
    // avx512 the AVX-512 one where the CPU has it (without timing it against AVX2).
    const char* forced = std::getenv("SHADELAB_ISA");
    std::string_view want = forced ? forced : "";
    if (want != "avx2" && want != "sse2" && __builtin_cpu_supports("avx512f")) return Isa::Avx512;
    if (want != "sse2" && __builtin_cpu_supports("avx2")) return Isa::Avx2;
#endif
    return Isa::Sse2;
}

// Having AVX-512 does not make its kernel the faster one: Zen 4 runs 512-bit operations as two
// 256-bit halves, and there the AVX2 kernel, whose two halves of a batch are independent chains
// the CPU overlaps, is faster (bench/kernels.cpp: 134 against 154 ns a batch; whole Phong frames
// 8% faster). So where both exist, the first use times each on a batch of four point lights and
// keeps the faster. Every kernel gives the same bits, so the choice only changes the speed.
Isa fasterOfAvx512AndAvx2() {
    LightingSetup setup;
    for (int i = 0; i < 4; ++i) {
        EyeLight light;
        light.positionView = {static_cast<float>(i) - 1.5f, 0.5f, 0.4f};
        light.attenuation = {1.0f, 0.3f, 0.3f};
        setup.lights.push_back(light);
    }
    const Material material;
    IlluminationBatch batch{};
    for (int l = 0; l < kBatchLanes; ++l) {
        batch.positionView[0][l] = 0.05f * static_cast<float>(l);
        batch.positionView[2][l] = -1.0f;
        batch.normalView[2][l] = 1.0f;
    }
    using Clock = std::chrono::steady_clock;
    auto timeOf = [&](IlluminateBatchFn fn) {
        auto start = Clock::now();
        for (int i = 0; i < 32; ++i) fn(setup, material, batch);
        return Clock::now() - start;
    };
    timeOf(detail::illuminateBatchAvx512);  // the first calls fault in code and warm the unit
    timeOf(detail::illuminateBatchAvx2);
    Clock::duration best512 = Clock::duration::max(), best2 = Clock::duration::max();
    for (int round = 0; round < 16; ++round) {  // the minimum of several: the machine is shared
        best512 = std::min(best512, timeOf(detail::illuminateBatchAvx512));
        best2 = std::min(best2, timeOf(detail::illuminateBatchAvx2));
    }
    return best2 < best512 ? Isa::Avx2 : Isa::Avx512;
}

Isa chosenIsa() {
    static const Isa chosen = [] {
        Isa isa = isaOfThisCpu();
        const char* forced = std::getenv("SHADELAB_ISA");
        if (isa != Isa::Avx512 || std::string_view(forced ? forced : "") == "avx512") return isa;
        return fasterOfAvx512AndAvx2();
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
