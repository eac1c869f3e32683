// The checks of mesh_check.h. Edges are found by sorting the triangles' undirected edge keys;
// duplicates and T-junctions use a hash grid over the vertices so that each query looks at a
// few nearby vertices only.
#include "shadelab/mesh/mesh_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "shadelab/mesh/polygon_triangulation.h"
#include "shadelab/mesh/reader_support.h"

namespace shadelab {

using detail::collectEdgeUses;
using detail::EdgeUse;
using detail::isDegenerate;
using detail::VertexGrid;

namespace {

std::string positionText(Vec3 p) {
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, "(%.6g, %.6g, %.6g)", static_cast<double>(p.x),
                  static_cast<double>(p.y), static_cast<double>(p.z));
    return buffer;
}

}  // namespace

namespace detail {

std::vector<EdgeUse> collectEdgeUses(const TriangleMesh& mesh) {
    std::vector<EdgeUse> uses;
    uses.reserve(mesh.triangles.size() * 3);
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const Triangle& t = mesh.triangles[i];
        // A triangle with a repeated index has no area and no place in the topology.
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
        for (int k = 0; k < 3; ++k) {
            std::uint32_t a = t[k], b = t[(k + 1) % 3];
            std::uint64_t key = std::uint64_t(std::min(a, b)) << 32 | std::max(a, b);
            uses.push_back({key, a, b, static_cast<std::uint32_t>(i)});
        }
    }
    std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
        return x.key != y.key ? x.key < y.key : x.triangle < y.triangle;
    });
    return uses;
}

bool isDegenerate(const TriangleMesh& mesh, const Triangle& t, float tolerance) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
    Vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
    float longest = std::max({length(b - a), length(c - b), length(a - c)});
    // Twice the area over the longest side is the smallest height.
    float twiceArea = length(cross(b - a, c - a));
    return !(twiceArea > tolerance * longest) || !(longest > tolerance);
}

VertexGrid::VertexGrid(std::span<const Vec3> positions, const std::vector<bool>& include,
                       float cellSize)
    : inverseCell_(1.0f / cellSize) {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed;
    for (std::uint32_t v = 0; v < positions.size(); ++v)
        if (include[v] && isFinite(positions[v])) keyed.push_back({keyOf(cellOf(positions[v])), v});
    std::sort(keyed.begin(), keyed.end());
    sorted_.reserve(keyed.size());
    ranges_.reserve(keyed.size());
    for (std::size_t i = 0; i < keyed.size(); ++i) {
        if (i == 0 || keyed[i].first != keyed[i - 1].first)
            ranges_[keyed[i].first] = {static_cast<std::uint32_t>(i), 0};
        ++ranges_[keyed[i].first].second;
        sorted_.push_back(keyed[i].second);
    }
}

std::array<int, 3> VertexGrid::cellOf(Vec3 p) const {
    std::array<int, 3> c{};
    for (int k = 0; k < 3; ++k) {
        float v = std::floor(p[k] * inverseCell_);
        c[k] = static_cast<int>(std::clamp(v, -1048575.0f, 1048575.0f));
    }
    return c;
}

std::uint64_t VertexGrid::keyOf(const std::array<int, 3>& c) {
    auto part = [](int v) { return static_cast<std::uint64_t>(v + 1048576) & 0x1FFFFF; };
    return part(c[0]) << 42 | part(c[1]) << 21 | part(c[2]);
}

void VertexGrid::collectCell(const std::array<int, 3>& c, std::vector<std::uint32_t>& out) const {
    auto it = ranges_.find(keyOf(c));
    if (it == ranges_.end()) return;
    out.insert(out.end(), sorted_.begin() + it->second.first,
               sorted_.begin() + it->second.first + it->second.second);
}

void VertexGrid::collectNearPoint(Vec3 p, float radius, std::vector<std::uint32_t>& out) const {
    collectNearSegment(p, p, radius, out);
}

