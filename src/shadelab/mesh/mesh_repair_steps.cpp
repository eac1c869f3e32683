// The repair steps of mesh_repair_steps.h.
#include "shadelab/mesh/mesh_repair_steps.h"

#include <algorithm>
#include <map>
#include <queue>
#include <set>
#include <unordered_map>
#include <vector>

#include "shadelab/mesh/mesh_check.h"

namespace shadelab::detail {
namespace {

std::vector<bool> referencedVertices(const TriangleMesh& mesh) {
    std::vector<bool> referenced(mesh.positions.size(), false);
    for (const Triangle& t : mesh.triangles)
        for (std::uint32_t v : t) referenced[v] = true;
    return referenced;
}

std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b) {
    return std::uint64_t(std::min(a, b)) << 32 | std::max(a, b);
}

bool isBlocked(const std::vector<bool>& blocked, std::uint32_t v) {
    return v < blocked.size() && blocked[v];
}

// Removes the triangles marked in gone (indexed like triangles), keeping the order of the rest.
void eraseMarked(HugeVector<Triangle>& triangles, const std::vector<bool>& gone) {
    std::size_t kept = 0;
    for (std::size_t i = 0; i < triangles.size(); ++i)
        if (!gone[i]) triangles[kept++] = triangles[i];
    triangles.resize(kept);
}

bool hasRepeatedIndex(const Triangle& t) { return t[0] == t[1] || t[1] == t[2] || t[0] == t[2]; }

// The undirected edges of the triangles with distinct corners, each with the triangles using it.
class EdgeTriangles {
public:
    explicit EdgeTriangles(const TriangleMesh& mesh) {
        for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
            add(mesh.triangles[i], static_cast<std::uint32_t>(i));
    }
    void add(const Triangle& t, std::uint32_t triangle) {
        if (hasRepeatedIndex(t)) return;
        for (int k = 0; k < 3; ++k) map_[edgeKey(t[k], t[(k + 1) % 3])].push_back(triangle);
    }
    void remove(const Triangle& t, std::uint32_t triangle) {
        if (hasRepeatedIndex(t)) return;
        for (int k = 0; k < 3; ++k) {
            auto it = map_.find(edgeKey(t[k], t[(k + 1) % 3]));
            std::erase(it->second, triangle);
            if (it->second.empty()) map_.erase(it);
        }
    }
    std::size_t uses(std::uint32_t a, std::uint32_t b) const {
        auto it = map_.find(edgeKey(a, b));
        return it == map_.end() ? 0 : it->second.size();
    }
    const std::vector<std::uint32_t>& triangles(std::uint32_t a, std::uint32_t b) const {
        return map_.at(edgeKey(a, b));
    }

private:
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> map_;
};

// The flip of a sliver's longest edge (see removeDegenerateTriangles); false when it cannot be
// done without a new boundary, non-manifold or degenerate triangle.
bool foldSliver(TriangleMesh& mesh, EdgeTriangles& edges, std::uint32_t s, float tolerance,
                const std::vector<bool>& blocked) {
    Triangle t = mesh.triangles[s];
    // The longest edge a -> b, in t's order, and c, the corner on it.
    int longest = 0;
    float best = -1;
    for (int k = 0; k < 3; ++k) {
        Vec3 d = mesh.positions[t[(k + 1) % 3]] - mesh.positions[t[k]];
        if (dot(d, d) > best) best = dot(d, d), longest = k;
    }
    std::uint32_t a = t[longest], b = t[(longest + 1) % 3], c = t[(longest + 2) % 3];
    if (edges.uses(a, b) != 2) return false;
    const std::vector<std::uint32_t>& across = edges.triangles(a, b);
    std::uint32_t n = across[0] == s ? across[1] : across[0];
    Triangle nt = mesh.triangles[n];
    // The neighbour must run b -> a (a consistent winding) and have a third corner d.
    int kb = static_cast<int>(std::find(nt.begin(), nt.end(), b) - nt.begin());
    if (kb == 3 || nt[(kb + 1) % 3] != a) return false;
    std::uint32_t d = nt[(kb + 2) % 3];
    if (d == c || isBlocked(blocked, d) || edges.uses(c, d) != 0) return false;
    Triangle t1{a, d, c}, t2{d, b, c};
    if (isDegenerate(mesh, t1, tolerance) || isDegenerate(mesh, t2, tolerance)) return false;
    // Both halves must face the way the neighbour did: c is on a-b, so they tile it.
    Vec3 facing = faceNormalScaled(mesh, nt);
    if (!(dot(faceNormalScaled(mesh, t1), facing) > 0) ||
        !(dot(faceNormalScaled(mesh, t2), facing) > 0))
        return false;
    edges.remove(mesh.triangles[s], s);
    edges.remove(nt, n);
    mesh.triangles[s] = t1;
    mesh.triangles[n] = t2;
    edges.add(t1, s);
    edges.add(t2, n);
    return true;
}

// Ear clipping of a polygon whose corners lie on the sides of one triangle (so it is convex but
// for straight corners): each time the ear whose smallest height is largest, which never makes
// a sliver where a better ear exists. False when some ear would be degenerate or hold a vertex.
bool clipEars(const TriangleMesh& mesh, std::vector<std::uint32_t> polygon, Vec3 facing,
              float tolerance, std::vector<Triangle>& out) {
    constexpr std::size_t kMaxCorners = 256;  // ear clipping is quadratic; such splits are left
    if (polygon.size() > kMaxCorners) return false;
    float tol2 = tolerance * tolerance;
    while (polygon.size() > 3) {
        std::size_t n = polygon.size(), chosen = n;
        float chosenHeight = 0;
        for (std::size_t i = 0; i < n; ++i) {
            Triangle ear{polygon[(i + n - 1) % n], polygon[i], polygon[(i + 1) % n]};
            if (isDegenerate(mesh, ear, tolerance)) continue;
            Vec3 p = mesh.positions[ear[0]], q = mesh.positions[ear[2]];
            Vec3 scaled = faceNormalScaled(mesh, ear);
            if (!(dot(scaled, facing) > 0)) continue;
            // A vertex on the cut p-q (the only place one can be in a convex polygon) forbids it.
            bool onCut = false;
            Vec3 pq = q - p;
            float len2 = dot(pq, pq);
            for (std::size_t j = 0; j + 3 < n && !onCut; ++j) {
                Vec3 v = mesh.positions[polygon[(i + 2 + j) % n]];
                float u = std::clamp(dot(v - p, pq) / len2, 0.0f, 1.0f);
                Vec3 off = v - (p + pq * u);
                onCut = dot(off, off) <= tol2;
            }
            if (onCut) continue;
            float longest = std::max({length(pq), length(mesh.positions[ear[1]] - p),
                                      length(mesh.positions[ear[1]] - q)});
            float height = length(scaled) / longest;
            if (chosen == n || height > chosenHeight) chosen = i, chosenHeight = height;
        }
        if (chosen == n) return false;
        out.push_back({polygon[(chosen + n - 1) % n], polygon[chosen], polygon[(chosen + 1) % n]});
        polygon.erase(polygon.begin() + static_cast<std::ptrdiff_t>(chosen));
    }
    Triangle last{polygon[0], polygon[1], polygon[2]};
    if (isDegenerate(mesh, last, tolerance) || !(dot(faceNormalScaled(mesh, last), facing) > 0))
        return false;
    out.push_back(last);
    return true;
}

// The triangles that replace t when the points of the active edges are inserted; false when
// that would make a degenerate triangle.
bool splitTriangle(const TriangleMesh& mesh, const Triangle& t,
                   const std::map<std::uint64_t, std::vector<std::uint32_t>>& onEdge,
                   const std::set<std::uint64_t>& inactive, float tolerance,
                   std::vector<Triangle>& out) {
    std::vector<std::uint32_t> polygon;
    int edgesWithPoints = 0, lastEdge = 0;
    for (int k = 0; k < 3; ++k) {
        std::uint32_t a = t[k], b = t[(k + 1) % 3];
        polygon.push_back(a);
        auto it = onEdge.find(edgeKey(a, b));
        if (it == onEdge.end() || inactive.count(it->first)) continue;
        ++edgesWithPoints;
        lastEdge = k;
        // The points are in order of t along min -> max.
        if (a < b) {
            polygon.insert(polygon.end(), it->second.begin(), it->second.end());
        } else {
            polygon.insert(polygon.end(), it->second.rbegin(), it->second.rend());
        }
    }
    out.clear();
    if (edgesWithPoints == 0) {
        out.push_back(t);
        return true;
    }
    // A corner of t on one of its own edges (t is a sliver) or a point on two edges.
    std::vector<std::uint32_t> sorted = polygon;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return false;
    std::size_t n = polygon.size();
    if (edgesWithPoints == 1) {
        // The one triangulation: the fan from the corner opposite the split edge.
        std::size_t apex = static_cast<std::size_t>(
            std::find(polygon.begin(), polygon.end(), t[(lastEdge + 2) % 3]) - polygon.begin());
        for (std::size_t i = 1; i + 1 < n; ++i) {
            Triangle f{polygon[apex], polygon[(apex + i) % n], polygon[(apex + i + 1) % n]};
            if (isDegenerate(mesh, f, tolerance)) return false;
            out.push_back(f);
        }
        return true;
    }
    return clipEars(mesh, polygon, faceNormalScaled(mesh, t), tolerance, out);
}

}  // namespace

