// The resolve with an alpha channel (alpha_resolve.h).
#include "shadelab/render/alpha_resolve.h"

#include <algorithm>

#include "shadelab/core/colour.h"
#include "shadelab/core/parallel.h"

namespace shadelab::detail {

void resolveWithAlpha(const HugeVector<Vec3>& colour, const SampleData& samples, int ssaa,
                      Vec3 background, float backgroundAlpha, bool srgb, int threads,
                      Image& image) {
    image.alpha.resize(static_cast<std::size_t>(image.width) * image.height);
    const float sampleWeight = 1.0f / static_cast<float>(ssaa * ssaa);
    const int width = samples.width;
    parallelFor(image.height, threads, [&](int y) {
        for (int x = 0; x < image.width; ++x) {
            Vec3 sum{};
            int covered = 0;
            for (int sy = 0; sy < ssaa; ++sy)
                for (int sx = 0; sx < ssaa; ++sx) {
                    const std::size_t s =
                        static_cast<std::size_t>(y * ssaa + sy) * width + x * ssaa + sx;
                    if (!samples.covered(s)) continue;
                    const Vec3 c = colour[s];
                    sum += Vec3{std::clamp(c.x, 0.0f, 1.0f), std::clamp(c.y, 0.0f, 1.0f),
                                std::clamp(c.z, 0.0f, 1.0f)};
                    ++covered;
                }
            const float coverage = static_cast<float>(covered) * sampleWeight;
            const float uncovered = (1.0f - coverage) * backgroundAlpha;
            const float alpha = coverage + uncovered;
            const Vec3 straight =
                alpha > 0.0f ? (sum * sampleWeight + background * uncovered) * (1.0f / alpha)
                             : background;
            encodePixel(straight.x, straight.y, straight.z, srgb, image.at(x, y));
            image.alpha[static_cast<std::size_t>(y) * image.width + x] = quantize(alpha);
        }
    });
}

}  // namespace shadelab::detail
