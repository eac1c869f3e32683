// A light as key=value settings: the one place where the [[light]] keys of the parameter table
// become a Light, used by `--light "key=value ..."`, the scene file's [[light]] tables, the
// viewer script's `set light N KEY VALUE` and the viewer's panel. A key that the light's kind does
// not use is an error rather than silently ignored, and point, directional and spot lights must
// be given where they are or which way they shine.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "shadelab/scene/parameter_table.h"

namespace shadelab {

// One key of a light with its value read (from text, or from a scene file's node).
struct LightSetting {
    const Parameter* parameter = nullptr;  // a row of table "light"
    ParamValue value;
};

// What is wrong with a light's settings taken together.
struct LightProblem {
    enum class Kind { None, NotForKind, Missing };
    Kind kind = Kind::None;
    std::string_view key;   // the key not for this kind, or the missing one
    std::size_t index = 0;  // NotForKind: which setting
    std::string kindName;   // the light's kind ("point")

    explicit operator bool() const { return kind != Kind::None; }
    // "'cutoff' applies only to spot lights, and this is a point light"; where follows the key
    // (" in [[light]]").
    std::string notForKindText(std::string_view where = "") const;
};

// Builds light from settings (each key at most once): the type first, then the rest in table
// order, so that intensity is applied before diffuse and specular given as well win over it.
// On a problem light is left as far as it got.
LightProblem buildLight(std::span<const LightSetting> settings, Light& light);

// One "key=value" item of a light's text form, not yet read.
struct LightItem {
    std::string_view key, text;
};

// "position=1,2,3 diffuse=1,0.5,0": items separated by spaces or tabs. problem is set (the end
// of a message) for an item without '=', an unknown key, a key given twice or no item at all.
std::vector<LightItem> splitLightText(std::string_view text, std::string& problem);

// The light as the text splitLightText reads back to the same light: the keys its kind uses,
// each once (no shorthand), "type=spot position=0,2,0 direction=0,-1,0 ...".
std::string formatLight(const Light& light);

}  // namespace shadelab
