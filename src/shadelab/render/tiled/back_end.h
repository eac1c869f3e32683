// The tiled pipeline's back end, once for the whole frame: tiles in parallel, each owned by one
// thread, every triangle of the tile in submission order (object by object, range by range)
// through coverage and the depth test against the tile's own depth buffer; each pixel that
// passes is shaded then, as in the reference rasterizer; the finished tile is written out.
//
// The output equals the reference's because each pixel sees the same triangles in the same
// order with the same depth arithmetic, and ends with the colour of the same last depth-passing
// triangle, computed with the same weights. It cannot depend on the thread count because a tile
// is one task.
#pragma once

#include <vector>

#include "shadelab/render/frame_target.h"
#include "shadelab/render/tiled/front_end.h"
#include "shadelab/render/tiled/tile_writer.h"

namespace shadelab::detail {

// What the back end draws of one object: its shader (material) and its front end's output.
template <class Shader>
struct TiledDraw {
    const Shader* shader;
    const TiledWorkspace* workspace;
};

// The back end of a frame: every tile, with every object's triangles in draw order. Instantiated
// in back_end.cpp for the three shaders of shading/shaders.h; back_end_impl.h holds the
// definition for another shader.
template <class Shader>
void drawTiles(const std::vector<TiledDraw<Shader>>& draws, FrameTarget& target,
               const TileOutput& output);

}  // namespace shadelab::detail
