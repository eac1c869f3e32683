// The vertex stage four vertices at a time, for any x86-64 CPU (see vertex_lanes_kernel.h).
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

}  // namespace shadelab
