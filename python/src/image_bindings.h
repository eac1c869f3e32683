// Images for Python: the C++ Image's own buffer as a NumPy array (a capsule owns the Image, so
// nothing is copied), a pool that a freed image returns to, the data images as arrays, and
// save_image.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <mutex>
#include <vector>

#include "shadelab/image/image.h"
#include "shadelab/render/data_images.h"

namespace shadelab::python {

// Images a renderer reuses: an array freed by Python gives its Image back, so that a loop of
// frames cycles through two buffers rather than paying fresh pages for each frame. A pool is
// held by its renderer (shared_ptr) and weakly by the images, so an image that outlives its
// renderer is simply freed.
class ImagePool {
public:
    std::unique_ptr<Image> take();
    void give(std::unique_ptr<Image> image);

private:
    // More than two would only hold memory: a loop keeps one image while the next is rendered.
    static constexpr std::size_t kKept = 2;
    std::mutex mutex_;
    std::vector<std::unique_ptr<Image>> free_;
};

// The image as a uint8 array: (H, W, 3) over the Image's own pixels, owned by a capsule that
// gives the Image back to pool (when it still exists) once the array is freed. An image with an
// alpha plane is interleaved into a new (H, W, 4) array (the renderer writes the planes apart),
// and the Image goes back to the pool at once.
pybind11::array imageArray(std::unique_ptr<Image> image, const std::shared_ptr<ImagePool>& pool);

// The Image under array when array is (a view of the whole of) one that imageArray returned
// with its layout, else null.
const Image* ownImage(const pybind11::array& array);

// The data images as arrays over their own vectors (no copy): depth float32 (H, W), normal
// float32 (H, W, 3), object_id int32 (H, W); each None when not wanted.
pybind11::tuple dataArrays(DataImages data, bool depth, bool normal, bool objectId);

// Defines save_image in module.
void bindImages(pybind11::module_& module);

}  // namespace shadelab::python
