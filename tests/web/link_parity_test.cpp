// A shared link is one string whoever writes it: the C++ conversion (render_fragment.h: the
// viewer, the exercises, figures.json) and the page's state.js (run here under node) encode a
// value alike and read a fragment to the same render arguments.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/shell_cli_fixture.h"
#include "shadelab/scene/exercise_file.h"
#include "shadelab/scene/render_fragment.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// What state.js makes of the values and fragments: {"encoded": [encodePart(v)...], "args":
// [State.fromFragment(f).toArgs()...], "fragments": [State.fromFragment(f).toFragment()...]}.
json stateJs(const std::vector<std::string>& values, const std::vector<std::string>& fragments) {
    fs::path dir =
        fs::path(::testing::TempDir()) / ("shadelab_link_parity_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / "input.json") << json{{"values", values}, {"fragments", fragments}}.dump();
    std::ofstream(dir / "run.mjs")
        << "import {readFileSync} from 'node:fs';\n"
           "import {State, encodePart} from '" SHADELAB_SOURCE_DIR
           "/apps/web/page/state.js';\n"
           "const input = JSON.parse(readFileSync(process.argv[2], 'utf8'));\n"
           "console.log(JSON.stringify({encoded: input.values.map(encodePart),\n"
           "  args: input.fragments.map((f) => State.fromFragment(f).toArgs()),\n"
           "  fragments: input.fragments.map((f) => State.fromFragment(f).toFragment())}));\n";
    const char* node = fs::exists("/usr/bin/node") ? "/usr/bin/node" : "node";
    std::string command = std::string(node) + " '" + (dir / "run.mjs").string() + "' '" +
                          (dir / "input.json").string() + "' > '" + (dir / "out.json").string() +
                          "'";
    int status = std::system(command.c_str());
    std::string out = testing::slurp(dir / "out.json");
    fs::remove_all(dir);
    EXPECT_EQ(status, 0) << "node could not run apps/web/page/state.js (Debian's nodejs; "
                            "scripts/setup.sh installs it)";
    return out.empty() ? json::object() : json::parse(out);
}

// Joins "--name value" as renderArgsFromFragment writes "--name=value".
std::vector<std::string> joined(const std::vector<std::string>& args) {
    return renderArgsFromFragment(fragmentFromRenderArgs(args));
}

TEST(LinkParity, ThePageAndTheLibraryWriteAndReadTheSameLinks) {
    std::vector<std::string> values{
        "0.2,0.4,1",   "sphere:8:16",       "files/a b.obj", "position=-3,3,6 attenuation=0,0,0.25",
        "a&b=c#d%e+f", "\xC3\xA9t\xC3\xA9", "x~y*z'(q)!@",   "tab\there"};
    std::vector<std::string> fragments{"#shading=flat&mesh=sphere:8:16&ks=0.8",
                                       "srgb&light=type=directional%20direction=1,1,-1&ka=0.1",
                                       "scene=gallery/03_specular.toml&shininess=24.49"};
    // Every shipped exercise's start, target and solution too.
    for (const std::string& file : exerciseFiles(SHADELAB_SOURCE_DIR "/scenes/exercises")) {
        Exercise exercise = loadExerciseFile(file);
        fragments.push_back(exercise.start);
        fragments.push_back(exercise.target);
        fragments.push_back(fragmentFromRenderArgs(solutionArgs(exercise)));
    }
    json js = stateJs(values, fragments);
    ASSERT_TRUE(js.contains("encoded"));
    for (std::size_t i = 0; i < values.size(); ++i)
        EXPECT_EQ(js["encoded"][i], encodeFragmentValue(values[i])) << values[i];
    for (std::size_t i = 0; i < fragments.size(); ++i) {
        SCOPED_TRACE(fragments[i]);
        std::vector<std::string> args = js["args"][i].get<std::vector<std::string>>();
        EXPECT_EQ(joined(args), renderArgsFromFragment(fragments[i]));
        std::string bare = fragments[i][0] == '#' ? fragments[i].substr(1) : fragments[i];
        EXPECT_EQ(fragmentFromRenderArgs(args), bare);
        EXPECT_EQ(js["fragments"][i], "#" + bare);
    }
}

}  // namespace
}  // namespace shadelab
