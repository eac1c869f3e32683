// The vertex stage's lanes against the scalar vertex stage (geometry_stage.h), and Gouraud's
// lanes against GouraudShader::vertex: the same bits, on every instruction set this CPU has.
#include "shadelab/render/vertex_lanes.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "shadelab/render/geometry_stage.h"
#include "shadelab/shading/shaders.h"

namespace shadelab {
namespace {

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct Cloud {
    std::vector<Vec3> positions, normals;
};

// Points in front of the camera, some outside the frame and the guard band, some behind it.
Cloud randomCloud(unsigned seed, std::size_t count) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.5f, 1.5f), wide(-4000.0f, 4000.0f);
    Cloud c;
    for (std::size_t i = 0; i < count; ++i) {
        const bool far = i % 13 == 5;
        c.positions.push_back(far ? Vec3{wide(rng), wide(rng), wide(rng)}
                                  : Vec3{u(rng), u(rng), u(rng) - 3.0f});
        // Every seventeenth normal is zero: "no usable normal".
        c.normals.push_back(i % 17 == 3 ? Vec3{} : Vec3{u(rng), u(rng), u(rng)});
    }
    return c;
}

constexpr int kWidth = 640, kHeight = 480;

struct Matrices {
    Mat4 viewFromObject = lookAt({0.3f, 0.2f, 0.5f}, {0, 0, -3}, {0, 1, 0});
    Mat4 clipFromView = perspective(50.0f, 4.0f / 3.0f, 0.5f, 20.0f);
    Mat4 normalFromObject = normalMatrix(viewFromObject);
};

void expectVertexLanesEqualScalar(VertexLanesFn lanes, bool phong) {
    const Matrices m;
    const ClipPlanes planes = detail::guardBandPlanes(kWidth, kHeight);
    Cloud cloud = randomCloud(21, 203);
    // A vertex that is not finite in clip space: the lanes stop at its vector.
    const std::size_t nonFinite = 150;
    cloud.positions[nonFinite].x = std::numeric_limits<float>::infinity();
    const std::size_t n = cloud.positions.size();
    std::vector<std::uint8_t> outcodes(n, 0xEE);
    std::vector<FixedVertex> screen(n);
    std::vector<Vec3> positionsView(n);
    std::vector<float> varyings(n * 6, -7.0f);
    const VertexLanesJob job{cloud.positions.data(),
                             cloud.normals.data(),
                             m.viewFromObject,
                             m.clipFromView,
                             m.normalFromObject,
                             planes,
                             kWidth,
                             kHeight,
                             outcodes.data(),
                             screen.data(),
                             phong ? nullptr : positionsView.data(),
                             phong ? varyings.data() : nullptr};
    const std::size_t done = lanes(job, 0, n);
    EXPECT_LE(done, nonFinite);
    EXPECT_GT(done + 8, nonFinite);
    // From after it, every whole vector: the rest, less a last partial one.
    const std::size_t width = lanes == detail::vertexLanesAvx512 ? 16
                              : lanes == detail::vertexLanesAvx2 ? 8
                                                                 : 4;
    const std::size_t from = nonFinite + 1;
    EXPECT_EQ(lanes(job, from, n), from + (n - from) / width * width);
    int outside = 0;
    for (std::size_t i = 0; i < done; ++i) {
        const Vec3 p = transformPoint(m.viewFromObject, cloud.positions[i]);
        const Vec4 clip = m.clipFromView * Vec4(p, 1.0f);
        const auto code = static_cast<std::uint8_t>(outcode(clip, planes));
        ASSERT_EQ(outcodes[i], code) << "vertex " << i;
        outside += code != 0;
        if (code == 0) {
            const FixedVertex expected = snapVertex(detail::project(clip, kWidth, kHeight));
            ASSERT_EQ(screen[i].x, expected.x) << "vertex " << i;
            ASSERT_EQ(screen[i].y, expected.y) << "vertex " << i;
            ASSERT_TRUE(sameBits(screen[i].z, expected.z)) << "vertex " << i;
            ASSERT_TRUE(sameBits(screen[i].invW, expected.invW)) << "vertex " << i;
        }
        if (!phong) {
            for (int c = 0; c < 3; ++c) ASSERT_TRUE(sameBits(positionsView[i][c], p[c]));
            continue;
        }
        const Vec3 normal =
            normalizeForShading(transformDirection(m.normalFromObject, cloud.normals[i]));
        float expected[6];
        PhongShader{}.vertex(p, normal, expected);
        for (int k = 0; k < 6; ++k)
            ASSERT_TRUE(sameBits(varyings[i * 6 + k], expected[k]))
                << "vertex " << i << " varying " << k;
    }
    EXPECT_GT(outside, 5);  // the test reaches the outcodes' lanes
}

