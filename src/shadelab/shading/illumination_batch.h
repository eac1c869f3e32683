// The illumination model for eight points at once, on the widest vector unit the CPU has
// (chosen once at start-up: AVX2, or the portable SSE2 build of the same code). Bit for bit equal
// to evaluateIllumination on each point, since both are one template (illumination.h).
#pragma once

#include "shadelab/shading/illumination.h"

namespace shadelab {

constexpr int kBatchLanes = 8;

// Eight points in structure-of-arrays form: positions and unnormalised normals in eye space.
struct IlluminationBatch {
    alignas(32) float positionView[3][kBatchLanes];
    alignas(32) float normalView[3][kBatchLanes];  // normalised here, as PhongShader does
    alignas(32) float colour[3][kBatchLanes];      // out
};

using IlluminateBatchFn = void (*)(const LightingSetup&, const Material&, IlluminationBatch&);

// The implementation for this CPU.
IlluminateBatchFn illuminateBatchForThisCpu();
// The name of the instruction set it uses ("avx2" or "sse2").
const char* illuminationBatchIsa();

namespace detail {
void illuminateBatchSse2(const LightingSetup&, const Material&, IlluminationBatch&);
void illuminateBatchAvx2(const LightingSetup&, const Material&, IlluminationBatch&);
}  // namespace detail

}  // namespace shadelab
