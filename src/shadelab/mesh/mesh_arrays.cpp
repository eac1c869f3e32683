// meshFromArrays: shapes and element types first, then the limits (before any allocation), then
// each value read through its strides, checked as it is converted.
#include "shadelab/mesh/mesh_arrays.h"

#include <cmath>
#include <cstring>
#include <type_traits>

#include "shadelab/core/bit_cast.h"
#include "shadelab/core/error.h"
#include "shadelab/core/text_parse.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/mesh/ply_format.h"
#include "shadelab/mesh/reader_support.h"

namespace shadelab {

std::string elementTypeName(ElementType type, const std::string& otherTypeName) {
    switch (type) {
        case ElementType::Float32:
            return "float32";
        case ElementType::Float64:
            return "float64";
        case ElementType::Int8:
            return "int8";
        case ElementType::Int16:
            return "int16";
        case ElementType::Int32:
            return "int32";
        case ElementType::Int64:
            return "int64";
        case ElementType::UInt8:
            return "uint8";
        case ElementType::UInt16:
            return "uint16";
        case ElementType::UInt32:
            return "uint32";
        case ElementType::UInt64:
            return "uint64";
        case ElementType::Bool:
            return "bool";
        case ElementType::Other:
            break;
    }
    return otherTypeName;
}

std::size_t elementSize(ElementType type) {
    switch (type) {
        case ElementType::Int8:
        case ElementType::UInt8:
        case ElementType::Bool:
            return 1;
        case ElementType::Int16:
        case ElementType::UInt16:
            return 2;
        case ElementType::Float32:
        case ElementType::Int32:
        case ElementType::UInt32:
            return 4;
        case ElementType::Float64:
        case ElementType::Int64:
        case ElementType::UInt64:
            return 8;
        case ElementType::Other:
            break;
    }
    return 0;
}

ArrayView ArrayView::matrix(const void* data, ElementType type, std::int64_t rows,
                            std::int64_t cols) {
    const auto size = static_cast<std::int64_t>(elementSize(type));
    ArrayView view;
    view.data = data;
    view.type = type;
    view.shape = {rows, cols};
    view.strides = {cols * size, size};
    return view;
}

namespace {

bool isFloatType(ElementType type) {
    return type == ElementType::Float32 || type == ElementType::Float64;
}

bool isIntegerType(ElementType type) {
    return type != ElementType::Bool && type != ElementType::Other && !isFloatType(type);
}

[[noreturn]] void failUsage(const std::string& message) { throw Error(ErrorKind::Usage, message); }

// "(4,)", "(100, 3)", "()": as Python writes a shape, the form NumPy users read.
std::string shapeText(const std::vector<std::int64_t>& shape) {
    std::string out = "(";
    for (std::size_t i = 0; i < shape.size(); ++i) {
        if (i > 0) out += ", ";
        out += std::to_string(shape[i]);
    }
    if (shape.size() == 1) out += ",";
    return out + ")";
}

// The array is 2-D with 3 columns (and `rows` rows when given), its type one of those allowed.
void checkLayout(const ArrayView& array, const char* name, const char* rowsName, std::int64_t rows,
                 bool integersOnly) {
    const bool shapeOk = array.shape.size() == 2 && array.shape[1] == 3 && array.shape[0] >= 0 &&
                         (rows < 0 || array.shape[0] == rows);
    if (!shapeOk) {
        const std::string expected = rows < 0
                                         ? std::string("(") + rowsName + ", 3)"
                                         : "(" + std::to_string(rows) + ", 3), one row per vertex";
        std::string message = std::string(name) + ": expected an array of shape " + expected +
                              ", got shape " + shapeText(array.shape);
        if (array.shape.size() == 2 && array.shape[1] == 4 && std::string(name) == "colors") {
            message += " (colours have no alpha here: pass the first three columns)";
        }
        failUsage(message);
    }
    if (array.strides.size() != array.shape.size()) {
        failUsage(std::string(name) + ": the view gives " + std::to_string(array.strides.size()) +
                  " strides for " + std::to_string(array.shape.size()) + " dimensions");
    }
    const bool typeOk = integersOnly ? isIntegerType(array.type)
                                     : isIntegerType(array.type) || isFloatType(array.type);
    if (!typeOk) {
        failUsage(std::string(name) + ": expected " +
                  (integersOnly ? "an integer array" : "a float or integer array") + ", got " +
                  elementTypeName(array.type, array.otherTypeName));
    }
    if (array.data == nullptr && array.shape[0] > 0) failUsage(std::string(name) + ": no data");
}

template <class T>
T loadElement(const unsigned char* p, bool swap) {
    if constexpr (sizeof(T) == 1) {
        T value;
        std::memcpy(&value, p, 1);
        return value;
    } else {
        using Bits =
            std::conditional_t<sizeof(T) == 2, std::uint16_t,
                               std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>;
        return bitCast<T>(detail::ply::loadBits<Bits>(p, swap));
    }
}

// Calls visit(std::type_identity<T>{}) with the C++ type of the (float or integer) elements.
template <class Visit>
void visitElementType(ElementType type, Visit&& visit) {
    switch (type) {
        case ElementType::Float32:
            return visit(std::type_identity<float>{});
        case ElementType::Float64:
            return visit(std::type_identity<double>{});
        case ElementType::Int8:
            return visit(std::type_identity<std::int8_t>{});
        case ElementType::Int16:
            return visit(std::type_identity<std::int16_t>{});
        case ElementType::Int32:
            return visit(std::type_identity<std::int32_t>{});
        case ElementType::Int64:
            return visit(std::type_identity<std::int64_t>{});
        case ElementType::UInt8:
            return visit(std::type_identity<std::uint8_t>{});
        case ElementType::UInt16:
            return visit(std::type_identity<std::uint16_t>{});
        case ElementType::UInt32:
            return visit(std::type_identity<std::uint32_t>{});
        case ElementType::UInt64:
            return visit(std::type_identity<std::uint64_t>{});
        case ElementType::Bool:
        case ElementType::Other:
            break;  // refused by checkLayout
    }
}

// Calls each(row, column, value) for the rows x 3 elements in row order.
template <class T, class Each>
void forEachElement(const ArrayView& array, Each&& each) {
    const auto* base = static_cast<const unsigned char*>(array.data);
    const std::int64_t rows = array.shape[0];
    const std::ptrdiff_t rowStride = array.strides[0], columnStride = array.strides[1];
    for (std::int64_t i = 0; i < rows; ++i) {
        const unsigned char* row = base + i * rowStride;
        for (int k = 0; k < 3; ++k)
            each(i, k, loadElement<T>(row + k * columnStride, array.byteSwapped));
    }
}

// Positions or normals: each value as the nearest float, which must be finite.
HugeVector<Vec3> readVectors(const ArrayView& array, const char* name, const char* part) {
    HugeVector<Vec3> out(static_cast<std::size_t>(array.shape[0]));
    visitElementType(array.type, [&]<class T>(std::type_identity<T>) {
        forEachElement<T>(array, [&](std::int64_t i, int k, T value) {
            const auto converted = static_cast<float>(value);
            if constexpr (std::is_floating_point_v<T>) {
                if (!std::isfinite(converted)) {
                    const auto wide = static_cast<double>(value);
                    std::string where = std::string(name) + "[" + std::to_string(i) + "]: " + part +
                                        " " + std::to_string(k);
                    if (std::isfinite(wide)) {
                        throwInputError(where + " (" + formatDouble(wide) +
                                        ") is beyond the float32 range");
                    }
                    throwInputError(where + " is not finite (" + formatDouble(wide) + ")");
                }
            }
            out[static_cast<std::size_t>(i)][k] = converted;
        });
    });
    return out;
}

// Colours to linear 0..1: floats as they are, integers scaled as the PLY reader scales them.
HugeVector<Vec3> readColours(const ArrayView& array) {
    HugeVector<Vec3> out(static_cast<std::size_t>(array.shape[0]));
    visitElementType(array.type, [&]<class T>(std::type_identity<T>) {
        forEachElement<T>(array, [&](std::int64_t i, int k, T value) {
            // Built only on the way out: a string per value would cost more than the rest.
            auto where = [&] {
                return "colors[" + std::to_string(i) + "]: channel " + std::to_string(k) + " ";
            };
            if constexpr (std::is_floating_point_v<T>) {
                const auto wide = static_cast<double>(value);
                if (!std::isfinite(wide)) {
                    throwInputError(where() + "is not finite (" + formatDouble(wide) + ")");
                }
                if (!(wide >= 0.0 && wide <= 1.0)) {
                    throwInputError(where() + "is " + formatDouble(wide) +
                                    ", outside 0..1 (float colours are linear 0..1; integer "
                                    "ones 0..255)");
                }
                out[static_cast<std::size_t>(i)][k] = static_cast<float>(value);
            } else {
                const bool wide16 = array.type == ElementType::UInt16;
                const std::int64_t top = wide16 ? 65535 : 255;
                bool inRange;
                if constexpr (std::is_signed_v<T>) {
                    inRange = value >= 0 && static_cast<std::int64_t>(value) <= top;
                } else {
                    inRange = static_cast<std::uint64_t>(value) <= static_cast<std::uint64_t>(top);
                }
                if (!inRange) {
                    throwInputError(where() + "is " + std::to_string(value) + ", outside 0.." +
                                    std::to_string(top));
                }
                const float scale = detail::ply::colourScale(wide16 ? detail::ply::PlyType::UInt16
                                                                    : detail::ply::PlyType::UInt8);
                out[static_cast<std::size_t>(i)][k] = static_cast<float>(value) * scale;
            }
        });
    });
    return out;
}

// Indices of any integer width and signedness, compared without narrowing first: a uint64
// above 2^32 or a negative int8 is out of range, never wrapped into it.
HugeVector<Triangle> readTriangles(const ArrayView& array, std::uint64_t vertexCount) {
    HugeVector<Triangle> out(static_cast<std::size_t>(array.shape[0]));
    visitElementType(array.type, [&]<class T>(std::type_identity<T>) {
        if constexpr (std::is_integral_v<T>) {
            forEachElement<T>(array, [&](std::int64_t i, int k, T value) {
                bool inRange;
                if constexpr (std::is_signed_v<T>) {
                    inRange = value >= 0 && static_cast<std::uint64_t>(value) < vertexCount;
                } else {
                    inRange = static_cast<std::uint64_t>(value) < vertexCount;
                }
                if (!inRange) {
                    throwInputError("faces[" + std::to_string(i) + "]: index " +
                                    std::to_string(value) + " is out of range (" +
                                    detail::countOf(static_cast<std::int64_t>(vertexCount),
                                                    "vertex", "vertices") +
                                    ")");
                }
                out[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)] =
                    static_cast<std::uint32_t>(value);
            });
        }
    });
    return out;
}

}  // namespace

