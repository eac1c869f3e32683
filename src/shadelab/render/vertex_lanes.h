// The tiled pipeline's vertex stage, several vertices at a time: four with SSE2, the baseline of
// every x86-64, or eight with AVX2, chosen at run time (vertex_lanes_kernel.h, compiled once per
// instruction set). Per lane the same operations in the same order as the scalar vertex stage of
// geometry_stage.h (Mat4 * Vec4 as vec_math.h writes it, outcode, project, snapVertex, and for
// Phong normalizeForShading of the normal), so the same bits.
#pragma once

#include <cstddef>
#include <cstdint>

#include "shadelab/core/vec_math.h"
#include "shadelab/raster/clipper.h"
#include "shadelab/raster/triangle_setup.h"

namespace shadelab {

// What the vertex stage reads and writes, one entry per vertex.
struct VertexLanesJob {
    const Vec3* positions;
    const Vec3* normals;  // read only for phongVaryings
    Mat4 viewFromObject, clipFromView, normalFromObject;
    ClipPlanes planes;
    int width = 0, height = 0;
    std::uint8_t* outcodes;
    FixedVertex* screen;   // written for every vertex, valid where the outcode is 0
    Vec3* positionsView;   // eye-space positions, or null
    float* phongVaryings;  // PhongShader::vertex's six floats (eye position, unit normal), or null
};

// Runs vertices [first, end) a vector at a time and returns the first it did not run: end less
// the vertices of a last, partial vector, or the first vector with a lane not finite in clip
// space (the scalar loop handles those).
using VertexLanesFn = std::size_t (*)(const VertexLanesJob& job, std::size_t first,
                                      std::size_t end);

// The implementation for this CPU (AVX2 or SSE2; SHADELAB_ISA=sse2 forces the portable one).
VertexLanesFn vertexLanesForThisCpu();

namespace detail {
std::size_t vertexLanesSse2(const VertexLanesJob&, std::size_t, std::size_t);
std::size_t vertexLanesAvx2(const VertexLanesJob&, std::size_t, std::size_t);
}  // namespace detail

}  // namespace shadelab
