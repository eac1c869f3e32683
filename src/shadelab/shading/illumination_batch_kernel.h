// The body of the illumination kernel (kBatchLanes lanes), included by one source file per
// instruction set (each compiled with its own flags) under the name ILLUMINATE_BATCH_NAME.
#include <cstring>

#include "shadelab/shading/illumination_batch.h"

namespace shadelab::detail {

// flatten: everything the kernel calls is inlined into it, so this file emits no out-of-line
// copy of a shared inline function built with its instruction set (which the linker could then
// pick for every caller, breaking CPUs without it). The build checks that (nm, see CMake).
// ILLUMINATE_BATCH_LANES: the vector width the file evaluates the model in: one register, 16
// with AVX-512, 8 with AVX2, 4 with SSE2 (GCC lowers vectors wider than the unit badly, the
// comparisons one lane at a time: an SSE2 build of 8 lanes was ten times slower than AVX2).
__attribute__((flatten)) void ILLUMINATE_BATCH_NAME(const PreparedLighting& lighting,
                                                    IlluminationBatch& batch) {
#if ILLUMINATE_BATCH_LANES == 16
    using F = lanes::Float16;
#elif ILLUMINATE_BATCH_LANES == 8
    using F = lanes::Float8;
#else
    using F = lanes::Float4;
#endif
    constexpr int kWidth = sizeof(F) / sizeof(float);
    for (int first = 0; first < kBatchLanes; first += kWidth) {
        auto load = [&](const float* p) {
            F v;
            std::memcpy(&v, p + first, sizeof v);
            return v;
        };
        Vec3Lanes<F> position{load(batch.positionView[0]), load(batch.positionView[1]),
                              load(batch.positionView[2])};
        Vec3Lanes<F> normal = normalizeOrZeroLanes(Vec3Lanes<F>{
            load(batch.normalView[0]), load(batch.normalView[1]), load(batch.normalView[2])});
        Vec3Lanes<F> c = evaluateIlluminationLanes<F>(lighting, position, normal);
        std::memcpy(batch.colour[0] + first, &c.x, sizeof c.x);
        std::memcpy(batch.colour[1] + first, &c.y, sizeof c.y);
        std::memcpy(batch.colour[2] + first, &c.z, sizeof c.z);
    }
}

}  // namespace shadelab::detail
