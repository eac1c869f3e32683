// The generated meshes of gallery_meshes.h.
#include "shadelab/gallery/gallery_meshes.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace shadelab {
namespace {

void addQuad(TriangleMesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    m.triangles.push_back({a, b, c});
    m.triangles.push_back({a, c, d});
}

// Columns of vertices at xs with heights zs, two rows (y = -1 and y = 1), quads between.
TriangleMesh sheetFromProfile(const std::vector<float>& xs, const std::vector<float>& zs) {
    TriangleMesh m;
    for (std::size_t i = 0; i < xs.size(); ++i) {
        m.positions.push_back({xs[i], -1, zs[i]});
        m.positions.push_back({xs[i], 1, zs[i]});
    }
    for (std::uint32_t i = 0; i + 1 < xs.size(); ++i)
        addQuad(m, 2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1);
    return m;
}

}  // namespace

TriangleMesh makeTJunctionMesh() {
    TriangleMesh m;
    // Left half: (-1, -1) (0, -1) (0, 1) (-1, 1), split along its diagonal.
    m.positions = {{-1, -1, 0}, {0, -1, 0}, {0, 1, 0}, {-1, 1, 0}};
    addQuad(m, 0, 1, 2, 3);
    // Right half: columns x = 0 and x = 1 at y = -1, -0.5, 0, 0.5, 1.
    std::uint32_t first = static_cast<std::uint32_t>(m.positions.size());
    for (int j = 0; j <= 4; ++j) {
        float y = -1.0f + 0.5f * static_cast<float>(j);
        m.positions.push_back({0, y, 0});
        m.positions.push_back({1, y, 0});
    }
    for (std::uint32_t j = 0; j < 4; ++j) {
        std::uint32_t a = first + 2 * j;
        addQuad(m, a, a + 1, a + 3, a + 2);
    }
    return m;
}

TriangleMesh makeMachFacets() {
    std::vector<float> xs, zs;
    const int facets = 8;
    for (int i = 0; i <= facets; ++i) {
        float theta = radians(-70.0f + 140.0f * static_cast<float>(i) / facets);
        xs.push_back(std::sin(theta));
        zs.push_back(std::cos(theta));
    }
    return sheetFromProfile(xs, zs);
}

TriangleMesh makeCorrugatedSheet(bool subdivided) {
    std::vector<float> xs, zs;
    const int strips = 6;
    for (int i = 0; i <= strips; ++i) {
        float x = -1.5f + 0.5f * static_cast<float>(i);
        float z = i % 2 ? 0.25f : 0.0f;
        if (subdivided && i > 0) {
            xs.push_back((xs.back() + x) * 0.5f);
            zs.push_back(0.125f);
        }
        xs.push_back(x);
        zs.push_back(z);
    }
    return sheetFromProfile(xs, zs);
}

