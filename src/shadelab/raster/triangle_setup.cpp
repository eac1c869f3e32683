// Fixed-point snapping, orientation and bounds (see triangle_setup.h).
#include "shadelab/raster/triangle_setup.h"

namespace shadelab {

bool setupTriangle(const RasterVertex in[3], const PixelRect& viewport, TriangleSetup& out) {
    FixedVertex fixed[3] = {snapVertex(in[0]), snapVertex(in[1]), snapVertex(in[2])};
    return setupTriangle(fixed, viewport, out);
}

bool setupTriangle(const FixedVertex in[3], const PixelRect& viewport, TriangleSetup& out) {
    return setupTriangleWithArea(in[0], in[1], in[2], doubledSignedArea(in[0], in[1], in[2]),
                                 viewport, out);
}

}  // namespace shadelab
