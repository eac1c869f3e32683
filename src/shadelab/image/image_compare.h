// Tolerant image comparison, for golden images and the reference-renderer tests.
#pragma once

#include "shadelab/image/image.h"

namespace shadelab {

struct ImageDifference {
    bool sameSize = false;
    double psnrDb = 0;                 // peak signal-to-noise ratio over all channels; inf if equal
    double fractionOverThreshold = 0;  // pixels with any channel off by more than the threshold
    int maxChannelDifference = 0;
};

ImageDifference compareImages(const Image& a, const Image& b, int threshold = 8);

// An image showing |a - b| per channel scaled by gain, for looking at where two images differ.
Image differenceImage(const Image& a, const Image& b, float gain = 8.0f);

}  // namespace shadelab
