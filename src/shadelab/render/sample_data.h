// The per-sample data of a frame beside its colour: which object each sample shows, and the
// eye-space position and normal of the surface there. Drawn only when a frame asks for an alpha
// channel or a data image (render/data_images.h), by a pass of its own over the same set-up
// triangles, so a frame that asks for neither runs none of it.
#pragma once

#include <cstdint>
#include <vector>

#include "shadelab/core/huge_page_allocator.h"
#include "shadelab/core/vec_math.h"
#include "shadelab/mesh/normals.h"
#include "shadelab/raster/rasterizer.h"
#include "shadelab/render/frame_target.h"

namespace shadelab::detail {

// One entry per sample (ssaa times the image size in each direction), row 0 at the top.
struct SampleData {
    int width = 0, height = 0;
    HugeVector<std::int32_t> object;  // index of the scene object; -1: the background
    HugeVector<Vec3> positionView;    // eye space, where object >= 0
    HugeVector<Vec3> normalView;      // the unit shading normal in eye space, where object >= 0
    DepthBuffer depth{0, 0};

    bool covered(std::size_t sample) const { return object[sample] >= 0; }
};

// What the data pass draws of one object.
struct SampleDataDraw {
    const ShadingMesh* mesh;
    DrawParams draw;
};

// Draws every object in order into out, sized width x height samples: the set-up (clipping,
// culling) and the reference rasterizer's coverage, fill rule and depth test, so a sample is
// covered here exactly where the colour pass of either pipeline drew it (they give the same
// image). Positions and normals are interpolated with perspective-correct weights whatever the
// interpolation mode of the colour. flatNormals: the face normal (flat shading) rather than the
// interpolated vertex normal; twoSided: a back face's normal is negated, as the shaders light it.
void drawSampleData(const std::vector<SampleDataDraw>& draws, int width, int height,
                    bool flatNormals, bool twoSided, int threads, SampleData& out);

}  // namespace shadelab::detail
