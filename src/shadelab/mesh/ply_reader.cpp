// PLY parsing: the text header becomes a list of element layouts, then one pass over the data
// decodes the properties we use and skips the rest.
#include "shadelab/mesh/ply_reader.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <vector>

#include "shadelab/core/bit_cast.h"
#include "shadelab/core/text_encoding.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/mesh/ply_format.h"
#include "shadelab/mesh/polygon_triangulation.h"
#include "shadelab/mesh/reader_support.h"

namespace shadelab {

namespace {

using detail::parseFloat;
using detail::parseInteger;
using detail::quoteToken;
using detail::TextScanner;
using detail::throwAtByte;
using detail::throwAtLine;

using detail::ply::assignColourRoles;
using detail::ply::decodeFloat;
using detail::ply::decodeInteger;
using detail::ply::Element;
using detail::ply::finishColours;
using detail::ply::Format;
using detail::ply::isIntegerType;
using detail::ply::kRoleSlots;
using detail::ply::loadBits;
using detail::ply::parseType;
using detail::ply::PlyType;
using detail::ply::Property;
using detail::ply::Role;
using detail::ply::typeSize;

class PlyParser {
public:
    PlyParser(std::string_view bytes, const std::string& path)
        : bytes_(bytes), scanner_(bytes, '\0'), path_(path) {}

    TriangleMesh parse();

private:
    [[noreturn]] void failAtLine(const std::string& message) const {
        throwAtLine(path_, scanner_.line(), message);
    }
    void readHeader();
    void readHeaderElement();
    void readHeaderProperty();
    void assignRoles();
    void checkCounts() const;
    void addTriangles(std::size_t cornerCount);

    void readBinaryElement(const Element& element);
    std::uint64_t readFixedVertexRecords(const Element& element, const unsigned char*& p,
                                         const unsigned char* end, bool swap);
    std::uint64_t readTriangleRecords(const Element& element, const unsigned char*& p,
                                      const unsigned char* end, bool swap);
    void readAsciiElement(const Element& element);
    std::string_view nextAsciiToken(const Element& element, std::uint64_t record);