std::size_t weldVertices(TriangleMesh& mesh, float tolerance, const std::vector<bool>& blocked) {
    std::vector<bool> referenced = referencedVertices(mesh);
    VertexGrid grid(mesh.positions, referenced, std::max(tolerance, 1e-30f));
    std::vector<std::uint32_t> target(mesh.positions.size());
    std::vector<std::uint32_t> near;
    float tol2 = tolerance * tolerance;
    std::size_t welded = 0;
    for (std::uint32_t v = 0; v < mesh.positions.size(); ++v) {
        target[v] = v;
        if (!referenced[v] || isBlocked(blocked, v)) continue;
        near.clear();
        grid.collectNearPoint(mesh.positions[v], tolerance, near);
        for (std::uint32_t u : near) {
            Vec3 d = mesh.positions[u] - mesh.positions[v];
            if (u < v && target[u] == u && !isBlocked(blocked, u) && dot(d, d) <= tol2 &&
                u < target[v])
                target[v] = u;
        }
        welded += target[v] != v;
    }
    for (Triangle& t : mesh.triangles)
        for (std::uint32_t& v : t) v = target[v];
    return welded;
}

DegenerateRemoval removeDegenerateTriangles(TriangleMesh& mesh, float tolerance,
                                            const std::vector<bool>& blocked) {
    DegenerateRemoval r;
    std::size_t before = mesh.triangles.size();
    std::erase_if(mesh.triangles, [&](const Triangle& t) {
        return hasRepeatedIndex(t) &&
               !(isBlocked(blocked, t[0]) || isBlocked(blocked, t[1]) || isBlocked(blocked, t[2]));
    });
    r.collapsed = before - mesh.triangles.size();
    EdgeTriangles edges(mesh);
    std::vector<bool> gone(mesh.triangles.size(), false);
    // A fold can make a neighbouring fold possible: repeat while any succeeds. Each success
    // removes a degenerate triangle and makes none, so this ends.
    for (bool progress = true; progress;) {
        progress = false;
        for (std::uint32_t s = 0; s < mesh.triangles.size(); ++s) {
            if (gone[s] || !isDegenerate(mesh, mesh.triangles[s], tolerance)) continue;
            const Triangle& t = mesh.triangles[s];
            if (hasRepeatedIndex(t) || isBlocked(blocked, t[0]) || isBlocked(blocked, t[1]) ||
                isBlocked(blocked, t[2]))
                continue;
            bool shared = false;
            for (int k = 0; k < 3; ++k) shared = shared || edges.uses(t[k], t[(k + 1) % 3]) == 2;
            if (!shared) {
                // Its edges are open or non-manifold already: deleting it opens nothing.
                edges.remove(t, s);
                gone[s] = true;
                ++r.deleted;
                progress = true;
            } else if (foldSliver(mesh, edges, s, tolerance, blocked)) {
                ++r.folded;
                progress = true;
            }
        }
    }
    eraseMarked(mesh.triangles, gone);
    return r;
}

