// Lighting a batch of flat faces (see face_batch.h).
#include "shadelab/render/tiled/face_batch.h"

#include <algorithm>

namespace shadelab::detail {

void FaceBatch::flush() {
    if (count_ == 0) return;
    for (int l = 0; l < kBatchLanes; ++l) {
        const Waiting& w = waiting_[std::min(l, count_ - 1)];
        const bool backFace = w.inside ? w.triangle.area > 0 : w.slot->backFace;
        const FaceLightingInput in = faceLightingInput(
            mesh_, vs_, normalFromObject_, w.triangle.face, backFace && shader_.twoSided);
        for (int c = 0; c < 3; ++c) {
            batch_.positionView[c][l] = in.centroidView[c];
            batch_.normalView[c][l] = in.normalView[c];
        }
    }
    kernels.illuminateBatch(*shader_.lighting, batch_);
    for (int l = 0; l < count_; ++l) {
        const Waiting& w = waiting_[l];
        const Vec3 colour{batch_.colour[0][l], batch_.colour[1][l], batch_.colour[2][l]};
        if (w.inside)
            writeInsideRecord<0>(*w.slot, w.triangle,
                                 _mm_setr_ps(colour.x, colour.y, colour.z, 0.0f));
        else
            w.slot->faceColour = colour;
    }
    count_ = 0;
}

}  // namespace shadelab::detail
