// The body of the illumination kernels, included by one source file per instruction set (each
// compiled with its own flags): the batch of kBatchLanes points under the name
// ILLUMINATE_BATCH_NAME, the stream under ILLUMINATE_STREAM_NAME, the stream with an object
// colour per point under ILLUMINATE_COLOURED_STREAM_NAME.
#include <algorithm>
#include <cstring>
#include <type_traits>

#include "shadelab/shading/illumination_batch.h"

namespace shadelab::detail {

// flatten: everything the kernel calls is inlined into it, so this file emits no out-of-line
// copy of a shared inline function built with its instruction set (which the linker could then
// pick for every caller, breaking CPUs without it). The build checks that (nm, see CMake).
// ILLUMINATE_BATCH_LANES: the vector width the file evaluates the model in: one register, 16
// with AVX-512, 8 with AVX2, 4 with SSE2 (GCC lowers vectors wider than the unit badly, the
// comparisons one lane at a time).
#if ILLUMINATE_BATCH_LANES == 16
using KernelLanes = simd::Float16;
#elif ILLUMINATE_BATCH_LANES == 8
using KernelLanes = simd::Float8;
#else
using KernelLanes = simd::Float4;
#endif
constexpr int kKernelWidth = sizeof(KernelLanes) / sizeof(float);

// G vectors of points, loaded by load(g, plane) (planes 0-2 the position, 3-5 the unnormalised
// normal): the model on normalizeOrZero of the normals, as PhongShader::pixel does.
template <int G, class Load>
__attribute__((always_inline)) inline void illuminateGroups(const PreparedLighting& lighting,
                                                            const Load& load,
                                                            Vec3Lanes<KernelLanes> (&colour)[G]) {
    Vec3Lanes<KernelLanes> position[G], normal[G];
    for (int g = 0; g < G; ++g) {
        position[g] = {load(g, 0), load(g, 1), load(g, 2)};
        normal[g] =
            normalizeOrZeroLanes(Vec3Lanes<KernelLanes>{load(g, 3), load(g, 4), load(g, 5)});
    }
    evaluateIlluminationGroups<KernelLanes, G>(lighting, position, normal, colour);
}

__attribute__((flatten)) void ILLUMINATE_BATCH_NAME(const PreparedLighting& lighting,
                                                    IlluminationBatch& batch) {
    using F = KernelLanes;
    constexpr int G = kBatchLanes / kKernelWidth;
    Vec3Lanes<F> colour[G];
    illuminateGroups<G>(
        lighting,
        [&](int g, int plane) {
            F v;
            std::memcpy(&v,
                        (plane < 3 ? batch.positionView[plane] : batch.normalView[plane - 3]) +
                            g * kKernelWidth,
                        sizeof v);
            return v;
        },
        colour);
    for (int g = 0; g < G; ++g) {
        std::memcpy(batch.colour[0] + g * kKernelWidth, &colour[g].x, sizeof(F));
        std::memcpy(batch.colour[1] + g * kKernelWidth, &colour[g].y, sizeof(F));
        std::memcpy(batch.colour[2] + g * kKernelWidth, &colour[g].z, sizeof(F));
    }
}

// The stream in chunks of kStreamGroups vectors, then what remains in one chunk of half as many
// and a vector at a time (the last one padded). Four vectors of sixteen lanes, as many points as
// eight of eight: more would only add register pressure.
constexpr int kStreamGroups = ILLUMINATE_BATCH_LANES == 16 ? 4 : 8;

__attribute__((flatten)) void ILLUMINATE_STREAM_NAME(const PreparedLighting& lighting,
                                                     const IlluminationStream& stream) {
    using F = KernelLanes;
    using I = simd::IntOf<F>;
    const std::uint32_t count = stream.count;
    const float* const planes[6] = {stream.positionView[0], stream.positionView[1],
                                    stream.positionView[2], stream.normalView[0],
                                    stream.normalView[1],   stream.normalView[2]};
    float* const out[3] = {stream.colour[0], stream.colour[1], stream.colour[2]};
    I laneIndex;
    for (int l = 0; l < kKernelWidth; ++l) laneIndex[l] = l;
    // Lights G vectors from first, of which the last has `lanes` points.
    auto lightChunk = [&](auto groupCount, std::uint32_t first, int lanes) {
        constexpr int G = decltype(groupCount)::value;
        Vec3Lanes<F> colour[G];
        illuminateGroups<G>(
            lighting,
            [&](int g, int plane) {
                const std::uint32_t at = first + static_cast<std::uint32_t>(g * kKernelWidth);
                F v;
                if (g < G - 1 || lanes == kKernelWidth) {
                    std::memcpy(&v, planes[plane] + at, sizeof v);
                    return v;
                }
                // The last, partial vector: its idle lanes repeat its first point (a valid one).
                for (int l = 0; l < kKernelWidth; ++l)
                    v[l] = planes[plane][at + static_cast<std::uint32_t>(l < lanes ? l : 0)];
                return v;
            },
            colour);
        for (int g = 0; g < G; ++g) {
            const std::uint32_t at = first + static_cast<std::uint32_t>(g * kKernelWidth);
            const F channel[3] = {colour[g].x, colour[g].y, colour[g].z};
            const int used = g < G - 1 ? kKernelWidth : lanes;
            if (used == kKernelWidth) {
                // A run of consecutive pixels (a row of a large triangle): stored whole.
                I targets;
                std::memcpy(&targets, stream.target + at, sizeof targets);
                const I run = targets == (laneIndex + static_cast<std::int32_t>(targets[0]));
                bool consecutive = true;
                for (int l = 0; l < kKernelWidth; ++l) consecutive = consecutive && run[l] != 0;
                if (consecutive) {
                    for (int c = 0; c < 3; ++c)
                        std::memcpy(out[c] + targets[0], &channel[c], sizeof(F));
                    continue;
                }
            }
            for (int l = 0; l < used; ++l) {
                const std::uint32_t target = stream.target[at + static_cast<std::uint32_t>(l)];
                for (int c = 0; c < 3; ++c) out[c][target] = channel[c][l];
            }
        }
    };
    constexpr std::uint32_t kChunk = kStreamGroups * kKernelWidth;
    std::uint32_t first = 0;
    for (; first + kChunk <= count; first += kChunk)
        lightChunk(std::integral_constant<int, kStreamGroups>{}, first, kKernelWidth);
    // A single vector's chain of dependent operations leaves the CPU idle most of the time.
    constexpr int kHalf = kStreamGroups / 2;
    if (count - first > (kHalf - 1) * kKernelWidth) {
        lightChunk(std::integral_constant<int, kHalf>{}, first,
                   static_cast<int>(std::min<std::uint32_t>(
                       kKernelWidth, count - first - (kHalf - 1) * kKernelWidth)));
        first += kHalf * kKernelWidth;
    }
    for (; first < count; first += kKernelWidth)
        lightChunk(std::integral_constant<int, 1>{}, first,
                   static_cast<int>(std::min<std::uint32_t>(kKernelWidth, count - first)));
}

// One vector at a time (the last one padded with its first point): meshes with colours are the
// uncommon case, and this keeps their pixels in the vector unit without the chunking above.
__attribute__((flatten)) void ILLUMINATE_COLOURED_STREAM_NAME(
    const PreparedLighting& lighting, const ColouredIlluminationStream& stream) {
    using F = KernelLanes;
    const std::uint32_t count = stream.count;
    for (std::uint32_t first = 0; first < count; first += kKernelWidth) {
        const int lanes = static_cast<int>(std::min<std::uint32_t>(kKernelWidth, count - first));
        F v[9];
        for (int plane = 0; plane < 9; ++plane) {
            if (lanes == kKernelWidth) {
                std::memcpy(&v[plane], stream.planes[plane] + first, sizeof(F));
                continue;
            }
            for (int l = 0; l < kKernelWidth; ++l)
                v[plane][l] =
                    stream.planes[plane][first + static_cast<std::uint32_t>(l < lanes ? l : 0)];
        }
        const Vec3Lanes<F> position[1] = {{v[0], v[1], v[2]}};
        const Vec3Lanes<F> objectColour[1] = {{v[3], v[4], v[5]}};
        const Vec3Lanes<F> normal[1] = {normalizeOrZeroLanes(Vec3Lanes<F>{v[6], v[7], v[8]})};
        Vec3Lanes<F> colour[1];
        evaluateIlluminationGroups<F, 1, true>(lighting, position, normal, colour, objectColour,
                                               stream.emission);
        for (int l = 0; l < lanes; ++l) {
            const std::uint32_t target = stream.target[first + static_cast<std::uint32_t>(l)];
            stream.colour[0][target] = colour[0].x[l];
            stream.colour[1][target] = colour[0].y[l];
            stream.colour[2][target] = colour[0].z[l];
        }
    }
}

}  // namespace shadelab::detail
