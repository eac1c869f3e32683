// Every pixel explained: for the surface point seen at one pixel, the illumination model's inputs
// and terms as the renderer evaluated them (the shading method's own points, normals and
// interpolation weights), adding up to the pixel's linear value before clamping, sRGB encoding
// and rounding, and the 8-bit value written. One explanation is formatted as text (the CLI) and
// as JSON (the CLI's --json, Python, the viewer and the web page); docs/explain.md describes both.
//
// Without SSAA the pixel is its centre sample. With SSAA (ssaa x ssaa samples per pixel) every
// sample is explained, the pixel being their box-filtered mean, and the centre sample (or the
// one just below right of the centre) is the one described at the top level.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "shadelab/core/vec_math.h"
#include "shadelab/mesh/triangle_mesh.h"
#include "shadelab/scene/light.h"
#include "shadelab/scene/scene.h"

namespace shadelab {

// One light's part at one point: its vectors (world space, unit length), factors and terms.
struct LightTerm {
    int index = 0;  // in Scene::lights
    LightKind type = LightKind::Point;
    Vec3 position;   // point and spot, world space
    Vec3 direction;  // directional and spot: the way the light travels, world space
    Vec3 intensityDiffuse, intensitySpecular;  // I_d, I_s
    Vec3 attenuation{1, 0, 0};                 // (a, b, c)
    float spotCutoffDeg = 0, spotExponent = 0;
    float distance = 0;   // from the point to the light (0 for a directional light)
    float fatt = 1;       // f_att = min(1, 1/(a + b d + c d^2)), 1 for a directional light
    float spot = 1;       // the spot factor: 0 outside the cone, (cos angle)^exponent inside
    bool reached = true;  // inside the cone and N.L > 0: the light adds to the point
    Vec3 L, R, H, V, N;   // toward the light, reflected L, half vector, toward the viewer, normal
    float NdotL = 0, RdotV = 0, NdotH = 0;
    Vec3 diffuse;   // f_att spot I_d k_d O_d (N.L), per channel (zero where not reached)
    Vec3 specular;  // f_att spot I_s k_s O_s (R.V)^n or (N.H)^n, per channel
};

// The model evaluated at one point (a pixel for Phong, the centroid for flat, a vertex for
// Gouraud).
struct ExplainedPoint {
    std::string where;           // "pixel", "centroid", "vertex 0".."vertex 2"
    Vec3 position, normal;       // world space; the normal the model used (flipped for a back face)
    float weight = 1;            // its weight in the pixel's value
    Vec3 objectColour{1, 1, 1};  // O_d there: the material's, or the mesh file's colour
    Vec3 emission, ambient;      // E and I_a k_a O_d (as the terms shown ask)
    std::vector<LightTerm> lights;
    Vec3 sum;     // emission + ambient + the lights' terms, before clamping
    Vec3 colour;  // the model's result: sum clamped to [0, 1]
};

struct ExplainArrow {
    std::string name;  // "N", "V", "L0", "R0", "H0", ... (the light's index)
    Vec2 from, to;     // image pixels (x right, y down; pixel centres at .5)
};

// One sample of the pixel (the pixel itself without SSAA).
struct ExplainedSample {
    Vec2 at;  // the sample position in image pixels
    bool hit = false;
    int object = -1;     // index in Scene::objects
    long triangle = -1;  // index in the object's mesh
    bool backFace = false;
    bool clipped = false;         // a piece of a triangle the clipper cut (near plane, guard band)
    Material material;            // the draw's (an object's, or its file material's for a group)
    Vec3 position, normal, view;  // world space, at the sample (normal as shaded, V unit)
    std::vector<ExplainedPoint> points;  // where the model was evaluated, and their weights
    Vec3 emission, ambient;              // the weighted terms at the sample
    std::vector<LightTerm> lights;       // the weighted terms; vectors at the sample's point
    Vec3 total;   // linear, before clamping (Gouraud: the interpolated clamped vertex colours)
    Vec3 colour;  // the sample's colour as the frame buffer holds it (background where no hit)
};

struct PixelExplanation {
    int x = 0, y = 0;
    int width = 0, height = 0;
    ShadingMode shading = ShadingMode::Phong;
    Interpolation interpolation = Interpolation::Perspective;
    SpecularModel specular = SpecularModel::Phong;
    bool twoSided = true;
    bool srgb = false;
    int ssaa = 1;
    TermMask terms;
    Vec3 background;
    float backgroundAlpha = 1;
    bool defaultLight = false;  // the scene has no lights: the renderer's one default light
    std::vector<ExplainedSample> samples;  // ssaa * ssaa, row by row
    // The sample the pixel is described by (its hit, object, point, terms, arrows): the centre
    // one, (ssaa / 2, ssaa / 2), the one at or just below right of the pixel's centre.
    int mainSample = 0;
    bool hit = false;   // the main sample's
    Material material;  // the main sample's draw's; the first object's where nothing is hit
    // The value the resolve encodes, before clamping: without SSAA the main sample's total (the
    // model's unclamped sum; the background where nothing is hit); with SSAA the box-filtered
    // mean of the samples' colours (each clamped by the model, as the renderer stores them);
    // with an alpha channel the straight colour of alpha_resolve.h.
    Vec3 total;
    Vec3 clamped;     // total clamped to [0, 1]
    Vec3 encoded;     // after sRGB encoding (equal to clamped without --srgb), before rounding
    float alpha = 1;  // the pixel's opacity (below 1 only with a background alpha below 1)
    std::array<std::uint8_t, 4> pixel{0, 0, 0, 255};  // the 8-bit RGBA value written
    bool hasAlpha = false;             // the image is RGBA (a background alpha below 1)
    std::vector<ExplainArrow> arrows;  // at the main sample's point
};

// Explains pixel (x, y) (0,0 the top-left pixel) of the image render(scene, meshes) makes;
// meshes[i] is the mesh of scene.objects[i]. Throws Error(Usage) for a pixel outside the image
// (the message names its size).
PixelExplanation explainPixel(const Scene& scene, const std::vector<TriangleMesh>& meshes, int x,
                              int y);

// The explanation for people: aligned columns, the equation with its numbers per channel.
std::string explanationText(const PixelExplanation& e);

// The same as a JSON object (docs/explain.md lists its keys), one line, ending without newline.
std::string explanationJson(const PixelExplanation& e);

}  // namespace shadelab
