// Turning linear colour values into 8-bit output.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace shadelab {

// The sRGB transfer function (IEC 61966-2-1), for a linear value in [0, 1].
inline float linearToSrgb(float v) {
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

// Clamp to [0, 1], then round to the nearest of 256 levels. NaN maps to 0.
inline std::uint8_t quantize(float v) {
    if (!(v > 0.0f)) return 0;
    v = std::min(v, 1.0f);
    // v * 255 + 0.5 is positive here, so truncation is the floor (and one instruction).
    return static_cast<std::uint8_t>(static_cast<int>(v * 255.0f + 0.5f));
}

// One linear sample to 8-bit output: quantize() clamps; the sRGB curve needs a clamped input.
inline void encodePixel(float r, float g, float b, bool srgb, std::uint8_t* out) {
    const float c[3] = {r, g, b};
    if (srgb)
        for (int k = 0; k < 3; ++k) out[k] = quantize(linearToSrgb(std::clamp(c[k], 0.0f, 1.0f)));
    else
        for (int k = 0; k < 3; ++k) out[k] = quantize(c[k]);
}

}  // namespace shadelab
