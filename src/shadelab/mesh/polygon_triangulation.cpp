// Polygon faces into triangles: Newell's plane, the fan test, ear clipping and its fallbacks.
#include "shadelab/mesh/polygon_triangulation.h"

#include <algorithm>
#include <cmath>

namespace shadelab {

namespace {

struct Vec3d {
    double x, y, z;
};

Vec3d toDouble(Vec3 v) {
    return {static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z)};
}
Vec3d operator-(Vec3d a, Vec3d b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot(Vec3d a, Vec3d b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3d cross(Vec3d a, Vec3d b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Vec3d scaled(Vec3d a, double s) { return {a.x * s, a.y * s, a.z * s}; }

// Twice the signed area of a, b, c: positive when they turn counter-clockwise.
double orient(double ax, double ay, double bx, double by, double cx, double cy) {
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

}  // namespace

void PolygonTriangulator::triangulate(std::span<const Vec3> positions, const std::uint32_t* corners,
                                      std::size_t n) {
    triangles_.clear();
    if (n == 3) {
        triangles_.push_back({0, 1, 2});
        return;
    }
    if (n == 4 && splitQuad(positions, corners)) return;
    ++facts_.polygonFaces;
    auto corner = [&](std::size_t i) { return toDouble(positions[corners[i]]); };

    // Newell's normal: its length is twice the area of the face projected onto the plane it
    // defines, the best-fit plane of a non-planar face; it points to the side from which the
    // corners run counter-clockwise.
    Vec3d normal{0, 0, 0}, sum{0, 0, 0};
    Vec3d lo = corner(0), hi = lo;
    for (std::size_t i = 0; i < n; ++i) {
        Vec3d a = corner(i), b = corner(i + 1 == n ? 0 : i + 1);
        normal.x += (a.y - b.y) * (a.z + b.z);
        normal.y += (a.z - b.z) * (a.x + b.x);
        normal.z += (a.x - b.x) * (a.y + b.y);
        sum = {sum.x + a.x, sum.y + a.y, sum.z + a.z};
        lo = {std::min(lo.x, a.x), std::min(lo.y, a.y), std::min(lo.z, a.z)};
        hi = {std::max(hi.x, a.x), std::max(hi.y, a.y), std::max(hi.z, a.z)};
    }
    const double size = std::sqrt(dot(hi - lo, hi - lo));
    const double normalLength = std::sqrt(dot(normal, normal));
    auto fan = [&] {
        for (std::uint32_t k = 1; k + 1 < n; ++k) triangles_.push_back({0, k, k + 1});
    };
    // Zero net area (all corners on a line or one point, or lobes that cancel): no plane to
    // clip in. The fan keeps the corners; it covers area only if the lobes had some.
    if (!(normalLength > 1e-10 * size * size)) {
        fan();
        double folded = 0;
        Vec3d origin = corner(0);
        for (std::size_t k = 1; k + 1 < n; ++k) {
            Vec3d c = cross(corner(k) - origin, corner(k + 1) - origin);
            folded += std::sqrt(dot(c, c));
        }
        if (folded > 1e-6 * size * size) ++facts_.nonSimpleFaces;
        return;
    }

    const Vec3d unitNormal = scaled(normal, 1 / normalLength);
    const Vec3d centroid = scaled(sum, 1 / static_cast<double>(n));
    double deviation = 0;
    for (std::size_t i = 0; i < n; ++i) {
        deviation = std::max(deviation, std::abs(dot(corner(i) - centroid, unitNormal)));
    }
    const auto nonPlanarity = static_cast<float>(deviation / size);
    facts_.largestNonPlanarity = std::max(facts_.largestNonPlanarity, nonPlanarity);
    if (nonPlanarity > kNonPlanarTolerance) ++facts_.nonPlanarFaces;

    // A basis (u, v) of the plane with u x v = the normal, so that the face runs
    // counter-clockwise in it.
    Vec3d axis{1, 0, 0};
    if (std::abs(unitNormal.y) < std::abs(unitNormal.x)) axis = {0, 1, 0};
    if (std::abs(unitNormal.z) < std::min(std::abs(unitNormal.x), std::abs(unitNormal.y)))
        axis = {0, 0, 1};
    Vec3d u = cross(unitNormal, axis);
    u = scaled(u, 1 / std::sqrt(dot(u, u)));
    const Vec3d v = cross(unitNormal, u);
    points_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        Vec3d d = corner(i) - centroid;
        points_[i] = {dot(d, u), dot(d, v)};
    }

    // The fan accepts triangles flat within float rounding of collinear corners; ear clipping
    // tells convex from flat nearly exactly.
    const double fanEpsilon = 1e-6 * size * size;
    if (fanIsValid(fanEpsilon)) {
        fan();
        return;
    }
    clipEars(1e-12 * size * size);
    for (const Triangle& t : triangles_) {
        const Point &a = points_[t[0]], &b = points_[t[1]], &c = points_[t[2]];
        if (orient(a.x, a.y, b.x, b.y, c.x, c.y) < -fanEpsilon) {
            ++facts_.nonSimpleFaces;
            break;
        }
    }
}

// The usual polygon face, a quad, without the general path's plane and basis: for four corners
// Newell's normal is the cross product of the diagonals, every corner lies |(p1 - p0) . n| / 2
// from the plane through the centroid, and the fan is valid when neither of its triangles runs
// backwards (within the general path's tolerance). False, for the general path, when the fan is
// not valid or the quad has no area.
bool PolygonTriangulator::splitQuad(std::span<const Vec3> positions, const std::uint32_t* corners) {
    const Vec3d p0 = toDouble(positions[corners[0]]), p1 = toDouble(positions[corners[1]]),
                p2 = toDouble(positions[corners[2]]), p3 = toDouble(positions[corners[3]]);
    const Vec3d d1 = p1 - p0, d2 = p2 - p0, d3 = p3 - p0;
    const Vec3d normal = cross(d2, p3 - p1);
    const double normal2 = dot(normal, normal);
    const Vec3d lo{std::min({p0.x, p1.x, p2.x, p3.x}), std::min({p0.y, p1.y, p2.y, p3.y}),
                   std::min({p0.z, p1.z, p2.z, p3.z})};
    const Vec3d hi{std::max({p0.x, p1.x, p2.x, p3.x}), std::max({p0.y, p1.y, p2.y, p3.y}),
                   std::max({p0.z, p1.z, p2.z, p3.z})};
    const double size2 = dot(hi - lo, hi - lo);
    // The general path's tests, squared: a square root per quad was most of a quad's time.
    if (!(normal2 > 1e-20 * size2 * size2)) return false;
    const double turn1 = dot(cross(d1, d2), normal), turn2 = dot(cross(d2, d3), normal);
    if (turn1 < 0 || turn2 < 0) {
        const double fanEpsilon = 1e-6 * size2 * std::sqrt(normal2);
        if (turn1 < -fanEpsilon || turn2 < -fanEpsilon) return false;
    }
    ++facts_.polygonFaces;
    // Non-planarity |d1 . n| / (2 |n| size), compared squared and without dividing.
    const double along = dot(d1, normal), along2 = along * along, scale = 4 * normal2 * size2;
    const auto tolerance = static_cast<double>(kNonPlanarTolerance);
    if (along2 > tolerance * tolerance * scale) ++facts_.nonPlanarFaces;
    const auto largest = static_cast<double>(facts_.largestNonPlanarity);
    if (along2 > largest * largest * scale) {
        facts_.largestNonPlanarity = static_cast<float>(std::sqrt(along2 / scale));
    }
    triangles_.push_back({0, 1, 2});
    triangles_.push_back({0, 2, 3});
    return true;
}

// The fan's triangles, signed by their winding, add up to the face's winding number at every
// point (any ear-clipping sequence does). When none of them runs backwards, each point is then
// covered exactly as often as the outline winds around it: once inside and never outside for a
// simple face, which is then split correctly; and as often as a face wound twice or more
// (a fan of corner 0, then, is as good as any split).
bool PolygonTriangulator::fanIsValid(double epsilon) const {
    const Point origin = points_[0];
    for (std::size_t k = 1; k + 1 < points_.size(); ++k) {
        const Point &b = points_[k], &c = points_[k + 1];
        if (orient(origin.x, origin.y, b.x, b.y, c.x, c.y) < -epsilon) return false;
    }
    return true;
}

// Ear clipping (Meisters' two ears theorem): a corner whose triangle with its neighbours is
// convex and holds no other corner can be cut off, leaving a simple polygon. Only corners that
// were not convex can lie inside an ear, so only they are tested. When no ear is left (rounding,
// or a self-intersecting or folded face), the search relaxes in steps: a flat corner (zero-area
// triangle), then any convex corner, then any corner; every step removes one corner, so a face
// of n corners takes at most 4 n^2 steps, each paid from the work allowance.
void PolygonTriangulator::clipEars(double epsilon) {
    const auto n = static_cast<std::uint32_t>(points_.size());
    next_.resize(n);
    previous_.resize(n);
    removed_.assign(n, false);
    reflex_.clear();
    for (std::uint32_t i = 0; i < n; ++i) {
        next_[i] = i + 1 == n ? 0 : i + 1;
        previous_[i] = i == 0 ? n - 1 : i - 1;
    }
    auto turn = [&](std::uint32_t i) {
        const Point &a = points_[previous_[i]], &b = points_[i], &c = points_[next_[i]];
        return orient(a.x, a.y, b.x, b.y, c.x, c.y);
    };
    for (std::uint32_t i = 0; i < n; ++i) {
        if (!(turn(i) > epsilon)) reflex_.push_back(i);
    }

    std::uint32_t remaining = n, ear = 0, stop = 0;
    int relaxation = 0;  // 0: true ears; 1: flat corners; 2: convex corners; 3: any corner
    while (remaining > 3) {
        if (workLeft_ == 0) {
            // The rest as a fan of its corners: n - 2 triangles still, but unchecked.
            ++facts_.facesBeyondWorkLimit;
            std::uint32_t first = ear, k = next_[first];
            while (next_[k] != first) {
                triangles_.push_back({first, k, next_[k]});
                k = next_[k];
            }
            return;
        }
        --workLeft_;
        const double t = turn(ear);
        bool take = false;
        switch (relaxation) {
            case 0:
                take = t > epsilon && isEar(ear);
                break;
            case 1:
                take = std::abs(t) <= epsilon;
                break;
            case 2:
                take = t > epsilon;
                break;
            default:
                take = true;
                break;
        }
        if (take) {
            const std::uint32_t after = next_[ear];
            clip(ear);
            --remaining;
            ear = stop = after;
            relaxation = 0;
        } else {
            ear = next_[ear];
            if (ear == stop) ++relaxation;
        }
    }
    triangles_.push_back({previous_[ear], ear, next_[ear]});
}

bool PolygonTriangulator::isEar(std::uint32_t i) {
    const std::uint32_t p = previous_[i], q = next_[i];
    const Point a = points_[p], b = points_[i], c = points_[q];
    auto same = [](Point s, Point t) { return s.x == t.x && s.y == t.y; };
    for (std::uint32_t r : reflex_) {
        if (removed_[r] || r == p || r == i || r == q) continue;
        if (workLeft_ == 0) return false;
        --workLeft_;
        const Point x = points_[r];
        // A repeated corner at one of the ear's own corners does not block it.
        if (same(x, a) || same(x, b) || same(x, c)) continue;
        if (orient(a.x, a.y, b.x, b.y, x.x, x.y) >= 0 &&
            orient(b.x, b.y, c.x, c.y, x.x, x.y) >= 0 &&
            orient(c.x, c.y, a.x, a.y, x.x, x.y) >= 0) {
            return false;
        }
    }
    return true;
}

void PolygonTriangulator::clip(std::uint32_t i) {
    const std::uint32_t p = previous_[i], q = next_[i];
    triangles_.push_back({p, i, q});
    next_[p] = q;
    previous_[q] = p;
    removed_[i] = true;
}

void PolygonFaceSplitter::addFace(TriangleMesh& mesh, const std::uint32_t* positions,
                                  const std::uint32_t* normals, std::size_t n, bool verticesRead) {
    for (std::size_t k = 0; k < n && verticesRead; ++k) {
        if (positions[k] >= mesh.positions.size()) verticesRead = false;
    }
    if (verticesRead) {
        triangulator_.triangulate(mesh.positions, positions, n);
    } else {
        deferred_.push_back(
            {mesh.triangles.size(), deferredPositions_.size(), n, normals != nullptr});
        deferredPositions_.insert(deferredPositions_.end(), positions, positions + n);
        if (normals != nullptr)
            deferredNormals_.insert(deferredNormals_.end(), normals, normals + n);
        else
            deferredNormals_.resize(deferredPositions_.size());
    }
    // Element by element into the new triangle: push_back of a temporary stalled on reading
    // back what had just been stored (store forwarding).
    for (std::size_t k = 0; k + 2 < n; ++k) {
        const Triangle corners = verticesRead ? triangulator_.triangles()[k]
                                              : Triangle{0, static_cast<std::uint32_t>(k + 1),
                                                         static_cast<std::uint32_t>(k + 2)};
        Triangle& triangle = mesh.triangles.emplace_back();
        for (int i = 0; i < 3; ++i) triangle[i] = positions[corners[i]];
        if (normals != nullptr) {
            Triangle& normalTriangle = mesh.normalTriangles.emplace_back();
            for (int i = 0; i < 3; ++i) normalTriangle[i] = normals[corners[i]];
        }
    }
}

void PolygonFaceSplitter::finish(TriangleMesh& mesh) {
    // A face without normals after a deferred one empties the normal triangles.
    const bool normalsKept = mesh.normalTriangles.size() == mesh.triangles.size();
    for (const DeferredFace& face : deferred_) {
        const std::uint32_t* positions = deferredPositions_.data() + face.firstCorner;
        const std::uint32_t* normals = deferredNormals_.data() + face.firstCorner;
        triangulator_.triangulate(mesh.positions, positions, face.cornerCount);
        for (std::size_t k = 0; k + 2 < face.cornerCount; ++k) {
            const Triangle& corners = triangulator_.triangles()[k];
            for (int i = 0; i < 3; ++i) {
                mesh.triangles[face.firstTriangle + k][i] = positions[corners[i]];
                if (face.hasNormals && normalsKept) {
                    mesh.normalTriangles[face.firstTriangle + k][i] = normals[corners[i]];
                }
            }
        }
    }
    deferred_.clear();
    mesh.fileFacts.polygons = triangulator_.facts();
}

}  // namespace shadelab
