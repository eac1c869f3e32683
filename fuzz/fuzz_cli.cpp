// libFuzzer target: the `shadelab render` / `shadelab bench` command line parser. The input is
// the arguments, one per line, optionally after a first line "render" or "bench". Inputs that
// name a scene file are skipped: the target must not read files, and the scene file has its
// own target (fuzz_scene). A refused command line must be a usage error or a limit, in one line;
// an accepted one must give a Scene within every rule.
#include <string>
#include <vector>

#include "cli/render_options.h"
#include "fuzz_support.h"
#include "scene_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace shadelab;
    std::string_view text = fuzz::asText(data, size);
    std::vector<std::string> args;
    while (!text.empty()) {
        std::size_t newline = text.find('\n');
        args.emplace_back(text.substr(0, newline));
        text.remove_prefix(newline == std::string_view::npos ? text.size() : newline + 1);
    }
    bool bench = false;
    if (!args.empty() && (args.front() == "render" || args.front() == "bench")) {
        bench = args.front() == "bench";
        args.erase(args.begin());
    }
    for (const std::string& arg : args)
        if (arg.rfind("--scene", 0) == 0) return 0;

    RenderCommand command;
    try {
        command = parseRenderArgs(args, bench);
    } catch (const Error& e) {
        std::string message = e.what();
        fuzz::require(e.kind() == ErrorKind::Usage || e.kind() == ErrorKind::Limit,
                      "a command-line error that is neither usage nor limit");
        fuzz::require(!message.empty(), "an empty error message");
        fuzz::require(message.find('\n') == std::string::npos, "an error of several lines");
        return 0;
    }
    if (command.help) return 0;
    fuzz::checkScene(command.scene);
    fuzz::require(!command.scene.objects.empty(), "no objects");
    fuzz::require(bench || !command.outputPath.empty(), "render without an output");
    fuzz::require(command.benchFrames >= 1 && command.benchFrames <= kMaxBenchFrames, "frames");
    return 0;
}
