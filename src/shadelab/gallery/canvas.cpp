// The drawing primitives of canvas.h.
#include "shadelab/gallery/canvas.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace shadelab {
namespace {

std::uint8_t toByte(float v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

}  // namespace

void setPixel(Image& image, int x, int y, Vec3 colour) {
    if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
    std::uint8_t* p = image.at(x, y);
    p[0] = toByte(colour.x);
    p[1] = toByte(colour.y);
    p[2] = toByte(colour.z);
}

Vec3 pixelColour(const Image& image, int x, int y) {
    const std::uint8_t* p = image.at(x, y);
    return Vec3(p[0], p[1], p[2]) / 255.0f;
}

float pixelGrey(const Image& image, int x, int y) {
    const std::uint8_t* p = image.at(x, y);
    return (static_cast<float>(p[0]) + static_cast<float>(p[1]) + static_cast<float>(p[2])) / 3.0f;
}

Image filledImage(int width, int height, Vec3 colour) {
    Image image(width, height);
    fillRect(image, 0, 0, width, height, colour);
    return image;
}

void fillRect(Image& image, int x, int y, int width, int height, Vec3 colour) {
    int x0 = std::max(x, 0), y0 = std::max(y, 0);
    int x1 = std::min(x + width, image.width), y1 = std::min(y + height, image.height);
    for (int py = y0; py < y1; ++py)
        for (int px = x0; px < x1; ++px) setPixel(image, px, py, colour);
}

void strokeRect(Image& image, int x, int y, int width, int height, Vec3 colour) {
    fillRect(image, x, y, width, 1, colour);
    fillRect(image, x, y + height - 1, width, 1, colour);
    fillRect(image, x, y, 1, height, colour);
    fillRect(image, x + width - 1, y, 1, height, colour);
}

void drawLine(Image& image, int x0, int y0, int x1, int y1, Vec3 colour, int thickness) {
    // Bresenham over the major axis; thickness is a square brush centred on the line.
    int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
    int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    int error = dx + dy;
    int half = (thickness - 1) / 2;
    for (;;) {
        fillRect(image, x0 - half, y0 - half, thickness, thickness, colour);
        if (x0 == x1 && y0 == y1) break;
        int e2 = 2 * error;
        if (e2 >= dy) {
            error += dy;
            x0 += sx;
        }
        if (e2 <= dx) {
            error += dx;
            y0 += sy;
        }
    }
}

void drawMarker(Image& image, int x, int y, int radius, Vec3 colour) {
    const Vec3 outline{0, 0, 0};
    for (int pass = 0; pass < 2; ++pass) {
        Vec3 c = pass == 0 ? outline : colour;
        int thickness = pass == 0 ? 3 : 1;
        drawLine(image, x - radius, y, x + radius, y, c, thickness);
        drawLine(image, x, y - radius, x, y + radius, c, thickness);
        // The ring, as a polygon of 24 sides.
        for (int i = 0; i < 24; ++i) {
            float a0 = 2 * kPi * static_cast<float>(i) / 24.0f;
            float a1 = 2 * kPi * static_cast<float>(i + 1) / 24.0f;
            float r = static_cast<float>(radius);
            drawLine(image, x + static_cast<int>(std::lround(r * std::cos(a0))),
                     y + static_cast<int>(std::lround(r * std::sin(a0))),
                     x + static_cast<int>(std::lround(r * std::cos(a1))),
                     y + static_cast<int>(std::lround(r * std::sin(a1))), c, thickness);
        }
    }
}

void blit(Image& target, const Image& source, int x, int y) {
    for (int sy = 0; sy < source.height; ++sy) {
        int ty = y + sy;
        if (ty < 0 || ty >= target.height) continue;
        for (int sx = 0; sx < source.width; ++sx) {
            int tx = x + sx;
            if (tx < 0 || tx >= target.width) continue;
            std::copy_n(source.at(sx, sy), 3, target.at(tx, ty));
        }
    }
}

Image crop(const Image& source, int x, int y, int width, int height) {
    Image out(width, height);
    blit(out, source, -x, -y);
    return out;
}

Image zoomNearest(const Image& source, int factor) {
    factor = std::max(factor, 1);
    Image out(source.width * factor, source.height * factor);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            std::copy_n(source.at(x / factor, y / factor), 3, out.at(x, y));
    return out;
}

}  // namespace shadelab
