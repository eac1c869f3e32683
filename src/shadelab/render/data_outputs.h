// The data images a render writes beside the colour image (--depth,
// --normal, --object-id; render/data_images.h).
#pragma once

#include <optional>
#include <string>

#include "shadelab/image/data_image_file.h"
#include "shadelab/render/data_images.h"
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

}  // namespace shadelab
