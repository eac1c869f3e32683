// The URL fragment <-> render arguments (render_fragment.h): the link a teacher shares must
// restore exactly the options it was made from.
#include "shadelab/scene/render_fragment.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "shadelab/core/error.h"
#include "shadelab/scene/render_arguments.h"

namespace shadelab {
namespace {

using Args = std::vector<std::string>;

std::string usageMessage(const std::string& fragment) {
    try {
        renderArgsFromFragment(fragment);
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Usage);
        return e.what();
    }
    return "(no error)";
}

TEST(RenderFragment, TheIssuesExampleGivesTheRenderArgumentsInOrder) {
    EXPECT_EQ(renderArgsFromFragment("#shading=flat&mesh=sphere:8:16&ks=0.8"),
              (Args{"--shading=flat", "sphere:8:16", "--ks=0.8"}));
    EXPECT_EQ(fragmentFromRenderArgs({"--shading=flat", "sphere:8:16", "--ks=0.8"}),
              "shading=flat&mesh=sphere:8:16&ks=0.8");
    EXPECT_TRUE(renderArgsFromFragment("").empty());
    EXPECT_TRUE(renderArgsFromFragment("#").empty());
}

TEST(RenderFragment, ALightsTextIsEncodedAndRepeatedNamesKeepTheirOrder) {
    Args args{"cube",
              "--light=position=1,2,3 attenuation=0,0,0.25",
              "--light=type=directional",
              "--srgb",
              "--background=0.1,0.2,0.3,0.5",
              "--scene=files/a b.toml"};
    std::string fragment = fragmentFromRenderArgs(args);
    EXPECT_EQ(fragment,
              "mesh=cube&light=position=1,2,3%20attenuation=0,0,0.25&light=type=directional"
              "&srgb&background=0.1,0.2,0.3,0.5&scene=files/a%20b.toml");
    EXPECT_EQ(renderArgsFromFragment(fragment), args);
    EXPECT_EQ(fragmentFromRenderArgs(renderArgsFromFragment("#" + fragment)), fragment);
}

TEST(RenderFragment, EverySpecialCharacterRoundTrips) {
    std::string awkward = "a&b=c#d%e+f g\tu\xC3\xA9";
    EXPECT_EQ(encodeFragmentValue(awkward), "a%26b=c%23d%25e%2Bf%20g%09u%C3%A9");
    EXPECT_EQ(decodeFragmentValue(encodeFragmentValue(awkward)), awkward);
    // Lower-case hex is read too, and '+' is a plus, not a space.
    EXPECT_EQ(decodeFragmentValue("%3d+"), "=+");
    Args args{"--scene=" + awkward};
    EXPECT_EQ(renderArgsFromFragment(fragmentFromRenderArgs(args)), args);
}

TEST(RenderFragment, ASeparateValueIsJoinedToItsFlag) {
    EXPECT_EQ(fragmentFromRenderArgs({"--ks", "0.8", "--srgb", "--azimuth", "-30", "bunny.obj"}),
              "ks=0.8&srgb&azimuth=-30&mesh=bunny.obj");
    EXPECT_EQ(fragmentFromRenderArgs({"--scene", "s.toml"}), "scene=s.toml");
    // "--" ends the options: what follows is the MESH, however it looks.
    EXPECT_EQ(fragmentFromRenderArgs({"--ks=1", "--", "--x.obj"}), "ks=1&mesh=--x.obj");
    EXPECT_EQ(fragmentFromRenderArgs({"--", "a.obj"}), "mesh=a.obj");
}

TEST(RenderFragment, TheArgumentsParseAsTheCommandLineWould) {
    RenderCommand command = parseRenderArgs(
        renderArgsFromFragment("#mesh=sphere:8:16&shading=flat&ks=0.8&light=position=1,2,3"),
        RenderCommandKind::Library);
    EXPECT_EQ(command.scene.options.shading, ShadingMode::Flat);
    ASSERT_EQ(command.scene.objects.size(), 1u);
    EXPECT_EQ(command.scene.objects[0].mesh, "sphere:8:16");
    EXPECT_FLOAT_EQ(command.scene.objects[0].material.ks, 0.8f);
    ASSERT_EQ(command.scene.lights.size(), 1u);
    EXPECT_FLOAT_EQ(command.scene.lights[0].position.y, 2.0f);
}

TEST(RenderFragment, BadFragmentsAreRefusedWithTheReason) {
    EXPECT_EQ(usageMessage("ks=%G1"), "link: '%' must be followed by two hex digits in '%G1'");
    EXPECT_EQ(usageMessage("ks=0.5%2"), "link: '%' must be followed by two hex digits in '0.5%2'");
    EXPECT_EQ(usageMessage("=1"), "link: an option with no name in '=1'");
    EXPECT_EQ(usageMessage("ks&shading=flat"), "link: 'ks' needs a value: ks=VALUE");
    EXPECT_EQ(usageMessage("mesh=-o"), "link: mesh '-o' starts with '-'");
    // Empty parts are nothing to complain about (a trailing '&' left by hand).
    EXPECT_EQ(renderArgsFromFragment("ks=1&&srgb&"), (Args{"--ks=1", "--srgb"}));
    try {
        fragmentFromRenderArgs({"-o", "x.png"});
        ADD_FAILURE() << "-o was accepted";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "link: '-o' has no place in a link (give options as --name=value)");
    }
}

}  // namespace
}  // namespace shadelab
