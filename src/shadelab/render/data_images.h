// Data images beside the colour image: per pixel, the depth, the shading normal and the object
// that the pixel shows, from the data pass of the same frame (sample_data.h), so that they align
// with the colour image pixel for pixel.
#pragma once

#include <cstdint>
#include <vector>

#include "shadelab/core/vec_math.h"

namespace shadelab {

// One value per pixel, row 0 at the top. A pixel shows one of its ssaa x ssaa samples: the
// covered one nearest the pixel's centre (the first in row order among equally near ones), so
// a pixel has data wherever any of its samples is covered, which is wherever the colour image
// is not wholly background (its alpha is above 0). Data are not filtered: an average of two
// objects' ids, or of a near and a far depth, would be neither.
struct DataImages {
    int width = 0, height = 0;
    // Planar eye-space depth -z_eye (the distance from the eye's plane, not from the eye), in
    // scene units; +infinity for the background.
    std::vector<float> depth;
    // The unit shading normal in eye space (x right, y up, z towards the viewer): the face normal
    // with flat shading, else the interpolated vertex normal; negated on a back face lit
    // two-sided, as the shaders light it. (0, 0, 0) for the background.
    std::vector<Vec3> normal;
    // The index of the scene object (the scene file's [[object]] order); -1 for the background.
    std::vector<std::int32_t> objectId;
    // The camera's clip planes: the depth a 16-bit PNG maps to its range.
    float nearPlane = 0, farPlane = 0;
};

namespace detail {

struct SampleData;

// Fills out from the data pass's samples (ssaa x ssaa per pixel).
void dataImagesFromSamples(const SampleData& samples, int ssaa, DataImages& out);

}  // namespace detail

}  // namespace shadelab
