// The values of the parameter table's rows: their text form, their rules, and reading and
// writing them on their owners (parameter_table.h).
#include <algorithm>
#include <cassert>

#include "shadelab/core/text_parse.h"
#include "shadelab/scene/parameter_table.h"

namespace shadelab {

namespace {

using T = ParamType;

std::string quoted(std::string_view text) { return "'" + std::string(text) + "'"; }

ParsedValue problem(std::string text, ErrorKind kind = ErrorKind::Usage) {
    return {std::nullopt, std::move(text), kind};
}

ParsedValue checked(const Parameter& parameter, ParamValue value, std::string_view text) {
    std::string violation = paramViolation(parameter, value);
    if (violation.empty()) return {std::move(value), "", ErrorKind::Usage};
    // A zero direction is the same mistake whatever its spelling.
    if (parameter.type == T::Direction) return problem(violation);
    return problem(violation + ", got " + quoted(text));
}

// "WxH". A malformed size is a usage error; a well-formed one beyond the rule is over a limit,
// refused before anything is sized by it.
ParsedValue sizeValue(const Parameter& parameter, std::string_view text) {
    auto maxSide = static_cast<long long>(parameter.rule.max);
    ParsedValue malformed = problem("expected WxH with whole numbers from 1 to " +
                                    std::to_string(maxSide) + ", got " + quoted(text));
    std::size_t x = text.find_first_of("xX");
    if (x == std::string_view::npos) return malformed;
    std::string_view sides[2] = {text.substr(0, x), text.substr(x + 1)};
    long long values[2] = {0, 0};
    bool tooLarge = false;
    for (int i = 0; i < 2; ++i) {
        std::string_view side = sides[i];
        if (side.empty() ||
            !std::all_of(side.begin(), side.end(), [](char c) { return c >= '0' && c <= '9'; }))
            return malformed;
        // Long digit strings overflow any integer; they are certainly over the limit.
        std::optional<long long> value = side.size() > 12 ? std::nullopt : parseInteger(side);
        if (!value || *value > maxSide) {
            tooLarge = true;
            continue;
        }
        values[i] = *value;
    }
    if (tooLarge)
        return problem(std::string(text) + " is over the limit of " + std::to_string(maxSide) +
                           " pixels per side",
                       ErrorKind::Limit);
    if (values[0] < 1 || values[1] < 1) return malformed;
    return {ParamValue(ImageSize{static_cast<int>(values[0]), static_cast<int>(values[1])}), "",
            ErrorKind::Usage};
}

// "R,G,B,A", or what a Colour reads with alpha 1 (opaque).
ParsedValue colourAlphaValue(const Parameter& parameter, std::string_view text) {
    std::vector<std::string_view> pieces = splitList(text, ',');
    ColourAlpha value;
    if (pieces.size() == 4) {
        std::optional<Vec3> colour = parseVec3(text.substr(0, text.rfind(',')));
        std::string_view last = pieces[3];
        while (!last.empty() && last.front() == ' ') last.remove_prefix(1);
        while (!last.empty() && last.back() == ' ') last.remove_suffix(1);
        std::optional<float> alpha = parseFloat(last);
        if (!colour || !alpha)
            return problem("expected R,G,B, R,G,B,A or a single grey number, got " + quoted(text));
        value = {*colour, *alpha};
    } else {
        std::optional<Vec3> colour = parseVec3OrGrey(text);
        if (!colour)
            return problem("expected R,G,B, R,G,B,A or a single grey number, got " + quoted(text));
        value.colour = *colour;
    }
    return checked(parameter, ParamValue(value), text);
}

ParsedValue termsValue(std::string_view text) {
    TermMask terms{false, false, false, false};
    for (std::string_view name : splitList(text, ',')) {
        if (enableTerm(terms, name)) continue;
        std::vector<std::string_view> known(kTermNames.begin(), kTermNames.end());
        return problem("expected a comma-separated list of " + choiceList(known) + ", got " +
                       quoted(name) + suggestion(name, kTermNames));
    }
    return {ParamValue(terms), "", ErrorKind::Usage};
}

}  // namespace

std::string paramViolation(const Parameter& parameter, const ParamValue& value) {
    switch (parameter.type) {
        case T::Number:
            return ruleViolation(static_cast<double>(std::get<float>(value)), parameter.rule);
        case T::WholeNumber:
            return ruleViolation(static_cast<double>(std::get<int>(value)), parameter.rule);
        case T::Colour:
            return colourViolation(std::get<Vec3>(value));
        case T::ColourAlpha: {
            const ColourAlpha& c = std::get<ColourAlpha>(value);
            if (!(c.alpha >= 0.0f && c.alpha <= 1.0f)) return "must have an opacity A from 0 to 1";
            return colourViolation(c.colour);
        }
        case T::Direction:
            return directionViolation(std::get<Vec3>(value));
        case T::Attenuation:
            return attenuationViolation(std::get<Vec3>(value));
        case T::Size: {
            ImageSize size = std::get<ImageSize>(value);
            std::string violation = ruleViolation(size.width, parameter.rule);
            return violation.empty() ? ruleViolation(size.height, parameter.rule) : violation;
        }
        case T::Choice: {
            auto name = std::get<std::string_view>(value);
            const auto& choices = parameter.choices;
            if (std::find(choices.begin(), choices.end(), name) != choices.end()) return "";
            return "must be " + choiceList({choices.begin(), choices.end()});
        }
        case T::Path:  // empty on the owner is none; the readers refuse an empty name
        case T::Vector:
        case T::OnOff:
        case T::Terms:
        case T::Light:
            break;
    }
    return "";
}

ParsedValue parseParamValue(const Parameter& parameter, std::string_view text) {
    switch (parameter.type) {
        case T::Number: {
            std::optional<float> value = parseFloat(text);
            if (!value) return problem("expected a number, got " + quoted(text));
            return checked(parameter, ParamValue(*value), text);
        }
        case T::WholeNumber: {
            std::optional<long long> value = parseInteger(text);
            if (!value) return problem("expected a whole number, got " + quoted(text));
            std::string violation = ruleViolation(static_cast<double>(*value), parameter.rule);
            if (!violation.empty()) return problem(violation + ", got " + quoted(text));
            return {ParamValue(static_cast<int>(*value)), "", ErrorKind::Usage};
        }
        case T::Choice: {
            for (std::string_view name : parameter.choices)
                if (name == text) return {ParamValue(name), "", ErrorKind::Usage};
            const auto& choices = parameter.choices;
            return problem("expected " + choiceList({choices.begin(), choices.end()}) + ", got " +
                           quoted(text) + suggestion(text, choices));
        }
        case T::OnOff:
            if (text == "on" || text == "true") return {ParamValue(true), "", ErrorKind::Usage};
            if (text == "off" || text == "false") return {ParamValue(false), "", ErrorKind::Usage};
            return problem("expected on or off, got " + quoted(text));
        case T::Colour: {
            std::optional<Vec3> value = parseVec3OrGrey(text);
            if (!value)
                return problem("expected R,G,B or a single grey number, got " + quoted(text));
            return checked(parameter, ParamValue(*value), text);
        }
        case T::ColourAlpha:
            return colourAlphaValue(parameter, text);
        case T::Path:
            if (text.empty()) return problem("expected a file name, got ''");
            return {ParamValue(FilePath{std::string(text)}), "", ErrorKind::Usage};
        case T::Vector:
        case T::Direction:
        case T::Attenuation: {
            std::optional<Vec3> value = parseVec3(text);
            if (!value)
                return problem("expected X,Y,Z (three numbers separated by commas), got " +
                               quoted(text));
            return checked(parameter, ParamValue(*value), text);
        }
        case T::Size:
            return sizeValue(parameter, text);
        case T::Terms:
            return termsValue(text);
        case T::Light:
            break;  // read by splitLightText and buildLight
    }
    return problem("cannot be read");
}

std::string formatParamValue(const ParamValue& value) {
    struct Formatter {
        std::string operator()(float v) const { return formatFloat(v); }
        std::string operator()(int v) const { return std::to_string(v); }
        std::string operator()(bool v) const { return v ? "on" : "off"; }
        std::string operator()(Vec3 v) const { return formatVec3(v); }
        std::string operator()(ImageSize v) const {
            return std::to_string(v.width) + "x" + std::to_string(v.height);
        }
        std::string operator()(const TermMask& v) const {
            std::string text;
            for (std::string_view name : enabledTerms(v))
                text += (text.empty() ? "" : ",") + std::string(name);
            return text;
        }
        std::string operator()(std::string_view v) const { return std::string(v); }
        std::string operator()(const FilePath& v) const { return v.path; }
        // Opaque as R,G,B, so that what was written before opacity existed stays the same.
        std::string operator()(const ColourAlpha& v) const {
            if (v.alpha == 1.0f) return formatVec3(v.colour);
            return formatVec3(v.colour) + "," + formatFloat(v.alpha);
        }
    };
    return std::visit(Formatter{}, value);
}

namespace {

// The row's accessor on owner, whose type must be the row's owner.
template <class Owner>
ParamValue getOn(const Parameter& parameter, const Owner& owner) {
    assert(parameter.access.owner == detail::ownerOf<Owner>() && parameter.access.get);
    return parameter.access.get(&owner);
}

template <class Owner>
void setOn(const Parameter& parameter, Owner& owner, const ParamValue& value) {
    assert(parameter.access.owner == detail::ownerOf<Owner>() && parameter.access.set);
    parameter.access.set(&owner, value);
}

}  // namespace

ParamValue getParam(const Parameter& p, const Scene& owner) { return getOn(p, owner); }
ParamValue getParam(const Parameter& p, const Camera& owner) { return getOn(p, owner); }
ParamValue getParam(const Parameter& p, const Material& owner) { return getOn(p, owner); }
ParamValue getParam(const Parameter& p, const Light& owner) { return getOn(p, owner); }
void setParam(const Parameter& p, Scene& owner, const ParamValue& v) { setOn(p, owner, v); }
void setParam(const Parameter& p, Camera& owner, const ParamValue& v) { setOn(p, owner, v); }
void setParam(const Parameter& p, Material& owner, const ParamValue& v) {
    setOn(p, owner, v);
    owner.given |= givenBitOfKey(p.key);
}
void setParam(const Parameter& p, Light& owner, const ParamValue& v) { setOn(p, owner, v); }

ParamValue defaultParamValue(const Parameter& parameter) {
    switch (parameter.access.owner) {
        case ParamOwner::Scene:
            return getParam(parameter, Scene{});
        case ParamOwner::Camera:
            return getParam(parameter, Camera{});
        case ParamOwner::Material:
            return getParam(parameter, Material{});
        case ParamOwner::Light:
            break;
    }
    return getParam(parameter, Light{});
}

}  // namespace shadelab
