// OBJ parsing: a hand-written tokenizer over the whole file, one statement per line.
#include "shadelab/mesh/obj_reader.h"

#include <cstdint>
#include <vector>

#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/mesh/reader_support.h"

namespace shadelab {

namespace {

using detail::parseFloat;
using detail::quoteToken;
using detail::TextScanner;
using detail::throwAtLine;

// An index that points past the elements read so far. The OBJ specification only allows
// references backwards, but some writers emit faces first, so the check waits for the end.
struct ForwardReference {
    long line;
    std::int64_t index;  // 1-based, as written
    char kind;           // 'v', 't' or 'n'
};

struct Corner {
    std::uint32_t position;
    std::uint32_t normal;
    bool hasNormal;
};

const char* describe(char kind) {
    return kind == 'v' ? "vertex" : (kind == 't' ? "texture coordinate" : "normal");
}

struct Counts {
    std::size_t positions = 0, normals = 0, faces = 0;
};

// A first pass so that the vectors are allocated once. A plain loop over the bytes: calling
// memchr once per (short) line costs more than it saves.
Counts countStatements(std::string_view text) {
    Counts counts;
    const char* p = text.data();
    const char* const end = p + text.size();
    while (p != end) {
        while (p != end && (*p == ' ' || *p == '\t')) ++p;
        if (end - p >= 2) {
            if (p[0] == 'v' && (p[1] == ' ' || p[1] == '\t')) ++counts.positions;
            if (p[0] == 'v' && p[1] == 'n') ++counts.normals;
            if (p[0] == 'f' && (p[1] == ' ' || p[1] == '\t')) ++counts.faces;
        }
        while (p != end && *p != '\n') ++p;
        if (p != end) ++p;
    }
    return counts;
}

class ObjParser {
public:
    ObjParser(std::string_view text, const std::string& path)
        : text_(text), scanner_(text, '#', true), path_(path) {}

    TriangleMesh parse();

private:
    [[noreturn]] void fail(const std::string& message) const {
        throwAtLine(path_, scanner_.line(), message);
    }
    Vec3 readVector(const char* what);
    void readTrailingNumbers(const char* what);
    void readFace();
    std::uint32_t resolve(std::int64_t index, std::size_t count, char kind);
    [[noreturn]] void failCorner(const char* start);

