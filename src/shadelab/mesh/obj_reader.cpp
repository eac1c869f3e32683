// OBJ parsing: a hand-written tokenizer over the whole file, one statement per line.
#include "shadelab/mesh/obj_reader.h"

#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "shadelab/core/error.h"
#include "shadelab/core/text_encoding.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/mesh/mtl_reader.h"
#include "shadelab/mesh/polygon_triangulation.h"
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

const char* describe(char kind) {
    return kind == 'v' ? "vertex" : (kind == 't' ? "texture coordinate" : "normal");
}

// A material library is a few lines per material; anything larger is not one.
constexpr std::uintmax_t kMaxMtlBytes = std::uintmax_t(16) << 20;

struct Counts {
    std::size_t positions = 0, normals = 0, faces = 0;
};

// The next '\n' at or after p, or end. Eight bytes at a time: lines are short, and a loop per
// byte was most of the time of the first pass below, while memchr costs a call per line.
const char* findNewline(const char* p, const char* end) {
    constexpr std::uint64_t kOnes = 0x0101010101010101ull;
    constexpr std::uint64_t kHighBits = 0x8080808080808080ull;
    while (end - p >= 8) {
        std::uint64_t word;
        std::memcpy(&word, p, sizeof word);
        std::uint64_t x = word ^ (kOnes * '\n');
        // A zero byte of x (a '\n' of word) sets its high bit here, and the lowest bit set
        // belongs to the first of them (higher ones may be false alarms: they are not used).
        std::uint64_t zeroBytes = (x - kOnes) & ~x & kHighBits;
        if constexpr (std::endian::native == std::endian::little) {
            if (zeroBytes != 0) return p + (std::countr_zero(zeroBytes) >> 3);
        } else {
            if (zeroBytes != 0) break;  // the byte loop finds it
        }
        p += 8;
    }
    while (p != end && *p != '\n') ++p;
    return p;
}

// A first pass so that the vectors are allocated once.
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
        p = findNewline(p, end);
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
    void readVertexColour();
    void readMtllib();
    void readUsemtl();
    void finishColours();
    void readFace();
    void addPolygon(const std::uint32_t* positions, const std::uint32_t* normals,
                    std::size_t cornerCount, bool faceHasNormals);
    bool tryFastVertex(const char* p);
    bool tryFastFace(const char* p);
    std::uint32_t resolve(std::int64_t index, std::size_t count, char kind);
    [[noreturn]] void failCorner(const char* start);

    std::string_view text_;
    TextScanner scanner_;
    const std::string& path_;
    TriangleMesh mesh_;
    std::size_t texCoordCount_ = 0;
    bool everyFaceHasNormals_ = true;
    // The corners of the face being read (a normal index is 0 where the corner has none).
    std::vector<std::uint32_t> polygonPositions_, polygonNormals_;
    std::vector<ForwardReference> forward_;
    PolygonFaceSplitter splitter_;
    // "v x y z r g b" colours by position index (white where a vertex has none), how many
    // vertices gave one, and the materials: from which triangle on each usemtl holds.
    std::vector<Vec3> vertexColours_;
    std::size_t colouredVertices_ = 0;
    struct MaterialRun {
        std::size_t firstTriangle;
        std::uint32_t material;
    };
    std::vector<MaterialRun> materialRuns_;
    std::vector<std::string> unknownMaterials_;
    int librariesRead_ = 0;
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

// After x y z: "r g b" (MeshLab's and most scanners' vertex colours, 0 to 1, clamped there), or
// the optional w; anything else numeric is ignored, but must be numbers, so that a garbled line
// is still reported.
void ObjParser::readVertexColour() {
    float extra[4];
    int count = 0;
    while (count < 4 && scanner_.nextFloat(extra[count])) ++count;
    if (count == 4) {
        readTrailingNumbers("vertex");
        return;
    }
    if (!scanner_.atLineEnd()) readTrailingNumbers("vertex");
    if (count != 3) return;
    const std::size_t index = mesh_.positions.size() - 1;
    if (vertexColours_.size() <= index) vertexColours_.resize(index + 1, Vec3{1, 1, 1});
    auto unit = [](float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; };  // NaN: 0
    vertexColours_[index] = {unit(extra[0]), unit(extra[1]), unit(extra[2])};
    ++colouredVertices_;
}

