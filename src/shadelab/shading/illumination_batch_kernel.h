// The body of the illumination kernels, included by one source file per instruction set (each
// compiled with its own flags): the batch of kBatchLanes points under the name
// ILLUMINATE_BATCH_NAME, the stream under ILLUMINATE_STREAM_NAME.
#include <algorithm>
#include <cstring>

#include "shadelab/shading/illumination_batch.h"

namespace shadelab::detail {

// flatten: everything the kernel calls is inlined into it, so this file emits no out-of-line
// copy of a shared inline function built with its instruction set (which the linker could then
// pick for every caller, breaking CPUs without it). The build checks that (nm, see CMake).
// ILLUMINATE_BATCH_LANES: the vector width the file evaluates the model in: one register, 16
// with AVX-512, 8 with AVX2, 4 with SSE2 (GCC lowers vectors wider than the unit badly, the
// comparisons one lane at a time: an SSE2 build of 8 lanes was ten times slower than AVX2).
#if ILLUMINATE_BATCH_LANES == 16
using KernelLanes = lanes::Float16;
#elif ILLUMINATE_BATCH_LANES == 8
using KernelLanes = lanes::Float8;
#else
using KernelLanes = lanes::Float4;
#endif
constexpr int kKernelWidth = sizeof(KernelLanes) / sizeof(float);

// One vector of points: the model on normalizeOrZero of the normals, as PhongShader::pixel does.
__attribute__((always_inline)) inline Vec3Lanes<KernelLanes> illuminateLanes(
    const PreparedLighting& lighting, const KernelLanes (&position)[3],
    const KernelLanes (&normal)[3]) {
    return evaluateIlluminationLanes<KernelLanes>(
        lighting, Vec3Lanes<KernelLanes>{position[0], position[1], position[2]},
        normalizeOrZeroLanes(Vec3Lanes<KernelLanes>{normal[0], normal[1], normal[2]}));
}

__attribute__((flatten)) void ILLUMINATE_BATCH_NAME(const PreparedLighting& lighting,
                                                    IlluminationBatch& batch) {
    using F = KernelLanes;
    for (int first = 0; first < kBatchLanes; first += kKernelWidth) {
        F position[3], normal[3];
        for (int c = 0; c < 3; ++c) {
            std::memcpy(&position[c], batch.positionView[c] + first, sizeof(F));
            std::memcpy(&normal[c], batch.normalView[c] + first, sizeof(F));
        }
        const Vec3Lanes<F> colour = illuminateLanes(lighting, position, normal);
        std::memcpy(batch.colour[0] + first, &colour.x, sizeof(F));
        std::memcpy(batch.colour[1] + first, &colour.y, sizeof(F));
        std::memcpy(batch.colour[2] + first, &colour.z, sizeof(F));
    }
}

__attribute__((flatten)) void ILLUMINATE_STREAM_NAME(const PreparedLighting& lighting,
                                                     const IlluminationStream& stream) {
    using F = KernelLanes;
    const std::uint32_t count = stream.count;
    for (std::uint32_t first = 0; first < count; first += kKernelWidth) {
        const int lanes = static_cast<int>(std::min<std::uint32_t>(kKernelWidth, count - first));
        F position[3], normal[3];
        for (int c = 0; c < 3; ++c) {
            if (lanes == kKernelWidth) {
                std::memcpy(&position[c], stream.positionView[c] + first, sizeof(F));
                std::memcpy(&normal[c], stream.normalView[c] + first, sizeof(F));
                continue;
            }
            // The last, partial vector: its idle lanes repeat the first point (a valid one).
            float p[kKernelWidth], n[kKernelWidth];
            for (int l = 0; l < kKernelWidth; ++l) {
                const std::uint32_t i = first + static_cast<std::uint32_t>(l < lanes ? l : 0);
                p[l] = stream.positionView[c][i];
                n[l] = stream.normalView[c][i];
            }
            std::memcpy(&position[c], p, sizeof(F));
            std::memcpy(&normal[c], n, sizeof(F));
        }
        const Vec3Lanes<F> colour = illuminateLanes(lighting, position, normal);
        float out[3][kKernelWidth];
        std::memcpy(out[0], &colour.x, sizeof(F));
        std::memcpy(out[1], &colour.y, sizeof(F));
        std::memcpy(out[2], &colour.z, sizeof(F));
        float* const r = stream.colour[0];
        float* const g = stream.colour[1];
        float* const b = stream.colour[2];
        for (int l = 0; l < lanes; ++l) {
            const std::uint32_t target = stream.target[first + static_cast<std::uint32_t>(l)];
            r[target] = out[0][l];
            g[target] = out[1][l];
            b[target] = out[2][l];
        }
    }
}

}  // namespace shadelab::detail
