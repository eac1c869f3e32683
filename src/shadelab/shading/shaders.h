// The three classic shading methods as small shader structs, each with a vertex stage (run once
// per shading vertex, filling its varyings), a face stage (once per triangle) and a pixel stage
// (once per visible pixel, given the interpolated varyings). The renderer picks one per draw and
// instantiates its pipeline for it, so there is no per-pixel dispatch.
#pragma once

#include "shadelab/shading/illumination.h"

namespace shadelab {

struct ShaderInputs {
    const PreparedLighting* lighting = nullptr;  // the frame's lights and the object's material
    bool twoSided = true;  // light back faces (clockwise on screen) with the flipped normal

    Vec3 shade(Vec3 positionView, Vec3 normalView) const {
        return evaluateIllumination(*lighting, positionView, normalView);
    }
};

// Flat: the model is evaluated once per triangle, with its face normal, at its centroid.
struct FlatShader : ShaderInputs {
    static constexpr int kVaryingCount = 0;
    static constexpr bool kUsesFaceColour = true;
    void vertex(Vec3, Vec3, float*) const {}
    Vec3 face(Vec3 centroidView, Vec3 faceNormalView, bool backFace) const {
        return shade(centroidView, backFace && twoSided ? -faceNormalView : faceNormalView);
    }
    Vec3 pixel(const float*, Vec3 faceColour, bool) const { return faceColour; }
};

// Gouraud: the model is evaluated at each vertex with its vertex normal, clamped, and the
// colours are interpolated. With two-sided lighting a vertex carries a second colour for the
// faces that show their back to the viewer.
struct GouraudShader : ShaderInputs {
    static constexpr int kVaryingCount = 6;  // front colour, back colour
    static constexpr bool kUsesFaceColour = false;
    void vertex(Vec3 positionView, Vec3 normalView, float* v) const {
        Vec3 front = shade(positionView, normalView);
        Vec3 back = twoSided ? shade(positionView, -normalView) : front;
        v[0] = front.x, v[1] = front.y, v[2] = front.z;
        v[3] = back.x, v[4] = back.y, v[5] = back.z;
    }
    Vec3 face(Vec3, Vec3, bool) const { return {}; }
    Vec3 pixel(const float* v, Vec3, bool backFace) const {
        return backFace ? Vec3{v[3], v[4], v[5]} : Vec3{v[0], v[1], v[2]};
    }
};

// Phong: the eye-space position and normal are interpolated, the normal renormalised, and the
// model evaluated at every pixel.
struct PhongShader : ShaderInputs {
    static constexpr int kVaryingCount = 6;  // position, normal (eye space)
    static constexpr bool kUsesFaceColour = false;
    void vertex(Vec3 positionView, Vec3 normalView, float* v) const {
        v[0] = positionView.x, v[1] = positionView.y, v[2] = positionView.z;
        v[3] = normalView.x, v[4] = normalView.y, v[5] = normalView.z;
    }
    Vec3 face(Vec3, Vec3, bool) const { return {}; }
    Vec3 pixel(const float* v, Vec3, bool backFace) const {
        Vec3 normal = normalizeForShading(Vec3{v[3], v[4], v[5]});
        return shade(Vec3{v[0], v[1], v[2]}, backFace && twoSided ? -normal : normal);
    }
};

}  // namespace shadelab
