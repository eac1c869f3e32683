// Small meshes built in code, so that renderer tests depend on no reader.
#pragma once

#include <cmath>
#include <cstdint>

#include "shadelab/core/vec_math.h"
#include "shadelab/mesh/triangle_mesh.h"

namespace shadelab::testing {

// The square [-s, s]^2 in the plane z = 0, facing +Z, as n x n cells of two triangles.
inline TriangleMesh gridQuad(float s, int n = 1) {
    TriangleMesh m;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
            m.positions.push_back({-s + 2 * s * i / n, -s + 2 * s * j / n, 0});
    auto id = [&](int i, int j) { return std::uint32_t(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    return m;
}

// UV sphere of radius 1 with one vertex per pole, counter-clockwise seen from outside.
inline TriangleMesh uvSphere(int stacks, int slices) {
    TriangleMesh m;
    m.positions.push_back({0, 1, 0});
    for (int i = 1; i < stacks; ++i) {
        float phi = 3.14159265f * i / stacks;
        for (int j = 0; j < slices; ++j) {
            float theta = 2 * 3.14159265f * j / slices;
            m.positions.push_back(
                {std::sin(phi) * std::cos(theta), std::cos(phi), -std::sin(phi) * std::sin(theta)});
        }
    }
    m.positions.push_back({0, -1, 0});
    auto ring = [&](int i, int j) { return std::uint32_t(1 + (i - 1) * slices + (j % slices)); };
    std::uint32_t south = std::uint32_t(m.positions.size() - 1);
    // Band by band, as makeSphere (mesh/primitives.cpp).
    for (int j = 0; j < slices; ++j) m.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
    for (int i = 1; i + 1 < stacks; ++i)
        for (int j = 0; j < slices; ++j) {
            m.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
            m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
        }
    for (int j = 0; j < slices; ++j)
        m.triangles.push_back({ring(stacks - 1, j), south, ring(stacks - 1, j + 1)});
    return m;
}

// The cube [-1, 1]^3, 8 shared corners, outward counter-clockwise triangles.
inline TriangleMesh cube() {
    TriangleMesh m;
    for (int i = 0; i < 8; ++i)
        m.positions.push_back(
            {(i & 1) ? 1.0f : -1.0f, (i & 2) ? 1.0f : -1.0f, (i & 4) ? 1.0f : -1.0f});
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        m.triangles.push_back({std::uint32_t(q[0]), std::uint32_t(q[1]), std::uint32_t(q[2])});
        m.triangles.push_back({std::uint32_t(q[0]), std::uint32_t(q[2]), std::uint32_t(q[3])});
    }
    return m;
}

// `triangles` triangles around one position, each corner with a file normal of its own: the
// case that once made the shading-mesh build quadratic (tests/mesh and bench/mesh_ops.cpp).
inline TriangleMesh normalPerCornerAroundOneVertex(std::uint32_t triangles) {
    TriangleMesh m;
    m.positions = {{0, 0, 0}};
    for (std::uint32_t i = 0; i < triangles; ++i) {
        float a = static_cast<float>(i) * 6e-5f;
        m.positions.push_back({std::cos(a), std::sin(a), 0});
        m.positions.push_back({std::cos(a + 1e-5f), std::sin(a + 1e-5f), 0});
        m.normals.push_back(normalizeOrZero({std::cos(a), std::sin(a), 1}));
        m.triangles.push_back({0, 2 * i + 1, 2 * i + 2});
        m.normalTriangles.push_back({i, i, i});
    }
    return m;
}

}  // namespace shadelab::testing
