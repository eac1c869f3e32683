// Face normals, the three vertex-normal weightings, crease splitting and file normals.
#include "shadelab/mesh/normals.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "shadelab/core/bit_cast.h"
#include "shadelab/core/error.h"
#include "shadelab/core/parallel.h"

namespace shadelab {
namespace {

// Unit normal of triangle t, or zero when it is degenerate. The edges are scaled before the
// cross product, which would overflow for coordinates beyond about 1e19.
Vec3 unitFaceNormal(const TriangleMesh& mesh, const Triangle& t) {
    Vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
    Vec3 u = b - a, v = c - a;
    auto largest = [](Vec3 e) {
        return std::max({std::fabs(e.x), std::fabs(e.y), std::fabs(e.z)});
    };
    float lu = largest(u), lv = largest(v);
    // Edges of ordinary size need no scaling: scaling by powers of two changes no bit of the
    // unit normal while nothing underflows or overflows, and frexp/ldexp per face cost more
    // than the rest of the normal.
    if (lu >= 0x1p-30f && lu <= 0x1p30f && lv >= 0x1p-30f && lv <= 0x1p30f)
        return normalizeOrZero(cross(u, v));
    return normalizeOrZero(cross(scaledToUnitRange(u), scaledToUnitRange(v)));
}

// Runs perFace(f) for every face, on all cores: callers write only face f's own results.
constexpr int kFacesPerTask = 1 << 15;

template <class PerFace>
void forEachFaceInParallel(std::size_t faceCount, PerFace&& perFace) {
    int tasks = static_cast<int>((faceCount + kFacesPerTask - 1) / kFacesPerTask);
    parallelFor(tasks, 0, [&](int task) {
        std::size_t begin = std::size_t(task) * kFacesPerTask;
        std::size_t end = std::min(faceCount, begin + kFacesPerTask);
        for (std::size_t f = begin; f < end; ++f) perFace(f);
    });
}

// Interior angle at corner `at` of a triangle, in radians; 0 for a degenerate corner.
float cornerAngle(Vec3 at, Vec3 p, Vec3 q) {
    Vec3 u = normalizeOrZero(p - at), v = normalizeOrZero(q - at);
    if (u == Vec3{} || v == Vec3{}) return 0.0f;
    return std::acos(std::clamp(dot(u, v), -1.0f, 1.0f));
}

// What one face adds to the normal of its corner k under a weighting method.
Vec3 cornerContribution(const TriangleMesh& mesh, const Triangle& t, int k, Vec3 unitFaceNormal,
                        NormalMethod method) {
    switch (method) {
        case NormalMethod::Area:
            return faceNormalScaled(mesh, t) * 0.5f;
        case NormalMethod::Angle:
            return unitFaceNormal * cornerAngle(mesh.positions[t[k]],
                                                mesh.positions[t[(k + 1) % 3]],
                                                mesh.positions[t[(k + 2) % 3]]);
        case NormalMethod::Auto:
        case NormalMethod::Mean:
            break;
    }
    return unitFaceNormal;
}

// Faces incident to each position, in compressed rows: faces of vertex v are
// faceOfCorner[start[v] .. start[v+1]), with the corner index alongside.
struct VertexFaces {
    std::vector<std::uint32_t> start;
    std::vector<std::uint32_t> face;
    std::vector<std::uint8_t> corner;
};

VertexFaces buildVertexFaces(const TriangleMesh& mesh) {
    VertexFaces vf;
    vf.start.assign(mesh.positions.size() + 1, 0);
    for (const Triangle& t : mesh.triangles)
        for (std::uint32_t v : t) ++vf.start[v + 1];
    for (std::size_t i = 1; i < vf.start.size(); ++i) vf.start[i] += vf.start[i - 1];
    vf.face.resize(mesh.triangles.size() * 3);
    vf.corner.resize(mesh.triangles.size() * 3);
    std::vector<std::uint32_t> fill(vf.start.begin(), vf.start.end() - 1);
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
        for (int k = 0; k < 3; ++k) {
            std::uint32_t slot = fill[mesh.triangles[f][k]]++;
            vf.face[slot] = static_cast<std::uint32_t>(f);
            vf.corner[slot] = static_cast<std::uint8_t>(k);
        }
    return vf;
}

std::string creaseLimitMessage(const VertexFaces& vf) {
    std::uint32_t most = 0;
    for (std::size_t v = 0; v + 1 < vf.start.size(); ++v)
        most = std::max(most, vf.start[v + 1] - vf.start[v]);
    return "crease normals: a vertex is shared by " + std::to_string(most) +
           " triangles, too many to compare each face around it with every other (the limit "
           "for this mesh was reached); use --crease 180 (crease = 180 in a scene file) for "
           "smooth normals";
}

}  // namespace

namespace {

template <class Container>
void computeFaceNormalsInto(const TriangleMesh& mesh, Container& normals) {
    normals.resize(mesh.triangles.size());
    forEachFaceInParallel(mesh.triangles.size(), [&](std::size_t f) {
        normals[f] = unitFaceNormal(mesh, mesh.triangles[f]);
    });
}

}  // namespace

std::vector<Vec3> computeFaceNormals(const TriangleMesh& mesh) {
    std::vector<Vec3> normals;
    computeFaceNormalsInto(mesh, normals);
    return normals;
}

namespace {

// Vertex normals from already computed unit face normals. The per-corner contributions are
// computed in parallel; they are summed in face order on one thread (the order fixes the
// rounding, so the normals do not depend on the thread count).
template <class FaceNormals>
HugeVector<Vec3> vertexNormalsFromFaces(const TriangleMesh& mesh, const FaceNormals& faceNormals,
                                        NormalMethod method) {
    HugeVector<Vec3> sums(mesh.positions.size());
    const std::size_t faceCount = mesh.triangles.size();
    if (method == NormalMethod::Mean || method == NormalMethod::Auto) {
        for (std::size_t f = 0; f < faceCount; ++f)
            for (std::uint32_t v : mesh.triangles[f]) sums[v] += faceNormals[f];
    } else {
        HugeVector<Vec3> corners(3 * faceCount);
        forEachFaceInParallel(faceCount, [&](std::size_t f) {
            for (int k = 0; k < 3; ++k)
                corners[3 * f + k] =
                    cornerContribution(mesh, mesh.triangles[f], k, faceNormals[f], method);
        });
        for (std::size_t f = 0; f < faceCount; ++f)
            for (int k = 0; k < 3; ++k) sums[mesh.triangles[f][k]] += corners[3 * f + k];
    }
    int tasks = static_cast<int>((sums.size() + kFacesPerTask - 1) / kFacesPerTask);
    parallelFor(tasks, 0, [&](int task) {
        std::size_t begin = std::size_t(task) * kFacesPerTask;
        std::size_t end = std::min(sums.size(), begin + kFacesPerTask);
        for (std::size_t v = begin; v < end; ++v) sums[v] = normalizeOrZero(sums[v]);
    });
    return sums;
}

}  // namespace

std::vector<Vec3> computeVertexNormals(const TriangleMesh& mesh, NormalMethod method) {
    HugeVector<Vec3> normals = vertexNormalsFromFaces(mesh, computeFaceNormals(mesh), method);
    return std::vector<Vec3>(normals.begin(), normals.end());
}

namespace {

// One shading vertex per distinct (position index, normal) pair: corners that end up with the
// same normal keep sharing a vertex, so Gouraud stays continuous where the surface is smooth.
// Pairs are found through a hash table (open addressing, linear probing, at most half full), so
// that a position with thousands of distinct normals (the apex of a fine cone, or a file that
// gives every corner its own normal) costs no more per corner than any other.
class ShadingVertexTable {
public:
    ShadingVertexTable(ShadingMesh& out, std::size_t expectedVertices) : out_(out) {
        std::size_t capacity = 64;
        while (capacity < 2 * expectedVertices) capacity *= 2;
        slots_.assign(capacity, kNone);
    }

