// The viewer's panel (viewer_panel.h).
#include "viewer/viewer_panel.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "imgui.h"
#include "imgui_stdlib.h"
#include "shadelab/core/error.h"
#include "shadelab/image/png_io.h"
#include "shadelab/scene/parameter_table.h"
#include "shadelab/scene/scene_schema.h"

namespace shadelab {

namespace {

bool colourEdit(const char* label, Vec3& colour) {
    return ImGui::ColorEdit3(label, &colour.x, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR);
}

// The widget of a parameter, made from its row: a combo for a choice, a slider with the row's
// range and step for a number, a colour editor for a colour, a checkbox for on/off, a drag for a
// vector (by dragStep when the row has no step). A value that breaks the row's rule is not
// taken. Returns whether owner changed.
template <class Owner>
bool parameterWidget(const Parameter& parameter, Owner& owner, float dragStep = 0.01f) {
    ParamValue value = getParam(parameter, owner);
    std::string label(scriptName(parameter));
    const Slider& slider = parameter.slider;
    bool changed = false;
    switch (parameter.type) {
        case ParamType::Choice: {
            auto current = std::get<std::string_view>(value);
            if (ImGui::BeginCombo(label.c_str(), std::string(current).c_str())) {
                for (std::string_view choice : parameter.choices)
                    if (ImGui::Selectable(std::string(choice).c_str(), choice == current)) {
                        value = choice;
                        changed = true;
                    }
                ImGui::EndCombo();
            }
            break;
        }
        case ParamType::Number: {
            auto& v = std::get<float>(value);
            if (slider.max > slider.min)
                changed = ImGui::SliderFloat(label.c_str(), &v, slider.min, slider.max,
                                             slider.step >= 1 ? "%.0f" : "%.3f",
                                             slider.logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
            else
                changed = ImGui::DragFloat(label.c_str(), &v, dragStep);
            break;
        }
        case ParamType::WholeNumber: {
            if (!(slider.max > slider.min)) break;
            changed = ImGui::SliderInt(label.c_str(), &std::get<int>(value),
                                       static_cast<int>(slider.min), static_cast<int>(slider.max));
            break;
        }
        case ParamType::OnOff:
            changed = ImGui::Checkbox(label.c_str(), &std::get<bool>(value));
            break;
        case ParamType::Colour:
            changed = colourEdit(label.c_str(), std::get<Vec3>(value));
            break;
        case ParamType::ColourAlpha: {
            // The colour, then its opacity on a slider of its own (saved images are RGBA below 1).
            auto& v = std::get<ColourAlpha>(value);
            changed = colourEdit(label.c_str(), v.colour);
            changed |= ImGui::SliderFloat((label + " alpha").c_str(), &v.alpha, 0.0f, 1.0f, "%.3f");
            break;
        }
        case ParamType::Vector:
        case ParamType::Direction:
        case ParamType::Attenuation: {
            float step = slider.step > 0 ? slider.step : dragStep;
            changed = ImGui::DragFloat3(label.c_str(), &std::get<Vec3>(value).x, step, slider.min,
                                        slider.max, "%.3f");
            break;
        }
        case ParamType::Terms: {
            auto& terms = std::get<TermMask>(value);
            const std::pair<const char*, bool*> boxes[] = {{"ambient##term", &terms.ambient},
                                                           {"diffuse##term", &terms.diffuse},
                                                           {"specular##term", &terms.specular},
                                                           {"emission##term", &terms.emission}};
            for (const auto& [name, flag] : boxes) {
                if (flag != &terms.ambient) ImGui::SameLine();
                changed |= ImGui::Checkbox(name, flag);
            }
            break;
        }
        case ParamType::Size:
        case ParamType::Light:
        case ParamType::Path:
            break;  // the window's size is the image size; lights have their own section
    }
    if (!changed || !paramViolation(parameter, value).empty()) return false;
    setParam(parameter, owner, value);
    return true;
}

// The widgets of every viewer row of table whose owner is kind.
template <class Owner>
bool parameterWidgets(std::string_view table, Owner& owner, ParamOwner kind) {
    bool changed = false;
    for (const Parameter* parameter : parametersOfTable(table))
        if (parameter->viewer && !parameter->shorthand && parameter->type != ParamType::Light &&
            parameter->access.owner == kind)
            changed |= parameterWidget(*parameter, owner);
    return changed;
}

}  // namespace

void ViewerPanel::draw(int windowWidth, int windowHeight) {
    ImGui::SetNextWindowPos(ImVec2(static_cast<float>(windowWidth - kPanelWidth), 0));
    ImGui::SetNextWindowSize(
        ImVec2(static_cast<float>(kPanelWidth), static_cast<float>(windowHeight)));
    ImGui::Begin("Shadelab", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    ImGui::PushItemWidth(200);
    drawStatsSection();
    drawExerciseSection();
    drawFileSection();
    drawShadingSection();
    drawMaterialSection();
    drawLightsSection();
    drawViewSection();
    ImGui::PopItemWidth();
    ImGui::End();
    drawExplainWindow();
    // The widgets edit the state's fields directly: one count for all of this frame's edits.
    if (changed_) state_.touch();
    changed_ = false;
}

void ViewerPanel::drawExerciseSection() {
    if (!exercise_) return;
    if (!ImGui::CollapsingHeader("Exercise", ImGuiTreeNodeFlags_DefaultOpen)) return;
    const Exercise& e = exercise_->exercise();
    ImGui::TextWrapped("%s", e.title.c_str());
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.8f, 0.8f, 0.8f, 1.0f));
    ImGui::TextWrapped("%s", e.task.c_str());
    ImGui::PopStyleColor();
    const ImageScore& score = exercise_->score();
    // The page's figure: matching pixels as a percentage, floored (100.0 only when all match).
    double percent = std::floor(score.matching * 1000.0) / 10.0;
    ImVec4 colour = score.exact ? ImVec4(0.4f, 1.0f, 0.4f, 1.0f) : ImVec4(1.0f, 0.85f, 0.3f, 1.0f);
    ImGui::TextColored(colour, "score %.1f%% matching   mean %.2f   max %d%s", percent,
                       score.meanAbsolute, score.maxDifference, score.exact ? "   exact!" : "");
    int show = static_cast<int>(exercise_->show);
    ImGui::Text("image:");
    for (const auto& [name, value] : kExerciseShowNames) {
        ImGui::SameLine();
        ImGui::RadioButton(std::string(name).c_str(), &show, static_cast<int>(value));
    }
    exercise_->show = static_cast<ExerciseShow>(show);
    ImGui::SameLine();
    ImGui::TextDisabled("(key t)");
    // The target and the difference side by side, as thumbnails of the image's aspect.
    const Image& target = exercise_->target();
    if (targetTexture_ && target.width > 0) {
        float w = 0.5f * (static_cast<float>(kPanelWidth) - 28.0f);
        float h = w * static_cast<float>(target.height) / static_cast<float>(target.width);
        ImGui::Image(targetTexture_, ImVec2(w, h));
        if (differenceTexture_) {
            ImGui::SameLine();
            ImGui::Image(differenceTexture_, ImVec2(w, h));
        }
        ImGui::TextDisabled("target%*sdifference (x%d)", static_cast<int>(w / 7.0f) - 5, "",
                            kDifferenceGain);
    }
    if (!e.hint.empty()) {
        if (ImGui::SmallButton("Hint")) exercise_->hintShown = true;
        ImGui::SameLine();
    }
    if (ImGui::SmallButton("Reveal")) exercise_->revealed = true;
    if (exercise_->hintShown && !e.hint.empty()) ImGui::TextWrapped("Hint: %s", e.hint.c_str());
    if (exercise_->revealed) {
        ImGui::TextColored(ImVec4(0.6f, 0.9f, 1.0f, 1.0f), "hidden: %s", hiddenFragment(e).c_str());
        ImGui::TextWrapped("%s", e.reveal.c_str());
    }
}

void ViewerPanel::drawExplainWindow() {
    const PixelExplanation* e = state_.explanation();
    if (!e) {
        placedForPixel_ = -1;
        return;
    }
    long long key = static_cast<long long>(e->y) * (1LL << 31) + e->x;
    if (key != placedForPixel_) {
        // A new pixel: the window goes to the half of the image away from it.
        float margin = 8, w = static_cast<float>(state_.imageWidth());
        float h = static_cast<float>(state_.imageHeight());
        float height = std::max(120.0f, 0.42f * h);
        float top = static_cast<float>(e->y) < 0.5f * h ? h - height - margin : margin;
        ImGui::SetNextWindowPos(ImVec2(margin, std::max(0.0f, top)), ImGuiCond_Always);
        ImGui::SetNextWindowSize(ImVec2(std::max(200.0f, w - 2 * margin), height),
                                 ImGuiCond_Always);
        placedForPixel_ = key;
    }
    std::string title = "Pixel " + std::to_string(e->x) + ", " + std::to_string(e->y) +
                        "  (click another pixel; drag to orbit)###explain";
    bool open = true;
    ImGui::SetNextWindowBgAlpha(0.85f);
    if (ImGui::Begin(title.c_str(), &open,
                     ImGuiWindowFlags_HorizontalScrollbar | ImGuiWindowFlags_NoCollapse)) {
        if (ImGui::SmallButton("Copy as JSON"))
            ImGui::SetClipboardText(state_.explanationJson().c_str());
        ImGui::SameLine();
        ImGui::TextDisabled("arrows: N normal, L to light, R reflected, H half, V to viewer");
        ImGui::Separator();
        std::string text = state_.explanationText();
        ImGui::TextUnformatted(text.c_str(), text.c_str() + text.size());
    }
    ImGui::End();
    if (!open) state_.clearExplanation();
}

void ViewerPanel::drawStatsSection() {
    ImGui::Text("render %.1f ms   window %.1f ms   %.0f fps", times_.renderMs + times_.overlayMs,
                times_.uploadMs + times_.windowMs, times_.framesPerSecond());
    ImGui::Text("%llu triangles   %dx%d%s", static_cast<unsigned long long>(times_.triangles),
                times_.renderedWidth, times_.renderedHeight,
                times_.renderedWidth < state_.imageWidth() ? " (dragging: half size)" : "");
    if (!state_.status.empty()) {
        ImVec4 colour =
            state_.statusIsError ? ImVec4(1.0f, 0.35f, 0.3f, 1.0f) : ImVec4(0.6f, 0.9f, 0.6f, 1.0f);
        ImGui::PushStyleColor(ImGuiCol_Text, colour);
        ImGui::TextWrapped("%s", state_.status.c_str());
        ImGui::PopStyleColor();
    }
}

void ViewerPanel::drawFileSection() {
    if (!ImGui::CollapsingHeader("File", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ImGui::InputTextWithHint("##open", "mesh or scene file", &openPath_);
    ImGui::SameLine();
    if (ImGui::Button("Open")) openFile_(openPath_);
    ImGui::InputText("##scene", &scenePath_);
    ImGui::SameLine();
    if (ImGui::Button("Save scene")) {
        try {
            state_.saveScene(scenePath_);
            state_.status = "saved " + scenePath_;
            state_.statusIsError = false;
        } catch (const Error& e) {
            state_.status = e.what();
            state_.statusIsError = true;
        }
    }
    ImGui::InputText("##png", &screenshotPath_);
    ImGui::SameLine();
    if (ImGui::Button("Save PNG")) {
        try {
            writePng(state_.render(renderer_), screenshotPath_);
            state_.status = "saved " + screenshotPath_ + " (the full-size render)";
            state_.statusIsError = false;
        } catch (const Error& e) {
            state_.status = e.what();
            state_.statusIsError = true;
        }
    }
}

void ViewerPanel::drawShadingSection() {
    if (!ImGui::CollapsingHeader("Shading", ImGuiTreeNodeFlags_DefaultOpen)) return;
    changed_ |= parameterWidgets("render", state_.scene, ParamOwner::Scene);
    RenderOptions& o = state_.scene.options;
    ImGui::Text("alone:");
    const char* alone[] = {"ambient##alone", "diffuse##alone", "specular##alone", "all"};
    for (int i = 0; i < 4; ++i) {
        ImGui::SameLine();
        if (ImGui::SmallButton(alone[i])) {
            bool all = i == 3;
            o.terms = TermMask{o.terms.emission, all || i == 0, all || i == 1, all || i == 2};
            changed_ = true;
        }
    }
}

void ViewerPanel::drawMaterialSection() {
    if (!ImGui::CollapsingHeader("Material", ImGuiTreeNodeFlags_DefaultOpen)) return;
    if (state_.scene.objects.empty()) {
        ImGui::TextDisabled("no object: open a mesh or a scene");
        return;
    }
    if (state_.scene.objects.size() > 1) {
        int selected = static_cast<int>(state_.selectedObject);
        if (ImGui::SliderInt("object", &selected, 0,
                             static_cast<int>(state_.scene.objects.size()) - 1))
            state_.selectedObject = static_cast<std::size_t>(selected);
    }
    state_.selectedObject = std::min(state_.selectedObject, state_.scene.objects.size() - 1);
    Material& m = state_.scene.objects[state_.selectedObject].material;
    changed_ |= parameterWidgets("material", m, ParamOwner::Material);
    changed_ |= parameterWidgets("", state_.scene, ParamOwner::Scene);  // ambient
}

void ViewerPanel::drawLightsSection() {
    if (!ImGui::CollapsingHeader("Lights", ImGuiTreeNodeFlags_DefaultOpen)) return;
    std::vector<Light>& lights = state_.scene.lights;
    if (ImGui::SmallButton("+ point")) state_.addLight(LightKind::Point);
    ImGui::SameLine();
    if (ImGui::SmallButton("+ directional")) state_.addLight(LightKind::Directional);
    ImGui::SameLine();
    if (ImGui::SmallButton("+ spot")) state_.addLight(LightKind::Spot);
    if (lights.empty()) ImGui::TextDisabled("none: the renderer adds one near the camera");
    // Left drag on the image: orbit (or the light whose marker is under the mouse), or
    // always one light (for a light without a marker on screen).
    std::string current = leftDragsLight_ < 0 ? std::string("orbit / marker")
                                              : "light " + std::to_string(leftDragsLight_);
    if (leftDragsLight_ >= static_cast<int>(lights.size())) leftDragsLight_ = -1;
    if (ImGui::BeginCombo("left drag", current.c_str())) {
        if (ImGui::Selectable("orbit / marker", leftDragsLight_ < 0)) leftDragsLight_ = -1;
        for (std::size_t i = 0; i < lights.size(); ++i) {
            std::string label = "light " + std::to_string(i);
            if (ImGui::Selectable(label.c_str(), leftDragsLight_ == static_cast<int>(i)))
                leftDragsLight_ = static_cast<int>(i);
        }
        ImGui::EndCombo();
    }
    int remove = -1;
    for (std::size_t i = 0; i < lights.size(); ++i) {
        Light& light = lights[i];
        ImGui::PushID(static_cast<int>(i));
        std::string title = "light " + std::to_string(i) + " (" +
                            std::string(nameOf(kLightKindNames, light.kind)) + ")";
        if (ImGui::TreeNodeEx(title.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
            // The keys its kind uses; positions drag by a hundredth of the scene's size.
            float positionStep = state_.sceneRadius() * 0.01f;
            for (const Parameter* parameter : parametersOfTable("light"))
                if (!parameter->shorthand && lightKindUsesKey(light.kind, parameter->key))
                    changed_ |= parameterWidget(
                        *parameter, light, parameter->key == "position" ? positionStep : 0.01f);
            if (ImGui::SmallButton("remove")) remove = static_cast<int>(i);
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
    if (remove >= 0) state_.removeLight(static_cast<std::size_t>(remove));
}

void ViewerPanel::drawViewSection() {
    if (!ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) return;
    OverlayFlags& o = state_.overlays;
    changed_ |= ImGui::Checkbox("wireframe", &o.wireframe);
    ImGui::SameLine();
    changed_ |= ImGui::Checkbox("light markers", &o.lightMarkers);
    changed_ |= ImGui::Checkbox("face normals", &o.faceNormals);
    ImGui::SameLine();
    changed_ |= ImGui::Checkbox("vertex normals", &o.vertexNormals);
    changed_ |= parameterWidgets("output", state_.scene, ParamOwner::Scene);
    changed_ |= ImGui::SliderFloat("fov (deg)", &state_.orbit.fovYDeg, 5.0f, 120.0f, "%.0f");
    if (ImGui::Button("Reframe (r)")) state_.reframe();
    ImGui::TextWrapped(
        "Left drag: orbit, or move the light under the mouse. Right / middle / shift-drag: "
        "pan. Wheel: zoom. Keys: r reframe, w wireframe, f n normals, l markers, 1 2 3 "
        "shading. Click a pixel (no drag): its illumination, term by term, and the vectors "
        "N, L, R, H, V drawn at the point. Drop a mesh or a .toml scene on the window.");
}

}  // namespace shadelab