    std::string_view text_;
    TextScanner scanner_;
    const std::string& path_;
    TriangleMesh mesh_;
    std::size_t texCoordCount_ = 0;
    bool everyFaceHasNormals_ = true;
    std::vector<Corner> polygon_;
    std::vector<ForwardReference> forward_;
};

Vec3 ObjParser::readVector(const char* what) {
    Vec3 v;
    for (int axis = 0; axis < 3; ++axis) {
        if (scanner_.nextFloat(v[axis])) continue;
        std::string_view token = scanner_.nextToken();
        if (token.empty()) {
            fail(std::string(what) + " has " + detail::countOf(axis, "coordinate", "coordinates") +
                 " (3 needed)");
        }
        fail(std::string("bad ") + what + " coordinate " + quoteToken(token));
    }
    return v;
}

// After x y z: the optional w, or the r g b of writers that append vertex colours. They are
// ignored but must be numbers, so that a garbled line is still reported.
void ObjParser::readTrailingNumbers(const char* what) {
    float ignored;
    while (scanner_.nextFloat(ignored)) {
    }
    if (!scanner_.atLineEnd()) {
        fail(std::string("unexpected ") + quoteToken(scanner_.nextToken()) + " after the " + what +
             " coordinates");
    }
}

// Turns a 1-based or negative OBJ index into a 0-based one against the count read so far.
std::uint32_t ObjParser::resolve(std::int64_t index, std::size_t count, char kind) {
    auto signedCount = static_cast<std::int64_t>(count);
    if (index > 0) {
        if (index <= signedCount) return static_cast<std::uint32_t>(index - 1);
        if (index > static_cast<std::int64_t>(kMaxMeshVertices)) {
            fail(std::string(describe(kind)) + " index " + std::to_string(index) +
                 " is beyond the limit of " + std::to_string(kMaxMeshVertices));
        }
        forward_.push_back({scanner_.line(), index, kind});
        return static_cast<std::uint32_t>(index - 1);
    }
    if (index == 0) fail(std::string(describe(kind)) + " index 0 (OBJ indices start at 1)");
    if (index < -signedCount) {  // not -index > count: -INT64_MIN overflows
        fail(std::string(describe(kind)) + " index " + std::to_string(index) +
             " reaches before the first " + describe(kind) + " (" + std::to_string(count) +
             " so far)");
    }
    return static_cast<std::uint32_t>(signedCount + index);
}

void ObjParser::failCorner(const char* start) {
    const char* stop = start;
    while (stop != scanner_.end() && !detail::isTokenDelimiter(*stop)) ++stop;
    fail("bad face corner " + quoteToken({start, static_cast<std::size_t>(stop - start)}) +
         " (expected v, v/vt, v//vn or v/vt/vn)");
}

void ObjParser::readFace() {
    polygon_.clear();
    bool faceHasNormals = true;
    const char* const end = scanner_.end();
    // Corners are parsed in place (this loop is most of the time spent on a large file):
    // v, v/vt, v//vn or v/vt/vn, then a blank or the end of the line.
    for (;;) {
        const char* start = scanner_.cursor();
        if (start == end || *start == '\n' || *start == '#') break;
        Corner corner{};
        std::int64_t index;
        const char* p = detail::scanInteger(start, end, index);
        if (p == nullptr) failCorner(start);
        corner.position = resolve(index, mesh_.positions.size(), 'v');
        if (p != end && *p == '/') {
            ++p;
            if (p != end && *p != '/' && !detail::isTokenDelimiter(*p)) {
                p = detail::scanInteger(p, end, index);
                if (p == nullptr) failCorner(start);
                resolve(index, texCoordCount_, 't');
            }
            if (p != end && *p == '/') {
                p = detail::scanInteger(p + 1, end, index);
                if (p == nullptr) failCorner(start);
                corner.normal = resolve(index, mesh_.normals.size(), 'n');
                corner.hasNormal = true;
            }
        }
        if (p != end && !detail::isTokenDelimiter(*p)) failCorner(start);
        if (!corner.hasNormal) faceHasNormals = false;
        polygon_.push_back(corner);
        scanner_.advanceTo(p);
    }
    if (polygon_.size() < 3) {
        fail("face has " +
             detail::countOf(static_cast<std::int64_t>(polygon_.size()), "vertex", "vertices") +
             " (at least 3 needed)");
    }
    std::size_t newTriangles = polygon_.size() - 2;
    if (newTriangles > kMaxMeshTriangles - mesh_.triangles.size()) {
        fail("more than " + std::to_string(kMaxMeshTriangles) + " triangles");
    }
    if (everyFaceHasNormals_ && !faceHasNormals) {
        // One face without normals: the file's normals cannot describe the whole mesh.
        everyFaceHasNormals_ = false;
        mesh_.normalTriangles = {};
    }
    const Corner& first = polygon_[0];
    for (std::size_t k = 1; k + 1 < polygon_.size(); ++k) {
        const Corner& b = polygon_[k];
        const Corner& c = polygon_[k + 1];
        mesh_.triangles.push_back({first.position, b.position, c.position});
        if (everyFaceHasNormals_) {
            mesh_.normalTriangles.push_back({first.normal, b.normal, c.normal});
        }
    }
}

TriangleMesh ObjParser::parse() {
    Counts counts = countStatements(text_);
    // The counts come from the text itself, so they are bounded by its size.
    detail::reserveLarge(mesh_.positions, counts.positions);
    detail::reserveLarge(mesh_.normals, counts.normals);
    detail::reserveLarge(mesh_.triangles, counts.faces);
    if (counts.normals > 0) detail::reserveLarge(mesh_.normalTriangles, counts.faces);

    while (!scanner_.atEnd()) {
        std::string_view keyword = scanner_.nextToken();
        if (keyword == "v") {
            if (mesh_.positions.size() == kMaxMeshVertices) {
                fail("more than " + std::to_string(kMaxMeshVertices) + " vertices");
            }
            mesh_.positions.push_back(readVector("vertex"));
            readTrailingNumbers("vertex");
        } else if (keyword == "vn") {
            if (mesh_.normals.size() == kMaxMeshVertices) {
                fail("more than " + std::to_string(kMaxMeshVertices) + " normals");
            }
            mesh_.normals.push_back(readVector("normal"));
            readTrailingNumbers("normal");
        } else if (keyword == "vt") {
            ++texCoordCount_;
        } else if (keyword == "f") {
            readFace();
        }
        // Any other statement (or a blank or comment line) is not geometry we draw.
        scanner_.skipLine();
    }

    for (const ForwardReference& ref : forward_) {
        std::size_t count = ref.kind == 'v'   ? mesh_.positions.size()
                            : ref.kind == 't' ? texCoordCount_
                                              : mesh_.normals.size();
        if (static_cast<std::uint64_t>(ref.index) > count) {
            throwAtLine(path_, ref.line,
                        std::string(describe(ref.kind)) + " index " + std::to_string(ref.index) +
                            " is out of range (the file has " + std::to_string(count) + ")");
        }
    }
    if (!everyFaceHasNormals_ || mesh_.triangles.empty()) {
        mesh_.normals = {};
        mesh_.normalTriangles = {};
    }
    return std::move(mesh_);
}

}  // namespace

TriangleMesh readObj(std::string_view text, const std::string& path) {
    return ObjParser(text, path).parse();
}

}  // namespace shadelab