// "mtllib a.mtl [b.mtl ...]", relative to the OBJ's folder. A file that cannot be opened is a
// warning, not an error: the mesh is still drawn (with the object's material), as f3d, MeshLab
// and Blender draw it. So is a malformed library: the geometry is the OBJ's and is sound.
void ObjParser::readMtllib() {
    for (std::string_view name = scanner_.nextToken(); !name.empty(); name = scanner_.nextToken()) {
        const std::string file = mtlPathFor(path_, name);
        auto warn = [&](const std::string& what) {
            mesh_.warnings.push_back(path_ + ":" + std::to_string(scanner_.line()) + ": " + what +
                                     " " + file + " (drawn without its materials)");
        };
        // Only a regular file of a sane size: "mtllib /dev/zero" must not read forever.
        std::error_code ec;
        if (!std::filesystem::is_regular_file(file, ec)) {
            warn("cannot read material library");
            continue;
        }
        if (std::filesystem::file_size(file, ec) > kMaxMtlBytes) {
            warn("material library over " + std::to_string(kMaxMtlBytes >> 20) + " MB:");
            continue;
        }
        std::ifstream in(file, std::ios::binary);
        std::ostringstream text;
        if (in) text << in.rdbuf();
        if (!in) {
            warn("cannot read material library");
            continue;
        }
        try {
            for (MeshMaterial& m : readMtl(text.str(), file))
                mesh_.materials.push_back(std::move(m));
            ++librariesRead_;
        } catch (const Error& e) {
            mesh_.warnings.push_back(std::string(e.what()) + " (drawn without its materials)");
        }
    }
}

// "usemtl name": the triangles from here on take that material. A name no library read defines
// is a warning (once per name), and those triangles keep the object's material.
void ObjParser::readUsemtl() {
    std::string_view name = detail::materialName(scanner_);
    std::uint32_t id = TriangleMesh::kNoMaterial;
    for (std::size_t i = mesh_.materials.size(); i-- > 0;)
        if (mesh_.materials[i].name == name) {
            id = static_cast<std::uint32_t>(i);
            break;
        }
    // Without a library read there is nothing to look the name up in: a usemtl with no mtllib
    // (or a missing one, already reported) is not worth a line for every name.
    if (id == TriangleMesh::kNoMaterial && librariesRead_ > 0) {
        std::string missing(name);
        bool reported = false;
        for (const std::string& n : unknownMaterials_) reported = reported || n == missing;
        if (!reported) {
            unknownMaterials_.push_back(missing);
            mesh_.warnings.push_back(path_ + ":" + std::to_string(scanner_.line()) + ": usemtl " +
                                     quoteToken(name) + ": no material library defines it");
        }
    }
    materialRuns_.push_back({mesh_.triangles.size(), id});
}

// The materials per triangle and the colours per corner, once every face is read (so that
// whatever splits the faces into triangles, each triangle gets its face's material).
void ObjParser::finishColours() {
    bool anyMaterial = false;
    for (const MaterialRun& run : materialRuns_)
        anyMaterial = anyMaterial || run.material != TriangleMesh::kNoMaterial;
    if (anyMaterial) {
        mesh_.materialIds.assign(mesh_.triangles.size(), TriangleMesh::kNoMaterial);
        for (std::size_t r = 0; r < materialRuns_.size(); ++r) {
            std::size_t end = r + 1 < materialRuns_.size() ? materialRuns_[r + 1].firstTriangle
                                                           : mesh_.triangles.size();
            for (std::size_t t = materialRuns_[r].firstTriangle; t < end; ++t)
                mesh_.materialIds[t] = materialRuns_[r].material;
        }
    }
    if (colouredVertices_ == 0 || mesh_.triangles.empty()) return;
    if (colouredVertices_ != mesh_.positions.size()) {
        mesh_.warnings.push_back(path_ + ": " + std::to_string(colouredVertices_) + " of " +
                                 std::to_string(mesh_.positions.size()) +
                                 " vertices have a colour; the colours are ignored");
        return;
    }
    mesh_.colors.assign(vertexColours_.begin(), vertexColours_.end());
    mesh_.colorTriangles = mesh_.triangles;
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
    polygonPositions_.clear();
    polygonNormals_.clear();
    bool faceHasNormals = true;
    const char* const end = scanner_.end();
    // Corners are parsed in place: v, v/vt, v//vn or v/vt/vn, then a blank or the end of the
    // line.
    for (;;) {
        const char* start = scanner_.cursor();
        if (start == end || *start == '\n' || *start == '#') break;
        std::uint32_t normal = 0;
        bool hasNormal = false;
        std::int64_t index;
        const char* p = detail::scanInteger(start, end, index);
        if (p == nullptr) failCorner(start);
        std::uint32_t position = resolve(index, mesh_.positions.size(), 'v');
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
                normal = resolve(index, mesh_.normals.size(), 'n');
                hasNormal = true;
            }
        }
        if (p != end && !detail::isTokenDelimiter(*p)) failCorner(start);
        if (!hasNormal) faceHasNormals = false;
        polygonPositions_.push_back(position);
        polygonNormals_.push_back(normal);
        scanner_.advanceTo(p);
    }
    addPolygon(polygonPositions_.data(), polygonNormals_.data(), polygonPositions_.size(),
               faceHasNormals);
}

