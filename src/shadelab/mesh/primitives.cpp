// Construction and spec parsing of the built-in meshes.
#include "shadelab/mesh/primitives.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <vector>

#include "shadelab/core/error.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/mesh/reader_support.h"

namespace shadelab {

static_assert(2ull * kMaxPrimitiveSegments * kMaxPrimitiveSegments <= kMaxMeshTriangles,
              "the largest sphere or plane must stay within the mesh limits");

namespace {

// Quad a b c d, counter-clockwise seen from its front, as two triangles sharing the diagonal ac.
void addQuad(TriangleMesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c,
             std::uint32_t d) {
    mesh.triangles.push_back({a, b, c});
    mesh.triangles.push_back({a, c, d});
}

}  // namespace

TriangleMesh makeSphere(int stacks, int slices) {
    TriangleMesh mesh;
    const auto ringCount = static_cast<std::uint32_t>(stacks - 1);
    const auto ringSize = static_cast<std::uint32_t>(slices);
    mesh.positions.reserve(2 + ringCount * ringSize);
    mesh.triangles.reserve(2 * ringSize * ringCount);

    // Ring r (1-based) sits at polar angle phi = pi r / stacks from +Y; the azimuth theta starts
    // on +X and turns towards -Z, so that seen from outside "right" is +theta and "down" is +r.
    // A quad (r, s), (r + 1, s), (r + 1, s + 1), (r, s + 1) is then counter-clockwise. (The
    // layout and triangle order are those of the renderer tests' uvSphere, so that a scene's
    // "sphere:N:M" and a test's sphere rasterize identically.)
    mesh.positions.push_back({0, 1, 0});
    for (std::uint32_t r = 1; r <= ringCount; ++r) {
        float phi = kPi * static_cast<float>(r) / static_cast<float>(stacks);
        for (std::uint32_t s = 0; s < ringSize; ++s) {
            float theta = 2.0f * kPi * static_cast<float>(s) / static_cast<float>(slices);
            mesh.positions.push_back(
                {std::sin(phi) * std::cos(theta), std::cos(phi), -std::sin(phi) * std::sin(theta)});
        }
    }
    const auto south = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.push_back({0, -1, 0});

    auto ring = [&](std::uint32_t r, std::uint32_t s) {
        return 1 + (r - 1) * ringSize + s % ringSize;
    };
    // Triangles band by band, in the order of the vertices they use: consecutive triangles share
    // cache lines of vertex data (slice by slice, each quad's vertices would be a whole ring away
    // from the last quad's).
    for (std::uint32_t s = 0; s < ringSize; ++s)
        mesh.triangles.push_back({0, ring(1, s), ring(1, s + 1)});
    for (std::uint32_t r = 1; r < ringCount; ++r)
        for (std::uint32_t s = 0; s < ringSize; ++s)
            addQuad(mesh, ring(r, s), ring(r + 1, s), ring(r + 1, s + 1), ring(r, s + 1));
    for (std::uint32_t s = 0; s < ringSize; ++s)
        mesh.triangles.push_back({ring(ringCount, s), south, ring(ringCount, s + 1)});
    return mesh;
}

TriangleMesh makeCube() {
    TriangleMesh mesh;
    // Vertex i has x = +1 if bit 0 is set, y = +1 for bit 1, z = +1 for bit 2 (else -1).
    for (int i = 0; i < 8; ++i) {
        mesh.positions.push_back(
            {i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f});
    }
    addQuad(mesh, 0, 4, 6, 2);  // -X
    addQuad(mesh, 5, 1, 3, 7);  // +X
    addQuad(mesh, 0, 1, 5, 4);  // -Y
    addQuad(mesh, 2, 6, 7, 3);  // +Y
    addQuad(mesh, 0, 2, 3, 1);  // -Z
    addQuad(mesh, 4, 5, 7, 6);  // +Z
    return mesh;
}

TriangleMesh makePlane(int divisions) {
    TriangleMesh mesh;
    const auto n = static_cast<std::uint32_t>(divisions);
    mesh.positions.reserve((n + 1) * (n + 1));
    mesh.triangles.reserve(2 * n * n);
    for (std::uint32_t j = 0; j <= n; ++j) {
        for (std::uint32_t i = 0; i <= n; ++i) {
            float x = -1.0f + 2.0f * static_cast<float>(i) / static_cast<float>(n);
            float y = -1.0f + 2.0f * static_cast<float>(j) / static_cast<float>(n);
            mesh.positions.push_back({x, y, 0.0f});
        }
    }
    auto at = [&](std::uint32_t i, std::uint32_t j) { return j * (n + 1) + i; };
    for (std::uint32_t j = 0; j < n; ++j) {
        for (std::uint32_t i = 0; i < n; ++i) {
            addQuad(mesh, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
        }
    }
    return mesh;
}

TriangleMesh makeTorus(float majorRadius, float minorRadius) {
    TriangleMesh mesh;
    constexpr std::uint32_t kRings = kTorusRings, kSides = kTorusSides;
    mesh.positions.reserve(kRings * kSides);
    mesh.triangles.reserve(2 * kRings * kSides);
    // p(u, v) = (R + r cos v) e(u) + r sin v Y with e(u) = (sin u, 0, cos u). At u = v = 0,
    // dp/du points along +X and dp/dv along +Y, and X x Y = Z is the outward normal there, so
    // quads in the order (u, v), (u + 1, v), (u + 1, v + 1), (u, v + 1) face outwards.
    for (std::uint32_t i = 0; i < kRings; ++i) {
        float u = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(kRings);
        for (std::uint32_t j = 0; j < kSides; ++j) {
            float v = 2.0f * kPi * static_cast<float>(j) / static_cast<float>(kSides);
            float distance = majorRadius + minorRadius * std::cos(v);
            mesh.positions.push_back(
                {distance * std::sin(u), minorRadius * std::sin(v), distance * std::cos(u)});
        }
    }
    auto at = [&](std::uint32_t i, std::uint32_t j) { return (i % kRings) * kSides + j % kSides; };
    for (std::uint32_t i = 0; i < kRings; ++i) {
        for (std::uint32_t j = 0; j < kSides; ++j) {
            addQuad(mesh, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
        }
    }
    return mesh;
}

namespace {

constexpr std::string_view kPrimitiveNames[] = {"sphere", "cube", "plane", "torus"};

std::vector<std::string_view> splitSpec(std::string_view spec) {
    std::vector<std::string_view> parts;
    for (;;) {
        std::size_t colon = spec.find(':');
        parts.push_back(spec.substr(0, colon));
        if (colon == std::string_view::npos) return parts;
        spec.remove_prefix(colon + 1);
    }
}

[[noreturn]] void failSpec(const std::string& spec, const std::string& message) {
    throwInputError(spec + ": " + message);
}

int parseSegments(const std::string& spec, std::string_view text, const char* what, int min) {
    int value = 0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size() || value < min ||
        value > kMaxPrimitiveSegments) {
        failSpec(spec, std::string(what) + " must be a whole number from " + std::to_string(min) +
                           " to " + std::to_string(kMaxPrimitiveSegments));
    }
    return value;
}

float parseRadius(const std::string& spec, std::string_view text, const char* what) {
    float value = 0;
    if (!detail::parseFloat(text, value) || !std::isfinite(value) || !(value > 0.0f)) {
        failSpec(spec, std::string(what) + " must be a positive number");
    }
    return value;
}

}  // namespace

bool namesPrimitive(std::string_view spec) {
    std::string_view name = spec.substr(0, spec.find(':'));
    for (std::string_view primitive : kPrimitiveNames) {
        if (name == primitive) return true;
    }
    return false;
}

TriangleMesh makePrimitive(const std::string& spec) {
    std::vector<std::string_view> parts = splitSpec(spec);
    std::string_view name = parts[0];
    std::size_t parameters = parts.size() - 1;
    if (name == "sphere") {
        if (parameters > 2) failSpec(spec, "too many parameters (sphere[:STACKS[:SLICES]])");
        int stacks = parameters >= 1 ? parseSegments(spec, parts[1], "stacks", 2) : 32;
        int slices = parameters >= 2 ? parseSegments(spec, parts[2], "slices", 3)
                                     : std::min(2 * stacks, kMaxPrimitiveSegments);
        return makeSphere(stacks, slices);
    }
    if (name == "cube") {
        if (parameters > 0) failSpec(spec, "cube takes no parameters");
        return makeCube();
    }
    if (name == "plane") {
        if (parameters > 1) failSpec(spec, "too many parameters (plane[:DIVISIONS])");
        return makePlane(parameters == 1 ? parseSegments(spec, parts[1], "divisions", 1) : 1);
    }
    if (name == "torus") {
        if (parameters > 2) failSpec(spec, "too many parameters (torus[:MAJOR[:MINOR]])");
        float major = parameters >= 1 ? parseRadius(spec, parts[1], "major radius") : 1.0f;
        float minor = parameters >= 2 ? parseRadius(spec, parts[2], "minor radius") : 0.35f * major;
        return makeTorus(major, minor);
    }
    failSpec(spec, "unknown primitive (expected sphere, cube, plane or torus)");
}

}  // namespace shadelab
