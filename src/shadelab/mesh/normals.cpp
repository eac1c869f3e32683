// Face normals, the three vertex-normal weightings, crease splitting and file normals.
#include "shadelab/mesh/normals.h"

#include <algorithm>
#include <cmath>

namespace shadelab {
namespace {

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

}  // namespace

std::vector<Vec3> computeFaceNormals(const TriangleMesh& mesh) {
    std::vector<Vec3> normals(mesh.triangles.size());
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
        normals[f] = normalizeOrZero(faceNormalScaled(mesh, mesh.triangles[f]));
    return normals;
}

std::vector<Vec3> computeVertexNormals(const TriangleMesh& mesh, NormalMethod method) {
    std::vector<Vec3> faceNormals = computeFaceNormals(mesh);
    std::vector<Vec3> sums(mesh.positions.size());
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
        const Triangle& t = mesh.triangles[f];
        for (int k = 0; k < 3; ++k)
            sums[t[k]] += cornerContribution(mesh, t, k, faceNormals[f], method);
    }
    for (Vec3& n : sums) n = normalizeOrZero(n);
    return sums;
}

namespace {

// One shading vertex per distinct (position index, normal) pair: corners that end up with the
// same normal keep sharing a vertex, so Gouraud stays continuous where the surface is smooth.
class ShadingVertexTable {
public:
    ShadingVertexTable(ShadingMesh& out, std::size_t positionCount)
        : out_(out), first_(positionCount, kNone) {}

    std::uint32_t vertexFor(const TriangleMesh& mesh, std::uint32_t position, Vec3 normal) {
        for (std::uint32_t v = first_[position]; v != kNone; v = next_[v])
            if (out_.normals[v] == normal) return v;
        auto v = static_cast<std::uint32_t>(out_.positions.size());
        out_.positions.push_back(mesh.positions[position]);
        out_.normals.push_back(normal);
        next_.push_back(first_[position]);
        first_[position] = v;
        return v;
    }

private:
    static constexpr std::uint32_t kNone = 0xffffffffu;
    ShadingMesh& out_;
    std::vector<std::uint32_t> first_;
    std::vector<std::uint32_t> next_;
};

}  // namespace

ShadingMesh buildShadingMesh(const TriangleMesh& mesh, NormalMethod method, float creaseDeg) {
    ShadingMesh out;
    out.faceNormals = computeFaceNormals(mesh);
    out.triangles.resize(mesh.triangles.size());

    bool useFileNormals = method == NormalMethod::Auto && mesh.hasFileNormals();
    bool useCrease = !useFileNormals && creaseDeg < 180.0f;

    if (!useFileNormals && !useCrease) {
        // Smooth everywhere: one normal per position, the file's topology as it is.
        out.positions = mesh.positions;
        out.normals = computeVertexNormals(mesh, method);
        out.triangles = mesh.triangles;
        return out;
    }

    // File normals with a zero length (or a crease corner with no usable face) fall back to the
    // smooth computed normal, so nothing is shaded as if it had no normal at all.
    std::vector<Vec3> smooth = computeVertexNormals(mesh, method);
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

    // Crease: a corner averages only the incident faces within creaseDeg of its own face.
    float cosCrease = std::cos(radians(std::max(creaseDeg, 0.0f)));
    VertexFaces vf = buildVertexFaces(mesh);
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
        Vec3 own = out.faceNormals[f];
        for (int k = 0; k < 3; ++k) {
            std::uint32_t p = mesh.triangles[f][k];
            Vec3 sum{};
            if (own == Vec3{}) {
                sum = smooth[p];
            } else {
                for (std::uint32_t s = vf.start[p]; s < vf.start[p + 1]; ++s) {
                    std::uint32_t g = vf.face[s];
                    if (dot(out.faceNormals[g], own) < cosCrease) continue;
                    sum += cornerContribution(mesh, mesh.triangles[g], vf.corner[s],
                                              out.faceNormals[g], method);
                }
            }
            Vec3 n = normalizeOrZero(sum);
            if (n == Vec3{}) n = own;
            out.triangles[f][k] = table.vertexFor(mesh, p, n);
        }
    }
    return out;
}

}  // namespace shadelab
