// The tiled pipeline's vertex stage, several vertices at a time: four with SSE2, the baseline of
// every x86-64, eight with AVX2 or sixteen with AVX-512, chosen at run time (vertex_lanes_kernel.h,
// compiled once per instruction set). Per lane the same operations in the same order as the scalar
// vertex stage of geometry_stage.h (Mat4 * Vec4 as vec_math.h writes it, outcode, project,
// snapVertex, and for Phong normalizeForShading of the normal), so the same bits.
#pragma once

#include <cstddef>
#include <cstdint>

#include "shadelab/core/kernels.h"
#include "shadelab/core/vec_math.h"
#include "shadelab/raster/clipper.h"
#include "shadelab/raster/triangle_setup.h"

namespace shadelab {

struct PreparedLighting;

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

// VertexLanesFn (core/kernels.h): runs vertices [first, end) a vector at a time and returns the
// first it did not run: end less the vertices of a last, partial vector, or the first vector
// with a lane not finite in clip space (the scalar loop handles those).

// The vertices of one flag of GouraudLanesJob::usedBlocks: a whole number of steps of
// gouraudLanes with any number of lanes.
constexpr std::size_t kGouraudBlock = 32;

// Gouraud's vertex colours, lit after set-up for the vertices its surviving triangles use: in
// blocks of kGouraudBlock vertices, skipped where no vertex of the block is used, else lit whole
// (the colours of their unused vertices are never read). Per vertex the same bits as
// GouraudShader::vertex: the model on normalizeForShading of the eye-space normal, and for the
// back colour on that of its negation, at the eye-space position transformPoint gives.
struct GouraudLanesJob {
    const Vec3* positions;  // object space, as the normals
    const Vec3* normals;
    Mat4 viewFromObject, normalFromObject;
    const PreparedLighting* lighting;
    bool backColours;  // light the back colour (two-sided, back faces not culled), else copy
    const std::uint8_t* usedBlocks;  // non-zero where a vertex of the block is used
    float* varyings;                 // six a vertex: the front colour, then the back colour
};

// GouraudLanesFn (core/kernels.h): lights the used blocks of [first, end) (first a multiple of
// kGouraudBlock). kernels.vertexLanes and kernels.gouraudLanes are those for this CPU.

namespace detail {
std::size_t vertexLanesSse2(const VertexLanesJob&, std::size_t, std::size_t);
std::size_t vertexLanesAvx2(const VertexLanesJob&, std::size_t, std::size_t);
void gouraudLanesSse2(const GouraudLanesJob&, std::size_t, std::size_t);
void gouraudLanesAvx2(const GouraudLanesJob&, std::size_t, std::size_t);
std::size_t vertexLanesAvx512(const VertexLanesJob&, std::size_t, std::size_t);
void gouraudLanesAvx512(const GouraudLanesJob&, std::size_t, std::size_t);
}  // namespace detail

}  // namespace shadelab
