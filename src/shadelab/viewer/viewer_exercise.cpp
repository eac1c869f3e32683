// An exercise in the viewer (viewer_exercise.h).
#include "shadelab/viewer/viewer_exercise.h"

#include <algorithm>
#include <cstring>

#include "shadelab/scene/parameter_table.h"
#include "shadelab/scene/render_arguments.h"

namespace shadelab {
namespace {

ViewerState targetStateOf(const Exercise& exercise) {
    RenderCommand command = parseRenderArgs(targetArgs(exercise), RenderCommandKind::Library);
    std::vector<TriangleMesh> meshes = loadSceneMeshes(command.scene);
    return ViewerState(std::move(command.scene), std::move(meshes));
}

// Whether the exercise asks for a camera setting: then the target keeps its own view.
bool variesTheCamera(const Exercise& exercise) {
    for (const std::string& name : exercise.vary)
        for (const Parameter& parameter : parameterTable())
            if (parameter.table == "camera" && parameter.flag == "--" + name) return true;
    return false;
}

Image rgbOf(const std::vector<std::uint8_t>& rgba, int width, int height) {
    Image image(width, height);
    if (rgba.size() != static_cast<std::size_t>(width) * height * 4) return image;
    for (std::size_t i = 0, n = static_cast<std::size_t>(width) * height; i < n; ++i)
        std::memcpy(&image.pixels[i * 3], &rgba[i * 4], 3);
    return image;
}

}  // namespace

ViewerExercise::ViewerExercise(Exercise exercise)
    : exercise_(std::move(exercise)),
      targetState_(targetStateOf(exercise_)),
      targetOwnCamera_(variesTheCamera(exercise_)) {}

std::vector<std::string> ViewerExercise::startArguments(
    const std::vector<std::string>& extra) const {
    std::vector<std::string> args = startArgs(exercise_);
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
}

void ViewerExercise::update(const ViewerState& student, Renderer& renderer) {
    // The target's view: the student's camera and size, unless the exercise varies the camera.
    if (!targetOwnCamera_) {
        targetState_.orbit = student.orbit;
    }
    if (targetState_.imageWidth() != student.imageWidth() ||
        targetState_.imageHeight() != student.imageHeight())
        targetState_.setImageSize(student.imageWidth(), student.imageHeight());
    Scene targetScene = targetState_.toScene();
    std::string key(reinterpret_cast<const char*>(&*targetScene.camera), sizeof(Camera));
    key += std::to_string(targetScene.fovYDeg) + "/" + std::to_string(targetScene.options.width) +
           "x" + std::to_string(targetScene.options.height);
    bool changed = false;
    if (key != targetKey_) {
        target_ = renderer.render(targetScene, targetState_.meshes);
        targetKey_ = std::move(key);
        changed = true;
    }
    if (student.revision() != mineRevision_) {
        mine_ = student.render(renderer);
        mineRevision_ = student.revision();
        changed = true;
    }
    if (!changed) return;
    score_ = scoreImages(target_, mine_);
    difference_ = rgbOf(score_.difference, target_.width, target_.height);
    ++generation_;
}

std::string ViewerExercise::statusJson() const {
    std::string json = imageScoreJson(score_);
    // imageScoreJson is one object: add the viewer's keys before its closing brace.
    std::string extra = ",\"exercise\":\"" + exercise_.name + "\",\"showing\":\"" +
                        std::string(nameOf(kExerciseShowNames, show)) +
                        "\",\"revealed\":" + (revealed ? "true" : "false");
    if (revealed) {
        std::string hidden;
        for (char c : hiddenFragment(exercise_)) {
            if (c == '"' || c == '\\') hidden += '\\';
            hidden += c;
        }
        extra += ",\"hidden\":\"" + hidden + "\"";
    }
    json.insert(json.rfind('}'), extra);
    return json;
}

}  // namespace shadelab
