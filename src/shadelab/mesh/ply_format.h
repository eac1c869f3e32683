// The PLY format's pieces the reader works with: the scalar types and their sizes, a header's
// element and property layouts, the decoding of one binary value, and the colour properties.
// Inline, because the reader's record loops decode every value with them. Internal to the PLY
// reader.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "shadelab/core/bit_cast.h"
#include "shadelab/mesh/triangle_mesh.h"

namespace shadelab::detail::ply {

enum class PlyType : std::uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

inline bool parseType(std::string_view name, PlyType& type) {
    struct Alias {
        std::string_view name;
        PlyType type;
    };
    static constexpr Alias kAliases[] = {
        {"char", PlyType::Int8},       {"int8", PlyType::Int8},       {"uchar", PlyType::UInt8},
        {"uint8", PlyType::UInt8},     {"short", PlyType::Int16},     {"int16", PlyType::Int16},
        {"ushort", PlyType::UInt16},   {"uint16", PlyType::UInt16},   {"int", PlyType::Int32},
        {"int32", PlyType::Int32},     {"uint", PlyType::UInt32},     {"uint32", PlyType::UInt32},
        {"float", PlyType::Float32},   {"float32", PlyType::Float32}, {"double", PlyType::Float64},
        {"float64", PlyType::Float64},
    };
    for (const Alias& alias : kAliases) {
        if (alias.name == name) {
            type = alias.type;
            return true;
        }
    }
    return false;
}

inline std::size_t typeSize(PlyType type) {
    switch (type) {
        case PlyType::Int8:
        case PlyType::UInt8:
            return 1;
        case PlyType::Int16:
        case PlyType::UInt16:
            return 2;
        case PlyType::Int32:
        case PlyType::UInt32:
        case PlyType::Float32:
            return 4;
        case PlyType::Float64:
            return 8;
    }
    return 1;
}

inline bool isIntegerType(PlyType type) {
    return type != PlyType::Float32 && type != PlyType::Float64;
}

// What a property is used for; the value doubles as the slot in a decoded vertex record.
// Red, Green and Blue are a vertex's or a face's colour, by which element they are in.
enum class Role : std::uint8_t {
    X,
    Y,
    Z,
    NormalX,
    NormalY,
    NormalZ,
    Red,
    Green,
    Blue,
    Indices,
    None
};
constexpr int kRoleSlots = 9;  // the slots up to Indices

// The factor that takes a colour property to 0..1: an integer type's largest value (uchar 255,
// ushort 65535; the wider ones are written as 0..255 in practice) or 1 for a float.
inline float colourScale(PlyType type) {
    if (type == PlyType::UInt16) return 1.0f / 65535.0f;
    return isIntegerType(type) ? 1.0f / 255.0f : 1.0f;
}

struct Property {
    std::string name;
    PlyType type = PlyType::Float32;  // the item type for a list
    bool isList = false;
    PlyType countType = PlyType::UInt8;
    Role role = Role::None;
};

struct Element {
    std::string name;
    std::uint64_t count = 0;
    long line = 0;  // of the "element" statement, for messages about the whole element
    std::vector<Property> properties;
};

enum class Format { Ascii, BinaryLittleEndian, BinaryBigEndian };

template <typename Bits>
inline Bits loadBits(const unsigned char* p, bool swap) {
    Bits bits;
    std::memcpy(&bits, p, sizeof bits);
    if (swap) {
        if constexpr (sizeof(Bits) == 2) bits = __builtin_bswap16(bits);
        if constexpr (sizeof(Bits) == 4) bits = __builtin_bswap32(bits);
        if constexpr (sizeof(Bits) == 8) bits = __builtin_bswap64(bits);
    }
    return bits;
}

// Integer types only (the header check guarantees it for counts and indices).
inline std::int64_t decodeInteger(PlyType type, const unsigned char* p, bool swap) {
    switch (type) {
        case PlyType::Int8:
            return static_cast<std::int8_t>(p[0]);
        case PlyType::UInt8:
            return p[0];
        case PlyType::Int16:
            return static_cast<std::int16_t>(loadBits<std::uint16_t>(p, swap));
        case PlyType::UInt16:
            return loadBits<std::uint16_t>(p, swap);
        case PlyType::Int32:
            return static_cast<std::int32_t>(loadBits<std::uint32_t>(p, swap));
        case PlyType::UInt32:
            return loadBits<std::uint32_t>(p, swap);
        case PlyType::Float32:
        case PlyType::Float64:
            break;
    }
    return -1;
}

inline double decodeReal(PlyType type, const unsigned char* p, bool swap) {
    if (type == PlyType::Float32)
        return static_cast<double>(bitCast<float>(loadBits<std::uint32_t>(p, swap)));
    if (type == PlyType::Float64) return bitCast<double>(loadBits<std::uint64_t>(p, swap));
    return static_cast<double>(decodeInteger(type, p, swap));
}

// A property as the float the mesh stores. A float property is taken as its bits, never through
// a double: the conversion would turn a signalling NaN into a quiet one, or not, as the compiler
// happened to fold it.
inline float decodeFloat(PlyType type, const unsigned char* p, bool swap) {
    if (type == PlyType::Float32) return bitCast<float>(loadBits<std::uint32_t>(p, swap));
    return static_cast<float>(decodeReal(type, p, swap));
}

// Gives an element's red, green and blue properties (or diffuse_red, ...: both spellings are
// common) their roles when all three are scalars; false, and no roles, otherwise. The vertex
// element comes first in every file that has both, so vertex colours win over face colours.
inline bool assignColourRoles(Element& element, float (&scale)[3]) {
    static constexpr std::string_view kNames[2][3] = {
        {"red", "green", "blue"}, {"diffuse_red", "diffuse_green", "diffuse_blue"}};
    for (const auto& names : kNames) {
        Property* found[3] = {};
        for (Property& property : element.properties)
            for (int k = 0; k < 3; ++k)
                if (property.name == names[k] && !property.isList && found[k] == nullptr)
                    found[k] = &property;
        if (!found[0] || !found[1] || !found[2]) continue;
        for (int k = 0; k < 3; ++k) {
            found[k]->role = static_cast<Role>(static_cast<int>(Role::Red) + k);
            scale[k] = colourScale(found[k]->type);
        }
        return true;
    }
    return false;
}

// The colours to 0..1 (clamped: a float colour outside it, or NaN, is no colour a display
// shows) and, for vertex colours, each corner naming its vertex's.
inline void finishColours(TriangleMesh& mesh, const float (&scale)[3], bool vertexColours,
                          bool faceColours) {
    if (mesh.triangles.empty()) {
        mesh.colors = {};
        mesh.colorTriangles = {};
        return;
    }
    auto unit = [](float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; };
    for (Vec3& c : mesh.colors)
        c = {unit(c.x * scale[0]), unit(c.y * scale[1]), unit(c.z * scale[2])};
    if (vertexColours) mesh.colorTriangles = mesh.triangles;
    mesh.faceColors = faceColours;
}

}  // namespace shadelab::detail::ply
