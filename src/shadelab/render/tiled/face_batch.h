// The face batch: the face colours of a shader whose face stage is LitAtCentroid (flat
// shading's), lit kBatchLanes faces at a time through the SIMD illumination kernel as the set-up
// appends the faces' records, which have no varyings.
#pragma once

#include "shadelab/render/geometry_stage.h"
#include "shadelab/render/tiled/record.h"
#include "shadelab/shading/illumination_batch.h"
#include "shadelab/shading/shaders.h"

namespace shadelab::detail {

// The same bits as FlatShader::face in setUpTriangles: faceLightingInput, normalised in the
// kernel as normalizeForShading does (negating before normalising gives the negated unit normal).
// A triangle wholly inside waits here for its colour and then has its record streamed out whole,
// like the other shaders': storing each colour into a record written long before would read that
// record back from memory. A piece of a clipped triangle has its record written at once and
// takes its colour into it.
class FaceBatch {
public:
    // shader: the lighting and sidedness of a shader whose face stage is LitAtCentroid.
    FaceBatch(const ShadingMesh& mesh, const VertexStageOutput& vs, const ShaderInputs& shader,
              const Mat4& normalFromObject)
        : mesh_(mesh), vs_(vs), shader_(shader), normalFromObject_(normalFromObject) {}

    void addInside(TileTriangle& slot, const InsideTriangle& t) {
        waiting_[count_] = {&slot, t, true};
        if (++count_ == kBatchLanes) flush();
    }
    void addClipped(TileTriangle& slot, std::uint32_t face) {
        waiting_[count_] = {&slot, InsideTriangle{}, false};
        waiting_[count_].triangle.face = face;
        if (++count_ == kBatchLanes) flush();
    }
    // Lights the faces waiting and writes their records.
    void flush();

private:
    struct Waiting {
        TileTriangle* slot;
        InsideTriangle triangle;  // only its face, for a clipped piece
        bool inside;
    };
    const ShadingMesh& mesh_;
    const VertexStageOutput& vs_;
    const ShaderInputs& shader_;
    const Mat4& normalFromObject_;
    IlluminationBatch batch_;
    Waiting waiting_[kBatchLanes];
    int count_ = 0;
};

}  // namespace shadelab::detail
