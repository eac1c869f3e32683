// The tiled front end for the three shaders (front_end_impl.h).
#include "shadelab/render/tiled/front_end_impl.h"

namespace shadelab::detail {

template void prepareMeshTiled<FlatShader>(const ShadingMesh&, const DrawParams&, const FlatShader&,
                                           FrameTarget&, TiledWorkspace&);
template void prepareMeshTiled<GouraudShader>(const ShadingMesh&, const DrawParams&,
                                              const GouraudShader&, FrameTarget&, TiledWorkspace&);
template void prepareMeshTiled<PhongShader>(const ShadingMesh&, const DrawParams&,
                                            const PhongShader&, FrameTarget&, TiledWorkspace&);

}  // namespace shadelab::detail