    std::uint32_t vertexFor(const TriangleMesh& mesh, std::uint32_t position, Vec3 normal) {
        std::size_t mask = slots_.size() - 1;
        std::size_t slot = hash(position, normal) & mask;
        for (;; slot = (slot + 1) & mask) {
            std::uint32_t v = slots_[slot];
            if (v == kNone) break;
            if (positionOf_[v] == position && out_.normals[v] == normal) return v;
        }
        auto v = static_cast<std::uint32_t>(out_.positions.size());
        out_.positions.push_back(mesh.positions[position]);
        out_.normals.push_back(normal);
        positionOf_.push_back(position);
        slots_[slot] = v;
        if (2 * out_.positions.size() > slots_.size()) grow();
        return v;
    }

private:
    static constexpr std::uint32_t kNone = 0xffffffffu;

    // Equal normals must hash alike: -0 == +0, so their bit patterns are unified first (the
    // normals are finite, never NaN).
    static std::size_t hash(std::uint32_t position, Vec3 n) {
        std::uint64_t h = position * 0x9e3779b97f4a7c15ull;
        for (int axis = 0; axis < 3; ++axis) {
            auto bits = bitCast<std::uint32_t>(n[axis] == 0.0f ? 0.0f : n[axis]);
            h = (h ^ (h >> 29) ^ bits) * 0xbf58476d1ce4e5b9ull;
        }
        return static_cast<std::size_t>(h ^ (h >> 32));
    }

    void grow() {
        std::vector<std::uint32_t> old(slots_.size() * 2, kNone);
        old.swap(slots_);
        std::size_t mask = slots_.size() - 1;
        for (std::uint32_t v : old) {
            if (v == kNone) continue;
            std::size_t slot = hash(positionOf_[v], out_.normals[v]) & mask;
            while (slots_[slot] != kNone) slot = (slot + 1) & mask;
            slots_[slot] = v;
        }
    }

