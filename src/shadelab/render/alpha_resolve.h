// The resolve of a frame with an alpha channel (a background opacity below 1): the colour and
// opacity of each pixel from its ssaa x ssaa samples and which of them a surface covers.
#pragma once

#include "shadelab/core/huge_page_allocator.h"
#include "shadelab/image/image.h"
#include "shadelab/render/sample_data.h"

namespace shadelab::detail {

// Writes image's RGB and alpha (straight, not premultiplied) from the linear colour samples
// (covered ones clamped to [0, 1] as the opaque resolve does). With c the fraction of the pixel's
// samples covered and A the background's opacity:
//   alpha = c + (1 - c) A            (the surface over the background, "over")
//   colour = (sum of covered samples / n + (1 - c) A background) / alpha
// so a pixel wholly covered has its surface's colour and alpha 1, an uncovered one the
// background's colour and alpha A, and an edge pixel of a transparent background (A = 0) the mean
// colour of its covered samples with alpha c. Where alpha is 0 the colour is the background's.
// The colour is encoded as the opaque resolve encodes it (sRGB or linear); alpha is linear.
void resolveWithAlpha(const HugeVector<Vec3>& colour, const SampleData& samples, int ssaa,
                      Vec3 background, float backgroundAlpha, bool srgb, int threads, Image& image);

}  // namespace shadelab::detail
