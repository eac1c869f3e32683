// shadelab.Mesh and shadelab.load_mesh (mesh_bindings.h): NumPy arrays in through ArrayView
// (mesh_arrays.h) with no cast or copy on the Python side, and the mesh's own arrays out as
// read-only NumPy views whose base is the Mesh.
#include "mesh_bindings.h"

#include <pybind11/numpy.h>
#include <pybind11/stl/filesystem.h>

#include <bit>
#include <filesystem>
#include <type_traits>

#include "shadelab/core/error.h"
#include "shadelab/mesh/mesh_arrays.h"
#include "shadelab/mesh/mesh_loader.h"

namespace py = pybind11;

namespace shadelab::python {

namespace {

// The views below describe the C++ arrays to NumPy as (N, 3) float32 and uint32 with strides
// (12, 4): that holds only while the element types are three packed 4-byte values.
static_assert(sizeof(Vec3) == 3 * sizeof(float) && std::is_standard_layout_v<Vec3>);
static_assert(sizeof(Triangle) == 3 * sizeof(std::uint32_t));

// value itself when it is a NumPy array (any dtype, layout or flags: nothing is cast or copied),
// else what numpy.asarray makes of it (nested lists, tuples, buffers, __array__ objects). A
// ragged or otherwise unreadable value is a UsageError naming the argument; an object array
// that asarray does make is refused later by its dtype, never cast to float.
py::array asArray(const py::object& value, const char* name) {
    if (py::isinstance<py::array>(value)) return py::reinterpret_borrow<py::array>(value);
    try {
        return py::module_::import("numpy").attr("asarray")(value);
    } catch (py::error_already_set& e) {
        if (!e.matches(PyExc_ValueError) && !e.matches(PyExc_TypeError)) throw;
        throw Error(ErrorKind::Usage,
                    std::string(name) + ": not an array NumPy can read (" + e.what() + ")");
    }
}

ElementType elementTypeOf(const py::dtype& dtype) {
    const auto size = dtype.itemsize();
    switch (dtype.kind()) {
        case 'f':
            if (size == 4) return ElementType::Float32;
            if (size == 8) return ElementType::Float64;
            break;  // float16, longdouble
        case 'i':
            if (size == 1) return ElementType::Int8;
            if (size == 2) return ElementType::Int16;
            if (size == 4) return ElementType::Int32;
            if (size == 8) return ElementType::Int64;
            break;
        case 'u':
            if (size == 1) return ElementType::UInt8;
            if (size == 2) return ElementType::UInt16;
            if (size == 4) return ElementType::UInt32;
            if (size == 8) return ElementType::UInt64;
            break;
        case 'b':
            return ElementType::Bool;
        default:
            break;
    }
    return ElementType::Other;
}

// The array's buffer as NumPy describes it; the array must outlive the view.
ArrayView viewOf(const py::array& array) {
    ArrayView view;
    view.data = array.data();
    const py::dtype dtype = array.dtype();
    view.type = elementTypeOf(dtype);
    if (view.type == ElementType::Other)
        view.otherTypeName = py::str(static_cast<const py::handle&>(dtype)).cast<std::string>();
    const char order = dtype.byteorder();  // '=' native, '|' not applicable
    view.byteSwapped = (order == '>' && std::endian::native == std::endian::little) ||
                       (order == '<' && std::endian::native == std::endian::big);
    for (py::ssize_t d = 0; d < array.ndim(); ++d) {
        view.shape.push_back(static_cast<std::int64_t>(array.shape(d)));
        view.strides.push_back(static_cast<std::int64_t>(array.strides(d)));
    }
    return view;
}

// A read-only (rows, 3) view of 4-byte elements at data, kept alive by owner (the Mesh).
template <class Element>
py::object readOnlyView(const void* data, std::size_t rows, const py::object& owner) {
    if (data == nullptr) return py::none();
    py::array view(
        py::dtype::of<Element>(), {static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(3)},
        {static_cast<py::ssize_t>(3 * sizeof(Element)), static_cast<py::ssize_t>(sizeof(Element))},
        data, owner);
    // Not writeable, and since the base is no writeable buffer, setflags(write=True) refuses
    // too: the renderer recognises a mesh by its address and caches what it derived from it.
    py::detail::array_proxy(view.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return view;
}

py::object positionsView(const py::object& self) {
    const TriangleMesh& mesh = self.cast<const PyMesh&>().mesh();
    return readOnlyView<float>(mesh.positions.data(), mesh.positions.size(), self);
}

template <class Vectors>
py::object vectorsView(const py::object& self, const Vectors& vectors) {
    if (vectors.empty()) return py::none();
    return readOnlyView<float>(vectors.data(), vectors.size(), self);
}

template <class Triangles>
py::object trianglesView(const py::object& self, const Triangles& triangles) {
    if (triangles.empty()) return py::none();
    return readOnlyView<std::uint32_t>(triangles.data(), triangles.size(), self);
}

// The source as Python spells a path: decoded as os.fsdecode does, so that a file name that is
// not UTF-8 still reads back (and round-trips through os.fsencode).
py::str sourceText(const PyMesh& m) {
    PyObject* text = PyUnicode_DecodeFSDefaultAndSize(m.source.data(),
                                                      static_cast<py::ssize_t>(m.source.size()));
    if (text == nullptr) throw py::error_already_set();
    return py::reinterpret_steal<py::str>(text);
}

std::string describe(const PyMesh& m) {
    const TriangleMesh& mesh = m.mesh();
    auto count = [](std::size_t n, const char* one, const char* many) {
        return std::to_string(n) + " " + (n == 1 ? one : many);
    };
    std::string out = "<shadelab.Mesh " + count(mesh.positions.size(), "vertex", "vertices") +
                      ", " + count(mesh.triangles.size(), "triangle", "triangles");
    if (mesh.hasFileNormals()) out += ", normals";
    if (mesh.hasFileColors()) out += mesh.faceColors ? ", face colors" : ", colors";
    if (!m.source.empty()) out += " from " + py::repr(sourceText(m)).cast<std::string>();
    return out + ">";
}

PyMesh meshFromPython(const py::object& vertices, const py::object& faces,
                      const py::object& normals, const py::object& colors) {
    // The arrays are held (and so their memory kept) until the mesh is built.
    const py::array vertexArray = asArray(vertices, "vertices");
    const py::array faceArray = asArray(faces, "faces");
    MeshArrays arrays;
    arrays.vertices = viewOf(vertexArray);
    arrays.faces = viewOf(faceArray);
    py::array normalArray, colorArray;
    if (!normals.is_none()) {
        normalArray = asArray(normals, "normals");
        arrays.normals = viewOf(normalArray);
    }
    if (!colors.is_none()) {
        colorArray = asArray(colors, "colors");
        arrays.colors = viewOf(colorArray);
    }
    PyMesh result;
    result.meshes = std::make_shared<std::vector<TriangleMesh>>();
    {
        py::gil_scoped_release release;
        result.meshes->push_back(meshFromArrays(arrays));
    }
    return result;
}

constexpr const char* kMeshDoc = R"doc(An indexed triangle mesh, read-only.

Mesh(vertices, faces, normals=None, colors=None) builds one from arrays:
  vertices  (V, 3) positions, float32/float64 (integers are taken too)
  faces     (F, 3) counter-clockwise triangles, 0-based indices into vertices, any integer dtype
  normals   (V, 3) per-vertex normals (need not be unit length), or None to compute them
  colors    (V, 3) per-vertex linear RGB: floats in 0..1, or integers 0..255 (uint16: 0..65535)
Any NumPy array is read as it is (C or Fortran order, any strides, either byte order) and
anything else through numpy.asarray (nested lists). The values are checked with the mesh
readers' rules and limits: a wrong shape or dtype raises UsageError, a count over the limit
LimitError, bad contents (an index out of range, NaN or inf, a colour out of range, no faces)
InputError naming the array and row ("faces[12]: index 99 is out of range (100 vertices)").

The properties vertices (V, 3) float32, faces (F, 3) uint32, normals and colors are read-only
NumPy views of the mesh's own arrays (no copy), alive as long as any of them is.)doc";

}  // namespace

void bindMesh(py::module_& module) {
    py::class_<PyMesh>(module, "Mesh", kMeshDoc)
        .def(py::init(&meshFromPython), py::arg("vertices"), py::arg("faces"),
             py::arg("normals") = py::none(), py::arg("colors") = py::none())
        .def("__len__", [](const PyMesh& m) { return m.mesh().triangles.size(); })
        .def("__repr__", &describe)
        .def_property_readonly("source", &sourceText,
                               "The path or primitive spec it was read from; '' for arrays.")
        .def_property_readonly("vertices", &positionsView,
                               "(V, 3) float32 positions, a read-only view.")
        .def_property_readonly(
            "faces",
            [](const py::object& self) {
                return trianglesView(self, self.cast<const PyMesh&>().mesh().triangles);
            },
            "(F, 3) uint32 counter-clockwise triangles indexing vertices, a read-only view.")
        .def_property_readonly(
            "normals",
            [](const py::object& self) {
                return vectorsView(self, self.cast<const PyMesh&>().mesh().normals);
            },
            "(N, 3) float32 normals the mesh was given (indexed by normal_faces), or None.")
        .def_property_readonly(
            "normal_faces",
            [](const py::object& self) {
                return trianglesView(self, self.cast<const PyMesh&>().mesh().normalTriangles);
            },
            "(F, 3) uint32: the normals of each triangle's corners (equal to faces for\n"
            "per-vertex normals), or None.")
        .def_property_readonly(
            "colors",
            [](const py::object& self) {
                return vectorsView(self, self.cast<const PyMesh&>().mesh().colors);
            },
            "(C, 3) float32 linear RGB colours in 0..1 (indexed by color_faces), or None.")
        .def_property_readonly(
            "color_faces",
            [](const py::object& self) {
                return trianglesView(self, self.cast<const PyMesh&>().mesh().colorTriangles);
            },
            "(F, 3) uint32: the colours of each triangle's corners (equal to faces for\n"
            "per-vertex colours), or None.")
        .def_property_readonly(
            "bounds",
            [](const PyMesh& m) -> py::object {
                Bounds bounds = computeBounds(m.mesh());
                if (bounds.empty) return py::none();
                py::array_t<float> out({2, 3});
                auto values = out.mutable_unchecked<2>();
                for (int k = 0; k < 3; ++k) {
                    values(0, k) = bounds.min[k];
                    values(1, k) = bounds.max[k];
                }
                return out;
            },
            "(2, 3) float32 [min, max] corners of the finite positions the faces use, a new\n"
            "array; None when there are none.")
        .def_property_readonly(
            "warnings",
            [](const PyMesh& m) {
                py::list out;
                for (const std::string& w : m.mesh().warnings) out.append(w);
                return py::tuple(out);
            },
            "What the reader could not use but did not refuse (a missing .mtl), as lines.");

    module.def(
        "load_mesh",
        [](const std::filesystem::path& path) {
            PyMesh result;
            result.source = path.string();
            result.meshes = std::make_shared<std::vector<TriangleMesh>>();
            {
                py::gil_scoped_release release;
                result.meshes->push_back(loadMesh(result.source));
            }
            return result;
        },
        py::arg("path"),
        "load_mesh(path) -> Mesh\n\n"
        "Reads a mesh file (.obj .ply .stl .off; a str, bytes or os.PathLike path) or makes a\n"
        "primitive (\"sphere:32:64\", \"cube\", \"plane:8\", \"torus:1:0.3\"), with the GIL\n"
        "released. A bad file raises InputError with the file and line.");
}

}  // namespace shadelab::python
