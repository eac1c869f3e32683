// The files of `shadelab render` (data_outputs.h).
#include "shadelab/render/data_outputs.h"

#include "shadelab/image/image_file.h"
#include "shadelab/scene/output_guard.h"

namespace shadelab {

DataOutputs dataOutputsOf(const Scene& scene) {
    auto file = [](const std::string& path,
                   const char* option) -> std::optional<DataOutputs::File> {
        if (path.empty()) return std::nullopt;
        return DataOutputs::File{path, dataFileFormatForPath(path, option)};
    };
    return {file(scene.depthOutput, "--depth"), file(scene.normalOutput, "--normal"),
            file(scene.objectIdOutput, "--object-id")};
}

void writeDataOutputs(const DataOutputs& outputs, const DataImages& data) {
    if (outputs.depth)
        writeDepthFile(outputs.depth->path, outputs.depth->format, data.width, data.height,
                       data.depth.data(), data.nearPlane, data.farPlane);
    if (outputs.normal)
        writeNormalFile(outputs.normal->path, outputs.normal->format, data.width, data.height,
                        data.normal.data());
    if (outputs.objectId)
        writeObjectIdFile(outputs.objectId->path, outputs.objectId->format, data.width, data.height,
                          data.objectId.data());
}

RenderOutputs checkRenderOutputs(const RenderCommand& command) {
    refuseOverwritingInputs(command);
    const RenderOptions& options = command.scene.options;
    RenderOutputs outputs;
    outputs.format = imageFormatForPath(command.outputPath, options.format);
    if (options.backgroundAlpha < 1.0f) refuseAlphaUnlessPng(command.outputPath, outputs.format);
    outputs.data = dataOutputsOf(command.scene);
    return outputs;
}

}  // namespace shadelab
