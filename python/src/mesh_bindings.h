// shadelab.Mesh and shadelab.load_mesh: a TriangleMesh held for Python, and the NumPy side of it.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include "shadelab/mesh/triangle_mesh.h"

namespace shadelab::python {

// A mesh as Python holds it. The renderer takes a vector of meshes and recognises each by its
// address, so the mesh lives in a vector of one that is never copied or resized: rendering the
// same Mesh again reuses its shading mesh (the C++ Renderer's cache).
struct PyMesh {
    std::shared_ptr<std::vector<TriangleMesh>> meshes;  // exactly one element
    // The file path or primitive spec it was read from, empty for arrays. A scene object made
    // from this mesh takes it as its name, so that what depends on the name (an STL file's
    // crease default) is the same as when the CLI reads the file.
    std::string source;

    const TriangleMesh& mesh() const { return meshes->front(); }
};

// Defines Mesh and load_mesh in module.
void bindMesh(pybind11::module_& module);

}  // namespace shadelab::python