    ShadingMesh& out_;
    std::vector<std::uint32_t> slots_;
    std::vector<std::uint32_t> positionOf_;  // per shading vertex
};

}  // namespace

ShadingMesh buildShadingMesh(const TriangleMesh& mesh, NormalMethod method, float creaseDeg) {
    ShadingMesh out;
    computeFaceNormalsInto(mesh, out.faceNormals);

    bool useFileNormals = method == NormalMethod::Auto && mesh.hasFileNormals();
    bool useCrease = !useFileNormals && creaseDeg < 180.0f;

    if (!useFileNormals && !useCrease) {
        // Smooth everywhere: one normal per position, the file's topology as it is.
        out.positions.assign(mesh.positions.begin(), mesh.positions.end());
        out.normals = vertexNormalsFromFaces(mesh, out.faceNormals, method);
        out.triangles.assign(mesh.triangles.begin(), mesh.triangles.end());
        return out;
    }

    // File normals with a zero length (or a crease corner with no usable face) fall back to the
    // smooth computed normal, so nothing is shaded as if it had no normal at all.
    HugeVector<Vec3> smooth = vertexNormalsFromFaces(mesh, out.faceNormals, method);
    out.triangles.resize(mesh.triangles.size());
    ShadingVertexTable table(out, mesh.positions.size());
    out.positions.reserve(mesh.positions.size());
    out.normals.reserve(mesh.positions.size());

    if (useFileNormals) {
        for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
            for (int k = 0; k < 3; ++k) {
                std::uint32_t p = mesh.triangles[f][k];
                Vec3 n = normalizeOrZero(mesh.normals[mesh.normalTriangles[f][k]]);
                if (n == Vec3{}) n = smooth[p];
                out.triangles[f][k] = table.vertexFor(mesh, p, n);
            }
        return out;
    }

    // Crease: a corner averages only the incident faces within creaseDeg of its own face. That
    // visits every face around a vertex once per corner there, which is quadratic in the number
    // of faces sharing the vertex. Two things keep it bounded: corners with the position and
    // face normal of the previous corner at that position get the same normal without the visit
    // (the triangles of a fan-split planar polygon all share its normal), and a stated limit on
    // the visits refuses the rest (a cone of millions of facets) instead of running for hours.
    const std::uint64_t visitLimit =
        kCreaseVisitAllowance + kCreaseVisitsPerCorner * 3 * std::uint64_t(mesh.triangles.size());
    std::uint64_t visits = 0;
    float cosCrease = std::cos(radians(std::max(creaseDeg, 0.0f)));
    VertexFaces vf = buildVertexFaces(mesh);
    // The corner angles, once each rather than once per visit (the same values, so the same
    // sums as cornerContribution gives).
    std::vector<float> angles;
    if (method == NormalMethod::Angle) {
        angles.resize(3 * mesh.triangles.size());
        for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
            for (int k = 0; k < 3; ++k) {
                const Triangle& t = mesh.triangles[f];
                angles[3 * f + k] =
                    cornerAngle(mesh.positions[t[k]], mesh.positions[t[(k + 1) % 3]],
                                mesh.positions[t[(k + 2) % 3]]);
            }
    }
    constexpr Vec3 kNoNormal{2, 2, 2};  // no unit or zero normal equals it
    std::vector<Vec3> lastOwn(mesh.positions.size(), kNoNormal), lastNormal(mesh.positions.size());
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
        Vec3 own = out.faceNormals[f];
        for (int k = 0; k < 3; ++k) {
            std::uint32_t p = mesh.triangles[f][k];
            if (lastOwn[p] == own) {
                out.triangles[f][k] = table.vertexFor(mesh, p, lastNormal[p]);
                continue;
            }
            Vec3 sum{};
            if (own == Vec3{}) {
                sum = smooth[p];
            } else {
                visits += vf.start[p + 1] - vf.start[p];
                if (visits > visitLimit) throw Error(ErrorKind::Limit, creaseLimitMessage(vf));
                for (std::uint32_t s = vf.start[p]; s < vf.start[p + 1]; ++s) {
                    std::uint32_t g = vf.face[s];
                    if (dot(out.faceNormals[g], own) < cosCrease) continue;
                    sum += method == NormalMethod::Angle
                               ? out.faceNormals[g] * angles[3 * std::size_t(g) + vf.corner[s]]
                               : cornerContribution(mesh, mesh.triangles[g], vf.corner[s],
                                                    out.faceNormals[g], method);
                }
            }
            Vec3 n = normalizeOrZero(sum);
            if (n == Vec3{}) n = own;
            lastOwn[p] = own;
            lastNormal[p] = n;
            out.triangles[f][k] = table.vertexFor(mesh, p, n);
        }
    }
    return out;
}

}  // namespace shadelab