void VertexGrid::collectNearSegment(Vec3 a, Vec3 b, float radius,
                                    std::vector<std::uint32_t>& out) const {
    // The grid holds finite vertices only; an infinite edge would be walked forever.
    if (!isFinite(a) || !isFinite(b)) return;
    Vec3 r(radius);
    std::array<int, 3> lo = cellOf(minComponents(a, b) - r), hi = cellOf(maxComponents(a, b) + r);
    long long cells = 1;
    for (int k = 0; k < 3; ++k) cells *= hi[k] - lo[k] + 1;
    std::size_t first = out.size();
    if (cells <= 64) {
        std::array<int, 3> c{};
        for (c[0] = lo[0]; c[0] <= hi[0]; ++c[0])
            for (c[1] = lo[1]; c[1] <= hi[1]; ++c[1])
                for (c[2] = lo[2]; c[2] <= hi[2]; ++c[2]) collectCell(c, out);
        return;
    }
    // A long edge: walk along it in steps of half a cell and visit the 3 x 3 x 3 cells around
    // each step (the radius is smaller than a cell), then drop the repeats.
    float len = length(b - a);
    int steps = static_cast<int>(std::ceil(len * inverseCell_ * 2.0f)) + 1;
    for (int s = 0; s <= steps; ++s) {
        Vec3 p = a + (b - a) * (static_cast<float>(s) / static_cast<float>(steps));
        std::array<int, 3> c0 = cellOf(p), c{};
        for (c[0] = c0[0] - 1; c[0] <= c0[0] + 1; ++c[0])
            for (c[1] = c0[1] - 1; c[1] <= c0[1] + 1; ++c[1])
                for (c[2] = c0[2] - 1; c[2] <= c0[2] + 1; ++c[2]) collectCell(c, out);
    }
    std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
    out.erase(std::unique(out.begin() + static_cast<std::ptrdiff_t>(first), out.end()), out.end());
}

}  // namespace detail

float meshTolerance(const TriangleMesh& mesh, const MeshCheckOptions& options) {
    Bounds b = computeBounds(mesh);
    float diagonal = b.empty ? 0.0f : length(b.max - b.min);
    return options.relativeTolerance * (diagonal > 0.0f ? diagonal : 1.0f);
}

std::vector<TJunction> findTJunctions(const TriangleMesh& mesh, float tolerance) {
    std::vector<TJunction> found;
    std::vector<EdgeUse> uses = collectEdgeUses(mesh);
    if (uses.empty()) return found;
    std::vector<bool> referenced(mesh.positions.size(), false);
    for (const Triangle& t : mesh.triangles)
        for (std::uint32_t v : t) referenced[v] = true;
    double edgeSum = 0;
    std::size_t edgeCount = 0;
    for (std::size_t i = 0; i < uses.size(); ++i) {
        if (i > 0 && uses[i].key == uses[i - 1].key) continue;
        edgeSum +=
            static_cast<double>(length(mesh.positions[uses[i].a] - mesh.positions[uses[i].b]));
        ++edgeCount;
    }
    float cell = std::max(2.0f * static_cast<float>(edgeSum / static_cast<double>(edgeCount)),
                          4.0f * tolerance);
    VertexGrid grid(mesh.positions, referenced, cell);
    float tol2 = tolerance * tolerance;
    std::vector<std::uint32_t> candidates;
    for (std::size_t i = 0; i < uses.size(); ++i) {
        if (i > 0 && uses[i].key == uses[i - 1].key) continue;
        std::uint32_t a = std::min(uses[i].a, uses[i].b), b = std::max(uses[i].a, uses[i].b);
        Vec3 pa = mesh.positions[a], pb = mesh.positions[b];
        Vec3 ab = pb - pa;
        float len2 = dot(ab, ab);
        if (!(len2 > tol2)) continue;
        candidates.clear();
        grid.collectNearSegment(pa, pb, tolerance, candidates);
        std::size_t first = found.size();
        for (std::uint32_t v : candidates) {
            if (v == a || v == b) continue;
            Vec3 p = mesh.positions[v];
            // Ends that coincide with v are duplicates, not T-junctions.
            if (dot(p - pa, p - pa) <= tol2 || dot(p - pb, p - pb) <= tol2) continue;
            float t = dot(p - pa, ab) / len2;
            if (!(t > 0.0f && t < 1.0f)) continue;
            Vec3 closest = pa + ab * t;
            if (dot(p - closest, p - closest) <= tol2) found.push_back({v, a, b, t});
        }
        std::sort(found.begin() + static_cast<std::ptrdiff_t>(first), found.end(),
                  [](const TJunction& x, const TJunction& y) { return x.t < y.t; });
    }
    return found;
}

