// The repair steps of mesh_repair.h.
#include "shadelab/mesh/mesh_repair.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <queue>

namespace shadelab {
namespace {

using detail::collectEdgeUses;
using detail::EdgeUse;
using detail::isDegenerate;
using detail::VertexGrid;

std::vector<bool> referencedVertices(const TriangleMesh& mesh) {
    std::vector<bool> referenced(mesh.positions.size(), false);
    for (const Triangle& t : mesh.triangles)
        for (std::uint32_t v : t) referenced[v] = true;
    return referenced;
}

// Each vertex mapped to the earliest vertex within the tolerance (itself if none).
std::size_t weld(TriangleMesh& mesh, float tolerance) {
    std::vector<bool> referenced = referencedVertices(mesh);
    VertexGrid grid(mesh.positions, referenced, std::max(tolerance, 1e-30f));
    std::vector<std::uint32_t> target(mesh.positions.size());
    std::vector<std::uint32_t> near;
    float tol2 = tolerance * tolerance;
    std::size_t welded = 0;
    for (std::uint32_t v = 0; v < mesh.positions.size(); ++v) {
        target[v] = v;
        if (!referenced[v]) continue;
        near.clear();
        grid.collectNearPoint(mesh.positions[v], tolerance, near);
        for (std::uint32_t u : near) {
            Vec3 d = mesh.positions[u] - mesh.positions[v];
            // Only onto a vertex that itself stays, so that chains do not drift.
            if (u < v && target[u] == u && dot(d, d) <= tol2 && u < target[v]) target[v] = u;
        }
        welded += target[v] != v;
    }
    for (Triangle& t : mesh.triangles)
        for (std::uint32_t& v : t) v = target[v];
    return welded;
}

std::size_t removeDegenerate(TriangleMesh& mesh, float tolerance) {
    std::size_t before = mesh.triangles.size();
    std::erase_if(mesh.triangles,
                  [&](const Triangle& t) { return isDegenerate(mesh, t, tolerance); });
    return before - mesh.triangles.size();
}

// One pass of splitting at the current T-junctions; returns the junctions resolved.
std::size_t splitTJunctions(TriangleMesh& mesh, float tolerance, RepairReport& report) {
    std::vector<TJunction> junctions = findTJunctions(mesh, tolerance);
    if (junctions.empty()) return 0;
    // Points on each undirected edge (a < b), in order of t along a -> b.
    std::map<std::uint64_t, std::vector<std::uint32_t>> onEdge;
    for (const TJunction& j : junctions) onEdge[std::uint64_t(j.a) << 32 | j.b].push_back(j.vertex);
    HugeVector<Triangle> out;
    out.reserve(mesh.triangles.size() + junctions.size() * 2);
    for (const Triangle& t : mesh.triangles) {
        std::vector<std::uint32_t> polygon;
        int edgesWithPoints = 0, lastEdge = 0;
        for (int k = 0; k < 3; ++k) {
            std::uint32_t a = t[k], b = t[(k + 1) % 3];
            polygon.push_back(a);
            auto it = onEdge.find(std::uint64_t(std::min(a, b)) << 32 | std::max(a, b));
            if (it == onEdge.end()) continue;
            ++edgesWithPoints;
            lastEdge = k;
            if (a < b) {
                polygon.insert(polygon.end(), it->second.begin(), it->second.end());
            } else {
                polygon.insert(polygon.end(), it->second.rbegin(), it->second.rend());
            }
        }
        if (edgesWithPoints == 0) {
            out.push_back(t);
            continue;
        }
        ++report.splitTriangles;
        std::size_t n = polygon.size();
        if (edgesWithPoints == 1) {
            // Fan from the corner opposite the split edge: no triangle is degenerate.
            std::size_t apex = static_cast<std::size_t>(
                std::find(polygon.begin(), polygon.end(), t[(lastEdge + 2) % 3]) - polygon.begin());
            for (std::size_t i = 1; i + 1 < n; ++i)
                out.push_back(
                    {polygon[apex], polygon[(apex + i) % n], polygon[(apex + i + 1) % n]});
            report.addedTriangles += n - 3;
        } else {
            Vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
            auto centre = static_cast<std::uint32_t>(mesh.positions.size());
            mesh.positions.push_back((a + b + c) / 3.0f);
            ++report.addedVertices;
            for (std::size_t i = 0; i < n; ++i)
                out.push_back({centre, polygon[i], polygon[(i + 1) % n]});
            report.addedTriangles += n - 1;
        }
    }
    mesh.triangles = std::move(out);
    return junctions.size();
}

// Orients every connected piece consistently; returns the triangles flipped.
std::size_t orient(TriangleMesh& mesh) {
    std::vector<EdgeUse> uses = collectEdgeUses(mesh);
    std::size_t n = mesh.triangles.size();
    // Neighbours across manifold edges, with whether they run the edge the same way.
    std::vector<std::vector<std::pair<std::uint32_t, bool>>> neighbours(n);
    std::vector<bool> closed(n, true);
    for (std::size_t i = 0; i < uses.size();) {
        std::size_t j = i;
        while (j < uses.size() && uses[j].key == uses[i].key) ++j;
        if (j - i == 2) {
            bool same = uses[i].a == uses[i + 1].a;
            neighbours[uses[i].triangle].push_back({uses[i + 1].triangle, same});
            neighbours[uses[i + 1].triangle].push_back({uses[i].triangle, same});
        } else {
            for (std::size_t k = i; k < j; ++k) closed[uses[k].triangle] = false;
        }
        i = j;
    }
    std::vector<int> flip(n, -1);  // -1 unvisited, 0 keep, 1 flip
    std::size_t flipped = 0;
    for (std::size_t seed = 0; seed < n; ++seed) {
        if (flip[seed] >= 0) continue;
        std::vector<std::uint32_t> piece;
        std::queue<std::uint32_t> queue;
        flip[seed] = 0;
        queue.push(static_cast<std::uint32_t>(seed));
        bool isClosed = true;
        while (!queue.empty()) {
            std::uint32_t t = queue.front();
            queue.pop();
            piece.push_back(t);
            isClosed = isClosed && closed[t];
            for (auto [u, same] : neighbours[t]) {
                if (flip[u] >= 0) continue;  // a conflict (a Moebius strip) stays as it is
                flip[u] = flip[t] ^ (same ? 1 : 0);
                queue.push(u);
            }
        }
        std::size_t toFlip = 0;
        double volume = 0;
        for (std::uint32_t t : piece) {
            toFlip += flip[t] == 1;
            const Triangle& tri = mesh.triangles[t];
            double v = static_cast<double>(
                dot(mesh.positions[tri[0]], cross(mesh.positions[tri[1]], mesh.positions[tri[2]])));
            volume += flip[t] == 1 ? -v : v;
        }
        // Closed: outward (positive volume). Open: the winding most triangles already have.
        bool invert = isClosed ? volume < 0 : 2 * toFlip > piece.size();
        for (std::uint32_t t : piece) {
            bool reverse = (flip[t] == 1) != invert;
            if (reverse) {
                std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
                ++flipped;
            }
        }
    }
    return flipped;
}

std::size_t compact(TriangleMesh& mesh) {
    std::vector<bool> referenced = referencedVertices(mesh);
    std::vector<std::uint32_t> newIndex(mesh.positions.size(), 0);
    HugeVector<Vec3> positions;
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        if (!referenced[v]) continue;
        newIndex[v] = static_cast<std::uint32_t>(positions.size());
        positions.push_back(mesh.positions[v]);
    }
    std::size_t removed = mesh.positions.size() - positions.size();
    mesh.positions = std::move(positions);
    for (Triangle& t : mesh.triangles)
        for (std::uint32_t& v : t) v = newIndex[v];
    return removed;
}

}  // namespace

