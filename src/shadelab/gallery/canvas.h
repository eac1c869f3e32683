// Drawing into an Image for figures: rectangles, lines, markers, copies, crops and nearest-
// neighbour zooms. Colours are linear RGB in [0, 1], written as rounded 8-bit values; every
// function clips to the image, so callers may draw partly outside it.
#pragma once

#include "shadelab/core/vec_math.h"
#include "shadelab/image/image.h"

namespace shadelab {

// The pixel (x, y) set to colour; nothing when it lies outside the image.
void setPixel(Image& image, int x, int y, Vec3 colour);
// Channel values of pixel (x, y) in [0, 1].
Vec3 pixelColour(const Image& image, int x, int y);
// Grey value of pixel (x, y): the mean of its channels, in [0, 255].
float pixelGrey(const Image& image, int x, int y);

// An image of width x height filled with colour.
Image filledImage(int width, int height, Vec3 colour);
void fillRect(Image& image, int x, int y, int width, int height, Vec3 colour);
// A one-pixel rectangle outline.
void strokeRect(Image& image, int x, int y, int width, int height, Vec3 colour);
// A line from (x0, y0) to (x1, y1) with Bresenham's algorithm, thickness pixels wide.
void drawLine(Image& image, int x0, int y0, int x1, int y1, Vec3 colour, int thickness = 1);
// A ring-and-cross marker of the given radius centred on (x, y), drawn in colour over a dark
// outline so that it shows on bright and dark pixels alike.
void drawMarker(Image& image, int x, int y, int radius, Vec3 colour);

// Copies source into target with source's top-left corner at (x, y).
void blit(Image& target, const Image& source, int x, int y);
// The width x height region of source whose top-left corner is (x, y); outside pixels are black.
Image crop(const Image& source, int x, int y, int width, int height);
// Each pixel repeated factor x factor times (factor >= 1).
Image zoomNearest(const Image& source, int factor);

}  // namespace shadelab
