// OFF parsing, line by line: a vertex or face per line is what every OFF writer produces, and it
// lets the optional per-vertex and per-face extras be skipped without knowing their count.
#include "shadelab/mesh/off_reader.h"

#include <cstdint>
#include <vector>

#include "shadelab/core/text_encoding.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/mesh/polygon_triangulation.h"
#include "shadelab/mesh/reader_support.h"

namespace shadelab {

namespace {

using detail::parseFloat;
using detail::parseInteger;
using detail::quoteToken;
using detail::TextScanner;
using detail::throwAtLine;

// A vertex or face takes a line of at least one character: a declared count beyond what the file
// can hold is rejected before anything is allocated for it, and what is allocated stays within a
// small multiple of the file's size. (A tighter bound, such as 6 bytes for "0 0 0\n", would
// report a short vertex or face line as a wrong count instead of where it is.)
constexpr std::uint64_t kMinVertexBytes = 2;
constexpr std::uint64_t kMinFaceBytes = 2;

enum class Header { Plain, Unsupported, NotAHeader };

// [ST][C][N][4][n]OFF, the Geomview prefixes: texture coordinates, colour, normal (all extra
// values on the vertex line), 4D and n-dimensional vertices (which would change the count of
// coordinates, so they are not supported).
Header classifyHeader(std::string_view token) {
    if (token.size() < 3 || token.substr(token.size() - 3) != "OFF") return Header::NotAHeader;
    std::string_view prefix = token.substr(0, token.size() - 3);
    if (prefix.substr(0, 2) == "ST") prefix.remove_prefix(2);
    if (!prefix.empty() && prefix[0] == 'C') prefix.remove_prefix(1);
    if (!prefix.empty() && prefix[0] == 'N') prefix.remove_prefix(1);
    if (prefix.empty()) return Header::Plain;
    if (prefix == "4" || prefix == "n" || prefix == "4n") return Header::Unsupported;
    return Header::NotAHeader;
}

class OffParser {
public:
    OffParser(std::string_view text, const std::string& path)
        : text_(text), scanner_(text, '#'), path_(path) {}

    TriangleMesh parse();

private:
    [[noreturn]] void fail(const std::string& message) const {
        throwAtLine(path_, scanner_.line(), message);
    }
    std::uint64_t readCount(std::string_view token, const char* what) {
        std::int64_t value;
        if (!parseInteger(token, value) || value < 0) {
            fail(std::string("bad ") + what + " count " + quoteToken(token));
        }
        return static_cast<std::uint64_t>(value);
    }
    void readCounts(std::string_view first);
    void readVertex(std::uint64_t index);
    void readFace(std::uint64_t index);

