// Plots and the lateral-inhibition model of plot.h.
#include "shadelab/gallery/plot.h"

#include <algorithm>
#include <cmath>

#include "shadelab/gallery/bitmap_font.h"
#include "shadelab/gallery/canvas.h"

namespace shadelab {
namespace {

std::vector<float> gaussianBlur(const std::vector<float>& v, float sigma) {
    int radius = static_cast<int>(std::ceil(3.0f * sigma));
    std::vector<float> weights;
    float total = 0;
    for (int k = -radius; k <= radius; ++k) {
        float w = std::exp(-0.5f * static_cast<float>(k * k) / (sigma * sigma));
        weights.push_back(w);
        total += w;
    }
    int n = static_cast<int>(v.size());
    std::vector<float> out(v.size(), 0.0f);
    for (int i = 0; i < n; ++i) {
        float sum = 0;
        for (int k = -radius; k <= radius; ++k)
            sum += weights[static_cast<std::size_t>(k + radius)] *
                   v[static_cast<std::size_t>(std::clamp(i + k, 0, n - 1))];
        out[static_cast<std::size_t>(i)] = sum / total;
    }
    return out;
}

}  // namespace

std::vector<float> perceivedIntensity(const std::vector<float>& intensity, float centreSigma,
                                      float surroundSigma, float gain) {
    std::vector<float> centre = gaussianBlur(intensity, centreSigma);
    std::vector<float> surround = gaussianBlur(intensity, surroundSigma);
    std::vector<float> out(intensity.size());
    for (std::size_t i = 0; i < intensity.size(); ++i)
        out[i] = intensity[i] + gain * (centre[i] - surround[i]);
    return out;
}

IntensityProfile measureProfile(const Image& image, int row, int margin) {
    IntensityProfile p;
    p.row = row;
    int first = -1, last = -1;
    for (int x = 0; x < image.width; ++x) {
        const std::uint8_t* px = image.at(x, row);
        if (px[0] || px[1] || px[2]) {
            if (first < 0) first = x;
            last = x;
        }
    }
    if (first < 0) return p;
    p.firstColumn = first + margin;
    for (int x = first + margin; x <= last - margin; ++x)
        p.real.push_back(pixelGrey(image, x, row));
    p.perceived = perceivedIntensity(p.real, 1.0f, 6.0f, 1.5f);
    return p;
}

Image drawPlot(int width, int height, const std::vector<PlotSeries>& series,
               const std::string& xName, const std::string& yName) {
    const Vec3 ink{0.1f, 0.1f, 0.12f};
    Image image = filledImage(width, height, {1, 1, 1});
    float lo = 1e30f, hi = -1e30f;
    std::size_t samples = 0;
    for (const PlotSeries& s : series) {
        for (float v : s.values) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        samples = std::max(samples, s.values.size());
    }
    if (samples < 2 || !(hi >= lo)) return image;
    float pad = std::max((hi - lo) * 0.08f, 1.0f);
    lo -= pad;
    hi += pad;
    // The plot area: room for the y name on the left and the x name below.
    int left = 4 + kCellHeight, right = width - 4, top = 4, bottom = height - 6 - kCellHeight;
    drawLine(image, left, top, left, bottom, ink);
    drawLine(image, left, bottom, right, bottom, ink);
    drawText(image, (left + right - textWidth(xName, 1)) / 2, bottom + 4, xName, ink, 1);
    // The y name, written downwards one letter per row.
    for (std::size_t i = 0; i < yName.size(); ++i)
        drawText(image, 2, top + static_cast<int>(i) * kCellHeight, std::string(1, yName[i]), ink,
                 1);
    auto toX = [&](std::size_t i) {
        return left + 1 +
               static_cast<int>(
                   std::lround(static_cast<float>(i) * static_cast<float>(right - left - 1) /
                               static_cast<float>(samples - 1)));
    };
    auto toY = [&](float v) {
        return bottom - 1 -
               static_cast<int>(
                   std::lround((v - lo) / (hi - lo) * static_cast<float>(bottom - top - 1)));
    };
    int legendY = top + 2;
    for (const PlotSeries& s : series) {
        for (std::size_t i = 1; i < s.values.size(); ++i)
            drawLine(image, toX(i - 1), toY(s.values[i - 1]), toX(i), toY(s.values[i]), s.colour,
                     2);
        fillRect(image, right - textWidth(s.name, 1) - 16, legendY + 2, 10, 3, s.colour);
        drawText(image, right - textWidth(s.name, 1) - 2, legendY, s.name, ink, 1);
        legendY += kCellHeight + 1;
    }
    return image;
}

}  // namespace shadelab
