// Line plots drawn into an Image (figure 9), and the centre-surround model of lateral inhibition
// that turns the intensity along a line into the intensity the eye perceives there.
#pragma once

#include <string>
#include <vector>

#include "shadelab/core/vec_math.h"
#include "shadelab/image/image.h"

namespace shadelab {

struct PlotSeries {
    std::vector<float> values;  // one per x step, plotted left to right
    Vec3 colour;
    std::string name;  // for the legend
};

// A width x height plot with axes, the series as polylines scaled to a shared y range (their
// minimum to maximum, padded), a legend and the axis names.
Image drawPlot(int width, int height, const std::vector<PlotSeries>& series,
               const std::string& xName, const std::string& yName);

// Perceived intensity as the input plus gain times a difference of Gaussians (a narrow centre
// of centreSigma samples minus a wide surround of surroundSigma), the classic model of lateral
// inhibition in the retina: flat regions are unchanged, and at an edge the bright side is seen
// brighter and the dark side darker (Mach bands). Samples beyond the ends repeat the end ones.
std::vector<float> perceivedIntensity(const std::vector<float>& intensity, float centreSigma,
                                      float surroundSigma, float gain);

struct IntensityProfile {
    int row = 0, firstColumn = 0;  // the profile covers columns firstColumn, firstColumn + 1, ...
    std::vector<float> real;       // grey level 0..255 of each pixel
    std::vector<float> perceived;  // perceivedIntensity(real, 1, 6, 1.5)
};

// The profile along `row` of image over the columns that are not background (any channel non-
// zero), less margin pixels at each end.
IntensityProfile measureProfile(const Image& image, int row, int margin);

}  // namespace shadelab
