// Splitting the polygon faces of OBJ, OFF and PLY files into triangles: the fan from the first
// corner where it is valid, else ear clipping in the face's best-fit plane (Newell's normal).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "shadelab/mesh/triangle_mesh.h"

namespace shadelab {

// A face is non-planar when one of its corners lies farther than this fraction of the face's
// size (the diagonal of its corners' bounding box) from its best-fit plane. Files written with
// six or seven significant digits stay far below it; a visibly bent quad is above it.
constexpr float kNonPlanarTolerance = 0.01f;

// Ear-clipping steps and containment tests allowed per file (see PolygonTriangulator): a
// concave face of n corners, r of them reflex, takes about n * r, a convex face none, and a file
// of adversarial faces stops within a fraction of a second.
constexpr std::uint64_t kTriangulationWorkAllowance = std::uint64_t{1} << 25;

// Triangulates one face at a time, reusing its buffers (one per reader and file).
//
// Every face of n corners becomes exactly n - 2 triangles, wound as the face is (counter-
// clockwise seen from the side its Newell normal points to), so a reader can reserve them
// before the positions are known. Repeated and collinear corners give zero-area triangles
// rather than being dropped: the face's edges stay edges of its triangles, and no T-junction
// appears where a neighbour shares them.
//
// The fan (0, k, k + 1) is kept whenever none of its triangles runs backwards (within float
// rounding of flat): it then covers each point as often as the outline winds around it, exactly
// once inside a simple face. That holds for every convex face, so a convex face (every quad of a
// quad mesh) gets the fan's triangles in the fan's order. Other faces are ear-clipped; whatever the
// split, the triangles' signed coverage is the outline's winding number, so a self-intersecting
// face (counted in facts()) has some triangles wound backwards where its outline runs backwards.
class PolygonTriangulator {
public:
    // Splits the face whose corners are positions[corners[0..n-1]], n >= 3. The triangles, as
    // corner numbers 0..n-1 (not vertex indices), are in triangles() until the next call.
    void triangulate(std::span<const Vec3> positions, const std::uint32_t* corners, std::size_t n);

    const std::vector<Triangle>& triangles() const { return triangles_; }
    const PolygonFaceFacts& facts() const { return facts_; }

private:
    struct Point {
        double x, y;
    };
    bool splitQuad(std::span<const Vec3> positions, const std::uint32_t* corners);
    bool fanIsValid(double epsilon) const;
    void clipEars(double epsilon);
    bool isEar(std::uint32_t i);
    void clip(std::uint32_t i);

    std::vector<Triangle> triangles_;
    std::vector<Point> points_;  // the corners in the face's plane
    std::vector<std::uint32_t> next_, previous_, reflex_;
    std::vector<bool> removed_;
    PolygonFaceFacts facts_;
    std::uint64_t workLeft_ = kTriangulationWorkAllowance;
};

// The readers' side: appends each face's triangles (and normal triangles) to a mesh. A face
// whose vertices are not read yet (an OBJ face referring forward, a PLY face element before
// the vertex element) is given the fan and split again by finish(), which also stores the
// facts in mesh.fileFacts.polygons.
class PolygonFaceSplitter {
public:
    // positions: n >= 3 vertex indices; normals: n normal indices, or nullptr when the mesh has
    // no normal triangles; verticesRead: false while the positions are still to come.
    void addFace(TriangleMesh& mesh, const std::uint32_t* positions, const std::uint32_t* normals,
                 std::size_t n, bool verticesRead = true);
    void finish(TriangleMesh& mesh);

private:
    struct DeferredFace {
        std::size_t firstTriangle, firstCorner, cornerCount;
        bool hasNormals;
    };
    PolygonTriangulator triangulator_;
    std::vector<DeferredFace> deferred_;
    std::vector<std::uint32_t> deferredPositions_, deferredNormals_;
};

}  // namespace shadelab
