// Output paths against the inputs (output_guard.h).
#include "shadelab/scene/output_guard.h"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "shadelab/core/error.h"
#include "shadelab/core/output_file.h"
#include "shadelab/mesh/mesh_loader.h"

namespace shadelab {

void refuseOverwritingInputs(const RenderCommand& command) {
    namespace fs = std::filesystem;
    std::vector<std::string> inputs;
    if (!command.scenePath.empty()) inputs.push_back(command.scenePath);
    for (const SceneObject& object : command.scene.objects)
        if (!isPrimitiveSpec(object.mesh)) inputs.push_back(object.mesh);
    std::vector<std::pair<std::string, const char*>> outputs;  // path, what it is
    if (command.outputPath != kStandardOutputPath) outputs.push_back({command.outputPath, "image"});
    const Scene& scene = command.scene;
    if (!scene.depthOutput.empty()) outputs.push_back({scene.depthOutput, "depth image"});
    if (!scene.normalOutput.empty()) outputs.push_back({scene.normalOutput, "normal image"});
    if (!scene.objectIdOutput.empty()) outputs.push_back({scene.objectIdOutput, "object-id image"});
    std::error_code ec;
    for (std::size_t i = 0; i < outputs.size(); ++i) {
        const auto& [path, what] = outputs[i];
        // A device or FIFO (/dev/null for each) is written in place and holds no file's data.
        if (fs::exists(path, ec) && !fs::is_regular_file(path, ec)) continue;
        for (std::size_t j = 0; j < i; ++j)
            if (fs::path(path).lexically_normal() ==
                    fs::path(outputs[j].first).lexically_normal() ||
                fs::equivalent(path, outputs[j].first, ec))
                throw Error(ErrorKind::Usage, path + ": the " + std::string(what) + " and the " +
                                                  outputs[j].second + " would be the same file");
        if (!fs::exists(path, ec)) continue;
        for (const std::string& input : inputs)
            if (fs::equivalent(path, input, ec))
                throw Error(ErrorKind::Usage, path + ": refusing to write the " +
                                                  std::string(what) + " over an input file");
    }
}

}  // namespace shadelab
