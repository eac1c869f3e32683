// The body of the eight-lane illumination kernel, included by one source file per instruction
// set (each compiled with its own flags) under the name ILLUMINATE_BATCH_NAME.
#include <cstring>

#include "shadelab/shading/illumination_batch.h"

namespace shadelab::detail {

// flatten: everything the kernel calls is inlined into it, so this file emits no out-of-line
// copy of a shared inline function built with its instruction set (which the linker could then
// pick for every caller, breaking CPUs without it). The build checks that (nm, see CMake).
__attribute__((flatten)) void ILLUMINATE_BATCH_NAME(const LightingSetup& setup,
                                                    const Material& material,
                                                    IlluminationBatch& batch) {
    using lanes::Float8;
    auto load = [](const float* p) {
        Float8 v;
        std::memcpy(&v, p, sizeof v);
        return v;
    };
    Vec3Lanes<Float8> position{load(batch.positionView[0]), load(batch.positionView[1]),
                               load(batch.positionView[2])};
    Vec3Lanes<Float8> normal = normalizeOrZeroLanes(Vec3Lanes<Float8>{
        load(batch.normalView[0]), load(batch.normalView[1]), load(batch.normalView[2])});
    Vec3Lanes<Float8> c = evaluateIlluminationLanes<Float8>(setup, material, position, normal);
    std::memcpy(batch.colour[0], &c.x, sizeof c.x);
    std::memcpy(batch.colour[1], &c.y, sizeof c.y);
    std::memcpy(batch.colour[2], &c.z, sizeof c.z);
}

}  // namespace shadelab::detail
