// Images for Python (image_bindings.h).
#include "image_bindings.h"

#include <pybind11/stl.h>

#include <cstring>
#include <optional>
#include <string>

#include "errors.h"
#include "shadelab/core/error.h"
#include "shadelab/image/image_file.h"
#include "shadelab/scene/scene.h"

namespace py = pybind11;

namespace shadelab::python {

namespace {

// The capsule's name: how ownImage knows an array's memory is an Image of ours.
constexpr const char* kImageCapsule = "shadelab.Image";

struct HeldImage {
    std::unique_ptr<Image> image;
    std::weak_ptr<ImagePool> pool;
};

void releaseImage(PyObject* capsule) {
    auto* held = static_cast<HeldImage*>(PyCapsule_GetPointer(capsule, kImageCapsule));
    if (!held) {
        PyErr_Clear();
        return;
    }
    if (std::shared_ptr<ImagePool> pool = held->pool.lock()) pool->give(std::move(held->image));
    delete held;
}

static_assert(sizeof(Vec3) == 3 * sizeof(float), "normals are read as 3 floats a pixel");

}  // namespace

std::unique_ptr<Image> ImagePool::take() {
    std::lock_guard lock(mutex_);
    if (free_.empty()) return std::make_unique<Image>();
    std::unique_ptr<Image> image = std::move(free_.back());
    free_.pop_back();
    return image;
}

void ImagePool::give(std::unique_ptr<Image> image) {
    std::lock_guard lock(mutex_);
    if (image && free_.size() < kKept) free_.push_back(std::move(image));
}

py::array imageArray(std::unique_ptr<Image> image, const std::shared_ptr<ImagePool>& pool) {
    const py::ssize_t h = image->height, w = image->width;
    if (!image->alpha.empty()) {
        py::array_t<std::uint8_t> rgba({h, w, py::ssize_t{4}});
        std::uint8_t* out = rgba.mutable_data();
        const std::uint8_t* rgb = image->pixels.data();
        const std::uint8_t* alpha = image->alpha.data();
        for (py::ssize_t i = 0; i < h * w; ++i) {
            std::memcpy(out + 4 * i, rgb + 3 * i, 3);
            out[4 * i + 3] = alpha[i];
        }
        if (pool) pool->give(std::move(image));
        return rgba;
    }
    std::uint8_t* data = image->pixels.data();
    auto* held = new HeldImage{std::move(image), pool};
    py::capsule owner(held, kImageCapsule, &releaseImage);
    return py::array_t<std::uint8_t>({h, w, py::ssize_t{3}},
                                     {w * 3, py::ssize_t{3}, py::ssize_t{1}}, data, owner);
}

const Image* ownImage(const py::array& array) {
    // A view (an Image subclass view, a slice) has the array it views as its base.
    py::handle base = array;
    while (py::isinstance<py::array>(base)) {
        PyObject* next = py::detail::array_proxy(base.ptr())->base;
        if (!next) return nullptr;
        base = next;
    }
    if (!PyCapsule_CheckExact(base.ptr())) return nullptr;
    const char* name = PyCapsule_GetName(base.ptr());
    if (!name || std::strcmp(name, kImageCapsule) != 0) return nullptr;
    auto* held = static_cast<HeldImage*>(PyCapsule_GetPointer(base.ptr(), kImageCapsule));
    if (!held || !held->image) return nullptr;
    const Image& image = *held->image;
    const py::ssize_t w = image.width;
    if (array.ndim() != 3 || array.shape(0) != image.height || array.shape(1) != w ||
        array.shape(2) != 3 || array.strides(0) != w * 3 || array.strides(1) != 3 ||
        array.strides(2) != 1 || array.data() != image.pixels.data())
        return nullptr;
    return &image;
}

py::tuple dataArrays(DataImages data, bool depth, bool normal, bool objectId) {
    auto* held = new DataImages(std::move(data));
    py::capsule owner(held, [](void* p) { delete static_cast<DataImages*>(p); });
    const py::ssize_t h = held->height, w = held->width;
    py::object depthArray = py::none(), normalArray = py::none(), idArray = py::none();
    if (depth) depthArray = py::array_t<float>({h, w}, held->depth.data(), owner);
    if (normal)
        normalArray = py::array_t<float>(
            {h, w, py::ssize_t{3}}, reinterpret_cast<const float*>(held->normal.data()), owner);
    if (objectId) idArray = py::array_t<std::int32_t>({h, w}, held->objectId.data(), owner);
    return py::make_tuple(depthArray, normalArray, idArray);
}

namespace {

ImageFormat formatNamed(const std::optional<std::string>& name) {
    if (!name) return ImageFormat::Auto;
    if (*name == "png") return ImageFormat::Png;
    if (*name == "ppm") return ImageFormat::Ppm;
    if (*name == "jpeg" || *name == "jpg") return ImageFormat::Jpeg;
    throw Error(ErrorKind::Usage, "format: expected png, ppm or jpeg, got '" + *name + "'");
}

// The pixels of array, a uint8 (H, W, 3) or (H, W, 4) array of any strides, as an Image.
Image imageFromArray(const py::array& array) {
    if (array.dtype().kind() != 'u' || array.itemsize() != 1)
        throw Error(ErrorKind::Usage, "image: expected a uint8 array, got dtype " +
                                          std::string(py::str(array.dtype())));
    if (array.ndim() != 3 || (array.shape(2) != 3 && array.shape(2) != 4))
        throw Error(ErrorKind::Usage, "image: expected shape (H, W, 3) or (H, W, 4), got " +
                                          std::string(py::str(py::cast(std::vector<py::ssize_t>(
                                              array.shape(), array.shape() + array.ndim())))));
    const py::ssize_t h = array.shape(0), w = array.shape(1), c = array.shape(2);
    if (h < 1 || w < 1)
        throw Error(ErrorKind::Usage,
                    "image: " + std::to_string(w) + "x" + std::to_string(h) + " has no pixels");
    if (h > kMaxImageSide || w > kMaxImageSide)
        throw Error(ErrorKind::Limit, "image: " + std::to_string(w) + "x" + std::to_string(h) +
                                          " is over the limit of " + std::to_string(kMaxImageSide) +
                                          " pixels per side");
    Image image(static_cast<int>(w), static_cast<int>(h));
    if (c == 4) image.alpha.resize(static_cast<std::size_t>(w * h));
    const auto* base = static_cast<const std::uint8_t*>(array.data());
    const py::ssize_t sy = array.strides(0), sx = array.strides(1), sc = array.strides(2);
    for (py::ssize_t y = 0; y < h; ++y)
        for (py::ssize_t x = 0; x < w; ++x) {
            const std::uint8_t* p = base + y * sy + x * sx;
            std::uint8_t* out = image.at(static_cast<int>(x), static_cast<int>(y));
            out[0] = p[0];
            out[1] = p[sc];
            out[2] = p[2 * sc];
            if (c == 4) image.alpha[static_cast<std::size_t>(y * w + x)] = p[3 * sc];
        }
    return image;
}

}  // namespace

void bindImages(py::module_& module) {
    module.def(
        "save_image",
        [](const py::array& array, const std::string& path, std::optional<std::string> format,
           std::optional<int> jpegQuality) {
            const ImageFormat requested = formatNamed(format);
            int quality = jpegQuality.value_or(90);
            if (quality < 1 || quality > 100)
                throw Error(ErrorKind::Usage,
                            "jpeg_quality: must be from 1 to 100, got " + std::to_string(quality));
            const ImageFormat resolved = imageFormatForPath(path, requested);
            const Image* own = ownImage(array);
            std::optional<Image> copy;
            if (!own) own = &copy.emplace(imageFromArray(array));
            if (!own->alpha.empty() && resolved != ImageFormat::Png)
                throw Error(ErrorKind::Usage, path + ": an (H, W, 4) image needs PNG; " +
                                                  (resolved == ImageFormat::Jpeg ? "JPEG" : "PPM") +
                                                  " has no alpha channel");
            // The array (and so an Image of ours) stays alive: the caller holds it.
            py::gil_scoped_release release;
            writeImage(*own, path, resolved, quality);
        },
        py::arg("array"), py::arg("path"), py::kw_only(), py::arg("format") = py::none(),
        py::arg("jpeg_quality") = py::none(),
        "Writes a uint8 (H, W, 3) or (H, W, 4) array as .png .ppm or .jpg (by extension or "
        "format).");
}

}  // namespace shadelab::python
