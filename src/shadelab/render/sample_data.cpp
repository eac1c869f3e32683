// The data pass (sample_data.h): the reference pipeline's set-up and rasterizer with a "shader"
// that keeps what the surface is instead of its colour.
#include "shadelab/render/sample_data.h"

#include <algorithm>

#include "shadelab/core/parallel.h"
#include "shadelab/shading/shaders.h"

namespace shadelab::detail {

namespace {

// The eye-space position and normal as varyings (the layout of PhongShader's, lighting
// nothing), for the reference vertex stage and set-up.
struct DataShader {
    static constexpr int kVaryingCount = 6;
    static constexpr VertexStage kVertexStage = VertexStage::PositionAndNormal;
    static constexpr FaceStage kFaceStage = FaceStage::None;
    // (The shaders' interface; this one's pixels go through no back end that reads it.)
    [[maybe_unused]] static constexpr PixelStage kPixelStage = PixelStage::LitInStream;
    void vertex(Vec3 positionView, Vec3 normalView, float* v) const {
        v[0] = positionView.x, v[1] = positionView.y, v[2] = positionView.z;
        v[3] = normalView.x, v[4] = normalView.y, v[5] = normalView.z;
    }
    Vec3 face(Vec3, Vec3, bool) const { return {}; }
};

void drawObject(const SampleDataDraw& object, std::int32_t objectIndex, bool flatNormals,
                bool twoSided, int threads, SampleData& out) {
    constexpr int K = DataShader::kVaryingCount;
    constexpr int kBandRows = 16;
    const DataShader shader{};
    const ShadingMesh& mesh = *object.mesh;
    const FrontEndParams params{object.draw.clipFromView,
                                object.draw.cull,
                                false,
                                out.width,
                                out.height,
                                guardBandPlanes(out.width, out.height)};
    VertexStageOutput vs;
    runVertexStage<false>(mesh, object.draw.viewFromObject, object.draw.clipFromView, shader,
                          params.planes, out.width, out.height, threads, vs);
    const Mat4 normalFromObject = normalMatrix(object.draw.viewFromObject);

    struct DataTriangle {
        TriangleSetup setup;
        float varyings[3][K];
        Vec3 faceNormal;  // unit, eye space, negated where the back face is lit
        bool flip;        // negate the interpolated normal
    };
    std::vector<DataTriangle> triangles;
    SetupCounters counters;
    setUpTriangles<false>(
        mesh, vs, shader, normalFromObject, params, 0, mesh.triangles.size(), counters,
        [&](const SetTriangle& t) {
            DataTriangle d;
            d.setup = *t.setup;
            d.flip = t.backFace && twoSided;
            Vec3 n =
                normalizeForShading(transformDirection(normalFromObject, mesh.faceNormals[t.face]));
            d.faceNormal = d.flip ? -n : n;
            for (int k = 0; k < 3; ++k)
                for (int v = 0; v < K; ++v)
                    d.varyings[k][v] =
                        t.fan ? t.fan[k]->varyings[v] : vs.varyings[t.vertexIds[k] * K + v];
            triangles.push_back(d);
        });

    const int bandCount = (out.height + kBandRows - 1) / kBandRows;
    parallelFor(bandCount, threads, [&](int band) {
        const PixelRect rows{0, band * kBandRows, out.width,
                             std::min(out.height, (band + 1) * kBandRows)};
        for (const DataTriangle& d : triangles) {
            if (d.setup.bounds.y1 <= rows.y0 || d.setup.bounds.y0 >= rows.y1) continue;
            rasterizeTriangle(
                d.setup, rows, out.depth, WeightMode::Perspective,
                [&](int x, int y, const float w[3]) {
                    float v[K];
                    for (int i = 0; i < K; ++i)
                        v[i] = w[0] * d.varyings[0][i] + w[1] * d.varyings[1][i] +
                               w[2] * d.varyings[2][i];
                    const std::size_t sample = static_cast<std::size_t>(y) * out.width + x;
                    out.object[sample] = objectIndex;
                    out.positionView[sample] = {v[0], v[1], v[2]};
                    Vec3 n = normalizeForShading(Vec3{v[3], v[4], v[5]});
                    out.normalView[sample] = flatNormals ? d.faceNormal : d.flip ? -n : n;
                });
        }
    });
}

}  // namespace

void drawSampleData(const std::vector<SampleDataDraw>& draws, int width, int height,
                    bool flatNormals, bool twoSided, int threads, SampleData& out) {
    out.width = out.depth.width = width;
    out.height = out.depth.height = height;
    const std::size_t n = static_cast<std::size_t>(width) * height;
    out.object.assign(n, -1);
    out.positionView.assign(n, Vec3{});
    out.normalView.assign(n, Vec3{});
    out.depth.depth.assign(n, 1.0f);
    for (std::size_t i = 0; i < draws.size(); ++i)
        drawObject(draws[i], static_cast<std::int32_t>(i), flatNormals, twoSided, threads, out);
}

}  // namespace shadelab::detail
