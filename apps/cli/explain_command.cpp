// `shadelab explain`: the render command line (parseRenderArgs, so every render option and
// --scene work) plus --pixel X,Y and --json, printing the pixel's explanation.
#include "cli/explain_command.h"

#include <cstdio>
#include <iostream>
#include <optional>

#include "shadelab/core/error.h"
#include "shadelab/core/text_parse.h"
#include "shadelab/explain/pixel_explain.h"
#include "shadelab/mesh/mesh_contents.h"
#include "shadelab/render/renderer.h"
#include "shadelab/scene/render_arguments.h"

namespace shadelab {
namespace {

constexpr const char* kExplainHelp =
    "usage: shadelab explain [MESH] [--scene FILE.toml] [render options] --pixel X,Y [--json]\n"
    "Explains pixel X,Y (0,0 the top-left pixel) of the image 'shadelab render' makes with the\n"
    "same options: the surface point seen there, its position and normal as the shading method\n"
    "interpolates them, each light's L, R (or H), V, N.L, R.V, f_att and distance, and each term\n"
    "of I = E + I_a k_a O_d + sum f_att (I_d k_d O_d (N.L) + I_s k_s O_s (R.V)^n) per channel,\n"
    "adding up to the pixel's value before clamping, sRGB encoding and rounding, and the 8-bit\n"
    "value written. With --ssaa every sample of the pixel is listed; the centre one is explained.\n"
    "  --pixel X,Y   the pixel to explain (required)\n"
    "  --json        the same as one JSON object (docs/explain.md lists its keys)\n"
    "Every option of 'shadelab render' applies (see 'shadelab render --help'), but explain\n"
    "writes no image: -o, --stats and --show-tjunctions are refused.\n"
    "Exit codes as render's: 2 usage (a pixel outside the image, a missing --pixel), 3 input,\n"
    "5 limit.\n";

// "X,Y": two integers.
std::pair<int, int> parsePixel(const std::string& text) {
    const std::vector<std::string_view> parts = splitList(text, ',');
    auto integer = [&](std::string_view part) -> std::optional<int> {
        if (part.empty() || part.size() > 9) return std::nullopt;
        int value = 0;
        std::size_t i = part[0] == '-' ? 1 : 0;
        if (i == part.size()) return std::nullopt;
        for (; i < part.size(); ++i) {
            if (part[i] < '0' || part[i] > '9') return std::nullopt;
            value = value * 10 + (part[i] - '0');
        }
        return part[0] == '-' ? -value : value;
    };
    if (parts.size() == 2)
        if (auto x = integer(parts[0]))
            if (auto y = integer(parts[1])) return {*x, *y};
    throw Error(
        ErrorKind::Usage,
        "--pixel: expected X,Y (two integers, the column and row from the top left), got '" + text +
            "'");
}

}  // namespace

int runExplainCommand(const std::vector<std::string>& args) {
    std::vector<std::string> renderArgs;
    std::optional<std::pair<int, int>> pixel;
    bool json = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--help" || a == "-h") {
            std::cout << kExplainHelp;
            return 0;
        }
        if (a == "--json") {
            json = true;
        } else if (a == "--pixel" || a.rfind("--pixel=", 0) == 0) {
            std::string value;
            if (a == "--pixel") {
                if (i + 1 >= args.size())
                    throw Error(ErrorKind::Usage, "--pixel: missing value (expected X,Y)");
                value = args[++i];
            } else {
                value = a.substr(8);
            }
            pixel = parsePixel(value);
        } else if (a == "-o" || a == "--output" || a.rfind("--output=", 0) == 0 || a == "--stats" ||
                   a == "--show-tjunctions" || a == "--frames" || a == "--script") {
            throw Error(ErrorKind::Usage,
                        a + ": explain writes no image and prints no counters (it prints the "
                            "pixel's explanation; 'shadelab render' writes the image)");
        } else {
            renderArgs.push_back(a);
        }
    }
    // The options (and the size they give) are checked before the pixel is asked for.
    RenderCommand command = parseRenderArgs(renderArgs, RenderCommandKind::Library);
    const RenderOptions& options = command.scene.options;
    if (!pixel)
        throw Error(ErrorKind::Usage, "explain: --pixel X,Y is required (the image is " +
                                          std::to_string(options.width) + "x" +
                                          std::to_string(options.height) + ")");
    // Before any mesh is loaded: a pixel outside the image is a usage error.
    if (pixel->first < 0 || pixel->second < 0 || pixel->first >= options.width ||
        pixel->second >= options.height)
        throw Error(ErrorKind::Usage, "--pixel " + std::to_string(pixel->first) + "," +
                                          std::to_string(pixel->second) + " is outside the " +
                                          std::to_string(options.width) + "x" +
                                          std::to_string(options.height) + " image (x 0.." +
                                          std::to_string(options.width - 1) + ", y 0.." +
                                          std::to_string(options.height - 1) + ")");
    std::vector<TriangleMesh> meshes = loadSceneMeshes(command.scene);
    for (const std::string& warning : meshWarnings(meshes))
        std::fprintf(stderr, "warning: %s\n", warning.c_str());
    const PixelExplanation e = explainPixel(command.scene, meshes, pixel->first, pixel->second);
    if (json)
        std::cout << explanationJson(e) << "\n";
    else
        std::cout << explanationText(e);
    return 0;
}

}  // namespace shadelab
