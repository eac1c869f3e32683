// The tiled front and back ends for the shaders of meshes with colours (coloured_shaders.h).
#include "shadelab/render/tiled/back_end_impl.h"
#include "shadelab/render/tiled/front_end_impl.h"
#include "shadelab/shading/coloured_shaders.h"

namespace shadelab::detail {

template void prepareMeshTiled<ColouredFlatShader>(const ShadingMesh&, const DrawParams&,
                                                   const ColouredFlatShader&, FrameTarget&,
                                                   TiledWorkspace&);
template void prepareMeshTiled<ColouredGouraudShader>(const ShadingMesh&, const DrawParams&,
                                                      const ColouredGouraudShader&, FrameTarget&,
                                                      TiledWorkspace&);
template void prepareMeshTiled<ColouredPhongShader>(const ShadingMesh&, const DrawParams&,
                                                    const ColouredPhongShader&, FrameTarget&,
                                                    TiledWorkspace&);
template void drawTiles<ColouredFlatShader>(const std::vector<TiledDraw<ColouredFlatShader>>&,
                                            FrameTarget&, const TileOutput&);
template void drawTiles<ColouredGouraudShader>(const std::vector<TiledDraw<ColouredGouraudShader>>&,
                                               FrameTarget&, const TileOutput&);
template void drawTiles<ColouredPhongShader>(const std::vector<TiledDraw<ColouredPhongShader>>&,
                                             FrameTarget&, const TileOutput&);

}  // namespace shadelab::detail
