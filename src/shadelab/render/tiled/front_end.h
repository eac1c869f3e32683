// The tiled pipeline's front end, per object: its vertex stage, then triangle ranges set up in
// parallel (geometry_stage.h), each range binning its triangles into the tiles they touch.
#pragma once

#include <cstdint>
#include <vector>

#include "shadelab/core/huge_page_allocator.h"
#include "shadelab/render/frame_target.h"
#include "shadelab/render/geometry_stage.h"
#include "shadelab/render/tiled/bins.h"
#include "shadelab/render/tiled/triangle_store.h"

namespace shadelab::detail {

// Per-object memory the tiled pipeline keeps from frame to frame, so that a second frame of the
// same scene touches no new pages.
struct TiledWorkspace {
    VertexStageOutput vertices;
    // Gouraud: blocks of kGouraudBlock vertices of which a triangle that survived set-up uses one
    HugeVector<std::uint8_t> usedBlocks;
    TriangleStore triangles;
    std::vector<BinnedRange> ranges;
};

// The front end of one object: its vertex stage, set-up and bins, into workspace. Instantiated
// in front_end.cpp for the three shaders of shading/shaders.h; front_end_impl.h holds the
// definition for another shader.
template <class Shader>
void prepareMeshTiled(const ShadingMesh& mesh, const DrawParams& draw, const Shader& shader,
                      FrameTarget& target, TiledWorkspace& workspace);

}  // namespace shadelab::detail
