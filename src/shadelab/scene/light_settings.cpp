// Lights from key=value settings (light_settings.h).
#include "shadelab/scene/light_settings.h"

#include <algorithm>

#include "shadelab/core/text_parse.h"

namespace shadelab {

std::string LightProblem::notForKindText(std::string_view where) const {
    return "'" + std::string(key) + "'" + std::string(where) + " applies only to " +
           lightKindsUsingKey(key) + ", and this is a " + kindName + " light";
}

LightProblem buildLight(std::span<const LightSetting> settings, Light& light) {
    LightProblem problem;
    const Parameter* type = findParameter("light", "type");
    for (const LightSetting& setting : settings)
        if (setting.parameter == type) setParam(*type, light, setting.value);
    problem.kindName = std::string(nameOf(kLightKindNames, light.kind));
    for (std::size_t i = 0; i < settings.size(); ++i) {
        std::string_view key = settings[i].parameter->key;
        if (!lightKindUsesKey(light.kind, key)) {
            problem.kind = LightProblem::Kind::NotForKind;
            problem.key = key;
            problem.index = i;
            return problem;
        }
    }
    for (std::string_view key : requiredLightKeys(light.kind)) {
        bool given = std::any_of(settings.begin(), settings.end(),
                                 [&](const LightSetting& s) { return s.parameter->key == key; });
        if (!given) {
            problem.kind = LightProblem::Kind::Missing;
            problem.key = key;
            return problem;
        }
    }
    for (const Parameter* parameter : parametersOfTable("light"))
        for (const LightSetting& setting : settings)
            if (setting.parameter == parameter && parameter != type)
                setParam(*parameter, light, setting.value);
    return problem;
}

std::vector<LightItem> splitLightText(std::string_view text, std::string& problem) {
    std::vector<LightItem> items;
    std::vector<std::string_view> keys;
    for (const Parameter* parameter : parametersOfTable("light")) keys.push_back(parameter->key);
    std::size_t at = 0;
    while (at < text.size()) {
        if (text[at] == ' ' || text[at] == '\t') {
            ++at;
            continue;
        }
        std::size_t end = text.find_first_of(" \t", at);
        if (end == std::string_view::npos) end = text.size();
        std::string_view item = text.substr(at, end - at);
        at = end;
        std::size_t equals = item.find('=');
        if (equals == std::string_view::npos || equals == 0) {
            problem =
                "expected key=value items separated by spaces, got '" + std::string(item) + "'";
            return {};
        }
        std::string_view key = item.substr(0, equals);
        if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
            problem = "unknown key '" + std::string(key) + "'" + suggestion(key, keys);
            return {};
        }
        for (const LightItem& earlier : items)
            if (earlier.key == key) {
                problem = "'" + std::string(key) + "' is given twice";
                return {};
            }
        items.push_back({key, item.substr(equals + 1)});
    }
    if (items.empty())
        problem = "expected key=value items such as \"position=X,Y,Z diffuse=R,G,B\"";
    return items;
}

std::string formatLight(const Light& light) {
    std::string text;
    for (const Parameter* parameter : parametersOfTable("light")) {
        if (parameter->shorthand || !lightKindUsesKey(light.kind, parameter->key)) continue;
        text += (text.empty() ? "" : " ") + std::string(parameter->key) + "=" +
                formatParamValue(getParam(*parameter, light));
    }
    return text;
}

}  // namespace shadelab
