// OBJ and PLY text for mesh_writer.h.
#include "shadelab/mesh/mesh_writer.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>

#include "shadelab/core/error.h"
#include "shadelab/core/output_file.h"
#include "shadelab/core/text_parse.h"

namespace shadelab {
namespace {

void appendFloat(std::string& out, float v) {
    char buffer[32];
    auto result = floatToChars(buffer, buffer + sizeof buffer, v);
    out.append(buffer, result.ptr);
}

void appendVec(std::string& out, const char* prefix, Vec3 v) {
    out += prefix;
    appendFloat(out, v.x);
    out += ' ';
    appendFloat(out, v.y);
    out += ' ';
    appendFloat(out, v.z);
    out += '\n';
}

std::string commentLines(const std::string& comment, const char* prefix) {
    std::string out;
    std::size_t start = 0;
    while (start < comment.size()) {
        std::size_t end = comment.find('\n', start);
        if (end == std::string::npos) end = comment.size();
        out += prefix + comment.substr(start, end - start) + "\n";
        start = end + 1;
    }
    return out;
}

}  // namespace

std::string formatObj(const TriangleMesh& mesh, const std::string& comment) {
    std::string out = commentLines(comment, "# ");
    for (Vec3 p : mesh.positions) appendVec(out, "v ", p);
    for (Vec3 n : mesh.normals) appendVec(out, "vn ", n);
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const Triangle& t = mesh.triangles[i];
        out += 'f';
        for (int k = 0; k < 3; ++k) {
            out += ' ' + std::to_string(t[k] + 1);
            if (mesh.hasFileNormals()) out += "//" + std::to_string(mesh.normalTriangles[i][k] + 1);
        }
        out += '\n';
    }
    return out;
}

std::string formatPly(const TriangleMesh& mesh, const std::string& comment) {
    std::string out = "ply\nformat ascii 1.0\n" + commentLines(comment, "comment ");
    out += "element vertex " + std::to_string(mesh.positions.size()) +
           "\nproperty float x\nproperty float y\nproperty float z\n";
    out += "element face " + std::to_string(mesh.triangles.size()) +
           "\nproperty list uchar uint vertex_indices\nend_header\n";
    for (Vec3 p : mesh.positions) appendVec(out, "", p);
    for (const Triangle& t : mesh.triangles)
        out += "3 " + std::to_string(t[0]) + ' ' + std::to_string(t[1]) + ' ' +
               std::to_string(t[2]) + '\n';
    return out;
}

std::string formatMeshForPath(const TriangleMesh& mesh, const std::string& path,
                              const std::string& comment) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".obj" || path == kStandardOutputPath) return formatObj(mesh, comment);
    if (ext == ".ply") return formatPly(mesh, comment);
    throw Error(ErrorKind::Usage,
                path + ": cannot write '" + ext + "' meshes (the output must end in .obj or .ply)");
}

}  // namespace shadelab