NeedleCollapse collapseNeedles(TriangleMesh& mesh, float tolerance,
                               const std::vector<bool>& blocked) {
    NeedleCollapse r;
    std::size_t n = mesh.triangles.size();
    std::vector<std::vector<std::uint32_t>> star(mesh.positions.size());
    for (std::uint32_t i = 0; i < n; ++i)
        if (!hasRepeatedIndex(mesh.triangles[i]))
            for (std::uint32_t v : mesh.triangles[i]) star[v].push_back(i);
    std::vector<bool> gone(n, false);
    auto neighbours = [&](std::uint32_t v) {
        std::set<std::uint32_t> out;
        for (std::uint32_t t : star[v])
            for (std::uint32_t u : mesh.triangles[t])
                if (u != v) out.insert(u);
        return out;
    };
    // Collapses q into p if every condition of collapseNeedles holds.
    auto collapse = [&](std::uint32_t q, std::uint32_t p) {
        if (isBlocked(blocked, p) || isBlocked(blocked, q)) return false;
        std::vector<std::uint32_t> across, moved;
        for (std::uint32_t t : star[q]) {
            const Triangle& tri = mesh.triangles[t];
            (std::find(tri.begin(), tri.end(), p) != tri.end() ? across : moved).push_back(t);
        }
        if (across.empty() || across.size() > 2) return false;
        std::set<std::uint32_t> common, opposite;
        for (std::uint32_t t : across)
            for (std::uint32_t u : mesh.triangles[t])
                if (u != p && u != q) opposite.insert(u);
        std::set<std::uint32_t> np = neighbours(p);
        for (std::uint32_t u : neighbours(q))
            if (np.count(u)) common.insert(u);
        if (common != opposite) return false;
        for (std::uint32_t t : moved) {
            Triangle after = mesh.triangles[t];
            std::replace(after.begin(), after.end(), q, p);
            if (isDegenerate(mesh, after, tolerance) ||
                !(dot(faceNormalScaled(mesh, after), faceNormalScaled(mesh, mesh.triangles[t])) >
                  0))
                return false;
        }
        for (std::uint32_t t : across) {
            gone[t] = true;
            for (std::uint32_t u : mesh.triangles[t]) std::erase(star[u], t);
        }
        for (std::uint32_t t : moved) {
            std::replace(mesh.triangles[t].begin(), mesh.triangles[t].end(), q, p);
            star[p].push_back(t);
        }
        star[q].clear();
        ++r.edges;
        return true;
    };
    for (bool progress = true; progress;) {
        progress = false;
        for (std::uint32_t s = 0; s < n; ++s) {
            if (gone[s] || !isDegenerate(mesh, mesh.triangles[s], tolerance)) continue;
            Triangle t = mesh.triangles[s];
            if (hasRepeatedIndex(t)) continue;
            int shortest = 0;
            float lengths[3], longest = 0;
            for (int k = 0; k < 3; ++k) {
                lengths[k] = length(mesh.positions[t[(k + 1) % 3]] - mesh.positions[t[k]]);
                longest = std::max(longest, lengths[k]);
                if (lengths[k] < lengths[shortest]) shortest = k;
            }
            std::uint32_t p = t[shortest], q = t[(shortest + 1) % 3];
            bool shortEnough = lengths[shortest] <= kMaxCollapse * tolerance &&
                               lengths[shortest] <= 0.1f * longest;
            if (shortEnough && (collapse(q, p) || collapse(p, q))) progress = true;
        }
    }
    eraseMarked(mesh.triangles, gone);
    return r;
}

