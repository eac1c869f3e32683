// What every fuzz target checks. A reader may refuse its input only with a shadelab::Error whose
// message is one line naming the file; any other exception is a bug and is left to escape, so
// that libFuzzer reports it as a crash. What a reader accepts must keep the TriangleMesh contract
// (indices in range, file normals covering every triangle) and the stated limits.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <utility>

#include "shadelab/core/error.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/mesh/normals.h"
#include "shadelab/mesh/triangle_mesh.h"

namespace shadelab::fuzz {

// Stops the run with a message: libFuzzer saves the input as a crash.
[[noreturn]] inline void violated(const std::string& what) {
    std::fprintf(stderr, "fuzz invariant violated: %s\n", what.c_str());
    std::abort();
}

inline void require(bool condition, const char* what) {
    if (!condition) violated(what);
}

inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

// The refusal the README promises: one line that starts with the file's name, of a kind that
// maps to the exit code for bad input (or, for the scene file, a limit).
inline void checkRefusal(const Error& error, const std::string& path, bool limitAllowed = false) {
    std::string message = error.what();
    if (message.rfind(path + ":", 0) != 0)
        violated("error does not start with the path: " + message);
    if (message.find('\n') != std::string::npos) violated("error is not one line: " + message);
    if (message.size() <= path.size() + 2) violated("error says nothing: " + message);
    bool kindOk =
        error.kind() == ErrorKind::Input || (limitAllowed && error.kind() == ErrorKind::Limit);
    if (!kindOk) violated("error of an unexpected kind: " + message);
}

// The contract of TriangleMesh and of the limits, and that the renderer's first step (normals
// and the shading mesh) copes with whatever geometry was accepted.
inline void checkMesh(const TriangleMesh& mesh) {
    require(mesh.positions.size() <= kMaxMeshVertices, "more vertices than the limit");
    require(mesh.triangles.size() <= kMaxMeshTriangles, "more triangles than the limit");
    for (const Triangle& t : mesh.triangles)
        for (std::uint32_t index : t)
            require(index < mesh.positions.size(), "position index out of range");
    if (!mesh.normalTriangles.empty()) {
        require(mesh.normalTriangles.size() == mesh.triangles.size(),
                "normalTriangles and triangles differ in size");
        for (const Triangle& t : mesh.normalTriangles)
            for (std::uint32_t index : t)
                require(index < mesh.normals.size(), "normal index out of range");
    }
    if (mesh.triangles.empty()) return;

    // Every weighting once, two of them with a crease (which takes another path).
    const std::pair<NormalMethod, float> kWays[] = {{NormalMethod::Auto, 180.0f},
                                                    {NormalMethod::Mean, 30.0f},
                                                    {NormalMethod::Area, 180.0f},
                                                    {NormalMethod::Angle, 30.0f}};
    for (auto [method, creaseDeg] : kWays) {
        ShadingMesh shading;
        try {
            shading = buildShadingMesh(mesh, method, creaseDeg);
        } catch (const Error& e) {
            // The stated limit on crease work (normals.h), and nothing else.
            if (e.kind() != ErrorKind::Limit || creaseDeg >= 180.0f)
                violated(std::string("buildShadingMesh threw: ") + e.what());
            continue;
        }
        require(shading.normals.size() == shading.positions.size(), "a normal per position");
        require(shading.faceNormals.size() == shading.triangles.size(),
                "a face normal per triangle");
        require(shading.triangles.size() == mesh.triangles.size(), "triangles lost or added");
        for (const Triangle& t : shading.triangles)
            for (std::uint32_t index : t)
                require(index < shading.positions.size(), "shading index out of range");
        // Unit or zero, never NaN: whatever the file says, a normal cannot poison a pixel.
        for (const auto* normals : {&shading.normals, &shading.faceNormals})
            for (Vec3 n : *normals)
                require(isFinite(n) && length(n) < 1.001f, "a normal that is not unit or zero");
    }
}

// The body of a mesh reader's target: read, then check the mesh or the refusal.
template <class Reader>
int fuzzMeshReader(Reader read, const std::uint8_t* data, std::size_t size,
                   const std::string& path) {
    TriangleMesh mesh;
    try {
        mesh = read(asText(data, size), path);
    } catch (const Error& e) {
        checkRefusal(e, path);
        return 0;
    }
    checkMesh(mesh);
    return 0;
}

}  // namespace shadelab::fuzz