// Splits a face's corners (resolved, in file order) into triangles on the mesh, each corner's
// normal index going with it: a triangle here, a polygon by PolygonFaceSplitter.
void ObjParser::addPolygon(const std::uint32_t* positions, const std::uint32_t* normals,
                           std::size_t cornerCount, bool faceHasNormals) {
    if (cornerCount < 3) {
        fail("face has " +
             detail::countOf(static_cast<std::int64_t>(cornerCount), "vertex", "vertices") +
             " (at least 3 needed)");
    }
    std::size_t newTriangles = cornerCount - 2;
    if (newTriangles > kMaxMeshTriangles - mesh_.triangles.size()) {
        fail("more than " + std::to_string(kMaxMeshTriangles) + " triangles");
    }
    if (everyFaceHasNormals_ && !faceHasNormals) {
        // One face without normals: the file's normals cannot describe the whole mesh.
        everyFaceHasNormals_ = false;
        mesh_.normalTriangles = {};
    }
    if (cornerCount > 3) {
        splitter_.addFace(mesh_, positions, everyFaceHasNormals_ ? normals : nullptr, cornerCount);
        return;
    }
    // Element by element into the new triangle rather than push_back of a temporary: the
    // temporary's copy read back what had just been stored, a store-forwarding stall that was
    // half the time of a face.
    for (std::size_t k = 1; k + 1 < cornerCount; ++k) {
        Triangle& triangle = mesh_.triangles.emplace_back();
        triangle[0] = positions[0];
        triangle[1] = positions[k];
        triangle[2] = positions[k + 1];
        if (everyFaceHasNormals_) {
            Triangle& normalTriangle = mesh_.normalTriangles.emplace_back();
            normalTriangle[0] = normals[0];
            normalTriangle[1] = normals[k];
            normalTriangle[2] = normals[k + 1];
        }
    }
}

// The blanks of TextScanner inside a line, but for the ones (VT, FF) that no exporter writes:
// the fast paths below leave those, like everything else unusual, to the general path.
inline bool isFastBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

inline const char* skipFastBlanks(const char* p, const char* end) {
    while (p != end && isFastBlank(*p)) ++p;
    return p;
}

inline bool atStatementEnd(const char* p, const char* end) { return p == end || *p == '\n'; }

// The fast paths take the lines that make up nearly all of a large file ("v X Y Z", "f A B C",
// "f A/B/C ..." with nothing after them) and commit nothing until the whole line has parsed.
// On anything else (a comment, a continuation, a fourth coordinate, a syntax error) they return
// false having changed nothing, and the general path reads the line from its start, so that
// every message, limit and rule stays the general path's. The numbers are parsed by the same
// scanFloat and scanInteger as there, so the values are the same.
bool ObjParser::tryFastVertex(const char* p) {
    const char* const end = scanner_.end();
    if (mesh_.positions.size() == kMaxMeshVertices) return false;
    // Parsed straight into its place (see addPolygon on temporaries), and taken back if the
    // line is not one for this path.
    Vec3& v = mesh_.positions.emplace_back();
    for (int axis = 0; axis < 3; ++axis) {
        p = detail::scanFloat(skipFastBlanks(p, end), end, v[axis]);
        if (p == nullptr || (p != end && !detail::isTokenDelimiter(*p))) {
            mesh_.positions.pop_back();
            return false;
        }
    }
    p = skipFastBlanks(p, end);
    if (!atStatementEnd(p, end)) {
        mesh_.positions.pop_back();
        return false;
    }
    scanner_.advanceTo(p);
    return true;
}

