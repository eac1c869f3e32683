// STL parsing and vertex welding.
#include "shadelab/mesh/stl_reader.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "shadelab/core/bit_cast.h"
#include "shadelab/core/text_encoding.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/mesh/reader_support.h"

namespace shadelab {

namespace {

using detail::parseFloat;
using detail::quoteToken;
using detail::TextScanner;
using detail::throwAtByte;
using detail::throwAtLine;

constexpr std::size_t kBinaryHeaderBytes = 84;  // 80-byte header, uint32 triangle count
constexpr std::size_t kBinaryFacetBytes = 50;   // normal, 3 corners (12 floats), uint16 attribute

// Open-addressing hash set of positions (linear probing, power-of-two capacity, at most half
// full). std::unordered_map would allocate a node per vertex; this keeps welding a small part of
// the load time for a million-facet file.
class VertexWelder {
public:
    VertexWelder(HugeVector<Vec3>& positions, std::size_t expectedVertices)
        : positions_(positions) {
        std::size_t capacity = 64;
        while (capacity < 2 * expectedVertices) capacity *= 2;
        slots_.assign(capacity, kEmpty);
    }

    // Index of the vertex at p, added if new. False when the vertex limit would be exceeded.
    bool add(Vec3 p, std::uint32_t& index) {
        // NaN equals nothing, itself included, so such a corner stays a vertex of its own.
        if (std::isnan(p.x) || std::isnan(p.y) || std::isnan(p.z)) return append(p, index);
        std::size_t mask = slots_.size() - 1;
        std::size_t slot = hash(p) & mask;
        for (;; slot = (slot + 1) & mask) {
            std::uint32_t existing = slots_[slot];
            if (existing == kEmpty) break;
            if (positions_[existing] == p) {
                index = existing;
                return true;
            }
        }
        if (!append(p, index)) return false;
        slots_[slot] = index;
        if (2 * positions_.size() > slots_.size()) grow();
        return true;
    }

private:
    static constexpr std::uint32_t kEmpty = 0xffffffffu;

    // Equal positions must hash alike: -0 == +0, so their bit patterns are unified first.
    static std::size_t hash(Vec3 p) {
        std::uint32_t bits[3];
        for (int axis = 0; axis < 3; ++axis) {
            bits[axis] = bitCast<std::uint32_t>(p[axis] == 0.0f ? 0.0f : p[axis]);
        }
        std::uint64_t h = bits[0] * 0x9e3779b97f4a7c15ull;
        h ^= (h >> 29) ^ (bits[1] * 0xbf58476d1ce4e5b9ull);
        h ^= (h >> 31) ^ (bits[2] * 0x94d049bb133111ebull);
        return static_cast<std::size_t>(h ^ (h >> 32));
    }

    bool append(Vec3 p, std::uint32_t& index) {
        if (positions_.size() >= kMaxMeshVertices) return false;
        index = static_cast<std::uint32_t>(positions_.size());
        positions_.push_back(p);
        return true;
    }

    void grow() {
        HugeVector<std::uint32_t> old(slots_.size() * 2, kEmpty);
        old.swap(slots_);
        std::size_t mask = slots_.size() - 1;
        for (std::uint32_t index : old) {
            if (index == kEmpty) continue;
            std::size_t slot = hash(positions_[index]) & mask;
            while (slots_[slot] != kEmpty) slot = (slot + 1) & mask;
            slots_[slot] = index;
        }
    }

    HugeVector<Vec3>& positions_;
    HugeVector<std::uint32_t> slots_;
};

// Keywords compare case-insensitively: some CAD exporters write "FACET NORMAL".
bool isKeyword(std::string_view token, std::string_view keyword) {
    if (token.size() != keyword.size()) return false;
    for (std::size_t i = 0; i < token.size(); ++i) {
        char c = token[i];
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
        if (c != keyword[i]) return false;
    }
    return true;
}

float loadFloatLittleEndian(const unsigned char* p) {
    std::uint32_t bits;
    std::memcpy(&bits, p, 4);
    if constexpr (std::endian::native == std::endian::big) bits = __builtin_bswap32(bits);
    return bitCast<float>(bits);
}

std::uint32_t loadUint32LittleEndian(const unsigned char* p) {
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
           std::uint32_t(p[3]) << 24;
}

TriangleMesh readBinaryStl(std::string_view bytes, const std::string& path) {
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    const std::uint32_t count = loadUint32LittleEndian(data + 80);
    const std::uint64_t needed = kBinaryHeaderBytes + std::uint64_t(count) * kBinaryFacetBytes;
    if (needed > bytes.size()) {
        throwAtByte(path, 80,
                    "binary STL declares " + std::to_string(count) + " triangles, which need " +
                        std::to_string(needed) + " bytes, but the file has " +
                        std::to_string(bytes.size()));
    }
    if (count > kMaxMeshTriangles) {
        throwAtByte(path, 80,
                    "binary STL declares " + std::to_string(count) + " triangles (the limit is " +
                        std::to_string(kMaxMeshTriangles) + ")");
    }
    // Bytes past the last facet are ignored, as other readers do: some writers pad the file.
    TriangleMesh mesh;
    mesh.triangles.reserve(count);
    mesh.triangles.resize(count);
    // A closed mesh has about half as many vertices as triangles, an open one some more along
    // its boundary: reserve so that the vector rarely has to grow.
    const std::size_t expectedVertices = std::size_t(count) / 2 + count / 8 + 16;
    mesh.positions.reserve(expectedVertices);
    VertexWelder welder(mesh.positions, expectedVertices);
    const unsigned char* facet = data + kBinaryHeaderBytes;
    for (std::uint32_t t = 0; t < count; ++t, facet += kBinaryFacetBytes) {
        for (int corner = 0; corner < 3; ++corner) {
            const unsigned char* v = facet + 12 + 12 * corner;
            Vec3 p{loadFloatLittleEndian(v), loadFloatLittleEndian(v + 4),
                   loadFloatLittleEndian(v + 8)};
            if (!welder.add(p, mesh.triangles[t][corner])) {
                throwAtByte(path, static_cast<std::size_t>(v - data),
                            "more than " + std::to_string(kMaxMeshVertices) + " vertices");
            }
        }
    }
    return mesh;
}

class AsciiStlParser {
public:
    AsciiStlParser(std::string_view text, const std::string& path)
        : text_(text), scanner_(text, '\0'), path_(path) {}

