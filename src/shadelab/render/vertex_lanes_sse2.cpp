// The vertex stage four vertices at a time, for any x86-64 CPU (see vertex_lanes_kernel.h); and
// the run-time choice between it and the AVX2 one.
#include <cstdlib>
#include <string_view>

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
#if defined(__x86_64__) || defined(__i386__)
    const char* forced = std::getenv("SHADELAB_ISA");
    if (std::string_view(forced ? forced : "") != "sse2" && __builtin_cpu_supports("avx2"))
        return detail::vertexLanesAvx2;
#endif
    return detail::vertexLanesSse2;
}

GouraudLanesFn gouraudLanesForThisCpu() {
    return vertexLanesForThisCpu() == detail::vertexLanesAvx2 ? detail::gouraudLanesAvx2
                                                              : detail::gouraudLanesSse2;
}

}  // namespace shadelab