bool ObjParser::tryFastFace(const char* p) {
    const char* const end = scanner_.end();
    // Indices as written, before resolving: resolving may record a forward reference, which
    // must happen only once the line is known to be taken here.
    struct RawCorner {
        std::int64_t position, texCoord, normal;
        bool hasTexCoord, hasNormal;
    };
    constexpr int kMaxFastCorners = 16;
    RawCorner raw[kMaxFastCorners];
    int cornerCount = 0;
    for (;;) {
        p = skipFastBlanks(p, end);
        if (atStatementEnd(p, end)) break;
        if (cornerCount == kMaxFastCorners) return false;
        RawCorner& corner = raw[cornerCount++];
        corner.hasTexCoord = corner.hasNormal = false;
        p = detail::scanInteger(p, end, corner.position);
        if (p == nullptr) return false;
        if (p != end && *p == '/') {
            ++p;
            if (p != end && *p != '/' && !detail::isTokenDelimiter(*p)) {
                p = detail::scanInteger(p, end, corner.texCoord);
                if (p == nullptr) return false;
                corner.hasTexCoord = true;
            }
            if (p != end && *p == '/') {
                p = detail::scanInteger(p + 1, end, corner.normal);
                if (p == nullptr) return false;
                corner.hasNormal = true;
            }
        }
        if (p != end && !detail::isTokenDelimiter(*p)) return false;
    }
    if (cornerCount < 3) return false;
    // Resolved in the general path's order (position, texture coordinate, normal, corner by
    // corner), so that the first bad index is the one reported.
    std::uint32_t positions[kMaxFastCorners], normals[kMaxFastCorners];
    bool faceHasNormals = true;
    for (int k = 0; k < cornerCount; ++k) {
        const RawCorner& r = raw[k];
        // Inline for the usual index, an earlier vertex counted from 1.
        const auto positionCount = static_cast<std::int64_t>(mesh_.positions.size());
        positions[k] = r.position > 0 && r.position <= positionCount
                           ? static_cast<std::uint32_t>(r.position - 1)
                           : resolve(r.position, mesh_.positions.size(), 'v');
        if (r.hasTexCoord) resolve(r.texCoord, texCoordCount_, 't');
        normals[k] = 0;
        if (r.hasNormal) {
            normals[k] = resolve(r.normal, mesh_.normals.size(), 'n');
        } else {
            faceHasNormals = false;
        }
    }
    addPolygon(positions, normals, static_cast<std::size_t>(cornerCount), faceHasNormals);
    scanner_.advanceTo(p);
    return true;
}

TriangleMesh ObjParser::parse() {
    Counts counts = countStatements(text_);
    // The counts come from the text itself, so they are bounded by its size.
    mesh_.positions.reserve(counts.positions);
    mesh_.normals.reserve(counts.normals);
    mesh_.triangles.reserve(counts.faces);
    if (counts.normals > 0) mesh_.normalTriangles.reserve(counts.faces);

    while (!scanner_.atEnd()) {
        const char* line = scanner_.cursor();
        if (scanner_.end() - line >= 2 && isFastBlank(line[1])) {
            if ((line[0] == 'v' && tryFastVertex(line + 2)) ||
                (line[0] == 'f' && tryFastFace(line + 2))) {
                scanner_.skipLine();
                continue;
            }
        }
        std::string_view keyword = scanner_.nextToken();
        if (keyword == "v") {
            if (mesh_.positions.size() == kMaxMeshVertices) {
                fail("more than " + std::to_string(kMaxMeshVertices) + " vertices");
            }
            mesh_.positions.push_back(readVector("vertex"));
            readVertexColour();
        } else if (keyword == "vn") {
            if (mesh_.normals.size() == kMaxMeshVertices) {
                fail("more than " + std::to_string(kMaxMeshVertices) + " normals");
            }
            mesh_.normals.push_back(readVector("normal"));
            readTrailingNumbers("normal");
        } else if (keyword == "vt") {
            ++texCoordCount_;
        } else if (keyword == "mtllib") {
            readMtllib();
        } else if (keyword == "usemtl") {
            readUsemtl();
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
    splitter_.finish(mesh_);
    if (!everyFaceHasNormals_ || mesh_.triangles.empty()) {
        mesh_.normals = {};
        mesh_.normalTriangles = {};
    }
    finishColours();
    return std::move(mesh_);
}

}  // namespace

TriangleMesh readObj(std::string_view text, const std::string& path) {
    rejectUtf16(text, path);
    return ObjParser(text, path).parse();
}

}  // namespace shadelab