TriangleMesh meshFromArrays(const MeshArrays& arrays) {
    checkLayout(arrays.vertices, "vertices", "V", -1, false);
    checkLayout(arrays.faces, "faces", "F", -1, true);
    const std::int64_t vertexCount = arrays.vertices.shape[0];
    if (arrays.normals) checkLayout(*arrays.normals, "normals", "V", vertexCount, false);
    if (arrays.colors) checkLayout(*arrays.colors, "colors", "V", vertexCount, false);

    // The limits, in loadMesh's words, before anything is allocated: a broadcast view may claim
    // any number of rows over a few bytes of memory.
    const std::int64_t faceCount = arrays.faces.shape[0];
    if (static_cast<std::uint64_t>(vertexCount) > kMaxMeshVertices) {
        throw Error(ErrorKind::Limit, "vertices: " + std::to_string(vertexCount) +
                                          " vertices (the limit is " +
                                          std::to_string(kMaxMeshVertices) + ")");
    }
    if (static_cast<std::uint64_t>(faceCount) > kMaxMeshTriangles) {
        throw Error(ErrorKind::Limit, "faces: " + std::to_string(faceCount) +
                                          " triangles (the limit is " +
                                          std::to_string(kMaxMeshTriangles) + ")");
    }
    // As a file with no faces is refused by loadMesh.
    if (faceCount == 0) throwInputError("faces: no triangles");

    TriangleMesh mesh;
    mesh.positions = readVectors(arrays.vertices, "vertices", "coordinate");
    mesh.triangles = readTriangles(arrays.faces, static_cast<std::uint64_t>(vertexCount));
    if (arrays.normals) {
        mesh.normals = readVectors(*arrays.normals, "normals", "component");
        mesh.normalTriangles = mesh.triangles;
    }
    if (arrays.colors) {
        mesh.colors = readColours(*arrays.colors);
        mesh.colorTriangles = mesh.triangles;
    }
    validateMesh(mesh, "arrays");
    return mesh;
}

}  // namespace shadelab
