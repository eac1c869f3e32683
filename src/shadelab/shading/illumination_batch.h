// The illumination model for many points at once, on the widest vector unit the CPU has
// (chosen once at start-up: AVX-512 where the CPU has it, else AVX2, else the portable SSE2 build
// of the same code): a batch of sixteen points (flat shading's faces), or a stream of any length
// lit where it lies (Phong's pixels), both evaluated several vectors at a time
// (evaluateIlluminationGroups). Bit for bit equal to evaluateIllumination on each point, since both
// are one template (illumination.h).
#pragma once

#include <cstdint>

#include "shadelab/core/kernels.h"
#include "shadelab/shading/illumination.h"

namespace shadelab {

constexpr int kBatchLanes = 16;

// The input rows are twice as long as a batch, so that a run of up to kBatchLanes pixels can be
// stored whole (fixed-size vector stores) from any free lane on; only the first kBatchLanes count.
constexpr int kBatchRow = 2 * kBatchLanes;

// kBatchLanes points in structure-of-arrays form: positions and unnormalised normals in eye space.
struct IlluminationBatch {
    alignas(64) float positionView[3][kBatchRow];
    alignas(64) float normalView[3][kBatchRow];  // normalised here, as PhongShader does
    alignas(64) float colour[3][kBatchLanes];    // out
};

// A run of points lit where they lie, in structure-of-arrays form (as IlluminationBatch, with no
// copy into one), each colour stored at its own index: colour[c][target[i]] for i in [0, count),
// in that order, so that a later point for the same target wins. Phong's per-tile pixel stream.
struct IlluminationStream {
    const float* positionView[3];
    const float* normalView[3];  // unnormalised, as IlluminationBatch's
    const std::uint32_t* target;
    std::uint32_t count;
    float* colour[3];
};

// The kernels' types are IlluminateBatchFn and IlluminateStreamFn (core/kernels.h); those for this
// CPU are kernels.illuminateBatch and kernels.illuminateStream, and the name of their
// instruction set ("avx512", "avx2" or "sse2") is:
const char* illuminationBatchIsa();

// The same with the object colour per point (coloured_shaders.h's Phong): planes 0-2 the
// position, 3-5 the object colour O_d, 6-8 the unnormalised normal; lit with
// evaluateIlluminationGroups' kObjectColour, prepared having O_d = 1 and no emission.
struct ColouredIlluminationStream {
    const float* planes[9];
    const std::uint32_t* target;
    std::uint32_t count;
    float* colour[3];
    Vec3 emission;
};

namespace detail {
void illuminateColouredStreamSse2(const PreparedLighting&, const ColouredIlluminationStream&);
void illuminateColouredStreamAvx2(const PreparedLighting&, const ColouredIlluminationStream&);
void illuminateColouredStreamAvx512(const PreparedLighting&, const ColouredIlluminationStream&);
void illuminateBatchSse2(const PreparedLighting&, IlluminationBatch&);
void illuminateBatchAvx2(const PreparedLighting&, IlluminationBatch&);
void illuminateBatchAvx512(const PreparedLighting&, IlluminationBatch&);
void illuminateStreamSse2(const PreparedLighting&, const IlluminationStream&);
void illuminateStreamAvx2(const PreparedLighting&, const IlluminationStream&);
void illuminateStreamAvx512(const PreparedLighting&, const IlluminationStream&);
}  // namespace detail

}  // namespace shadelab
