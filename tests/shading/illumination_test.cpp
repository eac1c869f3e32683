// The illumination model against values computed by hand from the lecture's equations.
#include "shadelab/shading/illumination.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace shadelab {
namespace {

constexpr float kTol = 1e-5f;

EyeLight pointLight(Vec3 positionView, Vec3 intensity = Vec3{1, 1, 1}) {
    Light l;
    l.position = positionView;
    l.diffuse = intensity;
    l.specular = intensity;
    return toEyeSpace(l, Mat4::identity());
}

LightingSetup setupWith(std::vector<EyeLight> lights, Vec3 ambient = Vec3{0, 0, 0}) {
    LightingSetup s;
    s.ambient = ambient;
    s.lights = std::move(lights);
    return s;
}

Material matte(float ka, float kd) {
    Material m;
    m.ka = ka;
    m.kd = kd;
    m.ks = 0;
    return m;
}

void expectColour(Vec3 actual, Vec3 expected, float tol = kTol) {
    EXPECT_NEAR(actual.x, expected.x, tol);
    EXPECT_NEAR(actual.y, expected.y, tol);
    EXPECT_NEAR(actual.z, expected.z, tol);
}

TEST(Illumination, AmbientTermIsIaTimesKaTimesObjectColour) {
    Material m = matte(0.3f, 0);
    m.color = {1.0f, 0.5f, 0.25f};
    LightingSetup s = setupWith({}, Vec3{0.5f, 1.0f, 1.0f});
    expectColour(evaluateIllumination(s, m, {0, 0, -5}, {0, 0, 1}), {0.15f, 0.15f, 0.075f});
}

TEST(Illumination, DiffuseTermFollowsLambertsCosine) {
    // Surface at the origin of its own frame, facing +Z; light at 60 degrees from the normal.
    Vec3 p{0, 0, -5};
    Vec3 toLight{std::sin(radians(60)), 0, std::cos(radians(60))};
    LightingSetup s = setupWith({pointLight(p + toLight * 2.0f)});
    Material m = matte(0, 0.8f);
    expectColour(evaluateIllumination(s, m, p, {0, 0, 1}), Vec3{0.8f * 0.5f});
}

TEST(Illumination, LightBehindTheSurfaceGivesNeitherDiffuseNorSpecular) {
    LightingSetup s = setupWith({pointLight({0, 0, -10})});
    Material m;
    m.ka = 0;
    expectColour(evaluateIllumination(s, m, {0, 0, -5}, {0, 0, 1}), {0, 0, 0});
}

TEST(Illumination, SpecularTermIsCosineOfReflectionAndViewToTheN) {
    // Viewer at the origin, point at (0,0,-4) facing +Z, light at 45 degrees in the XZ plane.
    // L = (sin45, 0, cos45), R = 2(N.L)N - L = (-sin45, 0, cos45), V = (0,0,1): R.V = cos45.
    Vec3 p{0, 0, -4};
    LightingSetup s = setupWith({pointLight(p + Vec3{1, 0, 1} * 3.0f)});
    Material m;
    m.ka = 0;
    m.kd = 0;
    m.ks = 0.5f;
    m.shininess = 10;
    float expected = 0.5f * std::pow(std::cos(radians(45)), 10.0f);
    expectColour(evaluateIllumination(s, m, p, {0, 0, 1}), Vec3{expected});
}

TEST(Illumination, BlinnUsesTheHalfVector) {
    // Same geometry: H = normalize(L + V) makes 22.5 degrees with N.
    Vec3 p{0, 0, -4};
    LightingSetup s = setupWith({pointLight(p + Vec3{1, 0, 1} * 3.0f)});
    s.specularModel = SpecularModel::Blinn;
    Material m;
    m.ka = 0;
    m.kd = 0;
    m.ks = 1.0f;
    m.shininess = 8;
    float expected = std::pow(std::cos(radians(22.5f)), 8.0f);
    expectColour(evaluateIllumination(s, m, p, {0, 0, 1}), Vec3{expected});
}

TEST(Illumination, AttenuationIsOneOverAPlusBdPlusCdSquaredCappedAtOne) {
    EXPECT_FLOAT_EQ(attenuationFactor({1, 0, 0}, 100), 1.0f);
    EXPECT_FLOAT_EQ(attenuationFactor({0, 0, 1}, 0.5f), 1.0f);  // 1/0.25 = 4, capped
    EXPECT_FLOAT_EQ(attenuationFactor({1, 0.5f, 0.25f}, 2), 1.0f / 3.0f);

    Vec3 p{0, 0, -5};
    EyeLight light = pointLight(p + Vec3{0, 0, 2});
    light.attenuation = {1, 0.5f, 0.25f};
    LightingSetup s = setupWith({light});
    expectColour(evaluateIllumination(s, matte(0, 0.9f), p, {0, 0, 1}), Vec3{0.9f / 3.0f});

    // Each way the model evaluates it (constant, a >= 1, a < 1 capped at one, other signs), in
    // the model itself: 1 / (a + 2b + 4c) at distance 2, at most one.
    for (Vec3 abc : {Vec3{2, 0, 0}, Vec3{0.5f, 0, 0}, Vec3{1, 0.5f, 0.25f}, Vec3{0.25f, 0, 0.05f},
                     Vec3{0.5f, 0.5f, 0.25f}, Vec3{-1, 1, 0.25f}, Vec3{0, 0, 0}}) {
        SCOPED_TRACE(::testing::Message()
                     << "attenuation " << abc.x << ", " << abc.y << ", " << abc.z);
        light.attenuation = abc;
        s = setupWith({light});
        const float denom = abc.x + 2 * abc.y + 4 * abc.z;
        const float expected = denom > 0 ? std::min(1.0f, 1.0f / denom) : 1.0f;
        expectColour(evaluateIllumination(s, matte(0, 0.9f), p, {0, 0, 1}), Vec3{0.9f * expected});
    }
}

TEST(Illumination, DiffuseAndSpecularIntensitiesOfOneLightAreIndependent) {
    Vec3 p{0, 0, -5};
    Light l;
    l.position = p + Vec3{0, 0, 3};  // straight above: N.L = 1, R = N = V, R.V = 1
    l.diffuse = {0.2f, 0.0f, 0.0f};
    l.specular = {0.0f, 0.0f, 0.6f};
    LightingSetup s = setupWith({toEyeSpace(l, Mat4::identity())});
    Material m;
    m.ka = 0;
    m.kd = 1;
    m.ks = 0.5f;
    expectColour(evaluateIllumination(s, m, p, {0, 0, 1}), {0.2f, 0.0f, 0.3f});
}

TEST(Illumination, SeveralLightsAddAndTheSumIsClampedPerChannel) {
    Vec3 p{0, 0, -5};
    LightingSetup s = setupWith({pointLight(p + Vec3{0, 0, 1}, {0.6f, 0.3f, 0.1f}),
                                 pointLight(p + Vec3{0, 0, 2}, {0.6f, 0.3f, 0.1f})},
                                Vec3{0, 0, 0});
    expectColour(evaluateIllumination(s, matte(0, 1), p, {0, 0, 1}), {1.0f, 0.6f, 0.2f});
}

TEST(Illumination, SpecularColourTintsOnlyTheHighlight) {
    Vec3 p{0, 0, -5};
    LightingSetup s = setupWith({pointLight(p + Vec3{0, 0, 3})});
    Material m;
    m.ka = 0;
    m.kd = 0.5f;
    m.ks = 0.25f;
    m.color = {1, 0, 0};
    m.specularColor = {0, 1, 0};
    expectColour(evaluateIllumination(s, m, p, {0, 0, 1}), {0.5f, 0.25f, 0.0f});
}

TEST(Illumination, DirectionalLightHasNoAttenuation) {
    Light l;
    l.kind = LightKind::Directional;
    l.direction = {0, 0, -1};  // travelling down -Z, onto a surface facing +Z
    l.attenuation = {0, 0, 100};
    LightingSetup s = setupWith({toEyeSpace(l, Mat4::identity())});
    expectColour(evaluateIllumination(s, matte(0, 0.7f), {0, 0, -50}, {0, 0, 1}), Vec3{0.7f});
}

TEST(Illumination, SpotLightIsDarkOutsideItsConeAndFallsOffInside) {
    Light l;
    l.kind = LightKind::Spot;
    l.position = {0, 0, 0};
    l.direction = {0, 0, -1};
    l.spotCutoffDeg = 30;
    l.spotExponent = 2;
    LightingSetup s = setupWith({toEyeSpace(l, Mat4::identity())});
    Material m = matte(0, 1);
    // On the axis: full intensity (cos 0 = 1).
    expectColour(evaluateIllumination(s, m, {0, 0, -2}, {0, 0, 1}), Vec3{1.0f});
    // 20 degrees off the axis: spot factor cos(20)^2, times N.L = cos(20).
    float c = std::cos(radians(20));
    Vec3 p{2 * std::tan(radians(20)), 0, -2};
    expectColour(evaluateIllumination(s, m, p, {0, 0, 1}), Vec3{c * c * c}, 1e-4f);
    // 40 degrees: outside the 30 degree cone.
    Vec3 q{2 * std::tan(radians(40)), 0, -2};
    expectColour(evaluateIllumination(s, m, q, {0, 0, 1}), {0, 0, 0});
}

TEST(Illumination, EachTermCanBeShownAlone) {
    Vec3 p{0, 0, -5};
    LightingSetup s = setupWith({pointLight(p + Vec3{0, 0, 3})}, Vec3{1, 1, 1});
    Material m;  // ka 0.1, kd 0.7, ks 0.5: at normal incidence diffuse 0.7, specular 0.5
    s.terms = {false, true, false, false};
    expectColour(evaluateIllumination(s, m, p, {0, 0, 1}), Vec3{0.1f});
    s.terms = {false, false, true, false};
    expectColour(evaluateIllumination(s, m, p, {0, 0, 1}), Vec3{0.7f});
    s.terms = {false, false, false, true};
    expectColour(evaluateIllumination(s, m, p, {0, 0, 1}), Vec3{0.5f});
}

TEST(Illumination, EmissionIsAddedUnlit) {
    Material m = matte(0, 0);
    m.emission = {0.25f, 0, 0};
    expectColour(evaluateIllumination(setupWith({}), m, {0, 0, -1}, {0, 0, 1}), {0.25f, 0, 0});
}

TEST(Illumination, ZeroNormalGivesAmbientOnlyAndNeverNaN) {
    Material m;
    LightingSetup s = setupWith({pointLight({0, 0, 0})}, Vec3{1, 1, 1});
    Vec3 c = evaluateIllumination(s, m, {0, 0, -1}, {0, 0, 0});
    expectColour(c, Vec3{0.1f});
    // Light exactly at the surface point: no direction to it, still finite.
    c = evaluateIllumination(s, m, {0, 0, 0}, {0, 0, 1});
    EXPECT_TRUE(isFinite(c));
}

// The model normalises with Newton steps (inverseLengthOrZeroLanes), not a square root and a
// division: it must be as accurate as they are, within 2^-22 of each component of the unit
// vector (they reach 3.1 units of 2^-24 on these vectors), and exact on the easy ones.
TEST(Illumination, NormalisationIsAsAccurateAsASquareRootAndADivision) {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> component(-1.0f, 1.0f);
    std::uniform_int_distribution<int> exponent(-55, 55);
    double worst = 0;
    for (int i = 0; i < 200000; ++i) {
        const float scale = std::ldexp(1.0f, exponent(random));
        const Vec3 a{component(random) * scale, component(random) * scale,
                     component(random) * scale};
        const Vec3 n = normalizeForShading(a);
        const double in[3] = {a.x, a.y, a.z};
        const double length = std::sqrt(in[0] * in[0] + in[1] * in[1] + in[2] * in[2]);
        const float got[3] = {n.x, n.y, n.z};
        for (int k = 0; k < 3; ++k) {
            const double exact = in[k] / length;
            if (exact != 0) worst = std::max(worst, std::fabs(double{got[k]} / exact - 1));
        }
    }
    EXPECT_LE(worst, 0x1p-22) << "worst relative error " << worst;
    EXPECT_EQ(normalizeForShading({0, 0, 2}), (Vec3{0, 0, 1}));
    EXPECT_EQ(normalizeForShading({0, -0.25f, 0}), (Vec3{0, -1, 0}));
    EXPECT_EQ(normalizeForShading({3, 4, 0}), (Vec3{0.6f, 0.8f, 0}));
}

// Vectors that have no direction in floats give the zero normal (ambient only), never NaN.
TEST(Illumination, VectorsTooSmallOrTooLargeToNormaliseGiveZero) {
    const float inf = std::numeric_limits<float>::infinity();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (Vec3 a : {Vec3{0, 0, 0}, Vec3{0x1p-64f, 0, 0}, Vec3{0, 1e-30f, 1e-30f}, Vec3{1e30f, 0, 0},
                   Vec3{inf, 0, 0}, Vec3{0, nan, 1}})
        EXPECT_EQ(normalizeForShading(a), (Vec3{0, 0, 0})) << a.x << " " << a.y << " " << a.z;
    // The smallest and largest lengths that do normalise.
    EXPECT_EQ(normalizeForShading({0x1p-63f, 0, 0}), (Vec3{1, 0, 0}));
    EXPECT_EQ(normalizeForShading({0, 0, -1e19f}), (Vec3{0, 0, -1}));
}

}  // namespace
}  // namespace shadelab
