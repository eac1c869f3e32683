// The tiled back end for the three shaders (back_end_impl.h).
#include "shadelab/render/tiled/back_end_impl.h"

namespace shadelab::detail {

template void drawTiles<FlatShader>(const std::vector<TiledDraw<FlatShader>>&, FrameTarget&,
                                    const TileOutput&);
template void drawTiles<GouraudShader>(const std::vector<TiledDraw<GouraudShader>>&, FrameTarget&,
                                       const TileOutput&);
template void drawTiles<PhongShader>(const std::vector<TiledDraw<PhongShader>>&, FrameTarget&,
                                     const TileOutput&);

}  // namespace shadelab::detail
