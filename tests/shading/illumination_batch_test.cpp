// The illumination kernels (batch and stream) against the scalar model: the same bits, on every
// instruction set this CPU has.
#include "shadelab/shading/illumination_batch.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

namespace shadelab {
namespace {

LightingSetup randomLights(std::mt19937& rng, SpecularModel model) {
    std::uniform_real_distribution<float> u(-3, 3), c(0, 1);
    LightingSetup s;
    s.ambient = {c(rng), c(rng), c(rng)};
    s.specularModel = model;
    for (LightKind kind : {LightKind::Point, LightKind::Directional, LightKind::Spot}) {
        Light l;
        l.kind = kind;
        l.position = {u(rng), u(rng), u(rng)};
        l.direction = {u(rng), u(rng), u(rng) - 3};
        l.diffuse = {c(rng), c(rng), c(rng)};
        l.specular = {c(rng), c(rng), c(rng)};
        l.attenuation = {1, c(rng) * 0.2f, c(rng) * 0.05f};
        l.spotCutoffDeg = 40;
        l.spotExponent = kind == LightKind::Spot ? 3 : 0;
        s.lights.push_back(toEyeSpace(l, Mat4::identity()));
    }
    // A point light of each other attenuation class (Falloff): none, a < 1 (capped at one), and
    // a general one whose denominator can be negative.
    for (Vec3 attenuation : {Vec3{1, 0, 0}, Vec3{0.5f, 0.1f, 0.02f}, Vec3{-0.2f, 0.3f, 0}}) {
        Light l;
        l.position = {u(rng), u(rng), u(rng)};
        l.diffuse = {c(rng), c(rng), c(rng)};
        l.specular = {c(rng), c(rng), c(rng)};
        l.attenuation = attenuation;
        s.lights.push_back(toEyeSpace(l, Mat4::identity()));
    }
    return s;
}

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expectKernelEqualsScalar(IlluminateBatchFn kernel) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-2, 2);
    for (SpecularModel model : {SpecularModel::Phong, SpecularModel::Blinn})
        for (float shininess : {0.0f, 1.0f, 7.5f, 32.0f, 200.0f}) {
            LightingSetup setup = randomLights(rng, model);
            Material m;
            m.shininess = shininess;
            m.emission = {0.01f, 0.02f, 0.0f};
            for (int round = 0; round < 200; ++round) {
                IlluminationBatch batch;
                for (int l = 0; l < kBatchLanes; ++l)
                    for (int c = 0; c < 3; ++c) {
                        batch.positionView[c][l] = u(rng) + (c == 2 ? -4.0f : 0.0f);
                        // Every eighth normal is zero: "no usable normal".
                        batch.normalView[c][l] = (round % 8 == 0 && l == 3) ? 0.0f : u(rng);
                    }
                IlluminationBatch copy = batch;
                kernel(prepareLighting(setup, m), batch);
                for (int l = 0; l < kBatchLanes; ++l) {
                    Vec3 p{copy.positionView[0][l], copy.positionView[1][l],
                           copy.positionView[2][l]};
                    Vec3 n = normalizeForShading(
                        {copy.normalView[0][l], copy.normalView[1][l], copy.normalView[2][l]});
                    Vec3 expected = evaluateIllumination(setup, m, p, n);
                    for (int c = 0; c < 3; ++c)
                        ASSERT_TRUE(sameBits(batch.colour[c][l], expected[c]))
                            << "lane " << l << " channel " << c << ": " << batch.colour[c][l]
                            << " vs " << expected[c];
                }
            }
        }
}

TEST(IlluminationBatch, PortableKernelEqualsTheScalarModelBitForBit) {
    expectKernelEqualsScalar(detail::illuminateBatchSse2);
}

TEST(IlluminationBatch, Avx2KernelEqualsTheScalarModelBitForBit) {
    if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "this CPU has no AVX2";
    expectKernelEqualsScalar(detail::illuminateBatchAvx2);
}

TEST(IlluminationBatch, Avx512KernelEqualsTheScalarModelBitForBit) {
    if (!__builtin_cpu_supports("avx512f")) GTEST_SKIP() << "this CPU has no AVX-512";
    expectKernelEqualsScalar(detail::illuminateBatchAvx512);
}