TriangleMesh makeIrregularCap() {
    // Column and row boundaries: widths 0.4 0.15 0.35 0.1 0.35 0.15 0.3 0.2 and 0.3 0.45 0.15
    // 0.4 0.1 0.35 0.25.
    const std::vector<float> xs = {-1, -0.6f, -0.45f, -0.1f, 0, 0.35f, 0.5f, 0.8f, 1};
    const std::vector<float> ys = {-1, -0.7f, -0.25f, -0.1f, 0.3f, 0.4f, 0.75f, 1};
    TriangleMesh m;
    auto add = [&m](float x, float y) {
        float z = kCapCentre.z + std::sqrt(kCapRadius * kCapRadius - x * x - y * y);
        m.positions.push_back({x, y, z});
        return static_cast<std::uint32_t>(m.positions.size() - 1);
    };
    const std::size_t nx = xs.size();
    for (float y : ys)
        for (float x : xs) add(x, y);
    const int fanPoints = 4;
    for (std::size_t j = 0; j + 1 < ys.size(); ++j) {
        for (std::size_t i = 0; i + 1 < nx; ++i) {
            // Corners counter-clockwise from the bottom left, with their xy.
            std::array<std::uint32_t, 4> p = {static_cast<std::uint32_t>(j * nx + i),
                                              static_cast<std::uint32_t>(j * nx + i + 1),
                                              static_cast<std::uint32_t>((j + 1) * nx + i + 1),
                                              static_cast<std::uint32_t>((j + 1) * nx + i)};
            std::size_t type = (i * 5 + j * 3 + i * j) % 5;
            std::size_t a = (i + 2 * j) % 4;  // the corner the fan or the point leans to
            auto corner = [&](std::size_t k) { return p[(a + k) % 4]; };
            // A point at (u, v) in the frame of corner a: u along its edge to the next corner,
            // v along its edge to the previous one.
            auto local = [&](float u, float v) {
                Vec3 o = m.positions[corner(0)];
                Vec3 du = m.positions[corner(1)] - o, dv = m.positions[corner(3)] - o;
                return add(o.x + u * du.x + v * dv.x, o.y + u * du.y + v * dv.y);
            };
            if (type == 0 || type == 1) {
                if (type == 0) {
                    m.triangles.push_back({p[0], p[1], p[2]});
                    m.triangles.push_back({p[0], p[2], p[3]});
                } else {
                    m.triangles.push_back({p[0], p[1], p[3]});
                    m.triangles.push_back({p[1], p[2], p[3]});
                }
            } else if (type == 2) {
                std::uint32_t e = local(0.2f, 0.3f);
                for (std::size_t k = 0; k < 4; ++k)
                    m.triangles.push_back({p[k], p[(k + 1) % 4], e});
            } else {
                // An arc of points at 0.6 from corner a: a fan of thin triangles at a, another
                // at the opposite corner.
                std::vector<std::uint32_t> arc = {corner(1)};
                for (int k = 1; k <= fanPoints; ++k) {
                    float theta = 1.5707964f * static_cast<float>(k) / (fanPoints + 1);
                    arc.push_back(local(0.6f * std::cos(theta), 0.6f * std::sin(theta)));
                }
                arc.push_back(corner(3));
                for (std::size_t k = 0; k + 1 < arc.size(); ++k) {
                    m.triangles.push_back({corner(0), arc[k], arc[k + 1]});
                    m.triangles.push_back({corner(2), arc[k + 1], arc[k]});
                }
            }
        }
    }
    return m;
}

Vec3 capTrueNormal(Vec3 p) { return normalizeOrZero(p - kCapCentre); }

NormalErrors capNormalErrors(const TriangleMesh& mesh, NormalMethod method) {
    std::vector<Vec3> normals = computeVertexNormals(mesh, method);
    NormalErrors e;
    double sum = 0;
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        Vec3 p = mesh.positions[v];
        float c = std::clamp(dot(normals[v], capTrueNormal(p)), -1.0f, 1.0f);
        float deg = degrees(std::acos(c));
        bool inside = std::fabs(p.x) < 0.999f && std::fabs(p.y) < 0.999f;
        e.degrees.push_back(deg);
        e.interior.push_back(inside);
        if (!inside) continue;
        sum += static_cast<double>(deg);
        e.maxDeg = std::max(e.maxDeg, static_cast<double>(deg));
        ++e.interiorCount;
    }
    e.meanDeg = e.interiorCount ? sum / e.interiorCount : 0;
    return e;
}

std::vector<GalleryMeshFile> galleryMeshFiles() {
    return {
        {"meshes/tjunction.obj", makeTJunctionMesh(),
         "Three T-junctions on the edge x = 0 (gallery figure 11); made by makeTJunctionMesh()"},
        {"meshes/mach_facets.obj", makeMachFacets(),
         "Eight facets of a half cylinder (gallery figure 9); made by makeMachFacets()"},
        {"meshes/corrugated.obj", makeCorrugatedSheet(false),
         "A corrugated sheet whose averaged vertex normals are all +Z (gallery figure 12)"},
        {"meshes/corrugated_subdivided.obj", makeCorrugatedSheet(true),
         "The corrugated sheet with each slope split at its middle (gallery figure 12)"},
        {"meshes/irregular_cap.obj", makeIrregularCap(),
         "An irregularly triangulated patch of a sphere of radius 2 centred at (0, 0, -1.5) "
         "(gallery figure 12); made by makeIrregularCap()"},
    };
}

}  // namespace shadelab
