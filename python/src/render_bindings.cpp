// The renderer for Python (render_bindings.h). python/shadelab/__init__.py turns keyword
// arguments into the argument list the CLI would get, and parseRenderArgs (the CLI's own
// parser) turns that into the Scene: that is how every option gives the CLI's bytes.
#include "render_bindings.h"

#include <pybind11/stl.h>
#include <sys/stat.h>

#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "image_bindings.h"
#include "mesh_bindings.h"
#include "shadelab/core/error.h"
#include "shadelab/core/text_parse.h"
#include "shadelab/image/image_file.h"
#include "shadelab/mesh/mesh_contents.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/render/data_outputs.h"
#include "shadelab/render/renderer.h"
#include "shadelab/scene/output_guard.h"
#include "shadelab/scene/parameter_table.h"
#include "shadelab/scene/render_arguments.h"

namespace py = pybind11;

namespace shadelab::python {

namespace {

using MeshList = std::shared_ptr<std::vector<TriangleMesh>>;

// shadelab.Renderer's C++ half: a shadelab::Renderer with its image pool and the meshes it read.
class PyRenderer {
public:
    // Renders args (parseRenderArgs with RenderCommandKind::Library) over base (None, a Mesh or
    // a Scene). Returns (image, depth, normal, object_id, warnings).
    py::tuple render(const std::vector<std::string>& args, const py::object& base, bool depth,
                     bool normal, bool objectId) {
        RenderBase start;
        MeshList given;
        startOf(base, start, given);
        const bool wantData = depth || normal || objectId;
        std::unique_ptr<Image> image = pool_->take();
        DataImages data;
        std::vector<std::string> warnings;
        {
            // The Mesh or Scene in base is kept alive by the caller; the GIL is released before
            // the lock, so a thread waiting for the renderer does not hold up the others.
            py::gil_scoped_release release;
            std::lock_guard lock(mutex_);
            RenderCommand command = parseRenderArgs(args, RenderCommandKind::Library, start);
            const DataOutputs files = dataOutputsOf(command.scene);
            if (files.any()) {
                // The image is returned, not written: only the data images' paths are checked
                // against the inputs and one another, as the CLI checks them.
                command.outputPath.clear();
                refuseOverwritingInputs(command);
            }
            MeshList meshes = given ? given : meshesOf(command.scene, warnings);
            // Kept until the next frame: the renderer recognises meshes by address, which a
            // freed mesh could hand to another.
            lastMeshes_ = meshes;
            renderer_.render(command.scene, *meshes, *image, nullptr,
                             wantData || files.any() ? &data : nullptr);
            if (files.any()) writeDataOutputs(files, data);
        }
        py::object arrays = py::make_tuple(py::none(), py::none(), py::none());
        if (wantData) arrays = dataArrays(std::move(data), depth, normal, objectId);
        py::tuple a = arrays;
        return py::make_tuple(imageArray(std::move(image), pool_), a[0], a[1], a[2], warnings);
    }

    // Renders args over base as render() does and writes the image to output as `shadelab
    // render -o output` does (the same checks first, the same format and quality options, the
    // same encoder), with the data images given as paths. Creates no NumPy object, so that a
    // batch job need not import NumPy. Returns the mesh readers' warnings.
    std::vector<std::string> write(const std::vector<std::string>& args, const py::object& base,
                                   const std::string& output) {
        RenderBase start;
        MeshList given;
        startOf(base, start, given);
        std::vector<std::string> warnings;
        py::gil_scoped_release release;
        std::lock_guard lock(mutex_);
        RenderCommand command = parseRenderArgs(args, RenderCommandKind::Library, start);
        command.outputPath = output;
        // As the CLI checks: nothing is read or rendered for a path that would be refused.
        const RenderOutputs outputs = checkRenderOutputs(command);
        const DataOutputs& files = outputs.data;
        MeshList meshes = given ? given : meshesOf(command.scene, warnings);
        lastMeshes_ = meshes;
        std::unique_ptr<Image> image = pool_->take();
        DataImages data;
        renderer_.render(command.scene, *meshes, *image, nullptr, files.any() ? &data : nullptr);
        writeImage(*image, output, outputs.format, command.scene.options.jpegQuality);
        writeDataOutputs(files, data);
        pool_->give(std::move(image));
        return warnings;
    }

