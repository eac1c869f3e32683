// Data images from the data pass (data_images.h).
#include "shadelab/render/data_images.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "shadelab/render/sample_data.h"

namespace shadelab::detail {

void dataImagesFromSamples(const SampleData& samples, int ssaa, DataImages& out) {
    out.width = samples.width / ssaa;
    out.height = samples.height / ssaa;
    const std::size_t n = static_cast<std::size_t>(out.width) * out.height;
    out.depth.assign(n, std::numeric_limits<float>::infinity());
    out.normal.assign(n, Vec3{});
    out.objectId.assign(n, -1);
    // The samples of a pixel by their distance from its centre, in doubled sample units (exact
    // integers), row order among equals (a stable sort).
    std::vector<int> order(static_cast<std::size_t>(ssaa * ssaa));
    std::iota(order.begin(), order.end(), 0);
    auto distance = [ssaa](int s) {
        int dx = 2 * (s % ssaa) + 1 - ssaa, dy = 2 * (s / ssaa) + 1 - ssaa;
        return dx * dx + dy * dy;
    };
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return distance(a) < distance(b); });
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            for (int s : order) {
                const std::size_t sample =
                    static_cast<std::size_t>(y * ssaa + s / ssaa) * samples.width +
                    static_cast<std::size_t>(x * ssaa + s % ssaa);
                if (!samples.covered(sample)) continue;
                const std::size_t pixel = static_cast<std::size_t>(y) * out.width + x;
                out.depth[pixel] = -samples.positionView[sample].z;
                out.normal[pixel] = samples.normalView[sample];
                out.objectId[pixel] = samples.object[sample];
                break;
            }
        }
}

}  // namespace shadelab::detail
