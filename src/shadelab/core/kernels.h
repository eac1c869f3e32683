// The kernel table: every vector kernel the renderer runs, one function pointer each, filled once
// at start-up from the CPU's features and SHADELAB_ISA (cpu_features.h), as Blend2D's function
// table. Callers call through `kernels` and never choose an instruction set themselves.
//
// The table is declared here, in the layer every other includes, with the kernels' types
// declared but not defined, so that raster, shading and render call through it without including
// each other. It is filled in render/kernels.cpp, the one file that sees every layer's kernels.
// The kernels themselves are documented where their types are defined.
#pragma once

#include <cstddef>
#include <cstdint>

namespace shadelab {

struct TriangleSetup;     // raster/triangle_setup.h
struct PixelRect;         // raster/triangle_setup.h
struct TileColourTarget;  // raster/tile_coverage.h
struct TriangleColours;   // raster/tile_coverage.h
struct TriangleVaryings;  // raster/tile_coverage.h
template <int K>
struct TileStreamTarget;            // raster/tile_coverage.h
struct TilePlanes;                  // raster/tile_encode.h
struct PreparedLighting;            // shading/illumination.h
struct IlluminationBatch;           // shading/illumination_batch.h
struct IlluminationStream;          // shading/illumination_batch.h
struct ColouredIlluminationStream;  // shading/illumination_batch.h
struct VertexLanesJob;              // render/vertex_lanes.h
struct GouraudLanesJob;             // render/vertex_lanes.h

// raster/tile_coverage.h
using TileColourFn = std::uint64_t (*)(const TriangleSetup& t, const PixelRect& clipRect,
                                       const TileColourTarget& target,
                                       const TriangleColours& colours);
template <int K, int kNegatedFrom>
using TileVaryingsFn = std::uint64_t (*)(const TriangleSetup& t, const PixelRect& clipRect,
                                         const TileStreamTarget<K>& target,
                                         const TriangleVaryings& varyings);
// raster/tile_encode.h
using TileEncodeFn = void (*)(const TilePlanes& planes, int width, int height,
                              std::uint32_t background, std::uint8_t* bytes, int bytesStride);
// shading/illumination_batch.h
using IlluminateBatchFn = void (*)(const PreparedLighting&, IlluminationBatch&);
using IlluminateStreamFn = void (*)(const PreparedLighting&, const IlluminationStream&);
using IlluminateColouredStreamFn = void (*)(const PreparedLighting&,
                                            const ColouredIlluminationStream&);
// render/vertex_lanes.h
using VertexLanesFn = std::size_t (*)(const VertexLanesJob& job, std::size_t first,
                                      std::size_t end);
using GouraudLanesFn = void (*)(const GouraudLanesJob& job, std::size_t first, std::size_t end);

struct Kernels {
    // Tile coverage (AVX-512 where the CPU has F, BW, DQ and VL, else AVX2, else SSE2).
    TileColourFn tileColour;
    TileVaryingsFn<6, 3> tileVaryingsPositionNormal;        // Phong's layout
    TileVaryingsFn<9, 6> tileVaryingsPositionColourNormal;  // Phong's with vertex colours
    const char* coverageIsa;
    // Tile encoding (AVX2, else SSE2).
    TileEncodeFn tileEncode;
    // The illumination model, the vertex stage and Gouraud's lighting (AVX-512 where the CPU has
    // F, else AVX2, else SSE2).
    IlluminateBatchFn illuminateBatch;
    IlluminateStreamFn illuminateStream;
    IlluminateColouredStreamFn illuminateColouredStream;
    const char* illuminationIsa;
    VertexLanesFn vertexLanes;
    GouraudLanesFn gouraudLanes;
};

// The table for this process: initialised before any other static object of the library
// (init_priority), so that it is ready for every caller.
extern const Kernels kernels;

}  // namespace shadelab
