// The vertex stage sixteen vertices at a time, for CPUs with AVX-512 (this file is compiled with
// -mavx512f and without FMA, so that it rounds exactly like the scalar path; see
// vertex_lanes_kernel.h).
#include "shadelab/render/vertex_lanes_kernel.h"

namespace shadelab::detail {

__attribute__((flatten)) std::size_t vertexLanesAvx512(const VertexLanesJob& job, std::size_t first,
                                                       std::size_t end) {
    return vertexLanes<16>(job, first, end);
}

__attribute__((flatten)) void gouraudLanesAvx512(const GouraudLanesJob& job, std::size_t first,
                                                 std::size_t end) {
    gouraudLanes<16>(job, first, end);
}

}  // namespace shadelab::detail
