// The vertex stage four vertices at a time, for any x86-64 CPU (see vertex_lanes_kernel.h); and
// the run-time choice between it and the AVX2 and AVX-512 ones.
#include "shadelab/core/cpu_features.h"
#include "shadelab/render/vertex_lanes_kernel.h"

namespace shadelab {

namespace detail {

__attribute__((flatten)) std::size_t vertexLanesSse2(const VertexLanesJob& job, std::size_t first,
                                                     std::size_t end) {
    return vertexLanes<4>(job, first, end);
}

__attribute__((flatten)) void gouraudLanesSse2(const GouraudLanesJob& job, std::size_t first,
                                               std::size_t end) {
    gouraudLanes<4>(job, first, end);
}

}  // namespace detail

VertexLanesFn vertexLanesForThisCpu() {
    if (useAvx512Kernels()) return detail::vertexLanesAvx512;
    return useAvx2Kernels() ? detail::vertexLanesAvx2 : detail::vertexLanesSse2;
}

GouraudLanesFn gouraudLanesForThisCpu() {
    if (useAvx512Kernels()) return detail::gouraudLanesAvx512;
    return useAvx2Kernels() ? detail::gouraudLanesAvx2 : detail::gouraudLanesSse2;
}

}  // namespace shadelab
