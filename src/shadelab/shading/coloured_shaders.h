// The three shading methods for meshes whose file gives the object colour O_d per vertex or per
// face (OBJ "v x y z r g b", PLY colours): O_d is one more attribute of the vertex. Flat lights
// each face with the mean of its corners' O_d, Gouraud lights each vertex with its own, Phong
// interpolates O_d with the position and normal and lights every pixel with it.
//
// The lighting they hold is prepared from the material with O_d = (1, 1, 1) and no emission
// (prepareColouredLighting), so that the model's O_d can be applied per point:
//   I = E + O_d (I_a k_a + sum I_d k_d N.L f) + sum I_s k_s O_s S f, clamped.
// A frame without file colours is drawn by shaders.h's shaders; in a frame with them, every
// object is drawn by these, one without colours with its material's O_d on every vertex.
#pragma once

#include "shadelab/shading/shaders.h"

namespace shadelab {

// The lighting of a coloured draw: setup's lights with m's k and O_s but O_d = 1, and m's
// emission apart, as the terms ask.
struct ColouredLighting {
    PreparedLighting white;
    Vec3 emission;
};

inline ColouredLighting prepareColouredLighting(const LightingSetup& setup, Material m) {
    ColouredLighting c;
    c.emission = setup.terms.emission ? m.emission : Vec3{};
    m.color = {1, 1, 1};
    m.emission = {};
    c.white = prepareLighting(setup, m);
    return c;
}

struct ColouredInputs : ShaderInputs {
    const ColouredLighting* coloured = nullptr;
    const Vec3* vertexColours = nullptr;  // O_d per shading vertex
    const Vec3* faceColours = nullptr;    // O_d per triangle (flat: the mean of its corners)

    Vec3 shadeColoured(Vec3 objectColour, Vec3 positionView, Vec3 normalView) const {
        return evaluateIlluminationWithColour(coloured->white, coloured->emission, objectColour,
                                              positionView, normalView);
    }
};

// Flat: the model once per triangle at its centroid, with its face normal and its O_d.
struct ColouredFlatShader : ColouredInputs {
    static constexpr int kVaryingCount = 0;
    static constexpr VertexStage kVertexStage = VertexStage::PerVertex;
    static constexpr FaceStage kFaceStage = FaceStage::PerTriangle;
    static constexpr PixelStage kPixelStage = PixelStage::FaceColour;
    void vertex(Vec3, Vec3, float*) const {}
    Vec3 face(Vec3, Vec3, bool) const { return {}; }
    // The face stage, given the triangle (render/geometry_stage.h's faceColour).
    Vec3 faceOf(std::size_t f, Vec3 centroidView, Vec3 faceNormalView, bool backFace) const {
        return shadeColoured(faceColours[f], centroidView,
                             backFace && twoSided ? -faceNormalView : faceNormalView);
    }
    Vec3 pixel(const float*, Vec3 faceColour, bool) const { return faceColour; }
};

// Gouraud: front and back colours lit at each vertex with its O_d, interpolated.
struct ColouredGouraudShader : ColouredInputs {
    static constexpr int kVaryingCount = 6;
    static constexpr VertexStage kVertexStage = VertexStage::PerVertex;
    static constexpr FaceStage kFaceStage = FaceStage::None;
    static constexpr PixelStage kPixelStage = PixelStage::ColourVaryings;
    void vertex(Vec3, Vec3, float*) const {}
    // The vertex stage, given the vertex (render/geometry_stage.h's runVertexStage).
    void vertexOf(std::size_t i, Vec3 positionView, Vec3 normalView, float* v) const {
        const Vec3 od = vertexColours[i];
        Vec3 front = shadeColoured(od, positionView, normalView);
        Vec3 back = twoSided ? shadeColoured(od, positionView, -normalView) : front;
        v[0] = front.x, v[1] = front.y, v[2] = front.z;
        v[3] = back.x, v[4] = back.y, v[5] = back.z;
    }
    Vec3 face(Vec3, Vec3, bool) const { return {}; }
    Vec3 pixel(const float* v, Vec3, bool backFace) const {
        return backFace ? Vec3{v[3], v[4], v[5]} : Vec3{v[0], v[1], v[2]};
    }
    static int colourVaryingOffset(bool backFace) { return backFace ? 3 : 0; }
};

// Phong: position, O_d and normal interpolated; the model at every pixel.
struct ColouredPhongShader : ColouredInputs {
    static constexpr int kVaryingCount = 9;  // position, O_d, normal (eye space)
    static constexpr VertexStage kVertexStage = VertexStage::PerVertex;
    static constexpr FaceStage kFaceStage = FaceStage::None;
    static constexpr PixelStage kPixelStage = PixelStage::LitInStream;
    void vertex(Vec3, Vec3, float*) const {}
    void vertexOf(std::size_t i, Vec3 positionView, Vec3 normalView, float* v) const {
        const Vec3 od = vertexColours[i];
        v[0] = positionView.x, v[1] = positionView.y, v[2] = positionView.z;
        v[3] = od.x, v[4] = od.y, v[5] = od.z;
        v[6] = normalView.x, v[7] = normalView.y, v[8] = normalView.z;
    }
    Vec3 face(Vec3, Vec3, bool) const { return {}; }
    Vec3 pixel(const float* v, Vec3, bool backFace) const {
        Vec3 normal = normalizeForShading(Vec3{v[6], v[7], v[8]});
        return shadeColoured(Vec3{v[3], v[4], v[5]}, Vec3{v[0], v[1], v[2]},
                             backFace && twoSided ? -normal : normal);
    }
    // The normal, from varying 6 on, reaches the stream negated as pixel() would flip it
    // (negation is exact, so the same bits); the stream is then lit as pixel() lights each
    // pixel, several at a time (the same template, so the same bits).
    static constexpr int kNegatedVaryingsFrom = 6;
    bool negatesVaryings(bool backFace) const { return backFace && twoSided; }
    void lightStream(const VaryingStream<kVaryingCount>& s) const {
        ColouredIlluminationStream stream{
            {}, s.pixel, s.count, {s.colour[0], s.colour[1], s.colour[2]}, coloured->emission};
        for (int v = 0; v < kVaryingCount; ++v) stream.planes[v] = s.varyings[v];
        kernels.illuminateColouredStream(coloured->white, stream);
    }
};

}  // namespace shadelab
