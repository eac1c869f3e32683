// A TriangleMesh from arrays the caller owns (NumPy's, or any strided 2-D buffer): vertices,
// triangle indices and optional per-vertex normals and colours, checked with the readers' limits
// and the contract of loadMesh before the renderer sees them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "shadelab/mesh/triangle_mesh.h"

namespace shadelab {

// The element types a caller may describe. Bool is refused everywhere (True is no coordinate
// and no index); Other stands for any type without a meaning here (complex, float16, object,
// strings, structured records), named by ArrayView::otherTypeName in messages.
enum class ElementType : std::uint8_t {
    Float32,
    Float64,
    Int8,
    Int16,
    Int32,
    Int64,
    UInt8,
    UInt16,
    UInt32,
    UInt64,
    Bool,
    Other,
};

// "float32", "uint8", "bool"; for Other, the name the caller gave.
std::string elementTypeName(ElementType type, const std::string& otherTypeName = "other");

// A view of caller-owned memory: element (i, j) of a 2-D array starts at
// data + i * strides[0] + j * strides[1] bytes. Strides may be negative (a reversed view) or
// zero (a broadcast row); nothing is assumed about alignment. shape and strides hold as many
// entries as the array has dimensions, so that an array of the wrong rank is reported with its
// shape rather than misread. The memory must stay valid and unchanged while meshFromArrays
// runs; it is not kept afterwards.
struct ArrayView {
    const void* data = nullptr;
    ElementType type = ElementType::Float32;
    std::string otherTypeName;  // for ElementType::Other: what messages call the type
    bool byteSwapped = false;   // stored in the byte order opposite to this machine's
    std::vector<std::int64_t> shape;
    std::vector<std::int64_t> strides;  // bytes

    // A C-order (row-major) rows x cols array of elements of the given type.
    static ArrayView matrix(const void* data, ElementType type, std::int64_t rows,
                            std::int64_t cols);
};

// The size in bytes of one element of the type (0 for Other).
std::size_t elementSize(ElementType type);

struct MeshArrays {
    // (V, 3) positions in object space: any float or integer type, each value taken as the
    // nearest float, as the PLY reader takes its x, y, z.
    ArrayView vertices;
    // (F, 3) counter-clockwise triangles, 0-based indices into vertices: any integer type.
    ArrayView faces;
    // (V, 3) per-vertex normals (not necessarily unit; a zero one is replaced by the computed
    // normal, as a file's is): any float or integer type.
    std::optional<ArrayView> normals;
    // (V, 3) per-vertex linear RGB: floats in 0..1, or integers as the PLY reader scales them
    // (uint16 0..65535, any other integer type 0..255).
    std::optional<ArrayView> colors;
};

// The mesh the arrays describe, as a reader would give it: triangles index positions, and the
// per-vertex normals and colours give normalTriangles == colorTriangles == triangles. Throws
// Error naming the array (and row for contents):
//   ErrorKind::Usage  a shape or element type that is not the one expected
//                     ("faces: expected an integer array, got float64");
//   ErrorKind::Limit  more than kMaxMeshVertices vertices or kMaxMeshTriangles faces, checked
//                     before anything is allocated or read;
//   ErrorKind::Input  contents: no faces, an index out of range, a non-finite or out-of-float-
//                     range value, a colour outside its range
//                     ("faces[12]: index 99 is out of range (100 vertices)").
// Where a file reader is lenient (it keeps NaN positions, which the renderer skips, and clamps
// colours into 0..1), arrays are refused: a file comes from elsewhere and is drawn as best it
// can be, while an array comes from the caller's own program, where such a value is a mistake
// better named than hidden.
TriangleMesh meshFromArrays(const MeshArrays& arrays);

}  // namespace shadelab