std::vector<DuplicateTriangle> findDuplicateTriangles(const TriangleMesh& mesh) {
    std::vector<std::pair<Triangle, std::uint32_t>> keyed;
    for (std::uint32_t i = 0; i < mesh.triangles.size(); ++i) {
        Triangle t = mesh.triangles[i];
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;  // degenerate, not a copy
        std::sort(t.begin(), t.end());
        keyed.push_back({t, i});
    }
    std::sort(keyed.begin(), keyed.end());
    std::vector<DuplicateTriangle> found;
    for (std::size_t i = 1, first = 0; i < keyed.size(); ++i) {
        if (keyed[i].first != keyed[first].first) {
            first = i;
            continue;
        }
        found.push_back({keyed[i].second, keyed[first].second});
    }
    std::sort(found.begin(), found.end(),
              [](const DuplicateTriangle& x, const DuplicateTriangle& y) {
                  return x.triangle < y.triangle;
              });
    return found;
}

MeshReport checkMesh(const TriangleMesh& mesh, const MeshCheckOptions& options) {
    MeshReport r;
    r.vertexCount = mesh.positions.size();
    r.triangleCount = mesh.triangles.size();
    r.bounds = computeBounds(mesh);
    r.tolerance = meshTolerance(mesh, options);
    r.openAllowed = options.allowOpen;
    r.polygonFaces = mesh.fileFacts.polygons;
    std::vector<bool> referenced(mesh.positions.size(), false);
    for (const Triangle& t : mesh.triangles)
        for (std::uint32_t v : t) referenced[v] = true;
    r.referencedVertexCount =
        static_cast<std::size_t>(std::count(referenced.begin(), referenced.end(), true));

    for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
        if (isDegenerate(mesh, mesh.triangles[i], r.tolerance))
            r.degenerateTriangles.push_back(static_cast<std::uint32_t>(i));

    // Duplicates: grid cells of the tolerance, each vertex compared with the earlier ones near.
    VertexGrid grid(mesh.positions, referenced, std::max(r.tolerance, 1e-30f));
    std::vector<std::uint32_t> near;
    float tol2 = r.tolerance * r.tolerance;
    for (std::uint32_t v = 0; v < mesh.positions.size(); ++v) {
        if (!referenced[v]) continue;
        near.clear();
        grid.collectNearPoint(mesh.positions[v], r.tolerance, near);
        std::uint32_t earliest = v;
        for (std::uint32_t u : near) {
            Vec3 d = mesh.positions[u] - mesh.positions[v];
            if (u < earliest && dot(d, d) <= tol2) earliest = u;
        }
        if (earliest != v) r.duplicateVertices.push_back({v, earliest});
    }

    std::vector<EdgeUse> uses = collectEdgeUses(mesh);
    for (std::size_t i = 0; i < uses.size();) {
        std::size_t j = i;
        int forward = 0;
        while (j < uses.size() && uses[j].key == uses[i].key) {
            forward += uses[j].a < uses[j].b;
            ++j;
        }
        int count = static_cast<int>(j - i);
        MeshEdge e{std::min(uses[i].a, uses[i].b), std::max(uses[i].a, uses[i].b), count};
        if (count == 1) r.boundaryEdges.push_back(e);
        if (count > 2) r.nonManifoldEdges.push_back(e);
        if (count == 2 && forward != 1) r.inconsistentEdges.push_back(e);
        i = j;
    }
    r.tJunctions = findTJunctions(mesh, r.tolerance);
    r.duplicateTriangles = findDuplicateTriangles(mesh);
    return r;
}

namespace {

// The polygon faces' lines of the report, when the file had any.
void appendPolygonFaceFacts(const PolygonFaceFacts& f, std::string& out) {
    if (f.polygonFaces == 0) return;
    char line[256];
    std::snprintf(line, sizeof line,
                  "polygon faces: %zu\nnon-planar faces: %zu (largest deviation %.2g%% of the "
                  "face's size; more than %g%% is non-planar)\n",
                  f.polygonFaces, f.nonPlanarFaces,
                  100.0 * static_cast<double>(f.largestNonPlanarity),
                  100.0 * static_cast<double>(kNonPlanarTolerance));
    out += line;
    if (f.nonSimpleFaces > 0) {
        std::snprintf(line, sizeof line,
                      "self-intersecting faces: %zu (no triangles cover them exactly once)\n",
                      f.nonSimpleFaces);
        out += line;
    }
    if (f.facesBeyondWorkLimit > 0) {
        std::snprintf(line, sizeof line,
                      "faces split as a fan unchecked: %zu (the triangulation's work limit)\n",
                      f.facesBeyondWorkLimit);
        out += line;
    }
    if (f.nonPlanarFaces + f.nonSimpleFaces + f.facesBeyondWorkLimit > 0) {
        out += "  (a warning, also under --strict: the triangles follow the file's corners)\n";
    }
}

}  // namespace

