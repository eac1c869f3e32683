// The three classic shading methods as small shader structs, each with a vertex stage (run once
// per shading vertex, filling its varyings), a face stage (once per triangle) and a pixel stage
// (once per visible pixel, given the interpolated varyings). The renderer picks one per draw and
// instantiates its pipeline for it, so there is no per-pixel dispatch.
//
// Each shader also declares its traits: how many varyings it has and what its vertex, face and
// pixel stages produce. The reference pipeline runs the scalar stages as they are; the tiled
// pipeline dispatches on the traits to its batched versions of the same stages, which give the
// same bits (docs/adding-a-shading-mode.md).
#pragma once

#include <cstdint>

#include "shadelab/shading/illumination.h"
#include "shadelab/shading/illumination_batch.h"

namespace shadelab {

// What vertex() writes, so that the tiled pipeline can run it several vertices at a time.
enum class VertexStage : std::uint8_t {
    // Any varyings: vertex() runs vertex by vertex, as in the reference pipeline.
    PerVertex,
    // No varyings (kVaryingCount 0): only positions, kept for the face stage.
    PositionOnly,
    // The eye-space position, then the unit eye-space normal (six varyings).
    PositionAndNormal,
    // The model's front and back colours at the vertex (six varyings): lit after set-up, only at
    // the vertices of triangles that survive culling (render/vertex_lanes.h's Gouraud lanes).
    LitColours,
};

// How face() makes a triangle's face colour.
enum class FaceStage : std::uint8_t {
    // No face colour: face() is never called.
    None,
    // face() once per triangle.
    PerTriangle,
    // The model at the centroid with the face normal, negated for a back face lit two-sided, as
    // FlatShader::face: many faces at once through the illumination kernel.
    LitAtCentroid,
};

// What pixel() returns, and so when the tiled back end knows a pixel's colour.
enum class PixelStage : std::uint8_t {
    // The face colour: known when the pixel is covered.
    FaceColour,
    // Three varyings interpolated, from colourVaryingOffset(backFace) on: known when the pixel is
    // covered.
    ColourVaryings,
    // A function of all the interpolated varyings: the pixels that pass are appended to a stream
    // that lightStream() colours later, many pixels at a time.
    LitInStream,
};

struct ShaderInputs {
    const PreparedLighting* lighting = nullptr;  // the frame's lights and the object's material
    bool twoSided = true;  // light back faces (clockwise on screen) with the flipped normal

    Vec3 shade(Vec3 positionView, Vec3 normalView) const {
        return evaluateIllumination(*lighting, positionView, normalView);
    }
};

// A run of one tile's pixels for a shader whose pixel stage is LitInStream: K planes of
// interpolated varyings (negated from kNegatedVaryingsFrom on where negatesVaryings) and each
// pixel's index in the tile's colour planes, where its colour goes; a later pixel of the same
// index wins.
template <int K>
struct VaryingStream {
    const float* varyings[K];
    const std::uint32_t* pixel;
    std::uint32_t count;
    float* colour[3];
};

// Flat: the model is evaluated once per triangle, with its face normal, at its centroid.
struct FlatShader : ShaderInputs {
    static constexpr int kVaryingCount = 0;
    static constexpr VertexStage kVertexStage = VertexStage::PositionOnly;
    static constexpr FaceStage kFaceStage = FaceStage::LitAtCentroid;
    static constexpr PixelStage kPixelStage = PixelStage::FaceColour;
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
    static constexpr VertexStage kVertexStage = VertexStage::LitColours;
    static constexpr FaceStage kFaceStage = FaceStage::None;
    static constexpr PixelStage kPixelStage = PixelStage::ColourVaryings;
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
    // The tiled pixel stage: pixel() returns the three varyings from here on.
    static int colourVaryingOffset(bool backFace) { return backFace ? 3 : 0; }
};

// Phong: the eye-space position and normal are interpolated, the normal renormalised, and the
// model evaluated at every pixel.
struct PhongShader : ShaderInputs {
    static constexpr int kVaryingCount = 6;  // position, normal (eye space)
    static constexpr VertexStage kVertexStage = VertexStage::PositionAndNormal;
    static constexpr FaceStage kFaceStage = FaceStage::None;
    static constexpr PixelStage kPixelStage = PixelStage::LitInStream;
    void vertex(Vec3 positionView, Vec3 normalView, float* v) const {
        v[0] = positionView.x, v[1] = positionView.y, v[2] = positionView.z;
        v[3] = normalView.x, v[4] = normalView.y, v[5] = normalView.z;
    }
    Vec3 face(Vec3, Vec3, bool) const { return {}; }
    Vec3 pixel(const float* v, Vec3, bool backFace) const {
        Vec3 normal = normalizeForShading(Vec3{v[3], v[4], v[5]});
        return shade(Vec3{v[0], v[1], v[2]}, backFace && twoSided ? -normal : normal);
    }
    // The tiled pixel stage, in two parts. The varyings from kNegatedVaryingsFrom on (the
    // normal) reach the stream negated where negatesVaryings (as pixel() flips the normal), then
    // the stream is lit: normalised and evaluated as pixel() does, many pixels at a time.
    static constexpr int kNegatedVaryingsFrom = 3;
    bool negatesVaryings(bool backFace) const { return backFace && twoSided; }
    void lightStream(const VaryingStream<kVaryingCount>& s) const {
        kernels.illuminateStream(*lighting,
                                 IlluminationStream{{s.varyings[0], s.varyings[1], s.varyings[2]},
                                                    {s.varyings[3], s.varyings[4], s.varyings[5]},
                                                    s.pixel,
                                                    s.count,
                                                    {s.colour[0], s.colour[1], s.colour[2]}});
    }
};

}  // namespace shadelab
