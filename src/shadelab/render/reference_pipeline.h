// The reference pipeline: simple and exact, the yardstick for the tiled one. Triangles are set
// up in batches; each batch is rasterized by bands of rows, every band drawing every triangle of
// the batch in order, and every depth-passing pixel is shaded at once.
#pragma once

#include "shadelab/render/frame_target.h"

namespace shadelab::detail {

template <class Shader>
void drawMeshReference(const ShadingMesh& mesh, const DrawParams& draw, const Shader& shader,
                       FrameTarget& target) {
    constexpr int K = Shader::kVaryingCount;
    constexpr std::size_t kTriangleBatch = 1 << 15;  // bounds the memory of a frame
    constexpr std::size_t kSetupRange = 2048;
    constexpr int kBandRows = 16;

    const FrontEndParams params{
        draw.clipFromView, draw.cull,     draw.screenSpaceVaryings,
        target.width,      target.height, guardBandPlanes(target.width, target.height)};
    VertexStageOutput vs;
    runVertexStage<false>(mesh, draw.viewFromObject, draw.clipFromView, shader, params.planes,
                          target.width, target.height, target.threads, vs);
    const Mat4 normalFromObject = normalMatrix(draw.viewFromObject);

    struct DrawTriangle {
        TriangleSetup setup;
        float varyings[3][K > 0 ? K : 1];
        Vec3 faceColour;
        bool backFace;
    };

    const std::size_t triangleCount = mesh.triangles.size();
    const int bandCount = (target.height + kBandRows - 1) / kBandRows;
    for (std::size_t batchBegin = 0; batchBegin < triangleCount; batchBegin += kTriangleBatch) {
        std::size_t batchEnd = std::min(triangleCount, batchBegin + kTriangleBatch);
        int ranges = static_cast<int>((batchEnd - batchBegin + kSetupRange - 1) / kSetupRange);
        std::vector<std::vector<DrawTriangle>> drawn(ranges);
        std::vector<SetupCounters> counters(ranges);
        parallelFor(ranges, target.threads, [&](int r) {
            std::size_t begin = batchBegin + r * kSetupRange;
            drawn[r].reserve(kSetupRange);
            setUpTriangles(
                mesh, vs, shader, normalFromObject, params, begin,
                std::min(batchEnd, begin + kSetupRange), counters[r], [&](const SetTriangle& t) {
                    DrawTriangle d;
                    d.setup = *t.setup;
                    d.faceColour = t.faceColour;
                    d.backFace = t.backFace;
                    for (int k = 0; k < 3; ++k)
                        for (int v = 0; v < K; ++v)
                            d.varyings[k][v] =
                                t.fan ? t.fan[k]->varyings[v] : vs.varyings[t.vertexIds[k] * K + v];
                    drawn[r].push_back(d);
                });
        });
        for (const SetupCounters& c : counters) target.addCounters(c);
        for (const std::vector<DrawTriangle>& range : drawn)
            target.stats.trianglesBinned += range.size();

        std::vector<std::uint64_t> shadedPerBand(bandCount, 0);
        parallelFor(bandCount, target.threads, [&](int band) {
            PixelRect rows{0, band * kBandRows, target.width,
                           std::min(target.height, (band + 1) * kBandRows)};
            std::uint64_t shaded = 0;
            for (const std::vector<DrawTriangle>& range : drawn)
                for (const DrawTriangle& d : range) {
                    if (d.setup.bounds.y1 <= rows.y0 || d.setup.bounds.y0 >= rows.y1) continue;
                    shaded += rasterizeTriangle(
                        d.setup, rows, target.depth, target.weights,
                        [&](int x, int y, const float w[3]) {
                            float interpolated[K > 0 ? K : 1];
                            for (int v = 0; v < K; ++v)
                                interpolated[v] = w[0] * d.varyings[0][v] +
                                                  w[1] * d.varyings[1][v] + w[2] * d.varyings[2][v];
                            target.colour[static_cast<std::size_t>(y) * target.width + x] =
                                shader.pixel(interpolated, d.faceColour, d.backFace);
                        });
                }
            shadedPerBand[band] = shaded;
        });
        for (std::uint64_t s : shadedPerBand) {
            target.stats.pixelsShaded += s;
            target.stats.pixelsCovered += s;
        }
    }
}

}  // namespace shadelab::detail
