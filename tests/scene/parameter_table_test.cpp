// The parameter table's rows and their values; the walk through every front end is in
// tests/cli/parameter_walk_test.cpp.
#include "shadelab/scene/parameter_table.h"

#include <gtest/gtest.h>

#include <set>

#include "shadelab/core/error.h"
#include "shadelab/scene/light_settings.h"

namespace shadelab {
namespace {

bool isWalked(const Parameter& parameter) { return parameter.type != ParamType::Light; }

TEST(ParameterTable, EveryRowIsComplete) {
    std::set<std::string> keys, flags;
    for (const Parameter& parameter : parameterTable()) {
        std::string key = std::string(parameter.table) + "." + std::string(parameter.key);
        EXPECT_TRUE(keys.insert(key).second) << key << " twice";
        if (!parameter.flag.empty()) {
            EXPECT_EQ(parameter.flag.rfind("--", 0), 0u) << key;
            EXPECT_TRUE(flags.insert(std::string(parameter.flag)).second) << parameter.flag;
            EXPECT_FALSE(parameter.hint.empty()) << key;
        }
        EXPECT_FALSE(parameter.help.empty()) << key;
        EXPECT_EQ(parameter.type == ParamType::Choice, !parameter.choices.empty()) << key;
        EXPECT_EQ(findParameter(parameter.table, parameter.key), &parameter);
        if (!parameter.flag.empty()) {
            EXPECT_EQ(findParameterByFlag(parameter.flag), &parameter);
        }
        // A value a default owner holds obeys its own rule.
        if (isWalked(parameter)) {
            EXPECT_EQ(paramViolation(parameter, defaultParamValue(parameter)), "") << key;
        }
        if (parameter.slider.max > parameter.slider.min && parameter.type == ParamType::Number) {
            EXPECT_EQ(ruleViolation(parameter.slider.min, parameter.rule), "") << key;
            EXPECT_EQ(ruleViolation(parameter.slider.max, parameter.rule), "") << key;
        }
    }
}

TEST(ParameterTable, TextValuesBreakingTheRuleAreRefusedWithTheRule) {
    const Parameter& crease = *findParameter("render", "crease");
    ParsedValue parsed = parseParamValue(crease, "200");
    EXPECT_FALSE(parsed.value);
    EXPECT_EQ(parsed.problem, "must be from 0 to 180, got '200'");
    ParsedValue size = parseParamValue(*findParameter("output", "size"), "20000x10");
    EXPECT_EQ(size.kind, ErrorKind::Limit);
    EXPECT_EQ(size.problem, "20000x10 is over the limit of 16384 pixels per side");
    EXPECT_EQ(parseParamValue(*findParameter("render", "shading"), "gourad").problem,
              "expected flat, gouraud or phong, got 'gourad' (did you mean 'gouraud'?)");
}

TEST(LightSettings, FormattedLightReadsBackToTheSameLight) {
    Light light;
    light.kind = LightKind::Spot;
    light.position = {1, 2, 3};
    light.direction = {0, -1, 0.5f};
    light.diffuse = {0.25f, 0.5f, 1};
    light.spotCutoffDeg = 12.5f;
    std::string text = formatLight(light);
    EXPECT_EQ(text.find("intensity"), std::string::npos) << text;
    std::string problem;
    std::vector<LightSetting> settings;
    for (const LightItem& item : splitLightText(text, problem)) {
        const Parameter* parameter = findParameter("light", item.key);
        settings.push_back({parameter, *parseParamValue(*parameter, item.text).value});
    }
    EXPECT_EQ(problem, "");
    Light read;
    EXPECT_FALSE(buildLight(settings, read));
    EXPECT_EQ(formatLight(read), text);
    EXPECT_EQ(read.position, light.position);
    EXPECT_EQ(read.direction, light.direction);
    EXPECT_EQ(read.diffuse, light.diffuse);
    EXPECT_EQ(read.spotCutoffDeg, light.spotCutoffDeg);
}

}  // namespace
}  // namespace shadelab