TEST(VertexLanes, PortableLanesEqualTheScalarVertexStage) {
    expectVertexLanesEqualScalar(detail::vertexLanesSse2, false);
    expectVertexLanesEqualScalar(detail::vertexLanesSse2, true);
}

TEST(VertexLanes, Avx2LanesEqualTheScalarVertexStage) {
    if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "this CPU has no AVX2";
    expectVertexLanesEqualScalar(detail::vertexLanesAvx2, false);
    expectVertexLanesEqualScalar(detail::vertexLanesAvx2, true);
}

TEST(VertexLanes, Avx512LanesEqualTheScalarVertexStage) {
    if (!__builtin_cpu_supports("avx512f")) GTEST_SKIP() << "this CPU has no AVX-512";
    expectVertexLanesEqualScalar(detail::vertexLanesAvx512, false);
    expectVertexLanesEqualScalar(detail::vertexLanesAvx512, true);
}

void expectGouraudLanesEqualShader(GouraudLanesFn lanes) {
    const Matrices m;
    LightingSetup setup;
    setup.ambient = {0.1f, 0.1f, 0.1f};
    Light key;
    key.position = {2, 3, 1};
    setup.lights.push_back(toEyeSpace(key, m.viewFromObject));
    Light fill;
    fill.position = {-3, 0, -1};
    fill.diffuse = {0.2f, 0.3f, 0.6f};
    fill.attenuation = {1, 0.2f, 0.05f};
    setup.lights.push_back(toEyeSpace(fill, m.viewFromObject));
    Material material;
    material.shininess = 20;
    const PreparedLighting lighting = prepareLighting(setup, material);
    for (bool backColours : {false, true}) {
        GouraudShader shader;
        shader.lighting = &lighting;
        shader.twoSided = backColours;
        for (std::size_t n : {1u, 7u, 16u, 37u, 64u, 100u}) {
            const Cloud cloud = randomCloud(static_cast<unsigned>(n), n + 3);
            std::vector<Vec3> positionsView(n + 3);
            for (std::size_t i = 0; i < n + 3; ++i)
                positionsView[i] = transformPoint(m.viewFromObject, cloud.positions[i]);
            // Under 64 vertices every block used; from 64 on every other one, from the second,
            // so that a skipped block is checked too.
            std::vector<std::uint8_t> usedBlocks((n + 3 + kGouraudBlock - 1) / kGouraudBlock);
            for (std::size_t b = 0; b < usedBlocks.size(); ++b)
                usedBlocks[b] = n < 64 || b % 2 == 1;
            std::vector<float> varyings((n + 3) * 6, -7.0f);
            const GouraudLanesJob job{cloud.positions.data(),
                                      cloud.normals.data(),
                                      m.viewFromObject,
                                      m.normalFromObject,
                                      &lighting,
                                      backColours,
                                      usedBlocks.data(),
                                      varyings.data()};
            lanes(job, 0, n);
            for (std::size_t i = 0; i < n + 3; ++i) {
                if (i >= n) {  // past the end: untouched
                    for (int k = 0; k < 6; ++k) ASSERT_EQ(varyings[i * 6 + k], -7.0f);
                    continue;
                }
                if (!usedBlocks[i / kGouraudBlock]) {  // skipped: untouched
                    for (int k = 0; k < 6; ++k) ASSERT_EQ(varyings[i * 6 + k], -7.0f);
                    continue;
                }
                float expected[6];
                shader.vertex(
                    positionsView[i],
                    normalizeForShading(transformDirection(m.normalFromObject, cloud.normals[i])),
                    expected);
                for (int k = 0; k < 6; ++k)
                    ASSERT_TRUE(sameBits(varyings[i * 6 + k], expected[k]))
                        << n << " vertices, vertex " << i << " varying " << k << ": "
                        << varyings[i * 6 + k] << " vs " << expected[k];
            }
        }
    }
}

TEST(GouraudLanes, PortableLanesEqualGouraudShaderVertex) {
    expectGouraudLanesEqualShader(detail::gouraudLanesSse2);
}

TEST(GouraudLanes, Avx2LanesEqualGouraudShaderVertex) {
    if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "this CPU has no AVX2";
    expectGouraudLanesEqualShader(detail::gouraudLanesAvx2);
}

TEST(GouraudLanes, Avx512LanesEqualGouraudShaderVertex) {
    if (!__builtin_cpu_supports("avx512f")) GTEST_SKIP() << "this CPU has no AVX-512";
    expectGouraudLanesEqualShader(detail::gouraudLanesAvx512);
}

}  // namespace
}  // namespace shadelab
