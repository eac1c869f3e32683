// The parameter table: every parameter of the model and the renderer as one row, with its
// scene-file key, command-line flag, type and rule, help, value hint and slider. The front ends
// (the `shadelab render` flags and --help, the TOML reader and writer, the viewer's script and
// panel, docs/cli.md) walk these rows instead of spelling a parameter out again. A default is
// not stored: it is the value a default-constructed Scene, Camera, Material or Light holds.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "shadelab/core/error.h"
#include "shadelab/scene/scene.h"
#include "shadelab/scene/scene_schema.h"

namespace shadelab {

// What a value looks like and which rule it obeys.
enum class ParamType {
    Number,       // a float within the row's rule
    WholeNumber,  // an int within the row's rule
    Choice,       // one of the row's choices (an enum by name)
    OnOff,        // on|off on the command line and in the script, true|false in the scene file
    Colour,       // R,G,B or one grey number; no negative component
    ColourAlpha,  // a Colour, or R,G,B,A with the opacity A from 0 to 1 (ColourAlpha)
    Path,         // a file name (FilePath), not empty
    Vector,       // X,Y,Z
    Direction,    // X,Y,Z, not the zero vector
    Attenuation,  // A,B,C of 1 / (A + B d + C d^2): none negative, not all zero
    Size,         // WxH pixels, each side within the row's rule (over it is a Limit error)
    Terms,        // a list of illumination term names (kTermNames)
    Light,        // a whole light, "key=value ..." of the [[light]] rows (light_settings.h);
                  // repeatable, and with no ParamValue of its own
};

// Which object a parameter belongs to. Material rows apply to one object's material (the command
// line applies them to every object), light rows to one light, camera rows to the scene's
// explicit camera.
enum class ParamOwner { Scene, Camera, Material, Light };

struct ImageSize {
    int width = 0, height = 0;
    bool operator==(const ImageSize&) const = default;
};

// A colour with its opacity (ParamType::ColourAlpha); alpha 1 is opaque.
struct ColourAlpha {
    Vec3 colour;
    float alpha = 1.0f;
    bool operator==(const ColourAlpha&) const = default;
};

// A file name (ParamType::Path); empty on its owner for none.
struct FilePath {
    std::string path;
    bool operator==(const FilePath&) const = default;
};

// A parameter's value. A Choice holds its name as it appears in the row's choices.
using ParamValue = std::variant<float, int, bool, Vec3, ImageSize, TermMask, std::string_view,
                                ColourAlpha, FilePath>;

// A slider for the viewer's panel: from min to max in steps of step (0: a free drag).
struct Slider {
    float min = 0, max = 0, step = 0;
    bool logarithmic = false;
};

// How to read and write the value on its owner. Made by the field and option helpers below.
struct ParamAccess {
    ParamOwner owner = ParamOwner::Scene;
    ParamValue (*get)(const void* owner) = nullptr;
    void (*set)(void* owner, const ParamValue& value) = nullptr;
};

struct Parameter {
    std::string_view table{};  // scene-file table: "output", "render", "camera", "light"
                               // ([[light]]), "material" ([object.material]); "" for the top level
    std::string_view key{};    // scene-file key; also the light's key in `--light "key=value"`
    std::string_view flag{};   // command-line flag ("--shading"); "" for none
    ParamType type = ParamType::Number;
    std::string_view hint{};  // what the value looks like on the command line: "DEG", "R,G,B"
    std::string_view help{};  // one line
    NumberRule rule{};        // Number, WholeNumber and the sides of a Size
    std::span<const std::string_view> choices{};  // Choice
    Slider slider{};
    // Shown as the default instead of the owner's when that is not what happens ("framed").
    std::string_view defaultNote{};
    ParamAccess access{};
    // A shorthand for other rows (intensity sets diffuse and specular): read, never written.
    bool shorthand = false;
    // Offered by the viewer's script (`set`) and panel. The viewer's camera is its orbit, so the
    // camera rows are not.
    bool viewer = true;
    // The flag may stand alone for "on" (--srgb).
    bool bareFlag = false;
};

// Every row, in the order of the help text and the written scene file.
std::span<const Parameter> parameterTable();

// The row of a scene-file key in table ("render", "shading"), or of a flag ("--shading"); null
// when there is none.
const Parameter* findParameter(std::string_view table, std::string_view key);
const Parameter* findParameterByFlag(std::string_view flag);
// The rows of one scene-file table, in table order.
std::vector<const Parameter*> parametersOfTable(std::string_view table);
// The name the viewer script's `set` uses: the flag without its dashes, else the key.
std::string_view scriptName(const Parameter& parameter);
// The type's name as the front ends that describe the table give it ("number", "on_off").
std::string_view paramTypeName(ParamType type);

// The outcome of reading a value from text: the value, or what is wrong with the text as the end
// of a message ("expected a number, got 'x'"), and the kind of error that is (a Size over
// kMaxImageSide is a Limit).
struct ParsedValue {
    std::optional<ParamValue> value;
    std::string problem;
    ErrorKind kind = ErrorKind::Usage;
};

// The value of parameter spelled as on the command line: "1.5", "0.2,0.4,1", "800x600",
// "gouraud", "on", "ambient,diffuse".
ParsedValue parseParamValue(const Parameter& parameter, std::string_view text);
// The value as parseParamValue reads it back exactly ("800x600", "1,0.5,0", "on").
std::string formatParamValue(const ParamValue& value);
// The rule a value breaks, as the end of a sentence ("must be from 0 to 180"); "" when none.
// Shared by the text and the scene-file readers, so both refuse the same values.
std::string paramViolation(const Parameter& parameter, const ParamValue& value);

// The value of parameter on its owner; the owner's type must match parameter.access.owner.
ParamValue getParam(const Parameter& parameter, const Scene& scene);
ParamValue getParam(const Parameter& parameter, const Camera& camera);
ParamValue getParam(const Parameter& parameter, const Material& material);
ParamValue getParam(const Parameter& parameter, const Light& light);
void setParam(const Parameter& parameter, Scene& scene, const ParamValue& value);
void setParam(const Parameter& parameter, Camera& camera, const ParamValue& value);
void setParam(const Parameter& parameter, Material& material, const ParamValue& value);
void setParam(const Parameter& parameter, Light& light, const ParamValue& value);
// The value a default-constructed owner holds, which is the parameter's default.
ParamValue defaultParamValue(const Parameter& parameter);

namespace detail {

template <class Owner>
constexpr ParamOwner ownerOf();
template <>
constexpr ParamOwner ownerOf<Scene>() {
    return ParamOwner::Scene;
}
template <>
constexpr ParamOwner ownerOf<Camera>() {
    return ParamOwner::Camera;
}
template <>
constexpr ParamOwner ownerOf<Material>() {
    return ParamOwner::Material;
}
template <>
constexpr ParamOwner ownerOf<Light>() {
    return ParamOwner::Light;
}

template <class T>
struct MemberOf;
template <class T, class O>
struct MemberOf<T O::*> {
    using Owner = O;
    using Type = T;
};

}  // namespace detail

// The field Member (&Material::ka) of its owner, stored as it is in the ParamValue.
template <auto Member>
constexpr ParamAccess field() {
    using Owner = typename detail::MemberOf<decltype(Member)>::Owner;
    using Type = typename detail::MemberOf<decltype(Member)>::Type;
    return {detail::ownerOf<Owner>(),
            [](const void* owner) -> ParamValue {
                return ParamValue(static_cast<const Owner*>(owner)->*Member);
            },
            [](void* owner, const ParamValue& value) {
                static_cast<Owner*>(owner)->*Member = std::get<Type>(value);
            }};
}

// An enum field Member, as its name in names.
template <auto Member, const auto& Names>
constexpr ParamAccess choiceField() {
    using Owner = typename detail::MemberOf<decltype(Member)>::Owner;
    return {detail::ownerOf<Owner>(),
            [](const void* owner) -> ParamValue {
                return ParamValue(nameOf(Names, static_cast<const Owner*>(owner)->*Member));
            },
            [](void* owner, const ParamValue& value) {
                if (auto v = valueFromName(Names, std::get<std::string_view>(value)))
                    static_cast<Owner*>(owner)->*Member = *v;
            }};
}

// A field Member of the scene's RenderOptions.
template <auto Member>
constexpr ParamAccess option() {
    using Type = typename detail::MemberOf<decltype(Member)>::Type;
    return {ParamOwner::Scene,
            [](const void* scene) -> ParamValue {
                return ParamValue(static_cast<const Scene*>(scene)->options.*Member);
            },
            [](void* scene, const ParamValue& value) {
                static_cast<Scene*>(scene)->options.*Member = std::get<Type>(value);
            }};
}

// An enum field Member of the scene's RenderOptions, as its name in names.
template <auto Member, const auto& Names>
constexpr ParamAccess choiceOption() {
    return {ParamOwner::Scene,
            [](const void* scene) -> ParamValue {
                return ParamValue(nameOf(Names, static_cast<const Scene*>(scene)->options.*Member));
            },
            [](void* scene, const ParamValue& value) {
                if (auto v = valueFromName(Names, std::get<std::string_view>(value)))
                    static_cast<Scene*>(scene)->options.*Member = *v;
            }};
}

}  // namespace shadelab