TriangleMesh repairMesh(const TriangleMesh& input, RepairReport* reportOut,
                        const MeshCheckOptions& options) {
    RepairReport report;
    TriangleMesh mesh;
    mesh.positions = input.positions;
    mesh.triangles = input.triangles;
    report.droppedFileNormals = input.hasFileNormals();
    float tolerance = meshTolerance(mesh, options);
    report.weldedVertices = weld(mesh, tolerance);
    report.removedDegenerate = removeDegenerate(mesh, tolerance);
    // A split never puts a vertex on another edge, but a centroid could land on one in a
    // pathological mesh: a few passes settle it.
    for (int pass = 0; pass < 4; ++pass) {
        std::size_t split = splitTJunctions(mesh, tolerance, report);
        if (split == 0) break;
        report.tJunctionsSplit += split;
    }
    report.removedDegenerate += removeDegenerate(mesh, tolerance);
    report.flippedTriangles = orient(mesh);
    // Welded vertices are unreferenced now too; they are counted as welded.
    report.removedUnreferenced = compact(mesh) - report.weldedVertices;
    if (reportOut) *reportOut = report;
    return mesh;
}

std::string formatRepairReport(const RepairReport& r) {
    std::string out;
    char line[160];
    auto add = [&](std::size_t count, const char* what) {
        if (count == 0) return;
        std::snprintf(line, sizeof line, "%s %zu\n", what, count);
        out += line;
    };
    add(r.weldedVertices, "welded duplicate vertices:");
    add(r.removedDegenerate, "removed degenerate triangles:");
    add(r.tJunctionsSplit, "split T-junctions:");
    add(r.splitTriangles, "triangles split at T-junctions:");
    add(r.addedTriangles, "triangles added by the splits:");
    add(r.addedVertices, "centroid vertices added:");
    add(r.flippedTriangles, "triangles flipped to a consistent winding:");
    add(r.removedUnreferenced, "unreferenced vertices removed:");
    if (r.droppedFileNormals) out += "file normals dropped (renderers recompute them)\n";
    return out.empty() ? "nothing to repair\n" : out;
}

}  // namespace shadelab