    TriangleMesh parse();

private:
    [[noreturn]] void fail(const std::string& message) const {
        throwAtLine(path_, scanner_.line(), message);
    }
    std::string_view next(const char* expected) {
        std::string_view token = scanner_.nextTokenOnAnyLine();
        if (token.empty()) fail(std::string("the file ends where '") + expected + "' was expected");
        return token;
    }
    void expect(const char* keyword) {
        std::string_view token = next(keyword);
        if (!isKeyword(token, keyword)) {
            fail(std::string("expected '") + keyword + "', found " + quoteToken(token));
        }
    }
    Vec3 readVector(const char* what) {
        Vec3 v;
        for (int axis = 0; axis < 3; ++axis) {
            std::string_view token = next("coordinate");
            if (!parseFloat(token, v[axis])) {
                fail(std::string("bad ") + what + " coordinate " + quoteToken(token));
            }
        }
        return v;
    }
    void readFacet(VertexWelder& welder);

    std::string_view text_;
    TextScanner scanner_;
    const std::string& path_;
    TriangleMesh mesh_;
};

void AsciiStlParser::readFacet(VertexWelder& welder) {
    expect("normal");
    readVector("normal");  // checked for syntax, then dropped: see the header
    expect("outer");
    expect("loop");
    Triangle triangle{};
    int corners = 0;
    for (;;) {
        std::string_view token = next("vertex");
        if (isKeyword(token, "endloop")) break;
        if (!isKeyword(token, "vertex"))
            fail("expected 'vertex' or 'endloop', found " + quoteToken(token));
        Vec3 p = readVector("vertex");
        if (corners == 3) fail("facet has more than 3 vertices (STL facets are triangles)");
        if (!welder.add(p, triangle[corners])) {
            fail("more than " + std::to_string(kMaxMeshVertices) + " vertices");
        }
        ++corners;
    }
    if (corners < 3) {
        fail("facet has " + detail::countOf(corners, "vertex", "vertices") + " (3 needed)");
    }
    expect("endfacet");
    if (mesh_.triangles.size() == kMaxMeshTriangles) {
        fail("more than " + std::to_string(kMaxMeshTriangles) + " triangles");
    }
    mesh_.triangles.push_back(triangle);
}

TriangleMesh AsciiStlParser::parse() {
    // A facet takes at least ~100 bytes of text; guess from that to allocate once or twice.
    std::size_t expectedTriangles = text_.size() / 200;
    mesh_.triangles.reserve(expectedTriangles);
    const std::size_t expectedVertices = expectedTriangles / 2 + expectedTriangles / 8 + 16;
    mesh_.positions.reserve(expectedVertices);
    VertexWelder welder(mesh_.positions, expectedVertices);

    expect("solid");
    scanner_.skipLine();  // the solid's name, which may contain anything
    bool inSolid = true;
    for (;;) {
        std::string_view token = scanner_.nextTokenOnAnyLine();
        if (token.empty()) break;  // a missing final endsolid is common and harmless
        if (inSolid && isKeyword(token, "facet")) {
            readFacet(welder);
        } else if (inSolid && isKeyword(token, "endsolid")) {
            scanner_.skipLine();
            inSolid = false;
        } else if (!inSolid && isKeyword(token, "solid")) {
            // Several solids in one file: they are read as one mesh.
            scanner_.skipLine();
            inSolid = true;
        } else {
            fail(std::string("expected ") + (inSolid ? "'facet' or 'endsolid'" : "'solid'") +
                 ", found " + quoteToken(token));
        }
    }
    return std::move(mesh_);
}

bool beginsWithSolid(std::string_view bytes) {
    std::size_t i = 0;
    while (i < bytes.size() &&
           (bytes[i] == ' ' || bytes[i] == '\t' || bytes[i] == '\r' || bytes[i] == '\n')) {
        ++i;
    }
    if (!isKeyword(bytes.substr(i, 5), "solid")) return false;
    if (i + 5 == bytes.size()) return true;
    char c = bytes[i + 5];
    return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

}  // namespace

TriangleMesh readStl(std::string_view bytes, const std::string& path) {
    bool solid = beginsWithSolid(withoutUtf8ByteOrderMark(bytes));
    bool exactSize = false;
    if (bytes.size() >= kBinaryHeaderBytes) {
        auto count =
            loadUint32LittleEndian(reinterpret_cast<const unsigned char*>(bytes.data()) + 80);
        exactSize = kBinaryHeaderBytes + std::uint64_t(count) * kBinaryFacetBytes == bytes.size();
    }
    // A binary STL's header is free-form: only a size that does not fit one makes it text.
    if (!exactSize && !solid) rejectUtf16(bytes, path);
    if (bytes.size() >= kBinaryHeaderBytes && (exactSize || !solid)) {
        return readBinaryStl(bytes, path);
    }
    if (!solid) {
        throwAtByte(path, 0,
                    "not an STL file: no 'solid' keyword, and " + std::to_string(bytes.size()) +
                        " bytes are too few for a binary STL (84 at least)");
    }
    return AsciiStlParser(bytes, path).parse();
}

}  // namespace shadelab
