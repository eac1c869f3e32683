// An exercise in the viewer (`shadelab view --exercise FILE.exercise.toml`): the student edits
// the exercise's start in the viewer as any scene; the target is the exercise's hidden state,
// rendered with the student's camera and image size (so orbiting shows both from the same side),
// and scored against the student's render by scoreImages (image/image_score.h, the page's score).
// Only when the exercise varies the camera itself does the target keep its own. No window code.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "shadelab/image/image_score.h"
#include "shadelab/render/renderer.h"
#include "shadelab/scene/exercise_file.h"
#include "shadelab/scene/scene_schema.h"
#include "shadelab/viewer/viewer_state.h"

namespace shadelab {

// What the viewer's image area shows in an exercise.
enum class ExerciseShow { Mine, Target, Difference };
inline constexpr std::array<NamedValue<ExerciseShow>, 3> kExerciseShowNames{{
    {"mine", ExerciseShow::Mine},
    {"target", ExerciseShow::Target},
    {"difference", ExerciseShow::Difference},
}};

class ViewerExercise {
public:
    // Loads the target's meshes. Throws the render arguments' Error(Usage) and the meshes'
    // errors as `shadelab render` reports them.
    explicit ViewerExercise(Exercise exercise);

    const Exercise& exercise() const { return exercise_; }
    // The render arguments the student starts from, then extra (the command line's own options,
    // which win): what ViewerState is made from.
    std::vector<std::string> startArguments(const std::vector<std::string>& extra) const;

    // Brings the target, the student's render and the score up to date with student (rendered
    // with renderer when student's revision or the target's view changed; nothing when neither
    // did). One exercise follows one student's state.
    void update(const ViewerState& student, Renderer& renderer);
    // As of the last update: the target, the student's render, their score and the difference
    // image (RGB, kDifferenceGain times |target - mine|; black where they agree).
    const Image& target() const { return target_; }
    const Image& mine() const { return mine_; }
    const Image& difference() const { return difference_; }
    const ImageScore& score() const { return score_; }
    // Counts every change of the images above, for the window's textures.
    std::uint64_t generation() const { return generation_; }

    // The score as JSON: imageScoreJson's keys plus "exercise" (its name), "showing"
    // (mine|target|difference), "revealed" and, once revealed, "hidden" (the target's values
    // of the varied options, as a fragment).
    std::string statusJson() const;

    ExerciseShow show = ExerciseShow::Mine;
    // The key t: mine, target, difference, mine again (flicking between two is how a difference
    // is seen best).
    void showNext() { show = static_cast<ExerciseShow>((static_cast<int>(show) + 1) % 3); }
    bool revealed = false;
    bool hintShown = false;

private:
    Exercise exercise_;
    ViewerState targetState_;  // the target's scene, its lights made explicit as the student's
    bool targetOwnCamera_ = false;
    std::string targetKey_;
    std::uint64_t mineRevision_ = ~std::uint64_t(0);
    Image target_, mine_, difference_;
    ImageScore score_;
    std::uint64_t generation_ = 0;
};

}  // namespace shadelab
