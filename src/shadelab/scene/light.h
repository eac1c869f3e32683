// Lights: one ambient intensity per scene plus any number of point, directional and spot lights.
// Positions and directions are given in world space (or, for space = Camera, in eye space); the
// renderer moves them to eye space.
#pragma once

#include "shadelab/core/vec_math.h"

namespace shadelab {

enum class LightKind { Point, Directional, Spot };
// Where a light's position and direction are given: in the world (it stays put while the camera
// moves), or in eye space (x right, y up, looking down -z from the eye: a headlight that moves
// with the camera, as viewers' default light does).
enum class LightSpace { World, Camera };

struct Light {
    LightKind kind = LightKind::Point;
    Vec3 position{0, 0, 0};       // world space; point and spot lights
    Vec3 direction{0, 0, -1};     // world space, the way the light travels; directional and spot
    Vec3 diffuse{1, 1, 1};        // I_d, RGB
    Vec3 specular{1, 1, 1};       // I_s, RGB: may differ from I_d ("different brightness of the
                                  // same light for different components", as the notes allow)
    Vec3 attenuation{1, 0, 0};    // (a, b, c) of f_att = min(1, 1 / (a + b d + c d^2))
    float spotCutoffDeg = 30.0f;  // half-angle of the spot cone, degrees (0..90)
    float spotExponent = 0.0f;    // spot falloff exponent, as OpenGL's GL_SPOT_EXPONENT
    LightSpace space = LightSpace::World;  // of position and direction
};

}  // namespace shadelab
