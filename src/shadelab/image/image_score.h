// How close a student's render is to an exercise's target (scene/exercise_file.h), and where
// they differ: one function for the viewer and the page (through the web module). No PNG here:
// this file is part of the web build.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "shadelab/image/image.h"

namespace shadelab {

// Pixels within this many levels (of 255) in every channel count as matching: a slider that
// lands next to the hidden value still shows up, while rounding noise does not.
constexpr int kScoreTolerance = 2;
// How much the difference image amplifies |target - attempt|, so a one-level miss is visible.
constexpr int kDifferenceGain = 16;

struct ImageScore {
    bool sameSize = false;    // false: nothing else is filled in, the score is 0
    double matching = 0;      // share of pixels with every channel within kScoreTolerance, 0..1
    double meanAbsolute = 0;  // mean |target - attempt| over all channels, in levels of 255
    int maxDifference = 0;    // the largest channel difference, 0..255
    bool exact = false;       // every byte equal
    // width * height * 4 bytes RGBA: per channel min(255, gain * |target - attempt|), alpha 255;
    // black where they agree. Empty when the sizes differ.
    std::vector<std::uint8_t> difference;
};

// Compares two images of 8-bit RGB (alpha ignored).
ImageScore scoreImages(const Image& target, const Image& attempt);
// The same for RGBA8 buffers of width * height * 4 bytes (the page's frames; alpha ignored);
// sameSize is false when a buffer's size is not width * height * 4.
ImageScore scoreRgba(const std::uint8_t* target, std::size_t targetBytes,
                     const std::uint8_t* attempt, std::size_t attemptBytes, int width, int height);

// The score as a student reads it, in JSON: {"same_size","matching","mean_absolute","max",
// "exact"}; matching as a percentage with one decimal, floored so 100.0 means every pixel
// matches.
std::string imageScoreJson(const ImageScore& score);

}  // namespace shadelab