    std::string_view text_;
    TextScanner scanner_;
    const std::string& path_;
    std::uint64_t vertexCount_ = 0, faceCount_ = 0;
    std::vector<std::uint32_t> polygon_;
    PolygonFaceSplitter splitter_;
    TriangleMesh mesh_;
};

void OffParser::readCounts(std::string_view first) {
    std::string_view faces = scanner_.nextToken();
    if (faces.empty()) fail("expected the counts 'vertices faces edges'");
    vertexCount_ = readCount(first, "vertex");
    faceCount_ = readCount(faces, "face");
    std::string_view edges = scanner_.nextToken();
    if (!edges.empty()) readCount(edges, "edge");  // unused, but must be a count
    if (!scanner_.atLineEnd())
        fail("unexpected " + quoteToken(scanner_.nextToken()) + " after the counts");

    if (vertexCount_ > kMaxMeshVertices) {
        fail(std::to_string(vertexCount_) + " vertices (the limit is " +
             std::to_string(kMaxMeshVertices) + ")");
    }
    if (faceCount_ > kMaxMeshTriangles) {
        fail(std::to_string(faceCount_) + " faces (the limit is " +
             std::to_string(kMaxMeshTriangles) + ")");
    }
    // Both counts are below 2^26 now, so the products cannot overflow. The last line may lack
    // its newline, hence the extra byte.
    std::uint64_t remaining = text_.size() - scanner_.offset() + 1;
    if (vertexCount_ * kMinVertexBytes + faceCount_ * kMinFaceBytes > remaining) {
        fail(detail::countOf(static_cast<std::int64_t>(vertexCount_), "vertex", "vertices") +
             " and " + detail::countOf(static_cast<std::int64_t>(faceCount_), "face", "faces") +
             " cannot fit in the " + std::to_string(remaining - 1) + " bytes left in the file");
    }
}

void OffParser::readVertex(std::uint64_t index) {
    if (!scanner_.skipEmptyLines()) {
        fail("the file ends after " + std::to_string(index) + " of " +
             std::to_string(vertexCount_) + " vertices");
    }
    Vec3 p;
    for (int axis = 0; axis < 3; ++axis) {
        std::string_view token = scanner_.nextToken();
        if (token.empty()) {
            fail("vertex has " + detail::countOf(axis, "coordinate", "coordinates") +
                 " (3 needed)");
        }
        if (!parseFloat(token, p[axis])) fail("bad vertex coordinate " + quoteToken(token));
    }
    mesh_.positions[index] = p;
    scanner_.skipLine();  // colour, normal or texture coordinates of the variants
}

void OffParser::readFace(std::uint64_t index) {
    if (!scanner_.skipEmptyLines()) {
        fail("the file ends after " + std::to_string(index) + " of " + std::to_string(faceCount_) +
             " faces");
    }
    std::string_view countToken = scanner_.nextToken();
    std::int64_t count;
    if (!parseInteger(countToken, count)) fail("bad face vertex count " + quoteToken(countToken));
    if (count < 3) {
        fail("face has " + detail::countOf(count, "vertex", "vertices") + " (at least 3 needed)");
    }
    // The corners are read from this line only, so a huge count cannot allocate beyond the
    // line's length before it is found to be short.
    polygon_.clear();
    for (std::int64_t k = 0; k < count; ++k) {
        std::string_view token = scanner_.nextToken();
        if (token.empty()) {
            fail("face lists " + std::to_string(k) + " of its " + std::to_string(count) +
                 " vertex indices");
        }
        std::int64_t vertex;
        if (!parseInteger(token, vertex)) fail("bad vertex index " + quoteToken(token));
        if (vertex < 0 || static_cast<std::uint64_t>(vertex) >= vertexCount_) {
            fail("vertex index " + std::to_string(vertex) + " is out of range (" +
                 std::to_string(vertexCount_) + " vertices)");
        }
        polygon_.push_back(static_cast<std::uint32_t>(vertex));
    }
    if (polygon_.size() - 2 > kMaxMeshTriangles - mesh_.triangles.size()) {
        fail("more than " + std::to_string(kMaxMeshTriangles) + " triangles");
    }
    if (polygon_.size() > 3) {
        splitter_.addFace(mesh_, polygon_.data(), nullptr, polygon_.size());
    } else {
        mesh_.triangles.push_back({polygon_[0], polygon_[1], polygon_[2]});
    }
    scanner_.skipLine();  // an optional colour
}

TriangleMesh OffParser::parse() {
    if (!scanner_.skipEmptyLines()) fail("empty OFF file");
    std::string_view first = scanner_.nextToken();
    switch (classifyHeader(first)) {
        case Header::Plain: {
            std::string_view next = scanner_.nextToken();
            if (next == "BINARY") fail("binary OFF is not supported");
            if (next.empty()) {
                scanner_.skipLine();
                if (!scanner_.skipEmptyLines()) fail("the file ends before the counts");
                next = scanner_.nextToken();
            }
            readCounts(next);
            break;
        }
        case Header::Unsupported:
            fail(quoteToken(first) + " (4D or n-dimensional OFF) is not supported");
        case Header::NotAHeader: {
            // The keyword is optional; without it the file starts with the counts.
            std::int64_t ignored;
            if (!parseInteger(first, ignored)) {
                fail("not an OFF file: expected 'OFF' or the counts, found " + quoteToken(first));
            }
            readCounts(first);
            break;
        }
    }
    scanner_.skipLine();

    mesh_.positions.reserve(vertexCount_);
    mesh_.positions.resize(vertexCount_);
    mesh_.triangles.reserve(faceCount_);
    for (std::uint64_t v = 0; v < vertexCount_; ++v) readVertex(v);
    for (std::uint64_t f = 0; f < faceCount_; ++f) readFace(f);
    // Anything after the faces (edges, some writers' trailers) is not needed.
    splitter_.finish(mesh_);
    return std::move(mesh_);
}

}  // namespace

TriangleMesh readOff(std::string_view text, const std::string& path) {
    rejectUtf16(text, path);
    return OffParser(text, path).parse();
}

}  // namespace shadelab
