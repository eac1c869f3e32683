// The vertex stage eight vertices at a time, for CPUs with AVX2 (this file is compiled with
// -mavx2 and without FMA, so that it rounds exactly like the scalar path; see
// vertex_lanes_kernel.h).
#include "shadelab/render/vertex_lanes_kernel.h"

namespace shadelab::detail {

__attribute__((flatten)) std::size_t vertexLanesAvx2(const VertexLanesJob& job, std::size_t first,
                                                     std::size_t end) {
    return vertexLanes<8>(job, first, end);
}

__attribute__((flatten)) void gouraudLanesAvx2(const GouraudLanesJob& job, std::size_t first,
                                               std::size_t end) {
    gouraudLanes<8>(job, first, end);
}

}  // namespace shadelab::detail
