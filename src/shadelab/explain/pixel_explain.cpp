// explainPixel: the pixel's samples drawn again as the reference pipeline draws them.
#include "shadelab/explain/pixel_explain.h"

#include "shadelab/core/error.h"

namespace shadelab {

// The first commit of the layer: its API, so that the front ends build against it.
PixelExplanation explainPixel(const Scene&, const std::vector<TriangleMesh>&, int, int) {
    throw Error(ErrorKind::Usage, "explain: not built yet");
}

}  // namespace shadelab
