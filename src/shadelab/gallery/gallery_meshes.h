// The meshes that the gallery's scene files name (scenes/gallery/meshes/*.obj), built in code
// so that their properties are known exactly; the stored files are formatObj() of these, and
// a test keeps the two equal.
#pragma once

#include <string>
#include <vector>

#include "shadelab/mesh/normals.h"
#include "shadelab/mesh/triangle_mesh.h"

namespace shadelab {

// A 2 x 2 square in z = 0 facing +Z: the left half two triangles, the right half a column of
// four quads. The right half's vertices (0, -0.5), (0, 0) and (0, 0.5) lie on the left half's
// edge from (0, -1) to (0, 1): exactly three T-junctions.
TriangleMesh makeTJunctionMesh();

// Eight vertical facets of a half cylinder of radius 1 around the Y axis, from -70 to 70
// degrees, facing +Z; y in [-1, 1].
TriangleMesh makeMachFacets();

// A corrugated sheet in z: ridges (z = 0.25) and valleys (z = 0) alternating every 0.5 in x over
// [-1.5, 1.5], y in [-1, 1]. Every inner vertex has two faces of mirrored slope, so its averaged
// normal is +Z. subdivided adds the midpoint column of each slope, whose normals are the slope's.
TriangleMesh makeCorrugatedSheet(bool subdivided);

// A patch of the sphere of radius kCapRadius centred at kCapCentre over the square [-1, 1]^2 in
// xy (z = 0.5 at the middle, -0.09 at the corners), triangulated irregularly on purpose: a grid
// of unequal columns and rows (0.1 to 0.45 wide), each cell split along one diagonal or the
// other, around an off-centre point, or into two fans of five thin triangles at opposite corners,
// so that the faces around a vertex differ in number, size and corner angle. No T-junctions.
constexpr float kCapRadius = 2.0f;
constexpr Vec3 kCapCentre{0, 0, -1.5f};
TriangleMesh makeIrregularCap();

// The true (analytic) unit normal of that sphere at p: (p - kCapCentre) / |p - kCapCentre|.
Vec3 capTrueNormal(Vec3 p);

struct NormalErrors {
    std::vector<float> degrees;      // per position: angle between computed and true normal
    std::vector<bool> interior;      // per position: not on the patch's border (|x|, |y| < 1)
    double meanDeg = 0, maxDeg = 0;  // over the interior vertices
    int interiorCount = 0;
};

// The angle between computeVertexNormals(mesh, method) and capTrueNormal() at every vertex of a
// mesh of the cap. Border vertices see faces on one side only, so every method tilts them
// inwards; the statistics leave them out.
NormalErrors capNormalErrors(const TriangleMesh& mesh, NormalMethod method);

struct GalleryMeshFile {
    std::string file;  // relative to scenes/gallery
    TriangleMesh mesh;
    std::string comment;
};

// Every generated mesh with its file name under scenes/gallery/.
std::vector<GalleryMeshFile> galleryMeshFiles();

}  // namespace shadelab
