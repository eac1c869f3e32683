// The files a render writes: the colour image, and the data images beside it (--depth,
// --normal, --object-id; render/data_images.h).
#pragma once

#include <optional>
#include <string>

#include "shadelab/core/image_format.h"
#include "shadelab/image/data_image_file.h"
#include "shadelab/render/data_images.h"
#include "shadelab/scene/render_arguments.h"
#include "shadelab/scene/scene.h"

namespace shadelab {

// Each requested data image with its format.
struct DataOutputs {
    struct File {
        std::string path;
        DataFileFormat format = DataFileFormat::Npy;
    };
    std::optional<File> depth, normal, objectId;
    bool any() const { return depth || normal || objectId; }
};

// The scene's data images, each format by its extension: checked before anything is rendered,
// so that a bad name (Error(Usage)) writes nothing.
DataOutputs dataOutputsOf(const Scene& scene);

// Writes each requested image of data, through writeOutputFile as the colour image is.
void writeDataOutputs(const DataOutputs& outputs, const DataImages& data);

// How `shadelab render -o` (and Python's render(output=)) writes command.outputPath and the data
// images.
struct RenderOutputs {
    ImageFormat format = ImageFormat::Png;
    DataOutputs data;
};

// Checks every output of command before anything is read or rendered, so that a refused path
// writes nothing: none over an input or another output (refuseOverwritingInputs), a format for
// the image's name, a transparent background only in a PNG, a format for each data image.
RenderOutputs checkRenderOutputs(const RenderCommand& command);

}  // namespace shadelab