std::string formatMeshReport(const MeshReport& r, const TriangleMesh& mesh, std::size_t maxListed) {
    std::string out;
    char line[256];
    std::snprintf(line, sizeof line, "vertices: %zu (%zu referenced)\ntriangles: %zu\n",
                  r.vertexCount, r.referencedVertexCount, r.triangleCount);
    out += line;
    if (!r.bounds.empty) {
        out += "bounds: " + positionText(r.bounds.min) + " to " + positionText(r.bounds.max) + "\n";
    }
    std::snprintf(line, sizeof line, "tolerance: %.3g\n", static_cast<double>(r.tolerance));
    out += line;
    auto section = [&](const char* name, std::size_t count, auto&& describe) {
        std::snprintf(line, sizeof line, "%s: %zu\n", name, count);
        out += line;
        for (std::size_t i = 0; i < count && i < maxListed; ++i) out += "  " + describe(i) + "\n";
        if (count > maxListed) {
            std::snprintf(line, sizeof line, "  ... and %zu more\n", count - maxListed);
            out += line;
        }
    };
    auto vertexText = [&](std::uint32_t v) {
        return "vertex " + std::to_string(v) + " " + positionText(mesh.positions[v]);
    };
    auto edgeText = [&](const MeshEdge& e) {
        return "edge " + std::to_string(e.a) + "-" + std::to_string(e.b) + " " +
               positionText(mesh.positions[e.a]) + " to " + positionText(mesh.positions[e.b]);
    };
    section("degenerate triangles", r.degenerateTriangles.size(), [&](std::size_t i) {
        std::uint32_t t = r.degenerateTriangles[i];
        const Triangle& tri = mesh.triangles[t];
        return "triangle " + std::to_string(t) + " (" + std::to_string(tri[0]) + ", " +
               std::to_string(tri[1]) + ", " + std::to_string(tri[2]) + ") at " +
               positionText(mesh.positions[tri[0]]);
    });
    section("duplicate vertices", r.duplicateVertices.size(), [&](std::size_t i) {
        return vertexText(r.duplicateVertices[i].vertex) + " = vertex " +
               std::to_string(r.duplicateVertices[i].sameAs);
    });
    section("boundary edges", r.boundaryEdges.size(),
            [&](std::size_t i) { return edgeText(r.boundaryEdges[i]); });
    section("non-manifold edges", r.nonManifoldEdges.size(), [&](std::size_t i) {
        return edgeText(r.nonManifoldEdges[i]) + ", " +
               std::to_string(r.nonManifoldEdges[i].faceCount) + " triangles";
    });
    section("inconsistent winding", r.inconsistentEdges.size(), [&](std::size_t i) {
        return edgeText(r.inconsistentEdges[i]) + ": both triangles run the same way";
    });
    section("T-junctions", r.tJunctions.size(), [&](std::size_t i) {
        const TJunction& t = r.tJunctions[i];
        char where[48];
        std::snprintf(where, sizeof where, " at t = %.3f", static_cast<double>(t.t));
        return vertexText(t.vertex) + " on " + edgeText({t.a, t.b, 0}) + where;
    });
    section("duplicate triangles", r.duplicateTriangles.size(), [&](std::size_t i) {
        const DuplicateTriangle& d = r.duplicateTriangles[i];
        const Triangle& tri = mesh.triangles[d.triangle];
        return "triangle " + std::to_string(d.triangle) + " (" + std::to_string(tri[0]) + ", " +
               std::to_string(tri[1]) + ", " + std::to_string(tri[2]) + ") = triangle " +
               std::to_string(d.sameAs);
    });
    appendPolygonFaceFacts(r.polygonFaces, out);
    const bool open = !r.boundaryEdges.empty();
    if (r.clean()) {
        out += open ? "no problems found (an open surface, as allowed)\n" : "no problems found\n";
        return out;
    }
    out += "problems found:\n";
    if (open && !r.openAllowed) {
        // Repair does not fill holes: the message says what the edges mean instead.
        out += "  the surface is open (" +
               detail::countOf(static_cast<std::int64_t>(r.boundaryEdges.size()), "boundary edge",
                               "boundary edges") +
               "): a closed mesh has none; --allow-open accepts open surfaces\n";
    }
    if (!r.degenerateTriangles.empty() || !r.duplicateVertices.empty() ||
        !r.inconsistentEdges.empty() || !r.tJunctions.empty() || !r.duplicateTriangles.empty()) {
        out +=
            "  run 'shadelab mesh repair' to fix duplicates, degenerate triangles, winding "
            "and T-junctions\n";
    }
    return out;
}

}  // namespace shadelab
