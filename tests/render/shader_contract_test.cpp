// The shader contract (shading/shaders.h) is all the tiled pipeline needs: shaders defined here
// only, one for each kind of pixel stage, drawn by the tiled pipeline and by the reference one,
// give the same samples, and the samples a normal visualisation should.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "shadelab/mesh/normals.h"
#include "shadelab/render/reference_pipeline.h"
#include "shadelab/render/tiled/back_end_impl.h"
#include "shadelab/render/tiled/front_end_impl.h"
#include "shadelab/shading/shaders.h"
#include "support/test_meshes.h"

namespace shadelab {
namespace {

// n in [-1, 1]^3 as a colour in [0, 1]^3.
Vec3 colourOf(Vec3 n) { return n * 0.5f + Vec3{0.5f, 0.5f, 0.5f}; }

// Interpolated colour: the unit eye-space vertex normal as a colour, made in the vertex stage,
// three varyings (ColourVaryings, vertex() run vertex by vertex).
struct VertexNormalShader {
    static constexpr int kVaryingCount = 3;
    static constexpr VertexStage kVertexStage = VertexStage::PerVertex;
    static constexpr FaceStage kFaceStage = FaceStage::None;
    static constexpr PixelStage kPixelStage = PixelStage::ColourVaryings;
    void vertex(Vec3, Vec3 normalView, float* v) const {
        const Vec3 c = colourOf(normalView);
        v[0] = c.x, v[1] = c.y, v[2] = c.z;
    }
    Vec3 face(Vec3, Vec3, bool) const { return {}; }
    Vec3 pixel(const float* v, Vec3, bool) const { return {v[0], v[1], v[2]}; }
    static int colourVaryingOffset(bool) { return 0; }
};

// Face colour: the face normal as a colour, towards the viewer on a back face (PerTriangle).
struct FaceNormalShader {
    static constexpr int kVaryingCount = 0;
    static constexpr VertexStage kVertexStage = VertexStage::PositionOnly;
    static constexpr FaceStage kFaceStage = FaceStage::PerTriangle;
    static constexpr PixelStage kPixelStage = PixelStage::FaceColour;
    void vertex(Vec3, Vec3, float*) const {}
    Vec3 face(Vec3, Vec3 faceNormalView, bool backFace) const {
        return colourOf(backFace ? -faceNormalView : faceNormalView);
    }
    Vec3 pixel(const float*, Vec3 faceColour, bool) const { return faceColour; }
};

// Lit in the stream: the interpolated normal, renormalised per pixel (not a linear function of
// the varyings, so it cannot be interpolated as a colour), with the position carried along as
// Phong's is.
struct PixelNormalShader {
    static constexpr int kVaryingCount = 6;
    static constexpr VertexStage kVertexStage = VertexStage::PerVertex;
    static constexpr FaceStage kFaceStage = FaceStage::None;
    static constexpr PixelStage kPixelStage = PixelStage::LitInStream;
    void vertex(Vec3 positionView, Vec3 normalView, float* v) const {
        v[0] = positionView.x, v[1] = positionView.y, v[2] = positionView.z;
        v[3] = normalView.x, v[4] = normalView.y, v[5] = normalView.z;
    }
    Vec3 face(Vec3, Vec3, bool) const { return {}; }
    Vec3 pixel(const float* v, Vec3, bool backFace) const {
        const Vec3 n = normalizeForShading(Vec3{v[3], v[4], v[5]});
        return colourOf(backFace ? -n : n);
    }
    static constexpr int kNegatedVaryingsFrom = 3;
    bool negatesVaryings(bool backFace) const { return backFace; }
    void lightStream(const VaryingStream<kVaryingCount>& s) const {
        for (std::uint32_t i = 0; i < s.count; ++i) {
            const Vec3 c = colourOf(
                normalizeForShading(Vec3{s.varyings[3][i], s.varyings[4][i], s.varyings[5][i]}));
            for (int k = 0; k < 3; ++k) s.colour[k][s.pixel[i]] = c[k];
        }
    }
};

constexpr int kWidth = 301, kHeight = 203;  // three by two tiles, the last ones partial
const Vec3 kBackground{0.1f, 0.2f, 0.3f};

struct Samples {
    std::vector<Vec3> colour;
    std::uint64_t covered = 0;
};

detail::DrawParams drawParams(const Camera& camera, CullMode cull, WeightMode mode) {
    return {camera.viewFromWorld(),
            camera.clipFromView(static_cast<float>(kWidth) / static_cast<float>(kHeight)), cull,
            mode == WeightMode::Screen};
}

template <class Shader>
Samples drawReference(const ShadingMesh& mesh, const detail::DrawParams& draw, WeightMode mode) {
    detail::FrameTarget target;
    target.reset(kWidth, kHeight, kBackground, 2, mode, detail::FrameTarget::Buffers::Cleared);
    const Shader shader{};
    detail::drawMeshReference(mesh, draw, shader, target);
    return {std::vector<Vec3>(target.colour.begin(), target.colour.end()),
            target.stats.pixelsCovered};
}

template <class Shader>
Samples drawTiled(const ShadingMesh& mesh, const detail::DrawParams& draw, WeightMode mode) {
    detail::FrameTarget target;
    target.reset(kWidth, kHeight, kBackground, 2, mode,
                 detail::FrameTarget::Buffers::ColourUncleared);
    const Shader shader{};
    detail::TiledWorkspace workspace;
    detail::prepareMeshTiled(mesh, draw, shader, target, workspace);
    detail::drawTiles(std::vector<detail::TiledDraw<Shader>>{{&shader, &workspace}}, target,
                      detail::TileOutput{nullptr, false, kBackground});
    return {std::vector<Vec3>(target.colour.begin(), target.colour.end()),
            target.stats.pixelsCovered};
}

bool sameBits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

// A unit sphere seen from outside (the centre pixel looks at the point whose normal faces the
// camera) and from just outside its surface, so that the near plane clips it and its inside
// (back faces) shows.
std::vector<Camera> cameras() {
    Camera outside, close;
    outside.eye = {0, 0, 3};
    close.eye = {0.2f, 0.1f, 1.05f};
    close.nearPlane = 0.3f;
    return {outside, close};
}

template <class Shader>
void expectTiledEqualsReference(const char* name) {
    const ShadingMesh mesh = buildShadingMesh(testing::uvSphere(24, 48), NormalMethod::Mean, 180);
    for (const Camera& camera : cameras())
        for (CullMode cull : {CullMode::None, CullMode::Back})
            for (WeightMode mode : {WeightMode::Perspective, WeightMode::Screen}) {
                SCOPED_TRACE(::testing::Message()
                             << name << ", eye z " << camera.eye.z << ", cull "
                             << static_cast<int>(cull) << ", mode " << static_cast<int>(mode));
                const detail::DrawParams draw = drawParams(camera, cull, mode);
                const Samples reference = drawReference<Shader>(mesh, draw, mode);
                const Samples tiled = drawTiled<Shader>(mesh, draw, mode);
                // (Close by, with back faces culled, the clipped sphere shows nothing.)
                if (camera.eye.z == 3 || cull == CullMode::None) {
                    EXPECT_GT(reference.covered, 1000u);
                }
                EXPECT_EQ(tiled.covered, reference.covered);
                EXPECT_TRUE(sameBits(tiled.colour, reference.colour));
                // Seen from outside: the background in the corner, and the normal (0, 0, 1)
                // towards the camera at the centre, within the sphere's facets.
                if (camera.eye.z == 3) {
                    const Vec3 corner = tiled.colour[0];
                    EXPECT_EQ(corner.x, kBackground.x);
                    EXPECT_EQ(corner.z, kBackground.z);
                    const Vec3 centre =
                        tiled.colour[static_cast<std::size_t>(kHeight / 2) * kWidth + kWidth / 2];
                    EXPECT_NEAR(centre.x, 0.5f, 0.07f);
                    EXPECT_NEAR(centre.y, 0.5f, 0.07f);
                    EXPECT_NEAR(centre.z, 1.0f, 0.01f);
                }
            }
}

TEST(ShaderContract, AShaderWithInterpolatedColoursDrawsTheSameTiledAsInTheReference) {
    expectTiledEqualsReference<VertexNormalShader>("vertex normal");
}

TEST(ShaderContract, AShaderWithFaceColoursDrawsTheSameTiledAsInTheReference) {
    expectTiledEqualsReference<FaceNormalShader>("face normal");
}

TEST(ShaderContract, AShaderLitInTheStreamDrawsTheSameTiledAsInTheReference) {
    expectTiledEqualsReference<PixelNormalShader>("pixel normal");
}

}  // namespace
}  // namespace shadelab