std::size_t removeDuplicateTriangles(TriangleMesh& mesh, const std::vector<bool>& blocked) {
    std::vector<bool> gone(mesh.triangles.size(), false);
    std::size_t removed = 0;
    for (const DuplicateTriangle& d : findDuplicateTriangles(mesh)) {
        const Triangle& t = mesh.triangles[d.triangle];
        if (isBlocked(blocked, t[0]) || isBlocked(blocked, t[1]) || isBlocked(blocked, t[2]))
            continue;
        gone[d.triangle] = true;
        ++removed;
    }
    eraseMarked(mesh.triangles, gone);
    return removed;
}

TJunctionSplit splitTJunctions(TriangleMesh& mesh, float tolerance,
                               const std::vector<TJunction>& junctions,
                               const std::vector<bool>& blocked) {
    TJunctionSplit r;
    if (junctions.empty()) return r;
    // Points on each undirected edge, in order of t along min -> max.
    std::map<std::uint64_t, std::vector<std::uint32_t>> onEdge;
    for (const TJunction& j : junctions) onEdge[edgeKey(j.a, j.b)].push_back(j.vertex);
    std::vector<std::uint32_t> touched;
    for (std::uint32_t i = 0; i < mesh.triangles.size(); ++i) {
        const Triangle& t = mesh.triangles[i];
        for (int k = 0; k < 3; ++k)
            if (onEdge.count(edgeKey(t[k], t[(k + 1) % 3]))) {
                touched.push_back(i);
                break;
            }
    }
    // Edges whose split fails in some triangle are left whole in all of them; leaving one out
    // changes the split of the other triangles on it, so repeat until every split succeeds.
    std::set<std::uint64_t> inactive;
    for (const TJunction& j : junctions)
        if (isBlocked(blocked, j.vertex) || isBlocked(blocked, j.a) || isBlocked(blocked, j.b))
            inactive.insert(edgeKey(j.a, j.b));
    std::vector<Triangle> pieces;
    for (bool changed = true; changed;) {
        changed = false;
        for (std::uint32_t i : touched) {
            const Triangle& t = mesh.triangles[i];
            if (splitTriangle(mesh, t, onEdge, inactive, tolerance, pieces)) continue;
            for (int k = 0; k < 3; ++k) {
                std::uint64_t key = edgeKey(t[k], t[(k + 1) % 3]);
                if (onEdge.count(key)) changed = inactive.insert(key).second || changed;
            }
        }
    }
    for (const auto& [key, points] : onEdge)
        if (!inactive.count(key)) r.junctions += points.size();
    if (r.junctions == 0) return r;
    HugeVector<Triangle> out;
    out.reserve(mesh.triangles.size() + r.junctions * 2);
    std::size_t next = 0;
    for (std::uint32_t i = 0; i < mesh.triangles.size(); ++i) {
        if (next < touched.size() && touched[next] == i) {
            ++next;
            splitTriangle(mesh, mesh.triangles[i], onEdge, inactive, tolerance, pieces);
            if (pieces.size() > 1) {
                ++r.triangles;
                r.added += pieces.size() - 1;
            }
            out.insert(out.end(), pieces.begin(), pieces.end());
        } else {
            out.push_back(mesh.triangles[i]);
        }
    }
    mesh.triangles = std::move(out);
    return r;
}

std::size_t orientPieces(TriangleMesh& mesh) {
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
            if ((flip[t] == 1) != invert) {
                std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
                ++flipped;
            }
        }
    }
    return flipped;
}

std::size_t compactVertices(TriangleMesh& mesh) {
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

}  // namespace shadelab::detail
