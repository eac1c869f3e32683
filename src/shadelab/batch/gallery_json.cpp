// The gallery's figures as JSON (see gallery_json.h).
#include "shadelab/batch/gallery_json.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "shadelab/batch/contact_sheet.h"
#include "shadelab/batch/gallery_figures.h"
#include "shadelab/batch/sweep.h"
#include "shadelab/core/error.h"
#include "shadelab/core/text_parse.h"
#include "shadelab/mesh/primitives.h"
#include "shadelab/scene/parameter_table.h"
#include "shadelab/scene/render_arguments.h"
#include "shadelab/scene/render_fragment.h"

namespace fs = std::filesystem;

namespace shadelab {

namespace {

using nlohmann::json;

// A path as the page names it: under the scenes folder, relative to it with the prefix; else
// as written (external).
struct PathNamer {
    fs::path dir;
    std::string prefix;

    bool inside(const std::string& path) const {
        fs::path relative = fs::path(path).lexically_normal().lexically_relative(dir);
        return !relative.empty() && *relative.begin() != "..";
    }
    std::string name(const std::string& path) const {
        if (!inside(path)) return path;
        return prefix + fs::path(path).lexically_normal().lexically_relative(dir).generic_string();
    }
};

std::vector<std::string> renamedArgs(const std::vector<std::string>& args, const PathNamer& paths) {
    std::vector<std::string> out;
    for (const std::string& arg : args) {
        if (arg.rfind("--scene=", 0) == 0) {
            out.push_back("--scene=" + paths.name(arg.substr(8)));
        } else if (!arg.empty() && arg[0] != '-' && !namesPrimitive(arg)) {
            out.push_back(paths.name(arg));
        } else {
            out.push_back(arg);
        }
    }
    return out;
}

// {"option", "min", "max", "logarithmic"} when every value of the axis sets one number option,
// the same one: the page's slider is then free between the panels' values.
json continuousAxis(const SweepAxis& axis) {
    if (axis.values.size() < 2) return nullptr;
    std::string key;
    double low = 0, high = 0;
    for (std::size_t i = 0; i < axis.values.size(); ++i) {
        const SweepValue& value = axis.values[i];
        if (value.options.size() != 1) return nullptr;
        const auto& [option, text] = value.options[0];
        // The value as written ("0.4"), not its float (0.4000000059604645), for the page.
        std::optional<double> number;
        if (parseFloat(text)) number = std::strtod(text.c_str(), nullptr);
        if (!number || (i > 0 && option != key)) return nullptr;
        key = option;
        low = i == 0 ? *number : std::min(low, *number);
        high = i == 0 ? *number : std::max(high, *number);
    }
    const Parameter* parameter = findParameterByFlag("--" + key);
    if (!parameter || parameter->type != ParamType::Number) return nullptr;
    return {{"option", key},
            {"min", low},
            {"max", high},
            {"logarithmic", parameter->slider.logarithmic && low > 0}};
}

json figureJson(const std::string& name, const PathNamer& paths) {
    std::string path = (paths.dir / (name + ".sheet.toml")).string();
    Sweep sweep = loadSweep(path);
    SheetSpec spec = readSheet(sweep);
    SweepJobs jobs(sweep);
    json figure{{"name", name},
                {"title", spec.title},
                {"caption", spec.caption},
                {"scene", nullptr},
                {"special", nullptr}};
    std::string special = gallerySpecialPanels(name);
    if (!special.empty()) figure["special"] = special;
    std::vector<std::string> files, external;
    auto addFile = [&](const std::string& file) {
        std::vector<std::string>& list = paths.inside(file) ? files : external;
        std::string named = paths.name(file);
        if (std::find(list.begin(), list.end(), named) == list.end()) list.push_back(named);
    };
    for (const std::string& arg : sweep.baseArgs)
        if (arg.rfind("--scene=", 0) == 0) {
            figure["scene"] = paths.name(arg.substr(8));
            addFile(arg.substr(8));
        }
    json axes = json::array();
    for (const SweepAxis& axis : sweep.axes) {
        json values = json::array();
        for (const SweepValue& value : axis.values) {
            json options = json::array();
            for (const auto& [key, text] : value.options) options.push_back({key, text});
            values.push_back({{"text", value.text}, {"label", value.label}, {"options", options}});
        }
        axes.push_back(
            {{"name", axis.name}, {"values", values}, {"continuous", continuousAxis(axis)}});
    }
    figure["axes"] = axes;
    json panels = json::array();
    for (std::size_t i = 0; i < jobs.size(); ++i) {
        BatchJob job = jobs.job(i);
        if (!job.error.empty()) throw Error(ErrorKind::Input, job.error);
        std::vector<std::size_t> at = sweepCoordinates(sweep, i);
        std::string label;
        for (std::size_t a = 0; a < at.size(); ++a) {
            const SweepAxis& axis = sweep.axes[a];
            if (axis.values.size() < 2) continue;
            label += (label.empty() ? "" : ", ") + defaultValueLabel(axis, axis.values[at[a]]);
        }
        // The meshes the panel loads, as parseRenderArgs resolves them.
        try {
            for (const SceneObject& object :
                 parseRenderArgs(job.args, RenderCommandKind::Library).scene.objects)
                if (!namesPrimitive(object.mesh)) addFile(object.mesh);
        } catch (const Error& e) {
            throw Error(e.kind(), job.source + ": " + e.what());
        }
        std::vector<std::string> args = renamedArgs(job.args, paths);
        panels.push_back({{"at", at},
                          {"label", label},
                          {"args", args},
                          {"fragment", fragmentFromRenderArgs(args)}});
    }
    figure["panels"] = panels;
    figure["files"] = files;
    figure["external"] = external;
    return figure;
}

}  // namespace

std::string gallerySpecialPanels(const std::string& name) {
    if (name == "09_mach_bands")
        return "the plot of the real and the perceived intensity along the middle row";
    if (name == "10_interpolation")
        return "the facing plane and the difference images of the two interpolations";
    if (name == "11_tjunction")
        return "the zoom on the T-junction, the edges and the repaired mesh";
    if (name == "12_vertex_normals")
        return "the subdivided sheet, the cube with a crease angle, the irregular cap and its "
               "normal-error maps";
    return "";
}

std::string galleryFiguresJson(const std::string& scenesDir, const std::string& pathPrefix) {
    PathNamer paths{fs::path(scenesDir).lexically_normal(), pathPrefix};
    json figures = json::array();
    for (const FigureSpec& spec : galleryFigures(scenesDir))
        figures.push_back(figureJson(spec.name, paths));
    return json{{"figures", figures}}.dump(1, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace shadelab