// The stream kernel: runs of every length up to three vectors of the widest unit (the last,
// partial vector padded inside the kernel), each colour stored at its target, a later point for
// the same target winning, and nothing else written.
void expectStreamEqualsScalar(IlluminateStreamFn kernel) {
    std::mt19937 rng(12);
    std::uniform_real_distribution<float> u(-2, 2);
    LightingSetup setup = randomLights(rng, SpecularModel::Phong);
    Material m;
    m.shininess = 20;
    const PreparedLighting lighting = prepareLighting(setup, m);
    constexpr std::uint32_t kTargets = 64;
    // Up to three chunks of the widest kernel (4 vectors of 16), and each kind of rest.
    for (std::uint32_t count = 0; count <= 200; ++count) {
        std::vector<float> in[6];
        for (std::vector<float>& plane : in) {
            plane.resize(count);
            for (float& v : plane) v = u(rng);
        }
        for (float& z : in[2]) z -= 4.0f;
        // Some repeated; and for counts from 24 on, a run of consecutive pixels first (a large
        // triangle's rows), which the kernel stores whole.
        std::vector<std::uint32_t> target(count);
        for (std::uint32_t i = 0; i < count; ++i)
            target[i] = count >= 24 && i < 20 ? i + 3
                        : i % 5 == 4          ? target[i - 2]
                                              : (i * 7) % kTargets;
        std::vector<float> colour[3];
        for (std::vector<float>& plane : colour) plane.assign(kTargets, -1.0f);
        kernel(lighting,
               IlluminationStream{{in[0].data(), in[1].data(), in[2].data()},
                                  {in[3].data(), in[4].data(), in[5].data()},
                                  target.data(),
                                  count,
                                  {colour[0].data(), colour[1].data(), colour[2].data()}});
        std::vector<float> expected[3];
        for (std::vector<float>& plane : expected) plane.assign(kTargets, -1.0f);
        for (std::uint32_t i = 0; i < count; ++i) {
            Vec3 n = normalizeForShading({in[3][i], in[4][i], in[5][i]});
            Vec3 c = evaluateIllumination(lighting, {in[0][i], in[1][i], in[2][i]}, n);
            for (int k = 0; k < 3; ++k) expected[k][target[i]] = c[k];
        }
        for (int k = 0; k < 3; ++k)
            for (std::uint32_t t = 0; t < kTargets; ++t)
                ASSERT_TRUE(sameBits(colour[k][t], expected[k][t]))
                    << count << " points, target " << t << " channel " << k << ": " << colour[k][t]
                    << " vs " << expected[k][t];
    }
}

TEST(IlluminationStream, PortableKernelEqualsTheScalarModelBitForBit) {
    expectStreamEqualsScalar(detail::illuminateStreamSse2);
}

TEST(IlluminationStream, Avx2KernelEqualsTheScalarModelBitForBit) {
    if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "this CPU has no AVX2";
    expectStreamEqualsScalar(detail::illuminateStreamAvx2);
}

TEST(IlluminationStream, Avx512KernelEqualsTheScalarModelBitForBit) {
    if (!__builtin_cpu_supports("avx512f")) GTEST_SKIP() << "this CPU has no AVX-512";
    expectStreamEqualsScalar(detail::illuminateStreamAvx512);
}

TEST(IlluminationBatch, PowerIsCloseToStdPow) {
    for (float n : {0.5f, 1.0f, 3.0f, 10.0f, 27.0f, 200.0f})
        for (float x = 0.0f; x <= 1.0f; x += 1.0f / 512) {
            float ours = lanes::powNonNegative(x, n);
            float reference = std::pow(x, n);
            EXPECT_NEAR(ours, reference, 2e-6f + 2e-6f * reference) << x << "^" << n;
        }
    EXPECT_EQ(lanes::powNonNegative(0.0f, 0.0f), 1.0f);
    EXPECT_EQ(lanes::powNonNegative(0.0f, 5.0f), 0.0f);
    EXPECT_EQ(lanes::powNonNegative(1.0f, 200.0f), 1.0f);
}

TEST(IlluminationBatch, WholeExponentsArePowersBySquaringCloseToStdPow) {
    // 32 is the default shininess; 4096 the largest whole exponent taken by squaring.
    for (float n : {0.0f, 1.0f, 2.0f, 5.0f, 32.0f, 77.0f, 4096.0f})
        for (float x = 0.0f; x <= 1.0f; x += 1.0f / 512) {
            float ours = lanes::powOfExponent(x, n);
            double reference = std::pow(static_cast<double>(x), static_cast<double>(n));
            // Each squaring doubles the relative error: about n ulps at worst.
            EXPECT_NEAR(ours, reference, 1e-30 + reference * static_cast<double>(n) * 1.2e-7)
                << x << "^" << n;
        }
    EXPECT_EQ(lanes::powOfExponent(0.0f, 0.0f), 1.0f);
    EXPECT_EQ(lanes::powOfExponent(0.0f, 32.0f), 0.0f);
    EXPECT_EQ(lanes::powOfExponent(1.0f, 4096.0f), 1.0f);
    EXPECT_EQ(lanes::powOfExponent(0.5f, 3.0f), 0.125f);
    // Not whole, or too large: the exp2/log2 path.
    EXPECT_FALSE(lanes::isSquaringExponent(7.5f));
    EXPECT_FALSE(lanes::isSquaringExponent(5000.0f));
    EXPECT_NEAR(lanes::powOfExponent(0.5f, 7.5f), std::pow(0.5f, 7.5f), 1e-6f);
}

}  // namespace
}  // namespace shadelab