    std::string_view bytes_;
    TextScanner scanner_;
    const std::string& path_;
    Format format_ = Format::Ascii;
    bool haveFormat_ = false;
    std::vector<Element> elements_;
    std::size_t dataOffset_ = 0;
    const Element* vertexElement_ = nullptr;
    const Element* faceElement_ = nullptr;
    bool hasNormals_ = false;
    // Colours: of the vertices (red, green and blue all present) or else of the faces, each
    // channel's factor to 0..1, and the colour of each triangle's face (face colours).
    bool hasVertexColours_ = false, hasFaceColours_ = false;
    float colourScale_[3] = {1, 1, 1};
    std::vector<std::uint32_t> polygon_;  // the corners of the face being read
    PolygonFaceSplitter splitter_;
    bool verticesRead_ = false;  // a face element may come before the vertex element
    TriangleMesh mesh_;
};

void PlyParser::readHeaderElement() {
    std::string_view name = scanner_.nextToken();
    std::string_view countToken = scanner_.nextToken();
    std::int64_t count;
    if (name.empty() || countToken.empty()) failAtLine("expected 'element NAME COUNT'");
    if (!parseInteger(countToken, count) || count < 0) {
        failAtLine("bad element count " + quoteToken(countToken));
    }
    elements_.push_back(
        {std::string(name), static_cast<std::uint64_t>(count), scanner_.line(), {}});
}

void PlyParser::readHeaderProperty() {
    if (elements_.empty()) failAtLine("property before any element");
    Property property;
    std::string_view typeName = scanner_.nextToken();
    if (typeName == "list") {
        property.isList = true;
        std::string_view countName = scanner_.nextToken();
        if (!parseType(countName, property.countType)) {
            failAtLine("unknown list count type " + quoteToken(countName));
        }
        if (!isIntegerType(property.countType)) {
            failAtLine("list count type " + quoteToken(countName) + " is not an integer type");
        }
        typeName = scanner_.nextToken();
    }
    if (!parseType(typeName, property.type)) {
        failAtLine("unknown property type " + quoteToken(typeName));
    }
    std::string_view name = scanner_.nextToken();
    if (name.empty()) failAtLine("property has no name");
    property.name = name;
    elements_.back().properties.push_back(std::move(property));
}

void PlyParser::readHeader() {
    std::string_view magic = scanner_.nextToken();
    if (magic != "ply" || !scanner_.atLineEnd()) {
        throwAtLine(path_, 1, "not a PLY file (the first line must be 'ply')");
    }
    scanner_.skipLine();
    for (;;) {
        if (scanner_.atEnd()) failAtLine("the header has no end_header line");
        std::string_view keyword = scanner_.nextToken();
        if (keyword == "end_header") {
            if (!haveFormat_) failAtLine("the header has no format line");
            scanner_.skipLine();
            dataOffset_ = scanner_.offset();
            return;
        }
        bool structural = true;
        if (keyword == "format") {
            std::string_view name = scanner_.nextToken();
            if (name == "ascii") {
                format_ = Format::Ascii;
            } else if (name == "binary_little_endian") {
                format_ = Format::BinaryLittleEndian;
            } else if (name == "binary_big_endian") {
                format_ = Format::BinaryBigEndian;
            } else {
                failAtLine("unknown format " + quoteToken(name) +
                           " (expected ascii, binary_little_endian or binary_big_endian)");
            }
            scanner_.nextToken();  // the version, "1.0": there has never been another
            haveFormat_ = true;
        } else if (keyword == "element") {
            readHeaderElement();
        } else if (keyword == "property") {
            readHeaderProperty();
        } else {
            // comment, obj_info, and the free text some old exporters (Blender 2.4x) put in
            // the header: none of it describes the data layout.
            structural = false;
        }
        if (structural && !scanner_.atLineEnd()) {
            failAtLine("unexpected " + quoteToken(scanner_.nextToken()) + " after " +
                       std::string(keyword));
        }
        scanner_.skipLine();
    }
}

void PlyParser::assignRoles() {
    for (Element& element : elements_) {
        if (element.name == "vertex") {
            if (vertexElement_ != nullptr)
                throwAtLine(path_, element.line, "a second vertex element");
            vertexElement_ = &element;
            static constexpr std::string_view kNames[] = {"x", "y", "z", "nx", "ny", "nz"};
            bool found[6] = {};
            for (Property& property : element.properties) {
                for (int k = 0; k < 6; ++k) {
                    if (property.name != kNames[k] || found[k]) continue;
                    if (property.isList) {
                        throwAtLine(path_, element.line,
                                    "vertex property " + property.name + " is a list");
                    }
                    property.role = static_cast<Role>(k);
                    found[k] = true;
                }
            }
            for (int k = 0; k < 3; ++k) {
                if (!found[k]) {
                    throwAtLine(
                        path_, element.line,
                        "the vertex element has no " + std::string(kNames[k]) + " property");
                }
            }
            hasNormals_ = found[3] && found[4] && found[5];
            if (!hasNormals_) {
                for (Property& property : element.properties) {
                    if (property.role >= Role::NormalX && property.role <= Role::NormalZ)
                        property.role = Role::None;
                }
            }
            hasVertexColours_ = assignColourRoles(element, colourScale_);
        } else if (element.name == "face") {
            if (faceElement_ != nullptr) throwAtLine(path_, element.line, "a second face element");
            faceElement_ = &element;
            Property* indices = nullptr;
            for (Property& property : element.properties) {
                if (property.name == "vertex_indices" || property.name == "vertex_index") {
                    indices = &property;
                    break;
                }
            }
            if (indices == nullptr) {
                throwAtLine(path_, element.line,
                            "the face element has no vertex_indices list property");
            }
            if (!indices->isList) {
                throwAtLine(path_, element.line, indices->name + " is not a list property");
            }
            if (!isIntegerType(indices->type)) {
                throwAtLine(path_, element.line, indices->name + " has a non-integer item type");
            }
            indices->role = Role::Indices;
            if (!hasVertexColours_) hasFaceColours_ = assignColourRoles(element, colourScale_);
        }
    }
    if (vertexElement_ == nullptr) {
        throwAtLine(path_, scanner_.line() - 1, "the header has no vertex element");
    }
    if (hasVertexColours_ && hasFaceColours_) {  // a face element before the vertex one
        for (Property& property : elements_[faceElement_ - elements_.data()].properties)
            if (property.role >= Role::Red && property.role <= Role::Blue)
                property.role = Role::None;
        hasFaceColours_ = false;
    }
}

// Counts come from the header and may be anything; reject those the data cannot hold before
// any allocation depends on them. Every record needs at least a minimum number of bytes: the
// size of its scalars and list counts (binary), or two characters per value (ascii). So every
// allocation the counts lead to is within a small multiple of the file's size.
void PlyParser::checkCounts() const {
    if (vertexElement_->count > kMaxMeshVertices) {
        throwAtLine(path_, vertexElement_->line,
                    "element vertex has " + std::to_string(vertexElement_->count) +
                        " vertices (the limit is " + std::to_string(kMaxMeshVertices) + ")");
    }
    if (faceElement_ != nullptr && faceElement_->count > kMaxMeshTriangles) {
        throwAtLine(path_, faceElement_->line,
                    "element face has " + std::to_string(faceElement_->count) +
                        " faces (the limit is " + std::to_string(kMaxMeshTriangles) + ")");
    }
    bool ascii = format_ == Format::Ascii;
    // The last ascii value may lack a separator, hence the extra byte.
    std::uint64_t available = bytes_.size() - dataOffset_ + (ascii ? 1 : 0);
    std::uint64_t needed = 0;
    for (const Element& element : elements_) {
        std::uint64_t recordBytes = 0;
        for (const Property& property : element.properties) {
            // A list may be empty, as far as this bound goes: a face with too few vertices is
            // better reported as such, where it is.
            if (ascii) {
                recordBytes += 2;
            } else {
                recordBytes += typeSize(property.isList ? property.countType : property.type);
            }
        }
        if (recordBytes == 0) continue;
        if (element.count > (available - needed) / recordBytes) {
            throwAtLine(path_, element.line,
                        "element " + element.name + " declares " + std::to_string(element.count) +
                            " records, more than the " +
                            std::to_string(bytes_.size() - dataOffset_) +
                            " bytes of data can hold");
        }
        needed += element.count * recordBytes;
    }
}

// Splits polygon_ (already validated) into triangles on the mesh: a polygon by
// PolygonFaceSplitter.
void PlyParser::addTriangles(std::size_t cornerCount) {
    if (cornerCount > 3) {
        splitter_.addFace(mesh_, polygon_.data(), nullptr, cornerCount, verticesRead_);
        return;
    }
    // Element by element: push_back of a temporary stalled on reading back what had just been
    // stored (store forwarding).
    for (std::size_t k = 1; k + 1 < cornerCount; ++k) {
        Triangle& triangle = mesh_.triangles.emplace_back();
        triangle[0] = polygon_[0];
        triangle[1] = polygon_[k];
        triangle[2] = polygon_[k + 1];
    }
}

// The vertex records when every property is a scalar: each used property is decoded at its
// offset in the record, the checks on the remaining bytes being made once for all the whole
// records. The values are converted as in the general loop (decodeFloat).
std::uint64_t PlyParser::readFixedVertexRecords(const Element& element, const unsigned char*& p,
                                                const unsigned char* end, bool swap) {
    struct Field {
        std::size_t offset;
        PlyType type;
        int slot;
    };
    Field fields[kRoleSlots];
    int fieldCount = 0;
    bool allFloat = true;
    std::size_t recordBytes = 0;
    for (const Property& property : element.properties) {
        if (property.role != Role::None) {
            fields[fieldCount++] = {recordBytes, property.type, static_cast<int>(property.role)};
            allFloat = allFloat && property.type == PlyType::Float32;
        }
        recordBytes += typeSize(property.type);
    }
    const std::uint64_t records =
        std::min<std::uint64_t>(element.count, static_cast<std::size_t>(end - p) / recordBytes);
    // Stored straight into the arrays (zeroed by resize, like the unused slots of the general
    // loop's record): going through a record on the stack stalled on every load of it.
    Vec3* positions = mesh_.positions.data();
    Vec3* normals = hasNormals_ ? mesh_.normals.data() : nullptr;
    Vec3* colours = hasVertexColours_ ? mesh_.colors.data() : nullptr;
    for (std::uint64_t record = 0; record < records; ++record, p += recordBytes) {
        for (int f = 0; f < fieldCount; ++f) {
            const Field& field = fields[f];
            float& slot = field.slot < 3   ? positions[record][field.slot]
                          : field.slot < 6 ? normals[record][field.slot - 3]
                                           : colours[record][field.slot - 6];
            slot = allFloat ? bitCast<float>(loadBits<std::uint32_t>(p + field.offset, swap))
                            : decodeFloat(field.type, p + field.offset, swap);
        }
    }
    return records;
}

// The face records of the usual layout, the index list alone with a one-byte count and 32-bit
// indices: the triangles, up to the first record that is not one (another corner count, an
// index out of range, the end of the data), which is left to the general loop.
std::uint64_t PlyParser::readTriangleRecords(const Element& element, const unsigned char*& p,
                                             const unsigned char* end, bool swap) {
    if (element.properties.size() != 1) return 0;
    const Property& indices = element.properties[0];
    if (indices.role != Role::Indices || typeSize(indices.countType) != 1 ||
        typeSize(indices.type) != 4) {
        return 0;
    }
    const std::uint64_t vertexCount = vertexElement_->count;
    constexpr std::size_t kRecordBytes = 1 + 3 * 4;
    std::uint64_t record = 0;
    for (; record < element.count; ++record, p += kRecordBytes) {
        if (static_cast<std::size_t>(end - p) < kRecordBytes || p[0] != 3 ||
            mesh_.triangles.size() == kMaxMeshTriangles) {
            break;
        }
        std::uint32_t corner[3];
        bool inRange = true;
        for (int k = 0; k < 3; ++k) {
            std::uint32_t bits = loadBits<std::uint32_t>(p + 1 + 4 * k, swap);
            // Int32 or UInt32 alike: a negative Int32 reads as 2^31 or more, beyond any vertex
            // count within the limits, and goes to the general loop to be reported.
            inRange = inRange && bits < vertexCount;
            corner[k] = bits;
        }
        if (!inRange) break;
        Triangle& triangle = mesh_.triangles.emplace_back();
        triangle[0] = corner[0];
        triangle[1] = corner[1];
        triangle[2] = corner[2];
    }
    return record;
}

void PlyParser::readBinaryElement(const Element& element) {
    if (element.properties.empty()) return;  // any count of empty records takes no bytes
    const auto* begin = reinterpret_cast<const unsigned char*>(bytes_.data());
    const unsigned char* end = begin + bytes_.size();
    const unsigned char* p = begin + dataOffset_;
    const bool swap =
        (format_ == Format::BinaryBigEndian) != (std::endian::native == std::endian::big);
    const bool isVertex = &element == vertexElement_;
    const std::uint64_t vertexCount = vertexElement_->count;

    auto truncated = [&](std::uint64_t record) {
        throwAtByte(path_, static_cast<std::size_t>(p - begin),
                    "the file ends inside element " + element.name + " (record " +
                        std::to_string(record + 1) + " of " + std::to_string(element.count) + ")");
    };

    bool fixedSize = true;
    std::size_t recordBytes = 0;
    for (const Property& property : element.properties) {
        if (property.isList) fixedSize = false;
        recordBytes += typeSize(property.type);
    }
    if (!isVertex && fixedSize && &element != faceElement_ && recordBytes > 0) {
        // Nothing to decode: checkCounts bounded count * recordBytes by the file size.
        const auto wholeRecords = static_cast<std::uint64_t>(end - p) / recordBytes;
        if (element.count > wholeRecords) {
            p += wholeRecords * recordBytes;
            truncated(wholeRecords);
        }
        dataOffset_ += element.count * recordBytes;
        return;
    }

    // The fast paths take the records they can and leave p at the first one they do not; the
    // loop below reads the rest, with every check and message.
    std::uint64_t record = 0;
    if (isVertex && fixedSize) {
        record = readFixedVertexRecords(element, p, end, swap);
    } else if (&element == faceElement_) {
        record = readTriangleRecords(element, p, end, swap);
    }
    for (; record < element.count; ++record) {
        float values[kRoleSlots] = {};
        const std::size_t firstTriangle = mesh_.triangles.size();
        for (const Property& property : element.properties) {
            const std::size_t itemSize = typeSize(property.type);
            if (!property.isList) {
                if (static_cast<std::size_t>(end - p) < itemSize) truncated(record);
                if (property.role != Role::None) {
                    values[static_cast<int>(property.role)] = decodeFloat(property.type, p, swap);
                }
                p += itemSize;
                continue;
            }
            const std::size_t countSize = typeSize(property.countType);
            if (static_cast<std::size_t>(end - p) < countSize) truncated(record);
            const std::size_t countOffset = static_cast<std::size_t>(p - begin);
            const std::int64_t count = decodeInteger(property.countType, p, swap);
            p += countSize;
            if (count < 0) throwAtByte(path_, countOffset, "negative list length");
            if (static_cast<std::uint64_t>(count) > static_cast<std::size_t>(end - p) / itemSize) {
                throwAtByte(
                    path_, countOffset,
                    "a list of " + std::to_string(count) + " items runs past the end of the file");
            }
            if (property.role == Role::Indices) {
                if (count < 3) {
                    throwAtByte(path_, countOffset,
                                "face has " + detail::countOf(count, "vertex", "vertices") +
                                    " (at least 3 needed)");
                }
                auto corners = static_cast<std::size_t>(count);
                if (corners - 2 > kMaxMeshTriangles - mesh_.triangles.size()) {
                    throwAtByte(path_, countOffset,
                                "more than " + std::to_string(kMaxMeshTriangles) + " triangles");
                }
                polygon_.resize(corners);
                for (std::size_t k = 0; k < corners; ++k) {
                    std::int64_t index = decodeInteger(property.type, p + k * itemSize, swap);
                    if (index < 0 || static_cast<std::uint64_t>(index) >= vertexCount) {
                        throwAtByte(path_, static_cast<std::size_t>(p - begin) + k * itemSize,
                                    "vertex index " + std::to_string(index) + " is out of range (" +
                                        std::to_string(vertexCount) + " vertices)");
                    }
                    polygon_[k] = static_cast<std::uint32_t>(index);
                }
                addTriangles(corners);
            }
            p += static_cast<std::size_t>(count) * itemSize;
        }
        if (isVertex) {
            mesh_.positions[record] = {values[0], values[1], values[2]};
            if (hasNormals_) mesh_.normals[record] = {values[3], values[4], values[5]};
            if (hasVertexColours_) mesh_.colors[record] = {values[6], values[7], values[8]};
        } else if (hasFaceColours_ && &element == faceElement_) {
            const auto face = static_cast<std::uint32_t>(mesh_.colors.size());
            mesh_.colors.push_back({values[6], values[7], values[8]});
            for (std::size_t t = firstTriangle; t < mesh_.triangles.size(); ++t)
                mesh_.colorTriangles.push_back({face, face, face});
        }
    }
    dataOffset_ = static_cast<std::size_t>(p - begin);
}

std::string_view PlyParser::nextAsciiToken(const Element& element, std::uint64_t record) {
    std::string_view token = scanner_.nextTokenOnAnyLine();
    if (token.empty()) {
        failAtLine("the file ends inside element " + element.name + " (record " +
                   std::to_string(record + 1) + " of " + std::to_string(element.count) + ")");
    }
    return token;
}

void PlyParser::readAsciiElement(const Element& element) {
    const bool isVertex = &element == vertexElement_;
    const std::uint64_t vertexCount = vertexElement_->count;
    if (element.properties.empty()) return;
    for (std::uint64_t record = 0; record < element.count; ++record) {
        float values[kRoleSlots] = {};
        const std::size_t firstTriangle = mesh_.triangles.size();
        for (const Property& property : element.properties) {
            if (!property.isList) {
                std::string_view token = nextAsciiToken(element, record);
                if (property.role != Role::None &&
                    !parseFloat(token, values[static_cast<int>(property.role)])) {
                    failAtLine("bad " + property.name + " value " + quoteToken(token));
                }
                continue;
            }
            std::string_view countToken = nextAsciiToken(element, record);
            std::int64_t count;
            if (!parseInteger(countToken, count) || count < 0) {
                failAtLine("bad list length " + quoteToken(countToken) + " in " + property.name);
            }
            // Each item takes at least two characters, which bounds any sane count.
            if (static_cast<std::uint64_t>(count) > (bytes_.size() - scanner_.offset()) / 2 + 1) {
                failAtLine("a list of " + std::to_string(count) +
                           " items runs past the end of the file");
            }
            if (property.role != Role::Indices) {
                for (std::int64_t k = 0; k < count; ++k) nextAsciiToken(element, record);
                continue;
            }
            if (count < 3) {
                failAtLine("face has " + detail::countOf(count, "vertex", "vertices") +
                           " (at least 3 needed)");
            }
            auto corners = static_cast<std::size_t>(count);
            if (corners - 2 > kMaxMeshTriangles - mesh_.triangles.size()) {
                failAtLine("more than " + std::to_string(kMaxMeshTriangles) + " triangles");
            }
            polygon_.resize(corners);
            for (std::size_t k = 0; k < corners; ++k) {
                std::string_view token = nextAsciiToken(element, record);
                std::int64_t index;
                if (!parseInteger(token, index))
                    failAtLine("bad vertex index " + quoteToken(token));
                if (index < 0 || static_cast<std::uint64_t>(index) >= vertexCount) {
                    failAtLine("vertex index " + std::to_string(index) + " is out of range (" +
                               std::to_string(vertexCount) + " vertices)");
                }
                polygon_[k] = static_cast<std::uint32_t>(index);
            }
            addTriangles(corners);
        }
        if (isVertex) {
            mesh_.positions[record] = {values[0], values[1], values[2]};
            if (hasNormals_) mesh_.normals[record] = {values[3], values[4], values[5]};
            if (hasVertexColours_) mesh_.colors[record] = {values[6], values[7], values[8]};
        } else if (hasFaceColours_ && &element == faceElement_) {
            const auto face = static_cast<std::uint32_t>(mesh_.colors.size());
            mesh_.colors.push_back({values[6], values[7], values[8]});
            for (std::size_t t = firstTriangle; t < mesh_.triangles.size(); ++t)
                mesh_.colorTriangles.push_back({face, face, face});
        }
    }
}

TriangleMesh PlyParser::parse() {
    readHeader();
    assignRoles();
    checkCounts();

    mesh_.positions.reserve(vertexElement_->count);
    mesh_.positions.resize(vertexElement_->count);
    if (hasNormals_) {
        mesh_.normals.reserve(vertexElement_->count);
        mesh_.normals.resize(vertexElement_->count);
    }
    if (faceElement_ != nullptr) mesh_.triangles.reserve(faceElement_->count);
    if (hasVertexColours_) mesh_.colors.resize(vertexElement_->count);
    if (hasFaceColours_) {
        mesh_.colors.reserve(faceElement_->count);
        mesh_.colorTriangles.reserve(faceElement_->count);
    }

    for (const Element& element : elements_) {
        if (format_ == Format::Ascii) {
            readAsciiElement(element);
        } else {
            readBinaryElement(element);
        }
        if (&element == vertexElement_) verticesRead_ = true;
    }
    splitter_.finish(mesh_);
    if (hasNormals_ && !mesh_.triangles.empty()) {
        mesh_.normalTriangles = mesh_.triangles;
    } else {
        mesh_.normals = {};
    }
    finishColours(mesh_, colourScale_, hasVertexColours_, hasFaceColours_);
    return std::move(mesh_);
}

}  // namespace

TriangleMesh readPly(std::string_view bytes, const std::string& path) {
    rejectUtf16(bytes, path);
    return PlyParser(bytes, path).parse();
}

}  // namespace shadelab