    void forget() {
        py::gil_scoped_release release;
        std::lock_guard lock(mutex_);
        renderer_.forget();
        cache_.clear();
        lastMeshes_.reset();
    }

private:
    // What base (None, a Mesh or a Scene) gives parseRenderArgs to start from, and the Mesh's
    // meshes (a Mesh is rendered as it is, not read again).
    static void startOf(const py::object& base, RenderBase& start, MeshList& given) {
        if (py::isinstance<PyMesh>(base)) {
            const PyMesh& mesh = base.cast<const PyMesh&>();
            start.meshName = mesh.source;
            given = mesh.meshes;
        } else if (py::isinstance<Scene>(base)) {
            start.scene = &base.cast<const Scene&>();
        } else if (!base.is_none()) {
            throw Error(ErrorKind::Usage,
                        "mesh: expected a path, a primitive spec, a "
                        "shadelab.Mesh or a shadelab.Scene, got " +
                            std::string(py::str(base.get_type())));
        }
    }

    // The meshes of the scene's objects, from the cache when the files are unchanged. Warnings
    // are returned for a mesh read now (a cached one warned when it was read).
    MeshList meshesOf(const Scene& scene, std::vector<std::string>& warnings) {
        std::string key = sceneMeshKey(scene);
        if (auto found = cache_.find(key); found != cache_.end()) return found->second;
        auto meshes = std::make_shared<std::vector<TriangleMesh>>(loadSceneMeshes(scene));
        warnings = meshWarnings(*meshes);
        // A few scenes' meshes, not every mesh ever rendered: a loop over many files would
        // otherwise hold them all.
        if (cache_.size() >= kCachedScenes) cache_.clear();
        cache_.emplace(std::move(key), meshes);
        return meshes;
    }

    static constexpr std::size_t kCachedScenes = 8;
    std::mutex mutex_;
    Renderer renderer_;
    std::shared_ptr<ImagePool> pool_ = std::make_shared<ImagePool>();
    std::map<std::string, MeshList> cache_;
    MeshList lastMeshes_;
};

py::object bound(double value) {
    if (std::isinf(value)) return py::none();
    return py::float_(value);
}

// The table's rows as dicts (the Python layer makes its records, docstrings and stubs of them).
py::list parameterRows() {
    py::list rows;
    for (const Parameter& p : parameterTable()) {
        py::dict row;
        row["table"] = std::string(p.table);
        row["key"] = std::string(p.key);
        row["flag"] = std::string(p.flag);
        row["type"] = paramTypeName(p.type);
        row["hint"] = std::string(p.hint);
        row["help"] = std::string(p.help);
        std::string defaultText(p.defaultNote);
        if (defaultText.empty() && p.type != ParamType::Light)
            defaultText = formatParamValue(defaultParamValue(p));
        row["default"] = defaultText;
        py::list choices;
        for (std::string_view choice : p.choices) choices.append(std::string(choice));
        row["choices"] = choices;
        row["min"] = bound(p.rule.min);
        row["max"] = bound(p.rule.max);
        row["shorthand"] = p.shorthand;
        row["bare_flag"] = p.bareFlag;
        rows.append(row);
    }
    return rows;
}

}  // namespace

void bindRender(py::module_& module) {
    py::class_<PyRenderer>(module, "_Renderer",
                           "The C++ renderer behind shadelab.Renderer (use that one).")
        .def(py::init<>())
        .def("render", &PyRenderer::render, py::arg("args"), py::arg("base") = py::none(),
             py::arg("depth") = false, py::arg("normal") = false, py::arg("object_id") = false)
        .def("write", &PyRenderer::write, py::arg("args"), py::arg("base"), py::arg("output"))
        .def("forget", &PyRenderer::forget);
    module.def("_parameter_rows", &parameterRows, "The parameter table's rows, as dicts.");
    module.def(
        "_suggestion",
        [](const std::string& name, const std::vector<std::string>& candidates) {
            std::vector<std::string_view> views(candidates.begin(), candidates.end());
            return suggestion(name, views);
        },
        "\" (did you mean 'X'?)\" for the nearest candidate, as the CLI says it; \"\" for none.");
}

}  // namespace shadelab::python
